// How close the gradients come to Gouraud shading. The reference is a
// z-buffer that interpolates the very same vertex colours linearly across
// each triangle of each face (test/reference/zbuffer.mjs, zbufferGouraud) —
// what a WebGL browser's Gouraud mode draws; the output is the SVG as
// shipped, rasterized by resvg. Compared over pixels well inside one face
// (the reference's 3 × 3 neighbourhood all that face), in 0–255 steps per
// channel. Flat shading against the same reference shows what the
// gradients buy.
//
//   npm run bench:shading [-- --write]
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import { View } from '../dist/pipeline/view.js';
import { shadeInto } from '../dist/shade/lighting.js';
import { frameToSvg } from '../dist/svg/string.js';
import { rasterize } from '../test/reference/compare.mjs';
import { zbufferGouraud } from '../test/reference/zbuffer.mjs';
import { median, orbitTiming } from './timing.mjs';
import { writeResults, writeSection } from './report.mjs';
import { Batches } from '../dist/pipeline/batch.js';
import { blob, lumpy } from './scenes.mjs';

const W = 400, H = 400, STEPS = 40;
const SCENES = ['seed', 'highlights', 'vertex-colors', 'creased-and-smooth', 'concave-face', 'point-and-spot-lights', 'golf'];
// meshes as users bring them (bench/scenes.mjs): every face its own normal, and a smooth blob
const MADE = { 'lumpy 10k': lumpy(10000), 'blob 10k': blob(10000, true) };


/** The vertex colour the renderer lights corner k of face f with (its own lighting, written out once). */
function vertexColour(renderer, state, view, headlight) {
  const out = new Float64Array(3);
  return (s, mesh, f, k, back) => {
    const v = mesh.indices[mesh.faceStart[f] + k], n = s.normal, o = s.object, nr = mesh.normals, p = mesh.positions;
    let nx = n[0] * nr[v * 3] + n[4] * nr[v * 3 + 1] + n[8] * nr[v * 3 + 2];
    let ny = n[1] * nr[v * 3] + n[5] * nr[v * 3 + 1] + n[9] * nr[v * 3 + 2];
    let nz = n[2] * nr[v * 3] + n[6] * nr[v * 3 + 1] + n[10] * nr[v * 3 + 2];
    const l = (back ? -1 : 1) / (Math.hypot(nx, ny, nz) || 1);
    nx *= l; ny *= l; nz *= l;
    const x = p[v * 3], y = p[v * 3 + 1], z = p[v * 3 + 2];
    const px = o[0] * x + o[4] * y + o[8] * z + o[12], py = o[1] * x + o[5] * y + o[9] * z + o[13], pz = o[2] * x + o[6] * y + o[10] * z + o[14];
    shadeInto(out, 0, s.material, nx, ny, nz, px, py, pz, view.eye, renderer.lights, headlight, s.lights, mesh.colors, v * 3);
    return [out[0], out[1], out[2]];
  };
}

function errors(state, options) {
  const r = new Renderer(state, options);
  const camera = cameraFor(state);
  r.render(camera, W, H);
  const view = new View();
  view.setup(camera, W, H);
  const headlight = state.navigationInfo?.headlight ?? true;
  const ref = zbufferGouraud(state, r, view, vertexColour(r, state, view, headlight));
  const out = rasterize(frameToSvg(r.frame, { precision: 1, background: null, title: '' })).pixels;
  const all = [];
  for (let y = 1; y < H - 1; y++) {
    for (let x = 1; x < W - 1; x++) {
      const i = y * W + x, id = ref.ids[i];
      if (id === 0 || out[i * 4 + 3] !== 255) continue;
      let pure = true;
      for (let dy = -1; dy <= 1 && pure; dy++) for (let dx = -1; dx <= 1; dx++) if (ref.ids[i + dy * W + dx] !== id) { pure = false; break; }
      if (!pure) continue;
      for (let ch = 0; ch < 3; ch++) all.push(Math.abs(out[i * 4 + ch] - Math.min(1, Math.max(0, ref.rgb[i * 3 + ch])) * 255));
    }
  }
  all.sort((a, b) => a - b);
  const s = r.frame.stats;
  // what the picture costs a browser: its elements (pipeline/batch.ts) and its gradient definitions (a patch's shared)
  const batches = new Batches();
  batches.build(r.frame);
  const defs = new Set();
  for (let i = 0; i < r.frame.count; i++) if (r.frame.paint[i] === 1) defs.add(r.frame.gradientKey[i] >= 0 ? `k${r.frame.gradientKey[i]}` : i);
  return {
    pixels: all.length / 3, mean: all.reduce((a, b) => a + b, 0) / all.length, p99: all[Math.floor(all.length * 0.99)], max: all[all.length - 1],
    polygonsIn: s.polygonsIn, drawn: s.drawn, gradients: s.gradients, pieces: s.shadingPieces, elements: batches.count, defs: defs.size,
  };
}


const rows = [];
for (const name of [...SCENES, ...Object.keys(MADE)]) {
  const state = new SceneState(parseX3D(MADE[name] ?? readFileSync(`scenes/${name}.x3d`, 'utf8'), { parser: 'xml' }));
  const gouraud = errors(state, {}), flat = errors(state, { shading: 'flat' });
  const tg = [], tf = [];
  for (let k = 0; k < 3; k++) { tg.push(orbitTiming(state, {}, W, H, STEPS)); tf.push(orbitTiming(state, { shading: 'flat' }, W, H, STEPS)); }
  rows.push({ name, gouraud, flat, msGouraud: median(tg), msFlat: median(tf) });
}

const lines = [];
lines.push(`${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}, Node ${process.version}; ${W} × ${H} px from each scene's first Viewpoint; output rasterized by resvg at the default precision (0.1 px).`);
lines.push('Error against Gouraud shading of the same vertex colours (z-buffer, each face a fan of triangles), in 0–255 steps per channel, over pixels well inside a face.');
lines.push('');
lines.push('Elements: what the live picture writes (polygons of one paint that may be painted in any order among themselves share one), and the gradient definitions (the faces of a patch share one).');
lines.push('');
lines.push('| scene | polygons in → drawn (gradients, pieces added) | Gouraud: elements, gradient definitions | Gouraud: error mean / p99 / max | flat: elements | flat: error mean / p99 / max | compute ms, flat → Gouraud |');
lines.push('|---|---:|---:|---:|---:|---:|---:|');
for (const r of rows) {
  const g = r.gouraud, f = r.flat;
  lines.push(`| ${MADE[r.name] ? r.name : `${r.name}.x3d`} | ${g.polygonsIn} → ${g.drawn} (${g.gradients}, ${g.pieces}) | ${g.elements}, ${g.defs} | ${g.mean.toFixed(2)} / ${g.p99.toFixed(1)} / ${g.max.toFixed(1)} | ${f.elements} | ${f.mean.toFixed(2)} / ${f.p99.toFixed(1)} / ${f.max.toFixed(1)} | ${r.msFlat.toFixed(2)} → ${r.msGouraud.toFixed(2)} (${(r.msGouraud / r.msFlat).toFixed(2)}×) |`);
}
const text = lines.join('\n');
console.log(text);
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'shading', text);
  writeResults('shading', rows);
}
