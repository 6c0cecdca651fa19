/**
 * Viewer: one live <svg> in a page showing an X3D scene, re-rendered in
 * place on every camera change (drag to orbit, wheel to zoom, or the
 * methods below). Camera changes are coalesced to one render per animation
 * frame; a frame with nothing changed writes nothing.
 *
 * Loading a new scene that fails keeps the last good picture on screen and
 * reports the error to the caller.
 */

import type { FrameStats } from '../pipeline/frame.js';
import { checkBackground, checkPrecision, checkSize, type OutputOptions } from '../options.js';
import { Renderer, cameraFor } from '../render.js';
import { Camera } from '../scene/camera.js';
import { SceneState } from '../scene/state.js';
import { SvgDomWriter } from '../svg/dom.js';
import type { X3DScene } from '../x3d/graph.js';
import { parseX3D, type ParseOptions } from '../x3d/parse.js';
import { orbit, standardView, zoom, type ViewName } from './navigate.js';

export interface ViewerOptions extends OutputOptions, Pick<ParseOptions, 'parser' | 'DOMParser'> {
  /** Drag to orbit and wheel to zoom (default true). */
  interactive?: boolean;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

export class Viewer {
  readonly svg: SVGSVGElement;
  /** The camera; change it, then call requestRender() or render(). */
  camera = new Camera();
  private state: SceneState | null = null;
  private renderer: Renderer | null = null;
  private readonly writer: SvgDomWriter;
  private readonly options: ViewerOptions;
  private width: number;
  private height: number;
  private readonly precision: number;
  private readonly background: string | null;
  private pending = 0;
  private readonly detach: (() => void)[] = [];
  private lastStats: FrameStats | null = null;
  /** The Viewpoint that 'reset' returns to: the one last loaded or bound. */
  private bound: number | string | undefined;

  /** `target`: an <svg> to draw into, or an element to put a new <svg> in. */
  constructor(target: Element, options: ViewerOptions = {}) {
    this.options = options;
    this.width = checkSize('width', options.width, 512);
    this.height = checkSize('height', options.height, 512);
    this.precision = checkPrecision(options.precision);
    this.background = checkBackground(options.background);
    if (target.namespaceURI === SVG_NS && target.localName === 'svg') {
      this.svg = target as SVGSVGElement;
    } else {
      this.svg = target.ownerDocument.createElementNS(SVG_NS, 'svg') as SVGSVGElement;
      target.appendChild(this.svg);
    }
    this.svg.setAttribute('role', 'img');
    this.writer = new SvgDomWriter(this.svg);
    if (options.interactive !== false) this.attachPointer();
  }

  /** The loaded scene, or null before the first successful load. */
  get scene(): SceneState | null {
    return this.state;
  }

  /** Counts and times for the last frame that was computed (updated in place). */
  get stats(): FrameStats | null {
    return this.lastStats;
  }

  /**
   * Shows a scene given as X3D text or a parsed scene. Throws X3DParseError
   * for malformed input, leaving the previous scene and picture as they were.
   */
  load(source: string | X3DScene, options: { file?: string; viewpoint?: number | string } = {}): X3DScene {
    const scene = typeof source === 'string'
      ? parseX3D(source, { ...this.options, file: options.file })
      : source;
    const state = new SceneState(scene);
    const bound = options.viewpoint ?? this.options.viewpoint;
    const camera = cameraFor(state, bound);
    this.state = state;
    this.bound = bound;
    this.renderer = new Renderer(state, this.options);
    this.camera = camera;
    this.render();
    return scene;
  }

  /** Renders now if anything changed; returns whether the SVG was recomputed. */
  render(): boolean {
    if (this.pending) {
      cancelFrame(this.pending);
      this.pending = 0;
    }
    const r = this.renderer;
    if (!r || !this.state) return false;
    if (!r.render(this.camera, this.width, this.height)) return false;
    const t0 = performance.now();
    const frame = r.frame;
    frame.stats.attributesWritten = this.writer.write(frame, this.precision, this.background, this.state.title);
    frame.stats.writeMs = performance.now() - t0;
    this.lastStats = frame.stats;
    return true;
  }

  /** Schedules one render on the next animation frame (several requests coalesce). */
  requestRender(): void {
    if (this.pending) return;
    this.pending = requestFrame(() => {
      this.pending = 0;
      this.render();
    });
  }

  resize(width: number, height: number): void {
    this.width = checkSize('width', width, this.width);
    this.height = checkSize('height', height, this.height);
    this.requestRender();
  }

  /** Binds a Viewpoint (index or description) and jumps to it. */
  setViewpoint(viewpoint: number | string): void {
    if (!this.state) return;
    this.camera = cameraFor(this.state, viewpoint);
    this.bound = viewpoint;
    this.requestRender();
  }

  /** Orbits about the centre of rotation by the given angles (radians). */
  orbit(yaw: number, pitch: number): void {
    orbit(this.camera, this.camera.centerOfRotation, yaw, pitch);
    this.requestRender();
  }

  zoom(factor: number): void {
    zoom(this.camera, this.camera.centerOfRotation, factor);
    this.requestRender();
  }

  /** One of the fixed views, or 'reset' to go back to the bound Viewpoint. */
  view(name: ViewName | 'reset'): void {
    if (!this.state) return;
    if (name === 'reset') this.camera = cameraFor(this.state, this.bound);
    else standardView(this.camera, this.camera.centerOfRotation, name);
    this.requestRender();
  }

  destroy(): void {
    if (this.pending) cancelFrame(this.pending);
    for (const d of this.detach) d();
    this.writer.remove();
  }

  private attachPointer(): void {
    const svg = this.svg;
    let dragging = -1, lastX = 0, lastY = 0;
    const down = (e: PointerEvent): void => {
      dragging = e.pointerId;
      lastX = e.clientX;
      lastY = e.clientY;
      svg.setPointerCapture?.(e.pointerId);
      e.preventDefault();
    };
    const move = (e: PointerEvent): void => {
      if (e.pointerId !== dragging) return;
      const dx = e.clientX - lastX, dy = e.clientY - lastY;
      lastX = e.clientX;
      lastY = e.clientY;
      // A drag across the smaller side of the picture turns the scene half round.
      const k = Math.PI / Math.min(this.width, this.height);
      this.orbit(dx * k, dy * k);
    };
    const up = (e: PointerEvent): void => {
      if (e.pointerId === dragging) dragging = -1;
    };
    const wheel = (e: WheelEvent): void => {
      e.preventDefault();
      this.zoom(Math.exp(Math.max(-1, Math.min(1, e.deltaY / 500))));
    };
    svg.addEventListener('pointerdown', down);
    svg.addEventListener('pointermove', move);
    svg.addEventListener('pointerup', up);
    svg.addEventListener('pointercancel', up);
    svg.addEventListener('wheel', wheel, { passive: false });
    svg.style.touchAction = 'none';
    this.detach.push(() => {
      svg.removeEventListener('pointerdown', down);
      svg.removeEventListener('pointermove', move);
      svg.removeEventListener('pointerup', up);
      svg.removeEventListener('pointercancel', up);
      svg.removeEventListener('wheel', wheel);
    });
  }
}

const requestFrame = (cb: () => void): number =>
  typeof requestAnimationFrame === 'function' ? requestAnimationFrame(cb) : (setTimeout(cb, 16) as unknown as number);
const cancelFrame = (id: number): void => {
  if (typeof cancelAnimationFrame === 'function') cancelAnimationFrame(id);
  else clearTimeout(id);
};
