import { describe, expect, it } from 'vitest';
import { Frame } from '../../src/pipeline/frame.js';
import { Palette } from '../../src/pipeline/palette.js';

/** A frame of one-vertex polygons in these fills (shape 0), the order as drawn. */
function frameOf(colors: number[], paint: number[] = []): Frame {
  const f = new Frame();
  f.begin(10, 10);
  colors.forEach((c, i) => {
    f.reserve(1);
    f.vertex(i, i);
    f.polygon(c, 1, 0, 0, i);
    if (paint[i] === 1) f.shadeLast(0, 0, 1, 1, c, c);
    f.order[i] = i;
  });
  return f;
}

const rgb = (r: number, g: number, b: number): number => (r << 16) | (g << 8) | b;

describe('Palette', () => {
  it('draws a fill within one step in every channel of one met before in that one, and no other', () => {
    const f = frameOf([rgb(100, 50, 20), rgb(101, 49, 20), rgb(102, 50, 20), rgb(100, 50, 22), rgb(0, 0, 0), rgb(1, 1, 1)]);
    new Palette().apply(f);
    expect(Array.from(f.color.subarray(0, 6))).toEqual([rgb(100, 50, 20), rgb(100, 50, 20), rgb(102, 50, 20), rgb(100, 50, 22), 0, 0]);
  });

  it('joins leaders only, so no fill moves more than one step along a chain of near fills', () => {
    const chain = Array.from({ length: 20 }, (_, i) => rgb(100 + i, 100, 100));
    const f = frameOf(chain);
    new Palette().apply(f);
    for (let i = 0; i < 20; i++) expect(Math.abs((f.color[i]! >>> 16) - (100 + i))).toBeLessThanOrEqual(1);
    // 100 leads 101, 102 leads 103, …: half as many fills
    expect(new Set(f.color.subarray(0, 20)).size).toBe(10);
  });

  it('leaves gradient fills and the sky alone, and starts afresh each frame', () => {
    const f = frameOf([rgb(10, 10, 10), rgb(11, 11, 11), rgb(11, 11, 11)], [0, 1, 0]);
    f.shape[2] = -1;
    const palette = new Palette();
    palette.apply(f);
    expect(Array.from(f.color.subarray(0, 3))).toEqual([rgb(10, 10, 10), rgb(11, 11, 11), rgb(11, 11, 11)]);
    const g = frameOf([rgb(11, 11, 11), rgb(10, 10, 10)]);
    palette.apply(g);
    expect(Array.from(g.color.subarray(0, 2))).toEqual([rgb(11, 11, 11), rgb(11, 11, 11)]);
  });
});
