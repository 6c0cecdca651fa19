// Property-based tests (fast-check): random scene graphs and cameras, each
// invariant a property of its own. Seeded, so every run checks the same
// cases; a failure prints its seed and the shrunk case, which then goes into
// regressions.ts. The default run checks 610 cases; the full run
// (`npm run test:properties`) 10,500.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { View } from '../../src/pipeline/view.js';
import type { RenderOptions, Shading, Visibility } from '../../src/options.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { frameIds, idDifference, zbufferTies } from '../reference/zbuffer.mjs';
import { sceneText, tameScene, wildScene, type SceneCase } from './arbitraries.js';
import { REGRESSIONS } from './regressions.js';

const FULL = process.env['X3DSVG_PROPERTY_RUNS'] === 'full';
const SEED = Number(process.env['X3DSVG_PROPERTY_SEED'] ?? 20261214);
/** The full run takes minutes per property. */
const TIMEOUT = FULL ? 3_600_000 : 120_000;
/**
 * Pixels past the guard band the seam overlap may reach: a wedge point goes
 * at most 32 overlaps (16 px) from its corner, a moved corner 2 overlaps.
 */
const SEAM_SLACK = 17;
const runs = (quick: number, full: number): fc.Parameters<unknown> => ({ numRuns: FULL ? full : quick, seed: SEED });

/** The SVG's coordinates, by axis: polygon points and gradient ends. */
function svgCoordinates(svg: string): { x: number[]; y: number[] } {
  const x: number[] = [], y: number[] = [];
  for (const m of svg.matchAll(/\s(points|x1|y1|x2|y2)="([^"]*)"/g)) {
    const nums = m[2]!.split(/[\s,]+/).filter((t) => t !== '').map(Number);
    if (m[1] === 'points') nums.forEach((v, i) => (i % 2 ? y : x).push(v));
    else (m[1]!.startsWith('x') ? x : y).push(...nums);
  }
  return { x, y };
}

/** The frame a case gives, and the renderer that drew it. */
function frameOf(text: string, width: number, height: number, options: RenderOptions = {}) {
  const state = new SceneState(parseX3D(text));
  const renderer = new Renderer(state, options);
  const camera = cameraFor(state);
  renderer.render(camera, width, height);
  return { state, renderer, camera, frame: renderer.frame };
}

const W = 64, H = 48;
/**
 * The invariance properties compare the arithmetic, not the choice of
 * detail, so they fix the tessellation (auto tessellation is chosen from
 * distances, which rotating and scaling keep; determinism covers it).
 */
const FIXED: RenderOptions = { tessellation: { segments: 12 } };

/** Two renderings of one picture agree: no wrong pixel away from an edge, and few at edges. */
function samePicture(a: ReturnType<typeof frameOf>, b: ReturnType<typeof frameOf>): { ok: boolean; detail: string } {
  const d = idDifference(frameIds(a.frame), frameIds(b.frame), W, H);
  return { ok: d.interior === 0 && d.wrong <= Math.max(4, d.covered * 0.02), detail: JSON.stringify(d) };
}

/** Invariant: the SVG renders, and every number in it is finite and within the guard band (and SEAM_SLACK). */
function checkBounds(s: SceneCase, visibility: Visibility, shading: Shading, width: number, height: number): void {
  const { svg } = renderSvg(sceneText(s), { width, height, visibility, shading });
  expect(svg).not.toMatch(/NaN|Infinity/);
  // the clipper's guard band reaches max(width, height) past each edge; the seam overlap a few pixels more
  const margin = Math.max(width, height) + SEAM_SLACK;
  const { x, y } = svgCoordinates(svg);
  for (const [values, side] of [[x, width], [y, height]] as const) {
    for (const v of values) {
      expect(Number.isFinite(v)).toBe(true);
      expect(v).toBeGreaterThanOrEqual(-margin - 1e-9);
      expect(v).toBeLessThanOrEqual(side + margin + 1e-9);
    }
  }
}

/** Invariant: exact visibility shows what the z-buffer shows, away from edges (either of two coinciding surfaces). */
function checkZBuffer(s: SceneCase, inProperty = true): void {
  const c = frameOf(sceneText(s), W, H, { seamOverlap: 0, tessellation: { segments: 12 } });
  // a pile of intersecting shapes too costly to split is sorted by distance instead, by design
  // (README, "Exact visibility"): such cases are not counted, and fast-check fails if they are many
  if (inProperty) fc.pre(c.frame.stats.clustersSorted === 0);
  else expect(c.frame.stats.clustersSorted).toBe(0);
  const view = new View();
  view.setup(c.camera, W, H);
  const z = zbufferTies(c.state, c.renderer, view);
  const d = idDifference(z.ids, frameIds(c.frame), W, H, z.alt);
  expect(d.interior, JSON.stringify(d)).toBe(0);
}

describe('numerical stability (fast-check)', () => {
  it('no exception, and every number in the SVG finite and within a viewport of the picture', { timeout: TIMEOUT }, () => {
    fc.assert(fc.property(wildScene, fc.constantFrom<Visibility>('exact', 'painter'), fc.constantFrom<Shading>('gouraud', 'flat'),
      fc.integer({ min: 1, max: 240 }), fc.integer({ min: 1, max: 240 }), checkBounds), runs(100, 1500));
  });

  it('the same input gives the identical SVG string', { timeout: TIMEOUT }, () => {
    fc.assert(fc.property(wildScene, (s) => {
      const text = sceneText(s);
      expect(renderSvg(text, { width: 48, height: 36 }).svg).toBe(renderSvg(text, { width: 48, height: 36 }).svg);
    }), runs(60, 1000));
  });

  it('rotating scene and camera together gives the same picture', { timeout: TIMEOUT }, () => {
    const axis = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: 0.1, max: 1, noNaN: true }));
    fc.assert(fc.property(tameScene, axis, fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), (s, a, angle) => {
      const plain = frameOf(sceneText(s), W, H, FIXED);
      const turned = frameOf(sceneText(s, { wrap: `rotation="${a.join(' ')} ${angle}"` }), W, H, FIXED);
      const r = samePicture(plain, turned);
      expect(r.ok, r.detail).toBe(true);
    }), runs(150, 3000));
  });

  it('scaling scene and camera distance together gives the same picture', { timeout: TIMEOUT }, () => {
    fc.assert(fc.property(tameScene, fc.double({ min: -6, max: 6, noNaN: true }), (s, e) => {
      const k = 10 ** e;
      const plain = frameOf(sceneText(s), W, H, FIXED);
      const scaled = frameOf(sceneText(s, { wrap: `scale="${k} ${k} ${k}"`, avatar: 0.25 * k }), W, H, FIXED);
      const r = samePicture(plain, scaled);
      expect(r.ok, r.detail).toBe(true);
    }), runs(150, 3000));
  });

  it('exact visibility agrees with the z-buffer reference away from edges', { timeout: TIMEOUT }, () => {
    fc.assert(fc.property(tameScene, (s) => checkZBuffer(s)), runs(150, 2000));
  });
});

describe('regressions found by the properties', () => {
  for (const r of REGRESSIONS) {
    it(`${r.name} (found by the ${r.property} property)`, () => {
      if (r.property === 'bounds') checkBounds(r.scene, r.visibility ?? 'exact', r.shading ?? 'gouraud', r.width ?? 64, r.height ?? 48);
      else checkZBuffer(r.scene, false);
    });
  }
});
