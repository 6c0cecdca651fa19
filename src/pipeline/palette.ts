/**
 * Near fills merged: a flat fill within one step (of 255) in every channel
 * of a fill already met this frame is drawn in that fill instead. Faces of
 * a curved mesh under one light differ from their neighbours by a step or
 * two, so without this nearly every face has a fill of its own and is an
 * element of its own (pipeline/batch.ts puts polygons of one fill in one
 * element where the order allows).
 *
 * The error it adds is bounded: a fill in 8 bits is within half a step of
 * the lighting equation's colour, so a merged one is within 1.5 steps, the
 * default shading tolerance (RenderOptions.shadingTolerance; the renderer
 * merges only when the tolerance allows 1.5). Only fills met first lead,
 * and a fill joins a leader only, so no fill drifts further along a chain
 * of near ones. Frame by frame the leaders are those met first in the draw
 * order, so a still picture is drawn the same every time.
 */

import { room } from '../base/buffers.js';
import type { Frame } from './frame.js';

export class Palette {
  /** Open-addressed table: fill → the fill it is drawn in, valid where the stamp is this frame's. */
  private from = new Int32Array(512);
  private to = new Int32Array(512);
  private stamps = new Uint32Array(512);
  private stamp = 0;
  private shift = 23;

  /** Merges the flat fills of frame's polygons (those neither gradient nor pattern filled), in draw order. */
  apply(frame: Frame): void {
    const n = frame.count, paint = frame.paint, color = frame.color, order = frame.order;
    let size = this.stamps.length;
    if (size < n * 2) {
      while (size < n * 2) size *= 2;
      this.from = new Int32Array(size);
      this.to = new Int32Array(size);
      this.stamps = room(this.stamps, size);
      this.shift = 32 - Math.log2(size);
      this.stamp = 0;
    }
    if (++this.stamp >= 0xffffffff) {
      this.stamps.fill(0);
      this.stamp = 1;
    }
    for (let i = 0; i < n; i++) {
      const p = order[i]!;
      // the sky and ground (shape −1) keep their bands' colours
      if (paint[p] === 0 && frame.shape[p]! >= 0) color[p] = this.merged(color[p]!);
    }
  }

  /** The fill 0xRRGGBB is drawn in: a leader within one step in each channel, or itself, a new leader. */
  private merged(rgb: number): number {
    const known = this.lookup(rgb);
    if (known >= 0) return this.to[known]!;
    const r = rgb >>> 16, g = (rgb >>> 8) & 255, b = rgb & 255;
    let to = rgb;
    search: for (let dr = -1; dr <= 1; dr++) {
      const rr = r + dr;
      if (rr < 0 || rr > 255) continue;
      for (let dg = -1; dg <= 1; dg++) {
        const gg = g + dg;
        if (gg < 0 || gg > 255) continue;
        for (let db = -1; db <= 1; db++) {
          const bb = b + db;
          if (bb < 0 || bb > 255 || (dr === 0 && dg === 0 && db === 0)) continue;
          const other = (rr << 16) | (gg << 8) | bb, k = this.lookup(other);
          // a leader is drawn in itself
          if (k >= 0 && this.to[k] === other) { to = other; break search; }
        }
      }
    }
    const mask = this.stamps.length - 1;
    for (let h = Math.imul(rgb, 0x9e3779b1) >>> this.shift; ; h++) {
      const s = h & mask;
      if (this.stamps[s] !== this.stamp) {
        this.stamps[s] = this.stamp; this.from[s] = rgb; this.to[s] = to;
        return to;
      }
    }
  }

  /** The table slot of fill rgb this frame, or −1. */
  private lookup(rgb: number): number {
    const mask = this.stamps.length - 1;
    for (let h = Math.imul(rgb, 0x9e3779b1) >>> this.shift; ; h++) {
      const s = h & mask;
      if (this.stamps[s] !== this.stamp) return -1;
      if (this.from[s] === rgb) return s;
    }
  }
}
