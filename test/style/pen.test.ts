// Pen and ink: prioritized coverage, strokes kept to their regions, the
// same picture every time, and the outlines the paper asks for.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { coverages } from '../../src/style/pen.js';
import { bitReverse, valueNoise } from '../../src/style/noise.js';
import { drawStyle } from '../../src/style/styles.js';
import { insideRings, SCALE, type RegionMap } from '../../src/regions/map.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg, renderToString } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { parseX3D } from '../../src/x3d/parse.js';

const seed = readFileSync(new URL('../../scenes/seed.x3d', import.meta.url), 'utf8');
const golf = readFileSync(new URL('../../scenes/golf.x3d', import.meta.url), 'utf8');

function styled(text: string, width = 320, height = 240, draft = 0) {
  const state = new SceneState(parseX3D(text));
  const renderer = new Renderer(state, { shading: 'flat', seamOverlap: 0 });
  renderer.setDraft(draft);
  renderer.render(cameraFor(state), width, height);
  return drawStyle(renderer, 'pen-and-ink', 2);
}

/** Distance from (x, y) to the region's boundary, px. */
function distanceOutside(map: RegionMap, r: number, x: number, y: number): number {
  const rg = map.regions[r]!;
  if (insideRings(rg.rings, x * SCALE, y * SCALE)) return 0;
  let best = Infinity;
  for (const ring of rg.rings) {
    for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
      const ax = ring[j]!.x / SCALE, ay = ring[j]!.y / SCALE, bx = ring[i]!.x / SCALE, by = ring[i]!.y / SCALE;
      const dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
      const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
      best = Math.min(best, Math.hypot(x - ax - t * dx, y - ay - t * dy));
    }
  }
  return best;
}

describe('prioritized stroke textures', () => {
  it('fills layers in order until the tone is reached', () => {
    const a = coverages(0.3, 4, false);
    expect(a.length).toBe(1);
    expect(a[0]).toBeCloseTo(0.3, 12);
    const c = coverages(0.6, 4, false);
    expect(c.length).toBe(2);
    expect(c[0]).toBe(0.4);
    expect(1 - (1 - c[0]!) * (1 - c[1]!)).toBeCloseTo(0.6, 12);
    // darker than four layers at 0.4 cover: all four share it
    const d = coverages(0.96, 4, false);
    expect(d.length).toBe(4);
    expect(1 - d.reduce((p, x) => p * (1 - x), 1)).toBeCloseTo(0.96, 12);
    // a one-direction hatch style takes the whole tone in its one layer
    expect(coverages(0.7, 1, true)).toEqual([0.7]);
  });

  it('orders the lines of a layer so any prefix is spread evenly (van der Corput)', () => {
    const ranks = Array.from({ length: 8 }, (_, j) => bitReverse(j, 3));
    expect(ranks).toEqual([0, 4, 2, 6, 1, 5, 3, 7]);
    // the first four drawn are every other line
    expect(ranks.map((r, j) => (r < 4 ? j : -1)).filter((j) => j >= 0)).toEqual([0, 2, 4, 6]);
  });

  it('has smooth, seeded noise in [0, 1]', () => {
    const a = valueNoise(1.25, 2.5, 3.75, 7), b = valueNoise(1.25, 2.5, 3.75, 7), c = valueNoise(1.25, 2.5, 3.75, 8);
    expect(a).toBe(b);
    expect(a).not.toBe(c);
    expect(Math.abs(valueNoise(1.25, 2.5, 3.75, 7) - valueNoise(1.2501, 2.5, 3.75, 7))).toBeLessThan(1e-3);
    for (let i = 0; i < 100; i++) {
      const v = valueNoise(i * 0.37, i * 0.11, -i * 0.23, 1);
      expect(v).toBeGreaterThanOrEqual(0);
      expect(v).toBeLessThanOrEqual(1);
    }
  });
});

describe('pen-and-ink style', () => {
  it('draws the same strokes every time, and others under another seed', () => {
    const a = renderToString(golf, { style: 'pen-and-ink', width: 200, height: 150 });
    expect(renderToString(golf, { style: 'pen-and-ink', width: 200, height: 150 })).toBe(a);
    expect(renderToString(golf, { style: 'pen-and-ink', width: 200, height: 150, pen: { seed: 2 } })).not.toBe(a);
  });

  it('keeps every stroke within a pixel of its region', () => {
    for (const text of [seed, golf]) {
      const { illustration: ill, map } = styled(text);
      expect(ill!.strokeCount).toBeGreaterThan(100);
      let worst = 0;
      for (let s = 0; s < ill!.strokeCount; s++) {
        for (let v = ill!.start[s]!; v < ill!.start[s + 1]!; v++) {
          worst = Math.max(worst, distanceOutside(map, ill!.strokeRegion[s]!, ill!.points[v * 2]!, ill!.points[v * 2 + 1]!));
        }
      }
      expect(worst).toBeLessThan(1);
    }
  });

  it('covers each region with as much ink as its tone', async () => {
    const { Clipper, FillRule } = await import('clipper2-ts');
    const { illustration: ill, map } = styled(seed);
    const per = map.regions.map((): { x: number; y: number }[][] => []);
    for (let s = 0; s < ill!.strokeCount; s++) {
      const ring = [];
      for (let v = ill!.start[s]!; v < ill!.start[s + 1]!; v++) ring.push({ x: Math.round(ill!.points[v * 2]! * SCALE), y: Math.round(ill!.points[v * 2 + 1]! * SCALE) });
      per[ill!.strokeRegion[s]!]!.push(ring);
    }
    // over regions big enough to hold several strokes: the ink (overlaps counted once) against the tone
    let err = 0, wsum = 0, n = 0;
    map.regions.forEach((r, i) => {
      if (r.area < 150 || r.tone >= 0.97) return;
      const ink = Clipper.areaPaths(Clipper.intersect(Clipper.union(per[i]!, FillRule.NonZero), r.rings, FillRule.NonZero)) / SCALE / SCALE / r.area;
      err += Math.abs(ink - r.tone) * r.area;
      wsum += r.area;
      n++;
    });
    expect(n).toBeGreaterThan(10);
    expect(err / wsum).toBeLessThan(0.04);
  });

  it('outlines silhouettes against the background, and not the smooth edges inside a sphere', () => {
    const one = '<X3D><Scene><Viewpoint position="0 0 5"/><Shape><Appearance><Material/></Appearance><Sphere/></Shape></Scene></X3D>';
    const { illustration: ill, map } = styled(one, 200, 200);
    const b = map.boundary();
    const background = Array.from(b.other).filter((o) => o === -1).length;
    // every outline piece is a silhouette piece: the sphere's inner edges are smooth
    expect(ill!.outlineCount).toBe(background);
    expect(background).toBeGreaterThan(20);
  });

  it('outlines the creases of a box', () => {
    const box = '<X3D><Scene><Viewpoint position="3 3 5" orientation="-0.6 0.75 0 0.6"/><Shape><Appearance><Material/></Appearance><Box/></Shape></Scene></X3D>';
    const { illustration: ill, map } = styled(box, 200, 200);
    const b = map.boundary();
    const background = Array.from(b.other).filter((o) => o === -1).length;
    expect(ill!.outlineCount).toBeGreaterThan(background);
  });

  it('draws thicker outlines on the side away from the light', () => {
    const ball = (light: string): { lit: number; dark: number } => {
      const { illustration: ill } = styled(`<X3D><Scene><NavigationInfo headlight="${light ? 'false' : 'true'}"/>${light}<Viewpoint position="0 0 5"/>`
        + '<Shape><Appearance><Material/></Appearance><Sphere/></Shape></Scene></X3D>', 200, 200);
      // mean outline width on the upper-left and the lower-right half of the silhouette
      let lit = 0, dark = 0, nl = 0, nd = 0;
      for (let i = 0; i < ill!.outlineCount; i++) {
        const o = ill!.outlines, x = (o[i * 4]! + o[i * 4 + 2]!) / 2 - 100, y = (o[i * 4 + 1]! + o[i * 4 + 3]!) / 2 - 100;
        if (x + y < 0) { lit += ill!.outlineWidth[i]!; nl++; } else { dark += ill!.outlineWidth[i]!; nd++; }
      }
      return { lit: lit / nl, dark: dark / nd };
    };
    // only the headlight: the illustrator's light from the upper left
    const head = ball('');
    expect(head.dark).toBeGreaterThan(head.lit * 1.4);
    // a key light from the lower right: the other way round
    const low = ball('<DirectionalLight direction="-1 1 -1"/>');
    expect(low.lit).toBeGreaterThan(low.dark * 1.4);
  });

  it('draws coarser strokes while dragging', () => {
    const full = styled(seed).illustration!, draft = styled(seed, 320, 240, 1).illustration!;
    expect(draft.strokeCount).toBeLessThan(full.strokeCount * 0.7);
  });

  it('writes only paths, and a white background by default', () => {
    const { svg, style } = renderSvg(seed, { style: 'pen-and-ink', width: 160, height: 120 });
    expect(svg).toContain('fill="#ffffff"');
    expect(svg).not.toContain('<polygon');
    expect(style!.strokes).toBeGreaterThan(0);
  });
});

describe('regions style', () => {
  it('writes one path per fill and each region once', () => {
    const { svg, style } = renderSvg(golf, { style: 'regions', width: 200, height: 150 });
    const fills = [...svg.matchAll(/<path d="[^"]*" fill="(#[0-9a-f]{6})"/g)].map((m) => m[1]);
    expect(fills.length).toBeGreaterThan(5);
    expect(new Set(fills).size).toBe(fills.length);
    expect(style!.regions).toBeGreaterThanOrEqual(fills.length);
  });

  it('rejects an unknown style or pen option by name', () => {
    expect(() => renderToString(seed, { style: 'sketch' as never })).toThrow(/style must be one of 'shaded', 'regions', 'pen-and-ink'/);
    expect(() => renderToString(seed, { style: 'pen-and-ink', pen: { nib: -1 } })).toThrow(/pen\.nib/);
    expect(() => renderToString(seed, { style: 'pen-and-ink', pen: { brush: 1 } as never })).toThrow(/pen\.brush is not a pen option/);
  });
});

describe('pen and ink follows the surface and the scene\'s own styles', () => {
  const box = (appearance: string, at = '0 0 0', size = '2 2 2'): string =>
    `<Transform translation="${at}"><Shape><Appearance><Material diffuseColor="0.6 0.6 0.6"/>${appearance}</Appearance><Box size="${size}"/></Shape></Transform>`;
  const scene = (body: string, view = '<Viewpoint position="2.5 2 6" orientation="-0.5 0.85 0.1 0.45"/>'): string =>
    `<X3D><Scene>${view}${body}</Scene></X3D>`;

  function strokes(text: string, camera?: (c: ReturnType<typeof cameraFor>) => void) {
    const state = new SceneState(parseX3D(text));
    const renderer = new Renderer(state, { shading: 'flat', seamOverlap: 0 });
    const cam = cameraFor(state);
    camera?.(cam);
    renderer.render(cam, 240, 180);
    return drawStyle(renderer, 'pen-and-ink', 2);
  }

  it('keeps its strokes on the surface when the object moves a little (and a screen hatch style does not)', () => {
    // seen from afar through a narrow lens (focal 1799 px, depth 59–61), a sphere moved up by 0.04 moves 1.2 px up the picture
    const sphere = (y: number, fill = ''): string => scene(
      `<Transform translation="0 ${y} 0"><Shape><Appearance><Material diffuseColor="0.5 0.5 0.5"/>${fill}</Appearance><Sphere/></Shape></Transform>`,
      '<Viewpoint position="0 0 60" fieldOfView="0.1"/>');
    const starts = (ill: NonNullable<ReturnType<typeof strokes>['illustration']>): [number, number][] =>
      Array.from({ length: ill.strokeCount }, (_, k) => [ill.points[ill.start[k]! * 2]!, ill.points[ill.start[k]! * 2 + 1]!]);
    const following = (fill: string): number => {
      const before = starts(strokes(sphere(0, fill)).illustration!), after = starts(strokes(sphere(0.04, fill)).illustration!);
      expect(after.length).toBeGreaterThan(100);
      // a stroke start of the moved picture where the surface took one of the first picture's
      return after.filter(([x, y]) => before.some(([u, v]) => Math.hypot(x - u, y - (v - 1.2)) < 0.2)).length / after.length;
    };
    expect(following('')).toBeGreaterThan(0.8);
    // horizontal lines fixed to the screen: their ends slide along the moved edges instead
    expect(following('<FillProperties hatchStyle="1"/>')).toBeLessThan(0.5);
  });

  it('hatches a FillProperties shape in its hatch style\'s direction, in its hatchColor', () => {
    const vertical = strokes(scene(box('<FillProperties hatchStyle="2" hatchColor="0.8 0 0"/>'))).illustration!;
    expect(vertical.strokeCount).toBeGreaterThan(10);
    let dx = 0, dy = 0;
    for (let s = 0; s < vertical.strokeCount; s++) {
      const a = vertical.start[s]!, b = vertical.start[s + 1]!, n = b - a;
      // the outline runs forward along one side: its first and middle points span the stroke
      const m = a + Math.floor(n / 2) - 1;
      dx += Math.abs(vertical.points[m * 2]! - vertical.points[a * 2]!);
      dy += Math.abs(vertical.points[m * 2 + 1]! - vertical.points[a * 2 + 1]!);
      expect(vertical.strokeInk[s]).toBe(0xcc0000);
    }
    expect(dy).toBeGreaterThan(dx * 5);
  });

  it('draws no tone for a shape neither filled nor hatched, and a fixed pattern for one hatched but not filled', () => {
    expect(strokes(scene(box('<FillProperties filled="false" hatched="false"/>'))).map.regions.length).toBe(0);
    const pattern = strokes(scene(box('<FillProperties filled="false" hatchStyle="1"/>')));
    expect(Array.from(pattern.illustration!.target).every((t) => t === -1)).toBe(true);
    expect(pattern.illustration!.strokeCount).toBeGreaterThan(5);
  });

  it('outlines a shape with LineProperties wider and dashed', () => {
    const plain = strokes(scene(box(''))), lined = strokes(scene(box('<LineProperties linetype="2" linewidthScaleFactor="3"/>')));
    expect(Math.min(...lined.illustration!.outlineWidth)).toBeGreaterThan(Math.max(...plain.illustration!.outlineWidth) * 1.2);
    expect(Array.from(lined.illustration!.outlineType).every((t) => t === 2)).toBe(true);
    expect(lined.layers.some((l) => l.dash)).toBe(true);
    expect(plain.layers.some((l) => l.dash)).toBe(false);
  });

  it('outlines a shared edge only where the tones either side are too close to tell apart (minimal outlines)', () => {
    // two boxes side by side, front faces in one plane: one boundary between them on the front
    const front = '<Viewpoint position="0 0 8"/>';
    /** Outline pieces on the shared edge x = 120 (the picture's middle): how many, their total length, the span they cover. */
    const pair = (a: string, b: string): { n: number; length: number; span: number } => {
      const d = strokes(scene(
        `<Transform translation="-1 0 0"><Shape><Appearance><Material diffuseColor="${a}"/></Appearance><Box/></Shape></Transform>`
        + `<Transform translation="1 0 0"><Shape><Appearance><Material diffuseColor="${b}"/></Appearance><Box/></Shape></Transform>`, front));
      const o = d.illustration!.outlines;
      let n = 0, length = 0, lo = Infinity, hi = -Infinity;
      for (let i = 0; i < d.illustration!.outlineCount; i++) {
        if (Math.abs(o[i * 4]! - 120) < 0.5 && Math.abs(o[i * 4 + 2]! - 120) < 0.5) {
          n++;
          length += Math.abs(o[i * 4 + 3]! - o[i * 4 + 1]!);
          lo = Math.min(lo, o[i * 4 + 1]!, o[i * 4 + 3]!);
          hi = Math.max(hi, o[i * 4 + 1]!, o[i * 4 + 3]!);
        }
      }
      return { n, length, span: hi - lo };
    };
    const same = pair('0.6 0.6 0.6', '0.6 0.6 0.6');
    expect(same.n).toBeGreaterThan(0); // same tone: the line separates them
    expect(same.length).toBeLessThan(same.span * 1.01); // and it is drawn once, not from both sides
    expect(pair('0.9 0.9 0.9', '0.2 0.2 0.2').n).toBe(0); // the change of tone is the edge
  });
});

describe('pen and ink on the cases a plain scene does not show', () => {
  const draw = (text: string, pen = {}, w = 240, h = 180) => {
    const state = new SceneState(parseX3D(text));
    const renderer = new Renderer(state, { shading: 'flat', seamOverlap: 0 });
    renderer.render(cameraFor(state), w, h);
    return drawStyle(renderer, 'pen-and-ink', 2, pen);
  };
  const shape = (geometry: string, at = '0 0 0', material = '<Material/>'): string =>
    `<Transform translation="${at}"><Shape><Appearance>${material}</Appearance>${geometry}</Shape></Transform>`;

  it('finds the object standing in a hole of a wall across the hole, and outlines the contact', () => {
    // a box standing on a floor: the floor's region has the box's outline as a hole
    const { map, illustration: ill } = draw(`<X3D><Scene><Viewpoint position="0 2.5 6" orientation="1 0 0 -0.4"/>
      ${shape('<Box size="40 0.2 40"/>', '0 -0.1 0')}${shape('<Box size="1 1 1"/>', '0 0.5 0', '<Material diffuseColor="0.6 0.6 0.6"/>')}</Scene></X3D>`);
    const b = map.boundary();
    const floor = map.regions.findIndex((r) => r.shape === 0 && r.rings.length > 1);
    expect(floor).toBeGreaterThanOrEqual(0);
    for (let i = 0; i < b.count; i++) expect(b.other[i]).not.toBe(b.region[i]);
    // the hole's pieces look across into the box
    const across = new Set<number>();
    for (let i = 0; i < b.count; i++) if (b.region[i] === floor && b.other[i]! >= 0) across.add(map.regions[b.other[i]!]!.shape);
    expect(across.has(1)).toBe(true);
    // the box meets the floor along its base: that edge is drawn
    const base = Array.from({ length: ill!.outlineCount }, (_, i) => i).filter((i) => {
      const x = (ill!.outlines[i * 4]! + ill!.outlines[i * 4 + 2]!) / 2, y = (ill!.outlines[i * 4 + 1]! + ill!.outlines[i * 4 + 3]!) / 2;
      const r = map.locate(x, y - 1.5), s = map.locate(x, y + 1.5);
      return r >= 0 && s >= 0 && map.regions[r]!.shape === 1 && map.regions[s]!.shape === 0;
    });
    expect(base.length).toBeGreaterThan(2);
  });

  it('draws no frame round the picture where a surface runs past its edge', () => {
    const { illustration: ill } = draw(`<X3D><Scene><Viewpoint position="0 0 1.5"/>${shape('<Box size="4 4 1"/>')}</Scene></X3D>`);
    const onBorder = Array.from({ length: ill!.outlineCount }, (_, i) => i).filter((i) => {
      const o = ill!.outlines;
      const same = (a: number, b: number, v: number): boolean => Math.abs(a - v) < 1e-6 && Math.abs(b - v) < 1e-6;
      return same(o[i * 4]!, o[i * 4 + 2]!, 0) || same(o[i * 4]!, o[i * 4 + 2]!, 240) || same(o[i * 4 + 1]!, o[i * 4 + 3]!, 0) || same(o[i * 4 + 1]!, o[i * 4 + 3]!, 180);
    });
    expect(ill!.strokeCount).toBeGreaterThan(50);
    expect(onBorder).toEqual([]);
  });

  it('keeps a screen hatch style\'s lines straight on the screen under perspective', () => {
    const { illustration: ill } = draw(`<X3D><Scene><Viewpoint position="2 1.5 3" orientation="-0.45 0.85 0.2 0.8"/>
      ${shape('<Box size="2 2 2"/>', '0 0 0', '<Material/><FillProperties hatchStyle="1" filled="false"/>')}</Scene></X3D>`, { waviness: 0, pressure: 0 });
    expect(ill!.strokeCount).toBeGreaterThan(20);
    for (let s = 0; s < ill!.strokeCount; s++) {
      // without waviness or pressure a stroke is a quadrilateral: its first side runs along the line
      const a = ill!.start[s]!, p = ill!.points;
      expect(Math.abs(p[a * 2 + 3]! - p[a * 2 + 1]!)).toBeLessThan(1e-6 * Math.max(1, Math.abs(p[a * 2 + 2]! - p[a * 2]!)));
    }
  });

  it('hatches a floor the camera stands on with its tone, near and far', async () => {
    const { Clipper, FillRule } = await import('clipper2-ts');
    const text = `<X3D><Scene><Viewpoint position="0 1 0" orientation="1 0 0 -0.5"/>
      ${shape('<Box size="40 0.1 40"/>', '0 -0.05 0', '<Material diffuseColor="0.5 0.5 0.5"/>')}</Scene></X3D>`;
    const { illustration: ill, map } = draw(text, { waviness: 0, pressure: 0 });
    // ink over the floor's visible top, in the picture's lower and upper halves, from the geometry
    const top = map.regions.reduce((a, r) => (r.area > a.area ? r : a));
    const strokes: { x: number; y: number }[][] = [];
    for (let s = 0; s < ill!.strokeCount; s++) {
      if (map.regions[ill!.strokeRegion[s]!] !== top) continue;
      const ring = [];
      for (let v = ill!.start[s]!; v < ill!.start[s + 1]!; v++) ring.push({ x: Math.round(ill!.points[v * 2]! * SCALE), y: Math.round(ill!.points[v * 2 + 1]! * SCALE) });
      strokes.push(ring);
    }
    const band = (y0: number, y1: number): number => {
      const r = [{ x: 0, y: y0 * SCALE }, { x: 240 * SCALE, y: y0 * SCALE }, { x: 240 * SCALE, y: y1 * SCALE }, { x: 0, y: y1 * SCALE }];
      const area = Clipper.areaPaths(Clipper.intersect(top.rings, [r], FillRule.NonZero));
      return Clipper.areaPaths(Clipper.intersect(Clipper.union(strokes, FillRule.NonZero), Clipper.intersect(top.rings, [r], FillRule.NonZero), FillRule.NonZero)) / area;
    };
    const h = Math.max(...top.rings.flat().map((p) => p.y)) / SCALE, t = Math.min(...top.rings.flat().map((p) => p.y)) / SCALE;
    const near = band(t + (h - t) * 0.6, h), far = band(t, t + (h - t) * 0.4);
    expect(Math.abs(near - top.tone)).toBeLessThan(0.08);
    expect(Math.abs(far - top.tone)).toBeLessThan(0.08);
  });

  it('lets what is behind a see-through shape show, in the regions and pen-and-ink styles', () => {
    const scene = (panel: string): string => `<X3D><Scene><Viewpoint position="0 0 6"/>
      ${shape('<Box size="1 1 1"/>', '0 0 -1', '<Material diffuseColor="1 0 0"/>')}${shape('<Box size="3 3 0.1"/>', '0 0 0.5', panel)}</Scene></X3D>`;
    for (const panel of ['<Material transparency="0.6"/>', '<Material/><FillProperties filled="false"/>']) {
      const svg = renderToString(scene(panel), { style: 'regions', width: 200, height: 150 });
      expect(svg, panel).toMatch(/fill="#[a-f0-9]{2}0000"/); // the red box, lit
      const { map } = draw(scene(panel));
      expect(map.regions.some((r) => r.shape === 0)).toBe(true);
      expect(map.overlays.some((r) => r.shape === 1)).toBe(true);
    }
  });

  it('outlines the same view the same way however the camera got there', async () => {
    const { orbit } = await import('../../src/ui/navigate.js');
    const text = readFileSync(new URL('../../scenes/golf.x3d', import.meta.url), 'utf8');
    const state = new SceneState(parseX3D(text));
    const r = new Renderer(state, { shading: 'flat', seamOverlap: 0 });
    const cam = cameraFor(state), centre = state.bounds().slice(0, 3) as unknown as Float64Array;
    r.render(cam, 200, 150);
    const direct = drawStyle(r, 'pen-and-ink', 2).layers.map((l) => l.d).join('|');
    for (let k = 0; k < 8; k++) { orbit(cam, centre, 0.3, 0); r.render(cam, 200, 150); drawStyle(r, 'pen-and-ink', 2); }
    for (let k = 0; k < 8; k++) { orbit(cam, centre, -0.3, 0); r.render(cam, 200, 150); }
    const back = drawStyle(r, 'pen-and-ink', 2).layers.map((l) => l.d).join('|');
    // the same camera up to rounding of the round trip: the same drawing, or all but a few numbers
    const a = direct.split(/[MLlzZ ]/), b = back.split(/[MLlzZ ]/);
    expect(b.length).toBe(a.length);
    expect(a.filter((x, i) => x !== b[i]).length).toBeLessThan(a.length * 0.01);
  });
});
