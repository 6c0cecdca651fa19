/**
 * Painter's order: every polygon of the frame sorted back to front by the
 * view depth of its centre, across all shapes (the SVG translator this
 * project grew from, Sangtrakulcharoen's "3D Graphics without Plugins
 * using SVG", sorted only within each object, one of its documented
 * failures). Like
 * every centre-depth sort it can be wrong for intersecting or cyclically
 * overlapping polygons; it is kept as a named mode because it is the
 * classic method and the baseline the exact mode is measured against.
 *
 * A stable LSD radix sort on the depths' float32 bit patterns: O(n), no
 * comparator calls, no allocation after warm-up, and ties keep emission
 * order so the same input always gives the same picture.
 */

import { room } from '../base/buffers.js';
import type { Frame } from '../pipeline/frame.js';

let keys = new Uint32Array(256);
let keysB = new Uint32Array(256);
let tmp = new Uint32Array(256);
const counts = new Uint32Array(256);
const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);

export function paintersOrder(frame: Frame): void {
  farthestFirst(frame.depth, frame.count, frame.order);
}

/**
 * order[0..n) = 0 … n−1 sorted by `values` (all ≥ 0), largest first; equal
 * values (as float32) keep their index order.
 */
export function farthestFirst(values: Float64Array, n: number, order: Uint32Array): void {
  keys = room(keys, n);
  keysB = room(keysB, n);
  tmp = room(tmp, n);
  for (let i = 0; i < n; i++) {
    // Non-negative floats (depths are W ≥ near after clipping) have IEEE
    // bits that sort like unsigned integers; inverting them puts the
    // largest first.
    f32[0] = values[i]!;
    keys[i] = ~u32[0]! >>> 0;
    order[i] = i;
  }
  let src: Uint32Array = order, dst: Uint32Array = tmp, ks: Uint32Array = keys, kd: Uint32Array = keysB;
  for (let shift = 0; shift < 32; shift += 8) {
    counts.fill(0);
    for (let i = 0; i < n; i++) counts[(ks[i]! >>> shift) & 255]!++;
    if (counts[(ks[0]! >>> shift) & 255] === n) continue; // every key shares this byte
    let sum = 0;
    for (let b = 0; b < 256; b++) { const c = counts[b]!; counts[b] = sum; sum += c; }
    for (let i = 0; i < n; i++) {
      const k = ks[i]!, p = counts[(k >>> shift) & 255]!++;
      dst[p] = src[i]!;
      kd[p] = k;
    }
    let t = src; src = dst; dst = t;
    t = ks; ks = kd; kd = t;
  }
  if (src !== order) for (let i = 0; i < n; i++) order[i] = src[i]!;
}
