/**
 * Starts a drawing worker. As an ES module the worker is this package's
 * parallel/worker.js, which bundlers recognise in this form and emit as a
 * chunk; the script-tag bundle swaps this file for iife/spawn.ts.
 */

export function spawnWorker(): Worker {
  return new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
}
