/**
 * parallel/spawn.ts for the script-tag bundle: the worker is dist/x3d-svg.worker.js,
 * beside x3d-svg.iife.js (found from where that script was loaded). A
 * worker must come from the page's own origin, so for a bundle served from
 * elsewhere (a CDN) the worker is a one-line script of the page's that
 * imports it — classic workers may import scripts from any origin.
 */

const HERE = typeof document !== 'undefined' && document.currentScript && 'src' in document.currentScript
  ? (document.currentScript as HTMLScriptElement).src : '';

export function spawnWorker(): Worker {
  const url = new URL('x3d-svg.worker.js', HERE || document.baseURI);
  if (url.origin === location.origin) return new Worker(url.href);
  // the worker's own location is then a blob: URL; it finds the scripts beside it (iife/lazy.ts) from this one
  const source = new Blob([`self.X3DSVGBase = ${JSON.stringify(url.href)}; importScripts(self.X3DSVGBase);`], { type: 'text/javascript' });
  return new Worker(URL.createObjectURL(source));
}
