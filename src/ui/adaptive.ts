/**
 * Adaptive quality while the user moves the camera. Each draft frame's
 * duration is measured from its animation frame to the next one (so it
 * includes the browser's style, layout and paint, not just our own work);
 * a frame slower than SLOW_MS (one that missed 30 frames per second) makes
 * the next one coarser by a draft level (Renderer.setDraft). When the
 * motion stops the viewer draws full quality. The level reached is where
 * the next motion starts; a motion whose every frame was quick starts the
 * next one a level finer, so the choice follows the scene and the machine.
 */

/** A frame longer than this missed 30 frames per second (at 60 Hz a 33 ms frame is on time). */
export const SLOW_MS = 40;
/** Frames under this are quick: there is room for a finer level next time. */
const QUICK_MS = 20;

export class AdaptiveQuality {
  /** Draft level for frames during the current motion. */
  level = 0;
  private quick = true;
  private frames = 0;

  constructor(private readonly max: number) {}

  /** A motion begins; returns its first draft level. */
  begin(): number {
    this.quick = true;
    this.frames = 0;
    return this.level;
  }

  /** A draft frame took `ms`; returns the level for the next one. */
  frame(ms: number): number {
    this.frames++;
    if (ms >= QUICK_MS) this.quick = false;
    if (ms > SLOW_MS && this.level < this.max) this.level += ms > 3 * SLOW_MS && this.level + 2 <= this.max ? 2 : 1;
    return this.level;
  }

  /** The motion ended. */
  end(): void {
    if (this.quick && this.frames >= 3 && this.level > 0) this.level--;
  }
}
