/**
 * The drawing worker: the geometry stages — transform, cull, clip, shade,
 * visibility, and for the regions and pen-and-ink styles the planar map
 * and the strokes — off the page's thread. It holds its own SceneState and
 * Renderer for the scene it was given, and answers each camera with the
 * frame for it; the page only writes the DOM.
 */

import { addFace } from '../text/fonts.js';
import { now } from '../base/clock.js';
import { renderOptionsFor, type PenOptions, type Style } from '../options.js';
import { Renderer } from '../render.js';
import { Camera } from '../scene/camera.js';
import { SceneState } from '../scene/state.js';
import { drawPicture } from '../style/draw.js';
import * as styles from '../style/styles.js';
import { packFrame, type FromWorker, type ToWorker } from './protocol.js';

interface Port {
  postMessage(m: FromWorker, transfer?: Transferable[]): void;
  onmessage: ((e: { data: ToWorker }) => void) | null;
}

/** Serves one drawing worker on `port` (the worker's global scope). */
export function serve(port: Port): void {
  let renderer: Renderer | null = null;
  let style: Style = 'shaded';
  let precision = 1;
  let pen: PenOptions = {};
  const camera = new Camera();
  port.onmessage = (e) => {
    const m = e.data;
    if (m.type === 'load') {
      style = m.options.style ?? 'shaded';
      precision = m.precision;
      pen = m.options.pen ?? {};
      try {
        // the faces the page read for the scene's Text
        for (const [name, data] of Object.entries(m.faces ?? {})) addFace(name, data);
        const state = new SceneState(m.scene, m.options);
        // an object group draws only its share of the shapes
        const g = m.group;
        if (g) for (const s of state.shapes) if ((g.of ? g.of[s.id]! : s.id % g.count) !== g.index) s.drawable = false;
        // the sky and ground are drawn once, by the first group
        renderer = new Renderer(state, renderOptionsFor(style, g && g.index > 0 ? { ...m.options, backdrop: false } : m.options));
        port.postMessage({ type: 'loaded' });
      } catch (err) {
        port.postMessage({ type: 'error', id: 0, message: (err as Error).message, name: (err as Error).name });
      }
      return;
    }
    if (!renderer) return;
    const t0 = now();
    try {
      const c = m.camera;
      camera.position.set(c.subarray(0, 3));
      camera.orientation.set(c.subarray(3, 7));
      camera.centerOfRotation.set(c.subarray(7, 10));
      camera.fieldOfView = c[10]!;
      camera.near = c[11]!;
      renderer.setDraft(m.draft);
      if (!renderer.render(camera, m.width, m.height)) {
        port.postMessage({ type: 'frame', id: m.id, changed: false, workMs: now() - t0 });
        return;
      }
      const styled = drawPicture(renderer, style, precision, pen, styles)!.layers;
      const { packed, transfer } = packFrame(renderer.frame);
      port.postMessage({
        type: 'frame', id: m.id, changed: true, frame: packed, workMs: now() - t0,
        ...(styled ? { styled: { layers: styled.layers, patterns: styled.patterns, stats: styled.stats } } : {}),
      }, transfer);
    } catch (err) {
      port.postMessage({ type: 'error', id: m.id, message: (err as Error).message, name: (err as Error).name });
    }
  };
}

// run as a worker: serve the worker's own scope
if (typeof self !== 'undefined' && typeof (self as { importScripts?: unknown }).importScripts === 'function'
  || (typeof self !== 'undefined' && typeof window === 'undefined' && typeof (self as { postMessage?: unknown }).postMessage === 'function')) {
  serve(self as unknown as Port);
}
