import { describe, expect, it } from 'vitest';
import { Point3D } from '../../src/geometry/point.js';
import { Box, Cone, Cylinder, Primitive, Sphere } from '../../src/tessellate/primitive.js';

describe('Primitive classes', () => {
  it('give the seed\'s polygon counts', () => {
    expect(new Cone().polygonCount('seed')).toBe(32);
    expect(new Sphere().polygonCount('seed')).toBe(64);
    expect(new Box().polygonCount()).toBe(6);
  });

  it('build their node with spec defaults and check given fields', () => {
    expect(new Sphere({ radius: 2 }).node).toMatchObject({ nodeType: 'Sphere', radius: 2, solid: true });
    expect(new Cylinder().node).toMatchObject({ radius: 1, height: 2, top: true, side: true, bottom: true });
    expect(() => new Sphere({ radius: -1 })).toThrow('-1 is outside (0, ∞)');
  });

  it('hand out polygons whose vertices lie on the real-sized surface', () => {
    const polys = new Sphere({ radius: 2 }).polygons({ segments: 12 });
    expect(polys).toHaveLength(12 * 6);
    for (const p of polys) {
      for (const v of p.vertices()) expect(Math.hypot(v.x, v.y, v.z)).toBeCloseTo(2, 12);
      // the eye far out along the face normal sees the face
      const [nx, ny, nz] = p.planeNormal;
      expect(p.facesPoint([nx * 100, ny * 100, nz * 100])).toBe(true);
      expect(p.facesPoint([0, 0, 0])).toBe(false);
    }
  });

  it('keep analytic normals perpendicular to the surface under the primitive\'s own size', () => {
    // a flat cone: the side normal at angle 0 is (0, r, h)/|·| for radius 4 and height 1
    const m = new Cone({ bottomRadius: 4, height: 1 }).mesh({ segments: 8 });
    const len = Math.hypot(4, 1);
    expect(m.normals[1]).toBeCloseTo(4 / len, 12);
    expect(m.normals[2]).toBeCloseTo(1 / len, 12);
  });

  it('wrap an existing node with Primitive.of', () => {
    const box = new Box({ size: [1, 2, 3] });
    const again = Primitive.of(box.node);
    expect(again).toBeInstanceOf(Box);
    expect(again.node).toBe(box.node);
    const xs = again.polygons().flatMap((p) => p.vertices().map((v) => v.y));
    expect(Math.max(...xs)).toBe(1);
  });
});

describe('Point3D', () => {
  it('is a live view of a typed array', () => {
    const a = new Float64Array([0, 0, 0, 1, 2, 3]);
    const p = new Point3D(a, 1);
    expect(p.toArray()).toEqual([1, 2, 3]);
    p.x = 9;
    expect(a[3]).toBe(9);
    expect(Point3D.of(4, 5, 6).toString()).toBe('4 5 6');
  });
});
