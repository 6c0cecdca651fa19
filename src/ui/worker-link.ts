/**
 * The Viewer's drawing workers (ViewerOptions.worker): whether to use them,
 * starting them with the scene, keeping them in step with edits made on the
 * page's copy, and asking them for frames. The pictures they send back go
 * to the Viewer to be written; if they cannot draw at all the Viewer draws
 * on the page again.
 */

import { facesReady, loadFonts } from '../text/load.js';
import { AUTO_WORKER_MS, type ResolvedViewer, type ViewerOptions } from '../options.js';
import { RemoteFrames, type RemoteStyled } from '../parallel/remote.js';
import type { Frame } from '../pipeline/frame.js';
import type { Renderer } from '../render.js';
import type { Camera } from '../scene/camera.js';
import type { SceneState } from '../scene/state.js';
import type { X3DScene } from '../x3d/graph.js';
import { objectGroups } from './groups.js';

export interface WorkerHost {
  /** A frame from the workers, asked for at `askedAt`, drawn at draft level `draft`. */
  frame(frame: Frame, styled: RemoteStyled | null, askedAt: number, draft: number): void;
  report(e: unknown): void;
  /** The workers cannot draw: the page must, from the camera it has now. */
  failed(): void;
}

export class WorkerLink {
  private remote: RemoteFrames | null = null;
  /** The scene as loaded, for the workers; the scene state's version they have. */
  private source: X3DScene | null = null;
  private state: SceneState | null = null;
  private stateVersion = -1;
  /** The draft level of the last worker frame shown. */
  shownDraft = 0;

  /** `options`: as given, for the workers' own Renderer; `settings`: the same resolved. */
  constructor(private readonly options: ViewerOptions, private readonly settings: ResolvedViewer, private readonly host: WorkerHost) {}

  /** Frames come from workers. */
  get active(): boolean {
    return this.remote !== null;
  }

  /** The last frame a worker sent that was shown, if any. */
  get shown(): Frame | null {
    return this.remote && this.remote.shown > 0 ? this.remote.frame : null;
  }

  /**
   * Frames come from workers from now on, if options.worker asks for them
   * (for 'auto': if a frame's `cost`, ms, is worth it); `renderer` has drawn
   * the first frame on the page (for object groups, its meshes are weighed).
   */
  start(scene: X3DScene, state: SceneState, renderer: Renderer, cost: number, fontsTried = false): void {
    this.destroy();
    this.source = scene;
    this.state = state;
    const mode = this.settings.worker;
    if (mode === false || (mode === 'auto' && cost < AUTO_WORKER_MS)) return;
    // the page reads the faces a scene's Text uses and hands them to the workers: they start once all are here
    // (once: a face that cannot be read leaves its Text undrawn, in a worker as on the page)
    if (!fontsTried && !facesReady(scene)) {
      void loadFonts(scene).then(() => { if (this.source === scene && !this.remote) this.start(scene, state, renderer, cost, true); });
      return;
    }
    if (typeof Worker !== 'function') {
      if (mode === true) this.host.report(new Error('Web Workers are not available here: frames are computed on the page'));
      return;
    }
    // lines are hidden by every polygon of the frame, so a scene with lines is drawn whole by one worker
    const lines = state.shapes.some((s) => s.kind === 'strokes');
    const groups = this.settings.style === 'shaded' && !lines ? this.settings.workers : 1;
    try {
      this.remote = new RemoteFrames(scene, this.options, this.settings.precision, {
        onFrame: (frame, styled, askedAt, _ms, draft) => {
          try {
            this.shownDraft = draft;
            // the page's texture images: their addresses are made and tried here (ui/images.ts)
            frame.textures = state.textures;
            this.host.frame(frame, styled, askedAt, draft);
          } catch (e) {
            this.host.report(e);
          }
        },
        onError: (e) => this.host.report(e),
        onFailed: (e) => {
          this.remote = null;
          this.host.report(e);
          this.host.failed();
        },
      }, groups, groups > 1 ? objectGroups(state.shapes, (id) => renderer.meshOf(id)?.faceCount ?? 1, groups) : null);
      this.stateVersion = state.version;
    } catch (e) {
      this.host.report(e); // a worker that cannot start: the page draws
    }
  }

  /** 'auto' weighs again once the style's code is here and its cost is known. */
  reconsider(renderer: Renderer, cost: number): void {
    if (this.settings.worker === 'auto' && this.source && this.state) this.start(this.source, this.state, renderer, cost);
  }

  /** Asks for the frame of this camera; edits made on the page's copy (setField) go to the workers first, as a new scene. */
  request(camera: Camera, width: number, height: number, draft: number): void {
    const state = this.state!;
    state.update();
    if (state.version !== this.stateVersion && this.source) {
      this.stateVersion = state.version;
      this.remote!.load(this.source);
    }
    this.remote!.request(camera, width, height, draft);
  }

  destroy(): void {
    this.remote?.destroy();
    this.remote = null;
  }
}
