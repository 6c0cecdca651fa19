// The timing table in Debian's headless Chromium: builds on `npm run build:site`,
// opens dist-site/bench.html with the frame-rate limit off, and prints (or, with
// --write, puts into BENCHMARKS.md) what the page measured.
//
//   npm run bench:browser [-- --write] [-- --rows=label,label]
//   node bench/browser.mjs --report   (the section again from bench/results/browser.json, no browser)
//   node bench/browser.mjs --memory --write   (the heap measured again, the table's rows kept from the last run)
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { execFileSync } from 'node:child_process';
import { chromium } from 'playwright-core';
import { CHROMIUM, FLAGS, UNTHROTTLED, serve } from '../test/helpers/browser-serve.mjs';
import { writeResults, writeSection } from './report.mjs';

const ARGS = [
  ...FLAGS, ...UNTHROTTLED,
  // heap figures: precise memory info and a callable gc() for the page's own fallback
  '--enable-precise-memory-info', '--js-flags=--expose-gc',
];

const REPORT = process.argv.includes('--report'), MEMORY = process.argv.includes('--memory');
const { rows, memory, version } = REPORT ? reported() : await measured();

/** The figures of the last run with --write. */
function reported() {
  const r = JSON.parse(readFileSync('bench/results/browser.json', 'utf8'));
  return { rows: r.rows, memory: r.memory, version: r.chromium };
}

/** The figures measured now, in headless Chromium. */
async function measured() {
  const site = await serve('dist-site');
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS });
  const version = browser.version();
  const page = await browser.newPage({ viewport: { width: 1000, height: 900 } });
  page.on('pageerror', (e) => { console.error(String(e)); process.exitCode = 1; });
  page.on('console', (m) => { if (m.text().startsWith('bench: ')) console.error(m.text()); });
  const only = process.argv.find((a) => a.startsWith('--rows='));

  // JS heap after 10 and after 1000 camera changes, read through the DevTools
  // protocol after a full garbage collection (the page's own figure is coarse).
  await page.goto(`${site.url}/bench.html`);
  const cdp = await page.context().newCDPSession(page);
  const heapNow = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    return (await cdp.send('Runtime.getHeapUsage')).usedSize;
  };
  await page.evaluate(() => { window.__step = window.__heapRunner(); });
  await page.evaluate(() => window.__step(10));
  const after10 = await heapNow();
  await page.evaluate(() => window.__step(990));
  const after1000 = await heapNow();
  await page.evaluate(() => window.__step(9000));
  const after10000 = await heapNow();
  const memory = { after10, after1000, after10000 };
  if (MEMORY) {
    await browser.close();
    await site.close();
    return { ...reported(), memory: { ...memory, apart: true }, version };
  }

  await page.goto(`${site.url}/bench.html?auto&noheap${only ? `&rows=${only.slice(7)}` : ''}`);
  await page.waitForFunction(() => window.__results, null, { timeout: 80 * 60_000, polling: 1000 });
  const { rows } = await page.evaluate(() => window.__results);
  await browser.close();
  await site.close();
  return { rows, memory, version };
}

const f = (x) => x.toFixed(2);
/** A ratio turn by turn: median (quartiles). */
const q = (r) => `${f(r.median)} (${f(r.low)}–${f(r.high)})`;
const lines = [
  `${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}; headless Chromium ${version} (software rendering, frame-rate limit off); 640 × 480.`,
  'Per camera change along a scripted orbit, each frame waiting for the next animation frame (so style, layout and paint count). The four ways take turns of one orbit each, side by side in one run (forward, then backward: x3d-svg, the floor, three.js, as shipped, then the reverse), after a warm-up turn each: 30 turns per way of a 30-frame orbit up to 1k polygons, 11 of 20 frames at 10k, 5 of 10 at 50k, 4 of 8 at 100k. Frame and DOM times are medians over turns of each turn\'s mean; a ratio is the median of the two ways\' ratios turn by turn, with the quartiles in brackets, so that a slow spell of the machine lands on both sides of it. x3d-svg is timed flat-shaded without seam overlap — the same picture as three.js SVGRenderer and the raw-DOM floor draw — and once more as shipped (Gouraud gradients, seam overlap: last two columns). x3d-svg draws the polygons of one fill that may be painted in any order among themselves as one `<path>` (`src/pipeline/batch.ts`): the elements column counts them; three.js and the floor draw an element per polygon. Compute and DOM are x3d-svg\'s own split of its flat frame; the floor\'s DOM is its own JavaScript (comparing and setting the precomputed attribute texts).',
  'x3d-svg uses the rows\' own tessellation and exact visibility (its default); three.js SVGRenderer (precision 1 decimal as ours, its default 0.5 px overdraw) gets the same meshes as triangles and the same camera path; the raw-DOM floor writes the same precomputed polygon texts, one `<polygon>` each, and only those that changed: the floor for any renderer that draws an element per polygon.',
  'Scenes: the timing table\'s own (cone, spheres-NN); 1k–100k, grids of 8 to 782 identical spheres; then meshes as users bring them (bench/scenes.mjs): lumpy N, a closed IndexedFaceSet of about N triangles whose every vertex has its own radius (±15 %) and every face its own normal; blob N, a smooth closed mesh of broad lumps with one normal per vertex; cad 10k, an L-bracket of coplanar triangles of one colour; bushes, a modelled scene of four IndexedFaceSets from the Web3D examples (bench/models/bushes.x3d).',
  '',
  '| scene | polygons (drawn) | x3d-svg elements | seed 2003 ms | x3d-svg compute ms | DOM ms | frame ms | three.js triangles (drawn) | three.js frame ms | raw-DOM floor: DOM ms | frame ms | three.js ÷ x3d-svg | x3d-svg ÷ floor | as shipped: drawn (elements) | as shipped: frame ms |',
  '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
  ...rows.map((r) => `| ${r.label} | ${r.polygons} (${r.drawn}) | ${r.elements} | ${r.seedMs} | ${f(r.compute)} | ${f(r.dom)} | ${f(r.frame)} | ${r.threeTriangles}${r.threeDrawn === undefined ? '' : ` (${r.threeDrawn})`} | ${f(r.threeFrame)} | ${f(r.floorDom)} | ${f(r.floorFrame)} | ${q(r.threeRatio)} | ${q(r.floorRatio)} | ${r.shippedDrawn} (${r.shippedElements}) | ${f(r.shippedFrame)} |`),
  '',
  `JS heap, each after a full garbage collection (DevTools protocol), along an orbit of the seed scene: ${memory.after10} bytes after 10 camera changes, ${memory.after1000} after 1000, ${memory.after10000} after 10,000${memory.apart ? ' (measured in a run of its own, `node bench/browser.mjs --memory`)' : ''}.`,
];
const text = lines.join('\n');
console.log(text);
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'browser', text);
  if (!REPORT) writeResults('browser', { chromium: version, rows, memory });
}
