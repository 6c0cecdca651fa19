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
 * one batch never holds two that may overlap, but for opaque polygons of
 * one paint wound alike, whose union one path paints as the two would:
 * the order of anything overlapping is kept, and only that. A gradient fill is its polygon's
 * own, so such a polygon is a batch alone, unless the gradient is one a
 * patch of polygons shares (Frame.gradientKey): then it is a paint as a
 * colour is.
 *
 * "May overlap" is judged exactly where it can be told cheaply: two
 * polygons whose boxes meet are tested for a separating line (the
 * separating axis theorem, with the polygons' own edges as the axes: a
 * gap along any axis proves them apart, whatever their shape, and for
 * convex ones some edge always shows it). Polygons that only touch, as
 * neighbouring faces of a mesh along their shared edge, are apart. The
 * seam overlap makes a face reach under its neighbour by Frame.overlap
 * pixels (both ways where the colour runs on across the edge), so two
 * flat-filled polygons of one shape whose fills differ by NEAR steps at
 * most count as apart when some axis shows them reaching into each other
 * by less than twice that (at most MAX_STRIP), each reaching out of that
 * band on its own side: painted in either order, such a pair differs only
 * within the band where they meet, where one of them covers the other's
 * seam strip or the other way round, by NEAR steps at most. Polygons of
 * different shapes, gradients, polygons thinner than the band, and fills
 * further apart are tested exactly (an occluding edge, or a crease
 * between faces of different light, stays where the draw order puts it).
 * The seam strips of a convex body's faces (a group run, below) keep
 * their order through Frame.follows. bench/batching.mjs measures the
 * batched picture against the document. The earlier polygons a polygon is tested
 * against come from the cells of a grid over the picture that its box
 * touches; a cell lists its latest LIST_CAP polygons, and of the older ones
 * only their latest batch, which then bounds every later polygon there (in
 * a crowded cell, what is far back in the order is judged as if it
 * overlapped). A polygon
 * whose corners are not all numbers is a batch alone, ordered against all.
 *
 * Besides, a run of polygons the frame marks as one group (Frame.group:
 * the faces of a convex body that face one way, which cannot overlap one
 * another) is judged against what came before the run only; the hatching
 * over a face of the run (drawn right after it) still comes after that
 * face, and so does a face after each face of the run that reaches under
 * it (Frame.follows: the seam overlap of a neighbour). A see-through
 * layer's polygons (Frame.layer) are batched with their own layer's only,
 * so the layer's batches can be wrapped in a group with its opacity.
 *
 * Linear in the polygons (at most LIST_CAP tests per cell a polygon
 * touches), through typed arrays reused frame to frame.
 */

import { grow } from '../base/buffers.js';
import type { Frame } from './frame.js';

/** Most grid cells across the picture's longer side, and the smallest cell in pixels. */
const GRID = 256;
const MIN_CELL_PX = 2;
/** Polygons a cell lists for the exact test, the latest ones; older ones only raise its barrier. */
const LIST_CAP = 24;
/** How far (px) two polygons may reach into each other along a separating axis and still count as apart: rounding. */
const TOUCH = 1e-4;
/**
 * Polygons of one shape may be painted either way round within the seam
 * strips' reach only when their fills differ by at most this many steps
 * of 255 in each channel: the band where they meet then shows a colour
 * that close to the one the draw order gives.
 */
export const NEAR = 8;
/** The widest band (px) in which two polygons may be painted either way round, whatever the seam overlap. */
const MAX_STRIP = 1;
export class Batches {
  /** Batches this frame, in paint order. */
  count = 0;
  /** Batch b paints the frame polygons members[start[b]..start[b+1]), in draw order. */
  start = new Uint32Array(257);
  members = new Uint32Array(256);

  /** Per draw position: its batch, and the lowest batch it may join. */
  private batchOf = new Int32Array(256);
  private bound = new Int32Array(256);
  /** Per polygon: its draw position, while its group is placed. */
  private positionOf = new Int32Array(256);
  /** Per draw position: its cell rectangle x0 y0 x1 y1, and its box in pixels. */
  private rects = new Int32Array(1024);
  private boxes = new Float64Array(1024);
  /** Per draw position: the last polygon it was tested against (a polygon lies in several cells), and its winding (±1). */
  private tested = new Int32Array(256);
  private wind = new Int8Array(256);
  /**
   * Per cell: its listed polygons, a ring of LIST_CAP slots from ringStart
   * (each the draw position and one more than its batch), how many, and
   * one more than the latest batch of a polygon over it that is not listed
   * (0: none).
   */
  private ring = new Int32Array(0);
  private ringStart = new Int32Array(0);
  private listed = new Int32Array(0);
  private barrier = new Int32Array(0);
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
    const paint = frame.paint, color = frame.color, pattern = frame.pattern, alpha = frame.alpha, layer = frame.layer, shape = frame.shape;
    // how far two polygons of one shape may reach into each other and still count as apart (see above)
    const strip = Math.min(MAX_STRIP, 2 * Math.max(0, frame.overlap)) + TOUCH;
    const followStart = frame.followStart, follows = frame.follows, keys = frame.gradientKey;
    this.batchOf = grow(this.batchOf, n);
    this.bound = grow(this.bound, n);
    this.rects = grow(this.rects, n * 4);
    this.boxes = grow(this.boxes, n * 4);
    this.tested = grow(this.tested, n);
    this.wind = grow(this.wind, n);
    this.positionOf = grow(this.positionOf, n);
    this.sizes = grow(this.sizes, n + 1);
    this.members = grow(this.members, n);
    this.start = grow(this.start, n + 1);
    const rects = this.rects, boxes = this.boxes, tested = this.tested, wind = this.wind, batchOf = this.batchOf, bound = this.bound, positionOf = this.positionOf;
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

    // each polygon's box and winding (a NaN box for a corner that is not a finite number);
    // cells about as large as the polygons, so a cell lists a few of them
    let extent = 0, sized = 0;
    for (let u = from; u < n; u++) {
      const p = order[u]!;
      let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity, sum = 0, area = 0;
      for (let v = start[p]! * 2, e = start[p + 1]! * 2, w = e - 2; v < e; w = v, v += 2) {
        const x = xy[v]!, y = xy[v + 1]!;
        sum += x + y;
        area += xy[w]! * y - x * xy[w + 1]!;
        if (x < x0) x0 = x;
        if (x > x1) x1 = x;
        if (y < y0) y0 = y;
        if (y > y1) y1 = y;
      }
      const o = u * 4;
      if (sum - sum === 0) { boxes[o] = x0; boxes[o + 1] = y0; boxes[o + 2] = x1; boxes[o + 3] = y1; } else boxes[o] = NaN;
      wind[u] = area >= 0 ? 1 : -1;
      const side = (x1 - x0 + (y1 - y0)) / 2;
      if (side >= 0 && side < Infinity) { extent += side; sized++; }
    }
    const longer = Math.max(frame.width, frame.height, 1);
    const cell = Math.max(MIN_CELL_PX, longer / GRID, sized > 0 ? extent / sized : 0);
    const gx = Math.min(GRID, Math.max(1, Math.ceil(frame.width / cell)));
    const gy = Math.min(GRID, Math.max(1, Math.ceil(frame.height / cell)));
    if (this.listed.length < gx * gy) {
      this.ring = new Int32Array(gx * gy * LIST_CAP * 2);
      this.ringStart = new Int32Array(gx * gy);
      this.listed = new Int32Array(gx * gy);
      this.barrier = new Int32Array(gx * gy);
    }
    const ring = this.ring, ringStart = this.ringStart, listed = this.listed, barrier = this.barrier;
    ringStart.fill(0, 0, gx * gy);
    listed.fill(0, 0, gx * gy);
    barrier.fill(0, 0, gx * gy);
    tested.fill(-1, from, n);
    let made = 0;
    // unit by unit: a polygon, or a run of one group
    for (let i = from; i < n;) {
      const g = group[order[i]!]!;
      let j = i + 1;
      if (g >= 0) while (j < n && group[order[j]!] === g) j++;
      // what each may overlap of the polygons before the unit
      for (let u = i; u < j; u++) {
        const p = order[u]!;
        const o = u * 4, x0 = boxes[o]!, y0 = boxes[o + 1]!, x1 = boxes[o + 2]!, y1 = boxes[o + 3]!;
        // the cells of the pixels the box touches, clamped to the grid (the guard band lies beyond it)
        const c0 = Math.floor(x0) / cell, c1 = (Math.ceil(x1) - 1e-6) / cell, r0 = Math.floor(y0) / cell, r1 = (Math.ceil(y1) - 1e-6) / cell;
        // a corner that is not a finite number spoils the path it is in: such a polygon is a batch alone, over the whole grid
        const finite = x0 === x0;
        const a = c0 >= 0 && finite ? Math.min(gx - 1, Math.floor(c0)) : 0, b = c1 < gx && finite ? Math.max(0, Math.floor(c1)) : gx - 1;
        const c = r0 >= 0 && finite ? Math.min(gy - 1, Math.floor(r0)) : 0, d = r1 < gy && finite ? Math.max(0, Math.floor(r1)) : gy - 1;
        rects[o] = a; rects[o + 1] = c; rects[o + 2] = b; rects[o + 3] = d;
        if (!finite) { bound[u] = -1; continue; }
        // A gradient's polygon is a batch of its own, last so far, whatever it
        // overlaps. Otherwise what matters is whether it may join the latest
        // batch of its paint before the unit: whether it overlaps anything
        // painted after that batch began (then the bound is past it).
        const kind = paint[p]!, own = alone(kind, keys[p]!), opaque = alpha[p]! >= 1 || layer[p]! >= 0;
        const latest = own ? -1 : this.latest(paintKey(kind, color[p]!, pattern[p]!, keys[p]!), alphaKey(layer[p]!, alpha[p]!), mask, shift, stamp);
        let blocked = false;
        if (latest >= 0) {
          scan: for (let r = c; r <= d; r++) {
            for (let q = r * gx + a, e = r * gx + b; q <= e; q++) {
              if (barrier[q]! > latest) { blocked = true; break scan; }
              for (let k = 0, m = listed[q]!, base = q * LIST_CAP; k < m; k++) {
                const slot = (base + k) * 2;
                // only a polygon in a later batch matters, and each is tested once
                if (ring[slot + 1]! <= latest) continue;
                const at = ring[slot]!;
                // one of the batch it would join: overlapping it there paints the same, opaque and wound alike (one path, nonzero)
                if (ring[slot + 1] === latest + 1 && opaque && wind[at] === wind[u]) continue;
                if (tested[at] === u) continue;
                tested[at] = u;
                const ob = at * 4;
                if (boxes[ob]! > x1 || boxes[ob + 2]! < x0 || boxes[ob + 1]! > y1 || boxes[ob + 3]! < y0) continue;
                // within the seam strips' reach, a polygon of its own shape in a later batch may be painted
                // before it; one in the very batch it would join may not (one path blends a see-through
                // fill once and cancels opposite windings where the two meet)
                // (flat fills only: a gradient's colour at the edge is not its mean; and not the sky's, shape −1)
                const q = order[at]!;
                const slack = shape[q] === shape[p] && shape[p]! >= 0 && kind === 0 && paint[q] === 0
                  && ring[slot + 1] !== latest + 1 && near(color[p]!, color[q]!) ? strip : TOUCH;
                if (!apart(xy, start, p, q, slack) && !apart(xy, start, q, p, slack)) { blocked = true; break scan; }
              }
            }
          }
        }
        bound[u] = blocked ? latest + 1 : 0;
      }
      // a batch for each: the latest of its paint if that comes late enough, else a new one
      for (let u = i; u < j; u++) {
        const p = order[u]!, kind = paint[p]!;
        positionOf[p] = u;
        if (alone(kind, keys[p]!) || bound[u]! < 0) {
          batchOf[u] = made++;
          continue;
        }
        let low = bound[u]!;
        // after the batches of the polygons of the run it must follow
        for (let k = followStart[p]!, e = followStart[p + 1]!; k < e; k++) {
          const q = follows[k]!, at = positionOf[q]!;
          if (at >= i && at < u && order[at] === q && batchOf[at]! > low) low = batchOf[at]!;
        }
        // hatching over the face just before it in the run
        if (kind === 2 && u > i && paint[order[u - 1]!] !== 2) low = Math.max(low, batchOf[u - 1]! + 1);
        const fill = paintKey(kind, color[p]!, pattern[p]!, keys[p]!), a = alphaKey(layer[p]!, alpha[p]!);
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
      // the unit into the cells it touches
      for (let u = i; u < j; u++) {
        const o = u * 4, a = rects[o]!, c = rects[o + 1]!, b = rects[o + 2]!, d = rects[o + 3]!, mark = batchOf[u]! + 1;
        const finite = bound[u]! >= 0;
        for (let r = c; r <= d; r++) {
          for (let q = r * gx + a, e = r * gx + b; q <= e; q++) {
            if (!finite) {
              if (barrier[q]! < mark) barrier[q] = mark;
              continue;
            }
            const base = q * LIST_CAP;
            if (listed[q]! < LIST_CAP) {
              const slot = (base + listed[q]!++) * 2;
              ring[slot] = u; ring[slot + 1] = mark;
              continue;
            }
            // a full cell forgets its oldest polygon, which then bounds what comes after it there
            const slot = (base + ringStart[q]!) * 2;
            if (barrier[q]! < ring[slot + 1]!) barrier[q] = ring[slot + 1]!;
            ring[slot] = u; ring[slot + 1] = mark;
            ringStart[q] = ringStart[q]! + 1 < LIST_CAP ? ringStart[q]! + 1 : 0;
          }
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

  /** The latest batch this frame of the paint (fill, a), or −1. */
  private latest(fill: number, a: number, mask: number, shift: number, stamp: number): number {
    for (let h = (Math.imul(fill ^ Math.imul(a, 0x85ebca6b), 0x9e3779b1) >>> shift); ; h++) {
      const s = h & mask;
      if (this.tableStamp[s] !== stamp) return -1;
      if (this.tableFill[s] === fill && this.tableAlpha[s] === a) return this.tableBatch[s]!;
    }
  }

}

/** Two fills (0xRRGGBB; a gradient's mean colour) within NEAR steps of 255 in every channel. */
function near(a: number, b: number): boolean {
  return Math.abs((a >>> 16) - (b >>> 16)) <= NEAR && Math.abs(((a >>> 8) & 255) - ((b >>> 8) & 255)) <= NEAR && Math.abs((a & 255) - (b & 255)) <= NEAR;
}

/** A polygon that is a batch of its own: one with a gradient of its own, one filled with an image (its map is its own). */
function alone(kind: number, key: number): boolean {
  return (kind === 1 && key < 0) || kind === 3;
}

/** What a polygon is painted with: its colour, its pattern, or the gradient it shares (see Frame.gradientKey). */
function paintKey(kind: number, color: number, pattern: number, key: number): number {
  return kind === 2 ? 0x1000000 + pattern : kind === 1 ? 0x2000000 + key : color;
}

/** Its opacity, in thousandths; a see-through layer's polygons share batches with their own layer's only (the writer wraps the layer's batches). */
function alphaKey(layer: number, alpha: number): number {
  return layer >= 0 ? 2000 + layer : alpha >= 1 ? 1000 : Math.round(alpha * 1000);
}

/**
 * Some edge of polygon p has every corner of polygon q on its outer side
 * (within TOUCH): a line between them. Either winding: the outer side is
 * the one away from p's other corners.
 */
function apart(xy: Float64Array, start: Uint32Array, p: number, q: number, slack: number): boolean {
  const a = start[p]!, b = start[p + 1]!, qa = start[q]!, qb = start[q + 1]!;
  for (let k = a; k < b; k++) {
    const m = k + 1 < b ? k + 1 : a;
    const px = xy[k * 2]!, py = xy[k * 2 + 1]!;
    let nx = xy[m * 2 + 1]! - py, ny = px - xy[m * 2]!;
    const l = Math.sqrt(nx * nx + ny * ny);
    if (!(l > 1e-12)) continue;
    nx /= l; ny /= l;
    // p's extent along the normal from this edge, and q's
    let pMin = 0, pMax = 0;
    for (let v = a; v < b; v++) {
      const t = (xy[v * 2]! - px) * nx + (xy[v * 2 + 1]! - py) * ny;
      if (t < pMin) pMin = t;
      if (t > pMax) pMax = t;
    }
    let qMin = Infinity, qMax = -Infinity;
    for (let v = qa; v < qb; v++) {
      const t = (xy[v * 2]! - px) * nx + (xy[v * 2 + 1]! - py) * ny;
      if (t < qMin) qMin = t;
      if (t > qMax) qMax = t;
    }
    if (qMin >= pMax - TOUCH || qMax <= pMin + TOUCH) return true;
    // reaching into each other by less than the slack, each reaching out of the band on its own side:
    // neither lies within the band whole (a sliver, an edge-on face), so the band is where they meet
    if (slack > TOUCH && pMax - pMin > slack && qMax - qMin > slack && (qMin >= pMax - slack || qMax <= pMin + slack)) return true;
  }
  return false;
}
