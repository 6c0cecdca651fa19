/**
 * What the interpolators compute (ISO/IEC 19775-1 v3.3, 19.2.2 and 19.4):
 * a piecewise-linear function of the fraction over key/keyValue, in the
 * space each value type asks for: straight lines for positions and
 * scalars, the shorter great circle for orientations and normals, HSV
 * for colours; Hermite splines for the spline interpolators (19.2.4), and
 * the ease curve of EaseInEaseOut (19.4.3). Values are flat number arrays
 * written into `out`; nothing is allocated per call.
 */

import * as quat from '../math/quat.js';

/** The segment of `key` the fraction lies in and how far along it (0–1); −1 for no keys. Before the first key or after the last, the end value holds. */
export function segment(key: readonly number[], fraction: number, out: Float64Array): number {
  const n = key.length;
  if (n === 0) return -1;
  if (n === 1 || !(fraction > key[0]!)) { out[0] = 0; return 0; }
  if (fraction >= key[n - 1]!) { out[0] = 1; return n - 2; }
  // keys are non-decreasing (19.2.2): a binary search for the last key ≤ fraction
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (key[mid]! <= fraction) lo = mid;
    else hi = mid;
  }
  const span = key[lo + 1]! - key[lo]!;
  out[0] = span > 0 ? (fraction - key[lo]!) / span : 1;
  return lo;
}

/** Values i and i+1 of `size` numbers each, mixed linearly by t, into out. */
export function lerpValues(values: readonly number[], size: number, i: number, t: number, out: number[]): void {
  const a = i * size, b = Math.min(i + 1, values.length / size - 1) * size;
  for (let k = 0; k < size; k++) out[k] = values[a + k]! + (values[b + k]! - values[a + k]!) * t;
}

/**
 * Rotations i and i+1 (axis x y z, angle) mixed by t along the shorter arc
 * (spherical linear interpolation of the unit quaternions, 19.4.7); the
 * result as axis and angle.
 */
export function slerpRotation(values: readonly number[], i: number, t: number, out: number[]): void {
  const a = i * 4, b = Math.min(i + 1, values.length / 4 - 1) * 4;
  quat.fromAxisAngle(_q0, values[a]!, values[a + 1]!, values[a + 2]!, values[a + 3]!);
  quat.fromAxisAngle(_q1, values[b]!, values[b + 1]!, values[b + 2]!, values[b + 3]!);
  quat.toAxisAngle(_r, quat.slerp(_q0, _q0, _q1, t));
  for (let k = 0; k < 4; k++) out[k] = _r[k]!;
}

const _q0 = quat.create(), _q1 = quat.create(), _r = new Float64Array(4);

/**
 * Colours i and i+1 mixed by t in HSV (19.4.2): hue the shorter way
 * round the circle (so from red at 350° to 10° through 0°, not through
 * green), saturation and value linearly; the result as RGB.
 */
export function hsvColor(values: readonly number[], i: number, t: number, out: number[]): void {
  const a = i * 3, b = Math.min(i + 1, values.length / 3 - 1) * 3;
  toHsv(values, a, _h0);
  toHsv(values, b, _h1);
  // a grey has no hue: it takes the other end's, so only saturation and value change
  if (_h0[1] === 0) _h0[0] = _h1[0]!;
  if (_h1[1] === 0) _h1[0] = _h0[0]!;
  let dh = _h1[0]! - _h0[0]!;
  if (dh > 0.5) dh -= 1;
  else if (dh < -0.5) dh += 1;
  let h = _h0[0]! + dh * t;
  h -= Math.floor(h);
  fromHsv(h, _h0[1]! + (_h1[1]! - _h0[1]!) * t, _h0[2]! + (_h1[2]! - _h0[2]!) * t, out);
}

const _h0 = new Float64Array(3), _h1 = new Float64Array(3);
/** RGB at v[at..at+2] as hue (0–1 of a turn), saturation, value. */
export function toHsv(v: ArrayLike<number>, at: number, out: Float64Array): void {
  const r = v[at]!, g = v[at + 1]!, b = v[at + 2]!, max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
  let h = 0;
  if (d > 0) {
    if (max === r) h = ((g - b) / d) / 6;
    else if (max === g) h = ((b - r) / d + 2) / 6;
    else h = ((r - g) / d + 4) / 6;
    h -= Math.floor(h);
  }
  out[0] = h;
  out[1] = max > 0 ? d / max : 0;
  out[2] = max;
}

export function fromHsv(h: number, s: number, v: number, out: number[]): void {
  const k = (n: number): number => {
    const x = (n + h * 6) % 6;
    return v - v * s * Math.max(0, Math.min(x, 4 - x, 1));
  };
  out[0] = k(5); out[1] = k(3); out[2] = k(1);
}

/**
 * Lists i and i+1 of unit vectors (`count` each) mixed by t along great
 * circles (NormalInterpolator, 19.4.6): each result is of unit length.
 */
export function slerpNormals(values: readonly number[], count: number, i: number, t: number, out: number[]): void {
  const a = i * count * 3, last = values.length / (count * 3) - 1, b = Math.min(i + 1, last) * count * 3;
  for (let k = 0; k < count * 3; k += 3) {
    let x0 = values[a + k]!, y0 = values[a + k + 1]!, z0 = values[a + k + 2]!;
    let x1 = values[b + k]!, y1 = values[b + k + 1]!, z1 = values[b + k + 2]!;
    const l0 = Math.hypot(x0, y0, z0) || 1, l1 = Math.hypot(x1, y1, z1) || 1;
    x0 /= l0; y0 /= l0; z0 /= l0; x1 /= l1; y1 /= l1; z1 /= l1;
    const dot = Math.max(-1, Math.min(1, x0 * x1 + y0 * y1 + z0 * z1));
    const theta = Math.acos(dot), sin = Math.sin(theta);
    let s0 = 1 - t, s1 = t;
    if (sin > 1e-9) {
      s0 = Math.sin((1 - t) * theta) / sin;
      s1 = Math.sin(t * theta) / sin;
    }
    const x = s0 * x0 + s1 * x1, y = s0 * y0 + s1 * y1, z = s0 * z0 + s1 * z1, len = Math.hypot(x, y, z) || 1;
    out[k] = x / len; out[k + 1] = y / len; out[k + 2] = z / len;
  }
}

/**
 * EaseInEaseOut (19.4.3): the fraction within segment i, u (0–1), eased by
 * the segment's easeOut (its start key's second value) and easeIn (its end
 * key's first value), scaled down together when they add to more than 1;
 * the result in the key's range.
 */
export function easeFraction(key: readonly number[], ease: readonly number[], i: number, u: number): number {
  const n = key.length;
  if (n === 0) return u;
  if (n === 1) return key[0]!;
  let out = ease.length >= (i + 1) * 2 ? Math.max(0, ease[i * 2 + 1]!) : 0;
  let inn = ease.length >= (i + 2) * 2 ? Math.max(0, ease[(i + 1) * 2]!) : 0;
  const sum = out + inn;
  if (sum > 1) { out /= sum; inn /= sum; }
  const t = 1 / (2 - out - inn);
  let e: number;
  if (u < out) e = (t / out) * u * u;
  else if (u <= 1 - inn) e = t * (2 * u - out);
  else { const w = 1 - u; e = 1 - (t * w * w) / inn; }
  return key[i]! + e * (key[i + 1]! - key[i]!);
}

/**
 * The spline interpolators' Hermite curve through values of `size` numbers
 * (19.2.4): at segment i, parameter s, tangents from keyVelocity (all, or
 * only the two ends when it holds two) or, without it, the central
 * differences, scaled for keys unevenly spaced; the ends' tangents are zero
 * on an open curve unless given, and a closed curve's ends join.
 */
export function hermite(
  key: readonly number[], values: readonly number[], size: number, velocity: readonly number[], closed: boolean, normalize: boolean,
  i: number, s: number, out: number[],
): void {
  const n = key.length;
  if (n < 2) { for (let k = 0; k < size; k++) out[k] = values[k] ?? 0; return; }
  const join = closed && values.length >= n * size && sameValue(values, 0, n - 1, size);
  for (let k = 0; k < size; k++) {
    const v0 = values[i * size + k]!, v1 = values[(i + 1) * size + k]!;
    const t0 = tangent(key, values, size, velocity, join, normalize, i, k, true);
    const t1 = tangent(key, values, size, velocity, join, normalize, i + 1, k, false);
    const s2 = s * s, s3 = s2 * s;
    out[k] = (2 * s3 - 3 * s2 + 1) * v0 + (-2 * s3 + 3 * s2) * v1 + (s3 - 2 * s2 + s) * t0 + (s3 - s2) * t1;
  }
}

function sameValue(v: readonly number[], a: number, b: number, size: number): boolean {
  for (let k = 0; k < size; k++) if (v[a * size + k] !== v[b * size + k]) return false;
  return true;
}

/** Component k of the tangent at key j, as seen from the segment that starts there (`leaving`) or ends there. */
function tangent(
  key: readonly number[], v: readonly number[], size: number, velocity: readonly number[], closed: boolean, normalize: boolean,
  j: number, k: number, leaving: boolean,
): number {
  const n = key.length;
  const given = velocity.length === n * size ? velocity[j * size + k]!
    : velocity.length === 2 * size && (j === 0 || j === n - 1) ? velocity[(j === 0 ? 0 : 1) * size + k]! : NaN;
  const inner = j > 0 && j < n - 1;
  let t: number;
  if (!Number.isNaN(given)) {
    t = given;
    if (normalize) {
      // the velocity's length scaled to the whole curve's length over the whole key range
      let total = 0;
      for (let m = 0; m + 1 < n; m++) {
        let d = 0;
        for (let c = 0; c < size; c++) d += (v[(m + 1) * size + c]! - v[m * size + c]!) ** 2;
        total += Math.sqrt(d);
      }
      let len = 0;
      for (let c = 0; c < size; c++) len += (velocity.length === n * size ? velocity[j * size + c]! : velocity[(j === 0 ? 0 : 1) * size + c]!) ** 2;
      len = Math.sqrt(len);
      t = len > 0 ? (t * total) / len : 0;
    }
  } else if (inner || closed) {
    const prev = inner ? j - 1 : n - 2, next = inner ? j + 1 : 1;
    t = (v[next * size + k]! - v[prev * size + k]!) / 2;
  } else return 0;
  // uneven keys: the tangent scaled by the segment's share of its two neighbours (F⁻, F⁺)
  const prevKey = j > 0 ? key[j - 1]! : closed ? key[0]! - (key[n - 1]! - key[n - 2]!) : NaN;
  const nextKey = j < n - 1 ? key[j + 1]! : closed ? key[n - 1]! + (key[1]! - key[0]!) : NaN;
  if (Number.isNaN(prevKey) || Number.isNaN(nextKey) || nextKey === prevKey) return t;
  const f = leaving ? (2 * (nextKey - key[j]!)) / (nextKey - prevKey) : (2 * (key[j]! - prevKey)) / (nextKey - prevKey);
  return t * f;
}
