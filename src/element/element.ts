/**
 * `<x3d-svg src="scene.x3d">`: a custom element showing an X3D scene as a
 * live SVG, for pages that only add a script tag. It
 *
 *   - fetches `src` (relative to the page) or reads an inline `<X3D>` block
 *     it contains, or text given to its `source` property;
 *   - sizes itself from its width/height attributes or CSS, and follows
 *     resizes;
 *   - shows a light placeholder while loading, and a readable message in
 *     place of the scene when it cannot load or parse it (the last good
 *     picture stays when a later load fails); it never throws into the
 *     page, and says what happened with `load` and `error` events;
 *   - with the `toolbar` attribute, offers the fixed views, fit all, a
 *     Viewpoint menu, a navigation mode menu, Save SVG, Save PNG and Print
 *     (toolbar.ts, save.ts);
 *   - lists the keys in a panel on `?` (keys-panel.ts), toolbar or not.
 *
 * Its own children are fallback content: they show where the script does
 * not run, and are hidden once the element is upgraded.
 */

import { facesReady, loadFonts } from '../text/load.js';
import { LimitError } from '../limits.js';
import { OptionError, type NavigationMode, type TessellationOption, type ViewerOptions } from '../options.js';

import type { ImageOptions } from '../ui/export.js';
import { keysSentence } from '../ui/keys.js';
import { Viewer } from '../ui/viewer.js';
import type { X3DScene } from '../x3d/graph.js';
import { X3DParseError, parseX3D } from '../x3d/parse.js';
import { inlineX3DText } from './inline.js';
import { keysPanel, type KeysPanel } from './keys-panel.js';
import { baseName, download, pngScale, printSVG } from './save.js';
import { fetchScene, fileLabel, sourcesOf } from './sources.js';
import { STYLE } from './style.js';
import { fillToolbar, type ToolbarControls } from './toolbar.js';

const ATTRIBUTES = ['src', 'url', 'width', 'height', 'viewpoint', 'navigation', 'drawing', 'shading', 'visibility', 'tessellation', 'background', 'toolbar', 'adaptive', 'autoplay'] as const;
/** Attributes that change how the scene is drawn: a new one makes a new Viewer for the same scene. */
const DRAWING = new Set(['navigation', 'drawing', 'shading', 'visibility', 'tessellation', 'background', 'adaptive']);

export interface X3DSvgElement extends HTMLElement {
  /** The Viewer showing the scene (null until the first scene has loaded). */
  readonly viewer: Viewer | null;
  /** X3D text to show instead of `src` (set by the inline `<X3D>` upgrade too). */
  source: string | null;
  /** Warnings of the scene shown. */
  readonly warnings: X3DScene['warnings'];
  /** The last load or parse error, or null. */
  readonly error: Error | null;
  /** Settles when the current load has finished (shown or failed). */
  readonly ready: Promise<void>;
  /** The view shown, in its drawing style, as a standalone SVG document (throws before a scene is shown). */
  toSVG(): string;
  /** The view as an image: 'image/png' (the default), 'image/jpeg', 'image/webp' at `scale`, or 'image/svg+xml'. */
  toBlob(type?: string, options?: ImageOptions): Promise<Blob>;
  addEventListener<K extends keyof X3DSvgEventMap>(type: K, listener: (this: X3DSvgElement, ev: X3DSvgEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof X3DSvgEventMap>(type: K, listener: (this: X3DSvgElement, ev: X3DSvgEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;
}

/** The element's events: `load` once a scene's picture is up, `error` when one could not be shown (the last good picture stays). */
export interface X3DSvgEventMap extends Omit<HTMLElementEventMap, 'load' | 'error'> {
  load: CustomEvent<{ warnings: X3DScene['warnings'] }>;
  error: CustomEvent<{ error: Error }>;
}

/** Makes the element class; only called where the DOM exists. */
export function createElementClass(): CustomElementConstructor {
  class Element extends HTMLElement implements X3DSvgElement {
    static observedAttributes = ATTRIBUTES;
    private shadow: ShadowRoot | null = null;
    private stage!: HTMLDivElement;
    private status!: HTMLDivElement;
    private bar!: HTMLDivElement;
    private live!: HTMLDivElement;
    private current: Viewer | null = null;
    private scene: X3DScene | null = null;
    /** The text the scene was parsed from (the viewer parses it again once its EXTERNPROTO files arrive). */
    private sceneText: string | null = null;
    private text: string | null = null;
    private failure: Error | null = null;
    /** The file the scene shown was read from (of `src`, or the first of `url`'s that answered). */
    private readFrom: string | null = null;
    private loads = 0;
    private abort: AbortController | null = null;
    private observer: ResizeObserver | null = null;
    private settled: Promise<void> = Promise.resolve();
    /** Settles `ready` for the load under way; a newer load settles it too. */
    private settle: (() => void) | null = null;
    /** Waits for an inline <X3D> child the HTML parser has not reached yet. */
    private childWatch: MutationObserver | null = null;
    /** A viewer whose style code is on its way, to replace `current` once it draws; and that moment. */
    private waiting: Viewer | null = null;
    private drawn: Promise<void> | null = null;
    private controls: ToolbarControls | null = null;
    private keys!: KeysPanel;
    /** The status line shows a failed save or print (not a load's error). */
    private actionError = false;
    private saving = false;

    get viewer(): Viewer | null { return this.current; }
    get warnings(): X3DScene['warnings'] { return this.scene?.warnings ?? []; }
    get error(): Error | null { return this.failure; }
    get ready(): Promise<void> { return this.settled; }
    toSVG(): string {
      if (!this.current) throw new Error('No scene is shown yet: await the element\'s ready first');
      return this.current.toSVG();
    }
    toBlob(type?: string, options?: ImageOptions): Promise<Blob> {
      return this.current ? this.current.toBlob(type, options) : Promise.reject(new Error('No scene is shown yet: await the element\'s ready first'));
    }
    /** The scene's animation: play, pause, whether paused, and how long it has played (set a later time to run it on). */
    play(): void { this.current?.play(); this.controls?.sync(); }
    pause(): void { this.current?.pause(); this.controls?.sync(); }
    get paused(): boolean { return this.current?.paused ?? true; }
    get time(): number { return this.current?.time ?? 0; }
    set time(t: number) { if (this.current) this.current.time = t; }
    get source(): string | null { return this.text; }
    set source(text: string | null) {
      this.text = text;
      if (this.isConnected) this.reload();
    }

    connectedCallback(): void {
      if (!this.shadow) this.build();
      if (typeof ResizeObserver === 'function' && !this.observer) {
        this.observer = new ResizeObserver(() => this.fit());
        this.observer.observe(this.stage);
      }
      if (!this.current && !this.scene && !this.abort) this.reload();
    }

    disconnectedCallback(): void {
      this.observer?.disconnect();
      this.observer = null;
      this.childWatch?.disconnect();
      this.childWatch = null;
      // a fetch for an element no longer on the page is not needed
      if (this.abort) {
        this.abort.abort();
        this.abort = null;
        this.loads++;
        this.settle?.();
        this.settle = null;
      }
    }

    attributeChangedCallback(name: string, old: string | null, value: string | null): void {
      if (old === value || !this.shadow) {
        if (name === 'width' || name === 'height') this.sizeFromAttributes();
        return;
      }
      if (name === 'src' || name === 'url') this.reload();
      else if (name === 'width' || name === 'height') this.sizeFromAttributes();
      else if (name === 'toolbar') this.fillToolbar();
      else if (name === 'viewpoint') this.guard(() => this.current?.setViewpoint(viewpointOf(value) ?? 0));
      else if (DRAWING.has(name) && this.scene) {
        this.drawn = null;
        this.show(this.scene, this.label(), this.sceneText);
        // `ready` again waits for the picture in the new drawing style
        if (this.drawn) this.settled = this.drawn;
      }
    }

    private build(): void {
      const root = this.shadow = this.attachShadow({ mode: 'open' });
      const doc = this.ownerDocument;
      const style = doc.createElement('style');
      style.textContent = STYLE;
      this.stage = doc.createElement('div');
      this.stage.className = 'stage';
      this.stage.setAttribute('part', 'stage');
      this.status = doc.createElement('div');
      this.status.className = 'status';
      this.status.hidden = true;
      this.bar = doc.createElement('div');
      this.bar.className = 'toolbar';
      this.bar.setAttribute('part', 'toolbar');
      this.bar.setAttribute('role', 'toolbar');
      this.bar.hidden = true;
      this.live = doc.createElement('div');
      this.live.className = 'sr';
      this.live.setAttribute('aria-live', 'polite');
      this.keys = keysPanel(doc, 'keys', (open) => this.controls?.keys.setAttribute('aria-expanded', String(open)));
      this.keys.element.setAttribute('part', 'keys');
      // the toolbar sits above the picture, never over it; the picture (and the keys over it) get the rest
      const view = doc.createElement('div');
      view.className = 'view';
      view.append(this.stage, this.keys.element);
      const frame = doc.createElement('div');
      frame.className = 'frame';
      frame.append(this.bar, view);
      root.append(style, frame, this.status, this.live);
      // `?` on the picture lists the keys, Escape closes the list
      this.stage.addEventListener('keydown', (e) => {
        if (e.altKey || e.ctrlKey || e.metaKey || !this.current) return;
        if (e.key === '?') this.toggleKeys();
        else if (e.key === 'Escape' && this.keys.open) this.keys.hide();
        else return;
        e.preventDefault();
      });
      this.sizeFromAttributes();
    }

    /** width/height attributes (pixels) set the element's size unless CSS says otherwise. */
    private sizeFromAttributes(): void {
      for (const side of ['width', 'height'] as const) {
        const v = this.getAttribute(side);
        const px = v === null ? NaN : parseFloat(v);
        if (px > 0 && Number.isFinite(px)) this.style.setProperty(`--x3d-svg-${side}`, /%$/.test(v!.trim()) ? v!.trim() : `${px}px`);
        else this.style.removeProperty(`--x3d-svg-${side}`);
      }
    }

    private size(): [number, number] {
      const r = this.stage.getBoundingClientRect();
      return [Math.max(1, Math.round(r.width) || 400), Math.max(1, Math.round(r.height) || 300)];
    }

    private fit(): void {
      if (!this.current) return;
      const [w, h] = this.size();
      this.guard(() => this.current!.resize(w, h));
    }

    private label(): string {
      const urls = sourcesOf(this);
      if (this.text !== null || urls.length === 0) return 'inline X3D';
      return urls.length > 1 ? `${fileLabel(urls[0]!)} (or ${urls.length - 1} other${urls.length > 2 ? 's' : ''})` : fileLabel(urls[0]!);
    }

    /** Loads the scene from `source`, an inline <X3D> child, or `src`. Never throws. */
    private reload(): void {
      const id = ++this.loads;
      this.abort?.abort();
      this.abort = null;
      const urls = sourcesOf(this), src = urls.length > 0;
      const inline = this.text === null && !src ? Array.from(this.children).find((c) => c.localName === 'x3d') : undefined;
      const name = this.label();
      this.settle?.(); // the load this one replaces is over
      let done!: () => void;
      this.settled = new Promise((r) => { done = r; });
      this.settle = done;
      this.childWatch?.disconnect();
      this.childWatch = null;
      /** `from`: the file the text was read from (null: the element's own text). */
      const finish = (text: string | null, error: Error | null, from: string | null = null): void => {
        if (id !== this.loads) return; // a newer load took over (and settled `ready`)
        this.drawn = null;
        try {
          if (error) this.fail(error, name);
          else if (text !== null) this.parseAndShow(text, name, from);
        } finally {
          // a style whose code is still on its way: ready once its picture is up (or has failed)
          const over = (): void => {
            if (this.settle === done) this.settle = null;
            done();
          };
          void (this.drawn ?? Promise.resolve()).then(over, over);
        }
      };
      if (this.text !== null) return finish(this.text, null);
      if (!src && this.ownerDocument.readyState === 'loading') {
        // the element may be defined before the parser has read all of its block (a script
        // in <head>; the parser yields mid-page when the network or the machine is slow):
        // read the block once the whole page is parsed
        this.showStatus('Loading…', 'loading');
        this.ownerDocument.addEventListener('DOMContentLoaded', () => { if (id === this.loads) this.reload(); }, { once: true });
        return;
      }
      if (inline) {
        let text: string;
        try {
          text = inlineX3DText(inline);
        } catch (e) {
          return finish(null, e instanceof Error ? e : new Error(String(e)));
        }
        return finish(text, null);
      }
      if (!src) {
        if (typeof MutationObserver === 'function') {
          // a script may add the block later: look again when it comes
          this.childWatch = new MutationObserver(() => {
            if (Array.from(this.children).some((c) => c.localName === 'x3d')) this.reload();
          });
          this.childWatch.observe(this, { childList: true });
        }
        return finish(null, new Error('No scene: give the element a src (or url) attribute or an <X3D> block.'));
      }
      if (!this.current) this.showStatus(`Loading ${name}…`, 'loading');
      const abort = this.abort = typeof AbortController === 'function' ? new AbortController() : null;
      fetchScene(urls, name, this.ownerDocument.baseURI, abort).then((read) => finish(read.text, null, read.src), (e: unknown) => {
        if ((e as Error)?.name === 'AbortError') return;
        finish(null, e instanceof Error ? e : new Error(String(e)));
      });
    }

    private parseAndShow(text: string, name: string, from: string | null): void {
      const options = this.options();
      if (!options) return;
      let scene: X3DScene;
      try {
        // parse first, so a broken file leaves the last good picture and viewer alone
        scene = parseX3D(text, { file: name });
      } catch (e) {
        return this.fail(e, name);
      }
      // relative urls in the scene (Inlines, Anchors) and a saved picture's name are those of the file read
      this.readFrom = from;
      this.show(scene, name, text);
    }

    /** A new Viewer for the scene with the current attributes. */
    private show(scene: X3DScene, name: string, text: string | null): void {
      const options = this.options();
      if (!options) return;
      this.guard(() => {
        const [width, height] = this.size();
        const viewer = new Viewer(this.stage.ownerDocument.createElement('div'), {
          ...options, width, height, onError: (e) => this.fail(e, this.label()),
          onChange: (what) => { if (this.current === viewer) this.changed(what); },
        });
        const vp = viewpointOf(this.getAttribute('viewpoint'));
        const src = this.readFrom ?? undefined;
        viewer.load(scene, { file: name, ...(src ? { base: src } : {}), ...(vp !== undefined ? { viewpoint: vp } : {}), ...(text !== null ? { text } : {}) });
        const styled = options.style !== undefined && options.style !== 'shaded';
        if (styled || !facesReady(scene)) {
          // the style's code or a Text's face may still be on its way: the last picture stays until the new one is drawn whole
          this.waiting?.destroy();
          this.waiting = viewer;
          this.drawn = Promise.all([styled ? viewer.styleReady : null, loadFonts(scene)]).then(() => {
            if (this.waiting !== viewer) return;
            this.waiting = null;
            // drawn now with what arrived, rather than at the next animation frame, so the picture is whole at `load`
            this.guard(() => { viewer.render(); this.put(viewer, scene, name); });
          }, () => {
            // onError has shown why; the last good picture stays
            if (this.waiting === viewer) this.waiting = null;
            viewer.destroy();
          });
          return;
        }
        this.waiting?.destroy();
        this.waiting = null;
        this.put(viewer, scene, name);
      });
    }

    /** Puts the viewer's picture on the stage in place of the last one. */
    private put(viewer: Viewer, scene: X3DScene, name: string): void {
      this.current?.destroy();
      this.stage.replaceChildren(viewer.svg);
      this.current = viewer;
      this.sceneText = viewer.sourceText;
      this.scene = scene;
      this.failure = null;
      this.showStatus('', null);
      this.fillToolbar();
      this.keys.update(viewer.mode);
      // without a WorldInfo title, an aria-label the author gave the element names the picture
      const label = this.getAttribute('aria-label');
      if (!viewer.scene?.title && label) viewer.svg.setAttribute('aria-label', label);
      // here `?` lists the keys too: the description says so
      const desc = viewer.svg.querySelector('desc');
      if (desc?.textContent) desc.textContent = desc.textContent.replace(keysSentence(), keysSentence(true));
      if (scene.warnings.length) {
        const first = scene.warnings.slice(0, 3).map((w) => `${name}:${w.line}:${w.column}: ${w.message}`).join('\n');
        console.warn(`x3d-svg: ${scene.warnings.length} warning(s) in ${name}\n${first}${scene.warnings.length > 3 ? '\n…' : ''}`);
      }
      this.dispatchEvent(new CustomEvent('load', { detail: { warnings: scene.warnings } }));
    }

    /** The attributes as Viewer options; a bad value is reported like a bad file. */
    private options(): ViewerOptions | null {
      const o: ViewerOptions = {};
      const shading = this.getAttribute('shading'), visibility = this.getAttribute('visibility');
      const tessellation = this.getAttribute('tessellation'), background = this.getAttribute('background');
      const navigation = this.getAttribute('navigation'), adaptive = this.getAttribute('adaptive'), autoplay = this.getAttribute('autoplay');
      const drawing = this.getAttribute('drawing');
      try {
        if (drawing !== null) o.style = oneOf('drawing', drawing, ['shaded', 'regions', 'pen-and-ink'] as const);
        if (shading !== null) o.shading = oneOf('shading', shading, ['gouraud', 'flat'] as const);
        if (visibility !== null) o.visibility = oneOf('visibility', visibility, ['exact', 'painter'] as const);
        if (tessellation !== null) {
          o.tessellation = /^\d+$/.test(tessellation) ? { segments: Number(tessellation) } as TessellationOption
            : oneOf('tessellation', tessellation, ['auto', 'seed'] as const);
        }
        if (background !== null) o.background = background === 'none' ? null : background;
        if (navigation !== null) o.navigation = oneOf('navigation', navigation.toUpperCase(), ['EXAMINE', 'WALK', 'FLY', 'LOOKAT', 'NONE']) as NavigationMode;
        if (adaptive !== null) o.adaptive = adaptive !== 'false';
        if (autoplay !== null) o.autoplay = autoplay !== 'false';
      } catch (e) {
        this.fail(e, this.label());
        return null;
      }
      return o;
    }

    private fail(e: unknown, name: string): void {
      const error = e instanceof Error ? e : new Error(String(e));
      this.failure = error;
      let text: string;
      if (error instanceof X3DParseError) text = `line ${error.line}, column ${error.column}: ${error.reason}`;
      else if (error instanceof OptionError || error instanceof LimitError) text = error.message;
      else text = error.message;
      this.showStatus(text, 'error', `Could not show ${name}`);
      this.dispatchEvent(new CustomEvent('error', { detail: { error } }));
    }

    private showStatus(text: string, kind: 'loading' | 'error' | null, title?: string): void {
      const s = this.status;
      this.actionError = false;
      s.hidden = kind === null;
      s.className = `status${kind ? ' ' + kind : ''}${kind === 'error' && !this.current ? ' alone' : ''}`;
      s.setAttribute('role', kind === 'error' ? 'alert' : 'status');
      s.setAttribute('part', kind ? `status ${kind}` : 'status');
      s.replaceChildren();
      if (title) {
        const t = this.ownerDocument.createElement('strong');
        t.textContent = title;
        s.append(t);
      }
      s.append(text);
      this.setAttribute('aria-busy', String(kind === 'loading'));
    }

    private fillToolbar(): void {
      const bar = this.bar, v = this.current;
      bar.replaceChildren();
      this.controls = null;
      bar.hidden = !this.hasAttribute('toolbar') || !v;
      if (bar.hidden || !v) return;
      const keys = this.keys;
      this.controls = fillToolbar(bar, v, v.scene?.title || this.label(), {
        guard: (f) => { this.guard(f); },
        fail: (e) => this.fail(e, this.label()),
        save: (type) => { void this.save(type); },
        print: () => this.print(),
        toggleKeys: () => this.toggleKeys(),
        keysId: keys.element.id,
        get keysOpen() { return keys.open; },
      });
    }

    /** Opens the keys panel for the mode in use, or closes it. */
    private toggleKeys(): void {
      if (this.keys.open) this.keys.hide();
      else if (this.current) this.keys.show(this.current.mode, this.shadow!.activeElement ?? this.current.svg);
    }

    /** The name saved pictures get. */
    private fileName(): string {
      return baseName(this.readFrom ?? undefined);
    }

    /** Downloads the view as NAME.svg or NAME.png; a failure shows in the status line, and the picture stays. */
    private async save(type: 'svg' | 'png'): Promise<void> {
      if (!this.current || this.saving) return; // a second click while a PNG is drawn is the same save
      const name = `${this.fileName()}.${type}`;
      this.saving = true;
      try {
        const [w, h] = this.size();
        const blob = type === 'svg' ? new Blob([this.toSVG()], { type: 'image/svg+xml' })
          : await this.toBlob('image/png', { scale: pngScale(w, h, this.ownerDocument.defaultView?.devicePixelRatio) });
        download(this.shadow!, blob, name);
        this.actionDone();
      } catch (e) {
        this.actionFailed(`Could not save ${name}`, e);
      } finally {
        this.saving = false;
      }
    }

    /** Prints the picture alone, as vectors, on one page. */
    private print(): void {
      const failed = (e: unknown): void => this.actionFailed('Could not print the picture', e);
      try {
        printSVG(this.shadow!, this.toSVG(), this.current?.scene?.title || this.fileName(), failed);
        this.actionDone();
      } catch (e) {
        failed(e);
      }
    }

    private actionDone(): void {
      if (this.actionError) this.showStatus('', null);
    }

    private actionFailed(title: string, e: unknown): void {
      this.showStatus(e instanceof Error ? e.message : String(e), 'error', title);
      this.actionError = true;
    }

    /** The Viewpoint or mode changed (keys, menus, calls): the menus follow, and it is announced. */
    private changed(what: 'viewpoint' | 'mode' | 'inline'): void {
      const v = this.current;
      if (!v) return;
      // an inlined file arrived: the picture is drawn again already; its Viewpoints join the menu
      if (what === 'inline') {
        if (v.viewpoints.length !== (this.controls?.viewpoint?.options.length ?? 1)) this.fillToolbar();
        return;
      }
      if (what === 'viewpoint') {
        if (this.controls?.viewpoint && v.viewpoint >= 0) this.controls.viewpoint.value = String(v.viewpoint);
        this.live.textContent = `Viewpoint: ${v.viewpoints[v.viewpoint] ?? 'default view'}`;
      } else {
        if (this.controls?.mode) this.controls.mode.value = v.mode;
        this.keys.update(v.mode);
        this.live.textContent = `Navigation: ${v.mode.toLowerCase()}`;
      }
    }

    /** Runs `f`, showing anything it throws in place of throwing it into the page. */
    private guard<T>(f: () => T): T | undefined {
      try {
        return f();
      } catch (e) {
        this.fail(e, this.label());
        return undefined;
      }
    }
  }
  return Element;
}

function oneOf<T extends string>(name: string, value: string, allowed: readonly T[]): T {
  if (!(allowed as readonly string[]).includes(value)) throw new OptionError(`${name}="${value}" is not one of ${allowed.join(', ')}`);
  return value as T;
}

/** A viewpoint attribute: a number is an index, anything else a description or DEF. */
function viewpointOf(v: string | null): number | string | undefined {
  if (v === null || v === '') return undefined;
  return /^\d+$/.test(v) ? Number(v) : v;
}
