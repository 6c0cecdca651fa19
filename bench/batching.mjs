// What batching does to the live picture, in Debian's headless Chromium:
// each scene drawn by a Viewer (the DOM writer, polygons of one paint that
// may be painted in any order among themselves in one <path>; within the
// seam strips' reach, two polygons of one shape may be painted either way
// round: pipeline/batch.ts) and by renderToString (an element per polygon in
// draw order, but one <path> for a run that cannot overlap itself or a
// gradient patch), same size and camera, both screenshotted. The difference
// includes what drawing a batch as one path changes at anti-aliased edges. The elements
// each writes beside the difference between the two pictures: mean |ΔRGB|
// (0–255) over pixels either covers, and the share of those off by more
// than 20. Shipped defaults and flat shading.
//
//   node bench/batching.mjs [--write]       (after npm run build)
import { cpus } from 'node:os';
import { PNG } from 'pngjs';
import { openViewerPage } from './drag.mjs';
import { writeResults, writeSection } from './report.mjs';
import { blob, cad, lumpy, spheres } from './scenes.mjs';
import { readFileSync } from 'node:fs';

const W = 640, H = 480;
const SCENES = [
  { label: 'seed scene', text: readFileSync('scenes/seed.x3d', 'utf8') },
  { label: '78 spheres', text: spheres(78) },
  { label: 'lumpy mesh, 10k triangles', text: lumpy(10_000) },
  { label: 'smooth blob, 10k triangles', text: blob(10_000, true) },
  { label: 'CAD bracket, 10k triangles', text: cad(10_000) },
];
const MODES = [{ name: 'as shipped', options: {} }, { name: 'flat', options: { shading: 'flat' } }];

const { page, version, close } = await openViewerPage();
await page.evaluate(([w, h]) => {
  document.body.insertAdjacentHTML('beforeend', `<div id="string" style="width:${w}px;height:${h}px"></div>`);
}, [W, H]);
const decode = (buf) => PNG.sync.read(buf).data;

function compare(a, b) {
  let sum = 0, off = 0, union = 0;
  for (let i = 0; i < W * H; i++) {
    const ca = a[i * 4] > 8 || a[i * 4 + 1] > 8 || a[i * 4 + 2] > 8, cb = b[i * 4] > 8 || b[i * 4 + 1] > 8 || b[i * 4 + 2] > 8;
    if (!ca && !cb) continue;
    union++;
    const e = (Math.abs(a[i * 4] - b[i * 4]) + Math.abs(a[i * 4 + 1] - b[i * 4 + 1]) + Math.abs(a[i * 4 + 2] - b[i * 4 + 2])) / 3;
    sum += e;
    if (e > 20) off++;
  }
  return { mean: union ? sum / union : 0, off: union ? off / union : 0 };
}

const rows = [];
for (const scene of SCENES) {
  for (const mode of MODES) {
    const stats = await page.evaluate(async ([text, options, w, h]) => {
      const host = document.getElementById('host');
      host.replaceChildren();
      const v = new window.X3DSVG.Viewer(host, { width: w, height: h, adaptive: false, background: '#000', ...options });
      v.load(text);
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const svg = window.X3DSVG.renderToString(text, { width: w, height: h, background: '#000', ...options });
      document.getElementById('string').innerHTML = svg;
      // the document's polygon elements: one per polygon, but a run that cannot overlap itself or a patch is one <path>
      const s = { drawn: v.stats.drawn, elements: v.stats.elements, documentElements: (svg.match(/<(polygon|path)\b/g) ?? []).length };
      window.lastViewer = v;
      return s;
    }, [scene.text, mode.options, W, H]);
    const dom = decode(await page.locator('#host svg').screenshot());
    const string = decode(await page.locator('#string svg').screenshot());
    await page.evaluate(() => window.lastViewer.destroy());
    const d = compare(dom, string);
    rows.push({ scene: scene.label, mode: mode.name, ...stats, ...d });
    console.error(`${scene.label}, ${mode.name}: ${stats.elements} elements for ${stats.drawn} polygons, mean |Δ| ${d.mean.toFixed(2)}, off by > 20 ${(d.off * 100).toFixed(2)} %`);
  }
}
await close();

const lines = [
  `${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}; headless Chromium ${version}; ${W} × ${H}, the scene's first Viewpoint.`,
  'Live picture (a Viewer: batched paths) against the same frame as a document (renderToString: an element per polygon in draw order, one path per run that cannot overlap itself or per gradient patch), both in Chromium.',
  'Mean |ΔRGB| (0–255) over the pixels either picture covers; off by > 20: the share of those pixels off by more than 20.',
  '',
  '| scene | shading | polygons | elements, live | elements, document | mean |Δ| | off by > 20 |',
  '|---|---|---:|---:|---:|---:|---:|',
  ...rows.map((r) => `| ${r.scene} | ${r.mode} | ${r.drawn} | ${r.elements} | ${r.documentElements} | ${r.mean.toFixed(2)} | ${(r.off * 100).toFixed(2)} % |`),
];
const text = lines.join('\n');
console.log(text);
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'batching', text);
  writeResults('batching', { chromium: version, rows });
}
