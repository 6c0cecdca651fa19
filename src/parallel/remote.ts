/**
 * The page's side of the drawing worker: asks for frames and hands back
 * the ones that come, in order.
 *
 * One request is out at a time. A camera change while it is out waits, and
 * a newer one replaces it (input coalesces to the newest camera); when a
 * frame comes back, the waiting request is sent before that frame is
 * written, so the worker computes the next frame while the page writes
 * this one — the pipeline of Bangay et al. A result older than one already
 * shown is dropped, so frames are never shown out of order, and each frame
 * is one camera's.
 *
 * With several workers (object groups: Bangay et al.'s parallel-rendering strategy of objects grouped by depth and composited painter-style), each
 * draws a share of the shapes for the same camera, and the frame is their
 * polygons merged back to front by centre depth (mergeFrames).
 */

import { readFaces } from '../text/load.js';
import { now } from '../base/clock.js';
import type { Layers } from '../style/picture.js';
import type { OutputOptions } from '../options.js';
import { Frame } from '../pipeline/frame.js';
import type { Camera } from '../scene/camera.js';
import type { X3DScene } from '../x3d/graph.js';
import { mergeFrames, unpackFrame, type FrameRequest, type FromWorker, type PackedFrame } from './protocol.js';
import { spawnWorker } from './spawn.js';

/** A layered style's drawing of a worker's frame. */
export type RemoteStyled = Layers;

export interface RemoteCallbacks {
  /** A frame to show; `askedAt` is when the oldest camera change it shows was asked for (performance.now()). */
  onFrame(frame: Frame, styled: RemoteStyled | null, askedAt: number, workMs: number, draft: number): void;
  /** A frame could not be made (a limit passed, say); the next may. */
  onError(error: Error): void;
  /** The workers cannot draw at all (the script did not load, the scene did not build): the page must. */
  onFailed?(error: Error): void;
}

export class RemoteFrames {
  private readonly workers: Worker[];
  private next = 1;
  private inFlight = 0;
  /** The draft level of the request out. */
  private inFlightDraft = 0;
  private lastShown = 0;
  private waiting: FrameRequest | null = null;
  private readonly askedAt = new Map<number, number>();
  /** The answers to the request out, one per worker. */
  private parts: (FromWorker | null)[];
  /** The last frame shown (its arrays are the ones that came back). */
  readonly frame = new Frame();
  /** Requests sent, results shown, and results dropped (older than one shown, or unchanged). */
  sent = 0;
  shown = 0;
  dropped = 0;

  private destroyed = false;
  private readonly data: OutputOptions;

  /**
   * `workers`: how many to start (more than one: object groups), or the
   * workers themselves; `groupOf`: for object groups, each shape's group.
   */
  constructor(scene: X3DScene, options: OutputOptions, private readonly precision: number, private readonly on: RemoteCallbacks,
    workers: number | Worker[] = 1, private readonly groupOf: Int32Array | null = null) {
    const n = typeof workers === 'number' ? workers : workers.length;
    if (!Number.isInteger(n) || n < 1) throw new RangeError(`workers must be a whole number of at least 1 (got ${String(n)})`);
    this.workers = typeof workers === 'number' ? Array.from({ length: n }, () => spawnWorker()) : workers;
    this.parts = this.workers.map(() => null);
    // only data crosses: the callbacks (and a DOMParser) stay here
    const { onError: _e, onChange: _c, DOMParser: _d, ...data } = options as OutputOptions & { onError?: unknown; onChange?: unknown; DOMParser?: unknown };
    this.data = data;
    this.workers.forEach((worker, index) => {
      worker.onmessage = (e: MessageEvent<FromWorker>) => this.receive(e.data, index);
      worker.onerror = (e: ErrorEvent) => {
        e.preventDefault?.();
        this.fail(new Error(`the drawing worker failed: ${e.message || 'its script could not be loaded'}`));
      };
    });
    try {
      this.load(scene);
    } catch (e) {
      this.destroy();
      throw e;
    }
  }

  /** Sends the scene (again, after an edit): the workers rebuild from it. */
  load(scene: X3DScene): void {
    const count = this.workers.length;
    this.workers.forEach((worker, index) => {
      worker.postMessage({
        type: 'load', scene, options: this.data, precision: this.precision, faces: readFaces(scene),
        ...(count > 1 ? { group: { index, count, of: this.groupOf } } : {}),
      });
    });
  }

  private fail(error: Error): void {
    if (this.destroyed) return;
    this.destroy();
    (this.on.onFailed ?? this.on.onError)(error);
  }

  /** Asks for the frame of this camera (the newest ask wins while one is out). */
  request(camera: Camera, width: number, height: number, draft: number): void {
    if (this.destroyed) return;
    const req: FrameRequest = { type: 'frame', id: this.next++, camera: camera.snapshot(new Float64Array(12)), width, height, draft };
    this.askedAt.set(req.id, now());
    if (this.inFlight) {
      if (this.waiting) {
        // the change it replaces was asked for first: the picture answers that one too
        this.askedAt.set(req.id, this.askedAt.get(this.waiting.id)!);
        this.askedAt.delete(this.waiting.id);
      }
      this.waiting = req;
      return;
    }
    this.send(req);
  }

  /** Whether a frame is on its way or waiting to be asked for. */
  get busy(): boolean {
    return this.inFlight !== 0 || this.waiting !== null;
  }

  destroy(): void {
    this.destroyed = true;
    for (const w of this.workers) {
      w.onmessage = null;
      w.onerror = null;
      w.terminate();
    }
    this.waiting = null;
    this.askedAt.clear();
  }

  private send(req: FrameRequest): void {
    this.inFlight = req.id;
    this.inFlightDraft = req.draft;
    this.sent++;
    this.parts.fill(null);
    for (const w of this.workers) w.postMessage(req);
  }

  private receive(m: FromWorker, index: number): void {
    if (this.destroyed || m.type === 'loaded') return;
    if (m.type === 'error' && m.id === 0) {
      this.fail(new Error(m.message)); // the scene did not build there
      return;
    }
    if (m.id !== this.inFlight) return;
    this.parts[index] = m;
    if (this.parts.some((p) => p === null)) return; // the other groups are still drawing
    const parts = this.parts.slice() as FromWorker[];
    const draft = this.inFlightDraft;
    this.inFlight = 0;
    // the pipeline: the next camera goes out before this frame is written
    if (this.waiting) {
      const w = this.waiting;
      this.waiting = null;
      this.send(w);
    }
    const asked = this.askedAt.get(m.id) ?? now();
    this.askedAt.delete(m.id);
    const failed = parts.find((p) => p.type === 'error');
    if (failed && failed.type === 'error') {
      const error = new Error(failed.message);
      error.name = failed.name;
      this.on.onError(error);
      return;
    }
    const frames = parts.map((p) => (p.type === 'frame' && p.changed ? p.frame : undefined));
    if (frames.some((f) => !f) || m.id <= this.lastShown) {
      this.dropped++;
      return;
    }
    this.lastShown = m.id;
    this.shown++;
    const first = parts[0] as Extract<FromWorker, { type: 'frame' }>;
    const frame = frames.length === 1 ? unpackFrame(frames[0]!, this.frame) : mergeFrames(frames as PackedFrame[], this.frame);
    const work = Math.max(...parts.map((p) => (p.type === 'frame' ? p.workMs : 0)));
    this.on.onFrame(frame, first.styled ?? null, asked, work, draft);
  }
}
