/**
 * What is known of a Text node before its font is read: which of its
 * characters the fonts lack (the parser's check), a hull its letters stay
 * in, and what it counts for the limits. The glyph data (scripts/fonts.mjs,
 * text/) covers Latin (Basic, Latin-1, Extended-A), Greek, Cyrillic,
 * general punctuation and the euro sign; any other character is drawn as a
 * box, and named here.
 */

import type { TextNode, X3DNode } from './graph.js';
import type { NodeIssue } from './indices.js';

/** The code points the glyph data covers (scripts/fonts.mjs reads the same ranges). */
export const COVERED: readonly (readonly [number, number])[] = [
  [0x20, 0x7e], [0xa0, 0x17f], [0x370, 0x3ff], [0x400, 0x4ff], [0x2010, 0x2027], [0x2030, 0x203a], [0x20ac, 0x20ac],
];

export function covered(cp: number): boolean {
  for (const [a, b] of COVERED) if (cp >= a && cp <= b) return true;
  return false;
}

/** A Text's characters the fonts do not have (Latin, Greek and Cyrillic are there): each is drawn as a box. */
export const checkText = (n: X3DNode): NodeIssue[] => {
  if (n.nodeType !== 'Text') return [];
  const missing = new Set<string>();
  for (const line of n.string) for (const c of line) if (!covered(c.codePointAt(0)!)) missing.add(c);
  if (missing.size === 0) return [];
  const shown = [...missing].slice(0, 8).map((c) => `'${c}' (U+${c.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')})`).join(', ');
  return [{
    code: 'unsupported-field', field: 'string',
    message: `<Text>: ${missing.size} character${missing.size === 1 ? '' : 's'} the fonts do not have, drawn as boxes: ${shown}${missing.size > 8 ? ', …' : ''}`,
    count: missing.size,
  }];
};

/**
 * Points whose convex hull holds the Text's mesh however its face turns
 * out, known before the face is read: a box of 1.2 em per character (no
 * DejaVu advance is wider) by the lines' span and an em beyond, about the
 * origin, in the node's plane. The scene bounds and orders the Text by it.
 */
export function textHull(node: TextNode): Float64Array {
  const fs = node.fontStyle, size = fs?.size ?? 1, step = size * Math.max(1, fs?.spacing ?? 1);
  const longest = Math.max(0, ...node.string.map((t, i) => (node.length[i]! > 0 ? node.length[i]! : Array.from(t).length * 1.2 * size)));
  const along = (node.maxExtent > 0 ? Math.min(longest, node.maxExtent) : longest) + size;
  const across = node.string.length * step + 2 * size;
  const horizontal = fs?.horizontal ?? true;
  const w = horizontal ? along : across, h = horizontal ? across : along;
  if (node.string.length === 0) return new Float64Array(0);
  return new Float64Array([-w, -h, 0, w, -h, 0, w, h, 0, -w, h, 0]);
}

/** Triangles a Text is counted at for the limits before its face is read: 32 per character (a glyph at a middling size; the frame counts the real ones). */
export const declaredTextPolygons = (node: TextNode): number => 32 * node.string.reduce((n, t) => n + Array.from(t).length, 0);
