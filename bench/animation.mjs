// What an animated frame costs when only part of the scene moves: N boxes
// spinning (one TimeSensor, an OrientationInterpolator routed to each
// box's Transform) among M still spheres, some of which the spinning boxes
// cut through. "Moving" is how x3d-svg draws it: the shapes under a
// Transform a ROUTE reaches are kept out of the static visibility order
// and slotted into it each frame (visibility/moving.ts), so the static
// order is built once (SceneState.startAnimation, as a playing Viewer
// does; and when slotting costs more three frames in a row, they join the
// static order, SceneState.settleAnimated). "Rebuilt" is the same scene and the same events
// given to a scene state that does not know of the routes: every frame
// that moves a box builds the visibility order of the whole scene again.
// The two take turns frame by frame in one run (Node, the renderer's
// compute only: no SVG text), the camera still; the median per frame.
//
// Then the animated SVG (--animate): its size beside one still frame's,
// and how Chromium plays it — the document in a page, animation frames
// timed for 3 s, and how many distinct pictures a second reach the screen
// (screenshots 1/24 s apart compared).
//
//   node bench/animation.mjs [--write]       (after npm run build)
import { cpus } from 'node:os';
import { Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import { Animation, FIXED_EPOCH } from '../dist/animate/animation.js';
import { writeResults, writeSection } from './report.mjs';
import { renderAnimatedSvg } from '../dist/render-animated.js';
import { renderToString } from '../dist/render-to-string.js';
import { openViewerPage } from './drag.mjs';
import { readFileSync } from 'node:fs';

const W = 640, H = 480, M = 200, FRAMES = 40, STEP = 1 / 30;

/** N spinning boxes among M still spheres on a grid, the boxes spread through it. */
function scene(n) {
  return sceneWith(M, n);
}

function sceneWith(M, n) {
  const side = Math.ceil(Math.sqrt(M + n)), spacing = 8 / side;
  let body = '', routes = '';
  let boxes = 0;
  for (let i = 0; i < M + n; i++) {
    const x = ((i % side) - (side - 1) / 2) * spacing, y = (Math.floor(i / side) - (side - 1) / 2) * spacing;
    // every (M+n)/n-th place is a box: spread over the grid
    const isBox = boxes < n && Math.floor(((i + 1) * n) / (M + n)) > boxes;
    if (isBox) {
      body += `<Transform translation="${x.toFixed(3)} ${y.toFixed(3)} 0"><Transform DEF="B${boxes}"><Shape><Appearance><Material diffuseColor="0.9 0.5 0.2"/></Appearance>`
        + `<Box size="${(spacing * 0.9).toFixed(3)} ${(spacing * 0.3).toFixed(3)} ${(spacing * 0.3).toFixed(3)}"/></Shape></Transform></Transform>`;
      routes += `<ROUTE fromNode="O" fromField="value_changed" toNode="B${boxes}" toField="rotation"/>`;
      boxes++;
    } else {
      body += `<Transform translation="${x.toFixed(3)} ${y.toFixed(3)} 0"><Shape><Appearance><Material diffuseColor="0.3 0.6 0.9"/></Appearance><Sphere radius="${(spacing * 0.4).toFixed(3)}"/></Shape></Transform>`;
    }
  }
  return `<X3D><Scene><Viewpoint position="0 0 12"/><TimeSensor DEF="C" cycleInterval="4" loop="true"/>`
    + `<OrientationInterpolator DEF="O" key="0 0.5 1" keyValue="0 0 1 0 0 0 1 3.1416 0 0 1 6.2832"/>`
    + `<ROUTE fromNode="C" fromField="fraction_changed" toNode="O" toField="set_fraction"/>${body}${routes}</Scene></X3D>`;
}

const median = (a) => { const s = [...a].sort((x, y) => x - y); return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2; };

const rows = [];
for (const n of [1, 4, 16, 64]) {
  const text = scene(n);
  // moving: the state knows the routes; rebuilt: a copy of the scene whose state does not
  const a = parseX3D(text, { parser: 'xml' }), b = parseX3D(text, { parser: 'xml' });
  const movingState = new SceneState(a), rebuiltState = new SceneState({ ...b, routes: undefined });
  movingState.startAnimation();
  const ways = [
    { name: 'moving', state: movingState, anim: new Animation(a, movingState) },
    { name: 'rebuilt', state: rebuiltState, anim: new Animation(b, rebuiltState) },
  ];
  for (const w of ways) {
    w.renderer = new Renderer(w.state, {});
    w.camera = cameraFor(w.state);
    w.anim.tick(FIXED_EPOCH);
    w.renderer.render(w.camera, W, H);
    w.times = [];
  }
  for (let k = 1; k <= FRAMES; k++) {
    for (const w of k % 2 ? ways : [...ways].reverse()) {
      w.anim.tick(FIXED_EPOCH + k * STEP);
      const t = performance.now();
      w.renderer.render(w.camera, W, H);
      w.times.push(performance.now() - t);
      w.stats = w.renderer.frame.stats;
    }
  }
  const [mv, rb] = ways;
  rows.push({
    n, m: M, drawn: mv.stats.drawn, movingMs: median(mv.times), rebuiltMs: median(rb.times),
    rebuilds: { moving: mv.stats.rebuilds, rebuilt: rb.stats.rebuilds }, movingShapes: mv.stats.moving, conflicts: mv.stats.movingConflicts,
  });
  console.error(`N=${n}: moving ${median(mv.times).toFixed(2)} ms, rebuilt ${median(rb.times).toFixed(2)} ms`);
}

// the animated SVG: size, and playback in Chromium
const played = [];
const { page, version, close } = await openViewerPage();
for (const [label, text, duration, fps, options = {}] of [
  ['scenes/animation.x3d (all five shapes move or change)', readFileSync('scenes/animation.x3d', 'utf8'), 6, 12],
  ['scenes/animation.x3d, flat shading', readFileSync('scenes/animation.x3d', 'utf8'), 6, 12, { shading: 'flat' }],
  ['4 spinning boxes among 60 still spheres', sceneWith(60, 4), 4, 12],
  ['scenes/seed.x3d (still)', readFileSync('scenes/seed.x3d', 'utf8'), 2, 12],
]) {
  const t0 = performance.now();
  const r = renderAnimatedSvg(text, { width: 480, height: 360, duration, fps, ...options });
  const ms = performance.now() - t0;
  const one = renderToString(text, { width: 480, height: 360, ...options }).length;
  const play = await page.evaluate(async (svg) => {
    document.body.innerHTML = `<div id="a">${svg}</div>`;
    const raf = () => new Promise((r) => requestAnimationFrame(r));
    await raf(); await raf();
    const gaps = [];
    let last = await raf();
    const end = last + 3000;
    while (last < end) { const t = await raf(); gaps.push(t - last); last = t; }
    gaps.sort((a, b) => a - b);
    return { fps: 1000 / (gaps.reduce((a, b) => a + b, 0) / gaps.length), p95: gaps[Math.floor(gaps.length * 0.95)] };
  }, r.svg);
  // distinct pictures a second: screenshots 1/24 s apart for 1 s
  const shots = [];
  for (let k = 0; k < 24; k++) {
    shots.push((await page.screenshot({ clip: { x: 0, y: 0, width: 480, height: 360 } })).toString('base64'));
    await page.waitForTimeout(1000 / 24);
  }
  let distinct = 1;
  for (let k = 1; k < shots.length; k++) if (shots[k] !== shots[k - 1]) distinct++;
  played.push({ label, frames: r.frames, fps, kB: r.svg.length / 1024, stillKB: one / 1024, ms, playFps: play.fps, p95: play.p95, distinct });
  console.error(`${label}: ${r.frames} frames, ${(r.svg.length / 1024).toFixed(0)} kB, ${play.fps.toFixed(1)} animation frames/s, ${distinct} distinct of 24 shots`);
}
await close();

const cpu = cpus()[0]?.model.replace(/\s+/g, ' ').trim() ?? 'unknown CPU';
const lines = [
  `${cpu} × ${cpus().length}, Node ${process.version}; ${W} × ${H}; ${FRAMES} frames 1/30 s apart, the camera still, the two ways taking turns frame by frame; the median compute per frame (the renderer only).`, '',
  '| spinning boxes N | still spheres M | polygons drawn | moving: ms a frame | rebuilt: ms a frame | rebuilt ÷ moving | shapes slotted a frame | slotted into a cluster |',
  '|---:|---:|---:|---:|---:|---:|---:|---:|',
  ...rows.map((r) => `| ${r.n} | ${r.m} | ${r.drawn} | ${r.movingMs.toFixed(2)} | ${r.rebuiltMs.toFixed(2)} | ${(r.rebuiltMs / r.movingMs).toFixed(2)} | ${r.movingShapes} | ${r.conflicts} |`),
  '',
  `**The animated SVG** (\`renderAnimatedSvg\`, the command's \`--animate\`), 480 × 360, played in headless Chromium ${version} (software rendering, 60 Hz frame clock) from an inline <svg>: animation frames a second while it plays (3 s) and their 95th-percentile interval; distinct pictures in 24 screenshots taken 1/24 s apart.`, '',
  '| scene | frames (fps) | kB | one still frame, kB | kB a frame | written in ms | Chromium: animation frames/s | p95 ms | distinct of 24 shots |',
  '|---|---:|---:|---:|---:|---:|---:|---:|---:|',
  ...played.map((p) => `| ${p.label} | ${p.frames} (${p.fps}) | ${p.kB.toFixed(0)} | ${p.stillKB.toFixed(0)} | ${(p.kB / p.frames).toFixed(1)} | ${p.ms.toFixed(0)} | ${p.playFps.toFixed(1)} | ${p.p95.toFixed(1)} | ${p.distinct} |`),
];
console.log(lines.join('\n'));
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'animation', lines.join('\n'));
  writeResults('animation', { rows, played });
}
