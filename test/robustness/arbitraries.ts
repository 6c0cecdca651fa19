// Random scene graphs and cameras for the property tests, as fast-check
// arbitraries (so a failure shrinks to a small case), written out as X3D.
//
// `wild` cases go to the numeric extremes the renderer must survive: scales
// from 1e-9 to 1e9 (and 0 and negative), scaleOrientation, coordinates from
// 1e-12 to 1e12, cameras anywhere — inside objects, on them, far away,
// looking straight up or down or along an axis, so faces are seen edge-on.
// `tame` cases stay within a range where two renderings of the same picture
// by different arithmetic (rotated, scaled) may be compared pixel by pixel.
import fc from 'fast-check';
import * as quat from '../../src/math/quat.js';

export type Vec3 = [number, number, number];

export interface ShapeCase {
  kind: 'shape';
  geometry: 'Box' | 'Sphere' | 'Cone' | 'Cylinder' | 'IndexedFaceSet';
  size: number;
  color: Vec3;
}

export interface TransformCase {
  kind: 'transform';
  translation: Vec3;
  rotation: [number, number, number, number];
  scale: Vec3;
  scaleOrientation: [number, number, number, number];
  children: NodeCase[];
}

export type NodeCase = ShapeCase | TransformCase;

export interface CameraCase {
  position: Vec3;
  look: Vec3;
  up: Vec3;
  fieldOfView: number;
}

export interface SceneCase {
  nodes: NodeCase[];
  camera: CameraCase;
  light: Vec3 | null;
}

const unit = fc.double({ min: -1, max: 1, noNaN: true });
const axis = fc.tuple(unit, unit, unit).map(([x, y, z]): Vec3 => (Math.hypot(x, y, z) < 1e-3 ? [0, 1, 0] : [x, y, z]));
const angle = fc.double({ min: -7, max: 7, noNaN: true });
const rotation = fc.tuple(axis, angle).map(([a, t]): [number, number, number, number] => [...a, t]);
const color = fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }),
  fc.double({ min: 0, max: 1, noNaN: true }));

/** ±10^e for e in [lo, hi], or 0 with some weight. */
const magnitude = (lo: number, hi: number, zero = false): fc.Arbitrary<number> => {
  const m = fc.tuple(fc.boolean(), fc.double({ min: lo, max: hi, noNaN: true })).map(([neg, e]) => (neg ? -1 : 1) * 10 ** e);
  return zero ? fc.oneof({ weight: 8, arbitrary: m }, { weight: 1, arbitrary: fc.constant(0) }) : m;
};

const geometry = fc.constantFrom('Box', 'Sphere', 'Cone', 'Cylinder', 'IndexedFaceSet') as fc.Arbitrary<ShapeCase['geometry']>;

function nodes(wild: boolean): fc.Arbitrary<NodeCase[]> {
  const shape: fc.Arbitrary<ShapeCase> = fc.record({
    kind: fc.constant('shape' as const),
    geometry,
    size: wild ? magnitude(-12, 12).map(Math.abs) : fc.double({ min: 0.3, max: 2, noNaN: true }),
    color,
  });
  const scale: fc.Arbitrary<Vec3> = wild
    ? fc.tuple(magnitude(-9, 9, true), magnitude(-9, 9, true), magnitude(-9, 9, true))
    : fc.tuple(fc.double({ min: 0.5, max: 2, noNaN: true }), fc.double({ min: 0.5, max: 2, noNaN: true }), fc.double({ min: 0.5, max: 2, noNaN: true }));
  const translation: fc.Arbitrary<Vec3> = wild
    ? fc.tuple(magnitude(-12, 12, true), magnitude(-12, 12, true), magnitude(-12, 12, true))
    : fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }));
  // at most two levels of transforms and three nodes a level: up to 12 shapes, enough to stack and
  // intersect, and small enough that a failing case shrinks in seconds
  const tree = fc.letrec<{ node: NodeCase; list: NodeCase[] }>((tie) => ({
    node: fc.oneof({ maxDepth: 2, depthIdentifier: 'tree', withCrossShrink: true },
      shape,
      fc.record({
        kind: fc.constant('transform' as const),
        translation, rotation, scale,
        scaleOrientation: wild ? rotation : fc.constant([0, 0, 1, 0] as [number, number, number, number]),
        children: tie('list') as fc.Arbitrary<NodeCase[]>,
      })),
    list: fc.array(tie('node') as fc.Arbitrary<NodeCase>, { minLength: 1, maxLength: 3 }),
  }));
  return tree.list;
}

function camera(wild: boolean): fc.Arbitrary<CameraCase> {
  const direction = fc.oneof(
    axis,
    // straight up or down, and along the other axes: faces edge-on, no gimbal flip
    fc.constantFrom<Vec3>([0, 1, 0], [0, -1, 0], [1, 0, 0], [-1, 0, 0], [0, 0, 1], [0, 0, -1]),
  );
  const position: fc.Arbitrary<Vec3> = wild
    ? fc.tuple(magnitude(-12, 12, true), magnitude(-12, 12, true), magnitude(-12, 12, true))
    // tame: among the objects (possibly inside one) up to well outside them
    : fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: 0, max: 1, noNaN: true })).map(([x, y, d]): Vec3 => [x * 3, y * 3, 0.5 + d * 14]);
  return fc.record({
    position,
    // tame cameras mostly look towards the objects, sometimes anywhere
    look: wild ? direction : fc.oneof({ weight: 3, arbitrary: fc.constant<Vec3>([0, 0, -1]) }, { weight: 1, arbitrary: direction }),
    up: fc.constantFrom<Vec3>([0, 1, 0], [0, 0, 1], [1, 0, 0]),
    fieldOfView: wild ? fc.double({ min: 0.01, max: 3.1, noNaN: true }) : fc.double({ min: 0.5, max: 1.2, noNaN: true }),
  });
}

export const wildScene: fc.Arbitrary<SceneCase> = fc.record({ nodes: nodes(true), camera: camera(true), light: fc.option(axis) });
export const tameScene: fc.Arbitrary<SceneCase> = fc.record({ nodes: nodes(false), camera: camera(false), light: fc.option(axis) });

const n = (v: number): string => (Object.is(v, -0) ? '0' : String(v));
const v3 = (v: readonly number[]): string => v.map(n).join(' ');

function geometryText(s: ShapeCase): string {
  const d = n(s.size);
  switch (s.geometry) {
    case 'Box': return `<Box size="${d} ${n(s.size * 0.7)} ${n(s.size * 1.3)}"/>`;
    case 'Sphere': return `<Sphere radius="${d}"/>`;
    case 'Cone': return `<Cone bottomRadius="${d}" height="${n(s.size * 2)}"/>`;
    case 'Cylinder': return `<Cylinder radius="${d}" height="${n(s.size * 1.5)}"/>`;
    case 'IndexedFaceSet': {
      // a tetrahedron-like solid, its faces given both ways round
      const p = [[0, s.size, 0], [-s.size, -s.size, s.size], [s.size, -s.size, s.size], [0, -s.size, -s.size]].map(v3).join(', ');
      return `<IndexedFaceSet solid="false" coordIndex="0 1 2 -1 0 2 3 -1 0 3 1 -1 1 3 2 -1"><Coordinate point="${p}"/></IndexedFaceSet>`;
    }
  }
}

function nodeText(node: NodeCase): string {
  if (node.kind === 'shape') {
    return `<Shape><Appearance><Material diffuseColor="${v3(node.color)}"/></Appearance>${geometryText(node)}</Shape>`;
  }
  return `<Transform translation="${v3(node.translation)}" rotation="${v3(node.rotation)}" scale="${v3(node.scale)}" `
    + `scaleOrientation="${v3(node.scaleOrientation)}">${node.children.map(nodeText).join('')}</Transform>`;
}

const _q = quat.create();
const _a = new Float64Array(4);

/** The camera as a Viewpoint: its orientation from the look and up directions. */
export function viewpointText(c: CameraCase, extra = ''): string {
  quat.lookRotation(_q, c.look[0], c.look[1], c.look[2], c.up[0], c.up[1], c.up[2]);
  quat.toAxisAngle(_a, _q);
  return `<Viewpoint position="${v3(c.position)}" orientation="${v3([..._a])}" fieldOfView="${n(c.fieldOfView)}" ${extra}/>`;
}

/**
 * The case as an X3D document; `wrap` puts scene and Viewpoint inside one
 * more Transform (for the invariance properties), `avatar` sets the near plane.
 */
export function sceneText(s: SceneCase, options: { wrap?: string; avatar?: number } = {}): string {
  const light = s.light ? `<DirectionalLight direction="${v3(s.light)}" intensity="0.8"/>` : '';
  const nav = `<NavigationInfo avatarSize="${n(options.avatar ?? 0.25)} 1.6 0.75"/>`;
  const body = viewpointText(s.camera) + light + s.nodes.map(nodeText).join('');
  return `<X3D><Scene>${nav}${options.wrap ? `<Transform ${options.wrap}>${body}</Transform>` : body}</Scene></X3D>`;
}

/** Counts of the case's shapes, for reports. */
export function shapeCount(nodes: NodeCase[]): number {
  return nodes.reduce((k, c) => k + (c.kind === 'shape' ? 1 : shapeCount(c.children)), 0);
}
