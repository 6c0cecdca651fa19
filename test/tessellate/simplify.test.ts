import { describe, expect, it } from 'vitest';
import { MeshBuilder, type Mesh } from '../../src/geometry/mesh.js';
import { DraftMeshes, MIN_SIMPLIFIED_FACES, levelFor, onSimplified } from '../../src/tessellate/simplify.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { parseXml, x3d } from '../helpers/parse.js';

/** A sphere of radius about 2 with broad smooth lumps, m × n quads as triangles; `flat`: each face its own vertices (as creaseAngle 0 makes them). */
function blob(m: number, n: number, options: { flat?: boolean; colour?: (x: number, y: number, z: number) => number[] } = {}): Mesh {
  const b = new MeshBuilder();
  const at = (i: number, j: number): number[] => {
    const phi = (Math.PI * i) / n, th = (2 * Math.PI * j) / m;
    const r = 2 * (1 + 0.08 * Math.sin(3 * th) * Math.sin(2 * phi) + 0.05 * Math.cos(5 * phi + th));
    return [r * Math.sin(phi) * Math.cos(th), r * Math.cos(phi), r * Math.sin(phi) * Math.sin(th)];
  };
  const shared = new Map<string, number>();
  /** Corner (i, j) of a face coloured `c`: shared with the faces around it unless `flat`, where it has the face's normal. */
  const vertex = (i: number, j: number, c: number[] | undefined, normal: number[]): number => {
    const [x, y, z] = at(i, j) as [number, number, number];
    const [nx, ny, nz] = options.flat ? normal as [number, number, number] : [x, y, z];
    const make = (): number => c ? b.coloredVertex(x, y, z, nx, ny, nz, c[0]!, c[1]!, c[2]!) : b.vertex(x, y, z, nx, ny, nz);
    if (options.flat) return make();
    const k = `${i === 0 ? 0 : i === n ? n : `${i},${j % m}`} ${String(c)}`;
    let v = shared.get(k);
    if (v === undefined) shared.set(k, v = make());
    return v;
  };
  const face = (corners: number[][], c: number[] | undefined): void => {
    const [p, q, r] = corners.map(([i, j]) => at(i!, j!)) as [number[], number[], number[]];
    const u = [q[0]! - p[0]!, q[1]! - p[1]!, q[2]! - p[2]!], v = [r[0]! - p[0]!, r[1]! - p[1]!, r[2]! - p[2]!];
    const n = [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
    b.face(corners.map(([i, j]) => vertex(i!, j!, c, n)));
  };
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < m; j++) {
      const c = options.colour?.(...(at(i + 0.5, j + 0.5) as [number, number, number]));
      if (i > 0) face([[i, j], [i, j + 1], [i + 1, j + 1]], c);
      if (i < n - 1) face([[i, j], [i + 1, j + 1], [i + 1, j]], c);
    }
  }
  return b.build();
}

/** Distance from point p to triangle abc (closest point by region tests, Ericson, Real-Time Collision Detection §5.1.5). */
function pointTriangle(p: number[], a: number[], b: number[], c: number[]): number {
  const sub = (u: number[], v: number[]): number[] => [u[0]! - v[0]!, u[1]! - v[1]!, u[2]! - v[2]!];
  const dot = (u: number[], v: number[]): number => u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!;
  const at = (u: number[], s: number, v: number[], t: number, w: number[]): number[] => [u[0]! + s * v[0]! + t * w[0]!, u[1]! + s * v[1]! + t * w[1]!, u[2]! + s * v[2]! + t * w[2]!];
  const ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const d1 = dot(ab, ap), d2 = dot(ac, ap);
  let q: number[];
  if (d1 <= 0 && d2 <= 0) q = a;
  else {
    const bp = sub(p, b), d3 = dot(ab, bp), d4 = dot(ac, bp);
    const cp = sub(p, c), d5 = dot(ab, cp), d6 = dot(ac, cp);
    const vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) q = b;
    else if (vc <= 0 && d1 >= 0 && d3 <= 0) q = at(a, d1 / (d1 - d3), ab, 0, ac);
    else if (d6 >= 0 && d5 <= d6) q = c;
    else if (vb <= 0 && d2 >= 0 && d6 <= 0) q = at(a, 0, ab, d2 / (d2 - d6), ac);
    else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
      const w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
      q = at(b, w, sub(c, b), 0, ab);
    } else {
      const den = 1 / (va + vb + vc);
      q = at(a, vb * den, ab, vc * den, ac);
    }
  }
  return Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, p[2]! - q[2]!);
}

/** The farthest any vertex of `base` lies from the surface of `m`. */
function farthest(base: Mesh, m: Mesh): number {
  const corner = (k: number): number[] => { const v = m.indices[k]! * 3; return [m.positions[v]!, m.positions[v + 1]!, m.positions[v + 2]!]; };
  let worst = 0;
  for (let v = 0; v < base.vertexCount; v++) {
    const p = [base.positions[v * 3]!, base.positions[v * 3 + 1]!, base.positions[v * 3 + 2]!];
    let best = Infinity;
    for (let f = 0; f < m.faceCount && best > 0; f++) {
      const s = m.faceStart[f]!;
      best = Math.min(best, pointTriangle(p, corner(s), corner(s + 1), corner(s + 2)));
    }
    worst = Math.max(worst, best);
  }
  return worst;
}

const EXTENT = 4.4; // about the blob's longest side

describe('meshes simplified for draft frames', () => {
  it('draws the full mesh until a level is made, then one within the allowed error', async () => {
    const base = blob(64, 40), drafts = new DraftMeshes();
    // 100 px per unit, 1 px allowed: within 0.01 units
    expect(drafts.meshFor(base, 100, 1)).toBe(base);
    expect(drafts.lastErrorPx).toBe(0);
    await drafts.settle();
    const m = drafts.meshFor(base, 100, 1);
    expect(m.faceCount).toBeLessThan(base.faceCount / 2);
    expect(drafts.lastErrorPx).toBeGreaterThan(0);
    expect(drafts.lastErrorPx).toBeLessThanOrEqual(1);
    // the surface moved no farther than the error said, with a margin for the simplifier's estimate of it
    expect(farthest(base, m)).toBeLessThanOrEqual(1.5 * (drafts.lastErrorPx / 100));
    // made once: the same mesh again
    expect(drafts.meshFor(base, 100, 1)).toBe(m);
  });

  it('keeps more faces where less error is allowed, and the whole mesh where no level is fine enough', async () => {
    const base = blob(64, 40), drafts = new DraftMeshes();
    const counts: number[] = [];
    for (const px of [8, 2, 0.5]) {
      drafts.meshFor(base, 100, px);
      await drafts.settle();
      counts.push(drafts.meshFor(base, 100, px).faceCount);
      expect(drafts.lastErrorPx).toBeLessThanOrEqual(px);
    }
    expect(counts[0]).toBeLessThan(counts[1]!);
    expect(counts[1]).toBeLessThan(counts[2]!);
    // a millionth of the extent: no level is that fine
    expect(levelFor(1e-6 / EXTENT)).toBe(-1);
    expect(drafts.meshFor(base, 1e6, 1)).toBe(base);
  });

  it('simplifies flat-faced meshes (a vertex per face corner) as far as smooth ones', async () => {
    const smooth = blob(64, 40), flat = blob(64, 40, { flat: true }), drafts = new DraftMeshes();
    expect(flat.vertexCount).toBe(3 * flat.faceCount);
    drafts.meshFor(smooth, 100, 2);
    drafts.meshFor(flat, 100, 2);
    await drafts.settle();
    const a = drafts.meshFor(smooth, 100, 2).faceCount, b = drafts.meshFor(flat, 100, 2).faceCount;
    expect(b).toBeLessThan(flat.faceCount / 3);
    expect(Math.abs(a - b)).toBeLessThan(0.2 * a);
  });

  it('keeps creases where the mesh has them: a smooth mesh stays smooth, a flat-faced one creased at every edge', async () => {
    const smooth = blob(64, 40), flat = blob(64, 40, { flat: true }), drafts = new DraftMeshes();
    const sharedShare = (m: Mesh): number => {
      let shared = 0, inner = 0;
      for (let k = 0; k < m.neighbors.length; k++) {
        if (m.neighbors[k]! < 0) continue;
        inner++;
        if (m.sharedEdges[k] === 1) shared++;
      }
      return shared / inner;
    };
    drafts.meshFor(smooth, 100, 2);
    drafts.meshFor(flat, 100, 2);
    await drafts.settle();
    const a = drafts.meshFor(smooth, 100, 2), b = drafts.meshFor(flat, 100, 2);
    expect(a).not.toBe(smooth);
    expect(b).not.toBe(flat);
    expect(sharedShare(smooth)).toBe(1);
    expect(sharedShare(a)).toBeGreaterThan(0.99);
    expect(sharedShare(flat)).toBe(0);
    // most edges stay creases; faces whose normals both come nearest one face of the base share its vertices
    expect(sharedShare(b)).toBeLessThan(0.25);
  });

  it('keeps a boundary between colours: no simplified face spans two', async () => {
    const red = [1, 0, 0], blue = [0, 0, 1];
    const base = blob(64, 40, { flat: true, colour: (x) => (x < 0 ? red : blue) }), drafts = new DraftMeshes();
    drafts.meshFor(base, 100, 4);
    await drafts.settle();
    const m = drafts.meshFor(base, 100, 4);
    expect(m.faceCount).toBeLessThan(base.faceCount / 2);
    let mixed = 0;
    for (let f = 0; f < m.faceCount; f++) {
      const s = m.faceStart[f]!, c0 = m.colors![m.indices[s]! * 3]!;
      for (let k = s + 1; k < m.faceStart[f + 1]!; k++) if (m.colors![m.indices[k]! * 3] !== c0) mixed++;
    }
    expect(mixed).toBe(0);
  });

  it('leaves small meshes whole', async () => {
    const base = blob(16, 12), drafts = new DraftMeshes();
    expect(base.faceCount).toBeLessThan(MIN_SIMPLIFIED_FACES);
    drafts.meshFor(base, 100, 8);
    await drafts.settle();
    expect(drafts.meshFor(base, 100, 8)).toBe(base);
  });
});

describe('a Renderer at a draft level', () => {
  /** An IndexedFaceSet of the blob's faces, as a file would give it. */
  function sceneOf(m: Mesh): SceneState {
    const points: string[] = [];
    for (let v = 0; v < m.vertexCount; v++) points.push(`${m.positions[v * 3]!.toFixed(5)} ${m.positions[v * 3 + 1]!.toFixed(5)} ${m.positions[v * 3 + 2]!.toFixed(5)}`);
    const idx: string[] = [];
    for (let f = 0; f < m.faceCount; f++) idx.push(`${[...m.indices.subarray(m.faceStart[f]!, m.faceStart[f + 1]!)].join(' ')} -1`);
    return new SceneState(parseXml(x3d(`<Viewpoint position="0 0 8"/><Shape><Appearance><Material/></Appearance>`
      + `<IndexedFaceSet creaseAngle="3" coordIndex="${idx.join(' ')}"><Coordinate point="${points.join(', ')}"/></IndexedFaceSet></Shape>`)));
  }

  it('draws the mesh simplified while moving, once the level is made, and whole again at full quality', async () => {
    const scene = sceneOf(blob(96, 60));
    const r = new Renderer(scene), camera = cameraFor(scene);
    r.render(camera, 480, 360);
    const full = r.frame.stats.drawn;
    r.setDraft(2);
    const made = new Promise<void>((resolve) => { const stop = onSimplified(() => { stop(); resolve(); }); });
    r.render(camera, 480, 360);
    expect(r.frame.stats.simplifiedPx).toBe(0); // not made yet: drawn whole, flat
    const flat = r.frame.stats.drawn;
    expect(flat).toBeGreaterThan(0.9 * full);
    await made;
    r.invalidate();
    r.render(camera, 480, 360);
    expect(r.frame.stats.drawn).toBeLessThan(flat / 3);
    expect(r.frame.stats.simplifiedPx).toBeGreaterThan(0);
    expect(r.frame.stats.simplifiedPx).toBeLessThanOrEqual(2);
    r.setDraft(0);
    r.render(camera, 480, 360);
    expect(r.frame.stats.drawn).toBe(full);
    expect(r.frame.stats.simplifiedPx).toBe(0);
  });

  it('prepares the draft levels between frames when asked, so the first draft frame draws them', async () => {
    const scene = sceneOf(blob(96, 60));
    const r = new Renderer(scene), camera = cameraFor(scene);
    r.render(camera, 480, 360);
    let made = 0;
    const stop = onSimplified(() => made++);
    r.prepareDrafts();
    // three levels at most (1, 2 and 8 px may fall on fewer), each in a task of its own
    for (let k = 0; k < 200 && made < 3; k++) await new Promise((resolve) => setTimeout(resolve, 10));
    stop();
    expect(made).toBeGreaterThan(0);
    const errors: number[] = [];
    for (const level of [1, 2, 3]) {
      r.setDraft(level);
      r.render(camera, 480, 360);
      errors.push(r.frame.stats.simplifiedPx);
    }
    for (const [i, limit] of [1, 2, 8].entries()) {
      expect(errors[i]).toBeGreaterThan(0);
      expect(errors[i]).toBeLessThanOrEqual(limit);
    }
  });
});
