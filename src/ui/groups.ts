/**
 * Object groups for several drawing workers: each worker draws a share of
 * the shapes, and the page merges their frames back to front by centre
 * depth (parallel/protocol.ts). Shapes whose bounding spheres overlap —
 * which any intersecting shapes do — go to one group, so each group's
 * visibility is whole; the groups are filled greedily, largest first, by
 * polygons.
 */

import type { ShapeInstance } from '../scene/state.js';

/**
 * Per shape, its group 0 … count − 1. `weight(id)`: the polygons shape id
 * is drawn with. Overlapping shapes are joined by a union-find over a
 * sweep along x.
 */
export function objectGroups(shapes: readonly ShapeInstance[], weight: (id: number) => number, count: number): Int32Array {
  const n = shapes.length;
  const parent = Int32Array.from({ length: n }, (_, i) => i);
  const find = (i: number): number => { while (parent[i] !== i) i = parent[i] = parent[parent[i]!]!; return i; };
  const byX = shapes.map((s) => s.id).sort((a, b) => (shapes[a]!.bounds[0]! - shapes[a]!.bounds[3]!) - (shapes[b]!.bounds[0]! - shapes[b]!.bounds[3]!));
  for (let u = 0; u < n; u++) {
    const a = shapes[byX[u]!]!.bounds;
    for (let w = u + 1; w < n; w++) {
      const b = shapes[byX[w]!]!.bounds;
      if (b[0]! - b[3]! > a[0]! + a[3]!) break;
      if (Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!) <= a[3]! + b[3]!) parent[find(byX[u]!)] = find(byX[w]!);
    }
  }
  const weights = new Map<number, number>();
  for (const s of shapes) weights.set(find(s.id), (weights.get(find(s.id)) ?? 0) + weight(s.id));
  const load = new Float64Array(count), groupOfRoot = new Map<number, number>();
  for (const [root] of [...weights].sort((x, y) => y[1] - x[1] || x[0] - y[0])) {
    let g = 0;
    for (let k = 1; k < count; k++) if (load[k]! < load[g]!) g = k;
    groupOfRoot.set(root, g);
    load[g] = load[g]! + weights.get(root)!;
  }
  return Int32Array.from(shapes, (s) => groupOfRoot.get(find(s.id))!);
}
