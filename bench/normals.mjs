// Vertex-normal weightings against the exact normal, on the test objects of
// the vertex-normals paper (seed 002): a sphere evenly and unevenly
// subdivided, whole and cut in half (the half has a boundary), each also
// with its vertices jittered along the surface and, separately, off it.
// For each weighting: mean / max angular error in degrees against
// point / |point| (one sample per vertex, fully smooth: creaseAngle π), and
// the time per call on a finer sphere (median of several runs after warm-up).
//
//   npm run bench:normals [-- --write]   (--write updates BENCHMARKS.md)
import { readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { performance } from 'node:perf_hooks';
import { vertexNormals } from '../dist/geometry/normals.js';
import { NORMAL_WEIGHTINGS } from '../dist/options.js';
import { evenSphere, jitter, sphereError, unevenSphere } from '../test/helpers/spheres.mjs';
import { writeSection } from './report.mjs';

const SEGMENTS = 32, BANDS = 16;
const base = [
  ['even', (half) => evenSphere(SEGMENTS, BANDS, half)],
  ['uneven', (half) => unevenSphere(SEGMENTS, BANDS, half)],
];
const variants = [
  ['', (m) => m],
  [', jittered along the surface (15 % of the shortest edge)', (m) => jitter(m, 1, 0.15)],
  [', jittered off the surface (radius ±1 %)', (m) => jitter(m, 2, 0, 0.01)],
];
const cases = [];
for (const [name, make] of base) {
  for (const half of [false, true]) {
    for (const [suffix, vary] of variants) cases.push({ name: `${name}, ${half ? 'half' : 'whole'}${suffix}`, mesh: vary(make(half)) });
  }
}

const fmt = (x) => (x < 0.005 ? '0' : x.toFixed(2));
const rows = [];
const wins = Object.fromEntries(NORMAL_WEIGHTINGS.map((w) => [w, 0]));
for (const c of cases) {
  const m = c.mesh;
  const errors = NORMAL_WEIGHTINGS.map((w) => sphereError(m, vertexNormals(m.positions, m.faceStart, m.indices, Math.PI, w)));
  const best = Math.min(...errors.map((e) => e.mean));
  errors.forEach((e, i) => { if (e.mean <= best + 1e-9) wins[NORMAL_WEIGHTINGS[i]]++; });
  rows.push(`| ${c.name} (${m.faceStart.length - 1} faces) | ${errors.map((e) => {
    const cell = `${fmt(e.mean)} / ${fmt(e.max)}`;
    return e.mean <= best + 1e-9 ? `**${cell}**` : cell;
  }).join(' | ')} |`);
}

// Time per call on a finer, uneven, jittered sphere.
const big = jitter(unevenSphere(128, 64), 3, 0.15);
const RUNS = 15, WARM = 5;
const times = NORMAL_WEIGHTINGS.map((w) => {
  const t = [];
  for (let i = 0; i < WARM + RUNS; i++) {
    const t0 = performance.now();
    vertexNormals(big.positions, big.faceStart, big.indices, Math.PI, w);
    const dt = performance.now() - t0;
    if (i >= WARM) t.push(dt);
  }
  t.sort((a, b) => a - b);
  return t[RUNS >> 1];
});
const creaseTimes = NORMAL_WEIGHTINGS.map((w) => {
  const t = [];
  for (let i = 0; i < WARM + RUNS; i++) {
    const t0 = performance.now();
    vertexNormals(big.positions, big.faceStart, big.indices, 0.5, w);
    if (i >= WARM) t.push(performance.now() - t0);
  }
  t.sort((a, b) => a - b);
  return t[RUNS >> 1];
});
const bigFaces = big.faceStart.length - 1, bigPoints = big.positions.length / 3;

const lines = [
  `${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}, Node ${process.version}. Unit spheres of ${SEGMENTS} meridians × ${BANDS} bands `
    + '(latitude–longitude; "uneven": bands and meridians alternate 1 : 3 in width and every other quad of every third band is cut in two). '
    + 'Mean / max angular error in degrees of the smooth vertex normals against the exact normal, one sample per vertex; best mean in bold.',
  '',
  `| object | ${NORMAL_WEIGHTINGS.join(' | ')} |`,
  `|---|${NORMAL_WEIGHTINGS.map(() => '---:').join('|')}|`,
  ...rows,
  `| time per call, creaseAngle π (${bigFaces} faces, ${bigPoints} points), ms | ${times.map((t) => t.toFixed(2)).join(' | ')} |`,
  `| time per call, creaseAngle 0.5, ms | ${creaseTimes.map((t) => t.toFixed(2)).join(' | ')} |`,
  '',
  `Best mean error in ${Object.entries(wins).map(([w, n]) => `${w}: ${n}`).join(', ')} of ${cases.length} objects. `
    + `Time: median of ${RUNS} runs after ${WARM} warm-up runs.`,
];
const text = lines.join('\n');
console.log(text);

if (process.argv.includes('--write')) {
  const file = 'BENCHMARKS.md';
  if (!readFileSync(file, 'utf8').includes('<!-- normals:start -->')) {
    writeFileSync(file, `${readFileSync(file, 'utf8').trimEnd()}\n\n## Vertex normals\n\n`
      + 'Generated normals for mesh geometry without a Normal node (`npm run bench:normals -- --write`).\n\n'
      + '<!-- normals:start -->\n<!-- normals:end -->\n');
  }
  writeSection(file, 'normals', text);
}
