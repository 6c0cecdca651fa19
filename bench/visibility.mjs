// Exact visibility against painter's order, per scene size: the time to
// build the structure, the time to traverse it per camera change beside the
// time painter's order takes to sort, the whole compute time per camera
// change in both modes, and the fragments splitting adds. Then the wrong-
// pixel figures against the z-buffer reference on the 300 random scenes of
// the test suite. Run with `npm run bench:visibility` (builds first);
// `-- --write` also updates BENCHMARKS.md.
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { Camera, Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import * as quat from '../dist/math/quat.js';
import { View } from '../dist/pipeline/view.js';
import { orbit } from '../dist/ui/navigate.js';
import { ExactVisibility } from '../dist/visibility/exact.js';
import { paintersOrder } from '../dist/visibility/painter.js';
import { randomCamera, randomScene, rng } from '../test/reference/random-scenes.mjs';
import { frameIds, idDifference, zbufferIds } from '../test/reference/zbuffer.mjs';
import { writeResults, writeSection } from './report.mjs';

const STEPS = Number(process.env.STEPS ?? 60);
const WARM_UP = 20;
const now = () => performance.now();
const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor(s.length / 2)]; };
const shape = (t, g, c) => `<Transform ${t}><Shape><Appearance><Material diffuseColor="${c}"/></Appearance>${g}</Shape></Transform>`;

/** Spheres on a grid, none touching: nothing to split. */
function apart(count) {
  const side = Math.ceil(Math.cbrt(count));
  let body = '';
  for (let i = 0; i < count; i++) {
    const x = i % side, y = Math.floor(i / side) % side, z = Math.floor(i / side / side);
    body += shape(`translation="${x * 1.2} ${y * 1.2} ${z * 1.2}"`, '<Sphere radius="0.5"/>', '0.8 0.5 0.3');
  }
  return body;
}

/** Groups of two or three intersecting, rotated primitives on a grid. */
function intersecting(groups, seed = 1) {
  const r = rng(seed);
  const side = Math.ceil(Math.cbrt(groups));
  const kinds = ['<Box size="0.9 0.6 0.7"/>', '<Sphere radius="0.5"/>', '<Cylinder radius="0.25" height="1.4"/>', '<Cone bottomRadius="0.4" height="1.2"/>'];
  let body = '';
  for (let i = 0; i < groups; i++) {
    const cx = (i % side) * 2.4, cy = (Math.floor(i / side) % side) * 2.4, cz = Math.floor(i / side / side) * 2.4;
    const n = 2 + Math.floor(r() * 2);
    for (let k = 0; k < n; k++) {
      const p = [cx + (r() - 0.5) * 0.6, cy + (r() - 0.5) * 0.6, cz + (r() - 0.5) * 0.6];
      const axis = [r() - 0.5, r() - 0.5, r() - 0.5], l = Math.hypot(...axis) || 1;
      body += shape(`translation="${p.map((v) => v.toFixed(3)).join(' ')}" rotation="${axis.map((a) => (a / l).toFixed(3)).join(' ')} ${(r() * 3).toFixed(3)}"`,
        kinds[Math.floor(r() * 4)], `${r().toFixed(2)} ${r().toFixed(2)} ${r().toFixed(2)}`);
    }
  }
  return body;
}

const x3d = (body) => `<X3D profile="Interchange" version="3.3"><Scene>${body}</Scene></X3D>`;

function measure(name, text, tessellation) {
  const scene = new SceneState(parseX3D(text, { parser: 'xml' }));
  const exact = new Renderer(scene, { visibility: 'exact', tessellation });
  const painter = new Renderer(scene, { visibility: 'painter', tessellation });
  const cams = [cameraFor(scene), cameraFor(scene)];
  const b = scene.bounds();
  const centre = b.slice(0, 3);
  for (const c of cams) {
    // fit the scene, looking at it from a corner
    c.position.set([centre[0] + b[3] * 1.6, centre[1] + b[3] * 1.1, centre[2] + b[3] * 2.2]);
    quat.lookRotation(c.orientation, -1.6, -1.1, -2.2, 0, 1, 0);
  }
  exact.render(cams[0], 800, 600);
  painter.render(cams[1], 800, 600);
  const faces = exact.frame.stats.polygonsIn - exact.frame.stats.splits;
  const fragments = exact.frame.stats.polygonsIn;

  // build: the whole structure from scratch, for the meshes of this view
  const meshes = exact.meshes;
  const builds = [];
  for (let k = 0; k < 5; k++) {
    const fresh = new ExactVisibility();
    const t0 = now();
    fresh.prepare(scene, meshes);
    builds.push(now() - t0);
  }
  // Each order is timed on its own renderer's structures, right after that
  // renderer drew the same camera (its data as warm as the pipeline leaves
  // it), then once more straight after ("repeated": everything in cache).
  const x = exact.exact;
  const view = new View();
  const traverseOnce = () => {
    x.traverse(view, exact.visible);
    for (let i = 0; i < x.count; i++) {
      const c = x.itemCluster(x.order[i]);
      if (c >= 0) x.clusterOrder(c, view);
    }
  };
  const traverse = [], again = [], sort = [], sortAgain = [], computeExact = [], computePainter = [];
  // the first WARM_UP steps are not timed: compiled code, not its tiers, is measured
  for (let k = -WARM_UP; k < STEPS; k++) {
    for (const c of cams) orbit(c, centre, (2 * Math.PI) / STEPS, 0.002);
    exact.render(cams[0], 800, 600);
    view.setup(cams[0], 800, 600);
    let t0 = now();
    traverseOnce();
    const t1 = now();
    traverseOnce();
    const t2 = now();
    painter.render(cams[1], 800, 600);
    const t3 = now();
    paintersOrder(painter.frame);
    const t4 = now();
    paintersOrder(painter.frame);
    const t5 = now();
    if (k < 0) continue;
    computeExact.push(exact.frame.stats.computeMs);
    computePainter.push(painter.frame.stats.computeMs);
    traverse.push(t1 - t0); again.push(t2 - t1); sort.push(t4 - t3); sortAgain.push(t5 - t4);
  }
  return {
    name, shapes: scene.shapes.length, faces, fragments, clusters: exact.frame.stats.clusters, sorted: exact.frame.stats.clustersSorted,
    buildMs: median(builds), traverseMs: median(traverse), traverseAgainMs: median(again), sortMs: median(sort), sortAgainMs: median(sortAgain),
    sortedPolygons: painter.frame.count,
    exactMs: median(computeExact), painterMs: median(computePainter),
  };
}

function accuracy(tessellation) {
  const total = { exact: [0, 0, 0], painter: [0, 0, 0], faces: 0, fragments: 0, worst: 1 };
  for (let seed = 1; seed <= 300; seed++) {
    const state = new SceneState(parseX3D(randomScene(seed), { parser: 'xml' }));
    const c = randomCamera(seed);
    const camera = new Camera();
    camera.position.set(c.position);
    quat.lookRotation(camera.orientation, c.look[0], c.look[1], c.look[2], 0, 1, 0);
    camera.near = 0.05;
    for (const mode of ['exact', 'painter']) {
      // the order alone: no seam overlap, whose sub-pixel reach is measured by bench:seams
      const r = new Renderer(state, { visibility: mode, tessellation, seamOverlap: 0 });
      r.render(camera, 128, 128);
      const view = new View();
      view.setup(camera, 128, 128);
      const d = idDifference(zbufferIds(state, r, view), frameIds(r.frame), 128, 128);
      total[mode][0] += d.covered; total[mode][1] += d.wrong; total[mode][2] += d.interior;
      if (mode === 'exact') {
        const st = r.frame.stats, faces = st.polygonsIn - st.splits;
        total.faces += faces; total.fragments += st.polygonsIn;
        total.worst = Math.max(total.worst, st.polygonsIn / faces);
      }
    }
  }
  return total;
}

const rows = [];
for (const [file, label] of [['golf.x3d', 'golf ball, tee, green'], ['interlocking-bars.x3d', 'three interlocking bars'], ['pierced-box.x3d', 'box pierced by a cylinder']]) {
  rows.push(measure(label, readFileSync(`scenes/${file}`, 'utf8'), 'auto'));
}
for (const [count, seg] of [[4, 24], [35, 24], [174, 24], [347, 24]]) rows.push(measure(`${count} spheres apart`, x3d(apart(count)), { segments: seg }));
for (const [groups, seg] of [[8, 16], [60, 20], [150, 32], [300, 32]]) rows.push(measure(`${groups} groups of intersecting shapes`, x3d(intersecting(groups)), { segments: seg }));

const fmt = (v, d = 2) => v.toFixed(d);
const table = [
  '| scene | shapes | polygons | fragments (×) | clusters | build ms | traverse ms: after its render / repeated | painter sort ms: after its render / repeated | traverse ÷ sort | compute ms exact | compute ms painter |',
  '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
  ...rows.map((r) => `| ${r.name} | ${r.shapes} | ${r.faces} | ${r.fragments} (${fmt(r.fragments / r.faces)}) | ${r.clusters}${r.sorted ? ` (${r.sorted} sorted)` : ''} | ${fmt(r.buildMs, 1)} | ${fmt(r.traverseMs, 3)} / ${fmt(r.traverseAgainMs, 3)} | ${fmt(r.sortMs, 3)} / ${fmt(r.sortAgainMs, 3)} | ${fmt(r.traverseMs / r.sortMs)} / ${fmt(r.traverseAgainMs / r.sortAgainMs)} | ${fmt(r.exactMs)} | ${fmt(r.painterMs)} |`),
];
const fixed = accuracy({ segments: 12 }), auto = accuracy('auto');
const pct = (t) => `${(100 * t[1] / t[0]).toFixed(3)} %`;
const acc = [
  '| tessellation | pixels covered | exact: wrong | exact: wrong away from edges | painter: wrong | fragments: all scenes (worst scene) |',
  '|---|---:|---:|---:|---:|---:|',
  ...[['12 segments', fixed], ['auto', auto]].map(([name, t]) =>
    `| ${name} | ${t.exact[0]} | ${pct(t.exact)} | ${t.exact[2]} | ${pct(t.painter)} | ${fmt(t.fragments / t.faces)}× (${fmt(t.worst)}×) |`),
];
const machine = `${cpus().length} × ${cpus()[0]?.model ?? 'unknown CPU'}, Node ${process.versions.node}`;
const body = [
  `Machine: ${machine}. 800 × 600 px, ${STEPS} camera changes around each scene; medians. `
  + `after ${WARM_UP} untimed camera changes. `
  + '"traverse" is the exact order for one camera change (tree of separating planes and the clusters\' BSPs; back faces are culled by the drawing, in both modes); '
  + '"painter sort" sorts the same scene\'s front-facing, on-screen polygons by centre depth. Each is timed on its own renderer right after that renderer drew the camera, then once more straight after (repeated). '
  + '"compute" is the whole camera change up to ordered, shaded screen polygons. '
  + '"build" is the structure from scratch (done when the scene loads or changes, not per camera change).',
  '',
  ...table,
  '',
  'Wrong object per pixel against the z-buffer reference (the order alone, without the seam overlap), 300 random scenes of 2–6 intersecting, rotated primitives '
  + '(one camera in five among or inside the objects), 128 × 128 px:',
  '',
  ...acc,
].join('\n');
console.log(body);
writeResults('visibility', { machine, rows, accuracy: { fixed, auto } });
if (process.argv.includes('--write')) writeSection('BENCHMARKS.md', 'visibility', body);
