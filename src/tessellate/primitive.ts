/**
 * Primitive and its four kinds — Box, Cone, Cylinder, Sphere — as the SVG
 * translator this project grew from had them ('seed' in options.ts), for
 * code that wants to inspect geometry: each wraps an X3D geometry node and
 * hands out its polygons at a chosen tessellation. The renderer itself never goes through these
 * objects; it reads the cached unit meshes' typed arrays directly.
 */

import { createNode } from '../x3d/create.js';
import type { BoxNode, ConeNode, CylinderNode, PrimitiveNode, SphereNode } from '../x3d/graph.js';
import { MeshBuilder, type Mesh } from '../geometry/mesh.js';
import { Polygon } from '../geometry/polygon.js';
import { SEED_ROUND, SEED_SPHERE } from './detail.js';
import { unitMesh, unitScale, type Detail } from './unit-meshes.js';

/** 'seed' (a cone 32 polygons, a sphere 64) or segments around the axis. */
export type PrimitiveDetail = 'seed' | { segments: number; rings?: number; fan?: boolean };

const DEFAULT_DETAIL: PrimitiveDetail = { segments: 24 };
/** A box has no segments: one quad a face. */
const BOX_DETAIL: Detail = { segments: 4, rings: 2, fan: false };

/** The node's unit mesh at a detail, carried to the node's size. */
function sized(node: PrimitiveNode, d: Detail): Mesh {
  const k = unitScale(new Float64Array(3), node);
  return scaled(unitMesh(node, d), k[0]!, k[1]!, k[2]!);
}

/** Scales a unit mesh by (sx, sy, sz), keeping normals perpendicular to the surface. */
function scaled(unit: Mesh, sx: number, sy: number, sz: number): Mesh {
  const b = new MeshBuilder();
  const p = unit.positions, n = unit.normals;
  for (let v = 0; v < unit.vertexCount; v++) {
    b.vertex(p[v * 3]! * sx, p[v * 3 + 1]! * sy, p[v * 3 + 2]! * sz, n[v * 3]! / sx, n[v * 3 + 1]! / sy, n[v * 3 + 2]! / sz);
  }
  const fn = unit.faceNormals;
  for (let f = 0; f < unit.faceCount; f++) {
    const corners: number[] = [];
    for (let k = unit.faceStart[f]!; k < unit.faceStart[f + 1]!; k++) corners.push(unit.indices[k]!);
    b.face(corners, fn[f * 3]! / sx, fn[f * 3 + 1]! / sy, fn[f * 3 + 2]! / sz);
  }
  return b.build({ convex: true }); // a scaled primitive is still convex
}

function detail(d: PrimitiveDetail, kind: 'sphere' | 'round'): Detail {
  if (d === 'seed') return kind === 'sphere' ? SEED_SPHERE : SEED_ROUND;
  const n = Math.max(3, Math.floor(d.segments));
  return { segments: n, rings: Math.max(2, Math.floor(d.rings ?? n / 2)), fan: d.fan ?? false };
}

export abstract class Primitive {
  abstract readonly node: PrimitiveNode;

  /** The primitive's mesh at its real size. */
  abstract mesh(detail?: PrimitiveDetail): Mesh;

  polygons(detail: PrimitiveDetail = DEFAULT_DETAIL): Polygon[] {
    const m = this.mesh(detail);
    const out: Polygon[] = [];
    for (let f = 0; f < m.faceCount; f++) out.push(new Polygon(m, f));
    return out;
  }

  polygonCount(detail: PrimitiveDetail = DEFAULT_DETAIL): number {
    return this.mesh(detail).faceCount;
  }

  get solid(): boolean {
    return this.node.solid;
  }

  /** The matching Primitive for a geometry node (shares the node). */
  static of(node: PrimitiveNode): Primitive {
    switch (node.nodeType) {
      case 'Box': return new Box(node);
      case 'Cone': return new Cone(node);
      case 'Cylinder': return new Cylinder(node);
      case 'Sphere': return new Sphere(node);
    }
  }
}

function nodeOf<T extends PrimitiveNode>(type: T['nodeType'], init: Partial<T> | T | undefined): T {
  if (init && (init as T).nodeType === type) return init as T;
  return createNode<T>(type, (init ?? {}) as Record<string, unknown>);
}

export class Box extends Primitive {
  readonly node: BoxNode;
  constructor(init?: Partial<Omit<BoxNode, 'nodeType'>> | BoxNode) {
    super();
    this.node = nodeOf<BoxNode>('Box', init as Partial<BoxNode>);
  }
  mesh(): Mesh {
    return sized(this.node, BOX_DETAIL);
  }
}

export class Sphere extends Primitive {
  readonly node: SphereNode;
  constructor(init?: Partial<Omit<SphereNode, 'nodeType'>> | SphereNode) {
    super();
    this.node = nodeOf<SphereNode>('Sphere', init as Partial<SphereNode>);
  }
  mesh(d: PrimitiveDetail = DEFAULT_DETAIL): Mesh {
    return sized(this.node, detail(d, 'sphere'));
  }
}

export class Cylinder extends Primitive {
  readonly node: CylinderNode;
  constructor(init?: Partial<Omit<CylinderNode, 'nodeType'>> | CylinderNode) {
    super();
    this.node = nodeOf<CylinderNode>('Cylinder', init as Partial<CylinderNode>);
  }
  mesh(d: PrimitiveDetail = DEFAULT_DETAIL): Mesh {
    return sized(this.node, detail(d, 'round'));
  }
}

export class Cone extends Primitive {
  readonly node: ConeNode;
  constructor(init?: Partial<Omit<ConeNode, 'nodeType'>> | ConeNode) {
    super();
    this.node = nodeOf<ConeNode>('Cone', init as Partial<ConeNode>);
  }
  mesh(d: PrimitiveDetail = DEFAULT_DETAIL): Mesh {
    return sized(this.node, detail(d, 'round'));
  }
}
