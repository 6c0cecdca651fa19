/**
 * Adaptive quality while the user moves the camera. Each draft frame's
 * duration is measured from its animation frame to the next one (so it
 * includes the browser's style, layout and paint, not just our own work).
 * Two frames in a row slower than SLOW_MS (they missed 30 frames per
 * second) make the next one coarser by a draft level (Renderer.setDraft);
 * one very slow frame (over 3 × SLOW_MS) by two. A single slow frame may be
 * the machine's noise, and is forgiven; so is a single stall (over
 * STALL_MS: a garbage collection, a file loading), which counts as one slow
 * frame only; two stalls in a row are the scene's cost, and coarsen by two
 * levels, as a very slow frame does. When the
 * motion stops the viewer draws full quality. The level reached is where
 * the next motion starts; a motion whose every frame was quick starts the
 * next one a level finer, so the choice follows the scene and the machine.
 */

/** A frame longer than this missed 30 frames per second (at 60 Hz a 33 ms frame is on time). */
export const SLOW_MS = 40;
/** Longer than this is a stall of the page rather than the cost of the picture. */
export const STALL_MS = 500;
/** Frames under this are quick: there is room for a finer level next time. */
const QUICK_MS = 20;

export class AdaptiveQuality {
  /** Draft level for frames during the current motion. */
  level = 0;
  private quick = true;
  private frames = 0;
  private slow = 0;
  private lastMs = 0;

  constructor(private readonly max: number) {}

  /**
   * A scene was loaded and its first picture took `ms` (computed and
   * written): the first motion starts at the level that cost suggests — a
   * frame over 3 × SLOW_MS at level 2, over 10 × SLOW_MS at the coarsest
   * — rather than spend its first frames finding it.
   */
  loaded(ms: number): void {
    this.level = Math.min(this.max, ms > 10 * SLOW_MS ? 3 : ms > 3 * SLOW_MS ? 2 : ms > SLOW_MS ? 1 : 0);
  }

  /** A motion begins; returns its first draft level. */
  begin(): number {
    this.quick = true;
    this.frames = 0;
    this.slow = 0;
    this.lastMs = 0;
    return this.level;
  }

  /** A draft frame took `ms`; returns the level for the next one. */
  frame(ms: number): number {
    this.frames++;
    if (ms >= QUICK_MS) this.quick = false;
    const stalls = ms > STALL_MS && this.lastMs > STALL_MS;
    this.lastMs = ms;
    this.slow = ms > SLOW_MS ? this.slow + 1 : 0;
    const verySlow = (ms > 3 * SLOW_MS && ms <= STALL_MS) || stalls;
    if (this.level < this.max && (verySlow || this.slow >= 2)) {
      this.level = Math.min(this.max, this.level + (verySlow ? 2 : 1));
      this.slow = 0;
    }
    return this.level;
  }

  /** The motion ended. */
  end(): void {
    if (this.quick && this.frames >= 3 && this.level > 0) this.level--;
  }
}
