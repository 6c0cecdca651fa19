// Parse speed of each encoding: MB/s of parseX3D (text → scene graph, every
// field checked) on one large mesh written four ways — XML read by
// fast-xml-parser and by DOMParser, ClassicVRML, VRML97, X3D JSON — and on
// the real files of ../shared/encodings. In Node (fast-xml-parser; no
// DOMParser there) and in Debian's headless Chromium (DOMParser; the page
// bundle has no fast-xml-parser), the ways taking turns in one run so a
// slow spell of the shared machine lands on all of them.
//
//   npm run bench:encodings [-- --write]
import { existsSync, readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { chromium } from 'playwright-core';
import { parseX3D } from '../dist/index.js';
import { CHROMIUM, FLAGS, serve } from '../test/helpers/browser-serve.mjs';
import { writeSection } from './report.mjs';

const WRITE = process.argv.includes('--write');
const TURNS = 7;

/** A closed mesh of about `triangles` triangles (bench/scenes.mjs's lumpy sphere), as numbers. */
function mesh(triangles) {
  const m = Math.round(Math.sqrt(triangles)), n = Math.round(triangles / (2 * m)) + 1;
  let seed = 12345;
  const rand = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);
  const points = [[0, 2, 0]];
  for (let i = 1; i < n; i++) {
    const phi = (Math.PI * i) / n;
    for (let j = 0; j < m; j++) {
      const th = (2 * Math.PI * j) / m, r = 2 * (0.85 + 0.3 * rand());
      points.push([r * Math.sin(phi) * Math.cos(th), r * Math.cos(phi), r * Math.sin(phi) * Math.sin(th)].map((v) => Number(v.toFixed(4))));
    }
  }
  points.push([0, -2, 0]);
  const at = (i, j) => 1 + (i - 1) * m + (j % m), bottom = 1 + (n - 1) * m, faces = [];
  for (let j = 0; j < m; j++) faces.push([0, at(1, j + 1), at(1, j)]);
  for (let i = 1; i < n - 1; i++) for (let j = 0; j < m; j++) faces.push([at(i, j), at(i, j + 1), at(i + 1, j + 1)], [at(i, j), at(i + 1, j + 1), at(i + 1, j)]);
  for (let j = 0; j < m; j++) faces.push([bottom, at(n - 1, j), at(n - 1, j + 1)]);
  return { points, faces };
}

function texts({ points, faces }) {
  const idx = faces.map((f) => `${f.join(' ')} -1`).join(' '), pts = points.map((p) => p.join(' ')).join(', ');
  const material = 'diffuseColor 0.7 0.6 0.4 specularColor 0.3 0.3 0.3';
  const body = `Shape { appearance Appearance { material Material { ${material} } }\n geometry IndexedFaceSet { creaseAngle 0.5 coordIndex [ ${idx} ]\n coord Coordinate { point [ ${pts} ] } } }\n`;
  return {
    xml: `<X3D profile="Interchange" version="3.3"><Scene><Shape><Appearance><Material diffuseColor="0.7 0.6 0.4" specularColor="0.3 0.3 0.3"/></Appearance>`
      + `<IndexedFaceSet creaseAngle="0.5" coordIndex="${idx}"><Coordinate point="${pts}"/></IndexedFaceSet></Shape></Scene></X3D>`,
    classic: `#X3D V3.3 utf8\nPROFILE Interchange\n${body}`,
    vrml97: `#VRML V2.0 utf8\n${body}`,
    json: JSON.stringify({ X3D: { '@profile': 'Interchange', '@version': '3.3', Scene: { '-children': [{ Shape: {
      '-appearance': { Appearance: { '-material': { Material: { '@diffuseColor': [0.7, 0.6, 0.4], '@specularColor': [0.3, 0.3, 0.3] } } } },
      '-geometry': { IndexedFaceSet: { '@creaseAngle': 0.5, '@coordIndex': faces.flatMap((f) => [...f, -1]), '-coord': { Coordinate: { '@point': points.flat() } } } },
    } }] } } }),
  };
}

const corpus = '../shared/encodings';
const real = [
  ['Bushes (x3d)', 'JSON_Bushes/Bushes.x3d'], ['Bushes (json)', 'JSON_Bushes/Bushes.json'],
  ['PA10 arm (wrl)', 'RealWorld_OpenHRP3_PA10_single/pa10_3.wrl'], ['RH2 wheel (wrl)', 'RealWorld_OpenHRP3_RH2_wheel/wheel.wrl'],
].filter(([, f]) => existsSync(`${corpus}/${f}`)).map(([name, f]) => [name, readFileSync(`${corpus}/${f}`, 'latin1')]);

const big = texts(mesh(200_000));
const cases = [
  ['mesh 200k (XML)', big.xml, 'xml'], ['mesh 200k (ClassicVRML)', big.classic, 'classic'], ['mesh 200k (VRML97)', big.vrml97, 'classic'],
  ['mesh 200k (JSON)', big.json, 'json'], ...real.map(([name, text]) => [name, text, /\(json\)/.test(name) ? 'json' : /\(wrl\)/.test(name) ? 'classic' : 'xml']),
];
const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[s.length >> 1]; };
const mb = (text) => Buffer.byteLength(text, 'latin1') / 1e6;

// Node: every case, turn by turn
const node = new Map(cases.map(([name]) => [name, []]));
for (let t = 0; t < TURNS; t++) {
  for (const [name, text] of cases) {
    const t0 = performance.now();
    parseX3D(text, { parser: 'xml' });
    node.get(name).push(mb(text) / ((performance.now() - t0) / 1000));
  }
}

// Chromium: the same texts through the page bundle (DOMParser for XML)
const site = await serve('.', { '/p.html': '<!doctype html><script src="/dist/x3d-svg.iife.js"></script>' });
const browser = await chromium.launch({ executablePath: CHROMIUM, args: FLAGS });
const page = await browser.newPage();
await page.goto(`${site.url}/p.html`);
const inPage = await page.evaluate(async ([list, turns]) => {
  const out = {};
  for (const [name] of list) out[name] = [];
  for (let t = 0; t < turns; t++) {
    for (const [name, text] of list) {
      const t0 = performance.now();
      window.X3DSVG.parseX3D(text, {});
      out[name].push(text.length / 1e6 / ((performance.now() - t0) / 1000));
    }
  }
  return out;
}, [cases.map(([n, t]) => [n, t]), TURNS]);
const version = browser.version();
await browser.close();
await site.close();

const rows = cases.map(([name, text]) => `| ${name} | ${mb(text).toFixed(2)} | ${median(node.get(name)).toFixed(1)} | ${median(inPage[name]).toFixed(1)} |`);
const body = [
  `${cpus()[0]?.model.split(' ').slice(0, 2).join(' ') ?? 'cpu'} × ${cpus().length}; Node ${process.versions.node}; headless Chromium ${version}.`,
  `parseX3D from text to the checked scene graph, median of ${TURNS} turns, the cases taking turns in one run. Node reads XML with fast-xml-parser; Chromium with DOMParser. The mesh: the lumpy sphere of 200k triangles (one IndexedFaceSet), the same numbers in each encoding. The real files are from ../shared/encodings.`,
  '',
  '| file | MB | Node MB/s | Chromium MB/s |',
  '|---|---:|---:|---:|',
  ...rows,
].join('\n');
console.log(body);
if (WRITE) writeSection('BENCHMARKS.md', 'encodings', body);
