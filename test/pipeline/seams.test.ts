// Seams between the polygons of one surface, counted in the rasterized
// picture (test/reference/seams.mjs): pixels on interior edges darker than
// the faces on both sides. The overlap must remove them without moving the
// outline.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { RenderOptions } from '../../src/options.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { frameToSvg } from '../../src/svg/string.js';
import { parseXml, x3d } from '../helpers/parse.js';
import { idSvg, rasterize } from '../reference/compare.mjs';
import { countCracks, interiorEdges } from '../reference/seams.mjs';

const lit = (g: string): string => `<Transform rotation="1 0 0 0.5"><Shape><Appearance><Material/></Appearance>${g}</Shape></Transform>`;

function picture(scene: string, options: RenderOptions, background: string | null = '#000000') {
  const state = new SceneState(parseXml(x3d(scene)));
  const r = new Renderer(state, options);
  r.render(cameraFor(state), 400, 400);
  return { frame: r.frame, image: rasterize(frameToSvg(r.frame, { precision: 1, background, title: '' })) };
}

describe('seams', () => {
  for (const [name, geometry] of [['sphere', '<Sphere/>'], ['cylinder', '<Cylinder radius="0.8"/>']] as const) {
    it(`leaves no crack between the polygons of a ${name} (and many without the overlap)`, () => {
      const bare = picture(lit(geometry), { seamOverlap: 0 });
      const edges = interiorEdges(bare.frame);
      expect(edges.length).toBeGreaterThan(15);
      const before = countCracks(bare.image, edges);
      const after = countCracks(picture(lit(geometry), {}).image, edges);
      expect(before.pixels).toBeGreaterThan(400);
      expect(before.cracks).toBeGreaterThan(before.pixels / 4);
      expect(after.cracks).toBe(0);
    });
  }

  it('leaves next to no crack between the faces refined to follow highlights', () => {
    // spheres and cylinders under coloured highlights (bench/held-out): their faces split where the highlight
    // turns over them (tessellate/refine.ts: a quad split across two opposite edges is two quads, not a fan of
    // slivers about its centre, which left 95 crack pixels here)
    const scene = readFileSync('bench/held-out/specular-color.x3d', 'utf8').replace(/^[\s\S]*<Scene>|<\/Scene>[\s\S]*$/g, '');
    const bare = picture(scene, { seamOverlap: 0 }), after = picture(scene, {});
    const edges = interiorEdges(bare.frame);
    expect(bare.frame.count).toBeGreaterThan(4000);
    const before = countCracks(bare.image, edges);
    expect(before.pixels).toBeGreaterThan(10_000);
    expect(before.cracks).toBeGreaterThan(before.pixels / 10);
    expect(countCracks(after.image, edges).cracks).toBeLessThanOrEqual(10);
  });

  it('does not move the outline: it grows by less than 0.05 px on average', () => {
    for (const geometry of ['<Sphere/>', '<Cylinder radius="0.8"/>', '<Cone/>', '<Box/>']) {
      // the polygons' union at pixel centres (no anti-aliasing, so no cracks either)
      const covered = (options: RenderOptions): Uint8Array => {
        const px = rasterize(idSvg(picture(lit(geometry), options).frame, 1)).pixels, out = new Uint8Array(px.length / 4);
        for (let i = 0; i < out.length; i++) out[i] = px[i * 4 + 3]! > 0 ? 1 : 0;
        return out;
      };
      // the faces' own outline (a shape drawn masked by its outline is measured in test/pipeline/outlines.test.ts)
      const bare = covered({ seamOverlap: 0 }), seamless = covered({ outlineMasks: false });
      let gained = 0, lost = 0, rim = 0;
      for (let i = 401; i < bare.length - 401; i++) {
        // gained next to the outside, not one of the pixel centres that rounding to 0.1 px leaves between polygons
        if (seamless[i]! > bare[i]! && outside(bare, i)) gained++;
        if (seamless[i]! < bare[i]!) lost++;
        if (bare[i] === 1 && (bare[i - 1] === 0 || bare[i + 1] === 0 || bare[i - 400] === 0 || bare[i + 400] === 0)) rim++;
      }
      expect(rim, geometry).toBeGreaterThan(100);
      // pixels gained (and lost: a corner that slid is rounded to 0.1 px again) at the
      // outline, per outline pixel: how far it moved, on average
      expect(gained / rim, geometry).toBeLessThan(0.05);
      expect(lost / rim, geometry).toBeLessThan(0.05);
    }
  });
});

/** At least 8 of the 5 × 5 pixels around i (400 × 400) are uncovered. */
function outside(cover: Uint8Array, i: number): boolean {
  const x = i % 400, y = (i - x) / 400;
  let empty = 0;
  for (let dy = -2; dy <= 2; dy++) {
    for (let dx = -2; dx <= 2; dx++) {
      const xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= 400 || yy >= 400 || cover[yy * 400 + xx] === 0) empty++;
    }
  }
  return empty >= 8;
}
