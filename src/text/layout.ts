/**
 * Text layout (ISO/IEC 19775-1, 15.2.2 and 15.4.1): where each glyph of a
 * Text node's strings goes in the node's XY plane.
 *
 * - size is the em of the font in local units; lines (or, for vertical
 *   text, columns) are size × spacing apart;
 * - horizontal text runs along +X (−X when leftToRight is FALSE), lines go
 *   down (up when topToBottom is FALSE); vertical text runs down (up),
 *   columns go right (left), each character one em;
 * - justify: the major alignment along the line (FIRST and BEGIN: the line
 *   starts at 0, MIDDLE: centred on 0, END: ends at 0), the minor across
 *   the lines (FIRST: the first baseline at 0; BEGIN: the first line's top;
 *   MIDDLE: the block centred; END: the last line's bottom);
 * - length[i] > 0 stretches or squeezes line i to that length; a maxExtent
 *   shorter than the longest line squeezes every line by the same factor.
 */

import type { FontStyleNode, TextNode } from '../x3d/graph.js';
import type { FaceData } from './fonts.js';

/** One glyph placed: its code point, origin and scale (x, y per font unit). */
export interface Placed {
  readonly cp: number;
  readonly x: number;
  readonly y: number;
  readonly sx: number;
  readonly sy: number;
}

/** One line's baseline in local units, from where it starts to where it ends (in reading order), and its string. */
export interface Line {
  readonly text: string;
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
}

export interface Layout {
  readonly glyphs: Placed[];
  readonly lines: Line[];
  /** Code points the face has no glyph for (drawn as boxes). */
  readonly missing: number[];
  /** The text's extent in local units: min x, min y, max x, max y. */
  readonly box: [number, number, number, number];
}

type Align = 'FIRST' | 'BEGIN' | 'MIDDLE' | 'END';

function align(v: string | undefined, fallback: Align): Align {
  const u = (v ?? '').trim().toUpperCase();
  return u === 'FIRST' || u === 'BEGIN' || u === 'MIDDLE' || u === 'END' ? u : fallback;
}

/** The advance of a missing glyph's box, in ems. */
export const BOX_ADVANCE = 0.6;

export function layoutText(node: TextNode, face: FaceData): Layout {
  const fs: FontStyleNode | null = node.fontStyle;
  const size = fs?.size ?? 1, spacing = fs?.spacing ?? 1;
  const horizontal = fs?.horizontal ?? true, ltr = fs?.leftToRight ?? true, ttb = fs?.topToBottom ?? true;
  const major = align(fs?.justify[0], 'BEGIN'), minor = align(fs?.justify[1], 'FIRST');
  const k = size / face.unitsPerEm;
  const missing: number[] = [];
  // each line's code points and its natural length (along the line, local units)
  const lines = node.string.map((text) => {
    const cps = Array.from(text, (c) => c.codePointAt(0)!);
    let len = 0;
    for (const cp of cps) {
      const g = face.glyphs[cp];
      if (!g && cp !== 0x20 && !missing.includes(cp)) missing.push(cp);
      len += horizontal ? (g ? g[0] * k : BOX_ADVANCE * size) : size;
    }
    return { cps, len };
  });
  // the scale along each line: length, then maxExtent
  const scales = lines.map((l, i) => {
    const want = node.length[i] ?? 0;
    return want > 0 && l.len > 0 ? want / l.len : 1;
  });
  const longest = Math.max(0, ...lines.map((l, i) => l.len * scales[i]!));
  const squeeze = node.maxExtent > 0 && longest > node.maxExtent ? node.maxExtent / longest : 1;
  const glyphs: Placed[] = [];
  const placedLines: Line[] = [];
  const ascent = (face.ascender / face.unitsPerEm) * size, descent = (-face.descender / face.unitsPerEm) * size;
  const step = size * spacing, n = lines.length;
  // minor alignment: the offset of the first line's baseline (or column)
  const across = ttb ? -1 : 1; // lines go down (horizontal) — columns go right for vertical, handled below
  let first: number;
  if (horizontal) {
    const span = (n - 1) * step; // first baseline to last
    if (minor === 'FIRST') first = 0;
    else if (minor === 'BEGIN') first = ttb ? -ascent : descent;
    else if (minor === 'END') first = ttb ? span + descent : -span - ascent;
    else first = ttb ? (span + descent - ascent) / 2 : -(span + descent - ascent) / 2;
  } else {
    const span = (n - 1) * step;
    const dir = ltr ? 1 : -1;
    if (minor === 'FIRST' || minor === 'BEGIN') first = minor === 'BEGIN' ? dir * size / 2 : 0;
    else if (minor === 'END') first = -dir * (span + size / 2);
    else first = -dir * span / 2;
  }
  lines.forEach((line, i) => {
    const s = scales[i]! * squeeze, len = line.len * s;
    if (horizontal) {
      const y = first + across * i * step;
      // major: where the line starts, along its own direction
      let start = major === 'MIDDLE' ? -len / 2 : major === 'END' ? -len : 0;
      if (!ltr) start = -start;
      let x = start;
      placedLines.push({ text: node.string[i]!, x0: start, y0: y, x1: start + (ltr ? len : -len), y1: y });
      for (const cp of line.cps) {
        const g = face.glyphs[cp];
        const adv = (g ? g[0] * k : BOX_ADVANCE * size) * s;
        if (!ltr) x -= adv;
        glyphs.push({ cp, x, y, sx: k * s, sy: k });
        if (ltr) x += adv;
      }
    } else {
      const x = first + (ltr ? 1 : -1) * i * step;
      const down = ttb ? -1 : 1;
      let start = major === 'MIDDLE' ? len / 2 : major === 'END' ? len : 0;
      if (!ttb) start = -start;
      let y = start;
      placedLines.push({ text: node.string[i]!, x0: x, y0: start, x1: x, y1: start + down * len });
      for (const cp of line.cps) {
        const g = face.glyphs[cp];
        const adv = size * s, w = (g ? g[0] * k : BOX_ADVANCE * size);
        // each character in an em box, centred across the column, its baseline at the box's bottom
        const gy = ttb ? y - ascent * s : y;
        glyphs.push({ cp, x: x - w / 2, y: gy, sx: k, sy: k * s });
        y += down * adv;
      }
    }
  });
  // the extent, from each glyph's advance box
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const g of glyphs) {
    const adv = (face.glyphs[g.cp]?.[0] ?? BOX_ADVANCE * face.unitsPerEm) * g.sx;
    x0 = Math.min(x0, g.x); x1 = Math.max(x1, g.x + adv);
    y0 = Math.min(y0, g.y - descent * (g.sy / k)); y1 = Math.max(y1, g.y + ascent * (g.sy / k));
  }
  return { glyphs, lines: placedLines, missing, box: glyphs.length ? [x0, y0, x1, y1] : [0, 0, 0, 0] };
}
