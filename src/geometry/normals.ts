/**
 * Vertex normals for meshes whose file gives none.
 *
 * A corner's normal is the normalized, weighted sum of the normals of the
 * faces around its vertex (Gouraud 1971). Four weightings:
 * - 'uniform': every face counts once;
 * - 'area': each face counts by its area (its Newell vector, twice the area
 *   times the unit normal, is summed as is);
 * - 'angle': each face counts by the corner's angle (Thürmer & Wüthrich 1998);
 * - 'max': each face counts by (eᵢ × eᵢ₊₁) / (|eᵢ|² |eᵢ₊₁|²) over the two
 *   edges leaving the vertex (Max 1999), exact when the neighbouring
 *   vertices lie on a common sphere.
 *
 * Creases follow X3D's creaseAngle (ISO/IEC 19775-1 11.2.3, 13.3.6): at a
 * corner of face f, a face at the same vertex contributes only when its
 * normal is within creaseAngle of f's. creaseAngle 0 gives facet normals;
 * π or more gives one smooth normal per vertex. A vertex is a point index;
 * two points with exactly equal coordinates count as one vertex.
 *
 * All work is on flat typed arrays sized once per call.
 */

import type { NormalWeighting } from '../options.js';

export type { NormalWeighting };



/**
 * Unit facet normal (Newell's method) of every face into `out` (3 per face);
 * returns the Newell vector lengths (twice each face's area). A face with no
 * area gets the zero vector.
 */
export function facetNormals(positions: Float64Array, faceStart: Uint32Array, indices: Uint32Array,
  out: Float64Array = new Float64Array((faceStart.length - 1) * 3)): Float64Array {
  const faceCount = faceStart.length - 1;
  const twiceArea = new Float64Array(faceCount);
  for (let f = 0; f < faceCount; f++) {
    const s = faceStart[f]!, e = faceStart[f + 1]!;
    let nx = 0, ny = 0, nz = 0;
    for (let k = s; k < e; k++) {
      const a = indices[k]! * 3, b = indices[k + 1 < e ? k + 1 : s]! * 3;
      const ax = positions[a]!, ay = positions[a + 1]!, az = positions[a + 2]!;
      const bx = positions[b]!, by = positions[b + 1]!, bz = positions[b + 2]!;
      nx += (ay - by) * (az + bz);
      ny += (az - bz) * (ax + bx);
      nz += (ax - bx) * (ay + by);
    }
    const len = Math.hypot(nx, ny, nz);
    twiceArea[f] = len;
    const inv = len > 0 ? 1 / len : 0;
    out[f * 3] = nx * inv;
    out[f * 3 + 1] = ny * inv;
    out[f * 3 + 2] = nz * inv;
  }
  return twiceArea;
}

/**
 * How many corner pairs the crease test may compare in one mesh: a vertex
 * where d corners meet compares d² of them, and a fan of a million
 * triangles round one point would compare 10¹². A vertex that would pass
 * what is left takes its faces' own normals (facets) instead.
 */
const CREASE_BUDGET = 1e8;

/**
 * One unit normal per face corner (3 numbers per entry of `indices`).
 * `faceStart` has one entry per face plus a final one (= indices.length);
 * faces are counter-clockwise seen from the side the normals point to.
 */
export function vertexNormals(
  positions: Float64Array, faceStart: Uint32Array, indices: Uint32Array,
  creaseAngle: number, weighting: NormalWeighting,
): Float64Array {
  const faceCount = faceStart.length - 1;
  const cornerCount = indices.length;
  const out = new Float64Array(cornerCount * 3);
  const fn = new Float64Array(faceCount * 3);
  const twiceArea = facetNormals(positions, faceStart, indices, fn);

  if (!(creaseAngle > 0)) {
    for (let f = 0; f < faceCount; f++) {
      for (let k = faceStart[f]!; k < faceStart[f + 1]!; k++) {
        out[k * 3] = fn[f * 3]!; out[k * 3 + 1] = fn[f * 3 + 1]!; out[k * 3 + 2] = fn[f * 3 + 2]!;
      }
    }
    return out;
  }

  // Each corner's weighted contribution, and which face it belongs to.
  const w = new Float64Array(cornerCount * 3);
  const cornerFace = new Uint32Array(cornerCount);
  for (let f = 0; f < faceCount; f++) {
    const s = faceStart[f]!, e = faceStart[f + 1]!;
    const nx = fn[f * 3]!, ny = fn[f * 3 + 1]!, nz = fn[f * 3 + 2]!;
    for (let k = s; k < e; k++) {
      cornerFace[k] = f;
      let wx: number, wy: number, wz: number;
      if (weighting === 'uniform') {
        wx = nx; wy = ny; wz = nz;
      } else if (weighting === 'area') {
        const a = twiceArea[f]!;
        wx = nx * a; wy = ny * a; wz = nz * a;
      } else {
        const p = indices[k]! * 3;
        const q = indices[k + 1 < e ? k + 1 : s]! * 3; // next corner
        const r = indices[k > s ? k - 1 : e - 1]! * 3; // previous corner
        const px = positions[p]!, py = positions[p + 1]!, pz = positions[p + 2]!;
        const ax = positions[q]! - px, ay = positions[q + 1]! - py, az = positions[q + 2]! - pz;
        const bx = positions[r]! - px, by = positions[r + 1]! - py, bz = positions[r + 2]! - pz;
        const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
        if (weighting === 'angle') {
          const sin = Math.hypot(cx, cy, cz);
          let angle = Math.atan2(sin, ax * bx + ay * by + az * bz);
          if (cx * nx + cy * ny + cz * nz < 0) angle = 2 * Math.PI - angle; // a reflex corner
          wx = nx * angle; wy = ny * angle; wz = nz * angle;
        } else {
          const d = (ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz);
          // a reflex corner of a concave face turns the cross product around: turn it back
          const inv = d > 0 ? (cx * nx + cy * ny + cz * nz < 0 ? -1 : 1) / d : 0;
          wx = cx * inv; wy = cy * inv; wz = cz * inv;
        }
      }
      w[k * 3] = wx; w[k * 3 + 1] = wy; w[k * 3 + 2] = wz;
    }
  }

  // Vertices: point indices, with exactly equal coordinates merged.
  const pointCount = positions.length / 3;
  const vertexOf = mergeEqualPoints(positions, pointCount);
  // Corners grouped by vertex (counting sort).
  const first = new Uint32Array(pointCount + 1);
  for (let k = 0; k < cornerCount; k++) first[vertexOf[indices[k]!]! + 1]!++;
  for (let v = 0; v < pointCount; v++) first[v + 1]! += first[v]!;
  const fill = first.slice(0, pointCount);
  const corners = new Uint32Array(cornerCount);
  for (let k = 0; k < cornerCount; k++) corners[fill[vertexOf[indices[k]!]!]!++] = k;

  const smooth = creaseAngle >= Math.PI;
  const minCos = Math.cos(creaseAngle) - 1e-12;
  let budget = CREASE_BUDGET;
  for (let v = 0; v < pointCount; v++) {
    const a = first[v]!, b = first[v + 1]!;
    if (a === b) continue;
    if (!smooth && (b - a) * (b - a) > budget) {
      for (let i = a; i < b; i++) store(out, corners[i]!, 0, 0, 0, fn, cornerFace[corners[i]!]!);
      continue;
    }
    if (!smooth) budget -= (b - a) * (b - a);
    if (smooth) {
      let sx = 0, sy = 0, sz = 0;
      for (let i = a; i < b; i++) {
        const c = corners[i]! * 3;
        sx += w[c]!; sy += w[c + 1]!; sz += w[c + 2]!;
      }
      for (let i = a; i < b; i++) store(out, corners[i]!, sx, sy, sz, fn, cornerFace[corners[i]!]!);
      continue;
    }
    for (let i = a; i < b; i++) {
      const k = corners[i]!;
      const f = cornerFace[k]! * 3;
      const nx = fn[f]!, ny = fn[f + 1]!, nz = fn[f + 2]!;
      let sx = 0, sy = 0, sz = 0;
      for (let j = a; j < b; j++) {
        const kk = corners[j]!;
        const g = cornerFace[kk]! * 3;
        if (kk !== k && nx * fn[g]! + ny * fn[g + 1]! + nz * fn[g + 2]! < minCos) continue;
        sx += w[kk * 3]!; sy += w[kk * 3 + 1]!; sz += w[kk * 3 + 2]!;
      }
      store(out, k, sx, sy, sz, fn, cornerFace[k]!);
    }
  }
  return out;
}

/** Writes the unit sum for corner k, or the face's own normal when the sum vanishes. */
function store(out: Float64Array, k: number, sx: number, sy: number, sz: number, fn: Float64Array, f: number): void {
  const len = Math.hypot(sx, sy, sz);
  if (len > 0) {
    out[k * 3] = sx / len; out[k * 3 + 1] = sy / len; out[k * 3 + 2] = sz / len;
  } else {
    out[k * 3] = fn[f * 3]!; out[k * 3 + 1] = fn[f * 3 + 1]!; out[k * 3 + 2] = fn[f * 3 + 2]!;
  }
}

/** The lowest index of a point with exactly the same coordinates, for every point. */
function mergeEqualPoints(positions: Float64Array, pointCount: number): Uint32Array {
  const order = new Uint32Array(pointCount);
  for (let i = 0; i < pointCount; i++) order[i] = i;
  order.sort((i, j) => (positions[i * 3]! - positions[j * 3]!) || (positions[i * 3 + 1]! - positions[j * 3 + 1]!)
    || (positions[i * 3 + 2]! - positions[j * 3 + 2]!) || i - j);
  const vertexOf = new Uint32Array(pointCount);
  let head = 0;
  for (let n = 0; n < pointCount; n++) {
    const i = order[n]!;
    if (n > 0) {
      const h = order[head]!;
      if (positions[i * 3] !== positions[h * 3] || positions[i * 3 + 1] !== positions[h * 3 + 1]
        || positions[i * 3 + 2] !== positions[h * 3 + 2]) head = n;
    }
    vertexOf[i] = order[head]!;
  }
  return vertexOf;
}
