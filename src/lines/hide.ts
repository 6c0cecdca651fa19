/**
 * Which parts of a line segment the frame's polygons cover, found exactly
 * and analytically in homogeneous pixel space (pipeline/view.ts): a point
 * of the segment is Q(t) = Q_a + t·(Q_b − Q_a), Q = (X, Y, W), linear in
 * the segment's own parameter t (so t is also its parameter in 3D).
 *
 * - Inside a polygon on screen: each edge (x0, y0) → (x1, y1) is a line
 *   of the screen; multiplied by W > 0 (the segment is clipped at the near
 *   plane first), the side test (x1 − x0)(Y − y0·W) − (y1 − y0)(X − x0·W)
 *   is linear in t.
 * - Behind the polygon's plane: the face's plane n·p = d (the mesh's own
 *   face plane, in object space) is g·Q = k in pixel space, with
 *   g = M⁻ᵀn and k = d + g·m for the shape's object → pixel map Q = M·p + m.
 *   Along the ray through Q the plane is met at λQ, λ = k / (g·Q), so the
 *   face is nearer where λ < 1; in t that is k·((1 − ε)·g·Q(t) − k) > 0,
 *   linear again.
 *
 * So a polygon covers one interval of t, found from the segment's ends
 * alone, with no per-pixel or per-sample work and no depth buffer.
 *
 * ε is the polygon offset rule: a face hides a point of a line only where
 * it is nearer than the point by more than ε of the point's depth, so a
 * line lying on a face (an outline over its own mesh, a mesh's edges) is
 * drawn, with no z-fighting, the way X3D browsers push filled polygons
 * back with glPolygonOffset. ε = 2⁻¹² (0.024 % of the depth: 2.4 mm at
 * 10 m).
 *
 * A polygon hides by its convex hull on screen: the frame's polygons are
 * convex faces, widened at shared edges by the seam overlap's wedges
 * (faces/seams.ts), which the hull covers, so a line is hidden at most the
 * seam overlap (0.5 px by default) past a face's true edge.
 *
 * Polygons are binned in a grid of screen cells; a segment visits the
 * cells it crosses (Amanatides & Woo's traversal) and tests the polygons
 * binned there, each once.
 */

import { grow, room } from '../base/buffers.js';
import { convexHull } from '../math/hull.js';
import type { Mesh } from '../geometry/mesh.js';
import type { Frame } from '../pipeline/frame.js';
import type { Outlines } from '../pipeline/outlines.js';
import type { View } from '../pipeline/view.js';
import type { ShapeInstance } from '../scene/state.js';

export const OFFSET = 2 ** -12;

/** Grid cells: PER_CELL times a polygon's mean box in area, and at most ENTRIES_PER_POLYGON cell entries per polygon in all (cells grow past it). */
const PER_CELL = 2;
const ENTRIES_PER_POLYGON = 16;

export class Hiders {
  /** Polygons that can hide: g (3) and k of each one's plane. */
  count = 0;
  private plane = new Float64Array(1024);
  /** Opacity of the polygon: 1 hides, less lets the line show through dimmed. */
  private alpha = new Float32Array(256);
  private box = new Float64Array(1024);
  /** Each hider's convex hull on screen, counter-clockwise as x y pairs: hider q's are outline[outlineStart[q] … outlineStart[q + 1]). */
  private outline = new Float64Array(1024);
  private outlineStart = new Uint32Array(257);
  /** Scratch of hull(): a face's corners, sorted there. */
  private hullPts = new Float64Array(64);
  /** Scratch of clipToOutline. */
  private clipA = new Float64Array(64);
  private clipB = new Float64Array(64);
  /** The grid: cells × rows of `cell` px; polygons of cell c are cellItems[cellStart[c] … cellStart[c + 1]). */
  private cell = 1;
  private cols = 0;
  private rows = 0;
  private cellStart = new Uint32Array(1);
  private cellItems = new Uint32Array(256);
  private stamp = new Uint32Array(256);
  private visit = 0;
  /** Per shape id: the frame's pixel matrix inverse-transposed (3 × 3) and the translation m, stamped with the build. */
  private shapeStamp = new Uint32Array(16);
  private shapeMap = new Float64Array(16 * 12);
  private builds = 0;
  /** Polygons a segment has met so far (scratch). */
  private candidates = new Uint32Array(64);
  /** Polygon–segment tests made since the last build. */
  tests = 0;

  /**
   * The frame's polygons as hiders: opaque and see-through faces of shapes
   * (not the sky, not hatching alone), each with its plane in pixel space.
   */
  build(frame: Frame, view: View, shapes: readonly ShapeInstance[], meshes: readonly (Mesh | null)[]): void {
    this.builds++;
    this.tests = 0;
    this.shapeStamp = room(this.shapeStamp, shapes.length);
    if (this.shapeStamp.length * 12 > this.shapeMap.length) this.shapeMap = new Float64Array(this.shapeStamp.length * 12);
    const n = frame.count;
    this.plane = room(this.plane, n * 4);
    this.alpha = room(this.alpha, n);
    this.box = room(this.box, n * 4);
    let h = 0, o = 0;
    const xy = frame.xy, start = frame.start;
    this.outlineStart = room(this.outlineStart, n + 1);
    this.outline = room(this.outline, start[n]! * 2);
    this.outlineStart[0] = 0;
    for (let p = 0; p < n; p++) {
      const id = frame.shape[p]!;
      if (id < 0 || frame.paint[p] === 2 || !(frame.alpha[p]! > 0)) continue;
      const mesh = meshes[id];
      if (!mesh) continue;
      const face = frame.face[p]!;
      const map = this.mapOf(shapes[id]!, view), M = this.shapeMap;
      const nx = mesh.facePlanes[face * 4]!, ny = mesh.facePlanes[face * 4 + 1]!, nz = mesh.facePlanes[face * 4 + 2]!, d = mesh.facePlanes[face * 4 + 3]!;
      const gx = M[map]! * nx + M[map + 1]! * ny + M[map + 2]! * nz;
      const gy = M[map + 3]! * nx + M[map + 4]! * ny + M[map + 5]! * nz;
      const gw = M[map + 6]! * nx + M[map + 7]! * ny + M[map + 8]! * nz;
      const k = d + gx * M[map + 9]! + gy * M[map + 10]! + gw * M[map + 11]!;
      if (!(Math.abs(k) > 0) || !Number.isFinite(k)) continue;
      // the outline's hull and its screen box
      const a = start[p]!, b = start[p + 1]!;
      if (b - a < 3) continue;
      let m = this.hull(xy, a, b, o);
      // a face of a shape drawn masked by its outline reaches past it, under the mask: it hides only within it
      if (m >= 3 && frame.mask[p]! >= 0) m = this.clipToOutline(o, m, frame.outlines, frame.mask[p]!);
      if (m < 3) continue;
      let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
      for (let i = o; i < o + m; i++) {
        const x = this.outline[i * 2]!, y = this.outline[i * 2 + 1]!;
        if (x < x0) x0 = x;
        if (x > x1) x1 = x;
        if (y < y0) y0 = y;
        if (y > y1) y1 = y;
      }
      o += m;
      this.outlineStart[h + 1] = o;
      this.plane[h * 4] = gx; this.plane[h * 4 + 1] = gy; this.plane[h * 4 + 2] = gw; this.plane[h * 4 + 3] = k;
      this.alpha[h] = frame.alpha[p]!;
      this.box[h * 4] = x0; this.box[h * 4 + 1] = y0; this.box[h * 4 + 2] = x1; this.box[h * 4 + 3] = y1;
      h++;
    }
    this.count = h;
    this.bin(frame.width, frame.height);
    this.stamp = room(this.stamp, h);
    this.stamp.fill(0, 0, h);
    this.visit = 0;
  }

  /**
   * The hull at outline[o …] (m corners, positive signed area) cut to the
   * inside of outline `k` of `outlines` (convex, the same way round), each
   * of whose edges cuts it in turn (Sutherland–Hodgman); returns its corners.
   */
  private clipToOutline(o: number, m: number, outlines: Outlines, k: number): number {
    const oxy = outlines.xy, a = outlines.start[k]!, b = outlines.start[k + 1]!;
    if (b - a < 3) return m;
    this.clipA = room(this.clipA, 2 * (m + b - a));
    this.clipB = room(this.clipB, 2 * (m + b - a));
    let src = this.clipA, dst = this.clipB;
    src.set(this.outline.subarray(o * 2, (o + m) * 2));
    for (let e = a; e < b && m >= 3; e++) {
      const f = e + 1 < b ? e + 1 : a;
      const ex = oxy[e * 2]!, ey = oxy[e * 2 + 1]!, dx = oxy[f * 2]! - ex, dy = oxy[f * 2 + 1]! - ey;
      // inside: to the left of the edge, as the hull's own corners are of its edges
      let out = 0, px = src[(m - 1) * 2]!, py = src[(m - 1) * 2 + 1]!, ps = dx * (py - ey) - dy * (px - ex), all = true;
      for (let i = 0; i < m; i++) if (dx * (src[i * 2 + 1]! - ey) - dy * (src[i * 2]! - ex) < 0) { all = false; break; }
      if (all) continue;
      for (let i = 0; i < m; i++) {
        const x = src[i * 2]!, y = src[i * 2 + 1]!, cs = dx * (y - ey) - dy * (x - ex);
        if ((cs >= 0) !== (ps >= 0)) {
          const t = ps / (ps - cs);
          dst[out * 2] = px + t * (x - px); dst[out * 2 + 1] = py + t * (y - py); out++;
        }
        if (cs >= 0) { dst[out * 2] = x; dst[out * 2 + 1] = y; out++; }
        px = x; py = y; ps = cs;
      }
      const swap = src; src = dst; dst = swap;
      m = out;
    }
    this.outline = grow(this.outline, (o + m) * 2);
    this.outline.set(src.subarray(0, m * 2), o * 2);
    return m;
  }

  /**
   * The convex hull of vertices a … b − 1 of xy (Andrew's monotone chain),
   * written at outline[o …] with positive signed area; returns its corners.
   */
  private hull(xy: Float64Array, a: number, b: number, o: number): number {
    const n = b - a;
    this.hullPts = room(this.hullPts, 2 * n);
    this.hullPts.set(xy.subarray(a * 2, b * 2));
    // clipToOutline may have left the hulls before more corners than their faces
    this.outline = grow(this.outline, (o + n + 1) * 2);
    return convexHull(this.hullPts, n, this.outline, o);
  }

  /** Shape s's pixel map inverse-transposed and its translation, at an offset into shapeMap (computed once per build). */
  private mapOf(s: ShapeInstance, view: View): number {
    const o = s.id * 12, M = this.shapeMap;
    if (this.shapeStamp[s.id] === this.builds) return o;
    this.shapeStamp[s.id] = this.builds;
    // rows X, Y, W of viewProjection · object
    const v = view.viewProjection, m = s.object;
    const r = (row: number, col: number): number =>
      v[row]! * m[col * 4]! + v[4 + row]! * m[col * 4 + 1]! + v[8 + row]! * m[col * 4 + 2]! + v[12 + row]! * m[col * 4 + 3]!;
    const a = r(0, 0), b = r(0, 1), c = r(0, 2), d = r(1, 0), e = r(1, 1), f = r(1, 2), g = r(3, 0), h = r(3, 1), i = r(3, 2);
    const A = e * i - f * h, B = f * g - d * i, C = d * h - e * g;
    const det = a * A + b * B + c * C;
    const q = det !== 0 ? 1 / det : 0;
    // (M⁻¹)ᵀ: the cofactor matrix over the determinant
    M[o] = A * q; M[o + 1] = B * q; M[o + 2] = C * q;
    M[o + 3] = (c * h - b * i) * q; M[o + 4] = (a * i - c * g) * q; M[o + 5] = (b * g - a * h) * q;
    M[o + 6] = (b * f - c * e) * q; M[o + 7] = (c * d - a * f) * q; M[o + 8] = (a * e - b * d) * q;
    M[o + 9] = r(0, 3); M[o + 10] = r(1, 3); M[o + 11] = r(3, 3);
    return o;
  }

  /** The grid: square cells sized for about PER_CELL polygons each, coarser while the entries would pass their budget. */
  private bin(width: number, height: number): void {
    const h = this.count, box = this.box;
    // cells sized for the polygons' own mean box (faces crowd where the scene is, not over the whole picture)
    let area = 0;
    for (let q = 0; q < h; q++) area += Math.max(1, box[q * 4 + 2]! - box[q * 4]!) * Math.max(1, box[q * 4 + 3]! - box[q * 4 + 1]!);
    let cell = Math.max(4, Math.ceil(Math.sqrt((area / Math.max(1, h)) * PER_CELL)));
    let cols = 0, rows = 0, entries = 0;
    for (;;) {
      cols = Math.max(1, Math.ceil(width / cell));
      rows = Math.max(1, Math.ceil(height / cell));
      entries = 0;
      for (let q = 0; q < h; q++) {
        const o = this.span(q, cell, cols, rows);
        if (o[2]! >= o[0]! && o[3]! >= o[1]!) entries += (o[2]! - o[0]! + 1) * (o[3]! - o[1]! + 1);
      }
      if (entries <= ENTRIES_PER_POLYGON * h + 4096 || (cols === 1 && rows === 1)) break;
      cell *= 2;
    }
    this.cell = cell;
    this.cols = cols;
    this.rows = rows;
    const cells = cols * rows;
    this.cellStart = room(this.cellStart, cells + 1);
    const start = this.cellStart;
    start.fill(0, 0, cells + 1);
    for (let q = 0; q < h; q++) {
      const o = this.span(q, cell, cols, rows);
      for (let r = o[1]!; r <= o[3]!; r++) for (let c = o[0]!; c <= o[2]!; c++) { const i = r * cols + c + 1; start[i] = start[i]! + 1; }
    }
    for (let c = 0; c < cells; c++) start[c + 1] = start[c + 1]! + start[c]!;
    this.cellItems = room(this.cellItems, entries);
    const at = this.cursor = room(this.cursor, cells);
    at.set(start.subarray(0, cells));
    for (let q = 0; q < h; q++) {
      const o = this.span(q, cell, cols, rows);
      for (let r = o[1]!; r <= o[3]!; r++) for (let c = o[0]!; c <= o[2]!; c++) { const i = r * cols + c; this.cellItems[at[i]!] = q; at[i] = at[i]! + 1; }
    }
  }

  private cursor = new Uint32Array(1);
  private readonly spanOut = new Int32Array(4);

  /** The cells hider q's box covers: first column, first row, last column, last row (empty when last < first). */
  private span(q: number, cell: number, cols: number, rows: number): Int32Array {
    const b = this.box, o = this.spanOut;
    o[0] = Math.max(0, Math.floor(b[q * 4]! / cell));
    o[1] = Math.max(0, Math.floor(b[q * 4 + 1]! / cell));
    o[2] = Math.min(cols - 1, Math.floor(b[q * 4 + 2]! / cell));
    o[3] = Math.min(rows - 1, Math.floor(b[q * 4 + 3]! / cell));
    return o;
  }

  /**
   * The intervals of t in [t0, t1] that polygons cover, for the segment
   * with homogeneous ends A and B (X Y W) whose on-screen ends (at t0 and
   * t1) are (sx0, sy0) and (sx1, sy1): written to `out` as t_start t_end
   * opacity triples; returns how many.
   */
  cover(
    ax: number, ay: number, aw: number, bx: number, by: number, bw: number, t0: number, t1: number,
    sx0: number, sy0: number, sx1: number, sy1: number, out: Intervals,
  ): number {
    if (this.count === 0) return 0;
    const found = this.gather(sx0, sy0, sx1, sy1);
    const xy = this.outline, start = this.outlineStart, box = this.box;
    const minX = Math.min(sx0, sx1), maxX = Math.max(sx0, sx1), minY = Math.min(sy0, sy1), maxY = Math.max(sy0, sy1);
    let n = 0, tests = 0;
    for (let i = 0; i < found; i++) {
      const q = this.candidates[i]!;
      // boxes apart on screen: nothing to test
      if (box[q * 4]! > maxX || box[q * 4 + 2]! < minX || box[q * 4 + 1]! > maxY || box[q * 4 + 3]! < minY) continue;
      tests++;
      let lo = t0, hi = t1;
      // behind the plane (each test narrows [lo, hi] to where its linear function is not negative)
      const P = this.plane, gx = P[q * 4]!, gy = P[q * 4 + 1]!, gw = P[q * 4 + 2]!, k = P[q * 4 + 3]!;
      const sk = k > 0 ? 1 : -1, e1 = 1 - OFFSET;
      const da = sk * (e1 * (gx * ax + gy * ay + gw * aw) - k), db = sk * (e1 * (gx * bx + gy * by + gw * bw) - k);
      if (da < 0 || db < 0) {
        if (da < 0 && db < 0) continue;
        const t = da / (da - db);
        if (da < 0) { if (t > lo) lo = t; } else if (t < hi) hi = t;
        if (!(lo < hi)) continue;
      }
      // inside each edge
      const a = start[q]!, b = start[q + 1]!;
      for (let v = a; v < b; v++) {
        const w = v + 1 < b ? v + 1 : a;
        const x0 = xy[v * 2]!, y0 = xy[v * 2 + 1]!, ex = xy[w * 2]! - x0, ey = xy[w * 2 + 1]! - y0;
        const ea = ex * (ay - y0 * aw) - ey * (ax - x0 * aw);
        const eb = ex * (by - y0 * bw) - ey * (bx - x0 * bw);
        if (ea >= 0 && eb >= 0) continue;
        if (ea < 0 && eb < 0) { hi = lo; break; }
        const t = ea / (ea - eb);
        if (ea < 0) { if (t > lo) lo = t; } else if (t < hi) hi = t;
        if (!(lo < hi)) break;
      }
      if (!(lo < hi)) continue;
      out.add(n++, lo, hi, this.alpha[q]!);
    }
    this.tests += tests;
    return n;
  }

  /** Whether a dot at homogeneous Q (X Y W), on screen at (sx, sy), is covered: the opacity over it (0 for none, 1 hidden). */
  coverDot(x: number, y: number, w: number, sx: number, sy: number): number {
    if (this.count === 0) return 0;
    const found = this.gather(sx, sy, sx, sy);
    const xy = this.outline, start = this.outlineStart;
    let through = 1;
    this.tests += found;
    for (let i = 0; i < found && through > 0; i++) {
      const q = this.candidates[i]!;
      const P = this.plane, k = P[q * 4 + 3]!;
      const sk = k > 0 ? 1 : -1;
      if (!(sk * ((1 - OFFSET) * (P[q * 4]! * x + P[q * 4 + 1]! * y + P[q * 4 + 2]! * w) - k) > 0)) continue;
      const a = start[q]!, b = start[q + 1]!;
      let inside = true;
      for (let v = a; v < b && inside; v++) {
        const u = v + 1 < b ? v + 1 : a;
        const x0 = xy[v * 2]!, y0 = xy[v * 2 + 1]!;
        inside = (xy[u * 2]! - x0) * (sy - y0) - (xy[u * 2 + 1]! - y0) * (sx - x0) >= 0;
      }
      if (inside) through *= 1 - this.alpha[q]!;
    }
    return 1 - through;
  }

  /** The hiders binned in the cells the screen segment crosses, each once, into `candidates`; returns how many. */
  private gather(x0: number, y0: number, x1: number, y1: number): number {
    this.visit++;
    if (this.visit === 0xffffffff) { this.stamp.fill(0); this.visit = 1; }
    const cell = this.cell, cols = this.cols, rows = this.rows;
    const clampC = (v: number): number => Math.min(cols - 1, Math.max(0, Math.floor(v / cell)));
    const clampR = (v: number): number => Math.min(rows - 1, Math.max(0, Math.floor(v / cell)));
    let c = clampC(x0), r = clampR(y0);
    const cEnd = clampC(x1), rEnd = clampR(y1);
    const dx = x1 - x0, dy = y1 - y0;
    const stepC = dx > 0 ? 1 : -1, stepR = dy > 0 ? 1 : -1;
    // t at which the segment crosses the next column and row line, and the t per cell
    const tdC = dx !== 0 ? Math.abs(cell / dx) : Infinity, tdR = dy !== 0 ? Math.abs(cell / dy) : Infinity;
    let tC = dx !== 0 ? ((dx > 0 ? (c + 1) * cell : c * cell) - x0) / dx : Infinity;
    let tR = dy !== 0 ? ((dy > 0 ? (r + 1) * cell : r * cell) - y0) / dy : Infinity;
    let n = 0;
    for (let guard = cols + rows + 2; guard > 0; guard--) {
      n = this.take(r * cols + c, n);
      // past the segment's end (its last cell, or beyond it by rounding)
      if ((c === cEnd && r === rEnd) || Math.min(tC, tR) > 1) break;
      if (tC < tR) { c += stepC; tC += tdC; } else { r += stepR; tR += tdR; }
      if (c < 0 || c >= cols || r < 0 || r >= rows) break;
    }
    return n;
  }

  private take(cellIndex: number, n: number): number {
    const items = this.cellItems, a = this.cellStart[cellIndex]!, b = this.cellStart[cellIndex + 1]!;
    if (n + b - a > this.candidates.length) this.candidates = grow(this.candidates, n + b - a);
    const stamp = this.stamp, visit = this.visit, out = this.candidates;
    for (let i = a; i < b; i++) {
      const q = items[i]!;
      if (stamp[q] === visit) continue;
      stamp[q] = visit;
      out[n++] = q;
    }
    return n;
  }
}

/** The upper end set by keep(). */
let _hi = 0;

/** The upper end of the interval the last keep() left. */
export const keptHi = (): number => _hi;

/**
 * [lo, hi] narrowed to where the linear function with value fa at t = 0
 * and fb at t = 1 is not negative: returns the new lo, leaves the new hi
 * in _hi (empty: lo ≥ hi).
 */
export function keep(fa: number, fb: number, lo: number, hi: number): number {
  _hi = hi;
  if (fa >= 0 && fb >= 0) return lo;
  if (fa < 0 && fb < 0) { _hi = 0; return 1; }
  const t = fa / (fa - fb);
  if (fa < 0) return Math.max(lo, t);
  _hi = Math.min(hi, t);
  return lo;
}

/** Covered intervals of one segment: t_start t_end opacity each, in scratch that grows. */
export class Intervals {
  v = new Float64Array(96);
  add(i: number, lo: number, hi: number, alpha: number): void {
    this.v = grow(this.v, (i + 1) * 3);
    this.v[i * 3] = lo;
    this.v[i * 3 + 1] = hi;
    this.v[i * 3 + 2] = alpha;
  }
}
