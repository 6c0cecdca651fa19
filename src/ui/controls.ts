/**
 * Input → camera moves. Pointer events (mouse, touch and pen alike), the
 * wheel and the keyboard on one element are turned into calls on the
 * current navigation mode's handler, which moves the camera through the
 * maths in navigate.ts and tells its host what changed.
 *
 *   one pointer      drag: the mode's own move (EXAMINE orbits); a second
 *                    button, Shift or Ctrl pans
 *   two pointers     pinch zooms, moving both pans
 *   wheel            zoom (EXAMINE) or move ahead (WALK, FLY)
 *   keys (focused)   arrows, + and −, Home resets, PageUp/PageDown step
 *                    through the Viewpoints, A shows all
 *
 * EXAMINE lives here; WALK, FLY and LOOKAT are in travel.ts, loaded when
 * first used. NONE turns user navigation off (Viewpoint changes still work).
 * `activity` hears when a press or held key starts and ends, so the viewer
 * can draw full quality as soon as the user lets go.
 */

import { now } from '../base/clock.js';
import type { Camera } from '../scene/camera.js';
import { orbit, pan, zoom } from './navigate.js';

import type { NavigationMode } from '../options.js';

export type { NavigationMode };

/** What a mode handler may ask of the viewer it drives. */
export interface NavigationHost {
  readonly camera: Camera;
  readonly width: number;
  readonly height: number;
  /** NavigationInfo speed, metres per second (WALK and FLY). */
  readonly speed: number;
  /** The user moved the camera: draw it (at draft quality while moving). */
  moved(): void;
  /** The bounding sphere (x y z r) of the shape under pixel (x, y), or null. */
  pick(x: number, y: number): Float64Array | null;
  /** Animates the camera to `to` (a transition, as for a Viewpoint). */
  travelTo(to: Camera): void;
}

/** A navigation mode: what drags, the wheel and keys do. Positions are in pixels of the picture. */
export interface ModeHandler {
  /** A drag starts; `secondary`: right or middle button, or Shift/Ctrl held. */
  press(x: number, y: number, secondary: boolean): void;
  drag(x: number, y: number, dx: number, dy: number): void;
  release(): void;
  /** A press and release without a drag. */
  click(x: number, y: number): void;
  /** Two pointers: the distance between them grew by `scale`, their midpoint moved by (dx, dy). */
  pinch(scale: number, dx: number, dy: number): void;
  /** Wheel steps (positive: towards the user, i.e. zoom out); returns whether the mode used them. */
  wheel(steps: number): boolean;
  /** A key went down or up; returns whether the mode used it. */
  key(key: string, down: boolean, shift: boolean): boolean;
  /** Continuous motion (held drags and keys): advance by `dt` seconds; returns whether still moving. */
  tick(dt: number): boolean;
}

/** World units per pixel at the centre of rotation's distance. */
export function unitsPerPixel(host: NavigationHost): number {
  const c = host.camera, p = c.position, o = c.centerOfRotation;
  const d = Math.hypot(p[0]! - o[0]!, p[1]! - o[1]!, p[2]! - o[2]!) || 1;
  return (2 * d * Math.tan(c.fieldOfView / 2)) / Math.min(host.width, host.height);
}

/** Radians per key press for turning, and the zoom factor per + or −. */
const KEY_ANGLE = Math.PI / 36;
const KEY_ZOOM = 0.9;

/** EXAMINE: orbit about the centre of rotation, pan, zoom. */
export function examine(host: NavigationHost): ModeHandler {
  let panning = false;
  return {
    press(_x, _y, secondary) { panning = secondary; },
    drag(_x, _y, dx, dy) {
      if (panning) {
        const k = unitsPerPixel(host);
        pan(host.camera, -dx * k, dy * k);
      } else {
        // a drag across the smaller side of the picture turns the scene half round
        const k = Math.PI / Math.min(host.width, host.height);
        orbit(host.camera, host.camera.centerOfRotation, dx * k, dy * k);
      }
      host.moved();
    },
    release() { panning = false; },
    click() {},
    pinch(scale, dx, dy) {
      const k = unitsPerPixel(host);
      pan(host.camera, -dx * k, dy * k);
      if (scale > 0 && Number.isFinite(scale)) zoom(host.camera, host.camera.centerOfRotation, 1 / scale);
      host.moved();
    },
    wheel(steps) {
      zoom(host.camera, host.camera.centerOfRotation, Math.exp(Math.max(-1, Math.min(1, steps * 0.2))));
      host.moved();
      return true;
    },
    key(key, down, shift) {
      if (!down) return false;
      const c = host.camera, k = unitsPerPixel(host) * 20;
      switch (key) {
        case 'ArrowLeft': shift ? pan(c, -k, 0) : orbit(c, c.centerOfRotation, -KEY_ANGLE, 0); break;
        case 'ArrowRight': shift ? pan(c, k, 0) : orbit(c, c.centerOfRotation, KEY_ANGLE, 0); break;
        case 'ArrowUp': shift ? pan(c, 0, k) : orbit(c, c.centerOfRotation, 0, -KEY_ANGLE); break;
        case 'ArrowDown': shift ? pan(c, 0, -k) : orbit(c, c.centerOfRotation, 0, KEY_ANGLE); break;
        case '+': case '=': zoom(c, c.centerOfRotation, KEY_ZOOM); break;
        case '-': case '_': zoom(c, c.centerOfRotation, 1 / KEY_ZOOM); break;
        default: return false;
      }
      host.moved();
      return true;
    },
    tick() { return false; },
  };
}

/** NONE: the user cannot move the camera. */
export const none: ModeHandler = {
  press() {}, drag() {}, release() {}, click() {}, pinch() {},
  wheel() { return false; },
  key() { return false; },
  tick() { return false; },
};

/** What the element-level keys do, whatever the mode. */
export interface GlobalKeys {
  reset(): void;
  stepViewpoint(by: number): void;
  fitAll(): void;
  /** A click at pixel (x, y) of the picture that something there takes (an Anchor's link) before the mode does; true when taken. */
  activate?(x: number, y: number): boolean;
}

/** A press that moves less than this many pixels is a click. */
const CLICK_SLOP = 4;

/**
 * Listens on `el` and feeds the current handler. `handler()` is read per
 * event, so switching modes needs no re-attaching. Returns a detach function.
 */
export function attachControls(
  el: HTMLElement | SVGElement,
  handler: () => ModeHandler,
  keys: GlobalKeys,
  activity: (active: boolean) => void,
  toPicture: (clientX: number, clientY: number, out: Float64Array) => void,
  report: (error: unknown) => void,
): () => void {
  const pointers = new Map<number, { x: number; y: number }>();
  const at = new Float64Array(2);
  /** The two pointers of a pinch: their distance and midpoint (reused). */
  const pair = new Float64Array(3);
  let downX = 0, downY = 0, moved = false, pinchDistance = 0, midX = 0, midY = 0;
  let running = 0, lastTick = 0;
  const held = new Set<string>();

  const loop = (t: number): void => {
    const dt = Math.min(0.1, Math.max(0, (t - lastTick) / 1000));
    lastTick = t;
    running = 0;
    try {
      if (handler().tick(dt)) running = requestAnimationFrame(loop);
    } catch (e) {
      report(e);
    }
  };
  const startLoop = (): void => {
    if (running || typeof requestAnimationFrame !== 'function') return;
    lastTick = now();
    running = requestAnimationFrame(loop);
  };
  const picture = (e: PointerEvent | MouseEvent): Float64Array => {
    toPicture(e.clientX, e.clientY, at);
    return at;
  };
  const twoPointers = (): Float64Array => {
    let ax = 0, ay = 0, bx = 0, by = 0, i = 0;
    for (const p of pointers.values()) {
      if (i++ === 0) { ax = p.x; ay = p.y; } else { bx = p.x; by = p.y; }
    }
    pair[0] = Math.hypot(ax - bx, ay - by);
    pair[1] = (ax + bx) / 2;
    pair[2] = (ay + by) / 2;
    return pair;
  };

  const down = (e: PointerEvent): void => {
    if (pointers.size >= 2) return;
    const p = picture(e);
    pointers.set(e.pointerId, { x: p[0]!, y: p[1]! });
    (el as Element).setPointerCapture?.(e.pointerId);
    (el as HTMLElement).focus?.({ preventScroll: true });
    activity(true);
    if (pointers.size === 2) {
      handler().release();
      const t = twoPointers();
      pinchDistance = t[0]!;
      midX = t[1]!;
      midY = t[2]!;
      moved = true; // a pinch is never a click
    } else {
      downX = p[0]!;
      downY = p[1]!;
      moved = false;
      handler().press(p[0]!, p[1]!, e.button === 1 || e.button === 2 || e.shiftKey || e.ctrlKey);
      startLoop();
    }
    e.preventDefault();
  };
  const move = (e: PointerEvent): void => {
    const last = pointers.get(e.pointerId);
    if (!last) return;
    const p = picture(e);
    const dx = p[0]! - last.x, dy = p[1]! - last.y;
    last.x = p[0]!;
    last.y = p[1]!;
    if (pointers.size === 2) {
      const t = twoPointers(), d = t[0]!, mx = t[1]!, my = t[2]!;
      handler().pinch(pinchDistance > 0 ? d / pinchDistance : 1, mx - midX, my - midY);
      pinchDistance = d;
      midX = mx;
      midY = my;
      return;
    }
    if (!moved && Math.hypot(p[0]! - downX, p[1]! - downY) < CLICK_SLOP) return;
    moved = true;
    handler().drag(p[0]!, p[1]!, dx, dy);
  };
  const up = (e: PointerEvent): void => {
    const last = pointers.get(e.pointerId);
    if (!last) return;
    pointers.delete(e.pointerId);
    if (pointers.size === 1) {
      // back to one pointer: it carries on as a fresh drag
      for (const rest of pointers.values()) handler().press(rest.x, rest.y, false);
      startLoop();
      return;
    }
    handler().release();
    if (!moved && e.type === 'pointerup' && !keys.activate?.(last.x, last.y)) handler().click(last.x, last.y);
    activity(false);
  };
  const wheel = (e: WheelEvent): void => {
    // one notch is about 100 px (deltaMode 0) or 3 lines (deltaMode 1); sideways swipes are the page's
    const steps = e.deltaMode === 1 ? e.deltaY / 3 : e.deltaMode === 2 ? e.deltaY : e.deltaY / 100;
    if (steps !== 0 && handler().wheel(steps)) e.preventDefault();
  };
  const keydown = (e: KeyboardEvent): void => {
    // shortcuts with Ctrl, Alt or Meta (select all, copy …) stay the browser's
    if (e.altKey || e.metaKey || e.ctrlKey) return;
    let used = true;
    switch (e.key) {
      case 'Home': keys.reset(); break;
      case 'PageDown': keys.stepViewpoint(1); break;
      case 'PageUp': keys.stepViewpoint(-1); break;
      case 'a': case 'A': keys.fitAll(); break;
      default:
        // repeats step EXAMINE again; WALK and FLY keep their speed while a key is held
        used = handler().key(e.key, true, e.shiftKey);
        if (used && !held.has(e.key)) {
          held.add(e.key);
          activity(true);
        }
        if (used) startLoop();
    }
    if (used) e.preventDefault();
  };
  const keyup = (e: KeyboardEvent): void => {
    if (!held.delete(e.key)) return;
    handler().key(e.key, false, e.shiftKey);
    activity(false);
  };
  const blur = (): void => {
    for (const k of held) handler().key(k, false, false);
    if (held.size) activity(false);
    held.clear();
  };
  const menu = (e: Event): void => e.preventDefault();

  const on = [
    ['pointerdown', down], ['pointermove', move], ['pointerup', up], ['pointercancel', up], ['lostpointercapture', up],
    ['wheel', wheel], ['keydown', keydown], ['keyup', keyup], ['blur', blur], ['contextmenu', menu],
  ] as const;
  // an error in navigation is reported, never thrown into the page's event loop
  const guarded = on.map(([type, fn]) => [type, (e: Event): void => {
    try {
      (fn as (e: Event) => void)(e);
    } catch (err) {
      report(err);
    }
  }] as const);
  for (const [type, fn] of guarded) el.addEventListener(type, fn, type === 'wheel' ? { passive: false } : undefined);
  return () => {
    for (const [type, fn] of guarded) el.removeEventListener(type, fn);
    if (running) cancelAnimationFrame(running);
  };
}
