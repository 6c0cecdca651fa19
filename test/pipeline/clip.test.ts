import { describe, expect, it } from 'vitest';
import { CUT, Clipper, OUT_NEAR, REJECT, outcode } from '../../src/pipeline/clip.js';
import { View } from '../../src/pipeline/view.js';
import { Camera } from '../../src/scene/camera.js';

function view(): View {
  const v = new View();
  v.setup(new Camera(), 100, 100); // near 0.125, guard 100 px
  return v;
}

describe('homogeneous clipping', () => {
  it('cuts a polygon crossing the near plane exactly at W = near', () => {
    const v = view();
    const c = new Clipper();
    // a triangle with one vertex behind the camera (W = −1) and two in front (W = 1)
    const tri = [50, 50, 1, 60, 50, 1, 50, 50, -1];
    c.points.set(tri);
    const n = c.clip(3, OUT_NEAR, v);
    expect(n).toBe(4);
    const pts = [...c.points.subarray(0, n * 3)];
    const ws = pts.filter((_, i) => i % 3 === 2);
    expect(ws.every((w) => w >= v.near - 1e-15)).toBe(true);
    expect(ws.filter((w) => Math.abs(w - v.near) < 1e-12)).toHaveLength(2);
    // the cut points lie on the original edges: from (60,50,1) to (50,50,−1) at W = 0.125 → t = 0.4375
    expect(pts).toContain(60 + 0.4375 * -10);
  });

  it('drops a polygon wholly behind the near plane', () => {
    const v = view();
    const c = new Clipper();
    c.points.set([0, 0, 0.1, 1, 0, 0.1, 0, 1, -3]);
    expect(c.clip(3, OUT_NEAR, v)).toBe(0);
  });

  it('keeps every vertex inside the guard band after cutting', () => {
    const v = view();
    const c = new Clipper();
    // a huge triangle far beyond the left and right edges
    c.points.set([-1e9, 50, 1, 1e9, -1e9, 1, 0, 1e9, 1]);
    const n = c.clip(3, CUT, v);
    expect(n).toBeGreaterThanOrEqual(3);
    for (let i = 0; i < n; i++) {
      const x = c.points[i * 3]! / c.points[i * 3 + 2]!, y = c.points[i * 3 + 1]! / c.points[i * 3 + 2]!;
      expect(x).toBeGreaterThanOrEqual(-100 - 1e-6);
      expect(x).toBeLessThanOrEqual(200 + 1e-6);
      expect(y).toBeLessThanOrEqual(200 + 1e-6);
      expect(y).toBeGreaterThanOrEqual(-100 - 1e-6);
    }
  });

  it('outcodes: inside is 0, beyond one edge rejects', () => {
    const v = view();
    expect(outcode(50, 50, 1, v)).toBe(0);
    expect(outcode(-10, 50, 1, v) & REJECT).not.toBe(0);
    expect(outcode(-10, 50, 1, v) & CUT).toBe(0); // beyond the edge, inside the guard band
    expect(outcode(-1000, 50, 1, v) & CUT).not.toBe(0);
    expect(outcode(50, 50, 0.1, v) & OUT_NEAR).not.toBe(0);
  });
});
