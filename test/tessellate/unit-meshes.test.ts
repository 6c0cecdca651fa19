import { describe, expect, it } from 'vitest';
import type { Mesh } from '../../src/geometry/mesh.js';
import { LEVELS, SEED_ROUND, SEED_SPHERE, chooseLevel, segmentsFor } from '../../src/tessellate/detail.js';
import { unitBox, unitCone, unitCylinder, unitSphere } from '../../src/tessellate/unit-meshes.js';

const ALL = { side: true, top: true, bottom: true };
const fine = { segments: 24, rings: 12, fan: false };

/** Every face's plane normal agrees with the analytic normal (so faces wind outward). */
function windsOutward(m: Mesh): boolean {
  for (let f = 0; f < m.faceCount; f++) {
    const d = m.facePlanes[f * 4]! * m.faceNormals[f * 3]! + m.facePlanes[f * 4 + 1]! * m.faceNormals[f * 3 + 1]!
      + m.facePlanes[f * 4 + 2]! * m.faceNormals[f * 3 + 2]!;
    if (!(d > 0.7)) return false;
  }
  return true;
}

/** Every face is planar: all its corners lie on its plane. */
function planar(m: Mesh): boolean {
  for (let f = 0; f < m.faceCount; f++) {
    for (let k = m.faceStart[f]!; k < m.faceStart[f + 1]!; k++) {
      const v = m.indices[k]! * 3;
      const s = m.facePlanes[f * 4]! * m.positions[v]! + m.facePlanes[f * 4 + 1]! * m.positions[v + 1]!
        + m.facePlanes[f * 4 + 2]! * m.positions[v + 2]! - m.facePlanes[f * 4 + 3]!;
      if (Math.abs(s) > 1e-12) return false;
    }
  }
  return true;
}

describe('unit primitives', () => {
  it('has no vertex colours and is convex', () => {
    for (const m of [unitBox(), unitSphere(fine), unitCylinder(fine, ALL), unitCone(fine, ALL)]) {
      expect(m.colors).toBeNull();
      expect(m.convex).toBe(true);
    }
  });

  it('has the seed translator\'s counts: a cone 32 polygons, a sphere 64', () => {
    expect(unitCone(SEED_ROUND, ALL).faceCount).toBe(32);
    expect(unitSphere(SEED_SPHERE).faceCount).toBe(64);
  });

  it('winds every face counter-clockwise seen from outside, and keeps faces planar', () => {
    for (const m of [unitBox(), unitSphere(fine), unitSphere(SEED_SPHERE), unitCylinder(fine, ALL),
      unitCylinder({ ...fine, fan: true }, ALL), unitCone(fine, ALL), unitCone(SEED_ROUND, ALL)]) {
      expect(windsOutward(m)).toBe(true);
      expect(planar(m)).toBe(true);
    }
  });

  it('puts vertices on the true surface, with unit analytic normals', () => {
    const s = unitSphere(fine);
    for (let v = 0; v < s.vertexCount; v++) {
      const [x, y, z] = [s.positions[v * 3]!, s.positions[v * 3 + 1]!, s.positions[v * 3 + 2]!];
      expect(Math.hypot(x, y, z)).toBeCloseTo(1, 12);
      expect(s.normals[v * 3]).toBeCloseTo(x, 12);
    }
    // cone side normal at angle 0 is (0, 1, 2)/√5 for radius 1, height 2
    const c = unitCone(fine, { side: true, bottom: false });
    expect(c.normals[1]).toBeCloseTo(1 / Math.sqrt(5), 12);
    expect(c.normals[2]).toBeCloseTo(2 / Math.sqrt(5), 12);
  });

  it('leaves out the parts switched off', () => {
    expect(unitCylinder(fine, { side: false, top: true, bottom: false }).faceCount).toBe(1);
    expect(unitCylinder(fine, { side: true, top: false, bottom: false }).faceCount).toBe(24);
    expect(unitCone(fine, { side: false, bottom: false }).faceCount).toBe(0);
  });

  it('caches: the same detail gives the same mesh object', () => {
    expect(unitSphere(fine)).toBe(unitSphere({ ...fine }));
  });
});

describe('tessellation detail', () => {
  it('matches the silhouette formula: a 62 px sphere needs 18, 25, 35 segments for 1, 0.5, 0.25 px', () => {
    expect(Math.ceil(segmentsFor(62, 1))).toBe(18);
    expect(Math.ceil(segmentsFor(62, 0.5))).toBe(25);
    expect(Math.ceil(segmentsFor(62, 0.25))).toBe(35);
  });

  it('picks the coarsest level within tolerance, and no more segments than allowed', () => {
    for (const r of [1, 5, 20, 62, 150, 400, 2000]) {
      const level = chooseLevel(r, 0.5, 256, -1);
      const n = LEVELS[level]!;
      const error = r * (1 - Math.cos(Math.PI / n));
      if (n < 256) expect(error).toBeLessThanOrEqual(0.5);
      if (level > 0) expect(r * (1 - Math.cos(Math.PI / LEVELS[level - 1]!))).toBeGreaterThan(0.5);
    }
    expect(LEVELS[chooseLevel(1e6, 0.5, 64, -1)]).toBe(64);
  });

  it('holds a finer level while the need is only a little below it (no flicker)', () => {
    const level = chooseLevel(100, 0.5, 256, -1);
    const slightlySmaller = chooseLevel(95, 0.5, 256, level);
    expect(slightlySmaller).toBe(level);
    expect(chooseLevel(20, 0.5, 256, level)).toBeLessThan(level);
  });
});
