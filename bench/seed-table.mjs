// The original translator's timing table, re-measured: for each timing
// scene, the time one camera change takes — compute (scene → ordered,
// shaded screen polygons) and writing the SVG text — over a scripted orbit.
// Run with `npm run bench` (builds first). Node only: the in-browser table
// with DOM and paint time is a separate benchmark page.
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import { frameToSvg } from '../dist/svg/string.js';
import { orbit } from '../dist/ui/navigate.js';
import { writeSection } from './report.mjs';

const STEPS = Number(process.env.STEPS ?? 300);
const rows = [
  ['timing-cone.x3d', 'a cone', '~30–60'],
  ...Array.from({ length: 10 }, (_, i) => [`timing-spheres-${String(i + 1).padStart(2, '0')}.x3d`, `${i + 1} sphere${i ? 's' : ''}`, '']),
  ['timing-spheres-10-cone.x3d', 'ten spheres + a cone', '< 1000'],
];

function median(a) {
  const s = [...a].sort((x, y) => x - y);
  return s[Math.floor(s.length / 2)];
}

function measure(file, tessellation) {
  const scene = new SceneState(parseX3D(readFileSync(`scenes/${file}`, 'utf8'), { parser: 'xml' }));
  const renderer = new Renderer(scene, { tessellation });
  const camera = cameraFor(scene);
  const compute = [], write = [];
  let checksum = 0, polygons = 0, drawn = 0;
  for (let i = 0; i < STEPS + 20; i++) {
    orbit(camera, camera.centerOfRotation, (2 * Math.PI) / STEPS, 0.3 * Math.sin(i / 17) / STEPS);
    const t0 = performance.now();
    renderer.render(camera, 640, 480);
    const t1 = performance.now();
    const svg = frameToSvg(renderer.frame, { precision: 1, background: '#000000', title: '' });
    const t2 = performance.now();
    if (i >= 20) { compute.push(t1 - t0); write.push(t2 - t1); } // first 20: warm-up
    checksum += svg.length;
    polygons = renderer.frame.stats.polygonsIn;
    drawn = renderer.frame.stats.drawn;
  }
  return { polygons, drawn, compute: median(compute), write: median(write), checksum };
}

const out = [];
const log = (line) => { out.push(line); console.log(line); };
log(`x3d-svg seed timing table — ${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}, Node ${process.version}`);
log(`median of ${STEPS} camera changes along an orbit, 640 × 480; times in ms\n`);
log('| scene | seed polygons | seed 2003 (ms) | tessellation seed: polygons / drawn | compute | SVG text | tessellation auto: polygons / drawn | compute | SVG text |');
log('|---|---:|---:|---:|---:|---:|---:|---:|---:|');
let sum = 0;
// Warm the JIT on every scene first, so the first row is not measured cold.
for (const [file] of rows) { measure(file, 'seed'); measure(file, 'auto'); }
for (const [file, label, seedMs] of rows) {
  const s = measure(file, 'seed');
  const a = measure(file, 'auto');
  sum += s.checksum + a.checksum;
  const seedCount = Number(/seed-polygons" content="(\d+)"/.exec(readFileSync(`scenes/${file}`, 'utf8'))[1]);
  log(`| ${label} | ${seedCount} | ${seedMs || '—'} | ${s.polygons} / ${s.drawn} | ${s.compute.toFixed(3)} | ${s.write.toFixed(3)} | ${a.polygons} / ${a.drawn} | ${a.compute.toFixed(3)} | ${a.write.toFixed(3)} |`);
}
log(`\nchecksum ${sum} (total SVG characters written; keeps the work from being optimized away)`);
log('seed 2003 column: the figures legible in the original slides (AthlonXP / Pentium IV, 512 MB); "—" where the transcription lost them.');

if (process.argv.includes('--write')) writeSection('BENCHMARKS.md', 'seed-node', '```\n' + out.join('\n') + '\n```');
