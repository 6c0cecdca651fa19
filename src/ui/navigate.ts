/**
 * Camera moves, as pure maths on a Camera in place:
 *   examining   orbit about a centre (keeps the distance to it), pan, zoom,
 *               and the fixed views of the SVG translator this project
 *               grew from (Sangtrakulcharoen, "3D Graphics without
 *               Plugins using SVG", San José State University);
 *   travelling  turn and walk or fly (keep the camera level: its right axis
 *               stays at right angles to worldUp, so there is no roll);
 *   framing     fit a bounding sphere into view, look at one;
 *   transitions interpolate between two cameras.
 * Nothing here allocates.
 */

import * as quat from '../math/quat.js';
import type { Camera } from '../scene/camera.js';

const _q = quat.create();
const _v = new Float64Array(9);

/** Rotates the camera about `center` by `angle` radians around the world axis (ax, ay, az). */
export function rotateAbout(camera: Camera, center: Float64Array, ax: number, ay: number, az: number, angle: number): void {
  quat.fromAxisAngle(_q, ax, ay, az, angle);
  const p = camera.position;
  quat.rotateInto(_v, 0, _q, p[0]! - center[0]!, p[1]! - center[1]!, p[2]! - center[2]!);
  p[0] = center[0]! + _v[0]!;
  p[1] = center[1]! + _v[1]!;
  p[2] = center[2]! + _v[2]!;
  quat.multiply(camera.orientation, _q, camera.orientation);
  quat.normalize(camera.orientation, camera.orientation);
}

/**
 * Orbit as a drag does: `yaw` turns about the camera's up axis, `pitch`
 * about its right axis, both through `center` (radians). Using the camera's
 * own axes means no pole where the view would flip.
 */
export function orbit(camera: Camera, center: Float64Array, yaw: number, pitch: number): void {
  camera.up(_v, 3);
  if (yaw !== 0) rotateAbout(camera, center, _v[3]!, _v[4]!, _v[5]!, -yaw);
  quat.rotateInto(_v, 6, camera.orientation, 1, 0, 0);
  if (pitch !== 0) rotateAbout(camera, center, _v[6]!, _v[7]!, _v[8]!, -pitch);
}

/**
 * Moves the camera towards (factor < 1) or away from (factor > 1) the
 * centre. A camera standing on the centre moves along its view instead, as
 * if the centre were one unit ahead.
 */
export function zoom(camera: Camera, center: Float64Array, factor: number): void {
  if (!(factor > 0) || !Number.isFinite(factor)) return;
  const p = camera.position;
  if (Math.hypot(p[0]! - center[0]!, p[1]! - center[1]!, p[2]! - center[2]!) < 1e-12) {
    camera.forward(_v, 0);
    for (let i = 0; i < 3; i++) p[i] = p[i]! + _v[i]! * (1 - factor);
    return;
  }
  for (let i = 0; i < 3; i++) p[i] = center[i]! + (p[i]! - center[i]!) * factor;
}

export type ViewName = 'front' | 'back' | 'left' | 'right' | 'top' | 'bottom';

/** Direction from the centre to the camera, and the camera's up, per view. */
const VIEWS: Record<ViewName, [number, number, number, number, number, number]> = {
  front: [0, 0, 1, 0, 1, 0],
  back: [0, 0, -1, 0, 1, 0],
  left: [-1, 0, 0, 0, 1, 0],
  right: [1, 0, 0, 0, 1, 0],
  top: [0, 1, 0, 0, 0, -1],
  bottom: [0, -1, 0, 0, 0, 1],
};

/** Puts the camera on one side of the centre, at its current distance, looking at it. */
export function standardView(camera: Camera, center: Float64Array, name: ViewName): void {
  const [dx, dy, dz, ux, uy, uz] = VIEWS[name];
  const p = camera.position;
  const d = Math.hypot(p[0]! - center[0]!, p[1]! - center[1]!, p[2]! - center[2]!) || 10;
  p[0] = center[0]! + dx * d;
  p[1] = center[1]! + dy * d;
  p[2] = center[2]! + dz * d;
  quat.lookRotation(camera.orientation, -dx, -dy, -dz, ux, uy, uz);
}

export const VIEW_NAMES: readonly ViewName[] = ['front', 'back', 'left', 'right', 'top', 'bottom'];

/** Moves camera and centre of rotation together by (dx, dy) world units along the camera's right and up axes. */
export function pan(camera: Camera, dx: number, dy: number): void {
  quat.rotateInto(_v, 0, camera.orientation, 1, 0, 0);
  quat.rotateInto(_v, 3, camera.orientation, 0, 1, 0);
  const p = camera.position, c = camera.centerOfRotation;
  for (let i = 0; i < 3; i++) {
    const d = _v[i]! * dx + _v[3 + i]! * dy;
    p[i] = p[i]! + d;
    c[i] = c[i]! + d;
  }
}

/** How far the forward axis may come to worldUp (or its opposite) when pitching: 1°. */
const PITCH_MARGIN = Math.PI / 180;

/**
 * Turns the camera where it stands: `yaw` radians about worldUp (positive
 * turns left), `pitch` about its right axis (positive looks up), stopping
 * one degree short of straight up or down. The result is level.
 */
export function turn(camera: Camera, yaw: number, pitch: number): void {
  const u = camera.worldUp;
  const cos = horizontal(camera);
  let hx = _h[0]!, hy = _h[1]!, hz = _h[2]!;
  // angle between forward and up, after the pitch, kept inside (margin, π − margin)
  const from = Math.acos(Math.max(-1, Math.min(1, cos)));
  const to = Math.max(PITCH_MARGIN, Math.min(Math.PI - PITCH_MARGIN, from - pitch));
  // forward = cos(to)·up + sin(to)·h, with h the horizontal part of forward (turned by yaw)
  if (yaw !== 0) {
    quat.fromAxisAngle(_q, u[0]!, u[1]!, u[2]!, yaw);
    quat.rotateInto(_v, 3, _q, hx, hy, hz);
    hx = _v[3]!; hy = _v[4]!; hz = _v[5]!;
  }
  const c = Math.cos(to), s = Math.sin(to);
  quat.lookRotation(camera.orientation, c * u[0]! + s * hx, c * u[1]! + s * hy, c * u[2]! + s * hz, u[0]!, u[1]!, u[2]!);
}

const _h = new Float64Array(3);

/**
 * The view direction's part at right angles to worldUp, as a unit vector
 * into _h; returns the cosine between the view and worldUp. Looking
 * straight along up there is none: the way the top of the picture points
 * (looking down) or its bottom (looking up) stands in, as for a person
 * tilting their head.
 */
function horizontal(camera: Camera): number {
  const u = camera.worldUp;
  camera.forward(_v, 0);
  const d = _v[0]! * u[0]! + _v[1]! * u[1]! + _v[2]! * u[2]!;
  let x = _v[0]! - d * u[0]!, y = _v[1]! - d * u[1]!, z = _v[2]! - d * u[2]!;
  let len = Math.hypot(x, y, z);
  if (len < 1e-12) {
    camera.up(_v, 0);
    const k = -Math.sign(d) || 1;
    x = _v[0]! * k; y = _v[1]! * k; z = _v[2]! * k;
    len = Math.hypot(x, y, z) || 1;
  }
  _h[0] = x / len;
  _h[1] = y / len;
  _h[2] = z / len;
  return d;
}

/** Removes any roll: the same view direction, with the camera's up as close to worldUp as it can be. */
export function level(camera: Camera): void {
  turn(camera, 0, 0);
}

/**
 * WALK: moves `ahead` units along the view direction projected onto the
 * ground plane (at right angles to worldUp) and `aside` units to the right.
 * Height above the ground and the up vector do not change.
 */
export function walk(camera: Camera, ahead: number, aside: number): void {
  const u = camera.worldUp;
  horizontal(camera);
  const fx = _h[0]!, fy = _h[1]!, fz = _h[2]!;
  // right = forward × up
  const rx = fy * u[2]! - fz * u[1]!, ry = fz * u[0]! - fx * u[2]!, rz = fx * u[1]! - fy * u[0]!;
  const p = camera.position;
  p[0] = p[0]! + fx * ahead + rx * aside;
  p[1] = p[1]! + fy * ahead + ry * aside;
  p[2] = p[2]! + fz * ahead + rz * aside;
}

/** FLY: moves `ahead` units along the view direction itself and `aside` units to the right. */
export function fly(camera: Camera, ahead: number, aside: number): void {
  camera.forward(_v, 0);
  quat.rotateInto(_v, 3, camera.orientation, 1, 0, 0);
  const p = camera.position;
  for (let i = 0; i < 3; i++) p[i] = p[i]! + _v[i]! * ahead + _v[3 + i]! * aside;
}

/**
 * Distance from which a sphere of `radius` just fits the picture: the field
 * of view applies to the smaller side (23.4.6), so the sphere fits both ways.
 */
export function fitDistance(camera: Camera, radius: number): number {
  const half = Math.min(camera.fieldOfView, Math.PI * 0.99) / 2;
  return Math.max(radius / Math.sin(half), camera.near + radius);
}

/** Keeps the view direction and backs the camera off so the sphere (cx, cy, cz, r) fills the picture; it becomes the centre of rotation. */
export function fitSphere(camera: Camera, cx: number, cy: number, cz: number, radius: number): void {
  if (!(radius > 0) || !Number.isFinite(radius)) radius = 1;
  const d = fitDistance(camera, radius);
  camera.forward(_v, 0);
  const p = camera.position;
  p[0] = cx - _v[0]! * d;
  p[1] = cy - _v[1]! * d;
  p[2] = cz - _v[2]! * d;
  camera.centerOfRotation[0] = cx;
  camera.centerOfRotation[1] = cy;
  camera.centerOfRotation[2] = cz;
}

/** LOOKAT: turns to face the sphere (level, keeping worldUp) and moves along that line until it fills the picture. */
export function lookAt(camera: Camera, cx: number, cy: number, cz: number, radius: number): void {
  const p = camera.position, u = camera.worldUp;
  const dx = cx - p[0]!, dy = cy - p[1]!, dz = cz - p[2]!;
  if (Math.hypot(dx, dy, dz) > 1e-12) quat.lookRotation(camera.orientation, dx, dy, dz, u[0]!, u[1]!, u[2]!);
  fitSphere(camera, cx, cy, cz, radius);
}

/** Transition easing (NavigationInfo transitionType): LINEAR, or ANIMATE's ease in and out. */
export function ease(t: number, type: 'LINEAR' | 'ANIMATE'): number {
  const x = Math.max(0, Math.min(1, t));
  return type === 'LINEAR' ? x : x * x * (3 - 2 * x);
}

const _c = quat.create();

/**
 * The camera a fraction `t` of the way from `a` to `b`. Orientation turns
 * along the shorter arc; the centre of rotation and the field of view move
 * in a straight line; and the camera's offset from its centre is carried in
 * its own axes, so it swings round the centre with the turn (from the front
 * view to the back one it goes round the scene, not through it) and moves
 * straight where the two cameras look the same way.
 */
export function interpolate(out: Camera, a: Camera, b: Camera, t: number): Camera {
  // each camera's offset from its centre, in its own axes: Rᵀ (p − c)
  const pa = a.position, ca = a.centerOfRotation, pb = b.position, cb = b.centerOfRotation;
  quat.conjugate(_c, a.orientation);
  quat.rotateInto(_v, 0, _c, pa[0]! - ca[0]!, pa[1]! - ca[1]!, pa[2]! - ca[2]!);
  quat.conjugate(_c, b.orientation);
  quat.rotateInto(_v, 3, _c, pb[0]! - cb[0]!, pb[1]! - cb[1]!, pb[2]! - cb[2]!);
  quat.slerp(out.orientation, a.orientation, b.orientation, t);
  const ox = _v[0]! + (_v[3]! - _v[0]!) * t, oy = _v[1]! + (_v[4]! - _v[1]!) * t, oz = _v[2]! + (_v[5]! - _v[2]!) * t;
  quat.rotateInto(_v, 6, out.orientation, ox, oy, oz);
  for (let i = 0; i < 3; i++) {
    out.centerOfRotation[i] = ca[i]! + (cb[i]! - ca[i]!) * t;
    out.position[i] = out.centerOfRotation[i]! + _v[6 + i]!;
  }
  out.fieldOfView = a.fieldOfView + (b.fieldOfView - a.fieldOfView) * t;
  out.near = t < 1 ? Math.min(a.near, b.near) : b.near;
  out.worldUp.set(b.worldUp);
  return out;
}
