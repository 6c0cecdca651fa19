/**
 * The parser's check of a Text node: which of its characters the fonts
 * lack. The glyph data (scripts/fonts.mjs, text/) covers Latin (Basic,
 * Latin-1, Extended-A), Greek, Cyrillic, general punctuation and the euro
 * sign; any other character is drawn as a box, and named here.
 */

import type { X3DNode } from './graph.js';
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
