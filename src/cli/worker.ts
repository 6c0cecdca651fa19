/**
 * A worker thread of the command's pool (pool.ts). It renders the
 * frames it is handed, one at a time, with the FrameRenderer the command's
 * own thread uses at -j 1, so a frame's bytes are the same from either.
 *
 * Protocol: workerData is the run's FrameSettings. The worker first says
 * `{ ready: true }` (its modules and the output format's converter loaded:
 * one that cannot start is told apart from a frame that kills it); then
 * each message in is a FrameTask,
 * answered in order by one message out, its FrameResult (a failed frame
 * is a result too). A thread that dies instead — an uncaught exception,
 * running out of memory — is seen by the pool, which fails the frame it
 * was drawing against its file, hands its other frames on, and starts
 * another worker.
 */

import { existsSync } from 'node:fs';
import { basename } from 'node:path';
import { parentPort, workerData } from 'node:worker_threads';
import { FrameRenderer, type FrameSettings, type FrameTask } from './frame.js';

const port = parentPort;
if (!port) throw new Error('cli/worker.js is the x3d-svg command\'s worker thread; run x3d-svg instead');

const renderer = new FrameRenderer(workerData as FrameSettings);
await renderer.ready();
const encoder = new TextEncoder();

/**
 * For the tests only: X3DSVG_WORKER_FAULT=crash:NAME (an uncaught
 * exception) or exit:NAME (the thread ends) when a frame of the file named
 * NAME comes in, to show that a worker that dies costs its frame and no
 * more; stall:NAME keeps the thread busy on it until the file named by
 * X3DSVG_WORKER_RELEASE exists, to show that a slow file holds up nothing else.
 */
const fault = /^(crash|exit|stall):(.+)$/.exec(process.env.X3DSVG_WORKER_FAULT ?? '');

/** Frames are answered in the order they came, each once the one before it is sent. */
let turn = Promise.resolve();
port.on('message', (task: FrameTask) => {
  turn = turn.then(() => answer(task));
});

async function answer(task: FrameTask): Promise<void> {
  if (fault && basename(task.file) === fault[2]) {
    if (fault[1] === 'exit') process.exit(3);
    if (fault[1] === 'stall') {
      const wait = new Int32Array(new SharedArrayBuffer(4));
      while (!existsSync(process.env.X3DSVG_WORKER_RELEASE ?? '')) Atomics.wait(wait, 0, 0, 20);
    } else {
      throw new Error(`fault injected for ${fault[2]}`);
    }
  }
  const result = await renderer.render(task);
  // The picture goes as bytes (an SVG as UTF-8), moved rather than copied:
  // the command's thread then only writes them, and stays free to hand out frames.
  const bytes = typeof result.data === 'string' ? encoder.encode(result.data) : result.data;
  if (bytes && bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength) {
    port!.postMessage({ ...result, data: bytes }, [bytes.buffer as ArrayBuffer]);
  } else {
    port!.postMessage({ ...result, data: bytes });
  }
}
port.postMessage({ ready: true });
