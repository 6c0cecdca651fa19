/**
 * text/font-files.ts for the script-tag bundle: glyph data is fetched from
 * fonts/ beside x3d-svg.iife.js (read while the bundle runs, as
 * document.currentScript is only set then; in the drawing worker, beside
 * the worker's script), once per face.
 */

import { faceFetcher } from '../text/fonts.js';

const HERE = typeof document !== 'undefined' && document.currentScript && 'src' in document.currentScript
  ? (document.currentScript as HTMLScriptElement).src : typeof location !== 'undefined' ? location.href : '';

/** Starts fetching face `name` if it is not read yet; returns whether it is there now. */
export const needFace = faceFetcher((name) =>
  new URL(`fonts/${name}.json`, HERE || (typeof document !== 'undefined' ? document.baseURI : 'http://localhost/')).href);
