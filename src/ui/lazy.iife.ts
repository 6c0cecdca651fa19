/**
 * lazy.ts for the script-tag bundle, which cannot split into chunks: the
 * travelling modes are a second small script, dist/x3d-svg.travel.js,
 * fetched from beside x3d-svg.iife.js the first time a page uses them.
 */

import type { TravelModule } from './lazy.js';

/** Where this bundle was loaded from: read while it runs, as document.currentScript is only set then. */
const HERE = typeof document !== 'undefined' && document.currentScript && 'src' in document.currentScript
  ? (document.currentScript as HTMLScriptElement).src : '';

let pending: Promise<TravelModule> | null = null;

export const loadTravel = (): Promise<TravelModule> => pending ??= new Promise<TravelModule>((resolve, reject) => {
  const g = globalThis as { X3DSVGTravel?: TravelModule };
  if (g.X3DSVGTravel) return resolve(g.X3DSVGTravel);
  const script = document.createElement('script');
  script.src = new URL('x3d-svg.travel.js', HERE || document.baseURI).href;
  script.async = true;
  script.onload = (): void => {
    if (g.X3DSVGTravel) resolve(g.X3DSVGTravel);
    else reject(new Error(`${script.src} did not define the navigation modes`));
  };
  script.onerror = (): void => {
    pending = null; // a later try may succeed
    reject(new Error(`could not load ${script.src}, which WALK, FLY and LOOKAT navigation need`));
  };
  document.head.append(script);
});
