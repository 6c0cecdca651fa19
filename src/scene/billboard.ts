/**
 * A Billboard's turn (ISO/IEC 19775-1, 23.4.1): the rotation of its
 * coordinate system, in its parent's, that makes its local Z axis point at
 * the viewer.
 *
 *   axisOfRotation a ≠ 0   the rotation about a that brings Z into the
 *                          plane of a and the billboard-to-viewer vector v,
 *                          on v's side;
 *   axisOfRotation = 0     viewer alignment: Z along v, and Y parallel to
 *                          the viewer's up, as near as it can be across v.
 *
 * Where the turn is undefined — the viewer on the axis, Z along the axis,
 * the viewer at the origin, or up along v — the billboard keeps the turn it
 * had (the spec leaves it to the browser).
 */

import type { Mat4 } from '../math/mat4.js';

/**
 * Writes the turn into out (a rotation, column-major) for `axis`, the
 * viewer at `eye` and the viewer's up `up`, both in the Billboard's parent
 * coordinates; returns false (and leaves out as it was) where it is undefined.
 */
export function billboardTurn(out: Mat4, axis: ArrayLike<number>, eye: ArrayLike<number>, up: ArrayLike<number>): boolean {
  let ax = axis[0]!, ay = axis[1]!, az = axis[2]!;
  const vx = eye[0]!, vy = eye[1]!, vz = eye[2]!;
  const al = Math.hypot(ax, ay, az), vl = Math.hypot(vx, vy, vz);
  if (!(vl > 0)) return false;
  if (al > 0) {
    ax /= al; ay /= al; az /= al;
    // v and Z, each across the axis
    const vd = vx * ax + vy * ay + vz * az, zd = az;
    let px = vx - vd * ax, py = vy - vd * ay, pz = vz - vd * az;
    let qx = -zd * ax, qy = -zd * ay, qz = 1 - zd * az;
    const pl = Math.hypot(px, py, pz), ql = Math.hypot(qx, qy, qz);
    if (!(pl > 1e-12 * vl) || !(ql > 1e-12)) return false;
    px /= pl; py /= pl; pz /= pl;
    qx /= ql; qy /= ql; qz /= ql;
    // the signed angle from q to p about the axis
    const cx = qy * pz - qz * py, cy = qz * px - qx * pz, cz = qx * py - qy * px;
    const angle = Math.atan2(cx * ax + cy * ay + cz * az, qx * px + qy * py + qz * pz);
    rotation(out, ax, ay, az, angle);
    return true;
  }
  // viewer alignment: Z towards the viewer, Y as close to the viewer's up as Z allows
  const zx = vx / vl, zy = vy / vl, zz = vz / vl;
  const ud = up[0]! * zx + up[1]! * zy + up[2]! * zz;
  let yx = up[0]! - ud * zx, yy = up[1]! - ud * zy, yz = up[2]! - ud * zz;
  const yl = Math.hypot(yx, yy, yz);
  if (!(yl > 1e-12)) return false;
  yx /= yl; yy /= yl; yz /= yl;
  const xx = yy * zz - yz * zy, xy = yz * zx - yx * zz, xz = yx * zy - yy * zx;
  out.fill(0);
  out[0] = xx; out[1] = xy; out[2] = xz;
  out[4] = yx; out[5] = yy; out[6] = yz;
  out[8] = zx; out[9] = zy; out[10] = zz;
  out[15] = 1;
  return true;
}

/** The rotation by `angle` about the unit axis (x, y, z), column-major (Rodrigues). */
function rotation(out: Mat4, x: number, y: number, z: number, angle: number): void {
  const c = Math.cos(angle), s = Math.sin(angle), t = 1 - c;
  out.fill(0);
  out[0] = t * x * x + c; out[1] = t * x * y + s * z; out[2] = t * x * z - s * y;
  out[4] = t * x * y - s * z; out[5] = t * y * y + c; out[6] = t * y * z + s * x;
  out[8] = t * x * z + s * y; out[9] = t * y * z - s * x; out[10] = t * z * z + c;
  out[15] = 1;
}
