/**
 * Gouraud shading as SVG linear gradients.
 *
 * A colour field that is affine over the screen, c(x, y) = c₀ + Gₓ·x + G_y·y,
 * is what Gouraud shading draws on a triangle: the vertex colours
 * interpolated linearly in screen space. A two-stop `linearGradient`
 * (gradientUnits="userSpaceOnUse") paints c₁ + (c₂ − c₁)·s, with s the
 * position along the gradient vector — an affine field too, but one whose
 * colours lie on one line of colour space. So a field whose channels all
 * change along the same screen direction (one light colour, no
 * highlight: X3D's default material under the headlight) is drawn exactly,
 * and any other field needs its best single-direction part.
 *
 * That part comes from the 2 × 2 matrix M = GᵀG: its larger eigenvector u
 * is the screen direction of fastest colour change, and the smaller
 * eigenvalue λ₂ measures what a gradient along u leaves out. Running the
 * gradient through the middle of the polygon's extent across u keeps the
 * colour error within √λ₂ · (half that extent) everywhere in the polygon;
 * the caller cuts the polygon across u where that exceeds its tolerance
 * (each cut halves the bound).
 *
 * Fields come from vertex colours: exact through three vertices, least
 * squares through more (a quad of a sphere is nearly, not exactly, affine:
 * `fitField` returns the largest miss at a vertex so the caller can draw
 * the polygon as triangles instead).
 */

/** Values of a field: origin x y, colour r g b at the origin, ∂/∂x r g b, ∂/∂y r g b. */
export const FIELD = 11;
/** Values of a gradient: x1 y1 x2 y2, start colour r g b, end colour r g b. */
export const GRADIENT = 10;

/**
 * The least-squares affine field through n points: screen x y pairs in
 * `xy`, colours r g b (0–1) in `rgb`. Returns the largest difference
 * between a vertex colour and the field, per channel (0 for a triangle).
 */
export function fitField(out: Float64Array, xy: Float64Array, rgb: Float64Array, n: number): number {
  let mx = 0, my = 0;
  for (let k = 0; k < n; k++) { mx += xy[k * 2]!; my += xy[k * 2 + 1]!; }
  mx /= n; my /= n;
  let sxx = 0, sxy = 0, syy = 0;
  for (let k = 0; k < n; k++) {
    const dx = xy[k * 2]! - mx, dy = xy[k * 2 + 1]! - my;
    sxx += dx * dx; sxy += dx * dy; syy += dy * dy;
  }
  const det = sxx * syy - sxy * sxy;
  // points on one screen line (a polygon seen edge-on): no slope across it
  const flat = !(det > 1e-12 * (sxx + syy) * (sxx + syy));
  out[0] = mx; out[1] = my;
  for (let ch = 0; ch < 3; ch++) {
    let mean = 0;
    for (let k = 0; k < n; k++) mean += rgb[k * 3 + ch]!;
    mean /= n;
    let sxc = 0, syc = 0;
    if (!flat) {
      for (let k = 0; k < n; k++) {
        const dc = rgb[k * 3 + ch]! - mean;
        sxc += (xy[k * 2]! - mx) * dc;
        syc += (xy[k * 2 + 1]! - my) * dc;
      }
    }
    out[2 + ch] = mean;
    out[5 + ch] = flat ? 0 : (syy * sxc - sxy * syc) / det;
    out[8 + ch] = flat ? 0 : (sxx * syc - sxy * sxc) / det;
  }
  if (n <= 3 && !flat) return 0;
  let miss = 0;
  for (let k = 0; k < n; k++) {
    const dx = xy[k * 2]! - mx, dy = xy[k * 2 + 1]! - my;
    for (let ch = 0; ch < 3; ch++) {
      const e = Math.abs(rgb[k * 3 + ch]! - (out[2 + ch]! + out[5 + ch]! * dx + out[8 + ch]! * dy));
      if (e > miss) miss = e;
    }
  }
  return miss;
}

const clamp01 = (c: number): number => (c <= 0 ? 0 : c >= 1 ? 1 : c);

/** The field's colour at (x, y), channel by channel, into out[o..o+2], clamped to 0–1. */
export function fieldAt(field: Float64Array, x: number, y: number, out: Float64Array, o: number): void {
  const dx = x - field[0]!, dy = y - field[1]!;
  for (let ch = 0; ch < 3; ch++) out[o + ch] = clamp01(field[2 + ch]! + field[5 + ch]! * dx + field[8 + ch]! * dy);
}

/** Unit direction of fastest change and what a gradient along it leaves out (see the header). */
export interface Direction { ux: number; uy: number; rest: number }
const dir: Direction = { ux: 1, uy: 0, rest: 0 };

/** The field's direction of fastest change and what a gradient along it leaves out (a shared object, read at once). */
export function directionOf(field: Float64Array): Direction {
  let a = 0, b = 0, c = 0;
  for (let ch = 0; ch < 3; ch++) {
    const gx = field[5 + ch]!, gy = field[8 + ch]!;
    a += gx * gx; b += gx * gy; c += gy * gy;
  }
  const half = (a - c) / 2, disc = Math.sqrt(half * half + b * b);
  const l1 = (a + c) / 2 + disc, l2 = (a + c) / 2 - disc;
  // eigenvector of l1: (l1 − c, b) or (b, l1 − a), whichever is longer (stable)
  let ux = l1 - c, uy = b;
  const vx = b, vy = l1 - a;
  if (vx * vx + vy * vy > ux * ux + uy * uy) { ux = vx; uy = vy; }
  const len = Math.hypot(ux, uy);
  if (len > 0) { dir.ux = ux / len; dir.uy = uy / len; } else { dir.ux = 1; dir.uy = 0; }
  dir.rest = l2 > 0 ? Math.sqrt(l2) : 0;
  return dir;
}

/**
 * The two-stop gradient for the field over the polygon's n screen
 * vertices (x y pairs in xy, `stride` values apart) into out (GRADIENT
 * values). Returns the colour error bound in the polygon (0–1, Euclidean
 * over r g b), and writes across[0..2] = the unit direction across the
 * gradient and the middle of the polygon's extent along it, where a cut
 * halves the error.
 */
export function gradientOf(
  field: Float64Array, xy: Float64Array, n: number, stride: number, out: Float64Array, across: Float64Array,
): number {
  const d = directionOf(field);
  const ux = d.ux, uy = d.uy, vx = -uy, vy = ux;
  const ox = field[0]!, oy = field[1]!;
  let pmin = Infinity, pmax = -Infinity, qmin = Infinity, qmax = -Infinity;
  for (let k = 0; k < n; k++) {
    const dx = xy[k * stride]! - ox, dy = xy[k * stride + 1]! - oy;
    const p = ux * dx + uy * dy, q = vx * dx + vy * dy;
    if (p < pmin) pmin = p;
    if (p > pmax) pmax = p;
    if (q < qmin) qmin = q;
    if (q > qmax) qmax = q;
  }
  const qmid = (qmin + qmax) / 2;
  const sx = ox + pmin * ux + qmid * vx, sy = oy + pmin * uy + qmid * vy;
  const ex = ox + pmax * ux + qmid * vx, ey = oy + pmax * uy + qmid * vy;
  out[0] = sx; out[1] = sy; out[2] = ex; out[3] = ey;
  fieldAt(field, sx, sy, out, 4);
  fieldAt(field, ex, ey, out, 7);
  across[0] = vx; across[1] = vy; across[2] = vx * ox + vy * oy + qmid;
  return d.rest * (qmax - qmin) / 2;
}

/** 0–1 colour → 0xRRGGBB. */
export function packRgb(rgb: Float64Array, o: number): number {
  const r = Math.round(clamp01(rgb[o]!) * 255), g = Math.round(clamp01(rgb[o + 1]!) * 255), b = Math.round(clamp01(rgb[o + 2]!) * 255);
  return (r << 16) | (g << 8) | b;
}
