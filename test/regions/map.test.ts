// The planar map of visible regions: it covers what the frame covers,
// exactly once, and each region is the part of its face nothing nearer hides.
import { Clipper, FillRule, type Paths64 } from 'clipper2-ts';
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { convexAndSolid } from '../../src/style/styles.js';
import { RegionMap, SCALE, toneOf } from '../../src/regions/map.js';
import type { RenderOptions } from '../../src/options.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { frameIds } from '../reference/zbuffer.mjs';
import { sceneText, tameScene } from '../robustness/arbitraries.js';

const FULL = process.env['X3DSVG_PROPERTY_RUNS'] === 'full';
const SEED = Number(process.env['X3DSVG_PROPERTY_SEED'] ?? 20261214);

function mapOf(text: string, width: number, height: number, options: RenderOptions = {}) {
  const state = new SceneState(parseX3D(text));
  const renderer = new Renderer(state, { ...options, shading: 'flat', seamOverlap: 0 });
  renderer.render(cameraFor(state), width, height);
  const map = RegionMap.build(renderer.frame, { convex: (id) => convexAndSolid(renderer, id) });
  return { state, renderer, frame: renderer.frame, map };
}

/** The union of the frame's polygons inside the picture, px² — computed without the map. */
function frameUnionArea(frame: ReturnType<typeof mapOf>['frame']): number {
  const paths: Paths64 = [];
  for (let p = 0; p < frame.count; p++) {
    const ring = [];
    for (let v = frame.start[p]!; v < frame.start[p + 1]!; v++) {
      ring.push({ x: Math.round(frame.xy[v * 2]! * SCALE), y: Math.round(frame.xy[v * 2 + 1]! * SCALE) });
    }
    // one orientation for all, so the nonzero rule unions them (a face seen from behind comes reversed)
    paths.push(Clipper.area(ring) < 0 ? ring.reverse() : ring);
  }
  const W = frame.width * SCALE, H = frame.height * SCALE;
  const picture = [{ x: 0, y: 0 }, { x: W, y: 0 }, { x: W, y: H }, { x: 0, y: H }];
  return Clipper.areaPaths(Clipper.intersect(paths, [picture], FillRule.NonZero)) / SCALE / SCALE;
}

/** Sum over pairs of the area two regions share, px². */
function overlapArea(map: RegionMap): number {
  let total = 0;
  const rs = map.regions;
  for (let i = 0; i < rs.length; i++) {
    for (let j = i + 1; j < rs.length; j++) {
      const a = rs[i]!.box, b = rs[j]!.box;
      if (a[0]! >= b[2]! || b[0]! >= a[2]! || a[1]! >= b[3]! || b[1]! >= a[3]!) continue;
      total += Clipper.areaPaths(Clipper.intersect(rs[i]!.rings, rs[j]!.rings, FillRule.NonZero)) / SCALE / SCALE;
    }
  }
  return total;
}

const seed = readFileSync(new URL('../../scenes/seed.x3d', import.meta.url), 'utf8');
const golf = readFileSync(new URL('../../scenes/golf.x3d', import.meta.url), 'utf8');

describe('region map', () => {
  it('covers the frame exactly once on the seed and golf scenes', () => {
    for (const text of [seed, golf]) {
      const { frame, map } = mapOf(text, 320, 240);
      const union = frameUnionArea(frame);
      expect(union).toBeGreaterThan(1000);
      expect(Math.abs(map.coveredArea - union)).toBeLessThan(union * 1e-4 + 1);
      expect(overlapArea(map)).toBeLessThan(1);
    }
  });

  it('gives each pixel centre the region of the surface a z-buffer sees there', () => {
    const { frame, map } = mapOf(golf, 160, 120);
    const ids = frameIds(frame) as Int32Array;
    let agree = 0, covered = 0;
    for (let y = 0; y < 120; y++) {
      for (let x = 0; x < 160; x++) {
        const id = ids[y * 160 + x]! - 1; // 0 is the background
        const r = map.locate(x + 0.5, y + 0.5);
        if (id < 0 && r < 0) continue;
        covered++;
        if (r >= 0 && map.regions[r]!.shape === id) agree++;
      }
    }
    // only pixels on a boundary may differ
    expect(agree / covered).toBeGreaterThan(0.99);
  });

  it('skips the clipping of a convex shape by itself', () => {
    const one = '<X3D><Scene><Viewpoint position="0 0 6"/><Shape><Appearance><Material/></Appearance><Sphere/></Shape></Scene></X3D>';
    const { map, frame } = mapOf(one, 200, 200);
    expect(map.clipped).toBe(0);
    expect(map.regions.length).toBe(frame.count);
    expect(map.regions.every((r) => r.whole)).toBe(true);
  });

  it('marks regions hidden in part or cut by the picture edge as not whole', () => {
    const { map } = mapOf(golf, 320, 240);
    expect(map.regions.some((r) => !r.whole)).toBe(true);
    expect(map.clipped).toBeGreaterThan(0);
  });

  it('finds the region across every boundary piece', () => {
    const { map } = mapOf(seed, 320, 240);
    const b = map.boundary();
    expect(b.count).toBeGreaterThan(map.regions.length);
    // the seed's four objects stand apart: each has background around it, and faces of its own inside
    let background = 0, inner = 0;
    for (let i = 0; i < b.count; i++) {
      if (b.other[i] === -1) background++;
      else {
        inner++;
        expect(b.other[i]).not.toBe(b.region[i]);
      }
      expect(Math.hypot(b.outward[i * 2]!, b.outward[i * 2 + 1]!)).toBeCloseTo(1, 9);
    }
    expect(background).toBeGreaterThan(20);
    expect(inner).toBeGreaterThan(background);
  });

  it('computes tone from luma', () => {
    expect(toneOf(0xffffff)).toBeCloseTo(0, 12);
    expect(toneOf(0x000000)).toBe(1);
    expect(toneOf(0x00ff00)).toBeCloseTo(1 - 0.7152, 6);
  });

  it('covers the picture once over random scenes and cameras (property)', () => {
    fc.assert(fc.property(tameScene, (s) => {
      const { frame, map } = mapOf(sceneText(s), 48, 36, { tessellation: { segments: 10 } });
      const union = frameUnionArea(frame);
      expect(Math.abs(map.coveredArea - union)).toBeLessThanOrEqual(union * 1e-3 + 0.5);
      expect(overlapArea(map)).toBeLessThanOrEqual(0.5);
      for (const r of map.regions) expect(r.area).toBeGreaterThan(0);
    }), { numRuns: FULL ? 2000 : 120, seed: SEED });
  }, FULL ? 3_600_000 : 120_000);
});

describe('region map boundary at the picture edge', () => {
  it('marks the pieces that lie on the picture edge as such, not as background', async () => {
    const { PICTURE_EDGE } = await import('../../src/regions/map.js');
    const wall = '<X3D><Scene><Viewpoint position="0 0 1.5"/><Shape><Appearance><Material/></Appearance><Box size="4 4 1"/></Shape></Scene></X3D>';
    const { map } = mapOf(wall, 120, 90);
    const b = map.boundary();
    let edge = 0;
    for (let i = 0; i < b.count; i++) {
      const x1 = b.segments[i * 4]!, y1 = b.segments[i * 4 + 1]!, x2 = b.segments[i * 4 + 2]!, y2 = b.segments[i * 4 + 3]!;
      const onBorder = (x1 === x2 && (x1 === 0 || x1 === 120)) || (y1 === y2 && (y1 === 0 || y1 === 90));
      if (onBorder) { edge++; expect(b.other[i]).toBe(PICTURE_EDGE); } else expect(b.other[i]).not.toBe(PICTURE_EDGE);
    }
    // the wall fills the picture: its whole boundary is the picture's
    expect(edge).toBe(b.count);
  });
});
