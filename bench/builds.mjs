// Two builds of x3d-svg side by side in one run: for a change that must not
// slow anything down (a refactoring), or to measure one that means to speed
// something up. Both builds draw the same scenes along the same orbit, turn
// and turn about (the order swapped every turn), so a slow spell of the
// machine lands on both; a ratio is the median of the turn-by-turn ratios
// (after ÷ before: below 1 is faster), with the quartiles in brackets.
//
//   npm run bench:builds -- BEFORE_DIR [AFTER_DIR] [--turns N] [--node-only] [--only TEXT] [--write]
//
// BEFORE_DIR and AFTER_DIR (default: this checkout) are checkouts built with
// `npm run build` (dist/ with its script-tag bundle). In Node a frame is
// Renderer.render of the next camera and the SVG text of the frame; in
// Debian's headless Chromium (frame-rate limit off) it is a Viewer's camera
// change up to the next animation frame, so the DOM writes, style, layout
// and paint count.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { CHROMIUM, FLAGS, UNTHROTTLED, serve } from '../test/helpers/browser-serve.mjs';
import { writeSection } from './report.mjs';
import { lumpy, spheres } from './scenes.mjs';

const args = process.argv.slice(2);
const flag = (name, fallback) => (args.includes(name) ? Number(args[args.indexOf(name) + 1]) : fallback);
const dirs = args.filter((a, i) => !a.startsWith('--') && args[i - 1] !== '--turns' && args[i - 1] !== '--only');
if (dirs.length < 1) {
  console.error('usage: node bench/builds.mjs BEFORE_DIR [AFTER_DIR] [--turns N] [--node-only]');
  process.exit(2);
}
const DIRS = [resolve(dirs[0]), resolve(dirs[1] ?? '.')];
const TURNS = flag('--turns', 15);
/** --only TEXT: the rows whose scene or shading holds TEXT. */
const ONLY = args.includes('--only') ? args[args.indexOf('--only') + 1] : null;
const wanted = (scene, mode) => !ONLY || `${scene.label} ${mode.label}`.includes(ONLY);

const SCENES = [
  { label: 'seed scene (4 primitives)', text: readFileSync('scenes/seed.x3d', 'utf8'), frames: 20 },
  { label: 'ten spheres and a cone (the seed timing table)', text: readFileSync('scenes/timing-spheres-10-cone.x3d', 'utf8'), frames: 20 },
  { label: 'golf ball on a tee (intersecting: cluster BSP)', text: readFileSync('scenes/golf.x3d', 'utf8'), frames: 10 },
  { label: '78 spheres (10k polygons)', text: spheres(78), frames: 5 },
  { label: 'lumpy mesh, 10k faces, each its own normal', text: lumpy(10000), frames: 5 },
  { label: 'lumpy mesh, 10k faces, smooth', text: lumpy(10000, true), frames: 5 },
];
const MODES = [
  { label: 'as shipped', options: {} },
  { label: 'flat', options: { shading: 'flat', seamOverlap: 0 } },
];
/** The orbit: radians of yaw per frame, and a slow nod. */
const YAW = (2 * Math.PI) / 240;
const pitch = (step) => 0.002 * Math.sin(step / 17);

const sorted = (a) => [...a].sort((x, y) => x - y);
const median = (a) => sorted(a)[Math.floor(a.length / 2)];
const f = (x, d = 2) => x.toFixed(d);
const ratioText = (r) => {
  const s = sorted(r);
  return `${f(s[Math.floor(s.length / 2)])} (${f(s[Math.floor(s.length / 4)])}–${f(s[Math.floor((3 * s.length) / 4)])})`;
};

/**
 * Runs `turns` turns of `run(k, frames)` for builds k = 0, 1 (order swapped
 * every turn) after a warm-up turn; returns each build's median ms per frame
 * and the ratios turn by turn.
 */
async function sideBySide(run, frames) {
  await run(0, frames);
  await run(1, frames);
  const ms = [[], []], ratios = [];
  for (let t = 0; t < TURNS; t++) {
    const got = [0, 0];
    for (const k of t % 2 ? [1, 0] : [0, 1]) got[k] = await run(k, frames);
    ms[0].push(got[0]);
    ms[1].push(got[1]);
    ratios.push(got[1] / got[0]);
  }
  return { before: median(ms[0]), after: median(ms[1]), ratios };
}

/** A checkout's commit, and whether it has changes of its own. */
function commitOf(dir) {
  try {
    const head = execFileSync('git', ['-C', dir, 'rev-parse', '--short', 'HEAD'], { encoding: 'utf8' }).trim();
    const dirty = execFileSync('git', ['-C', dir, 'status', '--porcelain', '--untracked-files=no'], { encoding: 'utf8' }).trim();
    return dirty ? `${head} with changes` : head;
  } catch {
    return 'a build outside git';
  }
}

const lines = [];
const log = (s) => { lines.push(s); console.log(s); };
log(`x3d-svg, two builds side by side: ${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}, Node ${process.version}.`);
log(`Before: ${commitOf(DIRS[0])}; after: ${commitOf(DIRS[1])}. ${TURNS} turns per row after a warm-up turn; ms per frame are medians over turns; after ÷ before per turn, median (quartiles).`);

// ── Node: the pipeline and the SVG text ──
const builds = await Promise.all(DIRS.map(async (d) => {
  const load = (p) => import(pathToFileURL(join(d, 'dist', p)).href);
  const [x, text, navigate] = await Promise.all([load('index.js'), load('svg/string.js'), load('ui/navigate.js')]);
  return { x, frameToSvg: text.frameToSvg, orbit: navigate.orbit };
}));

/** Build b on the scene: per call, `frames` frames of the orbit; returns ms per frame. */
function nodeRunner(b, text, options) {
  const state = new b.x.SceneState(b.x.parseX3D(text, { parser: 'xml' }));
  const renderer = new b.x.Renderer(state, options);
  const camera = b.x.cameraFor(state);
  let step = 0, chars = 0;
  const run = (frames) => {
    const t0 = performance.now();
    for (let i = 0; i < frames; i++, step++) {
      b.orbit(camera, camera.centerOfRotation, YAW, pitch(step));
      renderer.render(camera, 640, 480);
      chars += b.frameToSvg(renderer.frame, { precision: 1, background: '#000000', title: '' }).length;
    }
    return (performance.now() - t0) / frames;
  };
  run.chars = () => chars;
  return run;
}

log('\nIn Node: Renderer.render of the next camera on the orbit and the frame\'s SVG text, 640 × 480.\n');
log('| scene | shading | before ms | after ms | after ÷ before |');
log('|---|---|---:|---:|---:|');
for (const scene of SCENES) {
  for (const mode of MODES) {
    if (!wanted(scene, mode)) continue;
    const runs = builds.map((b) => nodeRunner(b, scene.text, mode.options));
    const r = await sideBySide((k, n) => runs[k](n), scene.frames);
    log(`| ${scene.label} | ${mode.label} | ${f(r.before, 3)} | ${f(r.after, 3)} | ${ratioText(r.ratios)} |`);
  }
}

// ── Chromium: a live Viewer, DOM and paint included ──
if (!args.includes('--node-only')) {
  const site = await serve('.', { '/builds.html': '<!doctype html><html><body style="margin:0"></body></html>' });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...FLAGS, ...UNTHROTTLED] });
  const page = await browser.newPage({ viewport: { width: 700, height: 540 } });
  page.on('pageerror', (e) => { console.error(String(e)); process.exitCode = 1; });
  await page.goto(`${site.url}/builds.html`);
  // both script-tag bundles in one page: the first's global renamed before the second defines its own
  for (const [k, d] of DIRS.entries()) {
    await page.addScriptTag({ content: readFileSync(join(d, 'dist/x3d-svg.iife.js'), 'utf8') });
    await page.evaluate((k) => { window[`build${k}`] = window.X3DSVG; delete window.X3DSVG; }, k);
  }
  log(`\nIn headless Chromium ${browser.version()} (frame-rate limit off): a Viewer's camera change to the next animation frame, 640 × 480; the other build's picture is hidden meanwhile.\n`);
  log('| scene | shading | before ms | after ms | after ÷ before |');
  log('|---|---|---:|---:|---:|');
  for (const scene of SCENES) {
    for (const mode of MODES) {
      if (!wanted(scene, mode)) continue;
      await page.evaluate(([text, options]) => {
        window.viewers = [0, 1].map((k) => {
          const host = document.createElement('div');
          host.style.display = 'none';
          document.body.append(host);
          const v = new window[`build${k}`].Viewer(host, { width: 640, height: 480, adaptive: false, interactive: false, ...options });
          v.load(text);
          return { host, v, step: 0 };
        });
      }, [scene.text, mode.options]);
      const r = await sideBySide((k, frames) => page.evaluate(async ([k, frames, yaw]) => {
        const next = () => new Promise((ok) => requestAnimationFrame(() => ok()));
        const w = window.viewers[k];
        window.viewers.forEach((o, i) => { o.host.style.display = i === k ? '' : 'none'; });
        await next(); // the picture shown again is laid out and painted before the timing starts
        const t0 = performance.now();
        for (let i = 0; i < frames; i++, w.step++) {
          w.v.orbit(yaw, 0.002 * Math.sin(w.step / 17));
          w.v.render();
          await next();
        }
        return (performance.now() - t0) / frames;
      }, [k, frames, YAW]), scene.frames);
      await page.evaluate(() => { for (const o of window.viewers) { o.v.destroy(); o.host.remove(); } });
      log(`| ${scene.label} | ${mode.label} | ${f(r.before)} | ${f(r.after)} | ${ratioText(r.ratios)} |`);
    }
  }
  await browser.close();
  await site.close();
}

if (args.includes('--write')) writeSection('BENCHMARKS.md', 'builds', lines.join('\n'));
