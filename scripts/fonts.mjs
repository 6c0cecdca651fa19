// Glyph data for Text, made at build time from the DejaVu fonts
// (dejavu-fonts-ttf, free licence: see its LICENSE) with opentype.js, so a
// page reads compact outlines and needs no font parser. One JSON file per
// face: Serif, Sans and Mono, each plain, bold, italic and bold italic;
// Latin (Basic, Latin-1, Extended-A), Greek and Cyrillic, with general
// punctuation and the euro sign.
//
// A glyph is [advance, outline]: its advance width and its contours in font
// units, as TrueType draws them (quadratic), one string of commands — M, L,
// Q and Z — whose numbers are integers relative to the last point.
//
//   node scripts/fonts.mjs OUT_DIR [--sizes]
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import opentype from 'opentype.js';
import { COVERED } from '../dist/x3d/text-check.js';

const require = createRequire(import.meta.url);
const TTF = join(require.resolve('dejavu-fonts-ttf/package.json'), '..', 'ttf');

export const FACES = {
  'serif-plain': 'DejaVuSerif.ttf', 'serif-bold': 'DejaVuSerif-Bold.ttf', 'serif-italic': 'DejaVuSerif-Italic.ttf', 'serif-bolditalic': 'DejaVuSerif-BoldItalic.ttf',
  'sans-plain': 'DejaVuSans.ttf', 'sans-bold': 'DejaVuSans-Bold.ttf', 'sans-italic': 'DejaVuSans-Oblique.ttf', 'sans-bolditalic': 'DejaVuSans-BoldOblique.ttf',
  'typewriter-plain': 'DejaVuSansMono.ttf', 'typewriter-bold': 'DejaVuSansMono-Bold.ttf', 'typewriter-italic': 'DejaVuSansMono-Oblique.ttf',
  'typewriter-bolditalic': 'DejaVuSansMono-BoldOblique.ttf',
};
const RANGES = COVERED;

function outline(path) {
  let s = '', x = 0, y = 0;
  const n = (v) => Math.round(v);
  for (const c of path.commands) {
    if (c.type === 'Z') { s += 'Z'; continue; }
    if (c.type === 'Q') {
      s += `Q${n(c.x1) - x} ${n(c.y1) - y} ${n(c.x) - n(c.x1)} ${n(c.y) - n(c.y1)}`;
    } else if (c.type === 'C') {
      // TrueType outlines have no cubic curves; a cubic is approximated by its quadratic through the mid control point
      const qx = n((3 * (c.x1 + c.x2) - x - c.x) / 4), qy = n((3 * (c.y1 + c.y2) - y - c.y) / 4);
      s += `Q${qx - x} ${qy - y} ${n(c.x) - qx} ${n(c.y) - qy}`;
    } else s += `${c.type}${n(c.x) - x} ${n(c.y) - y}`;
    x = n(c.x);
    y = n(c.y);
  }
  return s;
}

export function faceData(file) {
  const buf = readFileSync(join(TTF, file));
  const font = opentype.parse(buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength));
  const glyphs = {};
  for (const [a, b] of RANGES) {
    for (let cp = a; cp <= b; cp++) {
      const g = font.charToGlyph(String.fromCodePoint(cp));
      if (!g || g.index === 0) continue;
      // font units, y up, origin on the baseline
      glyphs[cp] = [Math.round(g.advanceWidth ?? 0), outline(g.getPath(0, 0, font.unitsPerEm))];
    }
  }
  // getPath flips y (screen space): undo it by negating at read time; ascender and descender in font units
  return { unitsPerEm: font.unitsPerEm, ascender: font.ascender, descender: font.descender, yDown: true, glyphs };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const out = process.argv[2];
  if (!out) { console.error('usage: node scripts/fonts.mjs OUT_DIR [--sizes]'); process.exit(2); }
  mkdirSync(out, { recursive: true });
  let raw = 0, zipped = 0, ttf = 0;
  for (const [name, file] of Object.entries(FACES)) {
    const text = JSON.stringify(faceData(file));
    writeFileSync(join(out, `${name}.json`), text);
    raw += text.length;
    zipped += gzipSync(text).length;
    const t = readFileSync(join(TTF, file));
    ttf += t.length;
  }
  if (process.argv.includes('--sizes')) {
    const parser = readFileSync(require.resolve('opentype.js/dist/opentype.min.js'));
    console.log(`glyph data, 12 faces: ${raw} bytes (${zipped} gzipped); at run time instead: opentype.js ${parser.length} bytes (${gzipSync(parser).length} gzipped) + the 12 TrueType files ${ttf} bytes`);
  }
}
