// Adaptive quality in Debian's headless Chromium: a user-like drag (one
// pointermove per animation frame, 3 px each) of each scene in a Viewer, with
// adaptive quality on and off, side by side in one run. Chromium runs with its
// normal 60 Hz frame clock, as a user's browser does; a frame is one interval
// between animation frames while dragging, so it includes paint.
//
//   npm run bench:interaction [-- --write]
import { cpus } from 'node:os';
import { dragInPage, openViewerPage } from './drag.mjs';
import { writeResults, writeSection } from './report.mjs';
import { blob, cad, lumpy, spheres } from './scenes.mjs';
import { readFileSync } from 'node:fs';


const ROWS = [
  { label: 'seed scene', text: readFileSync('scenes/seed.x3d', 'utf8') },
  { label: 'ten spheres and a cone', text: readFileSync('scenes/timing-spheres-10-cone.x3d', 'utf8') },
  { label: '8 spheres', text: spheres(8) },
  { label: '78 spheres', text: spheres(78) },
  { label: '391 spheres', text: spheres(391) },
  // meshes as users bring them (bench/scenes.mjs): every face its own normal, a smooth one, coplanar CAD triangles
  { label: 'lumpy mesh, 10k triangles', text: lumpy(10_000) },
  { label: 'lumpy mesh, 100k triangles', text: lumpy(100_000) },
  { label: 'smooth blob, 10k triangles', text: blob(10_000, true) },
  { label: 'smooth blob, 100k triangles', text: blob(100_000, true) },
  { label: 'CAD bracket, 10k triangles', text: cad(10_000) },
];
const DRAG_MS = 3000;
const ROUNDS = 2;

const { page, version, close } = await openViewerPage();

/** Two drags of a fresh Viewer with adaptive quality on or off (see drag.mjs). */
function drags(text, adaptive, ms) {
  return page.evaluate(dragInPage, [text, { adaptive }, ms]);
}

// --rows=label,label: only those rows (to look at a few; not for --write)
const only = process.argv.find((a) => a.startsWith('--rows='))?.slice(7).split(',');
const results = [];
for (const row of ROWS.filter((r) => !only || only.some((o) => r.label.includes(o)))) {
  const best = { on: null, off: null };
  await drags(row.text, true, 300); // warm-up
  // alternate on and off; keep each one's round with the faster later drag
  for (let r = 0; r < ROUNDS; r++) {
    for (const mode of r % 2 ? ['off', 'on'] : ['on', 'off']) {
      const res = await drags(row.text, mode === 'on', DRAG_MS);
      if (!best[mode] || res.later.fps > best[mode].later.fps) best[mode] = res;
    }
  }
  results.push({ label: row.label, ...best });
  console.error(`${row.label}: on ${best.on.later.fps.toFixed(1)} fps, off ${best.off.later.fps.toFixed(1)} fps`);
}
await close();

const f1 = (x) => x.toFixed(1);
const lines = [
  `${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}; headless Chromium ${version} (software rendering, normal 60 Hz frame clock); 640 × 480, shipped defaults (auto tessellation, Gouraud shading, exact visibility).`,
  `Two ${DRAG_MS / 1000} s drags of one Viewer, one pointer move of 3 px per animation frame: the first from a fresh Viewer, which has to find its draft level, and a later one, which starts where the first left off. Adaptive quality off and on in alternating rounds in one run (the better of ${ROUNDS} rounds each). Frames/s: animation frames per second while dragging (paint included); p95: the 95th-percentile frame interval. Draft level: the coarsest level reached (1 flat shading and meshes simplified within 1 px, 2 also 4× coarser tessellation and meshes within 2 px, 3 also 16× coarser and meshes within 8 px). Mesh error: the largest screen error, in pixels, of a mesh drawn simplified in the later drag, as the simplifier bounds it (tessellate/simplify.ts); – where none was. Polygons drawn are counted at the end of the later drag, in the last draft frame and in the full-quality frame that follows it from the same camera. Settle: from letting go to that full-quality frame on screen; refined: to the frame after it that has its lighting refinements too (highlights followed from the eye, made in a task after the full-quality frame).`,
  '',
  '| scene | polygons drawn, full quality | adaptive off: frames/s | p95 ms | adaptive on, first drag: frames/s | later drag: frames/s | p95 ms | draft level | mesh error px | polygons drawn, draft | settle ms | refined ms |',
  '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
  ...results.map((r) => `| ${r.label} | ${r.on.later.fullDrawn} | ${f1(r.off.later.fps)} | ${f1(r.off.later.p95)} | ${f1(r.on.first.fps)} | ${f1(r.on.later.fps)} | ${f1(r.on.later.p95)} | ${r.on.later.maxLevel} | ${r.on.later.maxError > 0 ? r.on.later.maxError.toFixed(2) : '–'} | ${r.on.later.draftDrawn} | ${Math.round(r.on.later.settle)} | ${Math.round(r.on.later.refined)} |`),
];
const text = lines.join('\n');
console.log(text);
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'interaction', text);
  writeResults('interaction', { chromium: version, results });
}
