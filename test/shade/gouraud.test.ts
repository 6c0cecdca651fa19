// Gouraud shading by linear gradients: the construction checked by hand,
// and the rasterized result (resvg) against the colour field it stands for.
import { describe, expect, it } from 'vitest';
import { Frame } from '../../src/pipeline/frame.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { FIELD, GRADIENT, fieldAt, fitField, gradientOf, packRgb } from '../../src/shade/gouraud.js';
import { frameToSvg } from '../../src/svg/string.js';
import { parseXml, x3d } from '../helpers/parse.js';
import { rasterize } from '../reference/compare.mjs';

const field = (xy: number[], rgb: number[]): { f: Float64Array; miss: number } => {
  const f = new Float64Array(FIELD);
  const miss = fitField(f, Float64Array.from(xy), Float64Array.from(rgb), xy.length / 2);
  return { f, miss };
};

describe('the colour field and its gradient', () => {
  it('runs the gradient through the least value and the greatest, at the middle of the triangle across it', () => {
    // black at (0, 0) and (0, 10), mid grey at (10, 0): the colour changes along x only
    const { f, miss } = field([0, 0, 10, 0, 0, 10], [0, 0, 0, 0.5, 0.5, 0.5, 0, 0, 0]);
    expect(miss).toBe(0);
    // ∂c/∂x = 0.05 per pixel in every channel, nothing along y
    for (let ch = 0; ch < 3; ch++) {
      expect(f[5 + ch]).toBeCloseTo(0.05, 12);
      expect(f[8 + ch]).toBeCloseTo(0, 12);
    }
    const g = new Float64Array(GRADIENT), across = new Float64Array(3);
    const error = gradientOf(f, Float64Array.from([0, 0, 10, 0, 0, 10]), 3, 2, g, across);
    // from x = 0 to x = 10, at y = 5 (half way across the triangle's extent in y)
    expect([...g.subarray(0, 4)].map((v) => Math.round(v * 1e9) / 1e9 + 0)).toEqual([0, 5, 10, 5]);
    expect(packRgb(g, 4)).toBe(0x000000);
    expect(packRgb(g, 7)).toBe(0x808080); // 0.5 · 255 = 127.5 → 128
    expect(error).toBeCloseTo(0, 12); // one colour direction: exact
  });

  it('fits a quad in least squares and says how far it misses a vertex', () => {
    // a field that is affine on the quad: no miss; one corner raised by 0.1: a miss of 0.025 at every corner
    expect(field([0, 0, 4, 0, 4, 4, 0, 4], [0, 0, 0, 0.4, 0.4, 0.4, 0.8, 0.8, 0.8, 0.4, 0.4, 0.4]).miss).toBeCloseTo(0, 12);
    expect(field([0, 0, 4, 0, 4, 4, 0, 4], [0, 0, 0, 0.4, 0.4, 0.4, 0.9, 0.9, 0.9, 0.4, 0.4, 0.4]).miss).toBeCloseTo(0.025, 12);
  });

  it('bounds what one gradient leaves out of a two-direction field, and the bound halves with the extent across', () => {
    // red grows along x, blue (half as fast) along y: no single gradient is exact
    const xy = [0, 0, 20, 0, 0, 20];
    const { f } = field(xy, [0, 0, 0, 1, 0, 0, 0, 0, 0.5]);
    const g = new Float64Array(GRADIENT), across = new Float64Array(3);
    const whole = gradientOf(f, Float64Array.from(xy), 3, 2, g, across);
    // the gradient follows red along x; blue, 1/40 per pixel across it, is off by at most half the 20-pixel extent in y
    expect(g[1]).toBeCloseTo(g[3]!, 9);
    expect(whole).toBeCloseTo((1 / 40) * 20 / 2, 9);
    const half = gradientOf(f, Float64Array.from([0, 0, 10, 0, 0, 10]), 3, 2, g, across);
    expect(half).toBeCloseTo(whole / 2, 9);
  });

  it('matches the affine field within 1/255 inside, rasterized', () => {
    // a warm field along one colour direction (one light colour: exact)
    const xy = [20, 30, 230, 60, 90, 220];
    const base = [0.1, 0.05, 0.02], dir = [0.8, 0.5, 0.3];
    const rgb = [0, 0.4, 1].flatMap((t) => base.map((b, ch) => b + t * dir[ch]!));
    const { f } = field(xy, rgb);
    const frame = new Frame();
    frame.begin(256, 256);
    frame.reserve(3);
    for (let k = 0; k < 3; k++) frame.vertex(xy[k * 2]!, xy[k * 2 + 1]!);
    const g = new Float64Array(GRADIENT), across = new Float64Array(3);
    gradientOf(f, Float64Array.from(xy), 3, 2, g, across);
    frame.polygon(packRgb(g, 4), 1, 1, 0, 0);
    frame.shadeLast(g[0]!, g[1]!, g[2]!, g[3]!, packRgb(g, 4), packRgb(g, 7));
    frame.order[0] = 0;
    // six decimals: the gradient vector as exact as the rasterizer takes it
    const image = rasterize(frameToSvg(frame, { precision: 6, background: null, title: '' }));
    const at = new Float64Array(3);
    let checked = 0, worst = 0;
    for (let y = 0; y < 256; y++) {
      for (let x = 0; x < 256; x++) {
        if (!deepInside(xy, x + 0.5, y + 0.5, 2)) continue;
        fieldAt(f, x + 0.5, y + 0.5, at, 0);
        const i = (y * 256 + x) * 4;
        for (let ch = 0; ch < 3; ch++) worst = Math.max(worst, Math.abs(image.pixels[i + ch]! - at[ch]! * 255));
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(10000);
    // rounding of the stop colours (½) and of the rasterizer's 8 bits (½)
    expect(worst).toBeLessThanOrEqual(1);
  });
});

describe('Gouraud shading in the pipeline', () => {
  it('draws a triangle of three colours close to its screen-space interpolation, cut into strips', () => {
    // unlit geometry shows its Color values as they are: red, green and blue corners
    const scene = x3d(`<Shape><IndexedFaceSet coordIndex="0 1 2" solid="false">
      <Coordinate point="-3 -2.5 0, 3 -2 0, -0.5 3 0"/><Color color="1 0 0, 0 1 0, 0 0 1"/></IndexedFaceSet></Shape>`);
    const state = new SceneState(parseXml(scene));
    const flat = new Renderer(state, { shading: 'flat', seamOverlap: 0 });
    flat.render(cameraFor(state), 256, 256);
    const corners = [...flat.frame.xy.subarray(0, 6)];
    const r = new Renderer(state);
    r.render(cameraFor(state), 256, 256);
    expect(r.frame.stats.shadingPieces).toBeGreaterThan(8); // one gradient cannot do it
    const image = rasterize(frameToSvg(r.frame, { precision: 2, background: null, title: '' }));
    let worst = 0, sum = 0, checked = 0;
    for (let y = 0; y < 256; y++) {
      for (let x = 0; x < 256; x++) {
        if (!deepInside(corners, x + 0.5, y + 0.5, 2)) continue;
        const w = barycentric(corners, x + 0.5, y + 0.5);
        const i = (y * 256 + x) * 4;
        for (let ch = 0; ch < 3; ch++) {
          const e = Math.abs(image.pixels[i + ch]! - w[ch]! * 255);
          worst = Math.max(worst, e);
          sum += e;
        }
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(5000);
    // Worst: the strips' bound (1.5 steps, shadingTolerance), the rounding of
    // stops and pixels (1), and where a strip reaches half a pixel under the
    // next one, the change across it that its gradient leaves out (< 1).
    expect(worst).toBeLessThanOrEqual(3.5);
    expect(sum / (checked * 3)).toBeLessThanOrEqual(1);
  });

  it('fills a polygon flat where its colour does not change visibly, and refuses bad shading options', () => {
    // a Box under a directional light: each face one colour, no gradient at all
    const state = new SceneState(parseXml(x3d('<Shape><Appearance><Material/></Appearance><Box/></Shape>')));
    const r = new Renderer(state);
    r.render(cameraFor(state), 200, 200);
    expect(r.frame.stats.gradients).toBe(0);
    expect(r.frame.paint[0]).toBe(0);
    // a triangle whose corners differ by a step: flat in its middle colour (within the tolerance), unless asked for less
    const step = (options: { shadingTolerance?: number }): Renderer => {
      const t = new SceneState(parseXml(x3d(`<Shape><IndexedFaceSet coordIndex="0 1 2" solid="false"><Coordinate point="-3 -2 0, 3 -2 0, 0 3 0"/>
        <Color color="${[128, 129, 128].map((c) => `${c / 255} ${c / 255} ${c / 255}`).join(', ')}"/></IndexedFaceSet></Shape>`)));
      const rr = new Renderer(t, options);
      rr.render(cameraFor(t), 200, 200);
      return rr;
    };
    const one = step({});
    expect(one.frame.paint[0]).toBe(0);
    expect(Math.abs((one.frame.color[0]! & 255) - 128.5)).toBeLessThanOrEqual(1);
    expect(step({ shadingTolerance: 0.5 }).frame.paint[0]).toBe(1);
    expect(() => new Renderer(state, { shading: 'phong' as 'flat' })).toThrow(/shading must be 'gouraud' or 'flat' \(got "phong"\)/);
    expect(() => new Renderer(state, { seamOverlap: -1 })).toThrow(/seamOverlap/);
    expect(() => new Renderer(state, { normals: 'mean' as 'max' })).toThrow(/normals must be one of 'uniform', 'area', 'angle', 'max'/);
  });
});

/** Barycentric weights of (x, y) in the screen triangle (x y × 3). */
function barycentric(t: number[], x: number, y: number): number[] {
  const [x0, y0, x1, y1, x2, y2] = t as [number, number, number, number, number, number];
  const d = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
  const b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / d;
  const b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / d;
  return [1 - b1 - b2, b1, b2];
}

/** (x, y) lies inside the triangle, at least `margin` pixels from each edge. */
function deepInside(t: number[], x: number, y: number, margin: number): boolean {
  const area = (t[2]! - t[0]!) * (t[5]! - t[1]!) - (t[4]! - t[0]!) * (t[3]! - t[1]!);
  for (let k = 0; k < 3; k++) {
    const ax = t[k * 2]!, ay = t[k * 2 + 1]!, bx = t[((k + 1) % 3) * 2]!, by = t[((k + 1) % 3) * 2 + 1]!;
    const side = ((bx - ax) * (y - ay) - (by - ay) * (x - ax)) * Math.sign(area) / Math.hypot(bx - ax, by - ay);
    if (side < margin) return false;
  }
  return true;
}

describe('faces no one field fits, cut or clipped', () => {
  it('draws a clipped quad like its two triangles (regression: it got one least-squares field)', () => {
    // colours 1 0 1 0 around a quad far larger than the picture: its least-squares field is flat grey
    const quad = (index: string): string => `<Shape><IndexedFaceSet coordIndex="${index}" solid="false">
      <Coordinate point="-60 -60 0, 60 -60 0, 60 60 0, -60 60 0"/><Color color="1 1 1, 0 0 0, 1 1 1, 0 0 0"/></IndexedFaceSet></Shape>`;
    const pictures = ['0 1 2 3', '0 1 2 -1 0 2 3'].map((index) => {
      const state = new SceneState(parseXml(x3d(quad(index))));
      const r = new Renderer(state);
      r.render(cameraFor(state), 128, 128);
      expect(r.frame.stats.clipped).toBeGreaterThan(0);
      return rasterize(frameToSvg(r.frame, { precision: 2, background: '#000000', title: '' })).pixels;
    });
    let worst = 0, spread = 0;
    for (let i = 0; i < 128 * 128 * 4; i += 4) {
      // away from the diagonal, where the two are drawn with different edges
      const x = (i / 4) % 128, y = Math.floor(i / 512);
      if (Math.abs(x + y - 127) < 2) continue;
      worst = Math.max(worst, Math.abs(pictures[0]![i]! - pictures[1]![i]!));
      spread = Math.max(spread, pictures[1]![i]!);
    }
    expect(spread).toBeGreaterThan(140); // the triangles' picture is not flat grey
    expect(worst).toBeLessThanOrEqual(3);
  });
});

describe('fragments of faces that reach behind the eye', () => {
  it('are shaded smoothly too (regression: they were filled flat)', () => {
    // a shiny floor that a ball sinks into (one cluster); the camera stands on it, the floor runs on behind
    const scene = x3d('<Viewpoint position="0 0.6 0"/><DirectionalLight direction="0.2 -1 -0.4"/>'
      + '<Shape><Appearance><Material diffuseColor="0.3 0.5 0.3" specularColor="0.8 0.8 0.8" shininess="0.05"/></Appearance><Box size="40 0.2 40"/></Shape>'
      + '<Transform translation="0 0 -4"><Shape><Appearance><Material/></Appearance><Sphere/></Shape></Transform>');
    const state = new SceneState(parseXml(scene));
    const r = new Renderer(state, { tessellation: { segments: 16 } });
    const camera = cameraFor(state);
    r.render(camera, 200, 200);
    expect(r.frame.stats.clusters).toBe(1);
    const f = r.frame;
    let floor = 0, smooth = 0;
    for (let i = 0; i < f.count; i++) {
      if (f.shape[i] !== 0) continue;
      floor++;
      if (f.paint[i] === 1) smooth++;
    }
    expect(floor).toBeGreaterThan(0);
    expect(smooth).toBeGreaterThan(0);
  });
});
