/**
 * renderAnimatedSvg: an X3D scene's animation as one SVG document that
 * plays itself (svg/animated.ts), frames `fps` a second for `duration`
 * seconds from the scene's load, its event graph run as `time` runs it
 * (animate/animation.ts: a fixed step from a fixed load moment), drawn from
 * the Viewpoint's camera. Works anywhere; no DOM needed.
 */

import { FIXED_EPOCH, FIXED_STEP, MAX_RUN_SECONDS, Animation, lookAround } from './animate/animation.js';
import { OptionError, checkIdPrefix, renderOptionsFor, resolveOutput, type StringOptions } from './options.js';
import { Renderer, cameraFor } from './render.js';
import { SceneState } from './scene/state.js';
import { AnimatedSvg } from './svg/animated.js';
import type { X3DScene } from './x3d/graph.js';
import { parseX3D } from './x3d/parse.js';

/** Most frames one document holds. */
export const MAX_FRAMES = 3600;

export interface AnimatedOptions extends StringOptions {
  /** Seconds of the animation the document plays, from the load (default 4; up to 3600). */
  duration?: number;
  /** Frames a second (default 12; up to 60). */
  fps?: number;
}

export interface AnimatedSvgResult {
  svg: string;
  frames: number;
  /** Polygons over all frames drawn in their colour because the animated document has no texture or hatching. */
  substituted: number;
  /** What the scene's events could not do (each once). */
  warnings: string[];
}

export function renderAnimatedSvg(scene: X3DScene | string, options: AnimatedOptions = {}): AnimatedSvgResult {
  const out = resolveOutput(options), idPrefix = checkIdPrefix(options.idPrefix) ?? 'x3da';
  if (out.style !== 'shaded') throw new OptionError(`an animated SVG is drawn in the shaded style only, not '${out.style}'`);
  const duration = options.duration ?? 4, fps = options.fps ?? 12;
  if (!(duration > 0 && duration <= MAX_RUN_SECONDS)) throw new OptionError(`duration ${duration} is outside (0, ${MAX_RUN_SECONDS}] seconds`);
  if (!(fps > 0 && fps <= 60)) throw new OptionError(`fps ${fps} is outside (0, 60]`);
  const frames = Math.max(1, Math.round(duration * fps));
  if (frames > MAX_FRAMES) throw new OptionError(`${duration} s at ${fps} frames a second is ${frames} frames, more than ${MAX_FRAMES}`);
  const parsed = typeof scene === 'string' ? parseX3D(scene, options) : scene;
  const state = new SceneState(parsed, options);
  const animation = new Animation(parsed, state);
  state.startAnimation();
  const own = options.background !== undefined && options.backdrop === undefined ? { ...options, backdrop: false } : options;
  const renderer = new Renderer(state, renderOptionsFor('shaded', own));
  // the static order kept from frame to frame, so still shapes keep their elements
  renderer.settleMoving = false;
  const camera = cameraFor(state, options.viewpoint);
  const bound = options.background === undefined ? state.backgroundColor() : undefined;
  const writer = new AnimatedSvg(out.width, out.height, out.precision, bound === undefined ? out.background : bound, state.title, idPrefix);
  // the event graph at its fixed step, each frame drawn at its own time exactly; the environmental sensors
  // look from the camera after each tick
  const look = lookAround(animation, { state, camera, width: out.width, height: out.height });
  const tick = (time: number): void => {
    animation.tick(time);
    look?.(time);
  };
  tick(FIXED_EPOCH);
  let t = 0;
  for (let k = 0; k < frames; k++) {
    const at = k / fps;
    while (t + FIXED_STEP < at - 1e-9) tick(FIXED_EPOCH + (t += FIXED_STEP));
    if (at > t) tick(FIXED_EPOCH + (t = at));
    renderer.render(camera, out.width, out.height);
    writer.add(renderer.frame);
  }
  return { svg: writer.toString(fps), frames, substituted: writer.substituted, warnings: animation.warnings.slice() };
}
