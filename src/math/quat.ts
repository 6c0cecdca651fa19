/**
 * Unit quaternions (x, y, z, w) for camera orientation: they compose and
 * interpolate without the drift and gimbal flips of Euler angles. Functions
 * write into `out`, never allocate, and tolerate `out` aliasing an input.
 */

export type Quat = Float64Array;
export type ReadonlyQuat = Readonly<Float64Array>;

export function create(): Quat {
  const q = new Float64Array(4);
  q[3] = 1;
  return q;
}

/** From an X3D SFRotation (axis x y z, angle in radians). A zero axis is the identity. */
export function fromAxisAngle(out: Quat, x: number, y: number, z: number, angle: number): Quat {
  const len = Math.hypot(x, y, z);
  if (len === 0 || !Number.isFinite(len)) {
    out[0] = out[1] = out[2] = 0;
    out[3] = 1;
    return out;
  }
  const s = Math.sin(angle / 2) / len;
  out[0] = x * s;
  out[1] = y * s;
  out[2] = z * s;
  out[3] = Math.cos(angle / 2);
  return out;
}

/** Back to axis–angle, written to out[0..3]; angle in [0, π]·2 range as X3D writes it. */
export function toAxisAngle(out: Float64Array, q: ReadonlyQuat): Float64Array {
  let x = q[0]!, y = q[1]!, z = q[2]!, w = q[3]!;
  if (w < 0) { x = -x; y = -y; z = -z; w = -w; }
  const s = Math.hypot(x, y, z);
  if (s < 1e-12) {
    out[0] = 0; out[1] = 0; out[2] = 1; out[3] = 0;
    return out;
  }
  out[0] = x / s;
  out[1] = y / s;
  out[2] = z / s;
  out[3] = 2 * Math.atan2(s, w);
  return out;
}

/** out = a · b: rotate by b first, then by a. */
export function multiply(out: Quat, a: ReadonlyQuat, b: ReadonlyQuat): Quat {
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!;
  const bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  out[0] = ax * bw + aw * bx + ay * bz - az * by;
  out[1] = ay * bw + aw * by + az * bx - ax * bz;
  out[2] = az * bw + aw * bz + ax * by - ay * bx;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

export function normalize(out: Quat, a: ReadonlyQuat): Quat {
  const len = Math.hypot(a[0]!, a[1]!, a[2]!, a[3]!);
  if (len === 0 || !Number.isFinite(len)) {
    out[0] = out[1] = out[2] = 0;
    out[3] = 1;
    return out;
  }
  out[0] = a[0]! / len;
  out[1] = a[1]! / len;
  out[2] = a[2]! / len;
  out[3] = a[3]! / len;
  return out;
}

/** Rotates the vector (x, y, z) by q and writes it to out[o..o+2]. */
export function rotateInto(
  out: Float64Array, o: number, q: ReadonlyQuat, x: number, y: number, z: number,
): void {
  const qx = q[0]!, qy = q[1]!, qz = q[2]!, qw = q[3]!;
  // v' = v + 2w(u×v) + 2u×(u×v), u = (qx, qy, qz)
  const tx = 2 * (qy * z - qz * y);
  const ty = 2 * (qz * x - qx * z);
  const tz = 2 * (qx * y - qy * x);
  out[o] = x + qw * tx + (qy * tz - qz * ty);
  out[o + 1] = y + qw * ty + (qz * tx - qx * tz);
  out[o + 2] = z + qw * tz + (qx * ty - qy * tx);
}

/** The rotation as a 4×4 column-major matrix (no translation). */
export function toMat4(out: Float64Array, q: ReadonlyQuat): Float64Array {
  const x = q[0]!, y = q[1]!, z = q[2]!, w = q[3]!;
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, yx = y * x2, yy = y * y2, zx = z * x2, zy = z * y2, zz = z * z2;
  const wx = w * x2, wy = w * y2, wz = w * z2;
  out[0] = 1 - yy - zz; out[1] = yx + wz; out[2] = zx - wy; out[3] = 0;
  out[4] = yx - wz; out[5] = 1 - xx - zz; out[6] = zy + wx; out[7] = 0;
  out[8] = zx + wy; out[9] = zy - wx; out[10] = 1 - xx - yy; out[11] = 0;
  out[12] = 0; out[13] = 0; out[14] = 0; out[15] = 1;
  return out;
}

/**
 * The orientation whose −Z axis looks along `dir` and whose +Y axis is as
 * close to `up` as possible (X3D cameras look down their local −Z). When dir
 * is parallel to up, another up is chosen so the result is still a rotation.
 */
export function lookRotation(
  out: Quat, dx: number, dy: number, dz: number, ux: number, uy: number, uz: number,
): Quat {
  let len = Math.hypot(dx, dy, dz);
  if (len === 0) return fromAxisAngle(out, 0, 0, 1, 0);
  // back axis z = -dir
  const zx = -dx / len, zy = -dy / len, zz = -dz / len;
  // x = up × z
  let xx = uy * zz - uz * zy, xy = uz * zx - ux * zz, xz = ux * zy - uy * zx;
  len = Math.hypot(xx, xy, xz);
  if (len < 1e-9) {
    // looking straight along up: pick the world axis least parallel to z
    const ax = Math.abs(zx) < 0.9 ? 1 : 0, ay = ax ? 0 : 1;
    xx = ay * zz; xy = -ax * zz; xz = ax * zy - ay * zx;
    len = Math.hypot(xx, xy, xz);
  }
  xx /= len; xy /= len; xz /= len;
  const yx = zy * xz - zz * xy, yy = zz * xx - zx * xz, yz = zx * xy - zy * xx;
  // rotation matrix columns x, y, z → quaternion (Shepperd's method)
  const trace = xx + yy + zz;
  if (trace > 0) {
    const s = Math.sqrt(trace + 1) * 2;
    out[3] = 0.25 * s;
    out[0] = (yz - zy) / s;
    out[1] = (zx - xz) / s;
    out[2] = (xy - yx) / s;
  } else if (xx > yy && xx > zz) {
    const s = Math.sqrt(1 + xx - yy - zz) * 2;
    out[3] = (yz - zy) / s;
    out[0] = 0.25 * s;
    out[1] = (yx + xy) / s;
    out[2] = (zx + xz) / s;
  } else if (yy > zz) {
    const s = Math.sqrt(1 + yy - xx - zz) * 2;
    out[3] = (zx - xz) / s;
    out[0] = (yx + xy) / s;
    out[1] = 0.25 * s;
    out[2] = (zy + yz) / s;
  } else {
    const s = Math.sqrt(1 + zz - xx - yy) * 2;
    out[3] = (xy - yx) / s;
    out[0] = (zx + xz) / s;
    out[1] = (zy + yz) / s;
    out[2] = 0.25 * s;
  }
  return normalize(out, out);
}

/**
 * Spherical linear interpolation from a (t = 0) to b (t = 1) along the
 * shorter arc; near-equal rotations fall back to a normalized lerp.
 */
export function slerp(out: Quat, a: ReadonlyQuat, b: ReadonlyQuat, t: number): Quat {
  let bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  let cos = a[0]! * bx + a[1]! * by + a[2]! * bz + a[3]! * bw;
  if (cos < 0) { cos = -cos; bx = -bx; by = -by; bz = -bz; bw = -bw; }
  let ka = 1 - t, kb = t;
  if (cos < 0.9995) {
    const angle = Math.acos(cos), sin = Math.sin(angle);
    ka = Math.sin((1 - t) * angle) / sin;
    kb = Math.sin(t * angle) / sin;
  }
  out[0] = ka * a[0]! + kb * bx;
  out[1] = ka * a[1]! + kb * by;
  out[2] = ka * a[2]! + kb * bz;
  out[3] = ka * a[3]! + kb * bw;
  return normalize(out, out);
}

/** The inverse rotation of a unit quaternion. */
export function conjugate(out: Quat, a: ReadonlyQuat): Quat {
  out[0] = -a[0]!;
  out[1] = -a[1]!;
  out[2] = -a[2]!;
  out[3] = a[3]!;
  return out;
}
