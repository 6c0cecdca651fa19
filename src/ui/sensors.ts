/**
 * The pointer over a live picture, for the scene's pointing device sensors
 * (animate/pointer.ts): what the pointer's ray meets, found from the last
 * frame's polygon under it and the plane of its face, and the pointer's
 * events given to the sensors before navigation sees them. Over a sensed
 * shape the cursor is a hand and a press goes to the sensors (as X3D
 * browsers do); anywhere else navigation has the pointer as before.
 */

import * as mat4 from '../math/mat4.js';
import type { Frame } from '../pipeline/frame.js';
import type { Camera } from '../scene/camera.js';
import type { SceneState } from '../scene/state.js';
import type { Mesh } from '../geometry/mesh.js';
import type { Hit, PointerSensors, Ray } from '../animate/pointer.js';
import type { KeySensors } from '../animate/keys.js';
import { pickPolygon } from './pick.js';

/** What the wiring reads of the Viewer. */
export interface SensorHost {
  /** The scene's pointing sensors, or null when it has none. */
  sensors(): PointerSensors | null;
  /** Events the sensors sent are carried now (and a picture asked for when they change the scene). */
  flush(): void;
  /** What the pointer at this page position meets, and its ray. */
  hitAt(clientX: number, clientY: number): { hit: Hit | null; ray: Ray };
}

const _view = mat4.create(), _inv = mat4.create(), _obj = new Float64Array(6);

/**
 * The ray through picture point (x, y) of a camera drawing a width × height
 * picture (as pipeline/view.ts projects), and the shape face it meets
 * first there in the last frame.
 */
export function hitOf(frame: Frame | null, state: SceneState, camera: Camera, meshOf: (id: number) => Mesh | null, width: number, height: number, x: number, y: number): { hit: Hit | null; ray: Ray } {
  const focal = Math.min(width, height) / 2 / Math.tan(camera.fieldOfView / 2);
  camera.viewMatrix(_view);
  mat4.invert(_inv, _view);
  const direction = new Float64Array(3), origin = Float64Array.from(camera.position);
  mat4.transformDirectionInto(direction, 0, _inv, (x - width / 2) / focal, -(y - height / 2) / focal, -1);
  const len = Math.hypot(direction[0]!, direction[1]!, direction[2]!);
  for (let k = 0; k < 3; k++) direction[k]! /= len;
  const ray = { origin, direction };
  const p = frame ? pickPolygon(frame, x, y) : -1;
  const id = p >= 0 ? frame!.shape[p]! : -1;
  const s = id >= 0 ? state.shapes[id] : undefined, mesh = id >= 0 ? meshOf(id) : null;
  if (!s || !mesh || s.sensors.length === 0) return { hit: null, ray };
  // the face's plane, in the shape's object coordinates, met by the ray taken there
  const face = frame!.face[p]!, plane = mesh.facePlanes;
  mat4.transformPointInto(_obj, 0, s.inverse, origin[0]!, origin[1]!, origin[2]!);
  mat4.transformDirectionInto(_obj, 3, s.inverse, direction[0]!, direction[1]!, direction[2]!);
  const nx = plane[face * 4]!, ny = plane[face * 4 + 1]!, nz = plane[face * 4 + 2]!, d = plane[face * 4 + 3]!;
  const along = nx * _obj[3]! + ny * _obj[4]! + nz * _obj[5]!;
  const t = Math.abs(along) > 1e-12 ? (d - (nx * _obj[0]! + ny * _obj[1]! + nz * _obj[2]!)) / along : 0;
  const ox = _obj[0]! + _obj[3]! * t, oy = _obj[1]! + _obj[4]! * t, oz = _obj[2]! + _obj[5]! * t;
  const point = new Float64Array(3), normal = new Float64Array(3);
  mat4.transformPointInto(point, 0, s.object, ox, oy, oz);
  mat4.transformDirectionInto(normal, 0, s.normal, nx, ny, nz);
  const nl = Math.hypot(normal[0]!, normal[1]!, normal[2]!) || 1;
  for (let k = 0; k < 3; k++) normal[k]! /= nl;
  return { hit: { shape: s, point, normal, texCoord: texCoordAt(mesh, face, ox, oy, oz) }, ray };
}

/** The texture coordinates of a face's point: solved from its texture frame O + s·S + t·T, or (0, 0) without one. */
function texCoordAt(mesh: Mesh, face: number, x: number, y: number, z: number): [number, number] {
  const f = mesh.texFrames;
  if (!f || Number.isNaN(f[face * 9]!)) return [0, 0];
  const o = face * 9, px = x - f[o]!, py = y - f[o + 1]!, pz = z - f[o + 2]!;
  const sx = f[o + 3]!, sy = f[o + 4]!, sz = f[o + 5]!, tx = f[o + 6]!, ty = f[o + 7]!, tz = f[o + 8]!;
  // least squares in the face's plane: [S·S S·T; S·T T·T] (s t) = (S·p, T·p)
  const ss = sx * sx + sy * sy + sz * sz, st = sx * tx + sy * ty + sz * tz, tt = tx * tx + ty * ty + tz * tz;
  const sp = sx * px + sy * py + sz * pz, tp = tx * px + ty * py + tz * pz, det = ss * tt - st * st;
  return det !== 0 ? [(sp * tt - tp * st) / det, (tp * ss - sp * st) / det] : [0, 0];
}

/**
 * Listens to the pointer on the picture ahead of navigation (capture
 * listeners on the <svg>, which navigation's own come after); returns what
 * detaches them.
 */
export function attachSensors(svg: SVGSVGElement, host: SensorHost): () => void {
  let cursorSet = false;
  const over = (e: PointerEvent): void => {
    const sensors = host.sensors();
    if (!sensors) return;
    const { hit, ray } = host.hitAt(e.clientX, e.clientY);
    // while a sensor is active it keeps the pointer (navigation does not start under it)
    if (sensors.active) e.stopImmediatePropagation();
    sensors.move(hit, ray);
    host.flush();
    const sensed = sensors.active || sensors.senses(hit);
    if (sensed !== cursorSet) {
      svg.style.cursor = sensed ? 'pointer' : '';
      cursorSet = sensed;
    }
  };
  const down = (e: PointerEvent): void => {
    const sensors = host.sensors();
    if (!sensors || e.button !== 0) return;
    const { hit, ray } = host.hitAt(e.clientX, e.clientY);
    if (!hit || !sensors.senses(hit)) return;
    e.stopImmediatePropagation();
    e.preventDefault();
    try { svg.setPointerCapture(e.pointerId); } catch { /* a pointer the page no longer has */ }
    sensors.press(hit, ray);
    host.flush();
  };
  const up = (e: PointerEvent): void => {
    const sensors = host.sensors();
    if (!sensors?.active) return;
    e.stopImmediatePropagation();
    sensors.release(e.type === 'pointercancel' ? null : host.hitAt(e.clientX, e.clientY).hit);
    host.flush();
  };
  const listeners: [string, (e: PointerEvent) => void][] = [['pointermove', over], ['pointerdown', down], ['pointerup', up], ['pointercancel', up]];
  for (const [type, fn] of listeners) svg.addEventListener(type, fn as EventListener, { capture: true });
  return () => {
    for (const [type, fn] of listeners) svg.removeEventListener(type, fn as EventListener, { capture: true });
    if (cursorSet) svg.style.cursor = '';
  };
}

/** Keys pressed while the picture has the focus go to the scene's key sensors too (navigation still has them). Returns what detaches it. */
export function attachKeys(svg: SVGSVGElement, host: { keys(): KeySensors | null; flush(): void }): () => void {
  const on = (e: KeyboardEvent): void => {
    const keys = host.keys();
    if (!keys || e.repeat) return;
    keys.key(e.key, e.type === 'keydown');
    host.flush();
  };
  svg.addEventListener('keydown', on);
  svg.addEventListener('keyup', on);
  return () => {
    svg.removeEventListener('keydown', on);
    svg.removeEventListener('keyup', on);
  };
}
