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
  const source = new Blob([`importScripts(${JSON.stringify(url.href)});`], { type: 'text/javascript' });
  return new Worker(URL.createObjectURL(source));
}
