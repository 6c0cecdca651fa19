/**
 * Meshes of the X3D mesh geometry nodes: IndexedFaceSet (ISO/IEC 19775-1
 * 13.3.6), IndexedTriangleSet and TriangleSet (11.4) and ElevationGrid
 * (13.3.4), from their resolved faces (../x3d/indices.ts) to a Mesh.
 *
 * - Winding: ccw FALSE reverses every face, so Mesh faces are always
 *   counter-clockwise seen from the front.
 * - Polygons: a face stays one polygon when it is a triangle, or when the
 *   node says convex TRUE and the face really is planar and convex (within
 *   a tolerance relative to its size). Every other face — convex FALSE, or
 *   a face the author called convex that is not — is triangulated with
 *   earcut in the plane its Newell normal is most nearly perpendicular to.
 *   (The spec leaves non-convex faces under convex TRUE undefined; cutting
 *   them costs nothing for correct files.) A face earcut cannot cut (it
 *   crosses itself) is cut as a fan. Earcut's time grows with the square
 *   of a face's corners where many of them are reflex (a 100,000-corner
 *   star takes seconds), so a node's faces are cut exactly while the sum
 *   of their corners squared stays within CUT_BUDGET, and past it as fans
 *   (right for convex faces, overlapping for others); the parser warns of
 *   a node whose faces could pass it (../x3d/indices.ts). A convex face of
 *   more than MAX_CORNERS corners is cut as a fan too.
 * - Normals: a Normal node's vectors with normalIndex / normalPerVertex
 *   (13.3.6); without one, generated (../geometry/normals.ts) with the
 *   node's creaseAngle, or creaseAngle 0 (facets) when normalPerVertex is
 *   FALSE. IndexedTriangleSet has no creaseAngle: per-vertex normals are
 *   smooth over shared points; TriangleSet's generated normals are facets.
 * - Colours: Color or ColorRGBA (alpha dropped) per vertex or per face.
 * - A Mesh vertex is one (point, normal, colour) combination: corners share
 *   a vertex only when all three agree, so smooth surfaces share vertices
 *   and creases and colour seams split them.
 * - Mesh.faceNormals are the faces' own plane normals (there is no analytic
 *   surface), Mesh.convex is measured.
 */

import earcut from 'earcut';
import { MeshBuilder, hashOf, mix32, tableSize, type Mesh } from '../geometry/mesh.js';
import { vertexNormals } from '../geometry/normals.js';
import { DEFAULT_RENDER, type NormalWeighting } from '../options.js';
import type { MeshGeometryNode } from '../x3d/graph.js';
import { extrusionFaceSet } from '../x3d/extrusion.js';
import { CUT_BUDGET, resolveFaces, type ResolvedFaces } from '../x3d/indices.js';


/**
 * Max's weighting: exact where the vertices lie on the surface they sample,
 * evenly spaced or not, and the fastest of the four; 'angle' does better
 * only on noisy vertices (BENCHMARKS.md, "Vertex normals").
 */
export const DEFAULT_WEIGHTING: NormalWeighting = DEFAULT_RENDER.normals;

interface CacheEntry {
  readonly weighting: NormalWeighting;
  readonly inputs: readonly unknown[];
  readonly mesh: Mesh;
}

const cache = new WeakMap<MeshGeometryNode, CacheEntry>();
/** The same for meshes made with texture coordinates (a textured shape's). */
const texturedCache = new WeakMap<MeshGeometryNode, CacheEntry>();

/** Everything a node's mesh depends on; fields are replaced, not edited in place, when they change. */
function inputsOf(n: MeshGeometryNode): unknown[] {
  const out: unknown[] = Object.values(n);
  if ('coord' in n) out.push(n.coord?.point);
  out.push(n.color?.color, n.normal?.vector, n.texCoord?.point);
  return out;
}

function same(a: readonly unknown[], b: readonly unknown[]): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/**
 * The mesh of a mesh geometry node, in the node's own coordinates. Cached
 * per node and weighting until one of its fields (or its Coordinate, Color
 * or Normal data) is given a new value.
 */
export function meshOfGeometry(node: MeshGeometryNode, weighting: NormalWeighting = DEFAULT_WEIGHTING, textured = false): Mesh {
  const inputs = inputsOf(node), store = textured ? texturedCache : cache;
  const hit = store.get(node);
  if (hit && hit.weighting === weighting && same(hit.inputs, inputs)) return hit.mesh;
  const mesh = buildMesh(node, weighting, textured);
  store.set(node, { weighting, inputs, mesh });
  return mesh;
}

/** The crease angle generated normals use for this node (see the header). */
function creaseOf(n: MeshGeometryNode): number {
  if (!n.normalPerVertex) return 0;
  switch (n.nodeType) {
    case 'IndexedFaceSet': case 'ElevationGrid': return n.creaseAngle;
    case 'IndexedTriangleSet': return Math.PI;
    case 'TriangleSet': return 0;
    case 'Extrusion': return n.creaseAngle;
  }
}

/** Reverses each face's corners after the first (ccw FALSE), in every per-corner list. */
function reversed(r: ResolvedFaces): ResolvedFaces {
  const flip = (a: Uint32Array | null): Uint32Array | null => {
    if (!a) return null;
    const out = new Uint32Array(a.length);
    for (let f = 0; f + 1 < r.faceStart.length; f++) {
      const s = r.faceStart[f]!, e = r.faceStart[f + 1]!;
      out[s] = a[s]!;
      for (let k = s + 1; k < e; k++) out[k] = a[e - (k - s)]!;
    }
    return out;
  };
  return { ...r, coord: flip(r.coord)!, color: flip(r.color), normal: flip(r.normal), texCoord: flip(r.texCoord) };
}

/**
 * Texture coordinates per corner, s t each: the node's, or the default
 * mapping (13.3.6) over the points' bounding box: s from 0 to 1 along its
 * longest side, t from 0 along the next longest at the same scale (ties go
 * to X, then Y, then Z).
 */
function cornerTexCoords(r: ResolvedFaces): Float64Array {
  const n = r.coord.length, out = new Float64Array(n * 2);
  if (r.texCoords && r.texCoord) {
    for (let k = 0; k < n; k++) {
      out[k * 2] = r.texCoords[r.texCoord[k]! * 2]!;
      out[k * 2 + 1] = r.texCoords[r.texCoord[k]! * 2 + 1]!;
    }
    return out;
  }
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < n; k++) {
    for (let a = 0; a < 3; a++) {
      const v = r.positions[r.coord[k]! * 3 + a]!;
      if (v < lo[a]!) lo[a] = v;
      if (v > hi[a]!) hi[a] = v;
    }
  }
  const size = [0, 1, 2].map((a) => Math.max(0, hi[a]! - lo[a]!));
  const axes = [0, 1, 2].sort((a, b) => size[b]! - size[a]! || a - b);
  const sa = axes[0]!, ta = axes[1]!, scale = size[sa]! > 0 ? 1 / size[sa]! : 1;
  for (let k = 0; k < n; k++) {
    const p = r.coord[k]! * 3;
    out[k * 2] = (r.positions[p + sa]! - lo[sa]!) * scale;
    out[k * 2 + 1] = (r.positions[p + ta]! - lo[ta]!) * scale;
  }
  return out;
}

function buildMesh(node: MeshGeometryNode, weighting: NormalWeighting, textured: boolean): Mesh {
  let r = resolveFaces(node);
  if (!node.ccw) r = reversed(r);
  const { positions, faceStart, coord } = r;
  const cornerCount = coord.length;

  // Per-corner normal and colour.
  let cn: Float64Array;
  if (r.normals && r.normal) {
    cn = new Float64Array(cornerCount * 3);
    for (let k = 0; k < cornerCount; k++) {
      const i = r.normal[k]! * 3;
      const x = r.normals[i]!, y = r.normals[i + 1]!, z = r.normals[i + 2]!;
      const len = Math.hypot(x, y, z) || 1;
      cn[k * 3] = x / len; cn[k * 3 + 1] = y / len; cn[k * 3 + 2] = z / len;
    }
  } else {
    cn = vertexNormals(positions, faceStart, coord, creaseOf(node), weighting);
  }
  const colors = r.colors, color = r.color;

  // Weld corners into vertices: one per (point, normal, colour), found in an
  // open-addressing table (a chain per point would grow with the corners
  // meeting there: a fan of a million facets round one point).
  const b = new MeshBuilder();
  const slots = new Int32Array(tableSize(cornerCount)).fill(-1), mask = slots.length - 1;
  const vp = new Uint32Array(cornerCount);
  const vn = new Float64Array(cornerCount * 3);
  const vc = new Float64Array(colors ? cornerCount * 3 : 0);
  const vertexOf = new Uint32Array(cornerCount);
  let vertexCount = 0;
  for (let k = 0; k < cornerCount; k++) {
    const p = coord[k]!;
    const nx = cn[k * 3]!, ny = cn[k * 3 + 1]!, nz = cn[k * 3 + 2]!;
    const ci = colors ? color![k]! * 3 : 0;
    const cr = colors ? colors[ci]! : 0, cg = colors ? colors[ci + 1]! : 0, cb = colors ? colors[ci + 2]! : 0;
    let h = hashOf(p) ^ hashOf(nx) ^ Math.imul(hashOf(ny), 0x27d4eb2f) ^ Math.imul(hashOf(nz), 0x165667b1);
    if (colors) h ^= Math.imul(hashOf(cr) ^ Math.imul(hashOf(cg), 0x27d4eb2f) ^ Math.imul(hashOf(cb), 0x165667b1), 0x85ebca6b);
    h = mix32(h) & mask;
    let v: number;
    for (;;) {
      v = slots[h]!;
      if (v < 0 || (vp[v] === p && vn[v * 3] === nx && vn[v * 3 + 1] === ny && vn[v * 3 + 2] === nz
        && (!colors || (vc[v * 3] === cr && vc[v * 3 + 1] === cg && vc[v * 3 + 2] === cb)))) break;
      h = (h + 1) & mask;
    }
    if (v < 0) {
      v = slots[h] = vertexCount++;
      vp[v] = p;
      vn[v * 3] = nx; vn[v * 3 + 1] = ny; vn[v * 3 + 2] = nz;
      const x = positions[p * 3]!, y = positions[p * 3 + 1]!, z = positions[p * 3 + 2]!;
      if (colors) {
        vc[v * 3] = cr; vc[v * 3 + 1] = cg; vc[v * 3 + 2] = cb;
        b.coloredVertex(x, y, z, nx, ny, nz, cr, cg, cb);
      } else {
        b.vertex(x, y, z, nx, ny, nz);
      }
    }
    vertexOf[k] = v;
  }

  const keepConvex = node.nodeType !== 'IndexedFaceSet' || node.convex;
  let budget = CUT_BUDGET;
  // a face as its corners (numbers into the resolved lists): their vertices, and their texture coordinates
  const st = textured ? cornerTexCoords(r) : null;
  const vs: number[] = [], uv: number[] = [];
  const put = (corners: readonly number[]): void => {
    vs.length = uv.length = 0;
    for (const k of corners) vs.push(vertexOf[k]!);
    if (!st) { b.face(vs); return; }
    for (const k of corners) uv.push(st[k * 2]!, st[k * 2 + 1]!);
    b.texturedFace(vs, uv);
  };
  const ring: number[] = [];
  const flat: number[] = [];
  for (let f = 0; f + 1 < faceStart.length; f++) {
    const s = faceStart[f]!, e = faceStart[f + 1]!;
    ring.length = 0;
    for (let k = s; k < e; k++) ring.push(k);
    const n = e - s;
    if (n === 3 || (keepConvex && planarConvex(positions, coord, s, e))) {
      // a convex face of very many corners becomes a fan, so no polygon the renderer gets has more than MAX_CORNERS
      if (n <= MAX_CORNERS) put(ring);
      else fan(ring, put);
      continue;
    }
    if ((budget -= n * n) < 0) fan(ring, put);
    else triangulate(positions, coord, s, e, ring, flat, put);
  }
  return b.build();
}

/** Where a face made of resolved corners goes (buildMesh's `put`). */
type Put = (corners: readonly number[]) => void;

/** Newell vector of corners s..e−1 into `nv`. */
const nv = new Float64Array(3);
function newell(pos: Float64Array, coord: Uint32Array, s: number, e: number): void {
  let nx = 0, ny = 0, nz = 0;
  for (let k = s; k < e; k++) {
    const a = coord[k]! * 3, c = coord[k + 1 < e ? k + 1 : s]! * 3;
    nx += (pos[a + 1]! - pos[c + 1]!) * (pos[a + 2]! + pos[c + 2]!);
    ny += (pos[a + 2]! - pos[c + 2]!) * (pos[a]! + pos[c]!);
    nz += (pos[a]! - pos[c]!) * (pos[a + 1]! + pos[c + 1]!);
  }
  nv[0] = nx; nv[1] = ny; nv[2] = nz;
}

/**
 * True when every corner is within PLANAR of the face's size from its plane
 * and every corner turns the same way as the face (convex, not self-crossing).
 */
/**
 * How far from flat a face may be and still be drawn as one polygon, in
 * its own size: files round their coordinates (4 decimals leave a quad of
 * size 0.4 up to 1e-4 of its size off its plane), and a face that much off
 * flat looks the same drawn whole.
 */
const PLANAR = 1e-3;

function planarConvex(pos: Float64Array, coord: Uint32Array, s: number, e: number): boolean {
  newell(pos, coord, s, e);
  const len = Math.hypot(nv[0]!, nv[1]!, nv[2]!);
  if (len === 0) return false;
  const nx = nv[0]! / len, ny = nv[1]! / len, nz = nv[2]! / len;
  let cx = 0, cy = 0, cz = 0, size = 0;
  for (let k = s; k < e; k++) {
    const a = coord[k]! * 3;
    cx += pos[a]!; cy += pos[a + 1]!; cz += pos[a + 2]!;
  }
  const n = e - s;
  cx /= n; cy /= n; cz /= n;
  for (let k = s; k < e; k++) {
    const a = coord[k]! * 3;
    size = Math.max(size, Math.hypot(pos[a]! - cx, pos[a + 1]! - cy, pos[a + 2]! - cz));
  }
  const tol = PLANAR * size;
  let turn = 0;
  for (let k = s; k < e; k++) {
    const a = coord[k]! * 3;
    if (Math.abs(nx * (pos[a]! - cx) + ny * (pos[a + 1]! - cy) + nz * (pos[a + 2]! - cz)) > tol) return false;
    const p = coord[k > s ? k - 1 : e - 1]! * 3, q = coord[k + 1 < e ? k + 1 : s]! * 3;
    const ax = pos[a]! - pos[p]!, ay = pos[a + 1]! - pos[p + 1]!, az = pos[a + 2]! - pos[p + 2]!;
    const bx = pos[q]! - pos[a]!, by = pos[q + 1]! - pos[a + 1]!, bz = pos[q + 2]! - pos[a + 2]!;
    const t = nx * (ay * bz - az * by) + ny * (az * bx - ax * bz) + nz * (ax * by - ay * bx);
    if (t < -tol * tol) return false;
    turn += Math.atan2(t, ax * bx + ay * by + az * bz);
  }
  // A star polygon turns every corner the same way but winds more than once.
  return Math.abs(turn - 2 * Math.PI) < 1e-6;
}

/**
 * Most corners of one polygon of a mesh: the renderer sizes its scratch
 * buffers for the largest face, so a convex face of a million corners in
 * a file would cost a gigabyte of them.
 */
export const MAX_CORNERS = 256;

/** A fan of triangles from the first corner (resolved corners in `ring`). */
function fan(ring: readonly number[], b: Put): void {
  for (let k = 1; k + 1 < ring.length; k++) b([ring[0]!, ring[k]!, ring[k + 1]!]);
}

/** Cuts corners s..e−1 (resolved corners in `ring`) into triangles with earcut. */
function triangulate(pos: Float64Array, coord: Uint32Array, s: number, e: number,
  ring: number[], flat: number[], b: Put): void {
  newell(pos, coord, s, e);
  const ax = Math.abs(nv[0]!), ay = Math.abs(nv[1]!), az = Math.abs(nv[2]!);
  // Drop the axis the normal is largest along; keep the other two as 2D coordinates.
  const drop = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  const u = drop === 0 ? 1 : 0, w = drop === 2 ? 1 : 2;
  flat.length = 0;
  for (let k = s; k < e; k++) {
    const a = coord[k]! * 3;
    flat.push(pos[a + u]!, pos[a + w]!);
  }
  const tris = earcut(flat);
  if (tris.length === 0) {
    // earcut found no triangulation (a face that crosses itself): a fan, so
    // every face the renderer gets is a triangle or convex
    fan(ring, b);
    return;
  }
  // Earcut's triangles may wind either way: orient each like the face.
  const sign = nv[drop]! >= 0 ? 1 : -1;
  for (let t = 0; t < tris.length; t += 3) {
    const i = tris[t]!, j = tris[t + 1]!, k = tris[t + 2]!;
    const cross = (flat[j * 2]! - flat[i * 2]!) * (flat[k * 2 + 1]! - flat[i * 2 + 1]!)
      - (flat[j * 2 + 1]! - flat[i * 2 + 1]!) * (flat[k * 2]! - flat[i * 2]!);
    // (u, w) is a right-handed pair about the dropped axis except when dropping y.
    const handed = drop === 1 ? -1 : 1;
    if (cross * sign * handed >= 0) b([ring[i]!, ring[j]!, ring[k]!]);
    else b([ring[i]!, ring[k]!, ring[j]!]);
  }
}

/**
 * The points a mesh geometry node can place vertices at, object space,
 * x y z each: its Coordinate's points, or an ElevationGrid's grid. Every
 * vertex of its mesh is one of them, so their convex hull holds the mesh.
 */
export function geometryPoints(node: MeshGeometryNode): Float64Array {
  if (node.nodeType === 'ElevationGrid') {
    // a grid of fewer than two points either way has no faces, and so no points to place
    const nx = Math.max(0, Math.floor(node.xDimension)), nz = Math.max(0, Math.floor(node.zDimension));
    if (nx < 2 || nz < 2) return new Float64Array(0);
    const out = new Float64Array(nx * nz * 3);
    for (let j = 0; j < nz; j++) {
      for (let i = 0; i < nx; i++) {
        const o = (j * nx + i) * 3, h = node.height[j * nx + i];
        out[o] = i * node.xSpacing;
        out[o + 1] = typeof h === 'number' && Number.isFinite(h) ? h : 0;
        out[o + 2] = j * node.zSpacing;
      }
    }
    return out;
  }
  const pts = node.nodeType === 'Extrusion' ? extrusionFaceSet(node).coord!.point : node.coord?.point ?? [];
  return Float64Array.from(pts.slice(0, pts.length - (pts.length % 3)));
}
