import { describe, expect, it } from 'vitest';
import type { ShapeInstance } from '../../src/scene/state.js';
import { objectGroups } from '../../src/ui/groups.js';

/** Shapes that are only an id and a bounding sphere (x y z r). */
const shapes = (balls: number[][]): ShapeInstance[] =>
  balls.map((b, id) => ({ id, bounds: Float64Array.from(b) }) as unknown as ShapeInstance);

describe('object groups', () => {
  it('keeps shapes whose bounds overlap, even through a chain, in one group', () => {
    // 0–1–2 overlap in a chain along x; 3 and 4 stand alone far off
    const s = shapes([[0, 0, 0, 1], [1.5, 0, 0, 1], [3, 0, 0, 1], [20, 0, 0, 1], [40, 5, 0, 1]]);
    const g = objectGroups(s, () => 10, 3);
    expect(g[0]).toBe(g[1]);
    expect(g[1]).toBe(g[2]);
    expect(new Set([g[0], g[3], g[4]]).size).toBe(3);
  });

  it('balances the groups by polygons, the heaviest cluster first', () => {
    const s = shapes([[0, 0, 0, 1], [10, 0, 0, 1], [20, 0, 0, 1], [30, 0, 0, 1]]);
    const polygons = [100, 60, 50, 10];
    const g = objectGroups(s, (id) => polygons[id]!, 2);
    const load = [0, 0];
    g.forEach((k, id) => { load[k] = load[k]! + polygons[id]!; });
    // greedy, heaviest first into the lighter group: 100 | 60, then 50 beside 60, then 10 beside 100
    expect(load).toEqual([110, 110]);
    expect(g[0]).not.toBe(g[1]);
    expect(g[1]).toBe(g[2]);
    expect(g[3]).toBe(g[0]);
  });

  it('does not join spheres that only overlap along x', () => {
    const s = shapes([[0, 0, 0, 1], [0.5, 10, 0, 1]]);
    const g = objectGroups(s, () => 1, 2);
    expect(g[0]).not.toBe(g[1]);
  });
});
