/**
 * Batches: the frame's polygons gathered into as few SVG elements as the
 * picture allows. A browser pays for every element it styles, lays out and
 * paints, far more than for the corners in it (BENCHMARKS.md, the timing
 * table), so polygons that share a fill are drawn as the subpaths of one
 * <path> wherever that paints the same picture as the draw order.
 *
 * Painting two polygons in the other order changes nothing where they do
 * not overlap. Batches are painted in the order they are made. Going
 * through the polygons in draw order, each joins the latest batch of its
 * fill when that batch comes after every batch holding an earlier polygon
 * it may overlap; otherwise it starts a new batch, last so far. So of two
 * polygons that may overlap, the later one is always painted later, and
 * one batch never holds two that may overlap: the order of anything
 * overlapping is kept, and only that. A gradient fill is its polygon's
 * own, so such a polygon is a batch alone.
 *
 * "May overlap" is judged by the cells of a grid over the picture that the
 * pixels the polygons' bounding boxes touch (anti-aliasing paints a pixel
 * an outline passes through), which never misses an overlap: each cell
 * remembers the latest batch over it. Besides, a run of polygons the frame
 * marks as one group (Frame.group: the faces of a convex body that face
 * one way, which cannot overlap one another) is judged against what came
 * before the run only, however close its faces lie to each other; the
 * hatching over a face of the run (drawn right after it) still comes after
 * that face. A see-through layer's polygons (Frame.layer) are batched with
 * their own layer's only, so the layer's batches can be wrapped in a group
 * with its opacity.
 *
 * Linear in the polygons, through typed arrays reused frame to frame.
 */

import { grow } from '../base/buffers.js';
import type { Frame } from './frame.js';

/** Grid cells across the picture's longer side, and the smallest cell in pixels. */
const GRID = 128;
const MIN_CELL_PX = 4;

export class Batches {
  /** Batches this frame, in paint order. */
  count = 0;
  /** Batch b paints the frame polygons members[start[b]..start[b+1]), in draw order. */
  start = new Uint32Array(257);
  members = new Uint32Array(256);

  /** Per draw position: its batch, and the lowest batch it may join. */
  private batchOf = new Int32Array(256);
  private bound = new Int32Array(256);
  /** Per draw position while a group is placed: its cell rectangle x0 y0 x1 y1. */
  private rects = new Int32Array(1024);
  /** Per cell: one more than the latest batch over it (0: none). */
  private cells = new Int32Array(GRID * GRID);
  /** Per batch: its size, then where its members go. */
  private sizes = new Int32Array(256);
  /** Open-addressed table (fill, opacity) → the latest batch of that paint, valid where its stamp is this frame's. */
  private tableFill = new Int32Array(512);
  private tableAlpha = new Int32Array(512);
  private tableBatch = new Int32Array(512);
  private tableStamp = new Uint32Array(512);
  private tableShift = 23;
  private stamp = 0;

  /** Gathers frame's polygons, in frame.order from position `from` on, into batches. */
  build(frame: Frame, from = 0): void {
    const n = frame.count, order = frame.order, group = frame.group, xy = frame.xy, start = frame.start;
    const paint = frame.paint, color = frame.color, pattern = frame.pattern, alpha = frame.alpha, layer = frame.layer;
    this.batchOf = grow(this.batchOf, n);
    this.bound = grow(this.bound, n);
    this.rects = grow(this.rects, n * 4);
    this.sizes = grow(this.sizes, n + 1);
    this.members = grow(this.members, n);
    this.start = grow(this.start, n + 1);
    const rects = this.rects, batchOf = this.batchOf, bound = this.bound;
    let size = this.tableStamp.length;
    if (size < n * 2) {
      while (size < n * 2) size *= 2;
      this.tableFill = new Int32Array(size);
      this.tableAlpha = new Int32Array(size);
      this.tableBatch = new Int32Array(size);
      this.tableStamp = new Uint32Array(size);
      this.tableShift = 32 - Math.log2(size);
      this.stamp = 0;
    }
    if (++this.stamp >= 0xffffffff) {
      this.tableStamp.fill(0);
      this.stamp = 1;
    }
    const mask = size - 1, shift = this.tableShift, stamp = this.stamp;
    const tf = this.tableFill, ta = this.tableAlpha, tn = this.tableBatch, ts = this.tableStamp;

    const longer = Math.max(frame.width, frame.height, 1);
    const cell = Math.max(MIN_CELL_PX, longer / GRID);
    const gx = Math.min(GRID, Math.max(1, Math.ceil(frame.width / cell)));
    const gy = Math.min(GRID, Math.max(1, Math.ceil(frame.height / cell)));
    const cells = this.cells;
    cells.fill(0, 0, gx * gy);
    let made = 0;
    // unit by unit: a polygon, or a run of one group
    for (let i = from; i < n;) {
      const g = group[order[i]!]!;
      let j = i + 1;
      if (g >= 0) while (j < n && group[order[j]!] === g) j++;
      // what each may overlap of the polygons before the unit
      for (let u = i; u < j; u++) {
        const p = order[u]!;
        let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity, sum = 0;
        for (let v = start[p]! * 2, e = start[p + 1]! * 2; v < e; v += 2) {
          const x = xy[v]!, y = xy[v + 1]!;
          sum += x + y;
          if (x < x0) x0 = x;
          if (x > x1) x1 = x;
          if (y < y0) y0 = y;
          if (y > y1) y1 = y;
        }
        // the cells of the pixels the box touches, clamped to the grid (the guard band lies beyond it)
        const c0 = Math.floor(x0) / cell, c1 = (Math.ceil(x1) - 1e-6) / cell, r0 = Math.floor(y0) / cell, r1 = (Math.ceil(y1) - 1e-6) / cell;
        // a corner that is not a finite number spoils the path it is in: such a polygon is a batch alone, over the whole grid
        const finite = sum - sum === 0;
        const a = c0 >= 0 && finite ? Math.min(gx - 1, Math.floor(c0)) : 0, b = c1 < gx && finite ? Math.max(0, Math.floor(c1)) : gx - 1;
        const c = r0 >= 0 && finite ? Math.min(gy - 1, Math.floor(r0)) : 0, d = r1 < gy && finite ? Math.max(0, Math.floor(r1)) : gy - 1;
        const o = u * 4;
        rects[o] = a; rects[o + 1] = c; rects[o + 2] = b; rects[o + 3] = d;
        let top = 0;
        for (let r = c; r <= d; r++) {
          for (let q = r * gx + a, e = r * gx + b; q <= e; q++) if (cells[q]! > top) top = cells[q]!;
        }
        bound[u] = finite ? top : -1;
      }
      // a batch for each: the latest of its paint if that comes late enough, else a new one
      for (let u = i; u < j; u++) {
        const p = order[u]!, kind = paint[p]!;
        if (kind === 1 || bound[u]! < 0) {
          batchOf[u] = made++;
          continue;
        }
        let low = bound[u]!;
        // hatching over the face just before it in the run
        if (kind === 2 && u > i && paint[order[u - 1]!] !== 2) low = Math.max(low, batchOf[u - 1]! + 1);
        const fill = kind === 2 ? 0x1000000 + pattern[p]! : color[p]!;
        // a see-through layer's polygons share batches with their own layer's only (the writer wraps the layer's batches)
        const a = layer[p]! >= 0 ? 2000 + layer[p]! : alpha[p]! >= 1 ? 1000 : Math.round(alpha[p]! * 1000);
        // the hash's high bits: colours such as 0xRR0000 differ in none of the low ones
        for (let h = (Math.imul(fill ^ Math.imul(a, 0x85ebca6b), 0x9e3779b1) >>> shift); ; h++) {
          const s = h & mask;
          if (ts[s] !== stamp) {
            ts[s] = stamp; tf[s] = fill; ta[s] = a; tn[s] = made;
            batchOf[u] = made++;
            break;
          }
          if (tf[s] === fill && ta[s] === a) {
            if (tn[s]! >= low) batchOf[u] = tn[s]!;
            else tn[s] = batchOf[u] = made++;
            break;
          }
        }
      }
      for (let u = i; u < j; u++) {
        const o = u * 4, a = rects[o]!, c = rects[o + 1]!, b = rects[o + 2]!, d = rects[o + 3]!, mark = batchOf[u]! + 1;
        for (let r = c; r <= d; r++) {
          for (let q = r * gx + a, e = r * gx + b; q <= e; q++) if (cells[q]! < mark) cells[q] = mark;
        }
      }
      i = j;
    }

    // Members: polygons by batch (counting sort, stable: draw order within a batch).
    const st = this.start, members = this.members, sizes = this.sizes;
    sizes.fill(0, 0, made);
    for (let i = from; i < n; i++) sizes[batchOf[i]!]!++;
    st[0] = 0;
    for (let b = 0; b < made; b++) {
      st[b + 1] = st[b]! + sizes[b]!;
      sizes[b] = st[b]!;
    }
    for (let i = from; i < n; i++) members[sizes[batchOf[i]!]!++] = order[i]!;
    this.count = made;
  }
}
