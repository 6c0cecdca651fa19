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
// turn by turn beside it, and writing the SVG text. Then in Debian's
// headless Chromium (frame-rate limit off): a live Viewer's camera change
// to the next animation frame (DOM, style, layout and paint included)
// against three.js SVGRenderer drawing the same lines and triangles on the
// same orbit, turn and turn about. Run with `npm run bench:lines`;
// `--write` puts the tables in BENCHMARKS.md.
import { cpus } from 'node:os';
import { chromium } from 'playwright-core';
import { CHROMIUM, FLAGS, UNTHROTTLED, serve } from '../test/helpers/browser-serve.mjs';
import { Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import { frameToSvg } from '../dist/svg/string.js';
import { orbit } from '../dist/ui/navigate.js';
import { writeSection } from './report.mjs';
import { bumpy, cloud } from './scenes.mjs';

const STEPS = Number(process.env.STEPS ?? 60);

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

// ── Chromium: the live picture against three.js SVGRenderer ──
const TURNS = 5, FRAMES = 6, YAW = (2 * Math.PI) / 120;
const PAGE = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<script src="/dist/x3d-svg.iife.js"></script>
<script type="importmap">{"imports":{"three":"/node_modules/three/build/three.module.js","three/addons/":"/node_modules/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { SVGRenderer } from 'three/addons/renderers/SVGRenderer.js';
window.makeThree = (host, points, tris, edges) => {
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.3));
  const sun = new THREE.DirectionalLight(0xffffff, 1); sun.position.set(0, 0, 1); scene.add(sun);
  const pos = new THREE.Float32BufferAttribute(points, 3);
  if (tris.length) {
    const g = new THREE.BufferGeometry(); g.setAttribute('position', pos); g.setIndex(tris); g.computeVertexNormals();
    scene.add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: 0x99b3cc })));
  }
  const l = new THREE.BufferGeometry(); l.setAttribute('position', pos); l.setIndex(edges);
  scene.add(new THREE.LineSegments(l, new THREE.LineBasicMaterial({ color: 0x1a1a1a })));
  const camera = new THREE.PerspectiveCamera(45, 800 / 600, 0.1, 100);
  const r = new SVGRenderer(); r.setSize(800, 600); r.setPrecision(1); host.append(r.domElement);
  let angle = 0;
  return { orbit(yaw) { angle += yaw; camera.position.set(8 * Math.sin(angle), 0, 8 * Math.cos(angle)); camera.lookAt(0, 0, 0); r.render(scene, camera); } };
};
window.ready = true;
</script><body style="margin:0"></body>`;

const bumpyEdges = (m) => m.edges.split(' ').filter((t) => t !== '-1').map(Number);
const bumpyTris = (m) => m.tris.split(' ').filter((t) => t !== '-1').map(Number);
const browserRows = [
  [scenes[0][0], scenes[0][1], { points: mesh.pts.split(' ').map(Number), tris: [], edges: bumpyEdges(mesh) }],
  [scenes[1][0], scenes[1][1], { points: mesh.pts.split(' ').map(Number), tris: bumpyTris(mesh), edges: bumpyEdges(mesh) }],
];
const site = await serve('.', { '/lines.html': PAGE });
const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...FLAGS, ...UNTHROTTLED] });
const page = await browser.newPage({ viewport: { width: 820, height: 620 } });
page.on('pageerror', (e) => { console.error(String(e)); process.exitCode = 1; });
await page.goto(`${site.url}/lines.html`);
await page.waitForFunction(() => window.ready);
log(`\nIn headless Chromium ${browser.version()} (frame-rate limit off), 800 × 600: a camera change to the next animation frame, in ms (median of ${TURNS} turns of ${FRAMES} frames each, after a warm-up turn, the two taking turns); three.js SVGRenderer draws a <path> per segment and hides nothing, x3d-svg a <path> per stroke style.\n`);
log('| scene | x3d-svg frame ms | three.js frame ms | three.js ÷ x3d-svg |');
log('|---|---:|---:|---:|');
for (const [label, text, data] of browserRows) {
  await page.evaluate(([t, d]) => {
    window.hosts = [0, 1].map(() => { const h = document.createElement('div'); h.style.display = 'none'; document.body.append(h); return h; });
    const v = new window.X3DSVG.Viewer(window.hosts[0], { width: 800, height: 600, adaptive: false, interactive: false });
    v.load(t);
    window.runs = [(yaw) => { v.orbit(yaw, 0); v.render(); }, window.makeThree(window.hosts[1], d.points, d.tris, d.edges).orbit];
    window.viewer = v;
  }, [text, data]);
  const run = (k) => page.evaluate(async ([k, frames, yaw]) => {
    const next = () => new Promise((ok) => requestAnimationFrame(() => ok()));
    window.hosts.forEach((h, i) => { h.style.display = i === k ? '' : 'none'; });
    await next();
    const t0 = performance.now();
    for (let i = 0; i < frames; i++) { window.runs[k](yaw); await next(); }
    return (performance.now() - t0) / frames;
  }, [k, FRAMES, YAW]);
  await run(0); await run(1);
  const ours = [], theirs = [], ratios = [];
  for (let t = 0; t < TURNS; t++) {
    const got = [0, 0];
    for (const k of t % 2 ? [1, 0] : [0, 1]) got[k] = await run(k);
    ours.push(got[0]); theirs.push(got[1]); ratios.push(got[1] / got[0]);
  }
  await page.evaluate(() => { window.viewer.destroy(); for (const h of window.hosts) h.remove(); });
  log(`| ${label} | ${median(ours).toFixed(1)} | ${median(theirs).toFixed(1)} | ${median(ratios).toFixed(2)} |`);
}
await browser.close();
await site.close();

if (process.argv.includes('--write')) writeSection('BENCHMARKS.md', 'lines', out.join('\n'));
