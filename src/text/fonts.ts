/**
 * The fonts Text is drawn with: the DejaVu family (Serif, Sans, Mono, each
 * plain, bold, italic and bold italic), as glyph data made at build time
 * (scripts/fonts.mjs): a glyph is its advance and its outline in font
 * units, quadratic as TrueType draws it. A face is read once, when a scene
 * first needs it (./font-files.ts: from the package's files in Node, fetched
 * beside the script in a page), and kept here.
 *
 * FontStyle's family (15.4.1) names SERIF, SANS or TYPEWRITER, or a family
 * by name; a named family is mapped to the nearest of the three (Courier →
 * TYPEWRITER, Arial → SANS, Times → SERIF, …), and the first name that maps
 * wins. With none, SERIF.
 */

import type { FontStyleNode } from '../x3d/graph.js';

export { COVERED, covered } from '../x3d/text-check.js';

/** One face's glyph data, as scripts/fonts.mjs writes it. */
export interface FaceData {
  readonly unitsPerEm: number;
  readonly ascender: number;
  readonly descender: number;
  /** Outlines are written with y down (screen space): read them negated. */
  readonly yDown: boolean;
  /** Per code point: advance width and outline commands (M, L, Q, Z; integers relative to the last point). */
  readonly glyphs: Readonly<Record<string, readonly [number, string]>>;
}

export type Family = 'serif' | 'sans' | 'typewriter';
export type FaceStyle = 'plain' | 'bold' | 'italic' | 'bolditalic';

const NAMED: readonly [RegExp, Family][] = [
  [/mono|courier|typewriter|consol|menlo|fixed|code/i, 'typewriter'],
  [/sans|arial|helvetica|verdana|tahoma|geneva|trebuchet|gothic|calibri|segoe/i, 'sans'],
  [/serif|times|georgia|roman|garamond|palatino|book|cambria/i, 'serif'],
];

/** The family FontStyle's family list asks for: the first entry that names or maps to one of the three. */
export function familyOf(family: readonly string[]): Family {
  for (const name of family) {
    const n = name.trim().toUpperCase();
    if (n === 'SERIF') return 'serif';
    if (n === 'SANS') return 'sans';
    if (n === 'TYPEWRITER') return 'typewriter';
    for (const [re, f] of NAMED) if (re.test(name)) return f;
  }
  return 'serif';
}

export function faceStyleOf(style: string): FaceStyle {
  switch (style.trim().toUpperCase()) {
    case 'BOLD': return 'bold';
    case 'ITALIC': return 'italic';
    case 'BOLDITALIC': return 'bolditalic';
    default: return 'plain';
  }
}

/** The face a FontStyle (or none) draws with, as the glyph data's file name: 'sans-bold' … */
export function faceName(fs: FontStyleNode | null): string {
  return `${familyOf(fs?.family ?? ['SERIF'])}-${faceStyleOf(fs?.style ?? 'PLAIN')}`;
}

const faces = new Map<string, FaceData>();
const waiting = new Set<(name: string) => void>();

/** The face, if it has been read. */
export function faceOf(name: string): FaceData | null {
  return faces.get(name) ?? null;
}

/** Keeps a face's data (the loaders call this) and tells whoever waits for faces. */
export function addFace(name: string, data: FaceData): void {
  faces.set(name, data);
  for (const f of waiting) f(name);
}

/** Calls `f` with each face's name as it arrives; returns the call that stops it. */
export function onFace(f: (name: string) => void): () => void {
  waiting.add(f);
  return () => waiting.delete(f);
}

/**
 * The needFace of a page build: each face fetched once, from urlOf(name),
 * and kept when it arrives; returns whether the face is there now. A face
 * that cannot be fetched is said once on the console and not asked for
 * again (its Text stays undrawn).
 */
export function faceFetcher(urlOf: (name: string) => string): (name: string) => boolean {
  const asked = new Set<string>();
  return (name) => {
    if (faceOf(name)) return true;
    if (asked.has(name) || typeof fetch !== 'function') return false;
    asked.add(name);
    const url = urlOf(name);
    const failed = (why: string): void => console.warn(`x3d-svg: could not read the glyph data at ${url} (${why}); Text in that face is not drawn`);
    fetch(url).then(async (r) => { if (r.ok) addFace(name, (await r.json()) as FaceData); else failed(`HTTP ${r.status}`); })
      .catch((e: unknown) => failed(String(e)));
    return false;
  };
}
