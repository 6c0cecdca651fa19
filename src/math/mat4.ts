/**
 * 4×4 matrices, column-major (element [col*4 + row]), as in OpenGL and
 * gl-matrix. Every function writes into `out` and returns it; none allocates,
 * and each one is safe when `out` aliases an input.
 */

export type Mat4 = Float64Array;
export type ReadonlyMat4 = Readonly<Float64Array>;

export function create(): Mat4 {
  const m = new Float64Array(16);
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

export function identity(out: Mat4): Mat4 {
  out.fill(0);
  out[0] = out[5] = out[10] = out[15] = 1;
  return out;
}

export function copy(out: Mat4, a: ReadonlyMat4): Mat4 {
  for (let i = 0; i < 16; i++) out[i] = a[i]!;
  return out;
}

/** out = a · b (apply b first, then a). */
export function multiply(out: Mat4, a: ReadonlyMat4, b: ReadonlyMat4): Mat4 {
  multiplyAt(out, 0, a, 0, b);
  return out;
}

/**
 * The matrices at offsets of flat arrays of them: out[o … o + 15] =
 * a[ao … ao + 15] · b. `out` may be `a` (a is read first), not `b`.
 */
export function multiplyAt(out: Float64Array, o: number, a: ArrayLike<number>, ao: number, b: ReadonlyMat4): void {
  const a00 = a[ao]!, a01 = a[ao + 1]!, a02 = a[ao + 2]!, a03 = a[ao + 3]!;
  const a10 = a[ao + 4]!, a11 = a[ao + 5]!, a12 = a[ao + 6]!, a13 = a[ao + 7]!;
  const a20 = a[ao + 8]!, a21 = a[ao + 9]!, a22 = a[ao + 10]!, a23 = a[ao + 11]!;
  const a30 = a[ao + 12]!, a31 = a[ao + 13]!, a32 = a[ao + 14]!, a33 = a[ao + 15]!;
  for (let c = 0; c < 4; c++) {
    const b0 = b[c * 4]!, b1 = b[c * 4 + 1]!, b2 = b[c * 4 + 2]!, b3 = b[c * 4 + 3]!;
    out[o + c * 4] = a00 * b0 + a10 * b1 + a20 * b2 + a30 * b3;
    out[o + c * 4 + 1] = a01 * b0 + a11 * b1 + a21 * b2 + a31 * b3;
    out[o + c * 4 + 2] = a02 * b0 + a12 * b1 + a22 * b2 + a32 * b3;
    out[o + c * 4 + 3] = a03 * b0 + a13 * b1 + a23 * b2 + a33 * b3;
  }
}

export function fromTranslation(out: Mat4, x: number, y: number, z: number): Mat4 {
  identity(out);
  out[12] = x;
  out[13] = y;
  out[14] = z;
  return out;
}

export function fromScaling(out: Mat4, x: number, y: number, z: number): Mat4 {
  identity(out);
  out[0] = x;
  out[5] = y;
  out[10] = z;
  return out;
}

/**
 * Rotation by `angle` radians about the axis (x, y, z), right-handed, as an
 * X3D SFRotation. A zero axis gives the identity.
 */
export function fromRotation(out: Mat4, x: number, y: number, z: number, angle: number): Mat4 {
  const len = Math.hypot(x, y, z);
  identity(out);
  if (len === 0 || angle === 0) return out;
  x /= len;
  y /= len;
  z /= len;
  const s = Math.sin(angle), c = Math.cos(angle), t = 1 - c;
  out[0] = x * x * t + c;
  out[1] = y * x * t + z * s;
  out[2] = z * x * t - y * s;
  out[4] = x * y * t - z * s;
  out[5] = y * y * t + c;
  out[6] = z * y * t + x * s;
  out[8] = x * z * t + y * s;
  out[9] = y * z * t - x * s;
  out[10] = z * z * t + c;
  return out;
}

/** out = a⁻¹; returns null (and leaves out untouched) when a is singular. */
export function invert(out: Mat4, a: ReadonlyMat4): Mat4 | null {
  const a00 = a[0]!, a01 = a[1]!, a02 = a[2]!, a03 = a[3]!;
  const a10 = a[4]!, a11 = a[5]!, a12 = a[6]!, a13 = a[7]!;
  const a20 = a[8]!, a21 = a[9]!, a22 = a[10]!, a23 = a[11]!;
  const a30 = a[12]!, a31 = a[13]!, a32 = a[14]!, a33 = a[15]!;
  const b00 = a00 * a11 - a01 * a10, b01 = a00 * a12 - a02 * a10;
  const b02 = a00 * a13 - a03 * a10, b03 = a01 * a12 - a02 * a11;
  const b04 = a01 * a13 - a03 * a11, b05 = a02 * a13 - a03 * a12;
  const b06 = a20 * a31 - a21 * a30, b07 = a20 * a32 - a22 * a30;
  const b08 = a20 * a33 - a23 * a30, b09 = a21 * a32 - a22 * a31;
  const b10 = a21 * a33 - a23 * a31, b11 = a22 * a33 - a23 * a32;
  let det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  if (det === 0 || !Number.isFinite(det)) return null;
  det = 1 / det;
  out[0] = (a11 * b11 - a12 * b10 + a13 * b09) * det;
  out[1] = (a02 * b10 - a01 * b11 - a03 * b09) * det;
  out[2] = (a31 * b05 - a32 * b04 + a33 * b03) * det;
  out[3] = (a22 * b04 - a21 * b05 - a23 * b03) * det;
  out[4] = (a12 * b08 - a10 * b11 - a13 * b07) * det;
  out[5] = (a00 * b11 - a02 * b08 + a03 * b07) * det;
  out[6] = (a32 * b02 - a30 * b05 - a33 * b01) * det;
  out[7] = (a20 * b05 - a22 * b02 + a23 * b01) * det;
  out[8] = (a10 * b10 - a11 * b08 + a13 * b06) * det;
  out[9] = (a01 * b08 - a00 * b10 - a03 * b06) * det;
  out[10] = (a30 * b04 - a31 * b02 + a33 * b00) * det;
  out[11] = (a21 * b02 - a20 * b04 - a23 * b00) * det;
  out[12] = (a11 * b07 - a10 * b09 - a12 * b06) * det;
  out[13] = (a00 * b09 - a01 * b07 + a02 * b06) * det;
  out[14] = (a31 * b01 - a30 * b03 - a32 * b00) * det;
  out[15] = (a20 * b03 - a21 * b01 + a22 * b00) * det;
  return out;
}

/**
 * The 3×3 normal matrix (inverse transpose of the upper-left 3×3), written
 * into the upper-left of a 4×4 `out` with the rest identity. Normals
 * transformed by it stay perpendicular to transformed surfaces under
 * non-uniform scale. Returns null for a singular matrix.
 */
export function normalMatrix(out: Mat4, a: ReadonlyMat4): Mat4 | null {
  const a00 = a[0]!, a01 = a[1]!, a02 = a[2]!;
  const a10 = a[4]!, a11 = a[5]!, a12 = a[6]!;
  const a20 = a[8]!, a21 = a[9]!, a22 = a[10]!;
  const c00 = a11 * a22 - a12 * a21, c01 = a12 * a20 - a10 * a22, c02 = a10 * a21 - a11 * a20;
  const det = a00 * c00 + a01 * c01 + a02 * c02;
  if (det === 0 || !Number.isFinite(det)) return null;
  const id = 1 / det;
  // inverse transpose = cofactor matrix / det
  out[0] = c00 * id;
  out[1] = (a02 * a21 - a01 * a22) * id;
  out[2] = (a01 * a12 - a02 * a11) * id;
  out[3] = 0;
  out[4] = c01 * id;
  out[5] = (a00 * a22 - a02 * a20) * id;
  out[6] = (a02 * a10 - a00 * a12) * id;
  out[7] = 0;
  out[8] = c02 * id;
  out[9] = (a01 * a20 - a00 * a21) * id;
  out[10] = (a00 * a11 - a01 * a10) * id;
  out[11] = 0;
  out[12] = out[13] = out[14] = 0;
  out[15] = 1;
  // The block above is (A⁻¹) in column-major; transpose it in place to get A⁻ᵀ.
  let t = out[1]!; out[1] = out[4]!; out[4] = t;
  t = out[2]!; out[2] = out[8]!; out[8] = t;
  t = out[6]!; out[6] = out[9]!; out[9] = t;
  return out;
}

/** Writes m·(x, y, z, 1) into out[o..o+2] (affine: the w row is ignored). */
export function transformPointInto(
  out: Float64Array, o: number, m: ReadonlyMat4, x: number, y: number, z: number,
): void {
  out[o] = m[0]! * x + m[4]! * y + m[8]! * z + m[12]!;
  out[o + 1] = m[1]! * x + m[5]! * y + m[9]! * z + m[13]!;
  out[o + 2] = m[2]! * x + m[6]! * y + m[10]! * z + m[14]!;
}

/**
 * Writes the clip coordinates X Y W of the point (x, y, z) under the
 * projective map m (its rows 0, 1 and 3: the depth row is not needed).
 */
export function clipInto(out: Float64Array, o: number, m: ReadonlyMat4, x: number, y: number, z: number): void {
  out[o] = m[0]! * x + m[4]! * y + m[8]! * z + m[12]!;
  out[o + 1] = m[1]! * x + m[5]! * y + m[9]! * z + m[13]!;
  out[o + 2] = m[3]! * x + m[7]! * y + m[11]! * z + m[15]!;
}

/**
 * The point (x, y, z) projected by m to the screen, as gl-matrix's
 * transformMat4 with the perspective divide: writes X/W and Y/W at o and
 * o + 1 when W > 0, and leaves them alone otherwise (behind the eye, or
 * NaN); returns W.
 */
export function projectInto(out: Float64Array, o: number, m: ReadonlyMat4, x: number, y: number, z: number): number {
  const w = m[3]! * x + m[7]! * y + m[11]! * z + m[15]!;
  if (w > 0) {
    out[o] = (m[0]! * x + m[4]! * y + m[8]! * z + m[12]!) / w;
    out[o + 1] = (m[1]! * x + m[5]! * y + m[9]! * z + m[13]!) / w;
  }
  return w;
}

/** Writes the upper 3×3 of m applied to the direction (x, y, z). */
export function transformDirectionInto(
  out: Float64Array, o: number, m: ReadonlyMat4, x: number, y: number, z: number,
): void {
  out[o] = m[0]! * x + m[4]! * y + m[8]! * z;
  out[o + 1] = m[1]! * x + m[5]! * y + m[9]! * z;
  out[o + 2] = m[2]! * x + m[6]! * y + m[10]! * z;
}

/**
 * Largest singular value of the upper 3×3: how much m can stretch a length,
 * so a sphere of radius r maps inside a sphere of radius r·maxScale(m).
 * Exact (largest eigenvalue of AᵀA by the closed form for symmetric 3×3
 * matrices, Smith 1961), not the column-norm guess that shear defeats.
 */
export function maxScale(m: ReadonlyMat4): number {
  const c0x = m[0]!, c0y = m[1]!, c0z = m[2]!;
  const c1x = m[4]!, c1y = m[5]!, c1z = m[6]!;
  const c2x = m[8]!, c2y = m[9]!, c2z = m[10]!;
  const a = c0x * c0x + c0y * c0y + c0z * c0z;
  const b = c1x * c1x + c1y * c1y + c1z * c1z;
  const c = c2x * c2x + c2y * c2y + c2z * c2z;
  const d = c0x * c1x + c0y * c1y + c0z * c1z;
  const e = c1x * c2x + c1y * c2y + c1z * c2z;
  const f = c0x * c2x + c0y * c2y + c0z * c2z;
  const p1 = d * d + e * e + f * f;
  const q = (a + b + c) / 3;
  if (p1 <= 1e-30 * q * q) return Math.sqrt(Math.max(a, b, c));
  const p2 = (a - q) * (a - q) + (b - q) * (b - q) + (c - q) * (c - q) + 2 * p1;
  const p = Math.sqrt(p2 / 6);
  const ia = (a - q) / p, ib = (b - q) / p, ic = (c - q) / p, id = d / p, ie = e / p, iff = f / p;
  const detB = ia * (ib * ic - ie * ie) - id * (id * ic - ie * iff) + iff * (id * ie - ib * iff);
  const r = Math.min(1, Math.max(-1, detB / 2));
  const lambda = q + 2 * p * Math.cos(Math.acos(r) / 3);
  return Math.sqrt(Math.max(lambda, a, b, c));
}

/**
 * Largest stretch of the plane spanned by the X and Z columns: how big a
 * circle in the XZ plane (a cylinder's or cone's cross-section) can appear,
 * without the Y axis's length counting (largest singular value of [x z]).
 */
export function maxScaleXZ(m: ReadonlyMat4): number {
  const a = m[0]! * m[0]! + m[1]! * m[1]! + m[2]! * m[2]!;
  const b = m[8]! * m[8]! + m[9]! * m[9]! + m[10]! * m[10]!;
  const d = m[0]! * m[8]! + m[1]! * m[9]! + m[2]! * m[10]!;
  const h = (a - b) / 2;
  return Math.sqrt((a + b) / 2 + Math.sqrt(h * h + d * d));
}
