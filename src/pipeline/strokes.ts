/**
 * One frame's lines and dots (the line stage's output, lines/): visible
 * pieces of line segments and dots in screen pixels, each tagged with its
 * stroke style. A style is one colour, opacity, width and dash pattern;
 * the writers draw each style as one <path>, its pieces in the order they
 * were made, a piece that starts where the last one ended continuing the
 * same subpath (so dashes run on along a polyline).
 *
 * Styles are found by a numeric key in a Map (a new style allocates once;
 * the pieces themselves go into typed arrays that grow by doubling).
 */

import { grow } from '../base/buffers.js';

/** Dash patterns of linetype 2–5 (dashed, dotted, dash-dot, dash-dot-dot) in line widths (12.4.3). */
export const DASHES: readonly (readonly number[])[] = [[], [], [6, 4], [1, 3], [6, 3, 1, 3], [6, 3, 1, 3, 1, 3]];

/** Opacity steps of a style: 1/32. */
const ALPHA_STEPS = 32;

export class Strokes {
  /** Pieces this frame: x1 y1 x2 y2 each (a dot: x y size 0), its style and the shape it came from. */
  count = 0;
  xy = new Float64Array(1024);
  style = new Uint32Array(256);
  shape = new Int32Array(256);
  /** Styles this frame: colour 0xRRGGBB, opacity, width in px, linetype (0 for dots, 1–5). */
  styles = 0;
  styleColor = new Uint32Array(16);
  styleAlpha = new Float32Array(16);
  styleWidth = new Float32Array(16);
  styleType = new Uint8Array(16);
  /** After finish(): pieces grouped by style, in the order made; style k's are order[styleStart[k] … styleStart[k + 1]). */
  order = new Uint32Array(256);
  styleStart = new Uint32Array(17);
  private readonly keys = new Map<number, number>();

  begin(): void {
    this.count = 0;
    this.styles = 0;
    this.keys.clear();
  }

  /**
   * The style for colour 0xRRGGBB, opacity (in steps of 1/32), width (in
   * steps of 1/8 px, up to 255 px) and linetype (0: dots).
   */
  styleOf(color: number, alpha: number, width: number, type: number): number {
    const a = Math.round(Math.min(1, Math.max(0, alpha)) * ALPHA_STEPS);
    const w = Math.max(1, Math.min(2047, Math.round(width * 8)));
    const key = ((color * (ALPHA_STEPS + 1) + a) * 2048 + w) * 8 + type;
    const known = this.keys.get(key);
    if (known !== undefined) return known;
    const k = this.styles++;
    if (k >= this.styleColor.length) {
      this.styleColor = grow(this.styleColor, k + 1);
      this.styleAlpha = grow(this.styleAlpha, k + 1);
      this.styleWidth = grow(this.styleWidth, k + 1);
      this.styleType = grow(this.styleType, k + 1);
    }
    this.styleColor[k] = color;
    this.styleAlpha[k] = a / ALPHA_STEPS;
    this.styleWidth[k] = w / 8;
    this.styleType[k] = type;
    this.keys.set(key, k);
    return k;
  }

  /** A visible piece from (x1, y1) to (x2, y2) in style k, of shape `shape`; for a dot, (x1, y1) is its centre and x2 its size. */
  piece(x1: number, y1: number, x2: number, y2: number, style: number, shape: number): void {
    const p = this.count;
    if (p >= this.style.length) {
      this.style = grow(this.style, p + 1);
      this.shape = grow(this.shape, p + 1);
      this.xy = grow(this.xy, (p + 1) * 4);
    }
    this.xy[p * 4] = x1;
    this.xy[p * 4 + 1] = y1;
    this.xy[p * 4 + 2] = x2;
    this.xy[p * 4 + 3] = y2;
    this.style[p] = style;
    this.shape[p] = shape;
    this.count = p + 1;
  }

  /** Groups the pieces by style (a stable counting sort), for the writers. */
  finish(): void {
    const n = this.count, s = this.styles;
    this.order = grow(this.order, n);
    this.styleStart = grow(this.styleStart, s + 1);
    const start = this.styleStart;
    start.fill(0, 0, s + 1);
    for (let p = 0; p < n; p++) { const i = this.style[p]! + 1; start[i] = start[i]! + 1; }
    for (let k = 0; k < s; k++) start[k + 1] = start[k + 1]! + start[k]!;
    for (let p = 0; p < n; p++) { const k = this.style[p]!; this.order[start[k]!] = p; start[k] = start[k]! + 1; }
    for (let k = s; k > 0; k--) start[k] = start[k - 1]!;
    start[0] = 0;
  }

  /** Copies another frame's strokes after these (merging object groups' frames), styles matched by value. */
  append(o: Strokes): void {
    const remap = new Uint32Array(o.styles);
    for (let k = 0; k < o.styles; k++) remap[k] = this.styleOf(o.styleColor[k]!, o.styleAlpha[k]!, o.styleWidth[k]!, o.styleType[k]!);
    for (let p = 0; p < o.count; p++) {
      this.piece(o.xy[p * 4]!, o.xy[p * 4 + 1]!, o.xy[p * 4 + 2]!, o.xy[p * 4 + 3]!, remap[o.style[p]!]!, o.shape[p]!);
    }
  }
}
