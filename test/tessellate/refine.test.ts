// Refinement for lighting: faces are subdivided where the colour is not
// close to linear across them, with no crack (every edge still has its
// neighbour), and the interpolated colour then follows the lighting.
import { describe, expect, it } from 'vitest';
import type { Mesh } from '../../src/geometry/mesh.js';
import { unitMesh } from '../../src/tessellate/unit-meshes.js';
import { refineMesh, type RefineProbe } from '../../src/tessellate/refine.js';
import { createNode } from '../../src/x3d/create.js';
import type { BoxNode, SphereNode } from '../../src/x3d/graph.js';

/** A pool of light: 1 within `r` of (cx, cy, cz), falling off linearly to 0 at 2r — like a spot's cone on a wall. */
function pool(cx: number, cy: number, cz: number, r: number, peak = true): RefineProbe {
  return {
    colour(out, px, py, pz) {
      const d = Math.hypot(px - cx, py - cy, pz - cz);
      out[0] = out[1] = out[2] = d <= r ? 1 : d >= 2 * r ? 0 : 2 - d / r;
    },
    scale: () => 100,
    peak(mesh: Mesh, f: number) {
      if (!peak) return false;
      // the pool's centre on the face: within its box (the box's faces are axis-aligned squares)
      const a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!;
      const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      for (let k = a; k < b; k++) for (let c = 0; c < 3; c++) {
        const v = mesh.positions[mesh.indices[k]! * 3 + c]!;
        lo[c] = Math.min(lo[c]!, v); hi[c] = Math.max(hi[c]!, v);
      }
      return [cx, cy, cz].every((v, c) => v >= lo[c]! - 1e-9 && v <= hi[c]! + 1e-9);
    },
  };
}

const box = (): Mesh => unitMesh(createNode('Box') as BoxNode, { segments: 4, rings: 4, fan: false });
// sizes on screen: 100 px per unit everywhere
const limits = { tolerance: 2 / 255, minEdge: 1, maxTurn: Math.PI, minTurnEdge: 1, levels: 6, maxFaces: 100_000 };

/** The largest |interpolated − true| colour over points spread across every face (fan triangles from corner 0). */
function worstError(mesh: Mesh, probe: RefineProbe): number {
  const out = new Float64Array(3), c = new Float64Array(3);
  let worst = 0;
  for (let f = 0; f < mesh.faceCount; f++) {
    const a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!;
    const colourOf = (v: number): number => {
      const p = mesh.positions;
      probe.colour(c, p[v * 3]!, p[v * 3 + 1]!, p[v * 3 + 2]!, 0, 0, 1, null, 0);
      return c[0]!;
    };
    for (let k = a + 1; k + 1 < b; k++) {
      const v = [mesh.indices[a]!, mesh.indices[k]!, mesh.indices[k + 1]!];
      const cv = v.map(colourOf);
      for (let i = 0; i <= 16; i++) for (let j = 0; i + j <= 16; j++) {
        const u = i / 16, w = j / 16, t = 1 - u - w;
        const p = [0, 1, 2].map((i) => mesh.positions[v[0]! * 3 + i]! * t + mesh.positions[v[1]! * 3 + i]! * u + mesh.positions[v[2]! * 3 + i]! * w);
        probe.colour(out, p[0]!, p[1]!, p[2]!, 0, 0, 1, null, 0);
        worst = Math.max(worst, Math.abs(out[0]! - (cv[0]! * t + cv[1]! * u + cv[2]! * w)));
      }
    }
  }
  return worst;
}

describe('refinement for lighting', () => {
  it('finds a pool smaller than a face, with no vertex in it, and follows it to the tolerance', () => {
    const base = box(), probe = pool(0.1, -0.2, 1, 0.15);
    expect(worstError(base, probe)).toBeGreaterThan(0.9); // the corners are all dark: the pool is missed
    const mesh = refineMesh(base, probe, limits);
    expect(mesh.faceCount).toBeGreaterThan(base.faceCount);
    // only the lit face is cut up
    const onLit = Array.from({ length: mesh.faceCount }, (_, f) => mesh.facePlanes[f * 4 + 2]! > 0.99).filter(Boolean).length;
    expect(mesh.faceCount - onLit).toBeLessThan(5 * 4 * 6);
    expect(worstError(mesh, probe)).toBeLessThan(0.12);
  });

  it('leaves no crack: every edge has the face across it, and the surface is the same', () => {
    const base = box(), mesh = refineMesh(base, pool(0.9, 0.9, 1, 0.3), limits);
    expect(mesh.faceCount).toBeGreaterThan(base.faceCount);
    for (let k = 0; k < mesh.indices.length; k++) expect(mesh.neighbors[k]).toBeGreaterThanOrEqual(0);
    expect(mesh.convex).toBe(true);
    const area = (m: Mesh): number => {
      let sum = 0;
      for (let f = 0; f < m.faceCount; f++) {
        const a = m.faceStart[f]!, b = m.faceStart[f + 1]!, p = m.positions, i = m.indices;
        for (let k = a + 1; k + 1 < b; k++) {
          const o = i[a]! * 3, q = i[k]! * 3, r = i[k + 1]! * 3;
          const ux = p[q]! - p[o]!, uy = p[q + 1]! - p[o + 1]!, uz = p[q + 2]! - p[o + 2]!, vx = p[r]! - p[o]!, vy = p[r + 1]! - p[o + 1]!, vz = p[r + 2]! - p[o + 2]!;
          sum += Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / 2;
        }
      }
      return sum;
    };
    expect(area(mesh)).toBeCloseTo(area(base), 9);
  });

  it('shares each new point between the faces on both sides of a crease', () => {
    // the pool on the box's edge x = 1, z = 1: both faces there are cut, at the same points
    const mesh = refineMesh(box(), pool(1, 0, 1, 0.2), limits);
    const key = (v: number): string => [0, 1, 2].map((c) => mesh.positions[v * 3 + c]!).join(',');
    const onEdge = (face: number): Set<string> => {
      const s = new Set<string>();
      for (let k = mesh.faceStart[face]!; k < mesh.faceStart[face + 1]!; k++) {
        const v = mesh.indices[k]!;
        if (Math.abs(mesh.positions[v * 3]! - 1) < 1e-12 && Math.abs(mesh.positions[v * 3 + 2]! - 1) < 1e-12) s.add(key(v));
      }
      return s;
    };
    const front = new Set<string>(), side = new Set<string>();
    for (let f = 0; f < mesh.faceCount; f++) {
      const n = mesh.facePlanes.subarray(f * 4, f * 4 + 3);
      if (n[2]! > 0.99) for (const p of onEdge(f)) front.add(p);
      if (n[0]! > 0.99) for (const p of onEdge(f)) side.add(p);
    }
    expect(front.size).toBeGreaterThan(4);
    expect([...front].sort()).toEqual([...side].sort());
  });

  it('leaves a mesh whose lighting is linear as it is, and stops at the shortest edge', () => {
    const linear: RefineProbe = { colour(out, px) { out[0] = out[1] = out[2] = (px + 1) / 2; }, peak: () => false, scale: () => 100 };
    const base = box();
    expect(refineMesh(base, linear, limits)).toBe(base);
    const coarse = refineMesh(base, pool(0.1, -0.2, 1, 0.15), { ...limits, minEdge: 100 });
    // edges of the unit box are 2 long: one pass, then none shorter than 1 is cut again
    for (let f = 0; f < coarse.faceCount; f++) {
      for (let k = coarse.faceStart[f]!; k < coarse.faceStart[f + 1]!; k++) expect(coarse.neighbors[k]).toBeGreaterThanOrEqual(0);
    }
    expect(coarse.faceCount).toBeLessThanOrEqual(6 + 3 * 8);
  });

  it('for a highlight, splits the edges along which the normals turn more than allowed, until none does', () => {
    const sphere = unitMesh(createNode('Sphere') as SphereNode, { segments: 16, rings: 8, fan: false });
    const flat: RefineProbe = { colour(out) { out[0] = out[1] = out[2] = 0.5; }, peak: () => false, scale: () => 100 };
    const turn = (m: Mesh): number => {
      let most = 0;
      for (let f = 0; f < m.faceCount; f++) {
        for (let k = m.faceStart[f]!; k < m.faceStart[f + 1]!; k++) {
          const a = m.indices[k]!, b = m.indices[k + 1 < m.faceStart[f + 1]! ? k + 1 : m.faceStart[f]!]!;
          const n = m.normals, d = n[a * 3]! * n[b * 3]! + n[a * 3 + 1]! * n[b * 3 + 1]! + n[a * 3 + 2]! * n[b * 3 + 2]!;
          most = Math.max(most, Math.acos(Math.min(1, d)));
        }
      }
      return most;
    };
    expect(turn(sphere)).toBeGreaterThan(0.3);
    const mesh = refineMesh(sphere, flat, { ...limits, maxTurn: 0.1 });
    expect(turn(mesh)).toBeLessThanOrEqual(0.1 + 1e-9);
    for (let k = 0; k < mesh.indices.length; k++) expect(mesh.neighbors[k]).toBeGreaterThanOrEqual(0);
    // without a turn limit the same probe cuts nothing
    expect(refineMesh(sphere, flat, limits)).toBe(sphere);
  });
});
