/**
 * Camera moves for examining a scene: orbit about a centre, zoom towards
 * it, and the original translator's fixed views (front, back, left, right,
 * top, bottom). Each works on the camera in place and keeps it a rigid pose:
 * orbiting keeps the distance to the centre, views keep it too.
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

/** Moves the camera towards (factor < 1) or away from (factor > 1) the centre. */
export function zoom(camera: Camera, center: Float64Array, factor: number): void {
  if (!(factor > 0) || !Number.isFinite(factor)) return;
  const p = camera.position;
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
