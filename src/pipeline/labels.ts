/**
 * One frame's Text strings as text (the Renderer's labelling stage): each
 * line of a Text drawn this frame, where it starts on screen, its size,
 * length and angle there. The writers put them in the picture as
 * transparent <text>, over the letters' faces, so a reader can search the
 * picture and a screen reader can read it; they take no pointer events.
 */

import { grow } from '../base/buffers.js';

export class Labels {
  count = 0;
  /** Per line: the baseline's start on screen, the em in px, the line's length in px and its angle in degrees (clockwise, SVG's). */
  x = new Float64Array(16);
  y = new Float64Array(16);
  size = new Float64Array(16);
  length = new Float64Array(16);
  angle = new Float64Array(16);
  text: string[] = [];

  begin(): void {
    this.count = 0;
  }

  add(x: number, y: number, size: number, length: number, angle: number, text: string): void {
    const k = this.count++;
    if (k >= this.x.length) {
      this.x = grow(this.x, k + 1);
      this.y = grow(this.y, k + 1);
      this.size = grow(this.size, k + 1);
      this.length = grow(this.length, k + 1);
      this.angle = grow(this.angle, k + 1);
    }
    this.x[k] = x;
    this.y[k] = y;
    this.size[k] = size;
    this.length[k] = length;
    this.angle[k] = angle;
    this.text[k] = text;
  }
}
