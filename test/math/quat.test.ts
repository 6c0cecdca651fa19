import { describe, expect, it } from 'vitest';
import * as quat from '../../src/math/quat.js';

const rotate = (q: Float64Array, x: number, y: number, z: number): number[] => {
  const o = new Float64Array(3);
  quat.rotateInto(o, 0, q, x, y, z);
  return [...o];
};

describe('quat', () => {
  it('fromAxisAngle matches SFRotation: a quarter turn about +Y takes −Z to −X', () => {
    const q = quat.fromAxisAngle(quat.create(), 0, 1, 0, Math.PI / 2);
    const [x, y, z] = rotate(q, 0, 0, -1);
    expect(x).toBeCloseTo(-1, 12);
    expect(y).toBeCloseTo(0, 12);
    expect(z).toBeCloseTo(0, 12);
  });

  it('lookRotation points −Z along the direction with +Y towards up', () => {
    const dirs = [[1, 0, 0], [0, 0, 1], [1, 2, 3], [-3, 0.5, 2], [0, -1, 0.001]];
    for (const [dx, dy, dz] of dirs) {
      const q = quat.lookRotation(quat.create(), dx!, dy!, dz!, 0, 1, 0);
      const f = rotate(q, 0, 0, -1), up = rotate(q, 0, 1, 0);
      const len = Math.hypot(dx!, dy!, dz!);
      expect(f[0]).toBeCloseTo(dx! / len, 9);
      expect(f[1]).toBeCloseTo(dy! / len, 9);
      expect(f[2]).toBeCloseTo(dz! / len, 9);
      expect(up[1]).toBeGreaterThan(0); // up stays on the +Y side
    }
  });

  it('lookRotation looking straight up or down still gives a rotation (no NaN)', () => {
    for (const dy of [1, -1]) {
      const q = quat.lookRotation(quat.create(), 0, dy, 0, 0, 1, 0);
      const f = rotate(q, 0, 0, -1);
      expect(f.every(Number.isFinite)).toBe(true);
      expect(f[1]).toBeCloseTo(dy, 12);
      expect(Math.hypot(...q)).toBeCloseTo(1, 12);
    }
  });

  it('multiply composes: b first, then a', () => {
    const a = quat.fromAxisAngle(quat.create(), 0, 0, 1, Math.PI / 2);
    const b = quat.fromAxisAngle(quat.create(), 1, 0, 0, Math.PI / 2);
    const ab = quat.multiply(quat.create(), a, b);
    // b takes +Y to +Z; a leaves +Z where it is
    const [x, y, z] = rotate(ab, 0, 1, 0);
    expect(x).toBeCloseTo(0, 12);
    expect(y).toBeCloseTo(0, 12);
    expect(z).toBeCloseTo(1, 12);
    const alias = Float64Array.from(a);
    quat.multiply(alias, alias, b);
    expect([...alias]).toEqual([...ab]);
  });

  it('toAxisAngle inverts fromAxisAngle', () => {
    const q = quat.fromAxisAngle(quat.create(), 1, 2, 2, 1.2);
    const aa = quat.toAxisAngle(new Float64Array(4), q);
    expect(aa[0]).toBeCloseTo(1 / 3, 12);
    expect(aa[1]).toBeCloseTo(2 / 3, 12);
    expect(aa[3]).toBeCloseTo(1.2, 12);
  });
});
