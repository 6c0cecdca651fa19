import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/math/mat4.js';

// mulberry32: small seeded generator so failures reproduce
function rng(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomMatrix(r: () => number): Float64Array {
  const m = mat4.create();
  for (let i = 0; i < 16; i++) m[i] = r() * 4 - 2;
  m[3] = m[7] = m[11] = 0;
  m[15] = 1;
  return m;
}

function apply(m: Float64Array, x: number, y: number, z: number): number[] {
  const out = new Float64Array(3);
  mat4.transformPointInto(out, 0, m, x, y, z);
  return [...out];
}

describe('mat4', () => {
  it('multiply applies the right operand first', () => {
    const t = mat4.fromTranslation(mat4.create(), 1, 2, 3);
    const s = mat4.fromScaling(mat4.create(), 2, 2, 2);
    const ts = mat4.multiply(mat4.create(), t, s);
    expect(apply(ts, 1, 1, 1)).toEqual([3, 4, 5]); // scale, then translate
  });

  it('multiply and invert give the same result when out aliases an input', () => {
    const r = rng(7);
    for (let k = 0; k < 20; k++) {
      const a = randomMatrix(r), b = randomMatrix(r);
      const expected = mat4.multiply(mat4.create(), a, b);
      const a2 = Float64Array.from(a);
      mat4.multiply(a2, a2, b);
      expect([...a2]).toEqual([...expected]);
      const b2 = Float64Array.from(b);
      mat4.multiply(b2, a, b2);
      expect([...b2]).toEqual([...expected]);
      const inv = mat4.invert(mat4.create(), a)!;
      const a3 = Float64Array.from(a);
      mat4.invert(a3, a3);
      expect([...a3]).toEqual([...inv]);
    }
  });

  it('invert gives the inverse, and null for a singular matrix', () => {
    const r = rng(3);
    const a = randomMatrix(r);
    const p = mat4.multiply(mat4.create(), a, mat4.invert(mat4.create(), a)!);
    const id = mat4.create();
    for (let i = 0; i < 16; i++) expect(p[i]).toBeCloseTo(id[i]!, 10);
    expect(mat4.invert(mat4.create(), mat4.fromScaling(mat4.create(), 1, 0, 1))).toBeNull();
  });

  it('fromRotation turns +X into +Y for a quarter turn about +Z (right-handed)', () => {
    const m = mat4.fromRotation(mat4.create(), 0, 0, 1, Math.PI / 2);
    const [x, y, z] = apply(m, 1, 0, 0);
    expect(x).toBeCloseTo(0, 12);
    expect(y).toBeCloseTo(1, 12);
    expect(z).toBeCloseTo(0, 12);
  });

  it('the normal matrix keeps normals perpendicular under non-uniform scale', () => {
    // The plane x + y = 1 stretched by (3, 1, 1): its normal must stay perpendicular to it.
    const m = mat4.fromScaling(mat4.create(), 3, 1, 1);
    const n = mat4.normalMatrix(mat4.create(), m)!;
    const out = new Float64Array(3);
    mat4.transformDirectionInto(out, 0, n, 1, 1, 0);
    // a direction within the plane: (1, −1, 0) maps to (3, −1, 0)
    expect(out[0]! * 3 + out[1]! * -1).toBeCloseTo(0, 12);
  });

  it('maxScale is the largest stretch, also under shear', () => {
    const r = rng(11);
    for (let k = 0; k < 50; k++) {
      const m = randomMatrix(r);
      // brute force: the longest image of many unit vectors never exceeds maxScale, and gets close
      let best = 0;
      for (let i = 0; i < 4000; i++) {
        const u = r() * 2 - 1, t = r() * 2 * Math.PI, s = Math.sqrt(1 - u * u);
        const v = new Float64Array(3);
        mat4.transformDirectionInto(v, 0, m, s * Math.cos(t), s * Math.sin(t), u);
        best = Math.max(best, Math.hypot(v[0]!, v[1]!, v[2]!));
      }
      const k2 = mat4.maxScale(m);
      expect(best).toBeLessThanOrEqual(k2 * (1 + 1e-9));
      expect(best).toBeGreaterThan(k2 * 0.98);
    }
  });
});
