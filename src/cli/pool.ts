/**
 * Batch runs of the command: many files (`x3d-svg scenes/*.x3d -d out/`)
 * or many views of each (`--turntable N`), one frame per task. Nothing
 * passes between frames, so they are split the coarse way: whole frames
 * to threads — at -j 1 the command's own, with -j N, N worker threads
 * (worker.ts) — each taking the next frame when it finishes one, all
 * drawing with the same FrameRenderer (frame.ts). With workers the
 * command's own thread only hands out frames and writes pictures, so a
 * slow file holds up the one worker drawing it and nothing else: the
 * others go on taking frames.
 *
 * Each picture is written as it arrives, atomically (a temporary file
 * beside it, then a rename), so a failed or interrupted run leaves no
 * partial or truncated file. A frame that fails — a bad file, a worker
 * that dies — is reported against its file as it happens and the rest go
 * on. On a terminal a progress bar runs on standard error (the file being
 * drawn, the time left); either way one summary line ends the run.
 */

import { now } from '../base/clock.js';
import { existsSync } from 'node:fs';
import { basename } from 'node:path';
import { constants } from 'node:os';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { writeAtomic } from './files.js';
import { FrameRenderer, fileLabel, fileProblem, frameLabel, type FrameResult, type FrameSettings, type FrameTask } from './frame.js';

export interface BatchIO {
  stderr: (text: string) => void;
  /** Standard error is a terminal: draw the progress bar. */
  tty: boolean;
  /** Its width, so the bar never wraps. */
  columns: number;
  /** The bar is drawn again at most this often, in ms (default REDRAW_MS; 0: after every frame). */
  redrawMs?: number;
}

export interface Batch {
  tasks: FrameTask[];
  /** Where each task's picture goes, by task id. */
  outputs: string[];
  /** How many input files the tasks come from. */
  files: number;
  /** Threads to draw with: at 1 the command's own, else this many workers. */
  jobs: number;
  settings: FrameSettings;
  quiet: boolean;
}

/**
 * The worker script, beside this module in dist/. Run from the TypeScript
 * sources (as the tests do), this module uses the built one: Node cannot
 * start a worker from a .ts file.
 */
const WORKER = new URL(import.meta.url.endsWith('.ts') ? '../../dist/cli/worker.js' : './worker.js', import.meta.url);

/** Runs the batch; resolves to the exit code: 0 all written, 1 any failed, 128 + n when stopped by signal n. */
export async function runBatch(batch: Batch, io: BatchIO): Promise<number> {
  const report = new Report(batch, io);
  const stop: Stop = { signal: null, onStop: () => {} };
  const onSignal = (signal: NodeJS.Signals): void => {
    if (stop.signal) return;
    stop.signal = signal;
    stop.onStop();
  };
  process.on('SIGINT', onSignal);
  process.on('SIGTERM', onSignal);
  try {
    await draw(batch, report, stop);
  } finally {
    process.off('SIGINT', onSignal);
    process.off('SIGTERM', onSignal);
  }
  report.finish(stop.signal !== null);
  if (stop.signal) return 128 + (constants.signals[stop.signal] ?? 0);
  return report.failed > 0 ? 1 : 0;
}

interface Stop {
  signal: NodeJS.Signals | null;
  onStop: () => void;
}

/** The frames not yet handed out, in order; a frame a dead worker had not begun goes back to the front. */
class Queue {
  private next = 0;
  private readonly back: FrameTask[] = [];

  constructor(private readonly tasks: readonly FrameTask[], private readonly onTake: (task: FrameTask) => void) {}

  take(): FrameTask | null {
    const task = this.back.shift() ?? (this.next < this.tasks.length ? this.tasks[this.next++]! : null);
    if (task) this.onTake(task);
    return task;
  }

  /** The frame take() would give next, left in place. */
  peek(): FrameTask | null {
    return this.back[0] ?? this.tasks[this.next] ?? null;
  }

  putBack(tasks: readonly FrameTask[]): void {
    this.back.unshift(...tasks);
  }

  get empty(): boolean {
    return this.back.length === 0 && this.next >= this.tasks.length;
  }
}

const immediate = (): Promise<void> => new Promise((resolve) => setImmediate(resolve));

/**
 * At -j 1 this thread draws every frame, yielding between them to let a
 * signal stop the run. At -j N, N workers draw, each taking the next frame
 * from the queue as it finishes one, while this thread only hands frames
 * out and writes pictures; frames no worker is left to draw (none could
 * start, or the last died) are drawn here.
 */
async function draw(batch: Batch, report: Report, stop: Stop): Promise<void> {
  const queue = new Queue(batch.tasks, (task) => report.begin(task));
  report.upcoming = () => queue.peek();
  const pool = batch.jobs > 1 ? new Pool(batch, queue, report, stop) : null;
  if (pool) await pool.idle();
  if (!stop.signal && !queue.empty) {
    const renderer = new FrameRenderer(batch.settings);
    for (let task = queue.take(); task && !stop.signal; task = queue.take()) {
      report.accept(task, await renderer.render(task));
      await immediate();
    }
  }
  await pool?.close();
}

interface Slot {
  worker: Worker;
  /** The frames handed to it and not yet answered, oldest (the one it is drawing) first. */
  tasks: FrameTask[];
  /** It has said it is ready (its modules loaded). */
  ready: boolean;
  /** Retired or dead: its events no longer count. */
  gone: boolean;
}

/**
 * A worker holds one frame at a time: one queued behind a slow frame would
 * wait for it, while another worker could have drawn it. (This thread
 * draws nothing while there are workers, so it answers at once.)
 */
const DEPTH = 1;

/**
 * The worker threads. A worker that dies drawing a frame fails that frame
 * against its file, gives back the frames it had not begun, and is
 * replaced; one that dies before it is ready is not (the next would too),
 * and the frames go to the threads that are left.
 */
class Pool {
  private readonly slots = new Set<Slot>();
  private readonly ending: Promise<unknown>[] = [];
  /** Frames handed to workers and not yet answered. */
  private outstanding = 0;
  private wake: (() => void) | null = null;
  private startProblem = false;

  constructor(private readonly batch: Batch, private readonly queue: Queue, private readonly report: Report, private readonly stop: Stop) {
    for (let i = 0; i < batch.jobs; i++) this.spawn();
    stop.onStop = () => {
      for (const slot of [...this.slots]) this.retire(slot);
      this.outstanding = 0;
      this.settle();
    };
  }

  /** Resolves when no worker holds a frame and none can take more (the queue is empty, the run stopped, or no worker is left). */
  idle(): Promise<void> {
    return new Promise((resolve) => {
      this.wake = resolve;
      this.settle();
    });
  }

  /** Ends every worker. */
  async close(): Promise<void> {
    for (const slot of [...this.slots]) this.retire(slot);
    await Promise.all(this.ending);
  }

  private settle(): void {
    if (!this.wake || this.outstanding > 0) return;
    if (!this.queue.empty && !this.stop.signal && this.slots.size > 0) return;
    const wake = this.wake;
    this.wake = null;
    wake();
  }

  private spawn(): void {
    if (!existsSync(fileURLToPath(WORKER))) {
      this.cannotStart(`the worker script ${fileURLToPath(WORKER)} is missing (build with npm run build)`);
      return;
    }
    const slot: Slot = { worker: new Worker(WORKER, { workerData: this.batch.settings }), tasks: [], ready: false, gone: false };
    this.slots.add(slot);
    slot.worker.on('message', (message: FrameResult | { ready: true }) => {
      if (slot.gone) return;
      if ('ready' in message) {
        slot.ready = true;
        this.give(slot);
      } else {
        const task = slot.tasks.shift()!;
        this.outstanding--;
        this.give(slot);
        this.report.accept(task, message, true);
      }
      this.settle();
    });
    slot.worker.on('error', (e: Error) => this.died(slot, `the worker thread stopped: ${e.message}`));
    slot.worker.on('exit', (code) => this.died(slot, `the worker thread exited (code ${code})`));
  }

  /** Tops the worker up to DEPTH frames; one left with none is ended. */
  private give(slot: Slot): void {
    while (slot.tasks.length < DEPTH && !this.stop.signal) {
      const task = this.queue.take();
      if (!task) break;
      slot.tasks.push(task);
      this.outstanding++;
      slot.worker.postMessage(task);
    }
    if (slot.tasks.length === 0) this.retire(slot);
  }

  private retire(slot: Slot): void {
    if (slot.gone) return;
    slot.gone = true;
    this.slots.delete(slot);
    this.ending.push(slot.worker.terminate().catch(() => {}));
  }

  private died(slot: Slot, why: string): void {
    if (slot.gone) return;
    slot.gone = true;
    this.slots.delete(slot);
    const [task, ...rest] = slot.tasks;
    this.outstanding -= slot.tasks.length;
    this.queue.putBack(rest);
    if (task) this.report.accept(task, crashed(task, why));
    if (!slot.ready) this.cannotStart(why);
    else if (!this.queue.empty && !this.stop.signal) this.spawn();
    this.settle();
  }

  private cannotStart(why: string): void {
    if (this.startProblem) return;
    this.startProblem = true;
    this.report.print(`x3d-svg: a worker thread could not start (${why}); the frames are drawn without it`);
  }
}

/** The result of a frame whose worker died drawing it. */
function crashed(task: FrameTask, why: string): FrameResult {
  return { id: task.id, data: null, error: `${frameLabel(task)}: internal error: ${why}`, fileError: false, warnings: [], stats: [] };
}

const BAR = 20;
/** Least time between two drawings of the bar, ms. */
const REDRAW_MS = 100;
/** The fewest characters of a file name worth showing on the bar. */
const NAME_MIN = 8;

/** Counts, messages, outputs, the progress bar and the summary. */
class Report {
  done = 0;
  failed = 0;
  private written = 0;
  private byWorkers = 0;
  private readonly start = now();
  private drawnAt = -Infinity;
  /** The bar is on the screen (messages clear it first). */
  private shown = false;
  /** Files whose own error has been printed (each view of the file fails with it). */
  private readonly reported = new Set<string>();
  /** The frames being drawn, by id, the one handed out last at the end. */
  private readonly drawing = new Map<number, string>();
  /** The frame to be handed out next, if any. */
  upcoming: () => FrameTask | null = () => null;

  constructor(private readonly batch: Batch, private readonly io: BatchIO) {
    this.draw();
  }

  /** A frame is handed out to be drawn. */
  begin(task: FrameTask): void {
    this.drawing.delete(task.id);
    this.drawing.set(task.id, fileLabel(task.file));
  }

  /** The file on the bar: of the frame handed out last that is still being drawn, else of the next one. */
  private current(): string | null {
    let last: string | null = null;
    for (const file of this.drawing.values()) last = file;
    if (last !== null) return last;
    const next = this.upcoming();
    return next ? fileLabel(next.file) : null;
  }

  /** Takes one frame's result: prints its messages and writes its picture. */
  accept(task: FrameTask, r: FrameResult, byWorker = false): void {
    this.drawing.delete(task.id);
    if (!this.batch.quiet) for (const w of r.warnings) this.print(w);
    for (const s of r.stats) this.print(s);
    if (r.data !== null) {
      const out = this.batch.outputs[task.id]!;
      try {
        writeAtomic(out, r.data);
        this.written++;
        if (byWorker) this.byWorkers++;
      } catch (e) {
        this.failed++;
        this.print(`${out}: cannot write: ${fileProblem(e)}`);
      }
    } else {
      this.failed++;
      if (!r.fileError || !this.reported.has(task.file)) this.print(r.error ?? `${frameLabel(task)}: failed`);
      if (r.fileError) this.reported.add(task.file);
    }
    this.done++;
    this.draw();
  }

  /** Counts frames that were never drawn as failed. */
  skip(n: number): void {
    this.failed += n;
    this.done += n;
  }

  /** One line of standard error, above the bar. */
  print(line: string): void {
    this.clear();
    this.io.stderr(`${line}\n`);
  }

  /**
   * The last line: how many frames from how many files, how long, how fast,
   * on how many threads, then how many were drawn and written and how many
   * failed, e.g. `12 frames from 2 files in 1.52 s (5.3 frames/s, 2
   * threads, 9 by workers): 8 drawn; 4 failed`.
   */
  finish(interrupted: boolean): void {
    this.clear();
    const total = this.batch.tasks.length, s = (now() - this.start) / 1000;
    const frames = interrupted ? `${this.done} of ${total} frames` : plural(total, 'frame');
    // how many the workers drew: a short batch may be done before they are ready
    const threads = plural(this.batch.jobs, 'thread') + (this.batch.jobs > 1 ? `, ${this.byWorkers} by workers` : '');
    this.io.stderr(`${interrupted ? 'interrupted: ' : ''}${frames} from ${plural(this.batch.files, 'file')} in ${s.toFixed(2)} s `
      + `(${(this.written / Math.max(s, 1e-9)).toFixed(1)} frames/s, ${threads}): ${this.written} drawn`
      + `${this.failed > 0 ? `; ${this.failed} failed` : ''}\n`);
  }

  /**
   * The bar, in place on one line that never wraps: `[####....] 5/12
   * frames · 1 failed · 3.2 frames/s · 3 s left · scenes/golf.x3d`. The time
   * left is the frames to go at the mean time a frame has taken so far.
   * The name of the file being drawn is shortened from the left to fit;
   * on a narrow terminal the speed goes first, then the name, the time
   * left, the failures, and the bar shrinks.
   */
  private draw(): void {
    if (!this.io.tty) return;
    const t = now(), total = this.batch.tasks.length;
    if (this.shown && t - this.drawnAt < (this.io.redrawMs ?? REDRAW_MS) && this.done < total) return;
    this.drawnAt = t;
    const width = Math.max(this.io.columns - 1, 10);
    const count = `${this.done}/${total} frames`;
    // a narrow terminal gets a shorter bar, down to 5
    const bar = Math.max(5, Math.min(BAR, width - count.length - 3));
    const filled = total > 0 ? Math.round((bar * this.done) / total) : bar;
    const elapsed = (t - this.start) / 1000;
    const rate = this.written / Math.max(elapsed, 1e-9);
    const head = `[${'#'.repeat(filled)}${'.'.repeat(bar - filled)}] ${count}`;
    const failed = this.failed > 0 ? `${this.failed} failed` : null;
    const speed = this.done > 0 ? `${rate.toFixed(1)} frames/s` : null;
    const left = this.done > 0 && this.done < total ? `${duration((elapsed / this.done) * (total - this.done))} left` : null;
    const name = this.done < total ? this.current() : null;
    const parts = [head, failed, speed, left];
    const text = (): string => parts.filter((p) => p !== null).join(' · ');
    // the speed gives way to the file's name (its last part at least), then
    // the time left and the failures to the count, as the width asks
    if (name !== null && width - text().length - 3 < Math.min([...name].length, Math.max(NAME_MIN, [...basename(name)].length + 1))) parts[2] = null;
    for (const i of [2, 3, 1]) {
      if (text().length <= width) break;
      parts[i] = null;
    }
    let line = text();
    if (name !== null && width - line.length - 3 >= NAME_MIN) line += ` · ${shorten(name, width - line.length - 3)}`;
    this.io.stderr(`\r${line.slice(0, width)}\x1b[K`);
    this.shown = true;
  }

  private clear(): void {
    if (!this.shown) return;
    this.io.stderr('\r\x1b[K');
    this.shown = false;
  }
}

/** A name cut to `room` characters from the left, with an ellipsis in front: the file's own name shows longest. */
export function shorten(name: string, room: number): string {
  const chars = [...name];
  return chars.length <= room ? name : `…${chars.slice(chars.length - room + 1).join('')}`;
}

/** Seconds as the bar says them: `40 s`, `3 min 05 s`, `2 h 07 min`. */
export function duration(seconds: number): string {
  const s = Math.max(0, Math.ceil(seconds));
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${String(s % 60).padStart(2, '0')} s`;
  const m = Math.ceil(s / 60);
  return `${Math.floor(m / 60)} h ${String(m % 60).padStart(2, '0')} min`;
}

const plural = (n: number, word: string): string => `${n} ${word}${n === 1 ? '' : 's'}`;
