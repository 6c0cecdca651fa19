/**
 * text/font-files.ts for the script-tag bundle: glyph data is fetched from
 * fonts/ beside x3d-svg.iife.js (read while the bundle runs, as
 * document.currentScript is only set then; in the drawing worker, beside
 * the worker's script), once per face.
 */

import { addFace, faceOf, type FaceData } from '../text/fonts.js';

const HERE = typeof document !== 'undefined' && document.currentScript && 'src' in document.currentScript
  ? (document.currentScript as HTMLScriptElement).src : typeof location !== 'undefined' ? location.href : '';
const asked = new Set<string>();

/** Starts fetching face `name` if it is not read yet; returns whether it is there now. */
export function needFace(name: string): boolean {
  if (faceOf(name)) return true;
  if (asked.has(name) || typeof fetch !== 'function') return false;
  asked.add(name);
  const url = new URL(`fonts/${name}.json`, HERE || (typeof document !== 'undefined' ? document.baseURI : 'http://localhost/')).href;
  fetch(url).then((r) => (r.ok ? r.json() : null)).then((data: FaceData | null) => { if (data) addFace(name, data); })
    .catch(() => { asked.delete(name); });
  return false;
}
