// Gradient patches (src/shade/patches.ts): faces of a smooth surface that
// share one gradient, against Gouraud shading of the same vertex colours.
import { describe, expect, it } from 'vitest';
import { Batches } from '../../src/pipeline/batch.js';
import { View } from '../../src/pipeline/view.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { frameToSvg } from '../../src/svg/string.js';
import { rasterize } from '../reference/compare.mjs';
import { zbufferGouraud } from '../reference/zbuffer.mjs';
import { parseXml, x3d } from '../helpers/parse.js';

/** An unlit, gently curved grid of n × n quads whose Color values follow `color` of the grid position (0–1 each way). */
function grid(n: number, color: (u: number, v: number) => number[], bump = 0.4): string {
  const points: string[] = [], colors: string[] = [], index: string[] = [];
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) {
      const u = i / n, v = j / n;
      points.push(`${(u * 6 - 3).toFixed(4)} ${(v * 6 - 3).toFixed(4)} ${(bump * Math.sin(u * 3) * Math.cos(v * 2)).toFixed(4)}`);
      colors.push(color(u, v).map((c) => c.toFixed(4)).join(' '));
    }
  }
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) index.push(`${j * (n + 1) + i} ${j * (n + 1) + i + 1} ${(j + 1) * (n + 1) + i + 1} ${(j + 1) * (n + 1) + i} -1`);
  return x3d(`<Viewpoint position="0 0 9"/><Shape><IndexedFaceSet solid="false" creaseAngle="3.14" colorPerVertex="true" coordIndex="${index.join(' ')}">`
    + `<Coordinate point="${points.join(', ')}"/><Color color="${colors.join(', ')}"/></IndexedFaceSet></Shape>`);
}

/** The picture against the z-buffer's Gouraud shading of the same vertex colours, over pixels well inside a face. */
function errors(state: SceneState, r: Renderer, w: number, h: number): { mean: number; max: number; pixels: number } {
  const camera = cameraFor(state);
  r.render(camera, w, h);
  const view = new View();
  view.setup(camera, w, h);
  const ref = zbufferGouraud(state, r, view, (_s: unknown, mesh: { indices: Uint32Array; faceStart: Uint32Array; colors: Float64Array }, f: number, k: number) => {
    const v = mesh.indices[mesh.faceStart[f]! + k]!;
    return [mesh.colors[v * 3]!, mesh.colors[v * 3 + 1]!, mesh.colors[v * 3 + 2]!];
  });
  const out = rasterize(frameToSvg(r.frame, { precision: 2, background: null, title: '' })).pixels;
  let sum = 0, max = 0, pixels = 0;
  for (let y = 1; y < h - 1; y++) {
    for (let x = 1; x < w - 1; x++) {
      const i = y * w + x, id = ref.ids[i]!;
      if (id === 0 || out[i * 4 + 3] !== 255) continue;
      let pure = true;
      for (let dy = -1; dy <= 1 && pure; dy++) for (let dx = -1; dx <= 1; dx++) if (ref.ids[i + dy * w + dx] !== id) { pure = false; break; }
      if (!pure) continue;
      for (let ch = 0; ch < 3; ch++) {
        const e = Math.abs(out[i * 4 + ch]! - ref.rgb![i * 3 + ch]! * 255);
        sum += e;
        if (e > max) max = e;
      }
      pixels++;
    }
  }
  return { mean: sum / (3 * pixels), max, pixels };
}

describe('gradient patches', () => {
  it('draws a surface whose colours are affine on screen in one gradient, in one element', () => {
    // flat-on, the colours linear in x and y along one colour direction: one two-stop gradient fits every face
    const state = new SceneState(parseXml(grid(12, (u, v) => { const t = 0.6 * u + 0.3 * v; return [0.2 + 0.6 * t, 0.3 + 0.4 * t, 0.5 + 0.2 * t]; }, 0)));
    const r = new Renderer(state, { seamOverlap: 0 });
    r.render(cameraFor(state), 240, 240);
    const f = r.frame, keys = new Set<number>();
    for (let i = 0; i < f.count; i++) { expect(f.paint[i]).toBe(1); keys.add(f.gradientKey[i]!); }
    expect([...keys]).toEqual([0]);
    const svg = frameToSvg(f, { precision: 2, background: null, title: '' });
    expect(svg.match(/<linearGradient /g)).toHaveLength(1);
    const batches = new Batches();
    batches.build(f);
    expect(batches.count).toBe(1);
  });

  it('keeps every pixel of a curved surface within the tolerance of its Gouraud colours, with fewer gradients than faces', () => {
    // one colour direction, as under one white light: the brightness a smooth function of the position
    const bright = (u: number, v: number): number => 0.5 + 0.35 * Math.sin(u * 2.5) * Math.cos(v * 1.5);
    const state = new SceneState(parseXml(grid(40, (u, v) => [0.9, 0.7, 0.4].map((c) => c * bright(u, v)))));
    const r = new Renderer(state);
    const e = errors(state, r, 300, 300);
    expect(e.pixels).toBeGreaterThan(8000);
    const f = r.frame, keys = new Set<number>();
    let keyed = 0;
    for (let i = 0; i < f.count; i++) if (f.paint[i] === 1 && f.gradientKey[i]! >= 0) { keyed++; keys.add(f.gradientKey[i]!); }
    expect(keyed).toBeGreaterThan(f.count / 2);
    // on a surface this curved at this tolerance a patch is a few faces
    expect(keys.size * 3).toBeLessThan(keyed);
    // the tolerance (1.5 steps), the stops' and pixels' rounding (1), and the seam overlap's reach under a neighbour (< 1)
    expect(e.max).toBeLessThanOrEqual(3.5);
    expect(e.mean).toBeLessThanOrEqual(0.8);
    // the same surface without patches (each face its own gradient) is no closer
    const alone = errors(state, new Renderer(state, { shadingTolerance: 0.25 }), 300, 300);
    expect(alone.mean).toBeLessThanOrEqual(e.mean + 0.5);
    // colours that change in two directions at once (two lights of different colours) stay as close, in smaller patches
    const two = new SceneState(parseXml(grid(40, (u, v) => [0.5 + 0.3 * Math.sin(u * 2.5), 0.4 + 0.3 * Math.cos(v * 2), 0.3 + 0.2 * u * v])));
    const e2 = errors(two, new Renderer(two), 300, 300);
    expect(e2.max).toBeLessThanOrEqual(3.5);
    expect(e2.mean).toBeLessThanOrEqual(0.8);
  });
});
