// The timing table in a real browser. For each row, the same scripted orbit
// of camera changes is drawn three ways (x3d-svg twice), taking turns in this page:
//   x3d-svg      compute (Renderer) + in-place DOM update (SvgDomWriter) + paint,
//                flat shaded without seam overlap (the same picture as the two
//                below), and once more as shipped (Gouraud gradients, seams);
//                polygons of one fill that may be painted in any order among
//                themselves share one <path> (pipeline/batch.ts)
//   three.js     SVGRenderer on the same meshes (triangulated) and camera path
//   raw DOM      the same polygons precomputed, one <polygon> each: only
//                setAttribute + paint — the floor for any renderer that draws
//                an element per polygon, as three.js does (its texts
//                new to the page each turn, as a live renderer's are)
// A frame is timed from the start of its work to the next animation frame,
// so it includes style, layout and paint (run Chromium without its frame-rate
// limit to measure below 16.7 ms). The ways take turns, one orbit each, many
// times over; a way's frame time is the median of its orbits' mean frame
// times, and a ratio of two ways is the median of their ratios turn by turn,
// so that a slow spell of a shared machine falls on both sides of each ratio.
// Results go to window.__results.
import * as THREE from 'three';
import { SVGRenderer } from 'three/examples/jsm/renderers/SVGRenderer.js';
import { Renderer, SceneState, cameraFor, parseX3D, type Camera, type RenderOptions, type TessellationOption } from '../src/index.js';
import type { Mesh } from '../src/geometry/mesh.js';
import { SvgDomWriter } from '../src/svg/dom.js';
import { formatNumber } from '../src/svg/format.js';
import { unitBox, unitCone, unitCylinder, unitSphere } from '../src/tessellate/unit-meshes.js';
import { detailOf } from '../src/tessellate/detail.js';
import { orbit } from '../src/ui/navigate.js';
import { blob, cad, lumpy, spheres } from '../bench/scenes.mjs';
import bushes from '../bench/models/bushes.x3d?raw';

const W = 640, H = 480;
const timing = import.meta.glob('../scenes/timing-*.x3d', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;
const seed = import.meta.glob('../scenes/seed.x3d', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

/** A row of the table: its scene (made when the row is measured, so the page holds one at a time), and the frames of one orbit and the orbits (turns) per way. */
interface Row { label: string; scene: () => string; tessellation: TessellationOption; seedMs: string; frames: number; turns: number }

const SEED_MS: Record<string, string> = { 'timing-cone.x3d': '~30–60', 'timing-spheres-10-cone.x3d': '< 1000' };
const rows: Row[] = [
  ...Object.keys(timing).sort().map((path) => {
    const name = path.replace(/^.*\//, '');
    return { label: name.replace(/^timing-|\.x3d$/g, ''), scene: () => timing[path]!, tessellation: 'seed' as const, seedMs: SEED_MS[name] ?? '—', frames: 30, turns: 30 };
  }),
  { label: '1k', scene: () => spheres(8), tessellation: { segments: 16 }, seedMs: '', frames: 30, turns: 30 },
  { label: '10k', scene: () => spheres(78), tessellation: { segments: 16 }, seedMs: '', frames: 20, turns: 11 },
  { label: '50k', scene: () => spheres(391), tessellation: { segments: 16 }, seedMs: '', frames: 10, turns: 5 },
  { label: '100k', scene: () => spheres(782), tessellation: { segments: 16 }, seedMs: '', frames: 8, turns: 4 },
  // meshes as users bring them: every face its own normal (lumpy: the radius of each vertex its own, ±15 %), a smooth
  // blob (broad lumps, one normal per vertex), a CAD part of coplanar triangles, and a modelled scene (Web3D examples)
  { label: 'lumpy 1k', scene: () => lumpy(1000), tessellation: { segments: 16 }, seedMs: '', frames: 30, turns: 30 },
  { label: 'lumpy 10k', scene: () => lumpy(10000), tessellation: { segments: 16 }, seedMs: '', frames: 20, turns: 11 },
  { label: 'lumpy 50k', scene: () => lumpy(50000), tessellation: { segments: 16 }, seedMs: '', frames: 10, turns: 5 },
  { label: 'lumpy 100k', scene: () => lumpy(100000), tessellation: { segments: 16 }, seedMs: '', frames: 8, turns: 4 },
  { label: 'blob 10k', scene: () => blob(10000, true), tessellation: { segments: 16 }, seedMs: '', frames: 20, turns: 11 },
  { label: 'blob 100k', scene: () => blob(100000, true), tessellation: { segments: 16 }, seedMs: '', frames: 8, turns: 4 },
  { label: 'cad 10k', scene: () => cad(10000), tessellation: { segments: 16 }, seedMs: '', frames: 20, turns: 11 },
  { label: 'bushes', scene: () => bushes, tessellation: { segments: 16 }, seedMs: '', frames: 30, turns: 30 },
];
// 'cone', 'spheres-01' … sort the cone first, the combined scene last
rows.sort((a, b) => order(a.label) - order(b.label));
function order(label: string): number {
  if (label === 'cone') return 0;
  const m = /^spheres-(\d+)(-cone)?$/.exec(label);
  if (m) return Number(m[1]) + (m[2] ? 0.5 : 0);
  return 100 + rows.findIndex((r) => r.label === label);
}

const stage = document.getElementById('stage')!;
const statusEl = document.getElementById('status')!;
const nextFrame = (): Promise<number> => new Promise((r) => requestAnimationFrame(r));
// Within an orbit a mean, not a median: the page's clock ticks in 0.1 ms, and a
// mean over many frames resolves below that. Across orbits a median.
const mean = (a: number[]): number => a.reduce((s, x) => s + x, 0) / a.length;
function quantile(a: number[], q: number): number {
  const s = [...a].sort((x, y) => x - y), at = q * (s.length - 1), i = Math.floor(at);
  return i + 1 < s.length ? s[i]! + (s[i + 1]! - s[i]!) * (at - i) : s[i]!;
}
const median = (a: number[]): number => quantile(a, 0.5);
/** Ratios a[t] ÷ b[t] turn by turn: their median and quartiles. */
function paired(a: number[], b: number[]): { median: number; low: number; high: number } {
  const r = a.map((x, t) => x / b[t]!);
  return { median: median(r), low: quantile(r, 0.25), high: quantile(r, 0.75) };
}

function cameraPath(state: SceneState, frames: number): Camera[] {
  const c = cameraFor(state);
  const path: Camera[] = [];
  for (let i = 0; i < frames; i++) {
    orbit(c, c.centerOfRotation, (2 * Math.PI) / frames, 0.4 * Math.sin((2 * Math.PI * i) / frames) / frames);
    path.push(c.clone());
  }
  return path;
}

/**
 * One way of drawing: a frame function that does all of a camera change's
 * work; `block()` starts a new turn of frames (for per-turn figures).
 */
interface Method { el: Element; frame: (i: number) => void; block?: () => void; stats?: () => Record<string, number> }

/** Figures of each frame (times, counts of writes), turn by turn: the median over turns of each turn's mean, the warm-up turn left out. */
class Split<K extends string> {
  private now: Record<string, number[]> = {};
  private turns: Record<string, number>[] = [];
  constructor(private readonly keys: K[]) { this.block(); }
  add(key: K, ms: number): void { this.now[key]!.push(ms); }
  block(): void {
    if (this.now[this.keys[0]!]?.length) this.turns.push(Object.fromEntries(this.keys.map((k) => [k, mean(this.now[k]!)])));
    this.now = Object.fromEntries(this.keys.map((k) => [k, []]));
  }
  medians(): Record<K, number> {
    this.block();
    const timed = this.turns.length > 1 ? this.turns.slice(1) : this.turns;
    return Object.fromEntries(this.keys.map((k) => [k, median(timed.map((t) => t[k]!))])) as Record<K, number>;
  }
}

function ours(state: SceneState, row: Row, path: Camera[], options: RenderOptions): Method {
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  const renderer = new Renderer(state, { ...options, tessellation: row.tessellation });
  const writer = new SvgDomWriter(svg);
  const split = new Split(['compute', 'dom', 'writes']);
  let polygons = 0, drawn = 0, elements = 0;
  return {
    el: svg,
    block: () => split.block(),
    frame(i) {
      const t0 = performance.now();
      renderer.render(path[i]!, W, H);
      const t1 = performance.now();
      split.add('writes', writer.write(renderer.frame, 1, '#000000', ''));
      split.add('compute', t1 - t0);
      split.add('dom', performance.now() - t1);
      polygons = renderer.frame.stats.polygonsIn;
      drawn = renderer.frame.stats.drawn;
      elements = writer.elements;
    },
    stats: () => ({ polygons, drawn, elements, ...split.medians() }),
  };
}

/**
 * The same polygons, precomputed per frame: only attribute writes and paint
 * remain. Each turn writes copies of the texts made before it starts: a text
 * the page has given to the DOM before is taken up far faster the next time
 * (`npm run bench:dom-writes`), and a live renderer's texts are all new.
 */
function floor(state: SceneState, row: Row, path: Camera[]): Method {
  const renderer = new Renderer(state, { ...FLAT, tessellation: row.tessellation });
  const made = path.map((cam) => {
    renderer.render(cam, W, H);
    const f = renderer.frame, points: string[] = [], fills: string[] = [];
    for (let i = 0; i < f.count; i++) {
      const p = f.order[i]!;
      const pairs: string[] = [];
      for (let v = f.start[p]!; v < f.start[p + 1]!; v++) pairs.push(`${formatNumber(f.xy[v * 2]!, 1)},${formatNumber(f.xy[v * 2 + 1]!, 1)}`);
      points.push(pairs.join(' '));
      fills.push('#' + f.color[p]!.toString(16).padStart(6, '0'));
    }
    return { points, fills };
  });
  // the same picture as ours: size, black background, then the polygons
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  svg.setAttribute('width', String(W));
  svg.setAttribute('height', String(H));
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  const background = svg.appendChild(document.createElementNS('http://www.w3.org/2000/svg', 'rect'));
  background.setAttribute('width', String(W));
  background.setAttribute('height', String(H));
  background.setAttribute('fill', '#000000');
  const group = svg.appendChild(document.createElementNS('http://www.w3.org/2000/svg', 'g'));
  // As little work as possible: an attribute is written only when its text
  // changes, and a spare element is hidden once.
  const pool: SVGPolygonElement[] = [], points: string[] = [], fills: string[] = [], hidden: boolean[] = [];
  const split = new Split(['dom', 'writes']);
  // new copies (split and joined: flat strings the DOM has not seen)
  const copies = (): typeof made => made.map((f) => ({ points: f.points.map((t) => t.split(',').join(',')), fills: f.fills }));
  let frames = copies();
  return {
    el: svg,
    block: () => { split.block(); frames = copies(); },
    stats: () => split.medians(),
    frame(i) {
      const t0 = performance.now();
      const f = frames[i]!;
      while (pool.length < f.points.length) {
        pool.push(group.appendChild(document.createElementNS('http://www.w3.org/2000/svg', 'polygon')));
        points.push(''); fills.push(''); hidden.push(false);
      }
      let writes = 0;
      for (let k = 0; k < f.points.length; k++) {
        const el = pool[k]!;
        if (hidden[k]) { el.removeAttribute('display'); hidden[k] = false; writes++; }
        if (points[k] !== f.points[k]) { el.setAttribute('points', f.points[k]!); points[k] = f.points[k]!; writes++; }
        if (fills[k] !== f.fills[k]) { el.setAttribute('fill', f.fills[k]!); fills[k] = f.fills[k]!; writes++; }
      }
      for (let k = f.points.length; k < pool.length; k++) {
        if (!hidden[k]) { pool[k]!.setAttribute('display', 'none'); hidden[k] = true; writes++; }
      }
      split.add('writes', writes);
      split.add('dom', performance.now() - t0);
    },
  };
}

function meshOf(kind: string, g: Record<string, unknown>, t: TessellationOption): Mesh {
  const sphere = detailOf(t, 'sphere', 0), round = detailOf(t, 'round', 0);
  switch (kind) {
    case 'box': return unitBox();
    case 'sphere': return unitSphere(sphere);
    case 'cylinder': return unitCylinder(round, g as never);
    default: return unitCone(round, g as never);
  }
}

/** three.js SVGRenderer on the same meshes (polygons fanned into triangles), same camera path. */
function three(state: SceneState, row: Row, path: Camera[]): Method {
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera((path[0]!.fieldOfView * 180) / Math.PI, W / H, path[0]!.near, 1e5);
  const headlight = new THREE.DirectionalLight(0xffffff, 1);
  headlight.position.set(0, 0, 1);
  camera.add(headlight);
  scene.add(camera);
  let triangles = 0;
  // a mesh's faces as the renderer builds them from the file (a primitive's from the unit meshes)
  const built = new Renderer(state, { tessellation: row.tessellation });
  built.render(path[0]!, W, H);
  for (const s of state.shapes) {
    const m = s.kind === 'mesh' ? built.meshOf(s.id) : s.drawable ? meshOf(s.kind, s.geometry as never, row.tessellation) : null;
    if (!m) continue;
    const pos: number[] = [];
    for (let f = 0; f < m.faceCount; f++) {
      const a = m.faceStart[f]!, b = m.faceStart[f + 1]!;
      for (let k = a + 1; k + 1 < b; k++) {
        for (const v of [m.indices[a]!, m.indices[k]!, m.indices[k + 1]!] as number[]) pos.push(m.positions[v * 3]!, m.positions[v * 3 + 1]!, m.positions[v * 3 + 2]!);
        triangles++;
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
    geometry.computeVertexNormals();
    const d = s.material.diffuse;
    const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ color: new THREE.Color(d[0]!, d[1]!, d[2]!) }));
    mesh.matrixAutoUpdate = false;
    mesh.matrix.fromArray(Array.from(s.object));
    scene.add(mesh);
  }
  const renderer = new SVGRenderer();
  let drawn = 0; // the triangles it drew in the last frame (its back faces culled, as ours)
  renderer.setPrecision(1); // one decimal, as ours (its overdraw stays at its default, 0.5 px)
  renderer.setSize(W, H);
  renderer.setClearColor(new THREE.Color(0, 0, 0), 1);
  return {
    el: renderer.domElement,
    frame(i) {
      const cam = path[i]!;
      camera.position.set(cam.position[0]!, cam.position[1]!, cam.position[2]!);
      camera.quaternion.set(cam.orientation[0]!, cam.orientation[1]!, cam.orientation[2]!, cam.orientation[3]!);
      renderer.render(scene, camera);
      drawn = renderer.info.render.faces;
    },
    stats: () => ({ triangles, drawn }),
  };
}

/** Turns per way for a row; `?turns=N` sets it for every row (a quick look, or a test). */
function turnsFor(row: Row): number {
  const given = Number(new URLSearchParams(location.search).get('turns'));
  return Number.isInteger(given) && given >= 1 ? given : row.turns;
}

/**
 * Runs the ways in turns of one orbit each, so that the machine's drift hits
 * all of them alike: A B C D, then D C B A, and so on, which also cancels a
 * steady drift between neighbours. Returns each way's mean frame time turn by
 * turn; a warm-up turn of each comes first and is not returned.
 */
async function sideBySide(methods: Method[], frames: number, turns: number): Promise<number[][]> {
  const means: number[][] = methods.map(() => []);
  for (const m of methods) { stage.append(m.el); (m.el as HTMLElement).style.display = 'none'; }
  for (let t = 0; t <= turns; t++) {
    for (let j = 0; j < methods.length; j++) {
      const k = t % 2 === 0 ? j : methods.length - 1 - j;
      const m = methods[k]!;
      (m.el as HTMLElement).style.display = '';
      m.block?.();
      await nextFrame();
      const t0 = performance.now();
      for (let i = 0; i < frames; i++) {
        m.frame(i);
        await nextFrame();
      }
      const perFrame = (performance.now() - t0) / frames;
      // for traces (DevTools timeline): which way drew when
      performance.measure(`way ${k} turn ${t}`, { start: t0, end: t0 + perFrame * frames });
      if (t > 0) means[k]!.push(perFrame);
      (m.el as HTMLElement).style.display = 'none';
    }
  }
  stage.replaceChildren();
  return means;
}

/** Camera changes of the seed scene for the heap measurement, driven from outside (bench/browser.mjs). */
function heapRunner(): (n: number) => Promise<void> {
  const state = new SceneState(parseX3D(Object.values(seed)[0]!));
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  stage.replaceChildren(svg);
  const renderer = new Renderer(state), writer = new SvgDomWriter(svg), cam = cameraFor(state);
  return async (n) => {
    for (let i = 0; i < n; i++) {
      orbit(cam, cam.centerOfRotation, 0.01, 0.003);
      renderer.render(cam, W, H);
      writer.write(renderer.frame, 1, '#000000', '');
      if (i % 50 === 0) await nextFrame();
    }
  };
}
(window as unknown as { __heapRunner: typeof heapRunner }).__heapRunner = heapRunner;

async function heap() {
  const mem = (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory;
  const gc = (window as unknown as { gc?: () => void }).gc;
  if (!mem || !gc) return null;
  const state = new SceneState(parseX3D(Object.values(seed)[0]!));
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  stage.replaceChildren(svg);
  const renderer = new Renderer(state), writer = new SvgDomWriter(svg), cam = cameraFor(state);
  const step = async (n: number): Promise<void> => {
    for (let i = 0; i < n; i++) {
      orbit(cam, cam.centerOfRotation, 0.01, 0.003);
      renderer.render(cam, W, H);
      writer.write(renderer.frame, 1, '#000000', '');
      if (i % 50 === 0) await nextFrame();
    }
  };
  await step(10);
  gc();
  const after10 = mem.usedJSHeapSize;
  await step(990);
  gc();
  return { after10, after1000: mem.usedJSHeapSize };
}

const f2 = (x: number): string => x.toFixed(2);
/** The work three.js SVGRenderer and the raw-DOM floor do: flat polygons, nothing under the seams. */
const FLAT: RenderOptions = { shading: 'flat', seamOverlap: 0 };

async function run(): Promise<void> {
  const table = document.getElementById('results') as HTMLTableElement;
  table.innerHTML = '<tr><th>scene</th><th>polygons (drawn)</th><th>x3d-svg elements</th><th>seed 2003 ms</th><th>x3d-svg compute ms</th><th>DOM ms</th><th>frame ms</th>'
    + '<th>three.js triangles</th><th>three.js frame ms</th><th>raw DOM: DOM ms</th><th>frame ms</th><th>three.js ÷ x3d-svg</th><th>x3d-svg ÷ floor</th>'
    + '<th>as shipped: polygons drawn (elements)</th><th>as shipped: frame ms</th></tr>';
  // memory first, before the rows leave their objects around (skipped when measured from outside)
  statusEl.textContent = 'measuring memory…';
  const memory = new URLSearchParams(location.search).has('noheap') ? null : await heap();
  const results = [];
  const only = new URLSearchParams(location.search).get('rows')?.split(',');
  for (const row of rows) {
    if (only && !only.includes(row.label)) continue;
    statusEl.textContent = `measuring ${row.label}…`;
    const state = new SceneState(parseX3D(row.scene()));
    const path = cameraPath(state, row.frames);
    const a = ours(state, row, path, FLAT), b = three(state, row, path), c = floor(state, row, path), d = ours(state, row, path, {});
    // x3d-svg next to the floor, the pair the closest ratio is taken of
    const [ourTurns, floorTurns, threeTurns, shippedTurns] = await sideBySide([a, c, b, d], row.frames, turnsFor(row));
    const r = { label: row.label, seedMs: row.seedMs, framesPerTurn: row.frames, ...(a.stats!() as { polygons: number; drawn: number; elements: number; compute: number; dom: number }),
      frame: median(ourTurns!), threeTriangles: b.stats!().triangles!, threeDrawn: b.stats!().drawn!, threeFrame: median(threeTurns!), floorFrame: median(floorTurns!),
      floorDom: c.stats!().dom!, writes: a.stats!().writes!, floorWrites: c.stats!().writes!, shippedDrawn: d.stats!().drawn!, shippedElements: d.stats!().elements!, shippedFrame: median(shippedTurns!),
      // ratios turn by turn: median and quartiles
      threeRatio: paired(threeTurns!, ourTurns!), floorRatio: paired(ourTurns!, floorTurns!),
      turns: { ours: ourTurns!, three: threeTurns!, floor: floorTurns!, shipped: shippedTurns! } };
    results.push(r);
    console.log(`bench: ${row.label} done, ${f2(r.frame)} ms a frame, ${f2(r.floorRatio.median)}× the floor`);
    const tr = table.insertRow();
    for (const cell of [r.label, `${r.polygons} (${r.drawn})`, r.elements, r.seedMs, f2(r.compute), f2(r.dom), f2(r.frame), r.threeTriangles, f2(r.threeFrame), f2(r.floorDom), f2(r.floorFrame),
      f2(r.threeRatio.median), f2(r.floorRatio.median), `${r.shippedDrawn} (${r.shippedElements})`, f2(r.shippedFrame)]) tr.insertCell().textContent = String(cell);
  }
  statusEl.textContent = memory ? `done; JS heap after 10 camera changes ${(memory.after10 / 1048576).toFixed(2)} MiB, after 1000 ${(memory.after1000 / 1048576).toFixed(2)} MiB` : 'done';
  (window as unknown as { __results: unknown }).__results = { rows: results, memory, userAgent: navigator.userAgent };
}

document.getElementById('run')!.addEventListener('click', () => void run());
if (new URLSearchParams(location.search).has('auto')) void run();
