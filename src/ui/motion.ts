/**
 * Motion: while the camera moves, frames are drawn at the draft level
 * AdaptiveQuality picks from how long each one took to reach the screen;
 * once the camera has been still for SETTLE_MS, at full quality again.
 */

import { now } from '../base/clock.js';
import { DRAFT_LEVELS, type Renderer } from '../render.js';
import { AdaptiveQuality } from './adaptive.js';
import { onSimplified } from '../tessellate/simplify.js';

/** A motion has stopped when the camera has not changed for this long. */
export const SETTLE_MS = 150;

/** What a motion acts on. */
export interface MotionHost {
  /** The renderer whose draft level the motion sets (null before a scene is loaded). */
  readonly renderer: Renderer | null;
  /** A transition between views is under way: the motion does not settle before it ends. */
  readonly transitioning: boolean;
  requestRender(): void;
}

export class Motion {
  private readonly adaptive = new AdaptiveQuality(DRAFT_LEVELS);
  private moving = false;
  private settleTimer: ReturnType<typeof setTimeout> | 0 = 0;
  /** When the camera last moved, when the draft frame being timed started, and when the last one was on screen. */
  private lastMotion = 0;
  private frameStart = 0;
  private lastPainted = 0;
  /** A draft frame has been drawn and not yet timed. */
  private inFlight = false;

  private readonly stopSimplified: () => void;

  /** `enabled` false: every frame at full quality (ViewerOptions.adaptive). */
  constructor(private readonly host: MotionHost, private readonly enabled: boolean) {
    // a coarser mesh made for the moving camera: the draft frames draw it from now on
    this.stopSimplified = onSimplified(() => {
      const r = host.renderer;
      if (!r || r.draft === 0) return;
      r.invalidate();
      host.requestRender();
    });
  }

  /** The camera is moving: draw drafts until it has been still for SETTLE_MS. */
  moved(): void {
    const r = this.host.renderer;
    if (r && this.enabled) {
      if (!this.moving) r.setDraft(this.adaptive.begin());
      this.moving = true;
      this.lastMotion = now();
      // one timer per motion, moved on by lastMotion rather than set again for every event
      if (!this.settleTimer) this.settleTimer = setTimeout(this.settleCheck, SETTLE_MS);
    }
    this.host.requestRender();
  }

  /**
   * A scene's first picture took `ms`: where its first motion starts
   * (AdaptiveQuality.loaded); with `prepare` (a viewer the reader moves,
   * drawing on the page), the draft frames' simplified meshes are asked for
   * now, to be made between frames (a worker makes its own on demand).
   */
  loaded(ms: number, prepare: boolean): void {
    if (!this.enabled) return;
    this.adaptive.loaded(ms);
    if (prepare) this.host.renderer?.prepareDrafts();
  }

  /** The motion stopped: full quality. */
  settle(): void {
    if (this.settleTimer) clearTimeout(this.settleTimer);
    this.settleTimer = 0;
    if (this.host.transitioning) return;
    if (this.moving) this.adaptive.end();
    this.moving = false;
    const r = this.host.renderer;
    if (r && r.draft !== 0) {
      r.setDraft(0);
      this.host.requestRender();
    }
  }

  /** A frame whose work began at `start` was just written: while moving, time it to its paint. */
  written(start: number): void {
    if (this.moving && this.enabled && typeof requestAnimationFrame === 'function') {
      // the next animation frame comes once this one is painted: its wait is the whole frame's cost
      this.frameStart = start;
      this.inFlight = true;
      requestAnimationFrame(this.probe);
    }
  }

  stop(): void {
    if (this.settleTimer) clearTimeout(this.settleTimer);
    this.settleTimer = 0;
    this.stopSimplified();
  }

  /** Times the draft frame just painted (runs on the animation frame after it). */
  private readonly probe = (): void => {
    this.inFlight = false;
    this.lastPainted = now();
    const r = this.host.renderer;
    if (!this.moving || !r) return;
    // a hidden page's frames wait for it to come back: that is not the scene's cost
    if (typeof document !== 'undefined' && document.hidden) return;
    r.setDraft(this.adaptive.frame(now() - this.frameStart));
  };

  /**
   * The settle timer: full quality once the camera has been still for
   * SETTLE_MS — counted from the later of the last move and the last frame
   * reaching the screen, so a frame slower than SETTLE_MS is not mistaken
   * for the motion stopping.
   */
  private readonly settleCheck = (): void => {
    this.settleTimer = 0;
    const still = now() - Math.max(this.lastMotion, this.lastPainted);
    if (!this.inFlight && still >= SETTLE_MS) this.settle();
    else this.settleTimer = setTimeout(this.settleCheck, Math.max(16, SETTLE_MS - still));
  };
}
