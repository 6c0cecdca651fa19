/**
 * Animated moves between views (a Viewpoint bound, a fixed view, "fit
 * all"), as NavigationInfo's transitionType and transitionTime say
 * (ISO/IEC 19775-1, 23.4.4): LINEAR or ANIMATE over transitionTime
 * seconds, or TELEPORT at once.
 */

import { now } from '../base/clock.js';
import type { Camera } from '../scene/camera.js';
import type { NavigationInfoNode } from '../x3d/graph.js';
import { ease, interpolate } from './navigate.js';

export class Transition {
  /** Animation frames drawn so far. */
  frame = 0;
  private readonly start = now();

  constructor(readonly from: Camera, readonly to: Camera, private readonly ms: number, private readonly type: 'LINEAR' | 'ANIMATE') {}

  /** Puts `camera` where the transition is at time t; true when it has arrived. */
  step(camera: Camera, t: number): boolean {
    const k = ease((t - this.start) / this.ms, this.type);
    interpolate(camera, this.from, this.to, k);
    this.frame++;
    return k >= 1;
  }
}

/**
 * The transition from `from` to `to`, or null when the move is to be made
 * at once: not animated, TELEPORT, no time, no animation frames, or no move.
 */
export function transitionFor(nav: NavigationInfoNode | null, from: Camera, to: Camera, animate: boolean): Transition | null {
  const type = (nav?.transitionType ?? ['LINEAR']).find((t) => t === 'LINEAR' || t === 'ANIMATE' || t === 'TELEPORT') ?? 'LINEAR';
  const seconds = nav?.transitionTime ?? 1;
  if (!animate || type === 'TELEPORT' || !(seconds > 0) || typeof requestAnimationFrame !== 'function' || sameCamera(from, to)) return null;
  return new Transition(from.clone(), to, seconds * 1000, type);
}

function sameCamera(a: Camera, b: Camera): boolean {
  const x = new Float64Array(12), y = new Float64Array(12);
  a.snapshot(x);
  b.snapshot(y);
  return x.every((v, i) => v === y[i]);
}
