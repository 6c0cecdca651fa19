/**
 * A scene's animation played in a page: the event model (src/animate/)
 * ticked once an animation frame while it plays, and a picture asked for
 * when a tick changed the scene.
 *
 * - The scene's clock is the page's (seconds since 1970, as X3D's time
 *   fields are) and stands still while paused: `time` is how long the
 *   scene has played since it loaded.
 * - It does not tick while the picture is off screen or the tab hidden,
 *   and starts paused when the reader prefers reduced motion, unless the
 *   page asks for play() itself.
 * - A tick whose events changed nothing draws nothing.
 */

import { Animation, FIXED_STEP } from '../animate/animation.js';
import { PointerSensors } from '../animate/pointer.js';
import { KeySensors } from '../animate/keys.js';
import { EnvironmentSensors } from '../animate/environment.js';
import type { SceneState } from '../scene/state.js';
import type { Camera } from '../scene/camera.js';
import { cancelFrame, now, requestFrame } from '../base/clock.js';
import type { FieldValue } from '../x3d/fields.js';
import type { X3DNode, X3DScene } from '../x3d/graph.js';

export interface PlaybackHost {
  /** The scene changed: draw it again. */
  changed(): void;
  /** Whether the picture can be seen (on screen, tab shown). */
  visible(): boolean;
  /** A warning of the animation (an event the scene could not take). */
  warn(message: string): void;
  /** An event bound (on) or unbound a Viewpoint. */
  bind(node: X3DNode, on: boolean): void;
  /** An event changed a field of a Viewpoint. */
  viewpointChanged(node: X3DNode): void;
}

export class Playback {
  readonly animation: Animation;
  /** The scene's pointing sensors and key sensors (null when it has none), whose events flush() carries. */
  readonly pointer: PointerSensors | null;
  readonly keys: KeySensors | null;
  private readonly environment: EnvironmentSensors | null;
  private readonly pending: [X3DNode, string, FieldValue][] = [];
  private playing = false;
  private frame = 0;
  /** Scene time at load, and how long it has played. */
  private readonly epoch: number;
  private played = 0;
  /** The page clock (ms) at the last tick while playing. */
  private last = 0;
  private warned = 0;

  constructor(scene: X3DScene, state: SceneState, private readonly host: PlaybackHost, private readonly clock: () => number,
    private readonly schedule: (f: () => void) => number, private readonly cancel: (id: number) => void) {
    this.animation = new Animation(scene, {
      changeField: (node, field, value) => {
        state.changeField(node, field, value);
        if (node.nodeType === 'Viewpoint') host.viewpointChanged(node);
      },
      // a Viewpoint is bound by the page (its camera moves there); a Background or Fog by the scene
      bind: (node, on) => {
        if (node.nodeType !== 'Viewpoint') {
          const change = state.bind(node, on);
          if (change && change.was !== change.now) host.changed();
          return change;
        }
        host.bind(node, on);
        return null;
      },
    });
    const pointing = [...state.sensors.keys()].some((s) => s.nodeType !== 'KeySensor' && s.nodeType !== 'StringSensor'
      && s.nodeType !== 'ProximitySensor' && s.nodeType !== 'VisibilitySensor');
    this.pointer = pointing ? new PointerSensors({
      frameOf: (sensor, out) => state.worldOf(out, state.sensors.get(sensor)?.parent ?? -1),
      send: (sensor, field, value) => { this.pending.push([sensor, field, value]); },
      now: () => this.epoch + this.played,
    }) : null;
    const around = [...state.sensors.keys()].filter((s) => s.nodeType === 'ProximitySensor' || s.nodeType === 'VisibilitySensor');
    this.environment = around.length > 0 ? new EnvironmentSensors(around, (sensor, out) => state.worldOf(out, state.sensors.get(sensor)?.parent ?? -1),
      (sensor, field, value) => { this.pending.push([sensor, field, value]); }) : null;
    const keyed = [...state.sensors.keys()].filter((s) => s.nodeType === 'KeySensor' || s.nodeType === 'StringSensor');
    this.keys = keyed.length > 0 ? new KeySensors(keyed, (sensor, field, value) => { this.pending.push([sensor, field, value]); }) : null;
    this.epoch = Date.now() / 1000;
    // what events move is placed each frame, not built into the static order
    if (this.animated) state.startAnimation();
    this.tick();
  }

  /** Says the scene's Viewpoint `from` is unbound and `to` bound (isBound, bindTime), however that came about. */
  rebound(from: X3DNode | null, to: X3DNode | null): void {
    if (from === to) return;
    if (from) this.pending.push([from, 'isBound', false]);
    if (to) this.pending.push([to, 'isBound', true], [to, 'bindTime', this.epoch + this.played]);
    this.flush();
  }

  /** A frame drawn from `camera` at this size is on screen: the ProximitySensors and VisibilitySensors look at it. */
  observe(camera: Camera, width: number, height: number): void {
    if (!this.environment) return;
    this.environment.observe(camera, width, height, this.epoch + this.played);
    this.flush();
  }

  /** Carries the events the page's sensors sent since the last call, at one timestamp. */
  flush(): void {
    if (this.pending.length === 0) return;
    const events = this.pending.splice(0);
    if (this.animation.inject(events) > 0) this.host.changed();
    this.report();
  }

  /** Seconds the scene has played since it loaded. */
  get time(): number {
    return this.played;
  }

  get paused(): boolean {
    return !this.playing;
  }

  /** Whether there is anything to play (TimeSensors and routes) or to touch (pointing sensors). */
  get animated(): boolean {
    return this.animation.animated || (this.pointer !== null && this.animation.routes.length > 0);
  }

  play(): void {
    if (this.playing || !this.animation.animated) return;
    this.playing = true;
    this.last = this.clock();
    this.ask();
  }

  pause(): void {
    if (!this.playing) return;
    this.advance();
    this.playing = false;
    if (this.frame) this.cancel(this.frame);
    this.frame = 0;
  }

  /** Goes on by `seconds` of scene time in fixed steps (whether playing or not). */
  step(seconds: number): void {
    const end = this.played + Math.max(0, seconds);
    while (this.played + FIXED_STEP < end) {
      this.played += FIXED_STEP;
      this.tick();
    }
    this.played = end;
    this.tick();
  }

  stop(): void {
    this.pause();
  }

  private ask(): void {
    if (!this.frame) this.frame = this.schedule(() => {
      this.frame = 0;
      if (!this.playing) return;
      this.advance();
      this.ask();
    });
  }

  /** The time since the last tick played (not while unseen: the scene waits), then a tick. */
  private advance(): void {
    const t = this.clock();
    if (this.host.visible()) this.played += Math.max(0, (t - this.last) / 1000);
    this.last = t;
    this.tick();
  }

  private tick(): void {
    const a = this.animation;
    if (a.tick(this.epoch + this.played) > 0) this.host.changed();
    this.report();
  }

  private report(): void {
    const a = this.animation;
    while (this.warned < a.warnings.length) this.host.warn(a.warnings[this.warned++]!);
  }
}

/** Whether the page's reader asks for reduced motion (a page without matchMedia does not). */
export function prefersReducedMotion(el: Element): boolean {
  const win = el.ownerDocument.defaultView;
  return typeof win?.matchMedia === 'function' && win.matchMedia('(prefers-reduced-motion: reduce)').matches;
}

/** What the Viewer gives playbackFor: its camera, its bound Viewpoint, and how to draw and report. */
export interface ViewerSide {
  /** Whether the scene is still the Viewer's. */
  readonly current: boolean;
  readonly boundIndex: number;
  readonly camera: Camera;
  setViewpoint(index: number): void;
  changed(): void;
  visible(): boolean;
  warn(message: string): void;
}

/**
 * The Playback of a scene in a Viewer: an event binding a Viewpoint binds
 * it as the page would (unbinding the bound one goes to another), and the
 * camera follows the bound Viewpoint when events move it.
 */
export function playbackFor(scene: X3DScene, state: SceneState, v: ViewerSide): Playback {
  const index = (node: X3DNode): number => state.viewpoints.findIndex((p) => p.node === node);
  return new Playback(scene, state, {
    changed: () => v.changed(),
    visible: () => v.visible(),
    warn: (message) => v.warn(message),
    bind: (node, on) => {
      const i = index(node);
      if (i >= 0 && on) v.setViewpoint(i);
      else if (i >= 0 && i === v.boundIndex && state.viewpoints.length > 1) v.setViewpoint(i === 0 ? 1 : 0);
    },
    viewpointChanged: (node) => {
      if (v.current && index(node) === v.boundIndex) v.camera.setViewpoint(state.viewpoints[v.boundIndex]!);
    },
  }, now, requestFrame, cancelFrame);
}

/** Tells whether the element is on screen as that changes (IntersectionObserver; always on screen without one). Returns what stops it. */
export function watchOnScreen(el: Element, set: (on: boolean) => void): () => void {
  const win = el.ownerDocument.defaultView as (Window & typeof globalThis) | null;
  if (!win || typeof win.IntersectionObserver !== 'function') return () => undefined;
  const observer = new win.IntersectionObserver((entries) => { for (const e of entries) set(e.isIntersecting); });
  observer.observe(el);
  return () => observer.disconnect();
}
