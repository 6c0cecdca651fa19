import { describe, expect, it } from 'vitest';
import { CUT, Clipper, OUT_NEAR, REJECT, outcode } from '../../src/pipeline/clip.js';
import { CLIP_STRIDE as STRIDE, EDGE_INSIDE as EDGE_CUT, FACE_CLIP } from '../../src/pipeline/record.js';
import { View } from '../../src/pipeline/view.js';
import { Camera } from '../../src/scene/camera.js';

/** X Y W triples → clipper vertices (colour 0, edge tag 1). */
function load(c: Clipper, xyw: number[]): void {
  for (let i = 0; i < xyw.length / 3; i++) {
    c.points.set([xyw[i * 3]!, xyw[i * 3 + 1]!, xyw[i * 3 + 2]!, 0, 0, 0, 1, 0], i * STRIDE);
  }
}

/** Component j of each of the n clipped vertices. */
const column = (c: Clipper, n: number, j: number): number[] => Array.from({ length: n }, (_, i) => c.points[i * STRIDE + j]!);

function view(): View {
  const v = new View();
  v.setup(new Camera(), 100, 100); // near 0.125, guard 100 px
  return v;
}

describe('homogeneous clipping', () => {
  it('cuts a polygon crossing the near plane exactly at W = near', () => {
    const v = view();
    const c = new Clipper(FACE_CLIP);
    // a triangle with one vertex behind the camera (W = −1) and two in front (W = 1)
    const tri = [50, 50, 1, 60, 50, 1, 50, 50, -1];
    load(c, tri);
    const n = c.clip(3, OUT_NEAR, v);
    expect(n).toBe(4);
    const ws = column(c, n, 2);
    expect(ws.every((w) => w >= v.near - 1e-15)).toBe(true);
    expect(ws.filter((w) => Math.abs(w - v.near) < 1e-12)).toHaveLength(2);
    // the cut points lie on the original edges: from (60,50,1) to (50,50,−1) at W = 0.125 → t = 0.4375
    expect(column(c, n, 0)).toContain(60 + 0.4375 * -10);
  });

  it('drops a polygon wholly behind the near plane', () => {
    const v = view();
    const c = new Clipper(FACE_CLIP);
    load(c, [0, 0, 0.1, 1, 0, 0.1, 0, 1, -3]);
    expect(c.clip(3, OUT_NEAR, v)).toBe(0);
  });

  it('keeps every vertex inside the guard band after cutting', () => {
    const v = view();
    const c = new Clipper(FACE_CLIP);
    // a huge triangle far beyond the left and right edges
    load(c, [-1e9, 50, 1, 1e9, -1e9, 1, 0, 1e9, 1]);
    const n = c.clip(3, CUT, v);
    expect(n).toBeGreaterThanOrEqual(3);
    for (let i = 0; i < n; i++) {
      const p = i * STRIDE, x = c.points[p]! / c.points[p + 2]!, y = c.points[p + 1]! / c.points[p + 2]!;
      expect(x).toBeGreaterThanOrEqual(-100 - 1e-6);
      expect(x).toBeLessThanOrEqual(200 + 1e-6);
      expect(y).toBeLessThanOrEqual(200 + 1e-6);
      expect(y).toBeGreaterThanOrEqual(-100 - 1e-6);
    }
  });

  it('carries colours to cut points linearly in clip space and tags the new edge along the plane', () => {
    const v = view();
    const c = new Clipper(FACE_CLIP);
    // red at W = 1, blue at W = −1; edge tags 11, 12, 13 name the edges that start at each vertex
    c.points.set([50, 50, 1, 1, 0, 0, 11, 0], 0);
    c.points.set([60, 50, 1, 1, 0, 0, 12, 0], STRIDE);
    c.points.set([50, 60, -1, 0, 0, 1, 13, 0], 2 * STRIDE);
    const n = c.clip(3, OUT_NEAR, v);
    expect(n).toBe(4);
    const w = column(c, n, 2), red = column(c, n, 3), blue = column(c, n, 5), tags = column(c, n, 6);
    for (let i = 0; i < n; i++) {
      // linear in W along the cut edges: at W = near, t = (1 − near) / 2 of the way to blue
      if (w[i] === 1) { expect(red[i]).toBe(1); continue; }
      expect(blue[i]).toBeCloseTo((1 - v.near) / 2, 12);
      expect(red[i]! + blue[i]!).toBeCloseTo(1, 12);
    }
    // kept vertices keep their tags; the cut leaving the picture runs along the plane, the one entering continues edge 13
    expect(tags.filter((t) => t === 11 || t === 12)).toHaveLength(2);
    expect(tags).toContain(EDGE_CUT);
    expect(tags).toContain(13);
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
