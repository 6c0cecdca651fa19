/**
 * The typed scene graph `parseX3D` returns. Field names and meanings are the
 * spec's; vectors are plain number arrays so a graph is plain data that
 * serializes to JSON (which is how the two XML front ends are compared).
 * A USE is the very same object as its DEF.
 */

export type Vec3 = [number, number, number];
/** Axis x y z and angle in radians. */
export type Rotation = [number, number, number, number];

export interface NodeBase {
  readonly nodeType: string;
  DEF?: string;
  /** Where the node's element starts in the source; 0 when unknown. */
  line: number;
  column: number;
}

/** What every grouping node has (X3DGroupingNode and X3DBoundedObject, 10.3; visible and bboxDisplay since X3D 4.0). */
interface Grouping extends NodeBase {
  children: ChildNode[];
  bboxCenter: Vec3;
  bboxSize: Vec3;
  /** X3D 4.0: whether the children are drawn. */
  visible: boolean;
  bboxDisplay: boolean;
}
export interface GroupNode extends Grouping {
  nodeType: 'Group';
}
/** 10.4.2: a Group whose contents never change (drawn as a Group). */
export interface StaticGroupNode extends Grouping {
  nodeType: 'StaticGroup';
}
/** 10.4.3: draws only the child whichChoice names (none for −1 or out of range). */
export interface SwitchNode extends Grouping {
  nodeType: 'Switch';
  whichChoice: number;
}
/** 23.4.2: a Group for collision detection; its proxy stands in for the children in collisions and is never drawn. */
export interface CollisionNode extends Grouping {
  nodeType: 'Collision';
  enabled: boolean;
  proxy: ChildNode | null;
}
/**
 * 23.4.3: draws one child, chosen by the viewer's distance from center
 * (in the LOD's coordinates) against range: child i between range[i − 1]
 * and range[i]. X3D 3.0 files may name the children `level`.
 */
export interface LODNode extends Grouping {
  nodeType: 'LOD';
  center: Vec3;
  range: number[];
  forceTransitions: boolean;
  level: ChildNode[];
}
/**
 * 10.4.1 (Navigation component, 23.4.1): turns its coordinate system every
 * frame so that its local Z axis points at the viewer — about
 * axisOfRotation, or (0 0 0) wholly, its Y axis then along the viewer's up.
 */
export interface BillboardNode extends Grouping {
  nodeType: 'Billboard';
  axisOfRotation: Vec3;
}
/**
 * 9.4.2: the scene of another file, drawn here. `scene` is that file's
 * scene once it is loaded (x3d/inlines.ts; null before, or with load
 * false); its DEF names stay its own.
 */
export interface InlineNode extends NodeBase {
  nodeType: 'Inline';
  url: string[];
  load: boolean;
  bboxCenter: Vec3;
  bboxSize: Vec3;
  visible: boolean;
  bboxDisplay: boolean;
  /** X3D 4.0: lights in the inlined scene light the whole world. */
  global: boolean;
  scene: X3DScene | null;
  /** The url the scene was read from (absolute), once loaded. */
  source: string | null;
}
/** 9.4.1: its children are a link to url. */
export interface AnchorNode extends Grouping {
  nodeType: 'Anchor';
  url: string[];
  description: string;
  parameter: string[];
  load: boolean;
  autoRefresh: number;
  autoRefreshTimeLimit: number;
}

export interface TransformNode extends Grouping {
  nodeType: 'Transform';
  center: Vec3;
  rotation: Rotation;
  scale: Vec3;
  scaleOrientation: Rotation;
  translation: Vec3;
}

export interface ShapeNode extends NodeBase {
  nodeType: 'Shape';
  appearance: AppearanceNode | null;
  geometry: GeometryNode | null;
  bboxCenter: Vec3;
  bboxSize: Vec3;
}

export interface AppearanceNode extends NodeBase {
  nodeType: 'Appearance';
  fillProperties: FillPropertiesNode | null;
  lineProperties: LinePropertiesNode | null;
  material: MaterialNode | null;
  /** X3D 4 (12.4.6): the size of a PointSet's dots. */
  pointProperties: PointPropertiesNode | null;
  /** 18.4: the image over the shape's faces. */
  texture: TextureNode | null;
  textureTransform: TextureTransformNode | null;
}

/** ImageTexture (18.4.1): the first of its urls that loads. */
export interface ImageTextureNode extends NodeBase {
  nodeType: 'ImageTexture';
  url: string[];
  repeatS: boolean;
  repeatT: boolean;
}

/** PixelTexture (18.4.4): an image given pixel by pixel (SFImage: width, height, components, pixels bottom row first). */
export interface PixelTextureNode extends NodeBase {
  nodeType: 'PixelTexture';
  image: number[];
  repeatS: boolean;
  repeatT: boolean;
}

export type TextureNode = ImageTextureNode | PixelTextureNode;

/** TextureTransform (18.4.9): a 2D transform of the texture coordinates, about `center`. */
export interface TextureTransformNode extends NodeBase {
  nodeType: 'TextureTransform';
  center: [number, number];
  rotation: number;
  scale: [number, number];
  translation: [number, number];
}

/** TextureCoordinate (18.4.8): s t pairs, flat. */
export interface TextureCoordinateNode extends NodeBase {
  nodeType: 'TextureCoordinate';
  point: number[];
}

/** 12.4.2: how polygons are filled — plainly, hatched over, or both, or neither. */
export interface FillPropertiesNode extends NodeBase {
  nodeType: 'FillProperties';
  filled: boolean;
  hatchColor: Vec3;
  hatched: boolean;
  /** A hatch pattern of the International Register of Graphical Items: 1 horizontal, 2 vertical, 3 and 4 diagonal, 5 and 6 crosshatch. */
  hatchStyle: number;
}

/** 12.4.3: the look of line geometry (and, in the pen-and-ink style, of a shape's outlines). */
export interface LinePropertiesNode extends NodeBase {
  nodeType: 'LineProperties';
  applied: boolean;
  /** A line type of the International Register of Graphical Items: 1 solid, 2 dashed, 3 dotted, 4 dash-dot, 5 dash-dot-dot. */
  linetype: number;
  /** Line width over the thinnest line the browser draws; 0 or less is the thinnest. */
  linewidthScaleFactor: number;
}

/**
 * 12.4.6 (X3D 4): a PointSet's dot size in pixels, scaleFactor over
 * attenuation[0] + attenuation[1]·r + attenuation[2]·r² at distance r from
 * the viewer, clamped to [minValue, maxValue].
 */
export interface PointPropertiesNode extends NodeBase {
  nodeType: 'PointProperties';
  attenuation: Vec3;
  pointSizeMaxValue: number;
  pointSizeMinValue: number;
  pointSizeScaleFactor: number;
}

export interface MaterialNode extends NodeBase {
  nodeType: 'Material';
  ambientIntensity: number;
  diffuseColor: Vec3;
  emissiveColor: Vec3;
  shininess: number;
  specularColor: Vec3;
  transparency: number;
}

export interface BoxNode extends NodeBase {
  nodeType: 'Box';
  size: Vec3;
  solid: boolean;
}

export interface ConeNode extends NodeBase {
  nodeType: 'Cone';
  bottom: boolean;
  bottomRadius: number;
  height: number;
  side: boolean;
  solid: boolean;
}

export interface CylinderNode extends NodeBase {
  nodeType: 'Cylinder';
  bottom: boolean;
  height: number;
  radius: number;
  side: boolean;
  solid: boolean;
  top: boolean;
}

export interface SphereNode extends NodeBase {
  nodeType: 'Sphere';
  radius: number;
  solid: boolean;
}

export interface ViewpointNode extends NodeBase {
  nodeType: 'Viewpoint';
  centerOfRotation: Vec3;
  description: string;
  fieldOfView: number;
  jump: boolean;
  orientation: Rotation;
  position: Vec3;
  retainUserOffsets: boolean;
}

export interface NavigationInfoNode extends NodeBase {
  nodeType: 'NavigationInfo';
  avatarSize: number[];
  headlight: boolean;
  speed: number;
  transitionTime: number;
  transitionType: string[];
  type: string[];
  visibilityLimit: number;
}

/**
 * 24.4.1: the sky and ground round the viewer, behind everything. The
 * colours run with the angle from the zenith (sky) and from the nadir
 * (ground); its image urls need textures.
 */
export interface BackgroundNode extends NodeBase {
  nodeType: 'Background';
  skyColor: number[];
  skyAngle: number[];
  groundColor: number[];
  groundAngle: number[];
  transparency: number;
  backUrl: string[];
  bottomUrl: string[];
  frontUrl: string[];
  leftUrl: string[];
  rightUrl: string[];
  topUrl: string[];
}

/**
 * 24.4.1: colour blended in with distance from the viewer, measured in the
 * Fog's own coordinates; visibilityRange 0 is no fog.
 */
export interface FogNode extends NodeBase {
  nodeType: 'Fog';
  color: Vec3;
  fogType: 'LINEAR' | 'EXPONENTIAL';
  visibilityRange: number;
}

export interface DirectionalLightNode extends NodeBase {
  nodeType: 'DirectionalLight';
  ambientIntensity: number;
  color: Vec3;
  direction: Vec3;
  global: boolean;
  intensity: number;
  on: boolean;
}

/** 17.4.3: light radiating from a point in all directions, fading with distance. */
export interface PointLightNode extends NodeBase {
  nodeType: 'PointLight';
  ambientIntensity: number;
  /** a₁ a₂ a₃ of the attenuation 1 / max(a₁ + a₂·d + a₃·d², 1) (17.2.2.4). */
  attenuation: Vec3;
  color: Vec3;
  global: boolean;
  intensity: number;
  location: Vec3;
  on: boolean;
  /** Farthest distance the light reaches. */
  radius: number;
}

/** 17.4.4: a point light limited to a cone around `direction`. */
export interface SpotLightNode extends NodeBase {
  nodeType: 'SpotLight';
  ambientIntensity: number;
  attenuation: Vec3;
  /** Half-angle of the cone of full intensity, radians. */
  beamWidth: number;
  color: Vec3;
  /** Half-angle of the cone outside which the light does not reach, radians. */
  cutOffAngle: number;
  direction: Vec3;
  global: boolean;
  intensity: number;
  location: Vec3;
  on: boolean;
  radius: number;
}

export type LightNode = DirectionalLightNode | PointLightNode | SpotLightNode;

export interface WorldInfoNode extends NodeBase {
  nodeType: 'WorldInfo';
  info: string[];
  title: string;
}

/** Coordinate (11.4): points as x y z triples, flat. */
export interface CoordinateNode extends NodeBase {
  nodeType: 'Coordinate';
  point: number[];
}

/** Color (11.4): r g b triples, flat, each in [0, 1]. */
export interface ColorNode extends NodeBase {
  nodeType: 'Color';
  color: number[];
}

/** ColorRGBA (11.4): r g b a quadruples, flat; the alpha is read but not drawn. */
export interface ColorRGBANode extends NodeBase {
  nodeType: 'ColorRGBA';
  color: number[];
}

/** Normal (11.4): vectors as x y z triples, flat. */
export interface NormalNode extends NodeBase {
  nodeType: 'Normal';
  vector: number[];
}

/** Fields every mesh geometry node has (11.2.3, 13.2). */
interface MeshFields {
  color: ColorNode | ColorRGBANode | null;
  normal: NormalNode | null;
  texCoord: TextureCoordinateNode | null;
  ccw: boolean;
  colorPerVertex: boolean;
  normalPerVertex: boolean;
  solid: boolean;
}

/** IndexedFaceSet (13.3.6): polygons as runs of coordIndex ended by −1. */
export interface IndexedFaceSetNode extends NodeBase, MeshFields {
  nodeType: 'IndexedFaceSet';
  coord: CoordinateNode | null;
  colorIndex: number[];
  convex: boolean;
  coordIndex: number[];
  creaseAngle: number;
  normalIndex: number[];
  texCoordIndex: number[];
}

/**
 * Extrusion (13.3.5): a cross-section swept along a spine, scaled and
 * turned at each spine point, drawn as the IndexedFaceSet x3d/extrusion.ts
 * makes of it. It has no colour or normal nodes: those members are always
 * null (and its normals per vertex, within creaseAngle).
 */
export interface ExtrusionNode extends NodeBase {
  nodeType: 'Extrusion';
  beginCap: boolean;
  endCap: boolean;
  ccw: boolean;
  convex: boolean;
  creaseAngle: number;
  /** x z pairs. */
  crossSection: number[];
  /** Axis-angle quadruples, one per spine point (or one for all). */
  orientation: number[];
  /** x z pairs, one per spine point (or one for all). */
  scale: number[];
  solid: boolean;
  /** x y z triples. */
  spine: number[];
  color: null;
  normal: null;
  texCoord: null;
  colorPerVertex: true;
  normalPerVertex: true;
}

/** IndexedTriangleSet (11.4): triangles as index triples. */
export interface IndexedTriangleSetNode extends NodeBase, MeshFields {
  nodeType: 'IndexedTriangleSet';
  coord: CoordinateNode | null;
  index: number[];
}

/** TriangleSet (11.4): each three consecutive points are a triangle. */
export interface TriangleSetNode extends NodeBase, MeshFields {
  nodeType: 'TriangleSet';
  coord: CoordinateNode | null;
}

/** ElevationGrid (13.3.4): heights over a regular grid in the XZ plane. */
export interface ElevationGridNode extends NodeBase, MeshFields {
  nodeType: 'ElevationGrid';
  creaseAngle: number;
  height: number[];
  xDimension: number;
  xSpacing: number;
  zDimension: number;
  zSpacing: number;
}

export type PrimitiveNode = BoxNode | ConeNode | CylinderNode | SphereNode;
export type MeshGeometryNode = IndexedFaceSetNode | IndexedTriangleSetNode | TriangleSetNode | ElevationGridNode | ExtrusionNode;
/** 11.4.4 IndexedLineSet: polylines through coord's points, split at −1 in coordIndex. */
export interface IndexedLineSetNode extends NodeBase {
  nodeType: 'IndexedLineSet';
  color: ColorNode | ColorRGBANode | null;
  coord: CoordinateNode | null;
  colorIndex: number[];
  colorPerVertex: boolean;
  coordIndex: number[];
}

/** 11.4.6 LineSet: polylines of vertexCount[i] consecutive points each. */
export interface LineSetNode extends NodeBase {
  nodeType: 'LineSet';
  color: ColorNode | ColorRGBANode | null;
  coord: CoordinateNode | null;
  vertexCount: number[];
}

/** 11.4.7 PointSet: a dot at each of coord's points. */
export interface PointSetNode extends NodeBase {
  nodeType: 'PointSet';
  color: ColorNode | ColorRGBANode | null;
  coord: CoordinateNode | null;
}

/** 15.4.1: the font, size and layout of a Text node's strings. */
export interface FontStyleNode extends NodeBase {
  nodeType: 'FontStyle';
  /** SERIF, SANS, TYPEWRITER or a named family, the first one known wins. */
  family: string[];
  horizontal: boolean;
  /** Major then minor alignment: FIRST, BEGIN, MIDDLE or END. */
  justify: string[];
  language: string;
  leftToRight: boolean;
  size: number;
  spacing: number;
  /** PLAIN, BOLD, ITALIC or BOLDITALIC. */
  style: string;
  topToBottom: boolean;
}

/** 15.4.2: strings in the node's XY plane (baseline along +X, up +Y), drawn as filled glyph outlines. */
export interface TextNode extends NodeBase {
  nodeType: 'Text';
  fontStyle: FontStyleNode | null;
  length: number[];
  maxExtent: number;
  solid: boolean;
  string: string[];
}

/** Geometry drawn as strokes and dots, unlit (11.4.4, 11.4.6, 11.4.7). */
export type StrokeGeometryNode = IndexedLineSetNode | LineSetNode | PointSetNode;
export type GeometryNode = PrimitiveNode | MeshGeometryNode | StrokeGeometryNode | TextNode;
/** Nodes that feed a mesh geometry node its per-vertex data. */
export type VertexDataNode = CoordinateNode | ColorNode | ColorRGBANode | NormalNode | TextureCoordinateNode;
export type GroupingNode = GroupNode | TransformNode | StaticGroupNode | SwitchNode | CollisionNode | AnchorNode | LODNode | BillboardNode;
/** The nodes that make and pass on events (x3d/event-nodes.ts lists them and their fields; src/animate/ runs them). */
export type EventNodeType =
  | 'TimeSensor' | 'ColorInterpolator' | 'CoordinateInterpolator' | 'CoordinateInterpolator2D' | 'NormalInterpolator'
  | 'OrientationInterpolator' | 'PositionInterpolator' | 'PositionInterpolator2D' | 'ScalarInterpolator' | 'EaseInEaseOut'
  | 'SplinePositionInterpolator' | 'SplinePositionInterpolator2D' | 'SplineScalarInterpolator'
  | 'BooleanFilter' | 'BooleanSequencer' | 'BooleanToggle' | 'BooleanTrigger' | 'IntegerSequencer' | 'IntegerTrigger' | 'TimeTrigger'
  | 'TouchSensor' | 'PlaneSensor' | 'CylinderSensor' | 'SphereSensor' | 'KeySensor' | 'StringSensor' | 'ProximitySensor' | 'VisibilitySensor';
/** Its fields are the table's (read by name in src/animate/). */
export interface EventNode extends NodeBase {
  nodeType: EventNodeType;
}

export type ChildNode =
  | GroupingNode | InlineNode | ShapeNode | ViewpointNode | NavigationInfoNode | FogNode | BackgroundNode
  | DirectionalLightNode | PointLightNode | SpotLightNode | WorldInfoNode | EventNode;
export type X3DNode =
  | ChildNode | AppearanceNode | MaterialNode | FillPropertiesNode | LinePropertiesNode | PointPropertiesNode | FontStyleNode | GeometryNode | VertexDataNode
  | TextureNode | TextureTransformNode;

export type WarningCode =
  | 'unknown-node'        // not an X3D node at all
  | 'unsupported-node'    // an X3D node x3d-svg does not draw yet
  | 'misplaced-node'      // a node where its parent has no field for it
  | 'node-name-case'      // <transform> read as <Transform>
  | 'unknown-field'
  | 'unsupported-field'   // a real field whose effect is not drawn yet
  | 'unsupported-value'   // a value the spec allows that is drawn as another (a hatchStyle of the browser's choosing)
  | 'field-name-case'
  | 'bad-value'
  | 'unsafe-url'          // an Anchor url of a scheme that is never followed (javascript:, data: …)
  | 'inline-failed'       // an Inline none of whose urls could be read
  | 'image-failed'        // no url of a texture image could be read: its shapes are drawn untextured
  | 'unknown-import'      // an IMPORT or EXPORT naming what is not there
  | 'out-of-range'
  | 'duplicate-def'
  | 'costly-faces'        // faces of so many corners that cutting them all exactly costs too much: some are fanned
  | 'unknown-proto'       // a ProtoInstance naming no prototype declared before it
  | 'no-header'           // a ClassicVRML or VRML97 file without its first line, read as such by its name
  | 'bad-route'           // a ROUTE whose ends are not there, or whose fields cannot be joined
  | 'more-warnings'       // the file gave more warnings than are kept (parse.ts, MAX_WARNINGS): how many more
  | 'unknown-use'
  | 'use-cycle'
  | 'bad-index'           // an index outside its list, or an index list too short
  | 'degenerate-face'     // a face with fewer than three distinct corners or no area
  | 'bad-count';          // a list whose length does not fit (heights, triangle corners)

export interface X3DWarning {
  readonly code: WarningCode;
  readonly message: string;
  /** Node type the warning is about (for unsupported-node: the unsupported type). */
  readonly node: string;
  readonly field?: string;
  readonly line: number;
  readonly column: number;
  /** For unsupported-node: how many such nodes the file has (reported once per type). */
  count?: number;
  /** The file the warning is about, when it is an inlined one (not the scene's own). */
  file?: string;
}

export interface X3DScene {
  readonly profile: string;
  readonly version: string;
  /** `<meta name content>` pairs from `<head>`. */
  readonly meta: Record<string, string>;
  /** The Scene's root nodes. */
  readonly children: ChildNode[];
  readonly warnings: X3DWarning[];
  /** The source name given to parseX3D, used in messages. */
  readonly file?: string;
  /** Elements the document holds (counted against maxElements across Inlines). */
  readonly elements?: number;
  /** The urls (as written) of EXTERNPROTO files its instances needed and that were not read (ParseOptions.externProtos). */
  readonly externProtos?: readonly string[];
  /** The encoding the document was read from. */
  readonly encoding?: 'xml' | 'classic' | 'json';
  /** EXPORT statements: the name each exports AS, and the node it names. */
  readonly exports?: ReadonlyMap<string, X3DNode>;
  /** IMPORT statements: the Inline (by DEF), the name it exports, the local name. */
  readonly imports?: readonly ImportStatement[];
  /** ROUTE statements whose ends name nodes of the file, in file order (4.4.8.2). */
  readonly routes?: readonly Route[];
}

/** <ROUTE fromNode fromField toNode toField> with its ends found: events of one field go on to another. */
export interface Route {
  readonly fromNode: X3DNode;
  readonly fromField: string;
  readonly toNode: X3DNode;
  readonly toField: string;
  readonly line: number;
  readonly column: number;
}

/** <IMPORT inlineDEF importedDEF AS> (4.4.6): a node exported by an Inline's file, under a local name. */
export interface ImportStatement {
  readonly inline: string;
  readonly name: string;
  readonly as: string;
  readonly line: number;
  readonly column: number;
  /** The node, once the Inline's file is loaded and exports it. */
  node: X3DNode | null;
}
