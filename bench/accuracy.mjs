// Run time against error: every rendering configuration on a set of scenes
// and camera views, timed per camera change and compared with the analytic
// reference (test/reference/raycast.mjs; metrics in test/reference/compare.mjs).
// Prints one table, marks the Pareto front of (time, image error), and says
// where the default configuration stands.
//
//   npm run bench:accuracy            (add -- --write to update BENCHMARKS.md)
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import { frameToSvg } from '../dist/svg/string.js';
import { orbit } from '../dist/ui/navigate.js';
import { compare, coverageSvg, idSvg, rasterize } from '../test/reference/compare.mjs';
import { raycast } from '../test/reference/raycast.mjs';
import { writeResults, writeSection } from './report.mjs';

const W = 320, H = 240, SAMPLES = 3, STEPS = Number(process.env.STEPS ?? 60);
const SCENES = ['seed.x3d', 'timing-spheres-10-cone.x3d', 'golf.x3d', 'interlocking-bars.x3d', 'pierced-box.x3d', 'many-spheres.x3d', 'creased-and-smooth.x3d', 'vertex-colors.x3d', 'point-and-spot-lights.x3d'];
const VIEWS = [[0, 0], [0.7, 0.25], [2.2, -0.35]]; // orbit (yaw, pitch) from the bound Viewpoint
const CONFIGS = [
  { name: 'seed tessellation', options: { tessellation: 'seed' } },
  { name: '8 segments', options: { tessellation: { segments: 8 } } },
  { name: '16 segments', options: { tessellation: { segments: 16 } } },
  { name: '32 segments', options: { tessellation: { segments: 32 } } },
  { name: 'auto, 2 px', options: { tolerancePx: 2 } },
  { name: 'auto, 1 px', options: { tolerancePx: 1 } },
  { name: 'auto, 0.5 px (default)', options: {}, isDefault: true },
  { name: "auto, 0.5 px, painter's order", options: { visibility: 'painter' } },
  { name: "16 segments, painter's order", options: { tessellation: { segments: 16 }, visibility: 'painter' } },
  { name: 'auto, 0.5 px, flat shading', options: { shading: 'flat' } },
  { name: '16 segments, flat shading', options: { tessellation: { segments: 16 }, shading: 'flat' } },
  { name: 'auto, 0.5 px, no seam overlap', options: { seamOverlap: 0 } },
  { name: 'auto, 0.25 px', options: { tolerancePx: 0.25 } },
  { name: 'auto, 0.1 px', options: { tolerancePx: 0.1 } },
];

const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
const mean = (a) => a.reduce((s, x) => s + x, 0) / a.length;

function cameraAt(state, [yaw, pitch]) {
  const c = cameraFor(state);
  orbit(c, c.centerOfRotation, yaw, pitch);
  return c;
}

// The references, once per scene and view.
const scenes = SCENES.map((file) => {
  const state = new SceneState(parseX3D(readFileSync(`scenes/${file}`, 'utf8'), { parser: 'xml' }));
  // meshes are cast as the renderer tessellates them (mesh tessellation does not depend on the view)
  const meshes = new Renderer(state);
  meshes.render(cameraFor(state), W, H);
  return { file, state, refs: VIEWS.map((v) => raycast(state, cameraAt(state, v), W, H, { samples: SAMPLES, meshOf: (s) => meshes.meshOf(s.id) })) };
});

/**
 * Compute time per camera change for every configuration, per scene: the
 * median along an orbit. The configurations take turns camera change by
 * camera change, so the shared machine's slow spells fall on all of them
 * alike rather than on whichever was running.
 */
function timeAll(configs) {
  const perScene = configs.map(() => []);
  for (const { state } of scenes) {
    const renderers = configs.map((c) => new Renderer(state, c.options));
    const cams = configs.map(() => cameraFor(state));
    const times = configs.map(() => []);
    for (let i = 0; i < STEPS + 10; i++) {
      configs.forEach((_, k) => {
        orbit(cams[k], cams[k].centerOfRotation, (2 * Math.PI) / STEPS, 0);
        const t0 = performance.now();
        renderers[k].render(cams[k], W, H);
        if (i >= 10) times[k].push(performance.now() - t0);
      });
    }
    configs.forEach((_, k) => perScene[k].push(median(times[k])));
  }
  return perScene;
}

function run(config, times) {
  const per = [];
  scenes.forEach(({ file, state, refs }, n) => {
    const r = new Renderer(state, config.options);
    const metrics = VIEWS.map((v, k) => {
      r.render(cameraAt(state, v), W, H);
      // the output as shipped: default precision (1 decimal) for the picture and its object IDs
      const drawn = rasterize(frameToSvg(r.frame, { precision: 1, background: null, title: '' }));
      const m = compare(refs[k], drawn, rasterize(idSvg(r.frame, 1)), rasterize(coverageSvg(r.frame, 1)));
      return { ...m, polygons: r.frame.stats.polygonsIn };
    });
    per.push({ file, ms: times[n], ...Object.fromEntries(['imageError', 'wrongObject', 'wrongInterior', 'silhouettePx', 'meanColor', 'p99Color', 'polygons'].map((k) => [k, mean(metrics.map((m) => m[k]))])) });
  });
  const agg = (k) => mean(per.map((p) => p[k]));
  return { ...config, per, ms: agg('ms'), imageError: agg('imageError'), wrongObject: agg('wrongObject'), wrongInterior: agg('wrongInterior'), silhouettePx: agg('silhouettePx'), meanColor: agg('meanColor'), p99Color: agg('p99Color'), polygons: agg('polygons') };
}

// warm up the JIT on every configuration, then measure
timeAll(CONFIGS);
const timed = timeAll(CONFIGS);
const results = CONFIGS.map((c, k) => run(c, timed[k]));
for (const a of results) {
  a.front = !results.some((b) => b !== a && b.ms <= a.ms && b.imageError <= a.imageError && (b.ms < a.ms || b.imageError < a.imageError));
}
const def = results.find((r) => r.isDefault);

const lines = [];
lines.push(`${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}, Node ${process.version}; ${W} × ${H} px, reference ${SAMPLES}×${SAMPLES} samples per pixel;`);
lines.push(`scenes: ${SCENES.join(', ')}; ${VIEWS.length} views each. Visibility exact and shading Gouraud unless a row says otherwise. The reference lights every pixel with the exact normal (per-pixel lighting), so its colour error includes what Gouraud's interpolation between vertices leaves out. Meshes are cast as the triangles they are, lit per pixel with their interpolated normals; point and spot lights are in the set.`);
lines.push('');
lines.push('| configuration | polygons (mean) | compute ms / camera change | image error (0–255) | wrong object (all / away from outlines) | silhouette px | colour error mean / p99 | Pareto front |');
lines.push('|---|---:|---:|---:|---:|---:|---:|:---:|');
for (const r of results) {
  lines.push(`| ${r.name} | ${r.polygons.toFixed(0)} | ${r.ms.toFixed(3)} | ${r.imageError.toFixed(2)} | ${(r.wrongObject * 100).toFixed(2)} % / ${(r.wrongInterior * 100).toFixed(2)} % | ${r.silhouettePx.toFixed(3)} | ${r.meanColor.toFixed(2)} / ${r.p99Color.toFixed(1)} | ${r.front ? '●' : ''} |`);
}
lines.push('');
lines.push(`The default (${def.name}) is ${def.front ? 'on' : 'NOT on'} the Pareto front of compute time against image error.`);
lines.push('');
lines.push('Per scene, default configuration:');
lines.push('');
lines.push('| scene | polygons | compute ms | image error | wrong object (all / away from outlines) | silhouette px | colour error mean / p99 |');
lines.push('|---|---:|---:|---:|---:|---:|---:|');
for (const p of def.per) {
  lines.push(`| ${p.file} | ${p.polygons.toFixed(0)} | ${p.ms.toFixed(3)} | ${p.imageError.toFixed(2)} | ${(p.wrongObject * 100).toFixed(2)} % / ${(p.wrongInterior * 100).toFixed(2)} % | ${p.silhouettePx.toFixed(3)} | ${p.meanColor.toFixed(2)} / ${p.p99Color.toFixed(1)} |`);
}
const text = lines.join('\n');
console.log(text);
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'accuracy', text);
  writeResults('accuracy', results.map(({ per, options, ...r }) => r));
}
