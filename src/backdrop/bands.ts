/**
 * A Background's sky and ground as flat bands of colour (ISO/IEC 19775-1,
 * 24.2.1 and 24.4.1). The sky's colour is a function of the angle φ from
 * the zenith: skyColor[0] at φ = 0, skyColor[i] at skyAngle[i − 1],
 * interpolated linearly in angle between them and held at the last one
 * down to the nadir. The ground is the same about the nadir, from
 * groundColor[0] there through groundAngle up to the horizon, drawn over
 * the sky. Like the WebGL browsers, a ground given one more colour than
 * angles covers the whole lower hemisphere (its last colour up to the
 * horizon); with fewer, there is no ground; a sky with no more colours
 * than angles is not drawn.
 *
 * Each linear stretch is cut into bands narrow enough that one flat colour,
 * the stretch's colour at the band's middle angle, is within `tolerance`
 * of the interpolated colour everywhere in the band (tolerance in 0–1,
 * less the half step of 8-bit colour). Bands of one 8-bit colour merge.
 * A Background of thousands of angles is drawn with at most MAX_BANDS
 * bands: past a quarter that many stretches each is one band, and
 * neighbours are merged two by two until they fit (so what a frame costs,
 * and what is made, is bounded; the parser says so).
 */

import { MAX_BANDS } from '../x3d/nodes.js';

/** Band boundaries (angles, ascending from the pole) and each band's colour. */
export class Bands {
  /** Boundaries: count + 1 angles, from 0 to the band's end. */
  angle = new Float64Array(64);
  /** Per band: 0xRRGGBB. */
  color = new Uint32Array(64);
  count = 0;

  /**
   * Fills the bands for colours (r g b triples) at angles (one fewer,
   * ascending, within [0, end]; the first colour is at angle 0), from
   * angle 0 to `end`. Returns false when there is nothing to draw.
   */
  fill(colors: readonly number[], angles: readonly number[], end: number, tolerance: number): boolean {
    this.count = 0;
    const given = Math.floor(colors.length / 3);
    if (given === 0 || given <= angles.length) return false;
    const n = angles.length + 1; // colours past that have no angle: unused

    // the flat colour's error is at most half a band's change, plus the rounding to 8 bits
    let step = Math.max(2 * (tolerance - 0.5 / 255), 0.5 / 255);
    // more bands than MAX_BANDS in all: a band a stretch, merged below (nothing is made that is not kept)
    if (n > MAX_BANDS / 4) step = Infinity;
    let from = 0;
    for (let i = 0; i < n && from < end; i++) {
      // stretch i runs from angle `from` to colour i + 1's angle, colour i to colour i + 1; the last holds colour i to the end
      const last = i === n - 1;
      const stop = last ? end : Math.max(from, clampAngle(angles[i]));
      const to = Math.min(end, stop), full = stop - from;
      if (!(to > from)) { from = Math.max(from, to); continue; }
      const j = last ? i : i + 1;
      // what the colour changes by over the part drawn
      let change = 0;
      for (let ch = 0; ch < 3; ch++) change = Math.max(change, Math.abs(channel(colors, j, ch) - channel(colors, i, ch)));
      change *= (to - from) / full;
      const pieces = Math.min(MAX_BANDS, Math.max(1, Math.ceil(change / step)));
      for (let k = 0; k < pieces; k++) {
        const a = from + ((to - from) * k) / pieces;
        const mid = from + ((to - from) * (k + 0.5)) / pieces;
        this.push(a, mix(colors, i, j, (mid - from) / full));
      }
      from = to;
    }
    if (this.count === 0) return false;
    this.angle[this.count] = end;
    // past MAX_BANDS: neighbours merged two by two, each pair taking its first colour
    while (this.count > MAX_BANDS) {
      const half = Math.ceil(this.count / 2);
      for (let k = 0; k < half; k++) {
        this.angle[k] = this.angle[k * 2]!;
        this.color[k] = this.color[k * 2]!;
      }
      this.angle[half] = end;
      this.count = half;
    }
    return true;
  }

  private push(a: number, color: number): void {
    const c = this.count;
    if (c > 0 && this.color[c - 1] === color) return; // the same colour: the last band grows
    if (c + 2 > this.color.length) {
      const angle = new Float64Array(this.angle.length * 2);
      angle.set(this.angle);
      this.angle = angle;
      const col = new Uint32Array(this.color.length * 2);
      col.set(this.color);
      this.color = col;
    }
    this.angle[c] = a;
    this.color[c] = color;
    this.count = c + 1;
  }
}

function clampAngle(a: number | undefined): number {
  return a === undefined || !(a > 0) ? 0 : a > Math.PI ? Math.PI : a;
}

function channel(colors: readonly number[], i: number, ch: number): number {
  const v = colors[i * 3 + ch] ?? 0;
  return v <= 0 ? 0 : v >= 1 ? 1 : v;
}

function mix(colors: readonly number[], i: number, j: number, t: number): number {
  let packed = 0;
  for (let ch = 0; ch < 3; ch++) {
    const v = channel(colors, i, ch) * (1 - t) + channel(colors, j, ch) * t;
    packed = (packed << 8) | Math.round(v * 255);
  }
  return packed;
}
