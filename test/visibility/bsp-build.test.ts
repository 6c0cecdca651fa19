// A cluster BSP's build keeps all its state in its own Build: builds do not
// see each other, whether they run one after another or one inside another,
// and running out of budget is a flag each step stops at.
import { createHash } from 'node:crypto';
import { describe, expect, it } from 'vitest';
import { SceneState } from '../../src/scene/state.js';
import { unitBox, unitSphere } from '../../src/tessellate/unit-meshes.js';
import { Build, piecesOf } from '../../src/visibility/bsp-build.js';
import { ClusterBsp, SORTED, type BspMember } from '../../src/visibility/bsp.js';
import { parseXml, x3d } from '../helpers/parse.js';

const EPS = 1e-9;

/** Members for the given transforms and meshes, one shape each. */
function cluster(parts: readonly { at: string; mesh: 'sphere' | 'box' }[], segments = 16): BspMember[] {
  const body = parts.map((p) => `<Transform ${p.at}><Shape><Appearance><Material/></Appearance>${p.mesh === 'box' ? '<Box/>' : '<Sphere/>'}</Shape></Transform>`).join('');
  const state = new SceneState(parseXml(x3d(body)));
  const sphere = unitSphere({ segments, rings: segments / 2, fan: false });
  return state.shapes.map((shape, i) => ({ shape, mesh: parts[i]!.mesh === 'box' ? unitBox() : sphere }));
}

/** Three spheres and a box, intersecting, and two other spheres. */
const A = (): BspMember[] => cluster([
  { at: 'translation="0 0 0"', mesh: 'sphere' },
  { at: 'translation="0.6 0.2 0.1" rotation="0.3 0.8 0.5 0.7"', mesh: 'sphere' },
  { at: 'translation="0.3 -0.5 0.4"', mesh: 'sphere' },
  { at: 'translation="0.9 0.1 -0.2" rotation="0 1 0 0.4"', mesh: 'box' },
]);
const B = (): BspMember[] => cluster([
  { at: 'translation="5 0 0"', mesh: 'sphere' },
  { at: 'translation="5.7 0.3 0" scale="0.6 1.2 0.8"', mesh: 'sphere' },
], 24);

const EYES = [[3, 2, 5], [-4, 1, -2], [0.2, 0.1, 0.05], [5, -6, 1]].map((e) => new Float64Array(e));

/** Everything a ClusterBsp holds but its build time, the float arrays bit for bit, and its order from a few eyes. */
function snapshot(bsp: ClusterBsp): Record<string, string | number | boolean> {
  const out: Record<string, string | number | boolean> = {};
  const o = bsp as unknown as Record<string, unknown>;
  for (const k of ['positions', 'edges', 'corners', 'cutPlanes', 'start', 'planes', 'shape', 'face', 'solid', 'faceBase',
    'memberShapes', 'memberFaceBase', 'memberVertexBase', 'vertexBase', 'nodePlane', 'nodes', 'centroids']) {
    const a = o[k] as ArrayBufferView;
    out[k] = createHash('sha256').update(new Uint8Array(a.buffer, a.byteOffset, a.byteLength)).digest('hex');
  }
  for (const k of ['faceSlots', 'vertexSlots', 'facesIn', 'fragments', 'work', 'peelWork', 'sorted', 'objectSpace', 'starved', 'budget']) {
    out[k] = o[k] as number | boolean;
  }
  EYES.forEach((eye, i) => { out[`order${i}`] = order(bsp, eye).join(' '); });
  return out;
}

function order(bsp: ClusterBsp, eye: Float64Array): number[] {
  const runs = new Uint32Array(bsp.fragments * 2 + 2);
  const count = bsp.traverse(eye, runs, 0, new Int32Array(bsp.stackSize));
  const out: number[] = [];
  for (let r = 0; r < count; r += 2) for (let g = runs[r]!; g < runs[r + 1]!; g++) out.push(g);
  return out;
}

/** A Build's outcome as plain values: its nodes with their fragments, cuts, work and flag. */
function outcome(b: Build, nodes: ReturnType<Build['run']>): unknown {
  return {
    nodes: nodes.map((n) => ({ ...n, frags: n.frags.map((g) => [g.shape, g.face, g.a, g.b, g.c, g.d, [...g.pts], [...g.edges], [...g.corners]]) })),
    cuts: [...b.cuts], work: b.work, peelWork: b.peelWork, over: b.over,
  };
}

/** Budgets ample for these clusters, and a split budget they run out of. */
const AMPLE = 1e8, PEEL = 5e7, SCANT = 20_000;

describe('a cluster BSP build', () => {
  it('comes out the same whatever was built before it, over budget or not', () => {
    const a = A(), b = B();
    const alone = {
      a: snapshot(new ClusterBsp(a, EPS)),
      b: snapshot(new ClusterBsp(b, EPS)),
      aTight: snapshot(new ClusterBsp(a, EPS, { budget: 20_000 })),
      bObject: snapshot(new ClusterBsp(b.slice(0, 1), EPS, { objectSpace: true })),
    };
    expect(alone.a.sorted).toBe(false);
    expect(alone.aTight.sorted).toBe(true);
    // in another order, each after builds of other clusters and budgets
    expect(snapshot(new ClusterBsp(a, EPS, { budget: 20_000 }))).toEqual(alone.aTight);
    expect(snapshot(new ClusterBsp(b, EPS))).toEqual(alone.b);
    expect(snapshot(new ClusterBsp(a, EPS))).toEqual(alone.a);
    expect(snapshot(new ClusterBsp(b.slice(0, 1), EPS, { objectSpace: true }))).toEqual(alone.bObject);
    expect(snapshot(new ClusterBsp(a, EPS, { budget: 20_000 }))).toEqual(alone.aTight);
    expect(snapshot(new ClusterBsp(a, EPS))).toEqual(alone.a);
  });

  it('is not disturbed by a whole other build run in the middle of it', () => {
    const a = A(), b = B();
    const inner = { ample: snapshot(new ClusterBsp(b, EPS)), tight: snapshot(new ClusterBsp(b, EPS, { budget: 20_000 })) };
    for (const [outerBudget, innerBudget] of [[AMPLE, Infinity], [AMPLE, 20_000], [SCANT, Infinity], [SCANT, 20_000]] as const) {
      const plain = new Build(EPS, outerBudget, PEEL);
      const expected = outcome(plain, plain.run(piecesOf(a, false)));
      // One fragment of the second piece, read early (nesting in the first
      // piece tests it), starts a build of B the first time it is read.
      const pieces = piecesOf(a, false);
      const g = pieces[1]!.frags[0]!, pts = g.pts;
      let nested: ClusterBsp | null = null;
      Object.defineProperty(g, 'pts', {
        enumerable: true,
        get: () => {
          nested ??= new ClusterBsp(b, EPS, { budget: innerBudget });
          return pts;
        },
      });
      const build = new Build(EPS, outerBudget, PEEL);
      const got = outcome(build, build.run(pieces));
      expect(nested, 'the inner build ran').not.toBeNull();
      expect(got).toEqual(expected);
      expect(build.over).toBe(outerBudget === SCANT);
      expect(snapshot(nested!)).toEqual(innerBudget === Infinity ? inner.ample : inner.tight);
    }
  });

  it('that runs out of budget keeps every face whole, as one never begun does', () => {
    const a = A();
    const full = new ClusterBsp(a, EPS);
    // a budget the split and peeling share, too little for splitting: begun, but sorted
    const tight = new ClusterBsp(a, EPS, { budget: full.work });
    const never = new ClusterBsp(a, EPS, { budget: 0 });
    expect(tight.sorted && never.sorted).toBe(true);
    expect(tight.starved && never.starved).toBe(true);
    expect(tight.work).toBeGreaterThan(0);
    expect(never.work + never.peelWork).toBe(0);
    expect(tight.fragments).toBe(tight.facesIn);
    // the same faces, in the same order, made from the meshes the same way
    const t = snapshot(tight), n = snapshot(never);
    for (const k of ['positions', 'edges', 'corners', 'start', 'planes', 'shape', 'face', 'solid', 'faceBase', 'vertexBase', 'centroids', 'nodes']) {
      expect(t[k], k).toBe(n[k]);
    }
    for (let i = 0; i < EYES.length; i++) expect(t[`order${i}`]).toBe(n[`order${i}`]);
    // one sorted node; no edge is a cut, whatever splitters were made before the budget ran out
    expect(tight.nodes.length).toBe(5);
    expect(tight.nodes[0]! & 3).toBe(SORTED);
    expect(tight.edges.every((e) => e >= 0)).toBe(true);
    expect(tight.cutPlanes.length % 8).toBe(0);
  });

  it('stops at the first face that takes it past its budget, reading nothing more', () => {
    const a = A();
    const longest = Math.max(...a.map((m) => Math.max(...Array.from({ length: m.mesh.faceCount }, (_, f) => 3 * (m.mesh.faceStart[f + 1]! - m.mesh.faceStart[f]!)))));
    const whole = new Build(EPS, AMPLE, PEEL);
    whole.run(piecesOf(a, false));
    expect(whole.over).toBe(false);
    for (const budget of [0, 1000, whole.work / 4, whole.work / 2, whole.work - 1]) for (const peel of [0, PEEL]) {
      const build = new Build(EPS, budget, peel);
      const pieces = piecesOf(a, false);
      const nodes = build.run(pieces);
      expect(build.over).toBe(true);
      expect(build.work).toBeGreaterThan(budget);
      // the last read was one fragment: a face, grown by at most a vertex per cut
      expect(build.work - longest - 3 * (build.cuts.length / 8)).toBeLessThanOrEqual(budget);
      // the fallback: one sorted node of every piece's faces as they came
      expect(nodes).toHaveLength(1);
      expect(nodes[0]!.kind).toBe(SORTED);
      expect(nodes[0]!.frags).toEqual(pieces.flatMap((p) => p.frags));
    }
    // each step on its own: over at its first read, the flag set, no more read
    const pieces = piecesOf(a, false);
    const plane = [1, 0, 0, 0.3];
    const steps: [string, (b: Build) => unknown, unknown][] = [
      ['nestOuter', (b) => b.nestOuter(pieces), -1],
      ['chooseSplitter', (b) => b.chooseSplitter(pieces), null],
      ['divide', (b) => b.divide(pieces, plane, 0), null],
      ['splitsCell', (b) => b.splitsCell(pieces, plane), false],
      ['workLeft', (b) => b.workLeft(pieces, plane), Infinity],
      ['choose', (b) => b.choose(pieces, null), null],
    ];
    for (const [name, step, result] of steps) {
      const b = new Build(EPS, 0, 0);
      expect(step(b), name).toBe(result);
      expect(b.over, name).toBe(true);
      expect(b.work, name).toBeLessThanOrEqual(longest);
      expect(b.cuts, name).toHaveLength(0);
      expect(b.nodes, name).toHaveLength(0);
    }
  });
});
