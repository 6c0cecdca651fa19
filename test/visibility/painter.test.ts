import { describe, expect, it } from 'vitest';
import { Frame } from '../../src/pipeline/frame.js';
import { paintersOrder } from '../../src/visibility/painter.js';

function frameWith(depths: number[]): Frame {
  const f = new Frame();
  f.begin(10, 10);
  depths.forEach((d, i) => {
    f.reserve(1);
    f.vertex(i, 0);
    f.polygon(i, 1, d, 0, i);
  });
  return f;
}

describe("painter's order", () => {
  it('sorts back to front, and keeps emission order for equal depths (deterministic)', () => {
    const f = frameWith([2, 5, 2, 9, 0.5, 5]);
    paintersOrder(f);
    expect([...f.order.subarray(0, f.count)]).toEqual([3, 1, 5, 0, 2, 4]);
  });

  it('matches a comparison sort on many random depths spanning orders of magnitude', () => {
    let seed = 12345;
    const next = (): number => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32);
    const depths = Array.from({ length: 3000 }, () => 10 ** (next() * 12 - 3));
    const f = frameWith(depths);
    paintersOrder(f);
    const f32 = (x: number): number => Math.fround(x);
    const expected = depths.map((d, i) => [f32(d), i] as const).sort((a, b) => b[0] - a[0] || a[1] - b[1]).map((x) => x[1]);
    expect([...f.order.subarray(0, f.count)]).toEqual(expected);
  });

  it('keeps every polygon when the frame grows past its first sizes (regression: the 513th polygon was lost)', () => {
    const f = frameWith(Array.from({ length: 5000 }, (_, i) => 1 + ((i * 7919) % 1000) / 1000));
    paintersOrder(f);
    const order = [...f.order.subarray(0, f.count)];
    expect(new Set(order).size).toBe(5000);
    for (let i = 0; i < 5000; i++) expect(f.color[i]).toBe(i);
    for (let i = 1; i < order.length; i++) expect(f.depth[order[i - 1]!]).toBeGreaterThanOrEqual(f.depth[order[i]!]!);
  });

  it('handles an empty frame', () => {
    const f = frameWith([]);
    paintersOrder(f);
    expect(f.count).toBe(0);
  });
});
