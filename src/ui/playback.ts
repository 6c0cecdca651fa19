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

import { Animation, FIXED_STEP, type FieldSink } from '../animate/animation.js';
import type { X3DScene } from '../x3d/graph.js';

export interface PlaybackHost {
  /** The scene changed: draw it again. */
  changed(): void;
  /** Whether the picture can be seen (on screen, tab shown). */
  visible(): boolean;
  /** A warning of the animation (an event the scene could not take). */
  warn(message: string): void;
}

export class Playback {
  readonly animation: Animation;
  private playing = false;
  private frame = 0;
  /** Scene time at load, and how long it has played. */
  private readonly epoch: number;
  private played = 0;
  /** The page clock (ms) at the last tick while playing. */
  private last = 0;
  private warned = 0;

  constructor(scene: X3DScene, sink: FieldSink, private readonly host: PlaybackHost, private readonly clock: () => number,
    private readonly schedule: (f: () => void) => number, private readonly cancel: (id: number) => void) {
    this.animation = new Animation(scene, sink);
    this.epoch = Date.now() / 1000;
    this.tick();
  }

  /** Seconds the scene has played since it loaded. */
  get time(): number {
    return this.played;
  }

  get paused(): boolean {
    return !this.playing;
  }

  /** Whether there is anything to play: TimeSensors and routes. */
  get animated(): boolean {
    return this.animation.animated;
  }

  play(): void {
    if (this.playing || !this.animated) return;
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
    while (this.warned < a.warnings.length) this.host.warn(a.warnings[this.warned++]!);
  }
}

/** Whether the page's reader asks for reduced motion (a page without matchMedia does not). */
export function prefersReducedMotion(el: Element): boolean {
  const win = el.ownerDocument.defaultView;
  return typeof win?.matchMedia === 'function' && win.matchMedia('(prefers-reduced-motion: reduce)').matches;
}
