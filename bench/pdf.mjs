// SVG to PDF libraries compared for the command's --format pdf: each one's
// PDF of the same SVGs, rasterized by poppler's pdftoppm, against resvg's
// PNG of the SVG (the reference), as the mean colour error per pixel (0–255,
// the mean of |ΔR|, |ΔG|, |ΔB|) and the share of pixels off by more than 32
// in some channel. The SVGs cover what the renderer writes: shaded
// polygons filled with userSpaceOnUse <linearGradient>s (seed), <pattern>
// hatching over gradients (hatching), one path per visible area (regions),
// pen-and-ink strokes, transparent <text> labels (text), and a small SVG
// of what the renderer does not write today but a converter must not get
// wrong: gradientTransform, objectBoundingBox gradients, a turned pattern.
// Also counted, from the PDFs' content streams: axial shadings
// (/ShadingType 2), tiling patterns (/PatternType 1), fill operators.
//
//   npm run build && node bench/pdf.mjs
//
// The command uses pdfkit + svg-to-pdfkit (an optionalDependency); to
// measure the other candidate too: npm install --no-save jspdf@4.2.1 svg2pdf.js@2.8.1
// (svg2pdf.js needs a DOM: jsdom, a devDependency). Without pdftoppm
// (Debian: poppler-utils) only the structural counts are printed.
import { Resvg } from '@resvg/resvg-js';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { inflateSync } from 'node:zlib';
import { PNG } from 'pngjs';
import { renderToString } from '../dist/index.js';
import { pdfEncoder } from '../dist/cli/formats.js';

const W = 512, H = 512;

const SYNTHETIC = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}">
<rect width="${W}" height="${H}" fill="#ffffff"/>
<defs>
<linearGradient id="t" gradientUnits="userSpaceOnUse" x1="0" y1="0" x2="200" y2="0" gradientTransform="rotate(30 100 100) translate(20 0)"><stop offset="0" stop-color="#c02020"/><stop offset="1" stop-color="#2040c0"/></linearGradient>
<linearGradient id="b" x1="0" y1="0" x2="0" y2="1"><stop offset="0" stop-color="#ffd040"/><stop offset="0.5" stop-color="#20a040"/><stop offset="1" stop-color="#102060"/></linearGradient>
<pattern id="p" patternUnits="userSpaceOnUse" width="8" height="8" patternTransform="rotate(45)"><path d="M0 4.5H8" fill="none" stroke="#000000" stroke-width="1"/></pattern>
</defs>
<polygon points="20,20 240,40 200,230 30,200" fill="url(#t)"/>
<polygon points="280,30 490,30 490,230 280,230" fill="url(#b)"/>
<polygon points="30,280 230,280 230,490 30,490" fill="#4060a0"/>
<polygon points="30,280 230,280 230,490 30,490" fill="url(#p)"/>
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
  const { JSDOM } = await import('jsdom');
  const dom = new JSDOM('');
  for (const k of ['window', 'document', 'DOMParser', 'Node', 'Element', 'SVGElement', 'getComputedStyle', 'CSSStyleSheet', 'CSSStyleRule', 'XMLHttpRequest']) {
    if (!(k in globalThis)) globalThis[k] = k === 'window' ? dom.window : dom.window[k];
  }
  const { jsPDF } = await import('jspdf');
  const { svg2pdf } = await import('svg2pdf.js/dist/svg2pdf.es.min.js');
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
  if (got.width !== ref.width || got.height !== ref.height) return { error: NaN, off: NaN, size: `${got.width}×${got.height}` };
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
  return { error: sum / (3 * pixels), off: off / pixels };
}

const svgs = CASES.map(([name, make]) => [name, make()]);
const refs = svgs.map(([, svg]) => rgbOf(new Resvg(svg, { font: { loadSystemFonts: false }, logLevel: 'off' }).render().asPng()));

console.log(`${W}×${H} px; error: mean colour error per pixel (0–255) against resvg; off: pixels off by > 32; ms: conversion time (median of 3)${hasPdftoppm ? '' : '\n(pdftoppm not found: no raster comparison)'}\n`);
console.log(['candidate', 'SVG', 'error', 'off %', 'shadings', 'patterns', 'fills', 'ms', 'KB'].join('\t'));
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
    for (let i = 0; i < 3; i++) {
      const t = performance.now();
      pdf = await convert(svg);
      times.push(performance.now() - t);
    }
    const c = counts(pdf), r = hasPdftoppm ? compare(refs[k], pdf) : { error: NaN, off: NaN };
    const ms = times.sort((a, b) => a - b)[1];
    console.log([label, name, r.error.toFixed(2), (100 * r.off).toFixed(2), c.shadings, c.patterns, c.fills, ms.toFixed(0), (pdf.length / 1024).toFixed(0)].join('\t'));
  }
}
rmSync(work, { recursive: true, force: true });
