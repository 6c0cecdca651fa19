/**
 * Extrusion (ISO/IEC 19775-1, 13.3.5) as the IndexedFaceSet it describes:
 * the crossSection, scaled and turned at each spine point, placed in that
 * point's spine-aligned cross-section plane (SCP), the rings joined by
 * faces, and the caps.
 *
 * The SCP at spine point i (13.3.5.2):
 *   Y  along the spine: spine[i+1] − spine[i−1]; at the ends of an open
 *      spine the first or last segment; across the join of a closed spine
 *      (first point = last) spine[1] − spine[n−2];
 *   Z  (spine[i+1] − spine[i]) × (spine[i−1] − spine[i]), turned to agree
 *      with the Z before it; at an open end the Z of the point next to it;
 *      across a closed spine's join from its two neighbours;
 *   X  = Y × Z.
 * Where Y is undefined (coincident points) the one before is kept, and the
 * same for Z (collinear points); points before the first defined Z take
 * it. A spine that is collinear throughout has no Z anywhere: it is the
 * rotation of (0 1 0) onto the spine applied to (0 0 1). A spine of
 * coincident points has Y = (0 1 0).
 *
 * A cross-section point (x, z) becomes spine[i] + [X Y Z] · orientation[i]
 * · (scale[i].x · x, 0, scale[i].z · z). With one scale or orientation it
 * serves every point; with fewer than the spine's points, the last serves
 * the rest (the spec leaves it undefined; this is what browsers do).
 *
 * Faces: a quad between neighbouring rings for each cross-section segment
 * (split in two triangles when it is not flat), ordered so that with ccw
 * the outside of the default extrusion faces out; a closed cross-section
 * (first point = last) or a closed spine with matching ends shares its
 * points round the join, so normals are smooth across it. The caps are the
 * cross-section polygon at the first spine point (reversed) and the last;
 * when convex is false they are cut into triangles here, by earcut in the
 * cross-section's plane (the sides, quads, need no cutting).
 */

import earcut from 'earcut';
import type { ExtrusionNode, IndexedFaceSetNode } from './graph.js';

/** As x3d/indices.ts's CUT_BUDGET (Σ corners² of the faces cut exactly), here for one cap. */
const CUT_BUDGET = 1e8;

const cache = new WeakMap<ExtrusionNode, { inputs: unknown[]; faces: IndexedFaceSetNode }>();

/** The Extrusion's IndexedFaceSet, made again only when one of its fields was given a new value. */
export function extrusionFaceSet(n: ExtrusionNode): IndexedFaceSetNode {
  const inputs = Object.values(n);
  const hit = cache.get(n);
  if (hit && hit.inputs.length === inputs.length && hit.inputs.every((v, i) => v === inputs[i])) return hit.faces;
  const faces = build(n);
  cache.set(n, { inputs, faces });
  return faces;
}

/** Faces an Extrusion declares from its sizes: its sides, and its caps. */
export function extrusionPolygons(n: ExtrusionNode): number {
  const spine = Math.floor(n.spine.length / 3), cs = Math.floor(n.crossSection.length / 2);
  if (spine < 2 || cs < 2) return 0;
  // a cap is cut into as many as its corners less two triangles
  const cap = Math.max(1, cs - 2);
  return 2 * (spine - 1) * (cs - 1) + (n.beginCap ? cap : 0) + (n.endCap ? cap : 0);
}

const EPS = 1e-10;

function same(a: readonly number[], i: number, j: number, size: number): boolean {
  for (let k = 0; k < size; k++) if (Math.abs(a[i * size + k]! - a[j * size + k]!) > EPS * (1 + Math.abs(a[i * size + k]!))) return false;
  return true;
}

/** The SCP axes X Y Z (9 numbers per spine point). */
export function spineFrames(spine: readonly number[]): Float64Array {
  const n = Math.floor(spine.length / 3);
  const out = new Float64Array(n * 9);
  if (n < 2) return out;
  const closed = n > 2 && same(spine, 0, n - 1, 3);
  const p = (i: number, k: number): number => spine[i * 3 + k]!;
  const ys = new Float64Array(n * 3), zs = new Float64Array(n * 3);
  const defY = new Uint8Array(n), defZ = new Uint8Array(n);
  const setY = (i: number, a: number, b: number): void => {
    const x = p(a, 0) - p(b, 0), y = p(a, 1) - p(b, 1), z = p(a, 2) - p(b, 2), l = Math.hypot(x, y, z);
    if (l > EPS) { ys[i * 3] = x / l; ys[i * 3 + 1] = y / l; ys[i * 3 + 2] = z / l; defY[i] = 1; }
  };
  const setZ = (i: number, at: number, next: number, prev: number): void => {
    const ax = p(next, 0) - p(at, 0), ay = p(next, 1) - p(at, 1), az = p(next, 2) - p(at, 2);
    const bx = p(prev, 0) - p(at, 0), by = p(prev, 1) - p(at, 1), bz = p(prev, 2) - p(at, 2);
    const x = ay * bz - az * by, y = az * bx - ax * bz, z = ax * by - ay * bx, l = Math.hypot(x, y, z);
    // collinear within rounding: relative to the segments' lengths
    if (l > 1e-9 * Math.hypot(ax, ay, az) * Math.hypot(bx, by, bz) && l > 0) { zs[i * 3] = x / l; zs[i * 3 + 1] = y / l; zs[i * 3 + 2] = z / l; defZ[i] = 1; }
  };
  for (let i = 0; i < n; i++) {
    if (closed && (i === 0 || i === n - 1)) {
      setY(i, 1, n - 2);
      setZ(i, 0, 1, n - 2);
    } else if (i === 0) {
      setY(i, 1, 0);
    } else if (i === n - 1) {
      setY(i, n - 1, n - 2);
    } else {
      setY(i, i + 1, i - 1);
      setZ(i, i, i + 1, i - 1);
    }
  }
  if (!closed) {
    // an open end takes the Z of the point next to it
    if (n > 2 && defZ[1]) { zs.copyWithin(0, 3, 6); defZ[0] = 1; }
    if (n > 2 && defZ[n - 2]) { zs.copyWithin((n - 1) * 3, (n - 2) * 3, (n - 1) * 3); defZ[n - 1] = 1; }
  }
  // Y: an undefined one keeps the one before (or the first defined one); none at all: (0 1 0)
  fill(ys, defY, n, [0, 1, 0]);
  const anyZ = defZ.some((d) => d === 1);
  if (anyZ) {
    fill(zs, defZ, n, [0, 0, 1]);
    // each Z turned to agree with the one before
    for (let i = 1; i < n; i++) {
      if (zs[i * 3]! * zs[i * 3 - 3]! + zs[i * 3 + 1]! * zs[i * 3 - 2]! + zs[i * 3 + 2]! * zs[i * 3 - 1]! < 0) {
        for (let k = 0; k < 3; k++) zs[i * 3 + k] = -zs[i * 3 + k]!;
      }
    }
  }
  for (let i = 0; i < n; i++) {
    const yx = ys[i * 3]!, yy = ys[i * 3 + 1]!, yz = ys[i * 3 + 2]!;
    let zx: number, zy: number, zz: number;
    if (anyZ) {
      zx = zs[i * 3]!; zy = zs[i * 3 + 1]!; zz = zs[i * 3 + 2]!;
    } else {
      // collinear throughout: the rotation of (0 1 0) onto Y, applied to (0 0 1)
      [zx, zy, zz] = rotateYOnto(yx, yy, yz);
    }
    // made exactly perpendicular to Y (the kept ones may not be)
    const d = zx * yx + zy * yy + zz * yz;
    zx -= d * yx; zy -= d * yy; zz -= d * yz;
    const zl = Math.hypot(zx, zy, zz) || 1;
    zx /= zl; zy /= zl; zz /= zl;
    const xx = yy * zz - yz * zy, xy = yz * zx - yx * zz, xz = yx * zy - yy * zx;
    out.set([xx, xy, xz, yx, yy, yz, zx, zy, zz], i * 9);
  }
  return out;
}

/** Undefined entries: before the first defined one, that one; after it, the one before; none defined: `none`. */
function fill(v: Float64Array, def: Uint8Array, n: number, none: readonly number[]): void {
  const first = def.indexOf(1);
  for (let i = 0; i < n; i++) {
    if (def[i]) continue;
    const from = first < 0 ? -1 : i < first ? first : i - 1;
    for (let k = 0; k < 3; k++) v[i * 3 + k] = from >= 0 ? v[from * 3 + k]! : none[k]!;
  }
}

/** The rotation taking (0 1 0) to the unit vector y, applied to (0 0 1). */
function rotateYOnto(x: number, y: number, z: number): [number, number, number] {
  // axis (0 1 0) × y = (z, 0, −x), angle acos(y)
  const s = Math.hypot(z, x);
  if (s < 1e-12) return y > 0 ? [0, 0, 1] : [0, 0, -1];
  const ax = z / s, az = -x / s, c = y, sn = s;
  // Rodrigues on (0 0 1) about (ax, 0, az)
  const t = 1 - c;
  return [t * ax * az, -sn * ax, t * az * az + c];
}

/** (x, 0, z) turned by the axis-angle rotation at r[o…o+3], into out. */
function turn(out: number[], r: readonly number[], o: number, x: number, z: number): void {
  let ax = r[o] ?? 0, ay = r[o + 1] ?? 0, az = r[o + 2] ?? 1;
  const angle = r[o + 3] ?? 0, l = Math.hypot(ax, ay, az);
  if (!(l > 0) || angle === 0) { out[0] = x; out[1] = 0; out[2] = z; return; }
  ax /= l; ay /= l; az /= l;
  const c = Math.cos(angle), s = Math.sin(angle), t = 1 - c;
  out[0] = (t * ax * ax + c) * x + (t * ax * az + s * ay) * z;
  out[1] = (t * ax * ay + s * az) * x + (t * ay * az - s * ax) * z;
  out[2] = (t * ax * az - s * ay) * x + (t * az * az + c) * z;
}

function build(n: ExtrusionNode): IndexedFaceSetNode {
  const spineN = Math.floor(n.spine.length / 3), csN = Math.floor(n.crossSection.length / 2);
  const points: number[] = [], coordIndex: number[] = [], tex: number[] = [], texIndex: number[] = [];
  if (spineN >= 2 && csN >= 2) {
    const frames = spineFrames(n.spine);
    const closedCs = csN > 2 && same(n.crossSection, 0, csN - 1, 2);
    const ring = closedCs ? csN - 1 : csN;
    const scales = Math.floor(n.scale.length / 2), turns = Math.floor(n.orientation.length / 4);
    const q: number[] = [0, 0, 0];
    for (let i = 0; i < spineN; i++) {
      const f = frames.subarray(i * 9, i * 9 + 9);
      const si = Math.min(i, scales - 1), oi = Math.min(i, turns - 1);
      const sx = scales > 0 ? n.scale[si * 2]! : 1, sz = scales > 0 ? n.scale[si * 2 + 1]! : 1;
      for (let k = 0; k < ring; k++) {
        const x = n.crossSection[k * 2]! * sx, z = n.crossSection[k * 2 + 1]! * sz;
        if (turns > 0) turn(q, n.orientation, oi * 4, x, z); else { q[0] = x; q[1] = 0; q[2] = z; }
        for (let a = 0; a < 3; a++) points.push(n.spine[i * 3 + a]! + f[a]! * q[0]! + f[3 + a]! * q[1]! + f[6 + a]! * q[2]!);
      }
    }
    // a closed spine whose first and last rings coincide shares its points round the join
    const last = spineN - 1;
    let joined = spineN > 2 && same(n.spine, 0, last, 3);
    for (let k = 0; joined && k < ring; k++) joined = same(points, k, last * ring + k, 3);
    const at = (i: number, k: number): number => (joined && i === last ? 0 : i) * ring + (closedCs && k === ring ? 0 : k);
    const segments = closedCs ? ring : ring - 1;
    // texture coordinates (13.3.5.1): s along the cross-section, t along the spine, each by length from 0 to 1;
    // a closed cross-section's last point has s = 1, its first s = 0 (the seam)
    const sAt = lengths(n.crossSection, 2, csN), tAt = lengths(n.spine, 3, spineN);
    for (let i = 0; i < spineN; i++) for (let k = 0; k < csN; k++) tex.push(sAt[k]!, tAt[i]!);
    const ts = (i: number, k: number): number => i * csN + k;
    for (let i = 0; i < last; i++) {
      for (let k = 0; k < segments; k++) {
        const a = at(i, k), b = at(i, k + 1), c = at(i + 1, k + 1), d = at(i + 1, k);
        const ta = ts(i, k), tb = ts(i, k + 1), tc = ts(i + 1, k + 1), td = ts(i + 1, k);
        if (flat(points, a, b, c, d)) { coordIndex.push(a, b, c, d, -1); texIndex.push(ta, tb, tc, td, -1); }
        else { coordIndex.push(a, b, c, -1, a, c, d, -1); texIndex.push(ta, tb, tc, -1, ta, tc, td, -1); }
      }
    }
    if (ring >= 3) {
      // a concave cross-section's caps are cut here, in the cross-section's own plane (the sides stay quads)
      // (earcut is quadratic on outlines with many reflex corners: past CUT_BUDGET the caps stay whole, drawn as fans)
      const cuts = n.convex || ring === 3 || ring * ring > CUT_BUDGET ? null : earcut(n.crossSection.slice(0, ring * 2), undefined, 2);
      // the caps' texture: the cross-section scaled and moved so its larger side runs from 0 to 1, s along x, t along z
      const capBase = tex.length / 2;
      let x0 = Infinity, z0 = Infinity, x1 = -Infinity, z1 = -Infinity;
      for (let k = 0; k < ring; k++) {
        const x = n.crossSection[k * 2]!, z = n.crossSection[k * 2 + 1]!;
        x0 = Math.min(x0, x); x1 = Math.max(x1, x); z0 = Math.min(z0, z); z1 = Math.max(z1, z);
      }
      const size = Math.max(x1 - x0, z1 - z0) || 1;
      for (let k = 0; k < ring; k++) tex.push((n.crossSection[k * 2]! - x0) / size, (n.crossSection[k * 2 + 1]! - z0) / size);
      const cap = (i: number, reverse: boolean): void => {
        if (!cuts) {
          for (let k = 0; k < ring; k++) {
            const c = reverse ? ring - 1 - k : k;
            coordIndex.push(at(i, c));
            texIndex.push(capBase + c);
          }
          coordIndex.push(-1);
          texIndex.push(-1);
          return;
        }
        // earcut's triangles turn counter-clockwise whatever the outline does: each is put the way round
        // the outline turns (reversed for the first cap), as the uncut cap's corners go
        const turnsLeft = signedArea(n.crossSection, ring) > 0;
        for (let t = 0; t + 2 < cuts.length; t += 3) {
          const tri = turnsLeft !== reverse ? [cuts[t]!, cuts[t + 1]!, cuts[t + 2]!] : [cuts[t]!, cuts[t + 2]!, cuts[t + 1]!];
          coordIndex.push(at(i, tri[0]!), at(i, tri[1]!), at(i, tri[2]!), -1);
          texIndex.push(capBase + tri[0]!, capBase + tri[1]!, capBase + tri[2]!, -1);
        }
      };
      if (n.beginCap) cap(0, true);
      if (n.endCap) cap(last, false);
    }
  }
  return {
    nodeType: 'IndexedFaceSet', line: n.line, column: n.column,
    coord: { nodeType: 'Coordinate', line: n.line, column: n.column, point: points },
    coordIndex, convex: true, creaseAngle: n.creaseAngle, ccw: n.ccw, solid: n.solid,
    color: null, normal: null, texCoord: { nodeType: 'TextureCoordinate', line: n.line, column: n.column, point: tex },
    colorIndex: [], normalIndex: [], texCoordIndex: texIndex,
    colorPerVertex: true, normalPerVertex: true,
  } as IndexedFaceSetNode;
}

/** Each of the first `count` points (`stride` numbers each) as its length along the polyline from the first, over the whole length (0 to 1). */
function lengths(pts: readonly number[], stride: number, count: number): number[] {
  const out = [0];
  let total = 0;
  for (let i = 1; i < count; i++) {
    let d = 0;
    for (let a = 0; a < stride; a++) d += (pts[i * stride + a]! - pts[(i - 1) * stride + a]!) ** 2;
    out.push((total += Math.sqrt(d)));
  }
  return out.map((v, i) => (total > 0 ? v / total : i / Math.max(1, count - 1)));
}

/** Twice the signed area of the first `n` points of a cross-section (x z pairs). */
function signedArea(cs: readonly number[], n: number): number {
  let a = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    a += cs[i * 2]! * cs[j * 2 + 1]! - cs[j * 2]! * cs[i * 2 + 1]!;
  }
  return a;
}

/** Whether the quad a b c d lies in one plane (within rounding of its size). */
function flat(p: readonly number[], a: number, b: number, c: number, d: number): boolean {
  const v = (i: number, k: number): number => p[i * 3 + k]!;
  const ux = v(b, 0) - v(a, 0), uy = v(b, 1) - v(a, 1), uz = v(b, 2) - v(a, 2);
  const wx = v(c, 0) - v(a, 0), wy = v(c, 1) - v(a, 1), wz = v(c, 2) - v(a, 2);
  const tx = v(d, 0) - v(a, 0), ty = v(d, 1) - v(a, 1), tz = v(d, 2) - v(a, 2);
  const nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
  const nl = Math.hypot(nx, ny, nz);
  const size = Math.max(Math.hypot(ux, uy, uz), Math.hypot(wx, wy, wz), Math.hypot(tx, ty, tz));
  if (!(nl > 0)) return true; // a b c in a line: the quad is at most a triangle, and flat
  return Math.abs(nx * tx + ny * ty + nz * tz) / nl <= 1e-9 * size;
}
