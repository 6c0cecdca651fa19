// SVG to PDF libraries compared for the command's --format pdf: each one's
// PDF of the same SVGs, rasterized by poppler's pdftoppm, against resvg's
// PNG of the SVG (the reference), as the mean colour error per pixel (0–255,
// the mean of |ΔR|, |ΔG|, |ΔB|), the same after a 3 × 3 box blur of both
// pictures (which forgives the two rasterizers' different anti-aliasing of
// 1 px lines, and keeps what is drawn wrong), and the share of pixels off by
// more than 32 in some channel. The SVGs cover what the renderer writes: shaded
// polygons filled with userSpaceOnUse <linearGradient>s (seed), <pattern>
// hatching over gradients (hatching), one path per visible area (regions),
// pen-and-ink strokes, transparent <text> labels (text), and a small SVG
// of what the renderer does not write today but a converter must not get
// wrong: gradientTransform, an objectBoundingBox gradient of three stops,
// an even-odd path with a hole, fill-opacity.
// Also counted, from the PDFs' content streams: axial shadings
// (/ShadingType 2), tiling patterns (/PatternType 1), fill operators (f, B
// and their kin) and shading fills (sh).
//
//   npm run build && node bench/pdf.mjs
//
// The command uses pdfkit + svg-to-pdfkit (optionalDependencies). The other
// candidate is not a dependency: install it anywhere and name the folder,
//
//   npm install --prefix /tmp/pdf-candidates jspdf@4.2.1 svg2pdf.js@2.8.1 jsdom@29.1.1
//   node bench/pdf.mjs --modules /tmp/pdf-candidates/node_modules
//
// (svg2pdf.js needs a DOM, here jsdom's). Without pdftoppm (Debian:
// poppler-utils) only the structural counts are printed.
//
// The choice, pdfkit 0.21.0 + svg-to-pdfkit 0.1.8: as close to resvg as
// jsPDF + svg2pdf.js or closer on every SVG here (on 2026-12-24, mean error
// 0.20 against 0.21 on seed's gradients, 4.30 against 4.59 on hatching,
// 0.64 against 0.76 on regions, 0.24 against 0.42 on gradientTransform,
// 7.70 against 7.68 on pen-and-ink, where poppler and resvg draw thin lines
// differently), the same shading and pattern objects, one fill per regions
// path; and no DOM, where svg2pdf.js needs jsdom in every thread and failed
// under it on the text labels (getBBox). pdfkit is kept up; svg-to-pdfkit
// has had no release since 2019, but is small, pure JavaScript, and pinned.
import { Resvg } from '@resvg/resvg-js';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { inflateSync } from 'node:zlib';
import { PNG } from 'pngjs';
import { renderToString } from '../dist/index.js';
import { pdfEncoder } from '../dist/cli/formats.js';

const W = 512, H = 512;
const at = process.argv.indexOf('--modules');
const MODULES = at > 0 ? process.argv[at + 1] : null;
/** A candidate's module: from --modules DIR when given, else as the project resolves it. */
const load = (name, file = '') => import(MODULES ? pathToFileURL(join(MODULES, name, file)).href : file ? `${name}/${file}` : name);

const SYNTHETIC = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}">
<rect width="${W}" height="${H}" fill="#ffffff"/>
<defs>
<linearGradient id="t" gradientUnits="userSpaceOnUse" x1="0" y1="0" x2="200" y2="0" gradientTransform="rotate(30 100 100) translate(20 0)"><stop offset="0" stop-color="#c02020"/><stop offset="1" stop-color="#2040c0"/></linearGradient>
<linearGradient id="b" x1="0" y1="0" x2="0" y2="1"><stop offset="0" stop-color="#ffd040"/><stop offset="0.5" stop-color="#20a040"/><stop offset="1" stop-color="#102060"/></linearGradient>
</defs>
<polygon points="20,20 240,40 200,230 30,200" fill="url(#t)"/>
<polygon points="280,30 490,30 490,230 280,230" fill="url(#b)"/>
<polygon points="30,280 230,280 230,490 30,490" fill="#4060a0"/>
<path d="M280 280L490 300L470 490L300 470ZM330 330L430 340L420 430L340 420Z" fill="#a04060" fill-rule="evenodd" fill-opacity="0.7"/>
</svg>`;

const svgOf = (file, options = {}) => renderToString(readFileSync(file, 'utf8'), { width: W, height: H, parser: 'xml', ...options });
const CASES = [
  ['seed, shaded (gradients)', () => svgOf('scenes/seed.x3d')],
  ['hatching (patterns)', () => svgOf('scenes/hatching.x3d')],
  ['seed, regions (paths)', () => svgOf('scenes/seed.x3d', { style: 'regions' })],
  ['golf, pen-and-ink', () => svgOf('scenes/golf.x3d', { style: 'pen-and-ink' })],
  ['text (hidden labels)', () => svgOf('scenes/text.x3d')],
  ['gradientTransform etc.', () => SYNTHETIC],
];

/** pdfkit + svg-to-pdfkit, exactly as the command writes it. */
async function pdfkit() {
  const encode = await pdfEncoder();
  return (svg) => encode(svg);
}

/** jsPDF + svg2pdf.js over a jsdom document. */
async function jspdf() {
  const { JSDOM, VirtualConsole } = await load('jsdom', MODULES ? 'lib/api.js' : '');
  const dom = new JSDOM('', { virtualConsole: new VirtualConsole() });
  for (const k of ['window', 'document', 'DOMParser', 'Node', 'Element', 'SVGElement', 'getComputedStyle', 'CSSStyleSheet', 'CSSStyleRule', 'XMLHttpRequest']) {
    if (!(k in globalThis)) globalThis[k] = k === 'window' ? dom.window : dom.window[k];
  }
  const { jsPDF } = await load('jspdf', MODULES ? 'dist/jspdf.node.min.js' : '');
  const { svg2pdf } = await load('svg2pdf.js', 'dist/svg2pdf.es.min.js');
  return async (svg) => {
    const el = new dom.window.DOMParser().parseFromString(svg, 'image/svg+xml').documentElement;
    const w = Number(el.getAttribute('width')) * 0.75, h = Number(el.getAttribute('height')) * 0.75;
    const doc = new jsPDF({ unit: 'pt', format: [w, h], orientation: w > h ? 'landscape' : 'portrait', compress: true });
    await svg2pdf(el, doc, { x: 0, y: 0, width: w, height: h });
    return new Uint8Array(doc.output('arraybuffer'));
  };
}

const CANDIDATES = [
  ['pdfkit 0.21.0 + svg-to-pdfkit 0.1.8', pdfkit],
  ['jspdf 4.2.1 + svg2pdf.js 2.8.1', jspdf],
];

/** The decoded content of every stream in a PDF, joined. */
function streams(pdf) {
  const text = Buffer.from(pdf).toString('latin1');
  let out = '';
  for (const m of text.matchAll(/<<((?:[^<>]|<<(?:[^<>]|<<[^<>]*>>)*>>)*)>>\s*stream\r?\n/g)) {
    const start = m.index + m[0].length, end = text.indexOf('endstream', start);
    const raw = Buffer.from(pdf.subarray(start, end));
    try {
      out += (/\/FlateDecode/.test(m[1]) ? inflateSync(raw) : raw).toString('latin1') + '\n';
    } catch { /* an image or font stream: skip */ }
  }
  return { dicts: text, content: out };
}

function counts(pdf) {
  const { dicts, content } = streams(pdf);
  const all = dicts + content;
  return {
    shadings: (all.match(/\/ShadingType 2\b/g) ?? []).length,
    patterns: (all.match(/\/PatternType 1\b/g) ?? []).length,
    fills: (content.match(/(?:^|\s)(?:f\*?|F|B\*?|b\*?)(?=\s)/g) ?? []).length,
    sh: (content.match(/(?:^|\s)sh(?=\s)/g) ?? []).length,
  };
}

const hasPdftoppm = (() => {
  try { execFileSync('pdftoppm', ['-v'], { stdio: 'ignore' }); return true; } catch { return false; }
})();

const work = mkdtempSync(join(tmpdir(), 'x3d-svg-pdf-'));

/** RGB of a PNG composited over white, as a Uint8Array of 3 bytes a pixel. */
function rgbOf(png) {
  const img = PNG.sync.read(Buffer.from(png));
  const out = new Uint8Array(img.width * img.height * 3);
  for (let i = 0, j = 0; i < img.data.length; i += 4, j += 3) {
    const a = img.data[i + 3] / 255;
    for (let c = 0; c < 3; c++) out[j + c] = Math.round(img.data[i + c] * a + 255 * (1 - a));
  }
  return { width: img.width, height: img.height, rgb: out };
}

function compare(ref, pdf) {
  const file = join(work, 'page.pdf');
  writeFileSync(file, pdf);
  // a page of W × 0.75 pt at 96 dpi is W pixels wide
  execFileSync('pdftoppm', ['-r', '96', '-png', '-singlefile', file, join(work, 'page')]);
  const got = rgbOf(readFileSync(join(work, 'page.png')));
  if (got.width !== ref.width || got.height !== ref.height) return { error: NaN, blurred: NaN, off: NaN };
  let sum = 0, off = 0;
  for (let i = 0; i < ref.rgb.length; i += 3) {
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(ref.rgb[i + c] - got.rgb[i + c]);
      sum += d;
      worst = Math.max(worst, d);
    }
    if (worst > 32) off++;
  }
  const pixels = ref.rgb.length / 3;
  const a = blur(ref), b = blur(got);
  let blurred = 0;
  for (let i = 0; i < a.length; i++) blurred += Math.abs(a[i] - b[i]);
  return { error: sum / (3 * pixels), blurred: blurred / (3 * pixels), off: off / pixels };
}

/** A 3 × 3 box blur (edges clamped), as floats. */
function blur({ width, height, rgb }) {
  const out = new Float32Array(rgb.length);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      for (let c = 0; c < 3; c++) {
        let s = 0;
        for (let dy = -1; dy <= 1; dy++) {
          for (let dx = -1; dx <= 1; dx++) {
            const yy = Math.min(height - 1, Math.max(0, y + dy)), xx = Math.min(width - 1, Math.max(0, x + dx));
            s += rgb[(yy * width + xx) * 3 + c];
          }
        }
        out[(y * width + x) * 3 + c] = s / 9;
      }
    }
  }
  return out;
}

const svgs = CASES.map(([name, make]) => [name, make()]);
const refs = svgs.map(([, svg]) => rgbOf(new Resvg(svg, { font: { loadSystemFonts: false }, logLevel: 'off' }).render().asPng()));

console.log(`${W}×${H} px; error: mean colour error per pixel (0–255) against resvg; blurred: the same after a 3 × 3 box blur; `
  + `off: pixels off by > 32; shadings, patterns, fills, sh: counts in the PDF; ms: conversion time (median of 3)${hasPdftoppm ? '' : '\n(pdftoppm not found: no raster comparison)'}\n`);
console.log(['candidate', 'SVG', 'error', 'blurred', 'off %', 'shadings', 'patterns', 'fills', 'sh', 'ms', 'KB'].join('\t'));
for (const [label, load] of CANDIDATES) {
  let convert;
  try {
    convert = await load();
  } catch (e) {
    console.log(`${label}\tnot installed (${e.message.split('\n')[0]})`);
    continue;
  }
  for (let k = 0; k < svgs.length; k++) {
    const [name, svg] = svgs[k];
    const times = [];
    let pdf;
    try {
      for (let i = 0; i < 3; i++) {
        const t = performance.now();
        pdf = await convert(svg);
        times.push(performance.now() - t);
      }
    } catch (e) {
      console.log(`${label}\t${name}\tfailed: ${String(e?.message ?? e).split('\n')[0]}`);
      continue;
    }
    const c = counts(pdf), r = hasPdftoppm ? compare(refs[k], pdf) : { error: NaN, blurred: NaN, off: NaN };
    const ms = times.sort((a, b) => a - b)[1];
    console.log([label, name, r.error.toFixed(2), r.blurred.toFixed(2), (100 * r.off).toFixed(2), c.shadings, c.patterns, c.fills, c.sh,
      ms.toFixed(0), (pdf.length / 1024).toFixed(0)].join('\t'));
  }
}
rmSync(work, { recursive: true, force: true });
