import { describe, expect, it } from 'vitest';
import { Batches, NEAR } from '../../src/pipeline/batch.js';
import { Frame } from '../../src/pipeline/frame.js';
import { mergeFrames, packFrame } from '../../src/parallel/protocol.js';
import type { RenderOptions } from '../../src/options.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { orbit } from '../../src/ui/navigate.js';
import { parseXml, x3d } from '../helpers/parse.js';

let W = 160, H = 120;

/** What a polygon paints with: its fill kind and colour or pattern, and opacity; a gradient is its polygon's own. */
function paintOf(f: Frame, p: number): string {
  const a = f.alpha[p]! >= 1 ? 1000 : Math.round(f.alpha[p]! * 1000);
  if (f.paint[p] === 1) return `g${p}`;
  return f.paint[p] === 2 ? `h${f.pattern[p]}/${a}` : `c${f.color[p]}/${a}`;
}

function inside(f: Frame, p: number, x: number, y: number): boolean {
  let odd = false;
  const a = f.start[p]!, b = f.start[p + 1]!;
  for (let i = a, j = b - 1; i < b; j = i++) {
    const xi = f.xy[i * 2]!, yi = f.xy[i * 2 + 1]!, xj = f.xy[j * 2]!, yj = f.xy[j * 2 + 1]!;
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) odd = !odd;
  }
  return odd;
}

/**
 * Per sample (a pixel centre), the sequence of paints laid over it when the
 * polygons are painted in `sequence`, hashed: equal hashes everywhere mean
 * the two orders paint the same picture, translucency included. With
 * `batches`, also counts the samples one batch covers twice where that
 * would show (one path: a translucent fill would be laid once, and
 * opposite windings cancel; an opaque one of one winding paints the same).
 */
function layers(f: Frame, sequence: ArrayLike<number>, ids: Map<string, number>, batches?: Batches): { out: Int32Array; twice: number } {
  const out = new Int32Array(W * H), last = new Int32Array(W * H).fill(-1), wound = new Int8Array(W * H);
  let twice = 0;
  for (let k = 0, b = 0; k < sequence.length; k++) {
    while (batches && k >= batches.start[b + 1]!) b++;
    const p = sequence[k]!, key = paintOf(f, p), winding = windingOf(f, p);
    if (!ids.has(key)) ids.set(key, ids.size + 1);
    const id = ids.get(key)!;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let v = f.start[p]!; v < f.start[p + 1]!; v++) {
      x0 = Math.min(x0, f.xy[v * 2]!); x1 = Math.max(x1, f.xy[v * 2]!);
      y0 = Math.min(y0, f.xy[v * 2 + 1]!); y1 = Math.max(y1, f.xy[v * 2 + 1]!);
    }
    for (let y = Math.max(0, Math.floor(y0)); y <= Math.min(H - 1, Math.ceil(y1)); y++) {
      for (let x = Math.max(0, Math.floor(x0)); x <= Math.min(W - 1, Math.ceil(x1)); x++) {
        if (!inside(f, p, x + 0.5, y + 0.5)) continue;
        out[y * W + x] = (Math.imul(out[y * W + x]!, 31) + id) | 0;
        if (batches && last[y * W + x] === b && (f.alpha[p]! < 1 || wound[y * W + x] !== winding)) twice++;
        last[y * W + x] = b;
        wound[y * W + x] = winding;
      }
    }
  }
  return { out, twice };
}

/** The polygon's winding on screen: 1 or −1. */
function windingOf(f: Frame, p: number): number {
  let area = 0;
  for (let i = f.start[p]!, j = f.start[p + 1]! - 1; i < f.start[p + 1]!; j = i++) area += f.xy[j * 2]! * f.xy[i * 2 + 1]! - f.xy[i * 2]! * f.xy[j * 2 + 1]!;
  return area >= 0 ? 1 : -1;
}

/** Checks one frame's batches: every polygon once, one paint each, the same picture, no sample twice in a batch. */
function checkFrame(f: Frame, batches: Batches): void {
  batches.build(f);
  const seen = new Uint8Array(f.count);
  for (let b = 0; b < batches.count; b++) {
    const a = batches.start[b]!, e = batches.start[b + 1]!;
    expect(e).toBeGreaterThan(a);
    for (let m = a; m < e; m++) {
      seen[batches.members[m]!]!++;
      expect(paintOf(f, batches.members[m]!)).toBe(paintOf(f, batches.members[a]!));
    }
  }
  expect(batches.start[batches.count]).toBe(f.count);
  expect([...seen].every((s) => s === 1)).toBe(true);
  const ids = new Map<string, number>();
  const drawn = layers(f, f.order.subarray(0, f.count), ids).out;
  const batched = layers(f, batches.members.subarray(0, f.count), ids, batches);
  // Where the two orders paint a sample differently, every pair of polygons over it that the
  // batches paint the other way round is of one shape, of fills within NEAR steps, and the
  // sample lies within the seam strips' reach (twice Frame.overlap) of where one of the two ends.
  const strip = Math.min(1, 2 * f.overlap) + 1e-3;
  const atDrawn = new Int32Array(f.count), atBatched = new Int32Array(f.count);
  for (let k = 0; k < f.count; k++) { atDrawn[f.order[k]!] = k; atBatched[batches.members[k]!] = k; }
  let wrong = 0;
  for (let i = 0; i < drawn.length; i++) {
    if (drawn[i] === batched.out[i]) continue;
    const x = (i % W) + 0.5, y = Math.floor(i / W) + 0.5, over: number[] = [];
    for (let p = 0; p < f.count; p++) if (inside(f, p, x, y)) over.push(p);
    for (const a of over) {
      for (const b of over) {
        if (atDrawn[a]! >= atDrawn[b]! || atBatched[a]! < atBatched[b]!) continue;
        const step = (k: number): number => Math.abs(((f.color[a]! >>> k) & 255) - ((f.color[b]! >>> k) & 255));
        if (f.shape[a] !== f.shape[b] || f.shape[a]! < 0 || f.paint[a] !== 0 || f.paint[b] !== 0 || Math.max(step(16), step(8), step(0)) > NEAR
          || Math.min(edgeDistance(f, a, x, y), edgeDistance(f, b, x, y)) > strip) wrong++;
      }
    }
  }
  expect(wrong).toBe(0);
  expect(batched.twice).toBe(0);
}

/** Distance from (x, y) to polygon p's outline, in pixels. */
function edgeDistance(f: Frame, p: number, x: number, y: number): number {
  let best = Infinity;
  const a = f.start[p]!, b = f.start[p + 1]!;
  for (let i = a, j = b - 1; i < b; j = i++) {
    const x0 = f.xy[j * 2]!, y0 = f.xy[j * 2 + 1]!, dx = f.xy[i * 2]! - x0, dy = f.xy[i * 2 + 1]! - y0;
    const t = Math.max(0, Math.min(1, ((x - x0) * dx + (y - y0) * dy) / (dx * dx + dy * dy || 1)));
    best = Math.min(best, Math.hypot(x - x0 - t * dx, y - y0 - t * dy));
  }
  return best;
}

/** Renders the scene along a short orbit and checks each frame's batches against its draw order. */
function check(scene: string, options: RenderOptions = {}): { polygons: number; batches: number } {
  const state = new SceneState(parseXml(x3d(scene)));
  const renderer = new Renderer(state, options);
  const camera = cameraFor(state);
  const batches = new Batches();
  let polygons = 0, made = 0;
  for (let step = 0; step < 4; step++) {
    renderer.render(camera, W, H);
    const f = renderer.frame;
    checkFrame(f, batches);
    polygons += f.count;
    made += batches.count;
    orbit(camera, camera.centerOfRotation, 0.6, 0.2);
  }
  return { polygons, batches: made };
}

function grid(n: number, shape: (i: number) => string, spacing = 2.2): string {
  let out = '';
  for (let i = 0; i < n; i++) {
    const x = ((i % 4) - 1.5) * spacing, y = (Math.floor(i / 4) - 1.5) * spacing;
    out += `<Transform translation="${x} ${y} 0">${shape(i)}</Transform>`;
  }
  return out;
}

const FLAT: RenderOptions = { shading: 'flat', seamOverlap: 0, tessellation: { segments: 12 } };

describe('Batches', () => {
  it('draws a grid of flat spheres in many times fewer elements than polygons, painting the same picture', () => {
    const r = check(grid(16, () => '<Shape><Appearance><Material diffuseColor="0.8 0.4 0.3"/></Appearance><Sphere/></Shape>'), FLAT);
    expect(r.polygons).toBeGreaterThan(1000);
    expect(r.batches * 5).toBeLessThan(r.polygons);
  });

  it('keeps the order of overlapping polygons: intersecting shapes (a BSP), translucency, hatching, open shapes', () => {
    const scene = `
      <Shape><Appearance><Material diffuseColor="0.2 0.6 1"/></Appearance><Box size="2 2 2"/></Shape>
      <Transform rotation="0.3 1 0.2 0.7"><Shape><Appearance><Material diffuseColor="1 0.3 0.2"/></Appearance><Box size="3 0.6 0.6"/></Shape></Transform>
      <Transform translation="0.8 0.5 1"><Shape><Appearance><Material diffuseColor="1 1 0" transparency="0.5"/></Appearance><Sphere radius="0.7"/></Shape></Transform>
      <Transform translation="-1.5 -1 0.5"><Shape><Appearance><Material diffuseColor="0.5 0.5 0.5"/><FillProperties hatchStyle="5" hatchColor="0 0 0"/></Appearance><Cylinder solid="false" radius="0.6" height="1.5"/></Shape></Transform>
      <Transform translation="1.5 -1.2 -1"><Shape><Appearance><Material diffuseColor="0.3 1 0.3"/></Appearance><Cone bottom="false" bottomRadius="0.8" height="1.6"/></Shape></Transform>`;
    for (const options of [FLAT, { ...FLAT, visibility: 'painter' as const }, { tessellation: { segments: 12 } }, { visibility: 'painter' as const, tessellation: { segments: 12 } }]) {
      const r = check(scene, options);
      expect(r.polygons).toBeGreaterThan(100);
    }
  });

  it('paints faces of one mesh either way round where only their seam strips meet, and no more', () => {
    // a lumpy ball as an IndexedFaceSet, flat-shaded with the seam overlap: neighbours' fills a few steps apart
    const m = 24, n = 12, points: string[] = [], idx: string[] = [];
    for (let i = 0; i <= n; i++) {
      for (let j = 0; j < m; j++) {
        const phi = (Math.PI * i) / n, th = (2 * Math.PI * j) / m, r = 1.6 * (1 + 0.06 * Math.sin(3 * th) * Math.sin(2 * phi));
        points.push(`${(r * Math.sin(phi) * Math.cos(th)).toFixed(4)} ${(r * Math.cos(phi)).toFixed(4)} ${(r * Math.sin(phi) * Math.sin(th)).toFixed(4)}`);
      }
    }
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < m; j++) {
        const a = i * m + j, b = i * m + ((j + 1) % m), c = b + m, d = a + m;
        idx.push(`${a} ${b} ${c} -1 ${a} ${c} ${d} -1`);
      }
    }
    const scene = `<Shape><Appearance><Material diffuseColor="0.8 0.7 0.5"/></Appearance><IndexedFaceSet creaseAngle="0" coordIndex="${idx.join(' ')}"><Coordinate point="${points.join(', ')}"/></IndexedFaceSet></Shape>`;
    const state = new SceneState(parseXml(x3d(scene)));
    const renderer = new Renderer(state, { shading: 'flat' }), camera = cameraFor(state), batches = new Batches();
    renderer.render(camera, W, H);
    const f = renderer.frame;
    expect(f.overlap).toBe(0.5);
    checkFrame(f, batches);
    const relaxed = batches.count;
    // the same frame with no band to reorder in: every overlap kept in order
    f.overlap = 0;
    batches.build(f);
    expect(relaxed).toBeLessThan(batches.count);
  });

  it('keeps a mesh that is not convex in order (an L-shaped IndexedFaceSet, folded over itself from some views)', () => {
    const points = '0 0 0 2 0 0 2 0.5 0 0.5 0.5 0 0.5 2 0 0 2 0 0 0 1 2 0 1 2 0.5 1 0.5 0.5 1 0.5 2 1 0 2 1';
    const faces = '0 5 4 3 2 1 -1 6 7 8 9 10 11 -1 0 1 7 6 -1 1 2 8 7 -1 2 3 9 8 -1 3 4 10 9 -1 4 5 11 10 -1 5 0 6 11 -1';
    const shape = (i: number) => `<Shape><Appearance><Material diffuseColor="${i % 2} 0.5 ${1 - (i % 2)}"/></Appearance>`
      + `<IndexedFaceSet solid="false" coordIndex="${faces}"><Coordinate point="${points}"/></IndexedFaceSet></Shape>`;
    check(grid(8, shape, 1.6), FLAT);
    check(grid(8, shape, 1.6), { ...FLAT, visibility: 'painter' });
  });

  it('lets nothing join a batch across an overlap: shapes crowded together still paint the same picture', () => {
    // spheres closer than their size: their boxes share cells, and none may join a batch across another
    check(grid(16, (i) => `<Shape><Appearance><Material diffuseColor="${(i % 3) / 2} 0.5 0.5"/></Appearance><Sphere radius="1.1"/></Shape>`, 1.4), FLAT);
  });

  it('keeps a flat mesh with faces over faces in order (convex by its points, yet overlapping itself)', () => {
    // three overlapping squares in one plane, red, blue, red, and two translucent ones of one colour
    const sq = (x: number, y: number, z: number): string => `${x} ${y} ${z} ${x + 2} ${y} ${z} ${x + 2} ${y + 2} ${z} ${x} ${y + 2} ${z}`;
    const points = [sq(-2, -1, 0), sq(-1, -1.5, 0), sq(0, -1, 0), sq(-2, 1, 0), sq(-1, 1.5, 0)].join(' ');
    const faces = [0, 1, 2, 3, 4].map((k) => `${k * 4} ${k * 4 + 1} ${k * 4 + 2} ${k * 4 + 3} -1`).join(' ');
    const shape = `<Shape><Appearance><Material/></Appearance><IndexedFaceSet colorPerVertex="false" colorIndex="0 1 0 2 2" coordIndex="${faces}">`
      + `<Coordinate point="${points}"/><ColorRGBA color="1 0 0 1 0 0 1 1 0 1 0 0.5"/></IndexedFaceSet></Shape>`;
    check(shape, FLAT);
    check(shape, { ...FLAT, visibility: 'painter' });
  });

  it('paints the same picture where the grid cells are not whole pixels', () => {
    W = 700; H = 500; // cells of 700 / 128 px
    try {
      check(grid(16, (i) => `<Shape><Appearance><Material diffuseColor="${(i % 3) / 2} 0.5 0.5"/></Appearance><Sphere radius="0.9"/></Shape>`, 1.9), FLAT);
    } finally {
      W = 160; H = 120;
    }
  });

  it('puts a polygon with a corner that is not a number in a batch of its own, ordered against everything', () => {
    const f = new Frame();
    f.begin(W, H);
    const square = (x: number, y: number, bad = false): void => {
      f.reserve(4);
      f.vertex(x, y); f.vertex(x + 10, y); f.vertex(x + 10, bad ? NaN : y + 10); f.vertex(x, y + 10);
      f.polygon(0xff0000, 1, 1, 0, 0);
    };
    square(10, 10); square(40, 10, true); square(70, 10); square(100, 10);
    for (let i = 0; i < f.count; i++) f.order[i] = i;
    const b = new Batches();
    b.build(f);
    // the first alone (before the bad one), the bad one alone, the last two together
    expect([...b.start.subarray(0, b.count + 1)]).toEqual([0, 1, 2, 4]);
    expect([...b.members.subarray(0, 4)]).toEqual([0, 1, 2, 3]);
  });

  it('keeps object groups merged from workers apart: their group numbers stay their own', () => {
    const scene = grid(8, (i) => `<Shape><Appearance><Material diffuseColor="0.8 0.4 0.3"/></Appearance><${i % 2 ? 'Box' : 'Sphere'}/></Shape>`, 2.5);
    const state = new SceneState(parseXml(x3d(scene)));
    const camera = cameraFor(state);
    orbit(camera, camera.centerOfRotation, 0.4, 0.3);
    const parts = [0, 1].map((k) => {
      const r = new Renderer(state, FLAT);
      r.render(camera, W, H);
      // this worker's half of the shapes: leave out the other's
      const f = r.frame, keep = [...Array(f.count).keys()].filter((p) => f.shape[p]! % 2 === k);
      const g = new Frame();
      g.begin(W, H);
      for (const p of keep) {
        g.reserve(f.start[p + 1]! - f.start[p]!);
        for (let v = f.start[p]!; v < f.start[p + 1]!; v++) g.vertex(f.xy[v * 2]!, f.xy[v * 2 + 1]!);
        g.polygon(f.color[p]!, f.alpha[p]!, f.depth[p]!, f.shape[p]!, f.face[p]!);
        g.group[g.count - 1] = f.group[p]! < 0 ? -1 : f.group[p]! - f.group[keep[0]!]!;
      }
      for (let i = 0; i < g.count; i++) g.order[i] = i;
      return packFrame(g).packed;
    });
    // both parts number their first group 0: merged, the numbers must differ
    expect(parts[0]!.group[0]).toBe(0);
    expect(parts[1]!.group[0]).toBe(0);
    const merged = mergeFrames(parts, new Frame());
    expect(merged.group[parts[0]!.count]).not.toBe(merged.group[0]);
    checkFrame(merged, new Batches());
  });

  it('gives an empty frame no batches', () => {
    const f = new Frame();
    f.begin(W, H);
    const b = new Batches();
    b.build(f);
    expect(b.count).toBe(0);
    expect(b.start[0]).toBe(0);
  });
});
