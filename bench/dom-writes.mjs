// What writing polygon corners as text costs the page, by where the text
// comes from: in headless Chromium, JavaScript time per frame of setting
// `points` on 5,000 rendered polygons (small quads spread over the picture),
// each way on its own polygons, the ways taking turns frame by frame.
//   seen before: the same string objects were written in an earlier frame
//     (what a benchmark replaying precomputed frames gets, not a live renderer);
//   new, flat:   texts made before the frame but never given to the DOM;
//   built:       texts built in the frame from looked-up coordinate texts
//                (t = x + ',' + y, then t += ' ' + x + ',' + y per corner);
//   built, template per corner: the same texts built as t = `${t} ${x},${y}`,
//                as x3d-svg builds them.
// Style, layout and paint are not in these figures (they follow the frame).
//
//   node bench/dom-writes.mjs [--write]
import { cpus } from 'node:os';
import { chromium } from 'playwright-core';
import { CHROMIUM, FLAGS, UNTHROTTLED, serve } from '../test/helpers/browser-serve.mjs';
import { writeResults, writeSection } from './report.mjs';

const site = await serve('.', { '/writes.html': '<!doctype html><link rel="icon" href="data:,"><body></body>' });
const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...FLAGS, ...UNTHROTTLED] });
const page = await browser.newPage();
await page.goto(`${site.url}/writes.html`);
const N = 5000, FRAMES = 20, ROUNDS = 15;
const result = await page.evaluate(async ({ N, FRAMES, ROUNDS }) => {
  const NS = 'http://www.w3.org/2000/svg';
  const ways = ['seen before', 'new, flat', 'built', 'built, template per corner'];
  const sets = ways.map(() => {
    const svg = document.body.appendChild(document.createElementNS(NS, 'svg'));
    svg.setAttribute('width', '640'); svg.setAttribute('height', '480');
    return Array.from({ length: N }, () => svg.appendChild(document.createElementNS(NS, 'polygon')));
  });
  // frames of quads, coordinates rounded to 0.1 px
  const frames = Array.from({ length: FRAMES }, () => {
    const c = new Float64Array(N * 8);
    for (let i = 0; i < N; i++) {
      const x = Math.random() * 600 + 20, y = Math.random() * 440 + 20;
      for (let k = 0; k < 4; k++) {
        c[i * 8 + k * 2] = Math.round((x + (k === 1 || k === 2 ? 6 : 0) + Math.random()) * 10);
        c[i * 8 + k * 2 + 1] = Math.round((y + (k >= 2 ? 6 : 0) + Math.random()) * 10);
      }
    }
    return c;
  });
  const texts = [];
  const text = (k) => texts[k] ??= (k / 10).toString();
  const build = (c, i) => {
    let s = text(c[i * 8]) + ',' + text(c[i * 8 + 1]);
    for (let a = 2; a < 8; a += 2) s += ' ' + text(c[i * 8 + a]) + ',' + text(c[i * 8 + a + 1]);
    return s;
  };
  const template = (c, i) => {
    let s = `${text(c[i * 8])},${text(c[i * 8 + 1])}`;
    for (let a = 2; a < 8; a += 2) s = `${s} ${text(c[i * 8 + a])},${text(c[i * 8 + a + 1])}`;
    return s;
  };
  const seen = frames.map((c) => Array.from({ length: N }, (_, i) => build(c, i).split(',').join(',')));
  const fresh = () => seen.map((f) => f.map((s) => s.split(',').join(',')));
  let next = fresh();
  const times = ways.map(() => []);
  const nextFrame = () => new Promise((r) => requestAnimationFrame(r));
  for (let r = 0; r <= ROUNDS; r++) {
    const spent = ways.map(() => 0);
    for (let f = 0; f < FRAMES; f++) {
      for (let w = 0; w < ways.length; w++) {
        const els = sets[w];
        const t0 = performance.now();
        if (w === 0) { const p = seen[f]; for (let i = 0; i < N; i++) els[i].setAttribute('points', p[i]); }
        else if (w === 1) { const p = next[f]; for (let i = 0; i < N; i++) els[i].setAttribute('points', p[i]); }
        else if (w === 2) { const c = frames[f]; for (let i = 0; i < N; i++) els[i].setAttribute('points', build(c, i)); }
        else { const c = frames[f]; for (let i = 0; i < N; i++) els[i].setAttribute('points', template(c, i)); }
        spent[w] += performance.now() - t0;
      }
      await nextFrame();
    }
    next = fresh();
    if (r > 0) spent.forEach((s, w) => times[w].push(s / FRAMES));
  }
  const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
  return ways.map((name, w) => ({ name, ms: median(times[w]) }));
}, { N, FRAMES, ROUNDS });
const version = browser.version();
await browser.close();
await site.close();

const base = result[0].ms;
const lines = [
  `${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}; headless Chromium ${version}. JavaScript time per frame of setting \`points\` on ${N.toLocaleString('en')} rendered quads; medians of ${ROUNDS} rounds of ${FRAMES} frames, the ways taking turns frame by frame.`,
  '',
  '| texts | ms per frame | ÷ seen before |',
  '|---|---:|---:|',
  ...result.map((r) => `| ${r.name} | ${r.ms.toFixed(2)} | ${(r.ms / base).toFixed(2)} |`),
];
console.log(lines.join('\n'));
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'dom-writes', lines.join('\n'));
  writeResults('dom-writes', { chromium: version, polygons: N, rows: result });
}
