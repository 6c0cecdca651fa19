/**
 * The environmental sensors (ISO/IEC 19775-1 v3.3, 22.4): ProximitySensor
 * and VisibilitySensor, looked at after each frame from the camera it was
 * drawn from.
 *
 * - ProximitySensor: while the viewer is inside its box (center and size in
 *   its own coordinates; a size of 0 on some axis is an empty box), it is
 *   active, and each frame the viewer moves it sends the viewer's position,
 *   orientation and centre of rotation in its coordinates; entering and
 *   leaving send enterTime and exitTime.
 * - VisibilitySensor: active while some of its box is in the view frustum
 *   (its bounding sphere against the frustum's sides and the near plane, as
 *   the renderer culls), with enterTime and exitTime as that changes.
 */

import * as mat4 from '../math/mat4.js';
import * as quat from '../math/quat.js';
import type { Camera } from '../scene/camera.js';
import type { EventNode } from '../x3d/graph.js';
import type { FieldValue } from '../x3d/fields.js';

interface Watched {
  readonly node: EventNode;
  inside: boolean;
  /** The viewer's last position and orientation sent (ProximitySensor), to send only changes. */
  readonly last: Float64Array;
}

const _w = mat4.create(), _inv = mat4.create(), _view = mat4.create(), _p = new Float64Array(3), _q = quat.create(), _r = quat.create(), _aa = new Float64Array(4);

export class EnvironmentSensors {
  private readonly watched: Watched[];

  constructor(sensors: readonly EventNode[], private readonly frameOf: (sensor: EventNode, out: mat4.Mat4) => mat4.Mat4,
    private readonly send: (sensor: EventNode, field: string, value: FieldValue) => void) {
    this.watched = sensors.map((node) => ({ node, inside: false, last: new Float64Array(7).fill(NaN) }));
  }

  /** The frame drawn from `camera` at this size, at scene time `now`. */
  observe(camera: Camera, width: number, height: number, now: number): void {
    for (const w of this.watched) {
      const f = w.node as unknown as { enabled: boolean; center: number[]; size: number[] };
      const inside = f.enabled && (w.node.nodeType === 'ProximitySensor' ? this.near(w, camera) : this.seen(w, camera, width, height));
      if (inside !== w.inside) {
        w.inside = inside;
        this.send(w.node, 'isActive', inside);
        this.send(w.node, inside ? 'enterTime' : 'exitTime', now);
        if (!inside) w.last.fill(NaN);
      }
      if (inside && w.node.nodeType === 'ProximitySensor') this.report(w, camera);
    }
  }

  /** The viewer inside a ProximitySensor's box (its position in the sensor's coordinates left in _p). */
  private near(w: Watched, camera: Camera): boolean {
    const f = w.node as unknown as { center: number[]; size: number[] };
    if (!mat4.invert(_inv, this.frameOf(w.node, _w))) return false;
    mat4.transformPointInto(_p, 0, _inv, camera.position[0]!, camera.position[1]!, camera.position[2]!);
    for (let k = 0; k < 3; k++) if (!(f.size[k]! > 0) || Math.abs(_p[k]! - f.center[k]!) > f.size[k]! / 2) return false;
    return true;
  }

  /** Position, orientation (and centre of rotation) of the viewer in the sensor's coordinates, where they changed. */
  private report(w: Watched, camera: Camera): void {
    // _inv and _p hold the sensor's inverse frame and the viewer's position from near()
    const last = w.last;
    // the frame's rotation alone: its columns made unit length
    const m = _w;
    const sx = Math.hypot(m[0]!, m[1]!, m[2]!) || 1, sy = Math.hypot(m[4]!, m[5]!, m[6]!) || 1, sz = Math.hypot(m[8]!, m[9]!, m[10]!) || 1;
    rotationOf(_r, m[0]! / sx, m[1]! / sx, m[2]! / sx, m[4]! / sy, m[5]! / sy, m[6]! / sy, m[8]! / sz, m[9]! / sz, m[10]! / sz);
    quat.multiply(_q, quat.conjugate(_r, _r), camera.orientation);
    quat.toAxisAngle(_aa, _q);
    if (last[0] !== _p[0] || last[1] !== _p[1] || last[2] !== _p[2]) {
      this.send(w.node, 'position_changed', [_p[0]!, _p[1]!, _p[2]!]);
      last.set(_p, 0);
    }
    if (last[3] !== _aa[0] || last[4] !== _aa[1] || last[5] !== _aa[2] || last[6] !== _aa[3]) {
      this.send(w.node, 'orientation_changed', [_aa[0]!, _aa[1]!, _aa[2]!, _aa[3]!]);
      last.set(_aa, 3);
      mat4.transformPointInto(_p, 0, _inv, camera.centerOfRotation[0]!, camera.centerOfRotation[1]!, camera.centerOfRotation[2]!);
      this.send(w.node, 'centerOfRotation_changed', [_p[0]!, _p[1]!, _p[2]!]);
    }
  }

  /** Some of a VisibilitySensor's box in the view: its bounding sphere inside the frustum's near plane and four sides. */
  private seen(w: Watched, camera: Camera, width: number, height: number): boolean {
    const f = w.node as unknown as { center: number[]; size: number[] };
    if (!(f.size[0]! > 0 && f.size[1]! > 0 && f.size[2]! > 0)) return false;
    const frame = this.frameOf(w.node, _w);
    mat4.transformPointInto(_p, 0, frame, f.center[0]!, f.center[1]!, f.center[2]!);
    const r = (Math.hypot(f.size[0]!, f.size[1]!, f.size[2]!) / 2) * mat4.maxScale(frame);
    camera.viewMatrix(_view);
    mat4.transformPointInto(_p, 0, _view, _p[0]!, _p[1]!, _p[2]!);
    const x = _p[0]!, y = _p[1]!, depth = -_p[2]!;
    if (depth + r < camera.near) return false;
    const focal = Math.min(width, height) / 2 / Math.tan(camera.fieldOfView / 2), tx = width / 2 / focal, ty = height / 2 / focal;
    // a side plane through the eye: inside where |x| ≤ depth·tan, the sphere's distance to it measured along its unit normal
    const side = (u: number, t: number): boolean => (Math.abs(u) - depth * t) / Math.hypot(1, t) <= r;
    return side(x, tx) && side(y, ty);
  }
}

/** The unit quaternion of the rotation matrix whose columns are (a, b, c). */
function rotationOf(out: quat.Quat, ax: number, ay: number, az: number, bx: number, by: number, bz: number, cx: number, cy: number, cz: number): void {
  const trace = ax + by + cz;
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    out[3] = 0.25 / s; out[0] = (bz - cy) * s; out[1] = (cx - az) * s; out[2] = (ay - bx) * s;
  } else if (ax > by && ax > cz) {
    const s = 2 * Math.sqrt(1 + ax - by - cz);
    out[3] = (bz - cy) / s; out[0] = 0.25 * s; out[1] = (bx + ay) / s; out[2] = (cx + az) / s;
  } else if (by > cz) {
    const s = 2 * Math.sqrt(1 + by - ax - cz);
    out[3] = (cx - az) / s; out[0] = (bx + ay) / s; out[1] = 0.25 * s; out[2] = (cy + bz) / s;
  } else {
    const s = 2 * Math.sqrt(1 + cz - ax - by);
    out[3] = (ay - bx) / s; out[0] = (cx + az) / s; out[1] = (cy + bz) / s; out[2] = 0.25 * s;
  }
  quat.normalize(out, out);
}
