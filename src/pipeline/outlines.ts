/**
 * Outline masks: each polygon is anti-aliased on its own, so where several
 * faces of a surface share a pixel on its outline their partial coverages
 * compound (1 − Π(1 − aᵢ)) and the seam overlap, which makes faces reach
 * under their neighbours, counts the shared part twice: small round shapes
 * come out fat. A convex body's side seen from one place covers a convex
 * region of the screen (the projection of a convex set is convex), so it
 * can be drawn exactly as a graphics group whose faces reach past the
 * outline, masked by that region as one path, which is anti-aliased once
 * (SVG 1.1 §14.4: a mask applies to the group's rendering as a whole,
 * where a clip path is applied to each element).
 *
 * The face stage hands the points of each masked layer's outline to
 * `point` (its faces' corners there, before any edge moves), or for a
 * round primitive points of its true outline to `add` (faces/outline.ts);
 * `close` keeps their convex hull. Hulls are x y pairs in `xy`, hull m being [start[m], start[m+1]).
 * The arrays grow by doubling and are reused frame after frame.
 */

import { grow } from '../base/buffers.js';
import { convexHull } from '../math/hull.js';

export class Outlines {
  /** Hulls this frame. */
  count = 0;
  /** How far past the outline the faces of a masked layer reach, in pixels (FacePass.rimReach). */
  reach = 2;
  start = new Uint32Array(17);
  xy = new Float64Array(256);
  /** The points of the hull being collected, x y pairs, sorted in place when it closes. */
  private pts = new Float64Array(256);
  private n = 0;
  private open = false;
  /** The open hull's points are given (add), not the faces' corners (point). */
  private fixed = false;

  begin(): void {
    this.count = 0;
    this.start[0] = 0;
    this.n = 0;
    this.open = false;
  }

  /** Starts hull `count`; returns its index. */
  openHull(): number {
    if (this.open) this.close();
    this.open = true;
    this.fixed = false;
    this.n = 0;
    return this.count;
  }

  /** A corner of a face on the outline, before it moves (ignored when the outline is given). */
  point(x: number, y: number): void {
    if (!this.fixed) this.add(x, y);
  }

  /** From now until the hull closes, its points are given by add(), not taken from the faces' corners. */
  fix(): void {
    this.fixed = true;
  }

  /** Drops the points given so far: the faces' corners make the hull after all. */
  unfix(): void {
    this.fixed = false;
    this.n = 0;
  }

  add(x: number, y: number): void {
    if (!this.open || x !== x || y !== y) return;
    this.pts = grow(this.pts, (this.n + 1) * 2);
    this.pts[this.n * 2] = x;
    this.pts[this.n * 2 + 1] = y;
    this.n++;
  }

  /** Appends `count` hulls made elsewhere (a worker's: start and xy as this class keeps them); returns the index the first gets. */
  append(count: number, start: Uint32Array, xy: Float64Array): number {
    const m = this.count, base = this.start[m]!, v = start[count]!;
    this.start = grow(this.start, m + count + 1);
    this.xy = grow(this.xy, (base + v) * 2);
    for (let i = 1; i <= count; i++) this.start[m + i] = base + start[i]!;
    this.xy.set(xy.subarray(0, v * 2), base * 2);
    this.count = m + count;
    return m;
  }

  /** Closes the hull being collected: the convex hull of its points (math/hull.ts). */
  close(): void {
    if (!this.open) return;
    this.open = false;
    this.fixed = false;
    const m = this.count;
    this.start = grow(this.start, m + 2);
    const base = this.start[m]!;
    this.xy = grow(this.xy, (base + this.n + 1) * 2);
    const h = convexHull(this.pts, this.n, this.xy, base);
    this.start[m + 1] = base + (h >= 3 ? h : 0);
    this.count = m + 1;
  }
}
