// The line stage's cost on wireframes of 100k segments: an irregular mesh
// (a sphere of 200 × 166 quads split into triangles, its points pushed in
// and out by seeded noise), its edges as one IndexedLineSet —
//   alone (nothing hides the lines),
//   over the mesh they outline (each edge lies on two faces: the polygon
//     offset keeps it drawn, and every edge is tested against the faces),
//   and a cloud of random segments through and behind the mesh (most of it
//     hidden, in many pieces).
// Per scene, the median over an orbit of: compute (the whole frame, faces
// and lines), the same scene's faces alone (its lines left out) measured
// turn by turn beside it, and writing the SVG text. Run with
// `npm run bench:lines`; `--write` puts the table in BENCHMARKS.md.
import { cpus } from 'node:os';
import { Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import { frameToSvg } from '../dist/svg/string.js';
import { orbit } from '../dist/ui/navigate.js';
import { writeSection } from './report.mjs';

const STEPS = Number(process.env.STEPS ?? 60);

function random(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

/** The bumpy sphere: points, triangles and unique edges. */
function bumpy(cols, rows) {
  const rnd = random(7), pts = [], tris = [], edges = new Set();
  for (let r = 0; r <= rows; r++) {
    for (let c = 0; c < cols; c++) {
      const th = (r / rows) * Math.PI, ph = (c / cols) * 2 * Math.PI;
      const k = 2 * (1 + 0.08 * Math.sin(5 * th) * Math.cos(7 * ph) + 0.02 * (rnd() - 0.5));
      pts.push(k * Math.sin(th) * Math.cos(ph), k * Math.cos(th), k * Math.sin(th) * Math.sin(ph));
    }
  }
  const id = (r, c) => r * cols + (c % cols);
  const edge = (a, b) => edges.add(a < b ? `${a} ${b}` : `${b} ${a}`);
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < cols; c++) {
      const a = id(r, c), b = id(r + 1, c), d = id(r + 1, c + 1), e = id(r, c + 1);
      tris.push(a, b, d, -1, a, d, e, -1);
      edge(a, b); edge(b, d); edge(d, a); edge(a, e); edge(d, e);
    }
  }
  return { pts: pts.map((v) => v.toFixed(5)).join(' '), tris: tris.join(' '), edges: [...edges].map((e) => `${e} -1`).join(' '), edgeCount: edges.size };
}

function cloud(n) {
  const rnd = random(11), pts = [], idx = [];
  for (let i = 0; i < n; i++) {
    const x = (rnd() - 0.5) * 6, y = (rnd() - 0.5) * 6, z = (rnd() - 0.5) * 6;
    pts.push(x, y, z, x + (rnd() - 0.5) * 0.4, y + (rnd() - 0.5) * 0.4, z + (rnd() - 0.5) * 0.4);
    idx.push(2 * i, 2 * i + 1, -1);
  }
  return { pts: pts.map((v) => v.toFixed(4)).join(' '), idx: idx.join(' ') };
}

const mesh = bumpy(200, 166);
const face = `<Shape><Appearance><Material diffuseColor='0.6 0.7 0.8'/></Appearance><IndexedFaceSet creaseAngle='1' coordIndex='${mesh.tris}'><Coordinate DEF='P' point='${mesh.pts}'/></IndexedFaceSet></Shape>`;
const wire = `<Shape><Appearance><Material emissiveColor='0.1 0.1 0.1'/></Appearance><IndexedLineSet coordIndex='${mesh.edges}'><Coordinate USE='P'/></IndexedLineSet></Shape>`;
const wireAlone = wire.replace("<Coordinate USE='P'/>", `<Coordinate point='${mesh.pts}'/>`);
const small = bumpy(100, 50);
const smallFace = `<Shape><Appearance><Material diffuseColor='0.6 0.7 0.8'/></Appearance><IndexedFaceSet creaseAngle='1' coordIndex='${small.tris}'><Coordinate point='${small.pts}'/></IndexedFaceSet></Shape>`;
const c = cloud(100000);
const cloudShape = `<Shape><Appearance><Material emissiveColor='1 0.8 0.3'/></Appearance><IndexedLineSet coordIndex='${c.idx}'><Coordinate point='${c.pts}'/></IndexedLineSet></Shape>`;
const doc = (body) => `<X3D><Scene><Viewpoint position='0 0 8'/>${body}</Scene></X3D>`;

const scenes = [
  [`the bumpy sphere's ${mesh.edgeCount.toLocaleString('en-US')} edges, alone`, doc(wireAlone), null],
  [`the same edges over its ${(mesh.tris.split(' -1').length - 1).toLocaleString('en-US')} triangles`, doc(face + wire), doc(face)],
  [`100,000 random segments through a ${(small.tris.split(' -1').length - 1).toLocaleString('en-US')}-triangle bumpy sphere`, doc(smallFace + cloudShape), doc(smallFace)],
];

function median(a) {
  const s = [...a].sort((x, y) => x - y);
  return s[Math.floor(s.length / 2)];
}

function setup(text) {
  const state = new SceneState(parseX3D(text, { parser: 'xml' }));
  return { state, renderer: new Renderer(state), camera: cameraFor(state) };
}

const out = [];
const log = (line) => { out.push(line); console.log(line); };
log(`Machine: ${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}, Node ${process.version}. 800 × 600 px, median of ${STEPS} camera changes along an orbit (after 10 to warm up); times in ms.\n`);
log('| scene | segments in view | pieces drawn | stroke paths | tests per frame | compute | faces alone | lines\' share | SVG text |');
log('|---|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const [label, text, facesOnly] of scenes) {
  const a = setup(text), b = facesOnly ? setup(facesOnly) : null;
  const compute = [], faces = [], write = [];
  let stats = null, pieces = 0, paths = 0;
  for (let i = 0; i < STEPS + 10; i++) {
    for (const x of b ? [a, b] : [a]) orbit(x.camera, x.camera.centerOfRotation, (2 * Math.PI) / STEPS, 0.4 / STEPS);
    const t0 = performance.now();
    a.renderer.render(a.camera, 800, 600);
    const t1 = performance.now();
    const svg = frameToSvg(a.renderer.frame, { precision: 1, background: '#000000', title: '' });
    const t2 = performance.now();
    let tf = 0;
    if (b) { const t3 = performance.now(); b.renderer.render(b.camera, 800, 600); tf = performance.now() - t3; }
    if (i < 10) continue;
    compute.push(t1 - t0); write.push(t2 - t1); faces.push(tf);
    stats = a.renderer.frame.stats;
    pieces = a.renderer.frame.strokes.count;
    paths = (svg.match(/<path /g) ?? []).length;
  }
  const m = median(compute), f = b ? median(faces) : 0;
  log(`| ${label} | ${stats.segments.toLocaleString('en-US')} | ${pieces.toLocaleString('en-US')} | ${paths} | ${stats.strokeTests.toLocaleString('en-US')} | ${m.toFixed(1)} | ${b ? f.toFixed(1) : '—'} | ${b ? `${(100 * (m - f) / m).toFixed(0)} %` : '100 %'} | ${median(write).toFixed(1)} |`);
}

if (process.argv.includes('--write')) writeSection('BENCHMARKS.md', 'lines', out.join('\n'));
