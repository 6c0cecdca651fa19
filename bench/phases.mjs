// Where a frame's time goes, phase by phase: a DevTools timeline trace of the
// benchmark page (bench.html) in Debian's headless Chromium, one row, its four
// ways taking turns as in `npm run bench:browser`. Per way, the milliseconds
// per frame the page's main thread spent running JavaScript, recalculating
// style, laying out, painting, layerizing, and the raster threads' work.
// Figures of one run on a shared machine: compare the ways with each other.
//
//   npm run bench:phases [-- --row 10k --turns 3 --write]
import { readFileSync, rmSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { cpus } from 'node:os';
import { CHROMIUM, FLAGS, UNTHROTTLED, serve } from '../test/helpers/browser-serve.mjs';
import { writeSection } from './report.mjs';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const row = arg('row', '10k'), turns = Number(arg('turns', '3'));
const trace = '/tmp/x3d-svg-phases.json';

const site = await serve('dist-site');
const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...FLAGS, ...UNTHROTTLED] });
const page = await browser.newPage({ viewport: { width: 1000, height: 900 } });
await browser.startTracing(page, { categories: ['devtools.timeline', 'blink.user_timing', 'disabled-by-default-devtools.timeline'], path: trace });
await page.goto(`${site.url}/bench.html?auto&noheap&rows=${row}&turns=${turns}`);
await page.waitForFunction(() => window.__results, null, { timeout: 30 * 60_000, polling: 1000 });
const { rows } = await page.evaluate(() => window.__results);
await browser.stopTracing();
const version = browser.version();
await browser.close();
await site.close();

const events = JSON.parse(readFileSync(trace, 'utf8')).traceEvents;
rmSync(trace);
// the page marks each turn of each way: performance.measure('way k turn t')
const windows = [], open = new Map();
for (const e of events) {
  if (!e.cat?.includes('blink.user_timing') || !/^way \d turn \d+$/.test(e.name)) continue;
  if (e.ph === 'b') open.set(e.name, e.ts);
  else if (e.ph === 'e') windows.push({ way: Number(e.name[4]), turn: Number(e.name.split(' ')[3]), from: open.get(e.name), to: e.ts });
}
const mark = events.find((e) => e.cat?.includes('blink.user_timing') && e.name.startsWith('way'));
const PHASES = { FunctionCall: 'JavaScript', FireAnimationFrame: 'JavaScript', UpdateLayoutTree: 'style', Layout: 'layout', PrePaint: 'paint', Paint: 'paint', Layerize: 'layerize', RasterTask: 'raster' };
const ways = ['x3d-svg, flat', 'raw-DOM floor', 'three.js SVGRenderer', 'x3d-svg as shipped'];
const sums = ways.map(() => ({})), spans = ways.map(() => 0);
const timed = windows.filter((w) => w.turn > 0).sort((a, b) => a.from - b.from);
for (const w of timed) spans[w.way] += w.to - w.from;
// complete events in time order; on the page's thread, one inside another of the same phase counts once
const complete = events.filter((e) => e.ph === 'X' && PHASES[e.name] && e.pid === mark.pid).sort((a, b) => a.ts - b.ts);
const ends = {};
for (const e of complete) {
  const phase = PHASES[e.name];
  // main-thread phases on the page's own thread; raster on any thread of the page's process
  if (phase !== 'raster' && e.tid !== mark.tid) continue;
  const key = `${phase} ${e.tid}`;
  if (e.ts < (ends[key] ?? -Infinity)) continue;
  ends[key] = e.ts + e.dur;
  const w = timed.find((w) => e.ts >= w.from && e.ts < w.to);
  if (w) sums[w.way][phase] = (sums[w.way][phase] ?? 0) + e.dur;
}
if (!rows.length) throw new Error(`no row ${row} in the benchmark page (rows: the seed table's, 1k, 10k, 50k, 100k)`);
const perWay = timed.length / ways.length, n = perWay * rows[0].framesPerTurn;
const cols = ['JavaScript', 'style', 'layout', 'paint', 'layerize', 'raster'];
const lines = [
  `${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}; headless Chromium ${version}, 640 × 480. Row ${row}: ${perWay} timed turns per way of ${rows[0].framesPerTurn} frames, in one trace; ms per frame. Raster runs beside the page's thread.`,
  '',
  `| way | frame | ${cols.join(' | ')} |`,
  `|---|---:|${cols.map(() => '---:').join('|')}|`,
  ...ways.map((name, k) => `| ${name} | ${(spans[k] / 1000 / n).toFixed(1)} | ${cols.map((c) => ((sums[k][c] ?? 0) / 1000 / n).toFixed(1)).join(' | ')} |`),
];
console.log(lines.join('\n'));
if (process.argv.includes('--write')) writeSection('BENCHMARKS.md', 'phases', lines.join('\n'));
