/**
 * The pointing device sensors (ISO/IEC 19775-1 v3.3, 20.2 and 20.4):
 * TouchSensor, PlaneSensor, CylinderSensor and SphereSensor, driven by
 * the pointer over the picture.
 *
 * A shape is sensed by the sensors of the innermost group on its path that
 * has any (SceneState: ShapeInstance.sensors). The page tells where the
 * pointer's ray meets the scene (`Hit`, in world coordinates), and when a
 * button goes down and up.
 *
 * - Moving over a sensed shape sends isOver TRUE to its sensors, leaving it
 *   FALSE; a TouchSensor sends the hit point, normal and texture
 *   coordinates in its own coordinate system.
 * - Pressing over it makes its enabled sensors active (isActive TRUE) until
 *   the button is released; the drag sensors follow the pointer's ray on
 *   their own virtual geometry through the first hit (a plane, a cylinder
 *   or disk about the local Y axis, a sphere about the local origin), with
 *   their offsets, limits and autoOffset.
 * - Releasing over the shape sends a TouchSensor's touchTime.
 */

import * as mat4 from '../math/mat4.js';
import * as quat from '../math/quat.js';
import type { EventNode } from '../x3d/graph.js';
import type { FieldValue } from '../x3d/fields.js';
import type { ShapeInstance } from '../scene/state.js';

/** Where the pointer's ray meets a shape: world point and unit normal, texture coordinates, and the ray. */
export interface Hit {
  readonly shape: ShapeInstance;
  readonly point: ArrayLike<number>;
  readonly normal: ArrayLike<number>;
  readonly texCoord: readonly [number, number];
}

/** A ray in world coordinates: origin and unit direction. */
export interface Ray {
  readonly origin: ArrayLike<number>;
  readonly direction: ArrayLike<number>;
}

/** What the sensors need of the scene and the event model. */
export interface PointerHost {
  /** World matrix of the coordinate system a sensor reports in. */
  frameOf(sensor: EventNode, out: mat4.Mat4): mat4.Mat4;
  /** The sensor sends an event (carried in the current cascade). */
  send(sensor: EventNode, field: string, value: FieldValue): void;
  /** The scene time now (seconds). */
  now(): number;
}

interface Drag {
  readonly sensor: EventNode;
  /** The coordinate system at the press: sensor → world and back. */
  readonly toWorld: mat4.Mat4;
  readonly toLocal: mat4.Mat4;
  /** The first hit in sensor coordinates (turned by axisRotation for the plane and cylinder), the cylinder's mode and radius. */
  readonly start: Float64Array;
  readonly disk: boolean;
  readonly radius: number;
  /** The last value sent (translation or rotation), for autoOffset. */
  last: number[] | null;
}

const f = (n: EventNode): Record<string, unknown> => n as unknown as Record<string, unknown>;
const _m = mat4.create(), _o = new Float64Array(3), _d = new Float64Array(3), _p = new Float64Array(3), _n = new Float64Array(3);
const _q = quat.create(), _q2 = quat.create(), _aa = new Float64Array(4), _inv = mat4.create();

export class PointerSensors {
  private over: readonly EventNode[] = [];
  private drags: Drag[] = [];
  private pressed: readonly EventNode[] = [];
  private pressedShape: ShapeInstance | null = null;

  constructor(private readonly host: PointerHost) {}

  /** Whether a press at this hit goes to sensors (and not to navigation). */
  senses(hit: Hit | null): boolean {
    return !!hit && hit.shape.sensors.some((s) => f(s).enabled !== false);
  }

  /** Whether a sensor is active (the button went down over its shape and is still down). */
  get active(): boolean {
    return this.pressed.length > 0;
  }

  /** The pointer moved: `hit` is what it is over now (null: nothing sensed), `ray` the ray through it. */
  move(hit: Hit | null, ray: Ray): void {
    const now = hit?.shape.sensors ?? [];
    // while a button is held, isOver follows the pressed shape's sensors only (20.2.2)
    for (const s of this.over) if (!now.includes(s)) this.host.send(s, 'isOver', false);
    for (const s of now) if (!this.over.includes(s) && f(s).enabled !== false) this.host.send(s, 'isOver', true);
    this.over = now;
    if (hit) for (const s of now) if (s.nodeType === 'TouchSensor' && f(s).enabled !== false) this.touchPoint(s, hit);
    for (const d of this.drags) this.drag(d, ray);
  }

  /** The button went down over `hit`: its enabled sensors become active. */
  press(hit: Hit, ray: Ray): void {
    this.pressed = hit.shape.sensors.filter((s) => f(s).enabled !== false);
    this.pressedShape = hit.shape;
    this.drags = [];
    for (const s of this.pressed) {
      this.host.send(s, 'isActive', true);
      if (s.nodeType !== 'TouchSensor') this.beginDrag(s, hit, ray);
    }
  }

  /** The button went up; `hit` is what the pointer is over. */
  release(hit: Hit | null): void {
    for (const s of this.pressed) {
      this.host.send(s, 'isActive', false);
      if (s.nodeType === 'TouchSensor' && hit && hit.shape === this.pressedShape) this.host.send(s, 'touchTime', this.host.now());
    }
    for (const d of this.drags) {
      const fields = f(d.sensor);
      if (fields.autoOffset !== false && d.last) {
        fields.offset = d.sensor.nodeType === 'CylinderSensor' ? d.last[3]! : d.last;
        this.host.send(d.sensor, 'offset', fields.offset as FieldValue);
      }
    }
    this.pressed = [];
    this.pressedShape = null;
    this.drags = [];
  }

  private touchPoint(s: EventNode, hit: Hit): void {
    this.host.frameOf(s, _m);
    const inv = mat4.invert(_inv, _m);
    if (!inv) return;
    mat4.transformPointInto(_p, 0, inv, hit.point[0]!, hit.point[1]!, hit.point[2]!);
    // a normal goes by the inverse transpose: the frame's transpose here
    const nx = hit.normal[0]!, ny = hit.normal[1]!, nz = hit.normal[2]!;
    _n[0] = _m[0]! * nx + _m[1]! * ny + _m[2]! * nz;
    _n[1] = _m[4]! * nx + _m[5]! * ny + _m[6]! * nz;
    _n[2] = _m[8]! * nx + _m[9]! * ny + _m[10]! * nz;
    const len = Math.hypot(_n[0]!, _n[1]!, _n[2]!) || 1;
    this.host.send(s, 'hitPoint_changed', [_p[0]!, _p[1]!, _p[2]!]);
    this.host.send(s, 'hitNormal_changed', [_n[0]! / len, _n[1]! / len, _n[2]! / len]);
    this.host.send(s, 'hitTexCoord_changed', [hit.texCoord[0], hit.texCoord[1]]);
  }

  private beginDrag(sensor: EventNode, hit: Hit, ray: Ray): void {
    const fields = f(sensor);
    const toWorld = this.host.frameOf(sensor, mat4.create());
    // the plane and the cylinder lie in the sensor's coordinates turned by axisRotation
    const turn = fields.axisRotation as number[] | undefined;
    if (turn && sensor.nodeType !== 'SphereSensor') mat4.multiply(toWorld, toWorld, mat4.fromRotation(_m, turn[0]!, turn[1]!, turn[2]!, turn[3]!));
    const toLocal = mat4.invert(mat4.create(), toWorld);
    if (!toLocal) return;
    const start = new Float64Array(3);
    mat4.transformPointInto(start, 0, toLocal, hit.point[0]!, hit.point[1]!, hit.point[2]!);
    let disk = false;
    if (sensor.nodeType === 'CylinderSensor') {
      // looking along the axis within diskAngle: the sensor acts as a disk in the plane through the hit
      localRay(toLocal, ray);
      const along = Math.abs(_d[1]!) / (Math.hypot(_d[0]!, _d[1]!, _d[2]!) || 1);
      disk = Math.acos(Math.min(1, along)) < (fields.diskAngle as number);
    }
    const d: Drag = { sensor, toWorld, toLocal, start, disk, radius: sensor.nodeType === 'CylinderSensor' ? Math.hypot(start[0]!, start[2]!) : Math.hypot(start[0]!, start[1]!, start[2]!), last: null };
    this.drags.push(d);
    this.drag(d, ray);
  }

  private drag(d: Drag, ray: Ray): void {
    const s = d.sensor, fields = f(s);
    localRay(d.toLocal, ray);
    if (s.nodeType === 'PlaneSensor') {
      // the plane z = start.z of the turned coordinates
      if (Math.abs(_d[2]!) < 1e-12) return;
      const t = (d.start[2]! - _o[2]!) / _d[2]!;
      if (!(t > 0)) return;
      const x = _o[0]! + _d[0]! * t, y = _o[1]! + _d[1]! * t;
      const offset = fields.offset as number[], min = fields.minPosition as number[], max = fields.maxPosition as number[];
      const tx = clampAxis(offset[0]! + x - d.start[0]!, min[0]!, max[0]!), ty = clampAxis(offset[1]! + y - d.start[1]!, min[1]!, max[1]!);
      const track = worldDirection(d, x, y, d.start[2]!), translation = [tx, ty, offset[2]!];
      this.host.send(s, 'trackPoint_changed', track);
      d.last = translation;
      this.host.send(s, 'translation_changed', this.turnedBack(d, translation));
    } else if (s.nodeType === 'CylinderSensor') {
      let px: number, pz: number;
      if (d.disk) {
        if (Math.abs(_d[1]!) < 1e-12) return;
        const t = (d.start[1]! - _o[1]!) / _d[1]!;
        px = _o[0]! + _d[0]! * t;
        pz = _o[2]! + _d[2]! * t;
      } else {
        // the cylinder of the first hit's radius, the near side of it; past its edge, the nearest point of the ray to the axis
        const a = _d[0]! ** 2 + _d[2]! ** 2, b = 2 * (_o[0]! * _d[0]! + _o[2]! * _d[2]!), c = _o[0]! ** 2 + _o[2]! ** 2 - d.radius ** 2;
        const disc = b * b - 4 * a * c;
        const t = a < 1e-12 ? 0 : disc >= 0 ? (-b - Math.sqrt(disc)) / (2 * a) : -b / (2 * a);
        px = _o[0]! + _d[0]! * t;
        pz = _o[2]! + _d[2]! * t;
      }
      // the turn about +Y that takes the first hit to this one
      const a0 = Math.atan2(d.start[0]!, d.start[2]!), a1 = Math.atan2(px, pz);
      let angle = (fields.offset as number) + wrap(a1 - a0);
      const min = fields.minAngle as number, max = fields.maxAngle as number;
      if (min <= max) angle = Math.min(max, Math.max(min, angle));
      this.host.send(s, 'trackPoint_changed', worldDirection(d, px, d.start[1]!, pz));
      d.last = [0, 1, 0, angle];
      this.host.send(s, 'rotation_changed', this.turnedBack(d, [0, 1, 0, angle]));
    } else {
      // the sphere of the first hit's radius about the origin
      const a = 1, b = 2 * (_o[0]! * _d[0]! + _o[1]! * _d[1]! + _o[2]! * _d[2]!), c = _o[0]! ** 2 + _o[1]! ** 2 + _o[2]! ** 2 - d.radius ** 2;
      const disc = b * b - 4 * a * c;
      const t = disc >= 0 ? (-b - Math.sqrt(disc)) / 2 : -b / 2;
      const px = _o[0]! + _d[0]! * t, py = _o[1]! + _d[1]! * t, pz = _o[2]! + _d[2]! * t;
      fromTo(_q, d.start, px, py, pz);
      const offset = fields.offset as number[];
      quat.fromAxisAngle(_q2, offset[0]!, offset[1]!, offset[2]!, offset[3]!);
      quat.toAxisAngle(_aa, quat.multiply(_q, _q, _q2));
      this.host.send(s, 'trackPoint_changed', worldDirection(d, px, py, pz));
      d.last = [_aa[0]!, _aa[1]!, _aa[2]!, _aa[3]!];
      this.host.send(s, 'rotation_changed', d.last.slice());
    }
  }

  /** A translation or rotation found in the turned coordinates, as the sensor's own coordinates have it (axisRotation undone). */
  private turnedBack(d: Drag, v: number[]): number[] {
    const turn = f(d.sensor).axisRotation as number[] | undefined;
    if (!turn || turn[3] === 0) return v.slice();
    mat4.fromRotation(_m, turn[0]!, turn[1]!, turn[2]!, turn[3]!);
    mat4.transformDirectionInto(_p, 0, _m, v[0]!, v[1]!, v[2]!);
    return v.length === 4 ? [_p[0]!, _p[1]!, _p[2]!, v[3]!] : [_p[0]!, _p[1]!, _p[2]!];
  }
}

/** The ray into the coordinates `toLocal` maps to (into _o, _d). */
function localRay(toLocal: mat4.Mat4, ray: Ray): void {
  mat4.transformPointInto(_o, 0, toLocal, ray.origin[0]!, ray.origin[1]!, ray.origin[2]!);
  mat4.transformDirectionInto(_d, 0, toLocal, ray.direction[0]!, ray.direction[1]!, ray.direction[2]!);
}

/** A point of the turned coordinates in the sensor's own (axisRotation applied): the track point as sent. */
function worldDirection(d: Drag, x: number, y: number, z: number): number[] {
  const turn = f(d.sensor).axisRotation as number[] | undefined;
  if (!turn || turn[3] === 0 || d.sensor.nodeType === 'SphereSensor') return [x, y, z];
  mat4.fromRotation(_m, turn[0]!, turn[1]!, turn[2]!, turn[3]!);
  mat4.transformPointInto(_p, 0, _m, x, y, z);
  return [_p[0]!, _p[1]!, _p[2]!];
}

/** A PlaneSensor's limit on one axis: none where max < min, fixed where they are equal. */
function clampAxis(v: number, min: number, max: number): number {
  return max < min ? v : Math.min(max, Math.max(min, v));
}

const wrap = (a: number): number => a - 2 * Math.PI * Math.round(a / (2 * Math.PI));

/** The shortest rotation taking direction a to direction (x, y, z). */
function fromTo(out: quat.Quat, a: ArrayLike<number>, x: number, y: number, z: number): void {
  const la = Math.hypot(a[0]!, a[1]!, a[2]!) || 1, lb = Math.hypot(x, y, z) || 1;
  const ax = a[0]! / la, ay = a[1]! / la, az = a[2]! / la, bx = x / lb, by = y / lb, bz = z / lb;
  const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  const dot = Math.max(-1, Math.min(1, ax * bx + ay * by + az * bz));
  quat.fromAxisAngle(out, cx, cy, cz, Math.hypot(cx, cy, cz) < 1e-12 ? 0 : Math.acos(dot));
}

