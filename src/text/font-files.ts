/**
 * Reading glyph data in Node: the package's own files (dist/fonts/, written
 * at build time by scripts/fonts.mjs), read synchronously, never from the
 * network. The page build reads them with fetch instead
 * (./font-files.browser.ts).
 */

import { readFileSync } from 'node:fs';
import { URL as FileUrl, fileURLToPath } from 'node:url';
import { addFace, faceOf, type FaceData } from './fonts.js';

/** Where the glyph data is, from this module: dist/text/ → dist/fonts/ (and from src/text/ in the tests, the built copy). */
const PLACES = ['../fonts/', '../../dist/fonts/'];

/** Reads face `name` now if it is not read yet; returns whether it is there. */
export function needFace(name: string): boolean {
  if (faceOf(name)) return true;
  for (const place of PLACES) {
    try {
      // Node's own URL: a page-like global one (jsdom's) is not a path fs takes
      const data = JSON.parse(readFileSync(fileURLToPath(new FileUrl(`${place}${name}.json`, import.meta.url).href), 'utf8')) as FaceData;
      addFace(name, data);
      return true;
    } catch {
      // not at this place
    }
  }
  return false;
}
