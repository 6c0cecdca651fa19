/**
 * The line stage: IndexedLineSet, LineSet and PointSet drawn after the
 * faces, as strokes and dots over them (pipeline/strokes.ts), with what
 * the faces hide taken out exactly (./hide.ts). Per shape and frame:
 *
 *   1. cull the shape by its bounding sphere, as faces are;
 *   2. each corner to homogeneous pixels (X Y W), and its colour: unlit,
 *      the Color node's or else the Material's emissiveColor (white with
 *      no Material), with the Material's transparency and a ColorRGBA's
 *      alpha, and fog at the corner (11.4.4, 12.4.4, 24.4.1);
 *   3. each segment clipped in homogeneous space to the near (and far)
 *      plane and the picture plus a margin, then cut where polygons cover
 *      it — hidden behind an opaque face, dimmed behind a see-through one;
 *   4. the visible pieces split where the colour, interpolated along the
 *      segment in 3D (so perspective-correct), moves by more than the
 *      shading tolerance: each piece has one colour, and the writers draw
 *      one path per colour, width and dash pattern.
 *
 * Widths and dashes come from LineProperties (12.4.3: linewidthScaleFactor
 * times 1 px, linetype 1–5), dot sizes from PointProperties (12.4.6); both
 * are in pixels, whatever the distance, as in X3D browsers.
 */

import { grow, room } from '../base/buffers.js';
import type { Mesh } from '../geometry/mesh.js';
import type { Frame, FrameStats } from '../pipeline/frame.js';
import type { Strokes } from '../pipeline/strokes.js';
import type { View } from '../pipeline/view.js';
import type { ShapeInstance } from '../scene/state.js';
import type { FogState } from '../shade/fog.js';
import type { StrokeGeometryNode } from '../x3d/graph.js';
import { resolveStrokes, type ResolvedStrokes } from '../x3d/strokes.js';
import { Hiders, Intervals, keep, keptHi } from './hide.js';

/** Polygon–segment tests per frame; past it the remaining lines are drawn whole, over the faces (FrameStats.strokesUnhidden). */
export const TEST_BUDGET = 1e7;
/** A segment is cut into at most this many pieces of one colour. */
const MAX_BANDS = 64;
/** A face at least this opaque hides what is behind it. */
const OPAQUE = 1 - 1 / 64;

export class LineStage {
  private resolved: (ResolvedStrokes | null)[] = [];
  private versions = new Int32Array(0);
  /** X Y W per corner of the shape being drawn, and r g b a. */
  private clip = new Float64Array(0);
  private rgba = new Float64Array(0);
  private readonly hiders = new Hiders();
  private readonly cover = new Intervals();
  /** Sweep scratch: opaque intervals' starts and ends; see-through intervals (t t opacity) and their boundaries. */
  private starts = new Float64Array(64);
  private ends = new Float64Array(64);
  private marks = new Float64Array(64);
  private readonly m = new Float64Array(12);
  private readonly rgb = new Float64Array(3);
  private stats: FrameStats | null = null;

  /**
   * Draws the scene's line and point shapes into frame.strokes, hidden by
   * the frame's polygons (drawn already). `tolerance` is the shading
   * tolerance, 0–1 per channel.
   */
  draw(frame: Frame, view: View, shapes: readonly ShapeInstance[], meshes: readonly (Mesh | null)[], fog: FogState, tolerance: number): void {
    const out = frame.strokes, stats = frame.stats;
    this.stats = stats;
    let built = false;
    for (const s of shapes) {
      if (s.kind !== 'strokes' || !s.drawable) continue;
      const b = s.bounds;
      if (view.sphereOutside(b[0]!, b[1]!, b[2]!, b[3]!) || view.sphereBeyond(b) || fog.beyond(b[0]!, b[1]!, b[2]!, b[3]!)) {
        stats.shapesCulled++;
        continue;
      }
      const r = this.strokesOf(s);
      if (r.segments === 0) continue;
      if (!built) { this.hiders.build(frame, view, shapes, meshes); built = true; }
      this.corners(s, r, view, fog);
      if (r.dots) this.dots(s, r, view, out);
      else this.lines(s, r, view, out, Math.max(tolerance, 0.5 / 255));
    }
    if (built) stats.strokeTests = this.hiders.tests;
    out.finish();
  }

  private strokesOf(s: ShapeInstance): ResolvedStrokes {
    if (this.versions.length <= s.id) {
      const v = new Int32Array(Math.max(16, (s.id + 1) * 2)).fill(-1);
      v.set(this.versions);
      this.versions = v;
    }
    const cached = this.resolved[s.id];
    if (cached && this.versions[s.id] === s.geometryVersion) return cached;
    const r = resolveStrokes(s.geometry as StrokeGeometryNode);
    this.resolved[s.id] = r;
    this.versions[s.id] = s.geometryVersion;
    return r;
  }

  /** Every corner of the shape to X Y W, and its colour this frame. */
  private corners(s: ShapeInstance, r: ResolvedStrokes, view: View, fog: FogState): void {
    const n = r.points.length / 3, m = this.m, v = view.viewProjection, o = s.object;
    for (let row = 0, k = 0; row < 4; row++) {
      if (row === 2) continue;
      for (let col = 0; col < 4; col++, k++) {
        m[k] = v[row]! * o[col * 4]! + v[4 + row]! * o[col * 4 + 1]! + v[8 + row]! * o[col * 4 + 2]! + v[12 + row]! * o[col * 4 + 3]!;
      }
    }
    this.clip = room(this.clip, n * 3);
    this.rgba = room(this.rgba, n * 4);
    const p = r.points, c = this.clip, rgba = this.rgba, cols = r.colors, mat = s.material;
    const alpha = 1 - mat.transparency, e = mat.emissive, rgb = this.rgb;
    for (let i = 0; i < n; i++) {
      const x = p[i * 3]!, y = p[i * 3 + 1]!, z = p[i * 3 + 2]!;
      c[i * 3] = m[0]! * x + m[1]! * y + m[2]! * z + m[3]!;
      c[i * 3 + 1] = m[4]! * x + m[5]! * y + m[6]! * z + m[7]!;
      c[i * 3 + 2] = m[8]! * x + m[9]! * y + m[10]! * z + m[11]!;
      const own = cols !== null && cols[i * 4 + 3]! >= 0;
      rgb[0] = own ? cols[i * 4]! : e[0]!;
      rgb[1] = own ? cols[i * 4 + 1]! : e[1]!;
      rgb[2] = own ? cols[i * 4 + 2]! : e[2]!;
      if (fog.on) {
        fog.apply(rgb, 0, o[0]! * x + o[4]! * y + o[8]! * z + o[12]!, o[1]! * x + o[5]! * y + o[9]! * z + o[13]!,
          o[2]! * x + o[6]! * y + o[10]! * z + o[14]!);
      }
      rgba[i * 4] = rgb[0]!;
      rgba[i * 4 + 1] = rgb[1]!;
      rgba[i * 4 + 2] = rgb[2]!;
      rgba[i * 4 + 3] = alpha * (own ? cols[i * 4 + 3]! : 1);
    }
  }

  private dots(s: ShapeInstance, r: ResolvedStrokes, view: View, out: Strokes): void {
    const n = r.points.length / 3, c = this.clip, rgba = this.rgba, line = s.line, att = line.attenuation;
    const attenuated = att[0] !== 1 || att[1] !== 0 || att[2] !== 0;
    const far = view.far, w = view.width, h = view.height, o = s.object, p = r.points, e = view.eye;
    for (let i = 0; i < n; i++) {
      const W = c[i * 3 + 2]!;
      if (!(W >= view.near) || W > far) continue;
      let size = line.pointScale;
      if (attenuated) {
        const x = p[i * 3]!, y = p[i * 3 + 1]!, z = p[i * 3 + 2]!;
        const d = Math.hypot(o[0]! * x + o[4]! * y + o[8]! * z + o[12]! - e[0]!, o[1]! * x + o[5]! * y + o[9]! * z + o[13]! - e[1]!,
          o[2]! * x + o[6]! * y + o[10]! * z + o[14]! - e[2]!);
        size /= att[0]! + att[1]! * d + att[2]! * d * d;
      }
      size = Math.min(line.pointMax, Math.max(line.pointMin, size));
      if (!(size > 0)) continue;
      const sx = c[i * 3]! / W, sy = c[i * 3 + 1]! / W;
      if (sx < -size || sx > w + size || sy < -size || sy > h + size) continue;
      this.stats!.dots++;
      const through = 1 - this.hiders.coverDot(c[i * 3]!, c[i * 3 + 1]!, W, sx, sy);
      const a = rgba[i * 4 + 3]! * through;
      if (!(a > 1 / 64)) continue;
      const style = out.styleOf(packColor(rgba, i * 4), a, size, 0);
      out.piece(sx, sy, size, 0, style, s.id);
    }
  }

  private lines(s: ShapeInstance, r: ResolvedStrokes, view: View, out: Strokes, tolerance: number): void {
    const c = this.clip, starts = r.starts, line = s.line, hiders = this.hiders;
    const width = line.applied ? line.widthScale : 1;
    const type = line.applied && line.linetype >= 1 && line.linetype <= 5 ? line.linetype : 1;
    const margin = width / 2 + 2, right = view.width + margin, bottom = view.height + margin, near = view.near, far = view.far;
    for (let l = 0; l + 1 < starts.length; l++) {
      for (let i = starts[l]!; i + 1 < starts[l + 1]!; i++) {
        const j = i + 1;
        const ax = c[i * 3]!, ay = c[i * 3 + 1]!, aw = c[i * 3 + 2]!, bx = c[j * 3]!, by = c[j * 3 + 1]!, bw = c[j * 3 + 2]!;
        this.stats!.segments++;
        // clip to the near and far planes and the picture, in homogeneous space
        let lo = keep(aw - near, bw - near, 0, 1), hi = keptHi();
        if (far !== Infinity && lo < hi) { lo = keep(far - aw, far - bw, lo, hi); hi = keptHi(); }
        if (lo < hi) { lo = keep(ax + margin * aw, bx + margin * bw, lo, hi); hi = keptHi(); }
        if (lo < hi) { lo = keep(right * aw - ax, right * bw - bx, lo, hi); hi = keptHi(); }
        if (lo < hi) { lo = keep(ay + margin * aw, by + margin * bw, lo, hi); hi = keptHi(); }
        if (lo < hi) { lo = keep(bottom * aw - ay, bottom * bw - by, lo, hi); hi = keptHi(); }
        if (!(lo < hi)) continue;
        const x0 = at(ax, bx, lo), y0 = at(ay, by, lo), w0 = at(aw, bw, lo);
        const x1 = at(ax, bx, hi), y1 = at(ay, by, hi), w1 = at(aw, bw, hi);
        let n = 0;
        if (hiders.tests < TEST_BUDGET) n = hiders.cover(ax, ay, aw, bx, by, bw, lo, hi, x0 / w0, y0 / w0, x1 / w1, y1 / w1, this.cover);
        else this.stats!.strokesUnhidden++;
        this.visible(s, i, j, lo, hi, n, width, type, tolerance, out);
      }
    }
  }

  /**
   * The parts of segment i → j (within [lo, hi]) not wholly hidden by the n
   * covering intervals, each with the opacity left over it, cut into
   * pieces of one colour. Opaque intervals are merged by sorting their
   * starts and ends (O(n log n): a segment behind thousands of faces stays
   * cheap); see-through ones are few, and dim each open stretch by the
   * product of their opacities.
   */
  private visible(s: ShapeInstance, i: number, j: number, lo: number, hi: number, n: number, width: number, type: number,
    tolerance: number, out: Strokes): void {
    if (n === 0) { this.bands(s, i, j, lo, hi, 1, width, type, tolerance, out); return; }
    const cv = this.cover.v;
    this.starts = grow(this.starts, n);
    this.ends = grow(this.ends, n);
    this.marks = grow(this.marks, n * 3 + 2);
    let opaque = 0, clear = 0;
    for (let k = 0; k < n; k++) {
      if (cv[k * 3 + 2]! >= OPAQUE) { this.starts[opaque] = cv[k * 3]!; this.ends[opaque++] = cv[k * 3 + 1]!; }
      else { this.marks[clear * 3] = cv[k * 3]!; this.marks[clear * 3 + 1] = cv[k * 3 + 1]!; this.marks[clear * 3 + 2] = cv[k * 3 + 2]!; clear++; }
    }
    const st = this.starts.subarray(0, opaque).sort(), en = this.ends.subarray(0, opaque).sort();
    // sweep: the stretches where no opaque interval is open
    let open = 0, a = 0, b = 0, from = lo;
    while (a < opaque || b < opaque) {
      if (a < opaque && st[a]! <= en[b]!) {
        if (open++ === 0 && st[a]! > from) this.dimmed(s, i, j, from, Math.min(hi, st[a]!), clear, width, type, tolerance, out);
        a++;
      } else {
        if (--open === 0) from = Math.max(from, en[b]!);
        b++;
      }
    }
    if (from < hi) this.dimmed(s, i, j, from, hi, clear, width, type, tolerance, out);
  }

  /** An open stretch [lo, hi] of segment i → j, dimmed where the `clear` see-through intervals (in marks) lie over it. */
  private dimmed(s: ShapeInstance, i: number, j: number, lo: number, hi: number, clear: number, width: number, type: number,
    tolerance: number, out: Strokes): void {
    if (!(hi > lo)) return;
    if (clear === 0) { this.bands(s, i, j, lo, hi, 1, width, type, tolerance, out); return; }
    const mk = this.marks;
    // boundaries of the see-through intervals inside [lo, hi], sorted, after the intervals themselves
    const base = clear * 3;
    let m = 0;
    this.marks = grow(this.marks, base + clear * 2 + 2);
    const bd = this.marks;
    bd[base + m++] = lo;
    bd[base + m++] = hi;
    for (let k = 0; k < clear; k++) {
      const u = mk[k * 3]!, v = mk[k * 3 + 1]!;
      if (u > lo && u < hi) bd[base + m++] = u;
      if (v > lo && v < hi) bd[base + m++] = v;
    }
    const cuts = bd.subarray(base, base + m).sort();
    let runStart = lo, runThrough = -1;
    for (let c = 0; c + 1 < m; c++) {
      const u = cuts[c]!, v = cuts[c + 1]!;
      if (!(v > u)) continue;
      const mid = (u + v) / 2;
      let through = 1;
      for (let k = 0; k < clear && through > 0; k++) if (bd[k * 3]! < mid && mid < bd[k * 3 + 1]!) through *= 1 - bd[k * 3 + 2]!;
      through = Math.round(through * 32) / 32;
      if (through !== runThrough) {
        if (runThrough > 0) this.bands(s, i, j, runStart, u, runThrough, width, type, tolerance, out);
        runStart = u;
        runThrough = through;
      }
    }
    if (runThrough > 0) this.bands(s, i, j, runStart, hi, runThrough, width, type, tolerance, out);
  }

  /** Segment i → j over [lo, hi], seen through opacity `through`, as pieces of one colour each. */
  private bands(s: ShapeInstance, i: number, j: number, lo: number, hi: number, through: number, width: number, type: number,
    tolerance: number, out: Strokes): void {
    const rgba = this.rgba, c = this.clip;
    let most = 0;
    for (let ch = 0; ch < 4; ch++) most = Math.max(most, Math.abs(rgba[j * 4 + ch]! - rgba[i * 4 + ch]!));
    const bands = Math.min(MAX_BANDS, Math.max(1, Math.ceil(most / (2 * tolerance))));
    const ax = c[i * 3]!, ay = c[i * 3 + 1]!, aw = c[i * 3 + 2]!, bx = c[j * 3]!, by = c[j * 3 + 1]!, bw = c[j * 3 + 2]!;
    let u = lo;
    while (u < hi) {
      const band = Math.min(bands - 1, Math.floor(u * bands));
      const v = Math.min(hi, (band + 1) / bands);
      const mid = (band + 0.5) / bands;
      const a = lerp(rgba[i * 4 + 3]!, rgba[j * 4 + 3]!, mid) * through;
      if (a > 1 / 64) {
        const color = bands === 1 ? packColor(rgba, i * 4, rgba, j * 4, 0.5) : packColor(rgba, i * 4, rgba, j * 4, mid);
        const style = out.styleOf(color, a, width, type);
        const wu = at(aw, bw, u), wv = at(aw, bw, v);
        out.piece(at(ax, bx, u) / wu, at(ay, by, u) / wu, at(ax, bx, v) / wv, at(ay, by, v) / wv, style, s.id);
      }
      if (v <= u) break;
      u = v;
    }
  }
}

/** The value at t of what is a at 0 and b at 1, exact at both ends (so pieces meeting at a corner meet exactly). */
function at(a: number, b: number, t: number): number {
  return t === 0 ? a : t === 1 ? b : a + t * (b - a);
}

const lerp = (a: number, b: number, t: number): number => a + t * (b - a);

/** One channel 0–255 of a → b at t, clamped. */
const channel = (a: number, b: number, t: number): number => Math.round(Math.min(1, Math.max(0, a + t * (b - a))) * 255);

/** 0xRRGGBB of colour a (at index ia), or of a → b at t (no closure: it runs per piece). */
function packColor(a: Float64Array, ia: number, b: Float64Array = a, ib: number = ia, t = 0): number {
  return (channel(a[ia]!, b[ib]!, t) << 16) | (channel(a[ia + 1]!, b[ib + 1]!, t) << 8) | channel(a[ia + 2]!, b[ib + 2]!, t);
}
