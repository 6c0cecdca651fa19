/**
 * Viewer: one live <svg> in a page showing an X3D scene, re-rendered in
 * place on every camera change. Camera changes are coalesced to one render
 * per animation frame; a frame with nothing changed writes nothing.
 *
 * The user navigates as NavigationInfo allows (controls.ts, travel.ts);
 * Viewpoint changes, the fixed views and "fit all" are animated as its
 * transitionType and transitionTime say. While the camera moves, frames
 * are drawn at the draft level AdaptiveQuality picks to keep 30 frames per
 * second, and at full quality as soon as the motion stops.
 *
 * Loading a new scene that fails keeps the last good picture on screen and
 * reports the error to the caller.
 */

import { onFace } from '../text/fonts.js';
import type { FrameStats } from '../pipeline/frame.js';
import {
  AUTO_WORKER_MS, NAVIGATION_MODES as MODES, checkMode, checkSize, renderOptionsFor, resolveViewer,
  type NavigationMode, type PenOptions, type Style, type ViewerOptions,
} from '../options.js';
import { cancelFrame, now, requestFrame } from '../base/clock.js';
import { Renderer, cameraFor } from '../render.js';
import { Camera } from '../scene/camera.js';
import { svgWithStyles } from '../render-to-string.js';
import { rasterize, type ImageOptions } from './export.js';
import { sceneDescription } from './keys.js';
import { SceneState } from '../scene/state.js';
import { drawPicture, pictureOf, pictureWriter } from '../style/draw.js';
import { loadImages, placeImages } from './images.js';
import type { Picture, PictureWriter, StyleStats } from '../style/picture.js';
import type { X3DScene } from '../x3d/graph.js';
import { parseX3D } from '../x3d/parse.js';
import { attachControls, examine, none, type ModeHandler, type NavigationHost } from './controls.js';
import { loadStyles, loadTravel, type StylesModule } from './lazy.js';
import { Motion } from './motion.js';
import { fitSphere, orbit, pan, standardView, zoom, type ViewName } from './navigate.js';
import { pickShape } from './pick.js';
import { anchorLink, type AnchorLink } from '../scene/links.js';
import { LinkLayer, hoverLinks } from './links.js';
import { Transition, transitionFor } from './transition.js';
import { SceneParts } from './parts.js';
import { WorkerLink } from './worker-link.js';
import { playbackFor, prefersReducedMotion, watchOnScreen, type Playback } from './playback.js';
import { attachKeys, attachSensors, hitOf } from './sensors.js';

export type { NavigationMode, ViewerOptions };

export { AUTO_WORKER_MS };

export interface MoveOptions {
  /** Animate the change as NavigationInfo's transition says (default true). */
  animate?: boolean;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

export class Viewer {
  readonly svg: SVGSVGElement;
  /** The camera; change it, then call requestRender() or render(). */
  camera = new Camera();
  private state: SceneState | null = null;
  private renderer: Renderer | null = null;
  private readonly writer: PictureWriter;
  private readonly style: Style;
  private readonly pen: PenOptions;
  private lastStyleStats: StyleStats | null = null;
  /** Pictures written so far, and when the last one was. */
  private written = 0;
  private lastWrite = 0;
  /** The drawing workers, when frames come from them (options.worker). */
  private readonly workers: WorkerLink;
  private lastLatency = 0;
  /** The regions and pen-and-ink code, once loaded (see styleReady). */
  private styles: StylesModule | null = null;
  /**
   * Settles when the drawing style can draw: at once for 'shaded'; for the
   * others once their code has loaded (a chunk of its own, or beside the
   * script-tag bundle) and the frame computed meanwhile is drawn. It rejects
   * if the code cannot be loaded (the error also goes to onError).
   */
  readonly styleReady: Promise<void>;
  private destroyed = false;
  private readonly desc: SVGDescElement;
  private readonly options: ViewerOptions;
  /** Pointer, wheel and keyboard navigation (options.interactive). */
  private readonly interactive: boolean;
  private width: number;
  private height: number;
  private readonly precision: number;
  private readonly background: string | null;
  private pending = 0;
  /** The Anchors as links the keyboard reaches (interactive viewers). */
  private links: LinkLayer | null = null;
  /** The text of the scene loaded, when it was loaded from text. */
  sourceText: string | null = null;
  /** The EXTERNPROTO and Inline files the scene names, read as they are needed. */
  private readonly parts = new SceneParts({
    options: () => this.options, alive: () => !this.destroyed, rebuild: (scene) => this.rebuild(scene), report: (e) => this.report(e),
  });
  private readonly detach: (() => void)[] = [];
  private lastStats: FrameStats | null = null;
  /** What the scene's relative Anchor urls are relative to: the file it was loaded from, if known. */
  private base: string | undefined;
  /** The Viewpoint that 'reset' returns to: the one last loaded or bound. */
  private bound: number | string | undefined;
  private boundIndex = -1;
  private navMode: NavigationMode = 'EXAMINE';
  private handler: ModeHandler = none;
  private travel: Awaited<ReturnType<typeof loadTravel>> | null = null;
  private readonly host: NavigationHost;
  /** Draft frames while the camera moves, full quality when it stops. */
  private readonly motion: Motion;
  /** The message of the last error reported to onError, cleared by a good frame. */
  private lastReported = '';
  /** Attributes this viewer set on the <svg>, removed again by destroy(). */
  private readonly added = ['role', 'aria-roledescription', 'aria-label', 'tabindex'];
  /** The transition between views under way. */
  private transition: Transition | null = null;
  private readonly stopFaces: () => void;
  /** Whether the <svg> is this viewer's own (made in the target element): destroy() removes it then. */
  private readonly ownsSvg: boolean;
  /** The scene's animation, ticked while it plays (ui/playback.ts), and whether the picture is on screen. */
  private playback: Playback | null = null;
  private onScreen = true;
  private readonly at = new Float64Array(2);

  /** `target`: an <svg> to draw into, or an element to put a new <svg> in. */
  constructor(target: Element, options: ViewerOptions = {}) {
    // a background colour given replaces the file's Background, sky bands and all
    this.options = options.background !== undefined && options.backdrop === undefined ? { ...options, backdrop: false } : options;
    const out = resolveViewer(options);
    this.interactive = out.interactive;
    this.width = out.width;
    this.height = out.height;
    this.precision = out.precision;
    this.style = out.style;
    this.pen = out.pen;
    this.background = out.background;
    if (target.namespaceURI === SVG_NS && target.localName === 'svg') {
      this.svg = target as SVGSVGElement;
      this.ownsSvg = false;
    } else {
      this.svg = target.ownerDocument.createElementNS(SVG_NS, 'svg') as SVGSVGElement;
      target.appendChild(this.svg);
      this.ownsSvg = true;
    }
    const interactive = out.interactive;
    this.svg.setAttribute('role', interactive ? 'application' : 'img');
    this.svg.setAttribute('aria-roledescription', '3D scene');
    this.svg.setAttribute('aria-label', 'X3D scene');
    this.writer = pictureWriter(this.style, this.svg);
    const viewer = this;
    this.motion = new Motion({
      get renderer() { return viewer.renderer; },
      get transitioning() { return viewer.transition !== null; },
      requestRender: () => this.requestRender(),
    }, out.adaptive);
    this.workers = new WorkerLink(this.options, out, {
      frame: (frame, styled, askedAt) => this.show(() => pictureOf(this.style, frame, styled), askedAt),
      report: (e) => this.report(e),
      failed: () => {
        this.renderer?.invalidate();
        this.requestRender();
      },
    });
    // a Text's face read after the scene: draw again with it
    this.stopFaces = onFace(() => {
      this.state?.facesArrived();
      this.renderer?.invalidate();
      this.requestRender();
    });
    this.styleReady = this.style === 'shaded' ? Promise.resolve() : loadStyles().then((m) => {
      this.styles = m;
      if (this.renderer && !this.destroyed) {
        try {
          if (this.workers.active) this.requestRender(); // the worker draws the style itself
          else {
            // the frame computed meanwhile (the newest camera) is drawn now; for 'auto', what the style
            // costs decides whether a worker takes over
            const t = now();
            this.write(this.renderer, t);
            const ink = this.lastStyleStats ? this.lastStyleStats.mapMs + this.lastStyleStats.inkMs : 0;
            this.workers.reconsider(this.renderer, this.renderer.frame.stats.computeMs + ink);
          }
        } catch (e) {
          this.report(e);
        }
      }
    });
    // the failure reaches onError too, whether or not anyone awaits styleReady
    this.styleReady.catch((e: unknown) => this.report(e));
    this.desc = this.svg.ownerDocument.createElementNS(SVG_NS, 'desc') as SVGDescElement;
    this.svg.insertBefore(this.desc, this.svg.firstChild?.nextSibling ?? null);
    this.host = {
      get camera() { return viewer.camera; },
      get width() { return viewer.width; },
      get height() { return viewer.height; },
      get speed() { return viewer.state?.navigationInfo?.speed ?? 1; },
      moved: () => { this.transition = null; this.motion.moved(); },
      pick: (x, y) => {
        const shown = this.workers.shown ?? this.renderer?.frame;
        const id = shown && this.state ? pickShape(shown, x, y) : -1;
        return id >= 0 ? this.state!.shapes[id]!.bounds : null;
      },
      travelTo: (to) => this.travelTo(to, true),
    };
    this.detach.push(watchOnScreen(this.svg, (on) => { this.onScreen = on; }));
    if (interactive) {
      this.svg.setAttribute('tabindex', '0');
      this.detach.push(attachKeys(this.svg, { keys: () => this.playback?.keys ?? null, flush: () => this.playback?.flush() }));
      // the scene's pointing sensors take the pointer where it is over a shape they sense (ui/sensors.ts)
      this.detach.push(attachSensors(this.svg, {
        sensors: () => this.playback?.pointer ?? null,
        flush: () => this.playback?.flush(),
        hitAt: (cx, cy) => {
          this.toPicture(cx, cy, this.at);
          const r = this.renderer;
          return hitOf(this.workers.shown ?? r?.frame ?? null, this.state!, this.camera, (id) => r?.meshOf(id) ?? null, this.width, this.height, this.at[0]!, this.at[1]!);
        },
      }));
      this.detach.push(attachControls(this.svg, () => this.handler, {
        reset: () => this.view('reset'),
        stepViewpoint: (by) => this.stepViewpoint(by),
        fitAll: () => this.fitAll(),
        activate: (x, y) => this.follow(x, y),
      }, (active) => { if (!active) this.motion.settle(); }, (cx, cy, out) => this.toPicture(cx, cy, out), (e) => this.report(e)));
      const at = new Float64Array(2);
      this.detach.push(hoverLinks(this.svg, (cx, cy) => {
        this.toPicture(cx, cy, at);
        const shown = this.workers.shown ?? this.renderer?.frame;
        const id = shown && this.state ? pickShape(shown, at[0]!, at[1]!) : -1;
        const anchor = id >= 0 ? this.state!.shapes[id]!.anchor : null;
        return !!anchor && !!anchorLink(anchor);
      }));
      this.links = new LinkLayer(this.svg, (link) => this.followLink(link));
    }
  }

  /** The loaded scene, or null before the first successful load. */
  get scene(): SceneState | null { return this.state; }

  /** Counts and times for the last frame that was computed (updated in place). */
  get stats(): FrameStats | null { return this.lastStats; }

  /** For the regions and pen-and-ink styles: the last frame's regions, strokes, outlines and times (null for 'shaded'). */
  get styleStats(): StyleStats | null { return this.lastStyleStats; }

  /** The navigation mode in use. */
  get mode(): NavigationMode { return this.navMode; }

  /** The modes the scene's NavigationInfo lets the user choose (ANY: all of them). */
  get modes(): NavigationMode[] {
    const types = this.state?.navigationInfo?.type ?? ['EXAMINE', 'ANY'];
    if (types.includes('ANY')) return [...MODES];
    const listed = MODES.filter((m) => types.includes(m));
    const chosen = this.options.navigation;
    if (chosen && !listed.includes(chosen)) listed.unshift(chosen);
    return listed.length ? listed : ['EXAMINE'];
  }

  /** Each Viewpoint's description (or DEF, or a number), in document order. */
  get viewpoints(): string[] {
    return (this.state?.viewpoints ?? []).map((v, i) => v.node.description || v.node.DEF || `Viewpoint ${i + 1}`);
  }

  /** Index of the Viewpoint last bound (−1: the default view). */
  get viewpoint(): number {
    return this.boundIndex;
  }

  /**
   * The view on screen, in the viewer's style, as a standalone SVG document
   * (at full quality, whatever the draft level while moving). Throws with
   * no scene loaded, or while a style's code is on its way (await styleReady).
   */
  toSVG(): string {
    if (!this.state) throw new Error('No scene is loaded: there is no view to save');
    if (this.style !== 'shaded' && !this.styles) throw new Error(`The ${this.style} style's code has not arrived yet: await styleReady before toSVG()`);
    return svgWithStyles(this.state, this.camera, { ...this.options, width: this.width, height: this.height }, this.styles).svg;
  }

  /** The view as an image: 'image/png' (the default), 'image/jpeg' or 'image/webp', rasterized by the browser at `scale`; or 'image/svg+xml'. */
  async toBlob(type = 'image/png', options: ImageOptions = {}): Promise<Blob> {
    // async: what toSVG() throws becomes the promise's rejection
    return rasterize(this.toSVG(), this.width, this.height, type, options);
  }

  /** The draft level of the last frame (0: full quality). */
  get quality(): number {
    // with a worker, the level of the picture on screen (the one asked for may still be on its way)
    return this.workers.active ? this.workers.shownDraft : this.renderer?.draft ?? 0;
  }

  /** A transition between views is under way. */
  get transitioning(): boolean { return this.transition !== null; }

  /**
   * Shows a scene given as X3D text or a parsed scene. Throws X3DParseError
   * for malformed input, and LimitError for a scene past a limit, leaving
   * the previous scene and picture as they were: the first frame of the new
   * scene is computed before anything of the old one is let go. `file`
   * names the source in messages; `base` is what the scene's relative
   * Anchor urls are relative to (default: `file`, against the page).
   */
  load(source: string | X3DScene, options: { file?: string; viewpoint?: number | string; base?: string; text?: string } = {}): X3DScene {
    const base = SceneParts.base(options.base ?? options.file, this.svg.ownerDocument.baseURI);
    const text = typeof source === 'string' ? source : options.text;
    const reparse = text === undefined ? null : () => parseX3D(text, { ...this.options, file: options.file, externProtos: this.parts.reader(base) });
    const scene = typeof source === 'string' ? reparse!() : source;
    const state = new SceneState(scene, this.options);
    placeImages(state, base);
    const playback = this.animate(scene, state);
    const bound = options.viewpoint ?? this.options.viewpoint;
    const camera = cameraFor(state, bound);
    const renderer = new Renderer(state, renderOptionsFor(this.style, this.options));
    renderer.deferRefinements = true;
    const t0 = now();
    renderer.render(camera, this.width, this.height);
    // a style's drawing can fail too: made before anything of the old scene is let go
    const picture = drawPicture(renderer, this.style, this.precision, this.pen, this.styles);
    if (this.pending) {
      cancelFrame(this.pending);
      this.pending = 0;
    }
    this.state = state;
    this.base = options.base ?? options.file;
    this.bound = bound;
    this.boundIndex = indexOf(state, bound);
    this.renderer?.release();
    this.renderer = renderer;
    this.camera = camera;
    this.transition = null;
    this.describe(options.file);
    const types = state.navigationInfo?.type ?? ['EXAMINE', 'ANY'];
    const first = (types.find((t) => (MODES as readonly string[]).includes(t)) as NavigationMode | undefined) ?? 'EXAMINE';
    this.setMode(this.options.navigation ?? first).catch((e: unknown) => this.report(e));
    this.show(() => picture, t0);
    const ink = picture?.layers ? picture.layers.stats.mapMs + picture.layers.stats.inkMs : 0;
    this.playback?.stop();
    this.playback = playback;
    playback.observe(camera, this.width, this.height);
    // an animated scene changes the page's copy of the scene: it is drawn here, not in a worker
    if (!playback.animated) this.workers.start(scene, state, renderer, renderer.frame.stats.computeMs + ink);
    if (this.options.autoplay !== false && !prefersReducedMotion(this.svg)) playback.play();
    this.motion.loaded(now() - t0, this.interactive && !this.workers.active);
    this.sourceText = text ?? null;
    this.parts.start(scene, base, reparse);
    this.images(state, base);
    return scene;
  }

  /** The scene flattened again (an inlined file arrived), drawn from the camera it has now. */
  private rebuild(scene: X3DScene): void {
    const state = new SceneState(scene, this.options);
    const base = SceneParts.base(this.base, this.svg.ownerDocument.baseURI);
    placeImages(state, base);
    // the inlined file's nodes and routes join the animation, which starts again with them
    const playing = this.playback && !this.playback.paused;
    this.playback?.stop();
    this.playback = this.animate(scene, state);
    if (playing) this.playback.play();
    const renderer = new Renderer(state, renderOptionsFor(this.style, this.options));
    renderer.deferRefinements = true;
    renderer.render(this.camera, this.width, this.height);
    // the Viewpoint bound stays bound, whatever number it has in the grown list
    const was = this.state?.viewpoints[this.boundIndex]?.node;
    this.state = state;
    this.renderer = renderer;
    const index = was ? state.viewpoints.findIndex((v) => v.node === was) : -1;
    this.boundIndex = index >= 0 ? index : indexOf(state, this.bound);
    if (typeof this.bound === 'number' && index >= 0) this.bound = index;
    const t0 = now();
    const picture = drawPicture(renderer, this.style, this.precision, this.pen, this.styles);
    this.show(() => picture, t0);
    if (!this.playback.animated) this.workers.start(scene, state, renderer, renderer.frame.stats.computeMs);
    this.images(state, base);
    this.options.onChange?.('inline');
  }

  /** Loads the scene's texture images (ui/images.ts), drawing again as each is settled. */
  private images(state: SceneState, base: string): void {
    loadImages(state, base, {
      current: (s) => s === this.state && !this.destroyed,
      warn: (message, image) => {
        const n = image.node;
        state.scene.warnings.push({ code: 'image-failed', message, node: n.nodeType, line: n.line, column: n.column });
        console.warn(`x3d-svg: ${message}`);
      },
      redraw: () => {
        this.renderer?.invalidate();
        this.requestRender();
      },
    });
  }

  /**
   * Switches navigation mode. WALK, FLY and LOOKAT load their code on first
   * use, so the promise settles when the mode is in effect.
   */
  async setMode(mode: NavigationMode): Promise<void> {
    checkMode(mode);
    const before = this.navMode;
    this.navMode = mode;
    // NONE leaves touch scrolling to the page
    if (this.interactive) this.svg.style.touchAction = mode === 'NONE' ? '' : 'none';
    if (mode === 'EXAMINE') this.handler = examine(this.host);
    else if (mode === 'NONE') this.handler = none;
    else {
      this.handler = none; // until the code is here
      let travel: NonNullable<typeof this.travel>;
      try {
        travel = this.travel ??= await loadTravel();
      } catch (e) {
        // the mode's code could not be loaded: back to the mode before, if it needs none
        if (this.navMode === mode) {
          this.navMode = before === 'NONE' ? 'NONE' : 'EXAMINE';
          this.handler = this.navMode === 'NONE' ? none : examine(this.host);
          this.options.onChange?.('mode');
        }
        throw e;
      }
      if (this.navMode !== mode) return; // switched again meanwhile
      this.handler = mode === 'WALK' ? travel.walkMode(this.host) : mode === 'FLY' ? travel.flyMode(this.host) : travel.lookAtMode(this.host);
    }
    if (mode !== before) this.options.onChange?.('mode');
  }

  /** Whether frames are computed in a worker (options.worker). */
  get inWorker(): boolean { return this.workers.active; }

  /** Time from the oldest camera change the last picture shows being asked for to the picture written, ms. */
  get latency(): number { return this.lastLatency; }

  /** Pictures written into the <svg> so far (new frames, not animation frames). */
  get framesShown(): number { return this.written; }

  /** Renders now if anything changed; returns whether the SVG was recomputed (with a worker: whether a frame was asked for). */
  render(): boolean {
    if (this.pending) {
      cancelFrame(this.pending);
      this.pending = 0;
    }
    const r = this.renderer;
    if (!r || !this.state) return false;
    const t0 = now();
    if (this.transition) this.stepTransition(t0);
    if (this.workers.active) {
      this.workers.request(this.camera, this.width, this.height, r.draft);
      if (this.transition) this.requestRender();
      return true;
    }
    if (!r.render(this.camera, this.width, this.height)) {
      if (this.transition) this.requestRender(); // a transition runs to its end even through frames that change nothing
      return false;
    }
    this.write(r, t0);
    return true;
  }

  /** Puts the renderer's frame (computed from t0 on), drawn in the style, into the <svg>. */
  private write(r: Renderer, t0: number): void {
    this.show(() => drawPicture(r, this.style, this.precision, this.pen, this.styles), t0);
  }

  /**
   * Puts a picture into the <svg> (`draw` makes it: null while the style's
   * code is not here yet, and it is drawn when it is, by styleReady).
   */
  private show(draw: () => Picture | null, t0: number): void {
    this.lastReported = '';
    const t1 = now();
    // a style's strokes and regions count as writing: they are made from the frame for the page
    const picture = draw();
    if (!picture) return;
    const frame = picture.frame, w = this.writer;
    // the file's Background, unless the page gives one
    const bound = this.options.background === undefined ? this.state!.backgroundColor() : undefined;
    const background = bound === undefined ? this.background : bound;
    frame.stats.attributesWritten = w.write(picture, this.precision, background, this.state!.title);
    if (w.elements !== null) frame.stats.elements = w.elements;
    this.links?.update(frame, this.state!.shapes);
    if (picture.layers) this.lastStyleStats = picture.layers.stats;
    frame.stats.writeMs = now() - t1;
    this.lastStats = frame.stats;
    const done = now();
    this.lastLatency = done - t0;
    // a worker's frames overlap (the next is computed while this one is written): their cost is the time between them
    const start = this.workers.active && this.lastWrite > 0 ? Math.max(this.lastWrite, t0) : t0;
    this.lastWrite = done;
    this.written++;
    this.motion.written(start);
    this.playback?.observe(this.camera, this.width, this.height);
    // shapes drawn unrefined because they were still changing: once this view holds, the next frame refines them
    if ((this.transition && !this.workers.active) || frame.stats.refinementsHeld > 0) this.requestRender();
  }

  /** Schedules one render on the next animation frame (several requests coalesce). */
  requestRender(): void {
    if (this.pending) return;
    this.pending = requestFrame(() => {
      this.pending = 0;
      try {
        this.render();
      } catch (e) {
        this.report(e);
      }
    });
  }

  /** Plays the scene's animation (it plays on load unless `autoplay` is false or the reader prefers reduced motion). */
  play(): void { this.playback?.play(); }
  pause(): void { this.playback?.pause(); }
  /** Whether the scene has an animation to play (TimeSensors and ROUTEs). */
  get animated(): boolean { return this.playback?.animation.animated ?? false; }
  /** Whether the animation is paused (true for a scene with nothing to play). */
  get paused(): boolean { return this.playback?.paused ?? true; }
  /** Seconds the scene's animation has played since it loaded; set a later time to run it on to there. */
  get time(): number { return this.playback?.time ?? 0; }
  set time(t: number) { if (this.playback && t > this.playback.time) this.playback.step(t - this.playback.time); }

  /** The event model of a scene, ticked at its load, drawing again whenever a tick changes the scene. */
  private animate(scene: X3DScene, state: SceneState): Playback {
    const v = this, doc = this.svg.ownerDocument;
    return playbackFor(scene, state, {
      get current() { return v.state === state; },
      get boundIndex() { return v.boundIndex; },
      get camera() { return v.camera; },
      setViewpoint: (i) => this.setViewpoint(i),
      changed: () => this.requestRender(),
      visible: () => doc.visibilityState !== 'hidden' && this.onScreen,
      warn: (message) => this.report(new Error(message)),
    });
  }

  resize(width: number, height: number): void {
    this.width = checkSize('width', width, this.width);
    this.height = checkSize('height', height, this.height);
    this.requestRender();
  }

  /** Binds a Viewpoint (index or description) and goes to it. */
  setViewpoint(viewpoint: number | string, options: MoveOptions = {}): void {
    if (!this.state) return;
    const to = cameraFor(this.state, viewpoint), was = this.state.viewpoints[this.boundIndex]?.node ?? null;
    this.bound = viewpoint;
    this.boundIndex = indexOf(this.state, viewpoint);
    this.playback?.rebound(was, this.state.viewpoints[this.boundIndex]?.node ?? null);
    this.travelTo(to, options.animate ?? true);
    this.options.onChange?.('viewpoint');
  }

  /** Binds the next (by = 1) or previous (by = −1) Viewpoint, wrapping round. */
  stepViewpoint(by: number): void {
    const n = this.state?.viewpoints.length ?? 0;
    if (n === 0) return;
    this.setViewpoint((((this.boundIndex < 0 ? 0 : this.boundIndex) + by) % n + n) % n);
  }

  /** Orbits about the centre of rotation by the given angles (radians). */
  orbit(yaw: number, pitch: number): void {
    this.transition = null;
    orbit(this.camera, this.camera.centerOfRotation, yaw, pitch);
    this.requestRender();
  }

  zoom(factor: number): void {
    this.transition = null;
    zoom(this.camera, this.camera.centerOfRotation, factor);
    this.requestRender();
  }

  /** Moves the camera by (dx, dy) pixels of the picture, measured at the centre of rotation. */
  pan(dx: number, dy: number): void {
    this.transition = null;
    const c = this.camera, p = c.position, o = c.centerOfRotation;
    const k = (2 * (Math.hypot(p[0]! - o[0]!, p[1]! - o[1]!, p[2]! - o[2]!) || 1) * Math.tan(c.fieldOfView / 2)) / Math.min(this.width, this.height);
    pan(c, -dx * k, dy * k);
    this.requestRender();
  }

  /** One of the fixed views, or 'reset' to go back to the bound Viewpoint. */
  view(name: ViewName | 'reset', options: MoveOptions = {}): void {
    if (!this.state) return;
    let to: Camera;
    if (name === 'reset') to = cameraFor(this.state, this.bound);
    else {
      to = this.camera.clone();
      standardView(to, to.centerOfRotation, name);
    }
    this.travelTo(to, options.animate ?? true);
  }

  /** Keeps the view direction and moves so the whole scene fills the picture; its centre becomes the centre of rotation. */
  fitAll(options: MoveOptions = {}): void {
    if (!this.state) return;
    const b = this.state.bounds();
    const to = this.camera.clone();
    fitSphere(to, b[0]!, b[1]!, b[2]!, b[3]!);
    this.travelTo(to, options.animate ?? true);
  }

  destroy(): void {
    this.destroyed = true;
    this.playback?.stop();
    this.stopFaces();
    this.renderer?.release();
    this.workers.destroy();
    if (this.pending) cancelFrame(this.pending);
    this.parts.stop();
    this.motion.stop();
    this.transition = null;
    for (const d of this.detach) d();
    this.writer.remove();
    this.links?.remove();
    this.desc.remove();
    for (const a of this.added) this.svg.removeAttribute(a);
    this.svg.style.touchAction = '';
    this.svg.style.cursor = '';
    if (this.ownsSvg) this.svg.remove();
  }

  private report(e: unknown): void {
    const error = e instanceof Error ? e : new Error(String(e));
    // a view past a limit fails frame after frame: say so once, until a frame succeeds again
    if (error.message === this.lastReported) return;
    this.lastReported = error.message;
    if (this.options.onError) this.options.onError(error);
    else console.error(error);
  }

  /** Moves to `to`: at once, or animated as NavigationInfo's transitionType and transitionTime say. */
  private travelTo(to: Camera, animate: boolean): void {
    this.transition = transitionFor(this.state?.navigationInfo ?? null, this.camera, to, animate);
    this.camera = this.transition ? this.camera.clone() : to;
    this.requestRender();
  }

  private stepTransition(t: number): void {
    const tr = this.transition!;
    if (tr.step(this.camera, t)) {
      this.transition = null;
      this.camera = tr.to;
      this.motion.settle();
    } else {
      this.motion.moved();
    }
  }

  /**
   * Follows the link of the shape seen at pixel (x, y), if it is an
   * Anchor's: a #Viewpoint link binds that Viewpoint (animated), any other
   * opens in the window its target names (this one by default). Returns
   * whether there was a link to follow.
   */
  private follow(x: number, y: number): boolean {
    const shown = this.workers.shown ?? this.renderer?.frame;
    const id = shown && this.state ? pickShape(shown, x, y) : -1;
    const anchor = id >= 0 ? this.state!.shapes[id]!.anchor : null;
    const link = anchor ? anchorLink(anchor) : null;
    if (!link) return false;
    this.followLink(link);
    return true;
  }

  /** Follows an Anchor's link: by a click on it, or Enter on it (ui/links.ts). */
  private followLink(link: AnchorLink): void {
    if (link.kind === 'viewpoint') {
      const vps = this.state!.viewpoints;
      const i = vps.findIndex((v) => v.node.DEF === link.name || v.node.description === link.name);
      if (i < 0) this.report(new Error(`the Anchor links to Viewpoint '${link.name}', which the scene does not have`));
      else this.setViewpoint(i);
      return;
    }
    const win = this.svg.ownerDocument.defaultView;
    const base = new URL(this.base ?? '', this.svg.ownerDocument.baseURI).href;
    if (win) win.open(new URL(link.href, base).href, link.target ?? '_self', 'noopener');
  }

  /** Names the picture for assistive technology: the WorldInfo title, its info, the Viewpoints, the keys. */
  private describe(file: string | undefined): void {
    const s = this.state!;
    this.svg.setAttribute('aria-label', s.title || file || 'X3D scene');
    this.desc.textContent = sceneDescription(s.worldInfo, this.viewpoints, this.interactive);
  }

  private toPicture(clientX: number, clientY: number, out: Float64Array): void {
    const r = this.svg.getBoundingClientRect();
    out[0] = r.width > 0 ? ((clientX - r.left) * this.width) / r.width : clientX - r.left;
    out[1] = r.height > 0 ? ((clientY - r.top) * this.height) / r.height : clientY - r.top;
  }
}

function indexOf(state: SceneState, viewpoint: number | string | undefined): number {
  if (typeof viewpoint === 'number') return viewpoint;
  if (typeof viewpoint === 'string') return state.viewpoints.findIndex((v) => v.node.description === viewpoint || v.node.DEF === viewpoint);
  return state.viewpoints[0]?.inlined === false ? 0 : -1;
}

