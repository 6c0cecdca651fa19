/**
 * renderToString: an X3D scene (or its text) → one standalone SVG document.
 * Works anywhere: browsers, Node, workers; no DOM needed.
 */

import type { FrameStats } from './pipeline/frame.js';
import { drawStyle } from './illustrate/draw.js';
import type { StyleStats } from './illustrate/style.js';
import { checkIdPrefix, renderOptionsFor, resolveOutput, type StringOptions } from './options.js';
import { Renderer, cameraFor } from './render.js';
import type { Camera } from './scene/camera.js';
import { SceneState } from './scene/state.js';
import { layersToSvg } from './svg/layers.js';
import { frameToSvg } from './svg/string.js';
import type { X3DScene } from './x3d/graph.js';
import { parseX3D } from './x3d/parse.js';

export type { StringOptions };

/**
 * Renders one SVG document; also returns the frame's counts and times (and
 * for the regions and pen-and-ink styles, the style's own).
 */
export function renderSvg(scene: X3DScene | SceneState | string, options: StringOptions = {}): RenderedSvg {
  const checked = checkOutput(options);
  const state = scene instanceof SceneState
    ? scene
    : new SceneState(typeof scene === 'string' ? parseX3D(scene, options) : scene, options);
  return draw(state, cameraFor(state, options.viewpoint), options, checked);
}

/**
 * renderSvg from a camera of the caller's instead of a Viewpoint (the
 * command's turntable views): the same text renderSvg gives for that camera.
 */
export function renderSvgFrom(state: SceneState, camera: Camera, options: StringOptions = {}): RenderedSvg {
  return draw(state, camera, options, checkOutput(options));
}

type RenderedSvg = { svg: string; stats: FrameStats; style: StyleStats | null };

function checkOutput(options: StringOptions) {
  return { ...resolveOutput(options), idPrefix: checkIdPrefix(options.idPrefix) };
}

function draw(state: SceneState, camera: Camera, options: StringOptions, checked: ReturnType<typeof checkOutput>): RenderedSvg {
  const { width, height, precision, style, pen, background, idPrefix } = checked;
  const renderer = new Renderer(state, renderOptionsFor(style, options));
  renderer.render(camera, width, height);
  const t0 = now();
  const stats = renderer.frame.stats;
  if (style !== 'shaded') {
    const styled = drawStyle(renderer, style, precision, pen);
    const svg = layersToSvg(styled.layers, width, height, background, state.title, styled.patterns);
    stats.writeMs = now() - t0;
    return { svg, stats, style: styled.stats };
  }
  const svg = frameToSvg(renderer.frame, { precision, background, title: state.title, ...(idPrefix ? { idPrefix } : {}) });
  stats.writeMs = now() - t0;
  return { svg, stats, style: null };
}

export function renderToString(scene: X3DScene | SceneState | string, options: StringOptions = {}): string {
  return renderSvg(scene, options).svg;
}

const now = (): number => (typeof performance !== 'undefined' ? performance.now() : Date.now());
