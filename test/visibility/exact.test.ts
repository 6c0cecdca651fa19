// Exact visibility against the z-buffer reference (test/reference/zbuffer.mjs):
// the metric is the fraction of covered pixels (either image) showing a
// different object, at pixel centres, from the same tessellation and camera.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Mesh } from '../../src/geometry/mesh.js';
import * as quat from '../../src/math/quat.js';
import { View } from '../../src/pipeline/view.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { Camera } from '../../src/scene/camera.js';
import { SceneState } from '../../src/scene/state.js';
import { unitBox, unitCone, unitCylinder, unitSphere } from '../../src/tessellate/unit-meshes.js';
import { orbit } from '../../src/ui/navigate.js';
import { ClusterBsp } from '../../src/visibility/bsp.js';
import { ExactVisibility } from '../../src/visibility/exact.js';
import { separate, support } from '../../src/visibility/support.js';
import type { TransformNode } from '../../src/x3d/graph.js';
import { parseXml, x3d } from '../helpers/parse.js';
import { randomCamera, randomScene, rng } from '../reference/random-scenes.mjs';
import { frameIds, idDifference, zbufferIds } from '../reference/zbuffer.mjs';

function difference(state: SceneState, r: Renderer, camera: Camera, w: number, h: number) {
  r.render(camera, w, h);
  const view = new View();
  view.setup(camera, w, h);
  return idDifference(zbufferIds(state, r, view), frameIds(r.frame), w, h);
}

/** A cluster's order for an eye, one fragment index per entry (traverse gives runs). */
function expand(bsp: ClusterBsp, eye: Float64Array): number[] {
  const runs = new Uint32Array(bsp.fragments * 2);
  const count = bsp.traverse(eye, runs, 0, new Int32Array(bsp.stackSize));
  const out: number[] = [];
  for (let r = 0; r < count; r += 2) for (let g = runs[r]!; g < runs[r + 1]!; g++) out.push(g);
  return out;
}

function randomCase(seed: number): { state: SceneState; camera: Camera } {
  const state = new SceneState(parseXml(randomScene(seed)));
  const c = randomCamera(seed);
  const camera = new Camera();
  camera.position.set(c.position);
  quat.lookRotation(camera.orientation, c.look[0], c.look[1], c.look[2], 0, 1, 0);
  camera.near = 0.05;
  return { state, camera };
}

describe('exact visibility against a z-buffer', () => {
  it('shows the wrong object on at most 0.1 % of covered pixels over 300 random scenes, only at edges', () => {
    // 'exact' is the order alone; 'output' the default picture, whose seam
    // overlap moves polygon edges by up to half a pixel under their
    // neighbours (and cut corners by a few tenths along an outline)
    const modes = {
      exact: { visibility: 'exact', seamOverlap: 0 }, output: { visibility: 'exact' }, painter: { visibility: 'painter', seamOverlap: 0 },
    } as const;
    const total = Object.fromEntries(Object.keys(modes).map((m) => [m, { covered: 0, wrong: 0, interior: 0 }])) as
      Record<keyof typeof modes, { covered: number; wrong: number; interior: number }>;
    let inside = 0;
    for (let seed = 1; seed <= 300; seed++) {
      const { state, camera } = randomCase(seed);
      if (Math.hypot(...camera.position) < 1.2) inside++;
      for (const mode of Object.keys(modes) as (keyof typeof modes)[]) {
        const r = new Renderer(state, { ...modes[mode], tessellation: { segments: 12 } });
        const d = difference(state, r, camera, 96, 96);
        total[mode].covered += d.covered;
        total[mode].wrong += d.wrong;
        total[mode].interior += d.interior;
      }
    }
    expect(inside).toBeGreaterThan(30); // cameras among (and inside) the objects are part of the set
    expect(total.exact.covered).toBeGreaterThan(300 * 1000);
    expect(total.exact.wrong / total.exact.covered).toBeLessThanOrEqual(0.001);
    expect(total.exact.interior).toBe(0);
    expect(total.output.wrong / total.output.covered).toBeLessThanOrEqual(0.001);
    // "interior" pixels of the output: next to slivers thinner than the pixel
    // spacing, which the z-buffer's pixel centres miss, a corner that slid a
    // fraction of a pixel takes a centre (seen: 5 of 1.2 million)
    expect(total.output.interior / total.output.covered).toBeLessThanOrEqual(1e-5);
    // the scenes are hard: centre-depth sorting gets a large share wrong
    expect(total.painter.wrong / total.painter.covered).toBeGreaterThan(0.01);
  });

  it("draws the scenes/ cases right from every side, where painter's order fails", () => {
    for (const name of ['golf', 'interlocking-bars', 'pierced-box']) {
      const state = new SceneState(parseXml(readFileSync(`scenes/${name}.x3d`, 'utf8')));
      const centre = state.bounds().slice(0, 3);
      // 'exact' is the order alone; 'output' the default picture, whose seam
      // overlap may move an edge by a fraction of a pixel (bench:seams)
      const wrong = { exact: 0, output: 0, painter: 0 };
      let covered = 0, interior = 0;
      for (const mode of ['exact', 'output', 'painter'] as const) {
        const r = new Renderer(state, mode === 'output' ? {} : { visibility: mode, seamOverlap: 0 });
        const camera = cameraFor(state);
        for (let k = 0; k < 8; k++) {
          orbit(camera, centre, 0.8, k % 2 === 0 ? 0.5 : -0.7);
          const d = difference(state, r, camera, 160, 120);
          wrong[mode] += d.wrong;
          if (mode === 'exact') covered += d.covered;
          if (mode !== 'painter') interior += d.interior;
        }
      }
      expect(wrong.exact / covered, name).toBeLessThanOrEqual(0.001);
      expect(wrong.output / covered, name).toBeLessThanOrEqual(0.002);
      expect(interior, name).toBe(0);
      expect(wrong.painter / covered, name).toBeGreaterThan(0.002);
    }
  });

  it('stays exact at tiny and huge scales and far from the origin', () => {
    const cases: [number, number][] = [[1e-6, 0], [1e6, 0], [1, 1e6], [1e3, 1e9]];
    for (const [k, t] of cases) {
      let wrong = 0, covered = 0;
      for (let seed = 1; seed <= 30; seed++) {
        const scene = randomScene(seed)
          .replace('<Scene>', `<Scene><Transform translation="${t} 0 0" scale="${k} ${k} ${k}">`)
          .replace('</Scene>', '</Transform></Scene>');
        const state = new SceneState(parseXml(scene));
        const c = randomCamera(seed);
        const camera = new Camera();
        camera.position.set(c.position.map((v: number, i: number) => v * k + (i === 0 ? t : 0)));
        quat.lookRotation(camera.orientation, c.look[0], c.look[1], c.look[2], 0, 1, 0);
        camera.near = 0.05 * k;
        // the order alone (the seam overlap's sub-pixel moves are measured on the 300 random scenes)
        const d = difference(state, new Renderer(state, { tessellation: { segments: 12 }, seamOverlap: 0 }), camera, 80, 80);
        wrong += d.wrong;
        covered += d.covered;
      }
      expect(covered, `scale ${k}, offset ${t}`).toBeGreaterThan(30 * 300);
      expect(wrong / covered, `scale ${k}, offset ${t}`).toBeLessThanOrEqual(0.001);
    }
  });

  it('agrees with the z-buffer for solid="false" shapes seen from inside and outside', () => {
    const scene = x3d(
      '<Shape><Appearance><Material/></Appearance><Cone bottom="false" solid="false"/></Shape>'
      + '<Transform translation="0.3 0 0"><Shape><Appearance><Material/></Appearance><Cylinder solid="false" top="false" radius="0.5"/></Shape></Transform>',
    );
    const state = new SceneState(parseXml(scene));
    // pixel for pixel: the order alone, without the seam overlap
    const r = new Renderer(state, { visibility: 'exact', seamOverlap: 0 });
    for (const [p, look] of [[[0, -4, 1], [0, 1, -0.25]], [[0.1, -0.2, 0], [0.3, 1, 0.2]], [[3, 1, 3], [-1, -0.3, -1]]] as const) {
      const camera = new Camera();
      camera.position.set(p);
      quat.lookRotation(camera.orientation, look[0], look[1], look[2], 0, 1, 0);
      camera.near = 0.01;
      const d = difference(state, r, camera, 120, 120);
      expect(d.covered).toBeGreaterThan(500);
      expect(d.wrong).toBe(0);
    }
  });
});

describe('the structure', () => {
  it('refuses an unknown visibility mode, naming it', () => {
    const state = new SceneState(parseXml(x3d('<Shape><Box/></Shape>')));
    expect(() => new Renderer(state, { visibility: 'zbuffer' as 'exact' })).toThrow(/visibility must be 'exact' or 'painter' \(got "zbuffer"\)/);
  });

  it('splits only clusters of intersecting shapes, and keeps fragments well within 2× on random scenes', () => {
    let faces = 0, fragments = 0;
    for (let seed = 1; seed <= 100; seed++) {
      const { state, camera } = randomCase(seed);
      const r = new Renderer(state, { visibility: 'exact', tessellation: { segments: 24 } });
      r.render(camera, 64, 64);
      fragments += r.frame.stats.polygonsIn;
      faces += r.frame.stats.polygonsIn - r.frame.stats.splits;
    }
    expect(fragments).toBeGreaterThan(faces);
    // peeling keeps about 1.42× here (the score it replaced kept 1.65×)
    expect(fragments / faces).toBeLessThanOrEqual(1.6);
    // apart shapes are never split
    const apart = new SceneState(parseXml(readFileSync('scenes/many-spheres.x3d', 'utf8')));
    const r = new Renderer(apart, { visibility: 'exact' });
    r.render(cameraFor(apart), 256, 256);
    expect(r.frame.stats).toMatchObject({ clusters: 0, splits: 0 });
  });

  it('peels a small shape out of a large one it pokes into, leaving the large one uncut', () => {
    const state = new SceneState(parseXml(x3d(
      '<Shape><Appearance><Material/></Appearance><Sphere/></Shape>'
      + '<Transform translation="0.95 0.1 0" rotation="0.3 0.8 0.5 0.7"><Shape><Appearance><Material/></Appearance><Box size="0.5 0.4 0.3"/></Shape></Transform>',
    )));
    const r = new Renderer(state, { visibility: 'exact', tessellation: { segments: 24 } });
    r.render(cameraFor(state), 64, 64);
    const meshes = (r as unknown as { meshes: Mesh[] }).meshes;
    const members = state.shapes.map((shape) => ({ shape, mesh: meshes[shape.id]! }));
    const bsp = new ClusterBsp(members, 1e-9);
    const sphere = members[0]!.mesh.faceCount;
    let ofSphere = 0, ofBox = 0;
    for (let g = 0; g < bsp.fragments; g++) (bsp.shape[g] === members[0]!.shape.id ? ofSphere++ : ofBox++);
    // the box is cut where it pokes out; the sphere's faces stay whole
    expect(ofSphere).toBe(sphere);
    expect(ofBox).toBeGreaterThan(6);
    expect(bsp.fragments).toBeLessThan(1.2 * bsp.facesIn);
    // and the order is right from all around (eye outside both, and inside the sphere)
    for (const [x, y, z] of [[3, 0.5, 0.2], [-2, 1, 2], [0.2, 0.1, 0.1], [1.6, 0.2, 0.1], [0, -3, 0.5]] as const) {
      const camera = new Camera();
      camera.position.set([x, y, z]);
      quat.lookRotation(camera.orientation, 0.9 - x, 0.1 - y, -z, 0, 1, 0);
      camera.near = 0.01;
      const d = difference(state, new Renderer(state, { visibility: 'exact', tessellation: { segments: 24 }, seamOverlap: 0 }), camera, 96, 96);
      expect(d.wrong, `eye ${x} ${y} ${z}`).toBe(0);
    }
  });

  it('orders every fragment of a one-sided cluster once, leaving back faces to the drawing', () => {
    const state = new SceneState(parseXml(x3d(
      '<Shape><Appearance><Material/></Appearance><Sphere/></Shape>'
      + '<Transform rotation="1 0 0 0.6"><Shape><Appearance><Material/></Appearance><Cylinder radius="0.4" height="3"/></Shape></Transform>'
      + '<Transform translation="0.8 0 0"><Shape><Appearance><Material/></Appearance><Box/></Shape></Transform>',
    )));
    const camera = cameraFor(state);
    const r = new Renderer(state, { visibility: 'exact', tessellation: { segments: 12 } });
    r.render(camera, 64, 64);
    const meshes = (r as unknown as { meshes: Mesh[] }).meshes;
    const members = state.shapes.map((shape) => ({ shape, mesh: meshes[shape.id]! }));
    const bsp = new ClusterBsp(members, 1e-9);
    expect(Array.from(bsp.solid).every((v) => v === 1)).toBe(true);
    const runs = new Uint32Array(bsp.fragments * 2);
    const count = bsp.traverse(camera.position, runs, 0, new Int32Array(bsp.stackSize));
    // runs, fewer than the fragments, and none continuing the one before (they are merged)
    expect(count).toBeLessThan(bsp.fragments);
    for (let r = 2; r < count; r += 2) expect(runs[r]).not.toBe(runs[r - 1]);
    const out = expand(bsp, camera.position);
    expect(out.length).toBe(bsp.fragments);
    expect(new Set(out).size).toBe(bsp.fragments);
    // the drawing culls the back faces: every fragment is counted once, drawn
    // (with the pieces shading added) or culled
    const s = r.frame.stats;
    expect(s.polygonsIn).toBe(s.culledBackface + s.culledFrustum + s.culledOccluded + s.drawn - s.shadingPieces);
    expect(s.culledBackface).toBeGreaterThan(0);
  });

  it('rebuilds only the cluster a changed Transform touches, and nothing when nothing changed', () => {
    const pair = (x: number, def: string): string => `<Transform DEF="${def}" translation="${x} 0 0">`
      + '<Shape><Appearance><Material/></Appearance><Box/></Shape>'
      + '<Transform translation="0.8 0.5 0"><Shape><Appearance><Material/></Appearance><Sphere radius="0.7"/></Shape></Transform></Transform>';
    const state = new SceneState(parseXml(x3d(pair(-3, 'A') + pair(3, 'B'))));
    const r = new Renderer(state, { visibility: 'exact', tessellation: { segments: 16 } });
    const camera = cameraFor(state);
    camera.position.set([0, 0, 14]);
    r.render(camera, 100, 100);
    expect(r.frame.stats).toMatchObject({ clusters: 2, rebuilds: 3 }); // the tree and two BSPs
    const bspOfB = (): unknown => (r as unknown as { exact: { clusters: { members: number[]; bsp: unknown }[] } })
      .exact.clusters.find((c) => c.members.includes(2))!.bsp;
    const before = bspOfB();
    orbit(camera, new Float64Array(3), 0.3, 0);
    r.render(camera, 100, 100);
    expect(r.frame.stats.rebuilds).toBe(0);
    expect(r.render(camera, 100, 100)).toBe(false);
    state.setField(state.scene.children[0]!, 'rotation', [0, 1, 0, 0.5]);
    r.render(camera, 100, 100);
    expect(r.frame.stats.rebuilds).toBe(2); // the tree and A's cluster; B's BSP is kept
    expect(bspOfB()).toBe(before);
    // a colour is not a placement: nothing is rebuilt
    const afterMove = bspOfB();
    state.setField(state.shapes[2]!.shape.appearance!.material!, 'diffuseColor', [1, 0, 0]);
    r.render(camera, 100, 100);
    expect(r.frame.stats.rebuilds).toBe(0);
    expect(bspOfB()).toBe(afterMove);
    const d = difference(state, r, camera, 100, 100);
    expect(d.wrong).toBe(0);
  });

  it('resolves coincident and coplanar faces the same way every time', () => {
    const twin = '<Shape><Appearance><Material diffuseColor="1 0 0"/></Appearance><Box/></Shape>'
      + '<Shape><Appearance><Material diffuseColor="0 0 1"/></Appearance><Box/></Shape>'
      + '<Transform translation="1 1 0"><Shape><Appearance><Material diffuseColor="0 1 0"/></Appearance><Box/></Shape></Transform>';
    const state = new SceneState(parseXml(x3d(twin)));
    const render = (): string => {
      const r = new Renderer(state, { visibility: 'exact' });
      const camera = cameraFor(state);
      orbit(camera, new Float64Array(3), 0.4, 0.3);
      r.render(camera, 80, 80);
      return JSON.stringify([...r.frame.shape.subarray(0, r.frame.count)]) + [...r.frame.xy.subarray(0, 2 * r.frame.start[r.frame.count]!)].join();
    };
    const first = render();
    expect(first.length).toBeGreaterThan(10);
    for (let i = 0; i < 3; i++) expect(render()).toBe(first);
  });

  it('leaves out shapes hidden behind a nearer opaque one, and counts them', () => {
    let spheres = '';
    for (let i = 0; i < 4; i++) {
      for (let j = 0; j < 4; j++) spheres += `<Transform translation="${i * 0.5 - 0.75} ${j * 0.5 - 0.75} 0"><Shape><Appearance><Material/></Appearance><Sphere radius="0.2"/></Shape></Transform>`;
    }
    const wall = (t: number): string => `<Transform translation="0 0 2"><Shape><Appearance><Material transparency="${t}"/></Appearance><Box size="3 3 0.5"/></Shape></Transform>`;
    const hidden = new SceneState(parseXml(x3d(wall(0) + spheres)));
    const r = new Renderer(hidden, { visibility: 'exact' });
    const d = difference(hidden, r, new Camera(), 200, 200);
    expect(r.frame.stats.occluded).toBe(16);
    expect(r.frame.stats.drawn).toBe(1);
    expect(d.wrong).toBe(0);
    // a round occluder of any tessellation hides exactly what the z-buffer hides
    const ball = new SceneState(parseXml(x3d('<Transform translation="0 0 3"><Shape><Appearance><Material/></Appearance><Sphere radius="1.5"/></Shape></Transform>' + spheres)));
    for (const segments of [8, 24, 64, 128]) {
      // pixel-exact against the z-buffer: without the seam overlap, whose corners may slide 0.1 px along an outline
      const b = new Renderer(ball, { tessellation: { segments }, seamOverlap: 0 });
      const camera = new Camera();
      for (const x of [0, 0.6, 1.5]) {
        camera.position.set([x, 0.2, 10]);
        expect(difference(ball, b, camera, 200, 200).wrong, `${segments} segments, x ${x}`).toBe(0);
      }
      expect(b.frame.stats.occluded + b.frame.stats.shapesCulled).toBeLessThanOrEqual(16);
    }
    const headOn = new Renderer(ball, { tessellation: { segments: 64 } });
    headOn.render(new Camera(), 200, 200);
    expect(headOn.frame.stats.occluded, 'the ball, seen head on, hides the small spheres behind it').toBeGreaterThan(4);
    const s = r.frame.stats;
    expect(s.polygonsIn).toBe(s.culledBackface + s.culledFrustum + s.culledOccluded + s.drawn);
    // a see-through wall hides nothing
    const glass = new SceneState(parseXml(x3d(wall(0.5) + spheres)));
    const g = new Renderer(glass, { visibility: 'exact' });
    g.render(new Camera(), 200, 200);
    expect(g.frame.stats.occluded).toBe(0);
    expect(g.frame.stats.drawn).toBeGreaterThan(200);
  });
});

describe('the work budget', () => {
  const spheres = (n: number, segments: number) => {
    let body = '';
    for (let i = 0; i < n; i++) body += `<Transform translation="${(i % 3) * 0.1} ${(i % 5) * 0.07} ${i * 0.05}"><Shape><Appearance><Material/></Appearance><Sphere/></Shape></Transform>`;
    const state = new SceneState(parseXml(x3d(body)));
    const d = { segments, rings: segments / 2, fan: false };
    return { state, members: state.shapes.map((shape) => ({ shape, mesh: unitSphere(d) })) };
  };

  it('keeps a cluster too costly to split whole, drawn farthest face first', () => {
    const { members } = spheres(2, 16);
    const bsp = new ClusterBsp(members, 1e-9, { budget: 5000 });
    expect(bsp.sorted).toBe(true);
    expect(bsp.fragments).toBe(bsp.facesIn);
    const eye = new Float64Array([0.3, 0.4, 6]);
    const out = expand(bsp, eye);
    const n = out.length;
    // every front face once, by decreasing distance of its centre
    let front = 0;
    for (let g = 0; g < bsp.fragments; g++) {
      const p = bsp.planes;
      if (p[g * 4]! * eye[0]! + p[g * 4 + 1]! * eye[1]! + p[g * 4 + 2]! * eye[2]! > p[g * 4 + 3]!) front++;
    }
    expect(n).toBe(front);
    const dist = (g: number): number => {
      let x = 0, y = 0, z = 0;
      const a = bsp.start[g]!, b = bsp.start[g + 1]!;
      for (let v = a; v < b; v++) { x += bsp.positions[v * 3]!; y += bsp.positions[v * 3 + 1]!; z += bsp.positions[v * 3 + 2]!; }
      const k = b - a;
      return Math.hypot(x / k - eye[0]!, y / k - eye[1]!, z / k - eye[2]!);
    };
    for (let i = 1; i < n; i++) expect(dist(out[i - 1]!)).toBeGreaterThanOrEqual(dist(out[i]!) - 1e-12);
    // with the default budget the same pair is split exactly
    expect(new ClusterBsp(members, 1e-9).sorted).toBe(false);
  });

  it('bounds the work of a pile of intersecting spheres, and still draws it', () => {
    const { state } = spheres(40, 32);
    const r = new Renderer(state, { tessellation: { segments: 32 } });
    const camera = new Camera();
    r.render(camera, 120, 120);
    const bsp = (r as unknown as { exact: { clusters: { bsp: ClusterBsp; dead: boolean }[] } }).exact.clusters.find((c) => !c.dead)!.bsp;
    expect(bsp.work).toBeLessThan(1e8 + 1e5); // stops within one face of the cap
    expect(bsp.peelWork).toBeLessThan(5e7 + 1e6); // and peeling within one plane of its own
    expect(r.frame.stats.clusters).toBe(1);
    expect(r.frame.stats.drawn).toBeGreaterThan(100);
    expect(r.frame.stats.clustersSorted).toBe(bsp.sorted ? 1 : 0);
  });

  it('draws a scene whose tree passes its share in painter\'s order, each face once, and orders it exactly again once it fits', () => {
    // Ten spheres in a pile: the separating-plane tests of their pairs take
    // the tree past a fifth of a budget of 5000; set apart, it costs far less.
    const body = Array.from({ length: 10 }, (_, i) => `<Transform translation="${(i % 3) * 0.1} ${(i % 2) * 0.1} ${i * 0.05}"><Shape><Appearance><Material/></Appearance><Sphere radius="0.3"/></Shape></Transform>`).join('');
    const state = new SceneState(parseXml(x3d(body)));
    const moves = state.scene.children as TransformNode[];
    const tessellation = { segments: 12 };
    const tight = new Renderer(state, { tessellation });
    const exact = new ExactVisibility(5000);
    (tight as unknown as { exact: ExactVisibility }).exact = exact;
    const camera = new Camera();
    /** The frame's polygons in draw order: shape and face, and with `xy` their screen vertices. */
    const drawn = (r: Renderer, xy = false): string[] => {
      const f = r.frame;
      return Array.from(f.order.subarray(0, f.count), (p) => `${f.shape[p]} ${f.face[p]}${xy ? ` ${f.xy.subarray(2 * f.start[p]!, 2 * f.start[p + 1]!).join(' ')}` : ''}`);
    };
    const faces = 10 * 72; // a sphere of 12 segments and 6 rings
    /** What the pile's whole tree costs: the work of a structure whose tree fits, less its cluster's. */
    const treeWork = (): number => {
      const roomy = new ExactVisibility(10_000);
      roomy.prepare(state, state.shapes.map((sh) => tight.meshOf(sh.id)));
      expect(roomy.fallback).toBe(false);
      return roomy.stats.work - roomy.clusters.reduce((w, c) => (c.dead ? w : w + c.bsp!.work + c.bsp!.peelWork), 0);
    };
    const piled = (): void => {
      tight.render(camera, 160, 120);
      expect(tight.meshOf(0)!.faceCount).toBe(72);
      expect(exact.fallback).toBe(true);
      // the tree stopped at the step that took it past its share, well short of the whole tree
      expect(exact.stats.work).toBeGreaterThan(1000);
      expect(exact.stats.work).toBeLessThan(treeWork());
      const s = tight.frame.stats;
      expect(s).toMatchObject({ clusters: 1, clustersSorted: 1, splits: 0, polygonsIn: faces, culledOccluded: 0 });
      // every face once: drawn or culled, and none drawn twice
      const ids = drawn(tight);
      expect(new Set(ids).size).toBe(ids.length);
      expect(s.drawn + s.culledBackface + s.culledFrustum).toBe(faces);
      expect(s.drawn).toBeGreaterThan(0);
      // the faces a renderer with painter's order draws, in its order
      const painter = new Renderer(state, { tessellation, visibility: 'painter' });
      painter.render(camera, 160, 120);
      expect(ids).toEqual(drawn(painter));
    };
    piled();
    // apart, the same structure builds its tree again and orders the scene as one with the full budget does
    moves.forEach((t, i) => state.setField(t, 'translation', [-3.6 + i * 0.8, 0, 0]));
    tight.render(camera, 160, 120);
    expect(exact.fallback).toBe(false);
    expect(tight.frame.stats).toMatchObject({ clusters: 0, clustersSorted: 0, polygonsIn: faces });
    const roomy = new Renderer(state, { tessellation });
    roomy.render(camera, 160, 120);
    expect(drawn(tight, true)).toEqual(drawn(roomy, true));
    // and piled up again, the fallback once more
    moves.forEach((t, i) => state.setField(t, 'translation', [(i % 3) * 0.1, (i % 2) * 0.1, i * 0.05]));
    piled();
  });
});

describe('the geometry it relies on', () => {
  it('unit meshes are convex: every vertex on or behind every face plane', () => {
    const d = (n: number) => ({ segments: n, rings: Math.max(2, n / 2), fan: false });
    const meshes = [unitBox()];
    for (const n of [3, 8, 12, 24, 64]) {
      meshes.push(unitSphere(d(n)), unitCylinder(d(n), { side: true, top: true, bottom: true }), unitCone(d(n), { side: true, bottom: true }));
    }
    meshes.push(unitSphere({ segments: 8, rings: 8, fan: true }), unitCone({ segments: 16, rings: 8, fan: true }, { side: true, bottom: true }));
    for (const m of meshes) {
      let worst = -Infinity;
      for (let f = 0; f < m.faceCount; f++) {
        const p = m.facePlanes;
        for (let v = 0; v < m.vertexCount; v++) {
          const s = p[f * 4]! * m.positions[v * 3]! + p[f * 4 + 1]! * m.positions[v * 3 + 1]! + p[f * 4 + 2]! * m.positions[v * 3 + 2]! - p[f * 4 + 3]!;
          worst = Math.max(worst, s);
        }
      }
      expect(worst).toBeLessThan(1e-12);
    }
  });

  it('support functions bound every tessellation and are reached by the exact primitive', () => {
    const state = new SceneState(parseXml(randomScene(7, { count: 12, spread: 3 })));
    const r = rng(99);
    for (const s of state.shapes) {
      const detail = { segments: 64, rings: 32, fan: false };
      const mesh = s.kind === 'box' ? unitBox() : s.kind === 'sphere' ? unitSphere(detail)
        : s.kind === 'cylinder' ? unitCylinder(detail, { side: true, top: true, bottom: true }) : unitCone(detail, { side: true, bottom: true });
      for (let k = 0; k < 20; k++) {
        const n = [r() - 0.5, r() - 0.5, r() - 0.5];
        const l = Math.hypot(...n);
        const [x, y, z] = n.map((c) => c / l) as [number, number, number];
        const h = support(s, x, y, z);
        let best = -Infinity;
        const o = s.object, p = mesh.positions;
        for (let v = 0; v < mesh.vertexCount; v++) {
          const wx = o[0]! * p[v * 3]! + o[4]! * p[v * 3 + 1]! + o[8]! * p[v * 3 + 2]! + o[12]!;
          const wy = o[1]! * p[v * 3]! + o[5]! * p[v * 3 + 1]! + o[9]! * p[v * 3 + 2]! + o[13]!;
          const wz = o[2]! * p[v * 3]! + o[6]! * p[v * 3 + 1]! + o[10]! * p[v * 3 + 2]! + o[14]!;
          best = Math.max(best, x * wx + y * wy + z * wz);
        }
        expect(best).toBeLessThanOrEqual(h + 1e-12);
        expect(best).toBeGreaterThan(h - 0.01 * s.bounds[3]!); // 64 segments come within 0.12 % of the circle
      }
    }
  });

  it('a separating plane, when found, has one shape wholly on each side; overlapping centres never separate', () => {
    const state = new SceneState(parseXml(randomScene(11, { count: 30, spread: 2 })));
    const plane = new Float64Array(4);
    let found = 0, refused = 0;
    for (const a of state.shapes) {
      for (const b of state.shapes) {
        if (a === b) continue;
        if (!separate(a, b, 1e-9, plane)) { refused++; continue; }
        found++;
        const [x, y, z, d] = plane as unknown as [number, number, number, number];
        expect(support(a, x, y, z)).toBeLessThanOrEqual(d + 1e-9);
        expect(-support(b, -x, -y, -z)).toBeGreaterThanOrEqual(d - 1e-9);
      }
    }
    expect(found).toBeGreaterThan(100);
    expect(refused).toBeGreaterThan(10);
    const same = new SceneState(parseXml(x3d('<Shape><Sphere/></Shape><Transform rotation="0 1 0 1"><Shape><Box size="0.1 5 0.1"/></Shape></Transform>')));
    expect(separate(same.shapes[0]!, same.shapes[1]!, 1e-9, plane)).toBe(false);
  });
});
