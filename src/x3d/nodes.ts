/**
 * The node table: every node x3d-svg reads, with each field's type, default
 * and allowed range, from ISO/IEC 19775-1 v3.3 (clause numbers below). The
 * parser validates input against this table as a validating parser would
 * against a DTD, but a bad value costs one warning and the default, not the
 * whole file.
 */

import type { FieldType, FieldValue, Range } from './fields.js';
import type { X3DNode } from './graph.js';
import { checkMeshGeometry, type NodeIssue } from './indices.js';
import { checkStrokes } from './strokes.js';
import { checkText } from './text-check.js';
import { X3D4_NODES } from './x3d4-nodes.js';
import { EVENT_NODE_SPECS } from './event-nodes.js';
import { imageUrlKind, urlKind } from './urls.js';

/** Which SFNode/MFNode fields a node may be put into. */
export type NodeKind =
  | 'child' | 'geometry' | 'appearance' | 'material' | 'fillProperties' | 'lineProperties' | 'pointProperties' | 'metadata'
  | 'coordinate' | 'color' | 'normal' | 'texCoord' | 'fontStyle' | 'texture' | 'textureTransform';

export interface FieldSpec {
  readonly name: string;
  readonly type: FieldType;
  /** Default value; node fields use null (SFNode) or [] (MFNode). */
  readonly value: FieldValue | null;
  readonly range?: Range;
  /** For SFNode/MFNode: the kind of node accepted. */
  readonly accepts?: NodeKind;
  /** The field is read but does not yet change the picture: warn when an author sets it. */
  readonly unsupported?: true;
  /**
   * An index list whose entries the node judges one by one (./indices.ts):
   * an entry that is not a valid index spoils only the face that uses it,
   * not the whole list, so the field has no range of its own.
   */
  readonly entries?: true;
}

export interface NodeSpec {
  readonly name: string;
  readonly kind: NodeKind;
  readonly containerField: string;
  readonly fields: readonly FieldSpec[];
  /**
   * Checks that need the whole node (index lists against the lists they
   * index), run once per node after its fields and children are read.
   */
  readonly check?: (node: X3DNode) => NodeIssue[];
}

const POSITIVE: Range = { min: 0, max: Infinity, minOpen: true };
const NON_NEGATIVE: Range = { min: 0, max: Infinity };
const UNIT: Range = { min: 0, max: 1 };
const BBOX_SIZE: Range = { min: -1, max: Infinity };
/**
 * A spot's beamWidth and cutOffAngle, (0, π/2] (17.4.4). Files usually write
 * π/2 rounded up to 1.5708, so the upper end admits that spelling; shading
 * clamps to π/2.
 */
const SPOT_ANGLE: Range = { min: 0, max: 1.5708, minOpen: true };
/** A Background's groundAngle, [0, π/2] (24.4.1), admitting π/2 rounded up to three decimals or four (backdrop/bands.ts clamps). */
const GROUND_ANGLE: Range = { min: 0, max: 1.571 };
const NON_NEGATIVE_INDEX: Range = { min: 0, max: Infinity };
const ANY: Range = { min: -Infinity, max: Infinity };
const UNIT_VECTOR: Range = { min: -1, max: 1 };

const f = (
  name: string, type: FieldType, value: FieldValue | null, range?: Range,
): FieldSpec => (range ? { name, type, value, range } : { name, type, value });
const node = (name: string, accepts: NodeKind): FieldSpec => ({
  name, type: 'SFNode', value: null, accepts,
});
const nodes = (name: string, accepts: NodeKind): FieldSpec => ({
  name, type: 'MFNode', value: [], accepts,
});

const metadata = node('metadata', 'metadata');
const entries = (name: string): FieldSpec => ({ name, type: 'MFInt32', value: [], entries: true });
const unsupported = (fs: FieldSpec): FieldSpec => ({ ...fs, unsupported: true });
/** The node fields and flags all mesh geometry shares (11.2.3, 13.2). */
const meshNodes = [
  node('color', 'color'), node('normal', 'normal'), node('texCoord', 'texCoord'),
];
const meshFlags = [
  f('ccw', 'SFBool', true), f('colorPerVertex', 'SFBool', true), f('normalPerVertex', 'SFBool', true),
  f('solid', 'SFBool', true),
];
const check = (n: X3DNode): NodeIssue[] => checkMeshGeometry(n);
const bbox = [f('bboxCenter', 'SFVec3f', [0, 0, 0]), f('bboxSize', 'SFVec3f', [-1, -1, -1], BBOX_SIZE)];
/** What every grouping node has (10.3): its children, its bounding box, and since X3D 4.0 visible and bboxDisplay. */
const grouping = [
  metadata, nodes('children', 'child'), ...bbox, f('visible', 'SFBool', true), unsupported(f('bboxDisplay', 'SFBool', false)),
];

/** An Anchor url that is never followed (scene/links.ts): a warning, and no link. */
const checkAnchor = (n: X3DNode): NodeIssue[] => {
  if (n.nodeType !== 'Anchor') return [];
  return n.url.filter((u) => urlKind(u) === null).map((u) => ({
    code: 'unsafe-url' as const, field: 'url',
    message: `field 'url' of <Anchor>: '${u.length > 60 ? `${u.slice(0, 60)}…` : u}' is not an http(s), relative or #Viewpoint URL; it is never followed`,
  }));
};

/** Most bands one Background's sky or ground is drawn with (backdrop/bands.ts): past it, neighbours are merged. */
export const MAX_BANDS = 2048;

/**
 * A Background's angles and colours as 24.4.1 asks: angles that never
 * decrease, and one more colour than angles (the first at the pole). What
 * breaks the rule is drawn as backdrop/bands.ts reads it, and said.
 */
const checkBackgroundNode = (n: X3DNode): NodeIssue[] => {
  if (n.nodeType !== 'Background') return [];
  const out: NodeIssue[] = [];
  for (const [colors, angles, where] of [['skyColor', 'skyAngle', 'zenith'], ['groundColor', 'groundAngle', 'nadir']] as const) {
    const a = n[angles], c = Math.floor(n[colors].length / 3);
    const drop = a.findIndex((v, i) => i > 0 && v < a[i - 1]!);
    if (drop > 0) {
      out.push({
        code: 'bad-value', field: angles,
        message: `field '${angles}' of <Background>: the angles from the ${where} must not decrease (${a[drop - 1]} then ${a[drop]}); a smaller one is read as the one before it`,
      });
    }
    if (a.length > MAX_BANDS) {
      out.push({
        code: 'unsupported-value', field: angles,
        message: `field '${angles}' of <Background>: ${a.length.toLocaleString('en-US')} angles; it is drawn with at most ${MAX_BANDS.toLocaleString('en-US')} bands, neighbours merged`,
      });
    }
    if (c > 0 && c !== a.length + 1) {
      out.push({
        code: 'bad-value', field: colors,
        message: `field '${colors}' of <Background>: ${c} colour(s) for ${a.length} angle(s); there must be one more colour than angles`
          + (c <= a.length ? (colors === 'skyColor' ? ', so the sky is drawn in its first colour' : ', so there is no ground') : '; the extra colours are not used'),
      });
    }
  }
  return out;
};

const checkFogType = (n: X3DNode): NodeIssue[] => {
  if (n.nodeType !== 'Fog' || n.fogType === 'LINEAR' || n.fogType === 'EXPONENTIAL') return [];
  const was = n.fogType;
  n.fogType = 'LINEAR';
  return [{ code: 'bad-value', field: 'fogType', message: `field 'fogType' of <Fog>: '${was}' is not LINEAR or EXPONENTIAL; read as LINEAR` }];
};

/**
 * The hatch styles x3d-svg draws: 1–6, the ones the spec requires (12.4.2),
 * and 7, the register's general-purpose section lining, drawn as 3. Any
 * other style is the browser's choice: it is drawn as 1, with a warning.
 */
export const DRAWN_HATCH_STYLES = 7;
const checkHatchStyle = (n: X3DNode): NodeIssue[] => {
  if (n.nodeType !== 'FillProperties' || (n.hatchStyle >= 1 && n.hatchStyle <= DRAWN_HATCH_STYLES)) return [];
  return [{
    code: 'unsupported-value', field: 'hatchStyle',
    message: `field 'hatchStyle' of <FillProperties>: style ${n.hatchStyle} is not one x3d-svg draws (1–${DRAWN_HATCH_STYLES}); it is drawn as 1 (horizontal lines)`,
  }];
};

/** An ImageTexture url that names no image x3d-svg can read (not http(s), relative or data:). */
const checkTextureUrls = (n: X3DNode): NodeIssue[] => {
  if (n.nodeType !== 'ImageTexture') return [];
  return n.url.filter((u) => !imageUrlKind(u)).map((u) => ({
    code: 'unsafe-url' as const, field: 'url',
    message: `field 'url' of <ImageTexture>: '${u.length > 60 ? `${u.slice(0, 60)}…` : u}' is not an http(s), relative or data: URL; it is not read`,
  }));
};

/** Most pixels a PixelTexture may have (4096 × 4096): its image is made into a PNG in memory. */
export const MAX_PIXEL_TEXTURE = 4096 * 4096;

/**
 * A PixelTexture's image (5.3.6): width, height, components 0–4, then one
 * number per pixel. One whose counts do not agree is read as no image,
 * which 18.4.4 says disables texturing.
 */
const checkPixelTexture = (n: X3DNode): NodeIssue[] => {
  if (n.nodeType !== 'PixelTexture') return [];
  const [w = 0, h = 0, c = 0] = n.image;
  const why = !(Number.isInteger(w) && Number.isInteger(h) && w >= 0 && h >= 0) ? `its size ${w} × ${h} is not two whole numbers`
    : !(Number.isInteger(c) && c >= 0 && c <= 4) ? `${c} components is not 0 to 4`
      : w * h > MAX_PIXEL_TEXTURE ? `${w} × ${h} pixels is more than x3d-svg reads (${MAX_PIXEL_TEXTURE.toLocaleString('en-US')})`
        : n.image.length !== 3 + w * h ? `it gives ${n.image.length - 3} pixel value(s) for ${w} × ${h} pixels` : '';
  if (!why) return [];
  n.image = [0, 0, 0];
  return [{ code: 'bad-value', field: 'image', message: `field 'image' of <PixelTexture>: ${why}; the shape is drawn untextured` }];
};

const TABLE: readonly NodeSpec[] = [
  // 10.4.1
  { name: 'Group', kind: 'child', containerField: 'children', fields: grouping },
  // 10.4.2: drawn as a Group
  { name: 'StaticGroup', kind: 'child', containerField: 'children', fields: grouping },
  // 10.4.3
  {
    name: 'Switch', kind: 'child', containerField: 'children', fields: [
      ...grouping, f('whichChoice', 'SFInt32', -1, { min: -1, max: Infinity }),
    ],
  },
  // 23.4.3 (level: the X3D 3.0 name of children; forceTransitions: levels always switch exactly at range)
  {
    name: 'LOD', kind: 'child', containerField: 'children', fields: [
      ...grouping, nodes('level', 'child'), f('center', 'SFVec3f', [0, 0, 0]), f('range', 'MFFloat', [], NON_NEGATIVE),
      f('forceTransitions', 'SFBool', false),
    ],
  },
  // 23.4.2: a Group as far as drawing goes; the proxy is only for collisions
  {
    name: 'Collision', kind: 'child', containerField: 'children', fields: [
      ...grouping, f('enabled', 'SFBool', true), node('proxy', 'child'), f('description', 'SFString', ''),
    ],
  },
  // 9.4.2: the scene field is filled by x3d/inlines.ts, not read from the file
  {
    name: 'Inline', kind: 'child', containerField: 'children', fields: [
      metadata, f('url', 'MFString', []), f('load', 'SFBool', true), ...bbox, f('visible', 'SFBool', true),
      unsupported(f('bboxDisplay', 'SFBool', false)), f('global', 'SFBool', false),
    ],
  },
  // 23.4.1
  {
    name: 'Billboard', kind: 'child', containerField: 'children', fields: [
      ...grouping, f('axisOfRotation', 'SFVec3f', [0, 1, 0]),
    ],
  },
  // 9.4.1
  {
    name: 'Anchor', kind: 'child', containerField: 'children', check: checkAnchor, fields: [
      ...grouping, f('url', 'MFString', []), f('description', 'SFString', ''), f('parameter', 'MFString', []),
      f('load', 'SFBool', true), f('autoRefresh', 'SFTime', 0, NON_NEGATIVE), f('autoRefreshTimeLimit', 'SFTime', 3600, NON_NEGATIVE),
    ],
  },
  // 10.4.4
  {
    name: 'Transform', kind: 'child', containerField: 'children', fields: [
      ...grouping,
      f('center', 'SFVec3f', [0, 0, 0]),
      f('rotation', 'SFRotation', [0, 0, 1, 0]),
      f('scale', 'SFVec3f', [1, 1, 1]),
      f('scaleOrientation', 'SFRotation', [0, 0, 1, 0]),
      f('translation', 'SFVec3f', [0, 0, 0]),
    ],
  },
  // 12.4.9
  {
    name: 'Shape', kind: 'child', containerField: 'children', fields: [
      metadata, node('appearance', 'appearance'), node('geometry', 'geometry'), ...bbox,
    ],
  },
  // 12.4.1 (its shaders field takes nodes that are not in this table, and
  // so does texture for MultiTexture and the 3D textures: those children are
  // reported as unsupported)
  {
    name: 'Appearance', kind: 'appearance', containerField: 'appearance', fields: [
      metadata, node('fillProperties', 'fillProperties'), node('lineProperties', 'lineProperties'), node('material', 'material'),
      node('pointProperties', 'pointProperties'), node('texture', 'texture'), node('textureTransform', 'textureTransform'),
    ],
  },
  // 18.4.1 (textureProperties takes a node not in this table)
  {
    name: 'ImageTexture', kind: 'texture', containerField: 'texture', check: checkTextureUrls, fields: [
      metadata, f('url', 'MFString', []), f('repeatS', 'SFBool', true), f('repeatT', 'SFBool', true),
    ],
  },
  // 18.4.4
  {
    name: 'PixelTexture', kind: 'texture', containerField: 'texture', check: checkPixelTexture, fields: [
      metadata, f('image', 'SFImage', [0, 0, 0]), f('repeatS', 'SFBool', true), f('repeatT', 'SFBool', true),
    ],
  },
  // 18.4.9
  {
    name: 'TextureTransform', kind: 'textureTransform', containerField: 'textureTransform', fields: [
      metadata, f('center', 'SFVec2f', [0, 0]), f('rotation', 'SFFloat', 0), f('scale', 'SFVec2f', [1, 1]),
      f('translation', 'SFVec2f', [0, 0]),
    ],
  },
  // 18.4.8
  { name: 'TextureCoordinate', kind: 'texCoord', containerField: 'texCoord', fields: [metadata, f('point', 'MFVec2f', [])] },
  // 12.4.2 (hatchStyle: any value of the International Register of Graphical
  // Items is allowed; checkHatchStyle warns about those not drawn)
  {
    name: 'FillProperties', kind: 'fillProperties', containerField: 'fillProperties', check: checkHatchStyle, fields: [
      metadata,
      f('filled', 'SFBool', true),
      f('hatchColor', 'SFColor', [1, 1, 1], UNIT),
      f('hatched', 'SFBool', true),
      f('hatchStyle', 'SFInt32', 1, NON_NEGATIVE_INDEX),
    ],
  },
  // 12.4.3 (line geometry's width and dashes; in the pen-and-ink style, also a shape's outlines)
  {
    name: 'LineProperties', kind: 'lineProperties', containerField: 'lineProperties', fields: [
      metadata,
      f('applied', 'SFBool', true),
      f('linetype', 'SFInt32', 1, { min: 1, max: Infinity }),
      f('linewidthScaleFactor', 'SFFloat', 0),
    ],
  },
  // 12.4.6 (X3D 4)
  {
    name: 'PointProperties', kind: 'pointProperties', containerField: 'pointProperties', fields: [
      metadata,
      f('attenuation', 'SFVec3f', [1, 0, 0], NON_NEGATIVE),
      f('pointSizeMaxValue', 'SFFloat', 1, NON_NEGATIVE),
      f('pointSizeMinValue', 'SFFloat', 1, NON_NEGATIVE),
      f('pointSizeScaleFactor', 'SFFloat', 1, NON_NEGATIVE),
    ],
  },
  // 12.4.4
  {
    name: 'Material', kind: 'material', containerField: 'material', fields: [
      metadata,
      f('ambientIntensity', 'SFFloat', 0.2, UNIT),
      f('diffuseColor', 'SFColor', [0.8, 0.8, 0.8], UNIT),
      f('emissiveColor', 'SFColor', [0, 0, 0], UNIT),
      f('shininess', 'SFFloat', 0.2, UNIT),
      f('specularColor', 'SFColor', [0, 0, 0], UNIT),
      f('transparency', 'SFFloat', 0, UNIT),
    ],
  },
  // 13.3.1
  { name: 'Box', kind: 'geometry', containerField: 'geometry', fields: [metadata, f('size', 'SFVec3f', [2, 2, 2], POSITIVE), f('solid', 'SFBool', true)] },
  // 13.3.2
  {
    name: 'Cone', kind: 'geometry', containerField: 'geometry', fields: [
      metadata, f('bottom', 'SFBool', true), f('bottomRadius', 'SFFloat', 1, POSITIVE),
      f('height', 'SFFloat', 2, POSITIVE), f('side', 'SFBool', true), f('solid', 'SFBool', true),
    ],
  },
  // 13.3.3
  {
    name: 'Cylinder', kind: 'geometry', containerField: 'geometry', fields: [
      metadata, f('bottom', 'SFBool', true), f('height', 'SFFloat', 2, POSITIVE),
      f('radius', 'SFFloat', 1, POSITIVE), f('side', 'SFBool', true), f('solid', 'SFBool', true),
      f('top', 'SFBool', true),
    ],
  },
  // 13.3.4
  {
    name: 'ElevationGrid', kind: 'geometry', containerField: 'geometry', check, fields: [
      metadata, ...meshNodes, ...meshFlags,
      f('creaseAngle', 'SFFloat', 0, NON_NEGATIVE),
      f('height', 'MFFloat', [], ANY),
      f('xDimension', 'SFInt32', 0, NON_NEGATIVE_INDEX),
      f('xSpacing', 'SFFloat', 1, POSITIVE),
      f('zDimension', 'SFInt32', 0, NON_NEGATIVE_INDEX),
      f('zSpacing', 'SFFloat', 1, POSITIVE),
    ],
  },
  // 13.3.6
  {
    name: 'IndexedFaceSet', kind: 'geometry', containerField: 'geometry', check, fields: [
      metadata, ...meshNodes, node('coord', 'coordinate'), ...meshFlags,
      entries('colorIndex'),
      f('convex', 'SFBool', true),
      entries('coordIndex'),
      f('creaseAngle', 'SFFloat', 0, NON_NEGATIVE),
      entries('normalIndex'),
      entries('texCoordIndex'),
    ],
  },
  // 13.3.5
  {
    name: 'Extrusion', kind: 'geometry', containerField: 'geometry', check, fields: [
      metadata, f('beginCap', 'SFBool', true), f('ccw', 'SFBool', true), f('convex', 'SFBool', true),
      f('creaseAngle', 'SFFloat', 0, NON_NEGATIVE), f('crossSection', 'MFVec2f', [1, 1, 1, -1, -1, -1, -1, 1, 1, 1]),
      f('endCap', 'SFBool', true), f('orientation', 'MFRotation', [0, 0, 1, 0]), f('scale', 'MFVec2f', [1, 1], NON_NEGATIVE),
      f('solid', 'SFBool', true), f('spine', 'MFVec3f', [0, 0, 0, 0, 1, 0]),
    ],
  },
  // 11.4 (IndexedTriangleSet)
  {
    name: 'IndexedTriangleSet', kind: 'geometry', containerField: 'geometry', check, fields: [
      metadata, ...meshNodes, node('coord', 'coordinate'), ...meshFlags,
      entries('index'),
    ],
  },
  // 11.4 (TriangleSet)
  {
    name: 'TriangleSet', kind: 'geometry', containerField: 'geometry', check, fields: [
      metadata, ...meshNodes, node('coord', 'coordinate'), ...meshFlags,
    ],
  },
  // 15.4.2 Text: strings laid out in the node's XY plane, drawn as glyph outlines
  {
    name: 'Text', kind: 'geometry', containerField: 'geometry', check: checkText, fields: [
      metadata, node('fontStyle', 'fontStyle'), f('length', 'MFFloat', [], NON_NEGATIVE), f('maxExtent', 'SFFloat', 0, NON_NEGATIVE),
      f('solid', 'SFBool', false), f('string', 'MFString', []),
    ],
  },
  // 15.4.1 FontStyle
  {
    name: 'FontStyle', kind: 'fontStyle', containerField: 'fontStyle', fields: [
      metadata, f('family', 'MFString', ['SERIF']), f('horizontal', 'SFBool', true), f('justify', 'MFString', ['BEGIN']),
      f('language', 'SFString', ''), f('leftToRight', 'SFBool', true), f('size', 'SFFloat', 1, POSITIVE),
      f('spacing', 'SFFloat', 1, NON_NEGATIVE), f('style', 'SFString', 'PLAIN'), f('topToBottom', 'SFBool', true),
    ],
  },
  // 11.4.4, 11.4.6, 11.4.7: lines and points (their fogCoord and attrib fields take nodes not in this table)
  {
    name: 'IndexedLineSet', kind: 'geometry', containerField: 'geometry', check: checkStrokes, fields: [
      metadata, node('color', 'color'), node('coord', 'coordinate'),
      entries('colorIndex'), f('colorPerVertex', 'SFBool', true), entries('coordIndex'),
    ],
  },
  {
    name: 'LineSet', kind: 'geometry', containerField: 'geometry', check: checkStrokes, fields: [
      metadata, node('color', 'color'), node('coord', 'coordinate'), f('vertexCount', 'MFInt32', [], ANY),
    ],
  },
  {
    name: 'PointSet', kind: 'geometry', containerField: 'geometry', check: checkStrokes, fields: [
      metadata, node('color', 'color'), node('coord', 'coordinate'),
    ],
  },
  // 11.4 (Coordinate, Color, ColorRGBA, Normal)
  { name: 'Coordinate', kind: 'coordinate', containerField: 'coord', fields: [metadata, f('point', 'MFVec3f', [])] },
  { name: 'Color', kind: 'color', containerField: 'color', fields: [metadata, f('color', 'MFColor', [], UNIT)] },
  { name: 'ColorRGBA', kind: 'color', containerField: 'color', fields: [metadata, f('color', 'MFColorRGBA', [], UNIT)] },
  { name: 'Normal', kind: 'normal', containerField: 'normal', fields: [metadata, f('vector', 'MFVec3f', [], UNIT_VECTOR)] },
  // 13.3.7
  { name: 'Sphere', kind: 'geometry', containerField: 'geometry', fields: [metadata, f('radius', 'SFFloat', 1, POSITIVE), f('solid', 'SFBool', true)] },
  // 23.4.6
  {
    name: 'Viewpoint', kind: 'child', containerField: 'children', fields: [
      metadata,
      f('centerOfRotation', 'SFVec3f', [0, 0, 0]),
      f('description', 'SFString', ''),
      f('fieldOfView', 'SFFloat', 0.785398, { min: 0, max: Math.PI, minOpen: true, maxOpen: true }),
      f('jump', 'SFBool', true),
      f('orientation', 'SFRotation', [0, 0, 1, 0]),
      f('position', 'SFVec3f', [0, 0, 10]),
      f('retainUserOffsets', 'SFBool', false),
    ],
  },
  // 23.4.4
  {
    name: 'NavigationInfo', kind: 'child', containerField: 'children', fields: [
      metadata,
      f('avatarSize', 'MFFloat', [0.25, 1.6, 0.75], NON_NEGATIVE),
      f('headlight', 'SFBool', true),
      f('speed', 'SFFloat', 1, NON_NEGATIVE),
      f('transitionTime', 'SFTime', 1, NON_NEGATIVE),
      f('transitionType', 'MFString', ['LINEAR']),
      f('type', 'MFString', ['EXAMINE', 'ANY']),
      f('visibilityLimit', 'SFFloat', 0, NON_NEGATIVE),
    ],
  },
  // 24.4.1: the sky and ground bands (backdrop/sky.ts) and the panorama's six images (backdrop/panorama.ts)
  {
    name: 'Background', kind: 'child', containerField: 'children', check: checkBackgroundNode, fields: [
      metadata, f('skyColor', 'MFColor', [0, 0, 0], UNIT), f('skyAngle', 'MFFloat', [], { min: 0, max: 3.1416 }),
      f('groundColor', 'MFColor', [], UNIT), f('groundAngle', 'MFFloat', [], GROUND_ANGLE),
      f('transparency', 'SFFloat', 0, UNIT),
      ...['backUrl', 'bottomUrl', 'frontUrl', 'leftUrl', 'rightUrl', 'topUrl'].map((u) => f(u, 'MFString', [])),
    ],
  },
  // 24.4.1 (fogType: LINEAR or EXPONENTIAL; another value is read as LINEAR, with a warning)
  {
    name: 'Fog', kind: 'child', containerField: 'children', check: checkFogType, fields: [
      metadata, f('color', 'SFColor', [1, 1, 1], UNIT), f('fogType', 'SFString', 'LINEAR'),
      f('visibilityRange', 'SFFloat', 0, NON_NEGATIVE),
    ],
  },
  // 17.4.1
  {
    name: 'DirectionalLight', kind: 'child', containerField: 'children', fields: [
      metadata,
      f('ambientIntensity', 'SFFloat', 0, UNIT),
      f('color', 'SFColor', [1, 1, 1], UNIT),
      f('direction', 'SFVec3f', [0, 0, -1]),
      f('global', 'SFBool', false),
      f('intensity', 'SFFloat', 1, UNIT),
      f('on', 'SFBool', true),
    ],
  },
  // 17.4.3 (a point light is global by default, unlike a DirectionalLight)
  {
    name: 'PointLight', kind: 'child', containerField: 'children', fields: [
      metadata,
      f('ambientIntensity', 'SFFloat', 0, UNIT),
      f('attenuation', 'SFVec3f', [1, 0, 0], NON_NEGATIVE),
      f('color', 'SFColor', [1, 1, 1], UNIT),
      f('global', 'SFBool', true),
      f('intensity', 'SFFloat', 1, UNIT),
      f('location', 'SFVec3f', [0, 0, 0]),
      f('on', 'SFBool', true),
      f('radius', 'SFFloat', 100, NON_NEGATIVE),
    ],
  },
  // 17.4.4
  {
    name: 'SpotLight', kind: 'child', containerField: 'children', fields: [
      metadata,
      f('ambientIntensity', 'SFFloat', 0, UNIT),
      f('attenuation', 'SFVec3f', [1, 0, 0], NON_NEGATIVE),
      f('beamWidth', 'SFFloat', 1.570796, SPOT_ANGLE),
      f('color', 'SFColor', [1, 1, 1], UNIT),
      f('cutOffAngle', 'SFFloat', 0.785398, SPOT_ANGLE),
      f('direction', 'SFVec3f', [0, 0, -1]),
      f('global', 'SFBool', true),
      f('intensity', 'SFFloat', 1, UNIT),
      f('location', 'SFVec3f', [0, 0, 0]),
      f('on', 'SFBool', true),
      f('radius', 'SFFloat', 100, NON_NEGATIVE),
    ],
  },
  // 7.4.7
  { name: 'WorldInfo', kind: 'child', containerField: 'children', fields: [metadata, f('info', 'MFString', []), f('title', 'SFString', '')] },
  // sensors, interpolators and event utilities (./event-nodes.ts)
  ...EVENT_NODE_SPECS,
];

export const NODE_SPECS: ReadonlyMap<string, NodeSpec> = new Map(TABLE.map((s) => [s.name, s]));

const FIELD_INDEX = new Map<string, Map<string, FieldSpec>>(
  TABLE.map((s) => [s.name, new Map(s.fields.map((fs) => [fs.name, fs]))]),
);

export function fieldSpec(nodeType: string, field: string): FieldSpec | undefined {
  return FIELD_INDEX.get(nodeType)?.get(field);
}

/** Case-insensitive lookups, for authors who wrote `diffusecolor` or `<transform>`. */
const NODE_LOWER = new Map(TABLE.map((s) => [s.name.toLowerCase(), s.name]));
export function nodeNameIgnoringCase(name: string): string | undefined {
  return NODE_LOWER.get(name.toLowerCase());
}
export function fieldNameIgnoringCase(nodeType: string, field: string): string | undefined {
  const fields = FIELD_INDEX.get(nodeType);
  if (!fields) return undefined;
  const lower = field.toLowerCase();
  for (const name of fields.keys()) if (name.toLowerCase() === lower) return name;
  return undefined;
}

/**
 * Every other node type of ISO/IEC 19775-1: X3D 4.0's (x3d4-nodes.ts,
 * which holds the 3.3 nodes too), and EnvironmentLight of 4.1. A name on
 * this list is a real X3D node that x3d-svg does not draw yet; a name on
 * neither list is a typing error or a foreign element.
 */
export const OTHER_X3D_NODES: ReadonlySet<string> = new Set(
  [...Object.keys(X3D4_NODES), 'EnvironmentLight'].filter((name) => !TABLE.some((spec) => spec.name === name)),
);

/** What a node holds besides its fields, set when it is made: an Inline's loaded scene (x3d/inlines.ts). */
export function internalFields(n: Record<string, unknown>): void {
  if (n.nodeType === 'Inline') {
    n.scene = null;
    n.source = null;
  } else if (n.nodeType === 'Extrusion') {
    // what the mesh code asks of every mesh node, which an Extrusion does not have
    n.color = null;
    n.normal = null;
    n.texCoord = null;
    n.colorPerVertex = true;
    n.normalPerVertex = true;
  }
}

/** X3D statements that are not nodes (clause 4.4 and the XML encoding). */
export const STATEMENTS: ReadonlySet<string> = new Set([
  'ROUTE', 'ProtoDeclare', 'ExternProtoDeclare', 'ProtoInterface', 'ProtoBody', 'IS', 'connect',
  'field', 'fieldValue',
]);
