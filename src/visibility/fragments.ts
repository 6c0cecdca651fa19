/**
 * The faces a cluster's BSP is built from (./bsp-build.ts) and frozen
 * into (./bsp.ts): fragments of faces as the build cuts them (objects,
 * while it runs), and the flat arrays a built BSP keeps them in — made from
 * the fragments the build left, or straight from the members' meshes when
 * no build is begun.
 */

import type { Mesh } from '../geometry/mesh.js';
import * as mat4 from '../math/mat4.js';
import type { ShapeInstance } from '../scene/state.js';

export interface BspMember {
  readonly shape: ShapeInstance;
  readonly mesh: Mesh;
}

export interface Fragment {
  /** x y z per vertex, world space, in the face's order (its plane, not its winding, says which side is out). */
  readonly pts: number[];
  /**
   * Per vertex, the edge that starts there: the face's own edge from corner
   * k to k + 1 (k ≥ 0), part of it, or −1 − j for a cut along splitter
   * plane j of ClusterBsp.cutPlanes (which faces this fragment's side).
   */
  readonly edges: number[];
  /** Per vertex: which corner of the face it is, or −1 for a point a split made (on an edge or inside the face). */
  readonly corners: number[];
  /** The face's world plane: unit normal (outward) and offset. */
  readonly a: number; readonly b: number; readonly c: number; readonly d: number;
  readonly shape: number;
  readonly face: number;
}

const IDENTITY = mat4.create();

/** The mesh's faces as world-space fragments (or in the mesh's own space). */
export function worldFaces(s: ShapeInstance, mesh: Mesh, objectSpace: boolean): Fragment[] {
  const m = objectSpace ? IDENTITY : s.object, nm = objectSpace ? IDENTITY : s.normal;
  const pos = mesh.positions, starts = mesh.faceStart, idx = mesh.indices, planes = mesh.facePlanes;
  const world = new Float64Array(mesh.vertexCount * 3);
  for (let v = 0; v < mesh.vertexCount; v++) {
    mat4.transformPointInto(world, v * 3, m, pos[v * 3]!, pos[v * 3 + 1]!, pos[v * 3 + 2]!);
  }
  const n = new Float64Array(3);
  const out: Fragment[] = [];
  for (let f = 0; f < mesh.faceCount; f++) {
    const pts: number[] = [], edges: number[] = [], made: number[] = [];
    for (let k = starts[f]!; k < starts[f + 1]!; k++) {
      const v = idx[k]! * 3;
      pts.push(world[v]!, world[v + 1]!, world[v + 2]!);
      edges.push(k - starts[f]!);
      made.push(k - starts[f]!);
    }
    // The normal matrix carries outward normals to outward normals, mirrors included.
    mat4.transformDirectionInto(n, 0, nm, planes[f * 4]!, planes[f * 4 + 1]!, planes[f * 4 + 2]!);
    const l = Math.hypot(n[0]!, n[1]!, n[2]!) || 1;
    const a = n[0]! / l, b = n[1]! / l, c = n[2]! / l;
    out.push({ pts, edges, corners: made, a, b, c, d: a * pts[0]! + b * pts[1]! + c * pts[2]!, shape: s.id, face: f });
  }
  return out;
}

/** Where each member's faces and vertices go among the cluster's, and which members are drawn one-sided. */
export interface Layout {
  readonly solid: Map<number, boolean>;
  readonly bases: Map<number, number>;
  readonly vertexBases: Map<number, number>;
}

/** The fragments of a cluster as flat arrays (the ClusterBsp fields of the same names). */
export interface FaceArrays {
  positions: Float64Array; edges: Int32Array; corners: Int32Array; start: Uint32Array; planes: Float64Array;
  shape: Int32Array; face: Int32Array; solid: Uint8Array; faceBase: Int32Array; vertexBase: Int32Array;
  /** Fragment centroids, for the sorted order only (else empty). */
  centroids: Float64Array;
}

function faceArrays(fragments: number, vertices: number, sorted: boolean): FaceArrays {
  return {
    positions: new Float64Array(vertices * 3), edges: new Int32Array(vertices), corners: new Int32Array(vertices),
    start: new Uint32Array(fragments + 1), planes: new Float64Array(fragments * 4), shape: new Int32Array(fragments),
    face: new Int32Array(fragments), solid: new Uint8Array(fragments), faceBase: new Int32Array(fragments),
    vertexBase: new Int32Array(fragments), centroids: new Float64Array(sorted ? fragments * 3 : 0),
  };
}

/** Centroid of fragment i (vertices start[i] … start[i + 1] − 1) into out.centroids. */
function centroidOf(out: FaceArrays, i: number): void {
  const a = out.start[i]!, b = out.start[i + 1]!, p = out.positions;
  let x = 0, y = 0, z = 0;
  for (let v = a; v < b; v++) { x += p[v * 3]!; y += p[v * 3 + 1]!; z += p[v * 3 + 2]!; }
  const n = b - a || 1;
  out.centroids[i * 3] = x / n;
  out.centroids[i * 3 + 1] = y / n;
  out.centroids[i * 3 + 2] = z / n;
}

/** The built nodes' fragments, in node order. */
export function fragmentArrays(nodes: readonly { frags: Fragment[] }[], layout: Layout, sorted: boolean): FaceArrays {
  let count = 0, vertices = 0;
  for (const n of nodes) for (const g of n.frags) { count++; vertices += g.pts.length / 3; }
  const out = faceArrays(count, vertices, sorted);
  let v = 0, i = 0;
  for (const n of nodes) {
    for (const g of n.frags) {
      out.positions.set(g.pts, v * 3);
      out.edges.set(g.edges, v);
      out.corners.set(g.corners, v);
      v += g.pts.length / 3;
      out.start[i + 1] = v;
      out.planes[i * 4] = g.a; out.planes[i * 4 + 1] = g.b; out.planes[i * 4 + 2] = g.c; out.planes[i * 4 + 3] = g.d;
      out.shape[i] = g.shape;
      out.face[i] = g.face;
      out.solid[i] = layout.solid.get(g.shape) ? 1 : 0;
      out.faceBase[i] = layout.bases.get(g.shape)!;
      out.vertexBase[i] = layout.vertexBases.get(g.shape)!;
      if (sorted) centroidOf(out, i);
      i++;
    }
  }
  return out;
}

/**
 * The members' faces whole, straight from their meshes into flat arrays,
 * as worldFaces would make them: the sorted order of a build never begun
 * makes no object per face.
 */
export function meshFaceArrays(members: readonly BspMember[], objectSpace: boolean, layout: Layout): FaceArrays {
  let count = 0, vertices = 0;
  for (const m of members) { count += m.mesh.faceCount; vertices += m.mesh.indices.length; }
  const out = faceArrays(count, vertices, true);
  const n = new Float64Array(3);
  let v = 0, i = 0;
  for (const { shape: s, mesh } of members) {
    const m = objectSpace ? IDENTITY : s.object, nm = objectSpace ? IDENTITY : s.normal;
    const pos = mesh.positions, starts = mesh.faceStart, idx = mesh.indices, planes = mesh.facePlanes;
    const solid = layout.solid.get(s.id) ? 1 : 0, base = layout.bases.get(s.id)!, vbase = layout.vertexBases.get(s.id)!;
    for (let f = 0; f < mesh.faceCount; f++) {
      const first = v;
      for (let k = starts[f]!; k < starts[f + 1]!; k++, v++) {
        const w = idx[k]! * 3;
        mat4.transformPointInto(out.positions, v * 3, m, pos[w]!, pos[w + 1]!, pos[w + 2]!);
        out.edges[v] = out.corners[v] = k - starts[f]!;
      }
      out.start[i + 1] = v;
      mat4.transformDirectionInto(n, 0, nm, planes[f * 4]!, planes[f * 4 + 1]!, planes[f * 4 + 2]!);
      const l = Math.hypot(n[0]!, n[1]!, n[2]!) || 1, p = out.positions;
      const a = n[0]! / l, b = n[1]! / l, c = n[2]! / l;
      out.planes[i * 4] = a; out.planes[i * 4 + 1] = b; out.planes[i * 4 + 2] = c;
      out.planes[i * 4 + 3] = a * p[first * 3]! + b * p[first * 3 + 1]! + c * p[first * 3 + 2]!;
      out.shape[i] = s.id;
      out.face[i] = f;
      out.solid[i] = solid;
      out.faceBase[i] = base;
      out.vertexBase[i] = vbase;
      centroidOf(out, i);
      i++;
    }
  }
  return out;
}
