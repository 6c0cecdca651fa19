import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/math/mat4.js';
import { transformMatrix } from '../../src/scene/transform.js';
import { createNode } from '../../src/x3d/create.js';
import type { TransformNode } from '../../src/x3d/graph.js';

const at = (t: TransformNode, x: number, y: number, z: number): number[] => {
  const out = new Float64Array(3);
  mat4.transformPointInto(out, 0, transformMatrix(mat4.create(), t), x, y, z);
  return [...out].map((v) => Math.round(v * 1e12) / 1e12 + 0);
};

describe('Transform (10.4.4): P′ = T·C·R·SR·S·SR⁻¹·C⁻¹·P', () => {
  it('rotates about its center, then translates', () => {
    // (2,0,0) about center (1,0,0) by 90° about +Z → (1,1,0); then + (0,0,5)
    const t = createNode<TransformNode>('Transform', { center: [1, 0, 0], rotation: [0, 0, 1, Math.PI / 2], translation: [0, 0, 5] });
    expect(at(t, 2, 0, 0)).toEqual([1, 1, 5]);
  });

  it('scales about its center, before rotating', () => {
    // (2,0,0), center (1,0,0): offset (1,0,0) scaled ×3 in x → (3,0,0) offset → rotated 90° about Z → (0,3,0) → + center
    const t = createNode<TransformNode>('Transform', { center: [1, 0, 0], scale: [3, 1, 1], rotation: [0, 0, 1, Math.PI / 2] });
    expect(at(t, 2, 0, 0)).toEqual([1, 3, 0]);
  });

  it('scales along scaleOrientation axes', () => {
    // scale ×2 along an x axis turned 90° about Z (i.e. along world y), so (0,1,0) → (0,2,0), (1,0,0) unchanged
    const t = createNode<TransformNode>('Transform', { scale: [2, 1, 1], scaleOrientation: [0, 0, 1, Math.PI / 2] });
    expect(at(t, 0, 1, 0)).toEqual([0, 2, 0]);
    expect(at(t, 1, 0, 0)).toEqual([1, 0, 0]);
  });

  it('combines all five fields in the spec order', () => {
    // hand-computed: P=(1,1,0), C=(0,1,0): P−C = (1,0,0);
    // SR⁻¹ (−45° about Z): (√½, −√½, 0); S (2,1,1): (√2, −√½, 0); SR (+45°): (0.5+0.5, 1−0.5, 0)·… = (1.5, 0.5, 0);
    // R (90° about Z): (−0.5, 1.5, 0); + C: (−0.5, 2.5, 0); + T (10,0,0): (9.5, 2.5, 0)
    const t = createNode<TransformNode>('Transform', {
      translation: [10, 0, 0], center: [0, 1, 0], rotation: [0, 0, 1, Math.PI / 2],
      scale: [2, 1, 1], scaleOrientation: [0, 0, 1, Math.PI / 4],
    });
    expect(at(t, 1, 1, 0)).toEqual([9.5, 2.5, 0]);
  });
});
