// Hostile input at the default limits (test/robustness/bombs.mjs): for each
// file, the command's time and peak memory (each in a fresh process), and
// the page's — an <x3d-svg> loading it in headless Chromium, timed to its
// load or error event, with the peak memory of the renderer process. A file
// past a limit must stop in a few seconds with the limit's message; a file
// within every limit is drawn, and its figures are what the limits allow.
// Then the scan's growth: parse times of N and 4N empty groups, side by side.
//
//   npm run bench:hostile [-- --write] [-- --only TEXT] [-- --no-page]
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { cpus, tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { parseX3D } from '../dist/index.js';
import { BOMBS, siblings } from '../test/robustness/bombs.mjs';
import { CHROMIUM, FLAGS, serve } from '../test/helpers/browser-serve.mjs';
import { writeResults, writeSection } from './report.mjs';

const args = process.argv.slice(2);
const write = args.includes('--write');
const only = args.includes('--only') ? args[args.indexOf('--only') + 1] : null;
const page = !args.includes('--no-page');
const TIMEOUT_S = 120;
const dir = mkdtempSync(join(tmpdir(), 'x3d-svg-hostile-'));

/** The command on one file in a process of its own: exit code, seconds, peak RSS in MB, its last message line. */
function command(file) {
  const runner = `import { main } from ${JSON.stringify(new URL('../dist/cli/main.js', import.meta.url).href)};
let err = '';
const code = await main(process.argv.slice(1), { stdout: () => {}, stderr: (t) => { err += t; } });
// the peak of this process's own memory (VmHWM): getrusage's maxRSS would count the parent's memory at fork too
const hwm = Number(/VmHWM:\\s+(\\d+) kB/.exec((await import('node:fs')).readFileSync('/proc/self/status', 'utf8'))?.[1] ?? 0);
process.stdout.write(JSON.stringify({ code, rss: hwm, err: err.trim().split('\\n').pop() ?? '' }));`;
  const t0 = performance.now();
  const r = spawnSync(process.execPath, ['--input-type=module', '-e', runner, file, '-o', join(dir, 'out.svg'), '-q'],
    { encoding: 'utf8', timeout: TIMEOUT_S * 1000, maxBuffer: 1 << 24 });
  const s = (performance.now() - t0) / 1000;
  if (r.error || r.status !== 0) return { code: null, s, rssMB: null, message: r.error ? `over ${TIMEOUT_S} s` : (r.stderr || '').trim().split('\n').pop() };
  const out = JSON.parse(r.stdout);
  return { code: out.code, s, rssMB: out.rss / 1024, message: out.err };
}

/** Peak resident memory (VmHWM) of the renderer processes under a browser's process, in MB. */
function rendererPeakMB(browserPid) {
  const parent = new Map();
  for (const p of readdirSync('/proc')) {
    if (!/^\d+$/.test(p)) continue;
    try {
      const stat = readFileSync(`/proc/${p}/stat`, 'utf8');
      parent.set(Number(p), Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]));
    } catch { /* gone */ }
  }
  let peak = 0;
  for (const pid of parent.keys()) {
    let q = pid;
    while (q > 1 && q !== browserPid) q = parent.get(q) ?? 0;
    if (q !== browserPid) continue;
    try {
      if (!readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes('--type=renderer')) continue;
      const hwm = /VmHWM:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'));
      if (hwm) peak = Math.max(peak, Number(hwm[1]) / 1024);
    } catch { /* gone */ }
  }
  return peak;
}

/** The element on one file, in a browser of its own: seconds to its load or error event, the renderer's peak RSS, the message. */
async function inPage(site, name) {
  const server = await chromium.launchServer({ executablePath: CHROMIUM, args: FLAGS });
  const browser = await chromium.connect(server.wsEndpoint());
  try {
    const p = await browser.newPage();
    await p.goto(`${site.url}/hostile.html`);
    const r = await p.evaluate(async (src) => {
      const el = document.createElement('x3d-svg');
      el.setAttribute('width', '320');
      el.setAttribute('height', '240');
      const t0 = performance.now();
      const done = new Promise((ok) => {
        el.addEventListener('load', () => ok(null));
        el.addEventListener('error', (e) => ok(e.detail.error.message));
      });
      el.setAttribute('src', src);
      document.body.append(el);
      const message = await done;
      return { s: (performance.now() - t0) / 1000, message };
    }, name).catch((e) => ({ s: null, message: `the page failed: ${e.message.split('\n')[0]}` }));
    chromiumVersion = browser.version();
    return { ...r, rssMB: rendererPeakMB(server.process().pid) };
  } finally {
    await browser.close();
    await server.close();
  }
}

let chromiumVersion = '';
const rows = [];
const site = page ? await serve(dir, {
  '/hostile.html': `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><body>
<script src="x3d-svg.iife.js"></script></body>`,
}) : null;
if (page) for (const f of ['x3d-svg.iife.js', 'x3d-svg.travel.js', 'x3d-svg.styles.js', 'x3d-svg.worker.js']) {
  writeFileSync(join(dir, f), readFileSync(new URL(`../dist/${f}`, import.meta.url)));
}
// the glyph data Text is drawn with, beside the bundle
if (page) {
  mkdirSync(join(dir, 'fonts'), { recursive: true });
  for (const f of readdirSync(new URL('../dist/fonts/', import.meta.url))) writeFileSync(join(dir, 'fonts', f), readFileSync(new URL(`../dist/fonts/${f}`, import.meta.url)));
}
for (const [k, bomb] of BOMBS.entries()) {
  if (only && !bomb.name.includes(only)) continue;
  const text = bomb.make();
  const name = `case-${k}.${bomb.ext ?? 'x3d'}`, file = join(dir, name);
  writeFileSync(file, text);
  const cli = command(file);
  const web = site ? await inPage(site, name) : null;
  const stopped = /\(the limit (\w+)\)|\((\w+)\)|the limit is (\w+)/.exec(cli.message ?? '');
  const row = { name: bomb.name, cls: bomb.cls, limit: bomb.limit, bytes: Buffer.byteLength(text), cli, web, heavy: bomb.heavy === true };
  rows.push(row);
  rmSync(file);
  console.log(`${bomb.name}: ${row.bytes} bytes; command ${cli.s.toFixed(2)} s, ${cli.rssMB?.toFixed(0) ?? '?'} MB, exit ${cli.code}: ${cli.message || '(drawn)'}`
    + (web ? `; page ${web.s?.toFixed(2) ?? '?'} s, ${web.rssMB.toFixed(0)} MB: ${web.message ?? '(drawn)'}` : '') + (stopped ? '' : ''));
}
await site?.close();

// The scan's growth: N and 4N empty groups, parsed in turn, each the best of three.
const growth = [];
for (const n of [50_000, 200_000]) {
  const small = siblings(n), large = siblings(4 * n);
  const best = (text) => {
    let b = Infinity;
    for (let i = 0; i < 3; i++) {
      const t0 = performance.now();
      parseX3D(text, { parser: 'xml' });
      b = Math.min(b, performance.now() - t0);
    }
    return b;
  };
  const a = best(small), b = best(large);
  growth.push({ n, ms: a, ms4: b, ratio: b / a });
  console.log(`parse ${n} and ${4 * n} empty groups: ${a.toFixed(0)} and ${b.toFixed(0)} ms, ratio ${(b / a).toFixed(2)} (4 is linear)`);
}
rmSync(dir, { recursive: true, force: true });

const stops = rows.filter((r) => r.limit !== null), drawn = rows.filter((r) => r.limit === null);
const worst = (list, pick) => list.reduce((w, r) => (pick(r) > pick(w) ? r : w), list[0]);
const cliS = (r) => r.cli.s, cliMB = (r) => r.cli.rssMB ?? Infinity;
const summary = [];
if (stops.length > 0) {
  const t = worst(stops, cliS), m = worst(stops, cliMB);
  summary.push(`Past a limit, the slowest file stops in ${t.cli.s.toFixed(2)} s (${t.name}) and the largest peak is ${m.cli.rssMB.toFixed(0)} MB (${m.name}) in the command`);
  if (site) {
    const tp = worst(stops, (r) => r.web.s ?? Infinity), mp = worst(stops, (r) => r.web.rssMB);
    summary.push(`; in the page ${tp.web.s?.toFixed(2)} s (${tp.name}) and ${mp.web.rssMB.toFixed(0)} MB (${mp.name})`);
  }
  summary.push('.');
}
if (drawn.length > 0) {
  const t = worst(drawn, cliS), m = worst(drawn, cliMB);
  summary.push(` Within every limit, the heaviest file takes ${t.cli.s.toFixed(2)} s (${t.name}) and the largest peak is ${m.cli.rssMB.toFixed(0)} MB (${m.name}) in the command.`);
}
console.log(summary.join(''));
const mb = (v) => (v === null || v === undefined ? '—' : v.toFixed(0));
const table = [
  '| file | bytes | stops at | command s | command MB | page s | page MB | message |',
  '|---|---:|---|---:|---:|---:|---:|---|',
  ...rows.map((r) => `| ${r.name} | ${r.bytes.toLocaleString('en-US')} | ${r.limit ?? 'drawn'} | ${r.cli.s.toFixed(2)} | ${mb(r.cli.rssMB)} | `
    + `${r.web?.s?.toFixed(2) ?? '—'} | ${mb(r.web?.rssMB)} | ${(r.cli.message || '').replace(/^.*?: (?=[a-z<])/, '').replace(/\|/g, '\\|').slice(0, 160)} |`),
];
const machine = `${cpus().length} × ${cpus()[0]?.model?.trim() ?? 'CPU'}, Node ${process.version}${site ? `, headless Chromium ${chromiumVersion}` : ''}`;
const body = [
  `${machine}. `
    + 'The command draws each file in a process of its own (`x3d-svg FILE -o OUT -q`); its peak is the process\'s maximum resident set. '
    + 'The page is a fresh headless Chromium with one `<x3d-svg src>`, timed from setting `src` to the element\'s `load` or `error` event; its peak is the renderer process\'s. '
    + '`npm run bench:hostile -- --write`.',
  '',
  summary.join(''),
  '',
  ...table,
  '',
  'The scan\'s growth (fast-xml-parser front end, best of three): '
    + growth.map((g) => `${g.n.toLocaleString('en-US')} and ${(4 * g.n).toLocaleString('en-US')} empty groups ${g.ms.toFixed(0)} and ${g.ms4.toFixed(0)} ms (×${g.ratio.toFixed(2)})`).join('; ')
    + ' — four times the elements, about four times the time.',
].join('\n');
if (write) {
  writeSection('BENCHMARKS.md', 'hostile', body);
  writeSection('README.md', 'hostile-headline', `${summary.join('').trim()} (${machine}.)`);
  writeResults('hostile', { rows, growth });
}
