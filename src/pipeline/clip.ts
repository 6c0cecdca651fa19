/**
 * Polygon clipping in homogeneous pixel space (X, Y, W), Sutherland–Hodgman
 * (1974), one plane at a time. Each vertex gets an outcode with two kinds
 * of bits: the picture's own planes (a polygon wholly outside one of them
 * is invisible and rejected) and the guard-band planes (only a polygon that
 * crosses one of those, or the near plane, is actually cut). Most polygons
 * of most frames pass with no clipping work at all.
 */

import { room } from '../base/buffers.js';
import type { View } from './view.js';

export const OUT_NEAR = 1;
export const OUT_LEFT = 2;
export const OUT_RIGHT = 4;
export const OUT_TOP = 8;
export const OUT_BOTTOM = 16;
const GUARD_LEFT = 32;
const GUARD_RIGHT = 64;
const GUARD_TOP = 128;
const GUARD_BOTTOM = 256;
/** Beyond the far plane (NavigationInfo visibilityLimit): both a picture plane and a cutting one. */
export const OUT_FAR = 512;

/** A polygon outside all vertices' common one of these is invisible. */
export const REJECT = OUT_NEAR | OUT_LEFT | OUT_RIGHT | OUT_TOP | OUT_BOTTOM | OUT_FAR;
/** A polygon with a vertex beyond one of these must be cut. */
export const CUT = OUT_NEAR | GUARD_LEFT | GUARD_RIGHT | GUARD_TOP | GUARD_BOTTOM | OUT_FAR;

/**
 * The outcode of (X, Y, W) against the near plane and the picture's and
 * guard band's sides; the far plane's bit (OUT_FAR) is the caller's to add
 * where there is one (farCodes), so a view without one pays nothing for it.
 */
export function outcode(X: number, Y: number, W: number, v: View): number {
  let c = 0;
  if (W < v.near) c |= OUT_NEAR;
  const w = v.width * W, h = v.height * W, g = v.guard * W;
  if (X < 0) { c |= OUT_LEFT; if (X < -g) c |= GUARD_LEFT; }
  if (X > w) { c |= OUT_RIGHT; if (X > w + g) c |= GUARD_RIGHT; }
  if (Y < 0) { c |= OUT_TOP; if (Y < -g) c |= GUARD_TOP; }
  if (Y > h) { c |= OUT_BOTTOM; if (Y > h + g) c |= GUARD_BOTTOM; }
  return c;
}

/** Adds OUT_FAR to the outcodes of the `count` points (X, Y, W, `stride` apart in xyw) beyond the far plane. */
export function farCodes(xyw: Float64Array, stride: number, count: number, codes: Uint16Array, far: number): void {
  for (let v = 0; v < count; v++) if (xyw[v * stride + 2]! > far) codes[v] = codes[v]! | OUT_FAR;
}

/** Signed distance-like value, ≥ 0 inside, of (X, Y, W) to one cutting plane. */
function inside(plane: number, X: number, Y: number, W: number, v: View): number {
  switch (plane) {
    case OUT_NEAR: return W - v.near;
    case OUT_FAR: return v.far - W;
    case GUARD_LEFT: return X + v.guard * W;
    case GUARD_RIGHT: return (v.width + v.guard) * W - X;
    case GUARD_TOP: return Y + v.guard * W;
    default: return (v.height + v.guard) * W - Y; // GUARD_BOTTOM
  }
}

const PLANES = [OUT_NEAR, GUARD_LEFT, GUARD_RIGHT, GUARD_TOP, GUARD_BOTTOM, OUT_FAR];

/**
 * What the clipper clips: records of `stride` values per vertex, X Y W
 * first; the first `linear` values are interpolated at a cut, and `cut`
 * sets the rest of a cut point from the vertex p its edge starts at
 * (`entering`: the edge runs on into the picture from the cut; else it
 * leaves, and the new edge runs along the cutting plane).
 */
export interface ClipRecord {
  readonly stride: number;
  readonly linear: number;
  cut(out: Float64Array, o: number, src: Float64Array, p: number, entering: boolean): void;
}

export class Clipper {
  /** Input and output: record.stride values per vertex; after clip() the result is in `points`. */
  points: Float64Array;
  private spare: Float64Array;
  private readonly stride: number;

  constructor(private readonly record: ClipRecord) {
    this.stride = record.stride;
    this.points = new Float64Array(64 * this.stride);
    this.spare = new Float64Array(64 * this.stride);
  }

  /** Makes room for a polygon of n vertices (each plane adds at most one). */
  reserve(n: number): void {
    const need = (n + PLANES.length) * this.stride;
    this.points = room(this.points, need);
    this.spare = room(this.spare, need);
  }

  /**
   * Clips the n-vertex polygon in `points` against the planes in `mask`
   * (bits of CUT); returns the new vertex count (0 when nothing remains).
   */
  clip(n: number, mask: number, v: View): number {
    const stride = this.stride, linear = this.record.linear, record = this.record;
    for (let k = 0; k < PLANES.length && n > 0; k++) {
      const plane = PLANES[k]!;
      if ((mask & plane) === 0) continue;
      const src = this.points, dst = this.spare;
      let m = 0;
      let p = (n - 1) * stride;
      let pd = inside(plane, src[p]!, src[p + 1]!, src[p + 2]!, v);
      for (let i = 0; i < n; i++) {
        const c = i * stride;
        const cd = inside(plane, src[c]!, src[c + 1]!, src[c + 2]!, v);
        if ((cd >= 0) !== (pd >= 0)) {
          // the edge crosses the plane: add the crossing point
          const t = pd / (pd - cd), o = m * stride;
          for (let j = 0; j < linear; j++) dst[o + j] = src[p + j]! + t * (src[c + j]! - src[p + j]!);
          // entering: the rest of this edge follows; leaving: the cut runs along the plane
          record.cut(dst, o, src, p, cd >= 0);
          m++;
        }
        if (cd >= 0) {
          const o = m * stride;
          for (let j = 0; j < stride; j++) dst[o + j] = src[c + j]!;
          m++;
        }
        p = c; pd = cd;
      }
      this.points = dst;
      this.spare = src;
      n = m >= 3 ? m : 0;
    }
    return n;
  }
}
