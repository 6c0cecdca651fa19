/**
 * ui/lazy.ts for the script-tag bundle, which cannot split into chunks: the
 * travelling modes and the regions and pen-and-ink styles are scripts of
 * their own, dist/x3d-svg.travel.js and dist/x3d-svg.styles.js, fetched from
 * beside x3d-svg.iife.js the first time a page uses them. In the drawing
 * worker (no document) a script is read with importScripts, from beside
 * x3d-svg.worker.js.
 */

import type { StylesModule, TravelModule } from '../ui/lazy.js';

/** Where this bundle was loaded from: read while it runs, as document.currentScript is only set then. */
const HERE = typeof document !== 'undefined' && document.currentScript && 'src' in document.currentScript
  ? (document.currentScript as HTMLScriptElement).src : '';

/** Loads `file` from beside this bundle once and resolves to the global it defines. */
export function loader<T>(file: string, global: string, what: string): () => Promise<T> {
  let pending: Promise<T> | null = null;
  return () => pending ??= new Promise<T>((resolve, reject) => {
    const g = globalThis as Record<string, unknown>;
    if (g[global]) return resolve(g[global] as T);
    if (typeof document === 'undefined') {
      // a classic worker: read the script from beside the worker's own (a worker
      // started from a blob: URL is told where that is: iife/spawn.ts), after this
      // call has returned, so that a failure can be tried again later
      queueMicrotask(() => {
        try {
          const base = typeof g.X3DSVGBase === 'string' ? g.X3DSVGBase : location.href;
          (globalThis as unknown as { importScripts(url: string): void }).importScripts(new URL(file, base).href);
        } catch (e) {
          pending = null;
          reject(new Error(`could not load ${file}, which ${what} need (${String(e)})`));
          return;
        }
        if (g[global]) resolve(g[global] as T);
        else reject(new Error(`${file} did not define ${what}`));
      });
      return;
    }
    const script = document.createElement('script');
    script.src = new URL(file, HERE || document.baseURI).href;
    script.async = true;
    script.onload = (): void => {
      if (g[global]) resolve(g[global] as T);
      else reject(new Error(`${script.src} did not define ${what}`));
    };
    script.onerror = (): void => {
      pending = null; // a later try may succeed
      reject(new Error(`could not load ${script.src}, which ${what} need`));
    };
    document.head.append(script);
  });
}

export const loadTravel = loader<TravelModule>('x3d-svg.travel.js', 'X3DSVGTravel', 'WALK, FLY and LOOKAT navigation');
export const loadStyles = loader<StylesModule>('x3d-svg.styles.js', 'X3DSVGStyles', 'the regions and pen-and-ink styles');
