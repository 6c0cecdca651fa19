/**
 * Which shape is under a point of the picture: the front-most polygon of
 * the last frame that contains it (even-odd test on its screen vertices).
 * Frames are in draw order, back to front, so the search runs backwards.
 */

import type { Frame } from '../pipeline/frame.js';

/** The shape instance id under pixel (x, y), or −1 for the background. */
export function pickShape(frame: Frame, x: number, y: number): number {
  const p = pickPolygon(frame, x, y);
  return p >= 0 ? frame.shape[p]! : -1;
}

/** The frame's polygon under pixel (x, y) (a sky or ground band included), or −1. */
export function pickPolygon(frame: Frame, x: number, y: number): number {
  const xy = frame.xy, start = frame.start, order = frame.order;
  for (let i = frame.count - 1; i >= 0; i--) {
    const p = order[i]!;
    if (frame.alpha[p]! <= 0) continue;
    const a = start[p]!, b = start[p + 1]!;
    let inside = false;
    for (let v = a, w = b - 1; v < b; w = v++) {
      const xv = xy[v * 2]!, yv = xy[v * 2 + 1]!, xw = xy[w * 2]!, yw = xy[w * 2 + 1]!;
      if ((yv > y) !== (yw > y) && x < ((xw - xv) * (y - yv)) / (yw - yv) + xv) inside = !inside;
    }
    if (inside) return p;
  }
  return -1;
}
