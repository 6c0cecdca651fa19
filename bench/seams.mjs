// Seams between polygons: crack pixels along interior edges (darker than
// the faces on both sides, test/reference/seams.mjs) in the picture as
// rasterized by resvg, for each seam overlap; how far the outline moved
// (pixel centres gained and lost at the outline, per outline pixel); and
// what the overlap costs in compute time, measured side by side.
//
//   npm run bench:seams [-- --write]
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import { frameToSvg } from '../dist/svg/string.js';
import { idSvg, rasterize } from '../test/reference/compare.mjs';
import { countCracks, interiorEdges } from '../test/reference/seams.mjs';
import { median, orbitTiming } from './timing.mjs';
import { writeResults, writeSection } from './report.mjs';

const W = 400, H = 400, OVERLAPS = [0, 0.25, 0.5, 0.75], STEPS = 40;
const lit = (g) => `<X3D><Scene><Transform rotation="1 0 0 0.5"><Shape><Appearance><Material/></Appearance>${g}</Shape></Transform></Scene></X3D>`;
const SCENES = [
  ['sphere', lit('<Sphere/>')],
  ['cylinder', lit('<Cylinder radius="0.8"/>')],
  ['cone', lit('<Cone/>')],
  ...['seed', 'highlights', 'creased-and-smooth', 'concave-face', 'golf', 'vertex-colors'].map((n) => [`${n}.x3d`, readFileSync(`scenes/${n}.x3d`, 'utf8')]),
  // meshes and refined meshes, and a cluster of shapes standing in a floor under a spot light (bench/held-out)
  ...['faceset', 'sphere-inside', 'box-specular', 'spotlight'].map((n) => [`held-out/${n}.x3d`, readFileSync(`bench/held-out/${n}.x3d`, 'utf8')]),
];


/** At least 8 of the 5 × 5 pixels around i are uncovered: i is at the shape's outside. */
function outside(cover, i, w, h) {
  const x = i % w, y = (i - x) / w;
  let empty = 0;
  for (let dy = -2; dy <= 2; dy++) {
    for (let dx = -2; dx <= 2; dx++) {
      const xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= w || yy >= h || cover[yy * w + xx] === 0) empty++;
    }
  }
  return empty >= 8;
}

function frameOf(state, options) {
  const r = new Renderer(state, options);
  r.render(cameraFor(state), W, H);
  return r;
}

function coverage(frame) {
  const px = rasterize(idSvg(frame, 1)).pixels, out = new Uint8Array(W * H);
  for (let i = 0; i < out.length; i++) out[i] = px[i * 4 + 3] > 0 ? 1 : 0;
  return out;
}


const rows = [];
for (const shading of ['gouraud', 'flat']) {
  for (const [name, text] of SCENES) {
    const state = new SceneState(parseX3D(text, { parser: 'xml' }));
    const bare = frameOf(state, { shading, seamOverlap: 0 });
    const edges = interiorEdges(bare.frame);
    const bareCover = coverage(bare.frame);
    let rim = 0;
    for (let i = W + 1; i < W * H - W - 1; i++) {
      if (bareCover[i] === 1 && (bareCover[i - 1] === 0 || bareCover[i + 1] === 0 || bareCover[i - W] === 0 || bareCover[i + W] === 0)) rim++;
    }
    const cracks = {}, moved = {};
    for (const overlap of OVERLAPS) {
      const r = overlap === 0 ? bare : frameOf(state, { shading, seamOverlap: overlap });
      const image = rasterize(frameToSvg(r.frame, { precision: 1, background: '#000000', title: '' }));
      const c = countCracks(image, edges);
      cracks[overlap] = { cracks: c.cracks, pixels: c.pixels };
      const cover = coverage(r.frame);
      let gained = 0, lost = 0;
      for (let i = 0; i < cover.length; i++) {
        // a pixel gained next to the outside (not one of the odd pixel centres that rounding
        // coordinates to 0.1 px leaves between two polygons inside the shape)
        if (cover[i] > bareCover[i] && outside(bareCover, i, W, H)) gained++;
        if (cover[i] < bareCover[i]) lost++;
      }
      moved[overlap] = { gained: gained / rim, lost: lost / rim };
    }
    // side by side, alternating, to share the machine's noise
    const t0 = [], t5 = [];
    for (let k = 0; k < 3; k++) {
      t0.push(orbitTiming(state, { shading, seamOverlap: 0 }, W, H, STEPS));
      t5.push(orbitTiming(state, { shading, seamOverlap: 0.5 }, W, H, STEPS));
    }
    rows.push({ shading, name, edgePixels: cracks[0].pixels, cracks, moved, ms0: median(t0), ms5: median(t5) });
  }
}

const lines = [];
lines.push(`${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}, Node ${process.version}; ${W} × ${H} px from each scene's first Viewpoint, rasterized by resvg.`);
lines.push('A crack pixel lies on an edge two polygons of one shape share and is darker than the picture 2 px to either side by more than 3 of 255 (on black).');
lines.push('Outline moved: pixel centres at the outside covered with the overlap and not without it (and those lost), per pixel of the outline. With the overlap,',
  'small closed convex shapes are drawn masked by their outline (pipeline/outlines.ts), and a Sphere\'s, Cylinder\'s or Cone\'s is its true outline, outside',
  'the tessellated one by up to the tolerance: that is the sphere\'s, cylinder\'s and cone\'s "out"; the faces\' own outline moves by 0.05 px or less (test/pipeline/seams.test.ts).',
  'The compute time at 0.5 px includes the masks\' outlines.');
lines.push('');
lines.push(`| shading | scene | edge pixels | crack pixels at overlap ${OVERLAPS.map((o) => `${o} px`).join(' / ')} | outline moved at 0.5 px: out / in (px per outline pixel) | compute ms, overlap 0 → 0.5 px |`);
lines.push('|---|---|---:|---:|---:|---:|');
for (const r of rows) {
  lines.push(`| ${r.shading} | ${r.name} | ${r.edgePixels} | ${OVERLAPS.map((o) => r.cracks[o].cracks).join(' / ')} | ${r.moved[0.5].gained.toFixed(3)} / ${r.moved[0.5].lost.toFixed(3)} | ${r.ms0.toFixed(2)} → ${r.ms5.toFixed(2)} (${(r.ms5 / r.ms0).toFixed(2)}×) |`);
}
const text = lines.join('\n');
console.log(text);
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'seams', text);
  writeResults('seams', rows);
}
