/**
 * renderToString: an X3D scene (or its text) → one standalone SVG document.
 * Works anywhere: browsers, Node, workers; no DOM needed.
 */

import { now } from './base/clock.js';
import { checkIdPrefix, renderOptionsFor, resolveOutput, type StringOptions } from './options.js';
import type { FrameStats } from './pipeline/frame.js';
import { Renderer, cameraFor } from './render.js';
import type { Camera } from './scene/camera.js';
import { urlLinks } from './scene/links.js';
import { SceneState } from './scene/state.js';
import { drawPicture, pictureSvg, type LayeredStyles } from './style/draw.js';
import { linkedStyles } from './style/link.js';
import type { StyleStats } from './style/picture.js';
import type { X3DScene } from './x3d/graph.js';
import { parseX3D } from './x3d/parse.js';
import { runTo } from './animate/animation.js';

export type { StringOptions };

/**
 * Renders one SVG document; also returns the frame's counts and times (and
 * for the regions and pen-and-ink styles, the style's own).
 */
export function renderSvg(scene: X3DScene | SceneState | string, options: StringOptions = {}): RenderedSvg {
  const checked = checkOutput(options);
  let state: SceneState;
  if (scene instanceof SceneState) state = scene;
  else {
    const parsed = typeof scene === 'string' ? parseX3D(scene, options) : scene;
    state = new SceneState(parsed, options);
    if (options.time !== undefined) {
      const camera = cameraFor(state, options.viewpoint);
      runTo(parsed, state, options.time, { state, camera, width: checked.width, height: checked.height });
    }
  }
  return draw(state, cameraFor(state, options.viewpoint), options, checked);
}

/**
 * renderSvg from a camera of the caller's instead of a Viewpoint (the
 * command's turntable views): the same text renderSvg gives for that camera.
 */
export function renderSvgFrom(state: SceneState, camera: Camera, options: StringOptions = {}): RenderedSvg {
  return draw(state, camera, options, checkOutput(options));
}

/**
 * renderSvgFrom with the regions and pen-and-ink code given (a page's
 * Viewer, where that code arrives on first use, hands over what it has).
 */
export function svgWithStyles(state: SceneState, camera: Camera, options: StringOptions, styles: LayeredStyles | null): RenderedSvg {
  return draw(state, camera, options, checkOutput(options), styles);
}

type RenderedSvg = { svg: string; stats: FrameStats; style: StyleStats | null };

function checkOutput(options: StringOptions) {
  return { ...resolveOutput(options), idPrefix: checkIdPrefix(options.idPrefix) };
}

function draw(state: SceneState, camera: Camera, options: StringOptions, o: ReturnType<typeof checkOutput>, styles?: LayeredStyles | null): RenderedSvg {
  // a background colour given replaces the file's Background, sky bands and all
  const own = options.background !== undefined && options.backdrop === undefined ? { ...options, backdrop: false } : options;
  const renderer = new Renderer(state, renderOptionsFor(o.style, own));
  renderer.render(camera, o.width, o.height);
  const t0 = now();
  const stats = renderer.frame.stats;
  const picture = drawPicture(renderer, o.style, o.precision, o.pen, o.style === 'shaded' ? null : styles ?? linkedStyles())!;
  // the file's Background, unless the caller gives one
  const bound = options.background === undefined ? state.backgroundColor() : undefined;
  const background = bound === undefined ? o.background : bound;
  const svg = pictureSvg(picture, { precision: o.precision, background, title: state.title, idPrefix: o.idPrefix, links: urlLinks(state.shapes) });
  stats.writeMs = now() - t0;
  return { svg, stats, style: picture.layers?.stats ?? null };
}

export function renderToString(scene: X3DScene | SceneState | string, options: StringOptions = {}): string {
  return renderSvg(scene, options).svg;
}
