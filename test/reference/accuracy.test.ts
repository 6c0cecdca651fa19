// x3d-svg against the analytic reference renderer (raycast.mjs), with the
// metric and tolerance of each claim stated.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { frameToSvg } from '../../src/svg/string.js';
import { parseXml, x3d } from '../helpers/parse.js';
import { compare, coverageSvg, idSvg, rasterize } from './compare.mjs';
import { raycast } from './raycast.mjs';

function measure(scene: string, width = 256, height = 192, options = {}) {
  const state = new SceneState(parseXml(x3d(scene)));
  const camera = cameraFor(state);
  const r = new Renderer(state, options);
  r.render(camera, width, height);
  const reference = raycast(state, camera, width, height, { samples: 3, meshOf: (s: { id: number }) => r.meshOf(s.id) });
  // the default output precision (1 decimal) for both pictures
  const drawn = rasterize(frameToSvg(r.frame, { precision: 1, background: null, title: '' }));
  const metrics = compare(reference, drawn, rasterize(idSvg(r.frame, 1)), rasterize(coverageSvg(r.frame, 1)));
  return { reference, metrics, stats: r.frame.stats };
}

const lit = (g: string, m = ''): string => `<Shape><Appearance><Material ${m}/></Appearance>${g}</Shape>`;

describe('the reference renderer', () => {
  it('sees the default Box as the hand-computed square, shaded 0.8', () => {
    // 512 px: f = 256 / tan(π/8) = 618.04 px; the front face spans 256 ± 68.67 px
    const state = new SceneState(parseXml(x3d(lit('<Box/>'))));
    const ref = raycast(state, cameraFor(state), 512, 512, { samples: 1 });
    const at = (x: number, y: number): number => ref.id[y * 512 + x]!;
    expect(at(256, 256)).toBe(0);
    expect(at(188, 256)).toBe(0);
    expect(at(186, 256)).toBe(-1);
    expect(at(324, 256)).toBe(0);
    expect(at(325, 256)).toBe(-1);
    expect(Math.round(ref.rgb[(256 * 512 + 256) * 3]! * 255)).toBe(204);
  });

  it('hides what is behind the near plane and the back of solid shapes', () => {
    const state = new SceneState(parseXml(x3d('<Viewpoint position="0 0 0"/>' + lit('<Sphere radius="3"/>'))));
    expect(raycast(state, cameraFor(state), 32, 24, { samples: 1 }).id.every((i: number) => i === -1)).toBe(true);
    const open = new SceneState(parseXml(x3d('<Viewpoint position="0 0 0"/>' + lit('<Sphere radius="3" solid="false"/>'))));
    expect(raycast(open, cameraFor(open), 32, 24, { samples: 1 }).id.every((i: number) => i === 0)).toBe(true);
  });
});

describe('the reference renderer on meshes and positional lights', () => {
  const cube = (index: string) => `<Shape><Appearance><Material diffuseColor="0.9 0.6 0.3"/></Appearance><IndexedFaceSet creaseAngle="0" coordIndex="${index}">`
    + '<Coordinate point="-1 -1 1, 1 -1 1, 1 1 1, -1 1 1, -1 -1 -1, 1 -1 -1, 1 1 -1, -1 1 -1"/></IndexedFaceSet></Shape>';
  const faces = '0 1 2 3 -1 7 6 5 4 -1 0 4 5 1 -1 1 5 6 2 -1 2 6 7 3 -1 3 7 4 0 -1';
  const lights = '<NavigationInfo headlight="false"/><PointLight location="2 3 4" attenuation="0 0.3 0"/>'
    + '<SpotLight location="-3 0 3" direction="1 0 -1" cutOffAngle="0.6" beamWidth="0.3" color="0.3 0.5 1"/>';

  it('casts an IndexedFaceSet cube as the Box it is, under point and spot light', () => {
    const view = '<Viewpoint position="3 2.5 6" orientation="-0.6 0.8 0 0.55"/>';
    const render = (geometry: string) => {
      const state = new SceneState(parseXml(x3d(view + lights + geometry)));
      const r = new Renderer(state);
      const camera = cameraFor(state);
      r.render(camera, 96, 72);
      return raycast(state, camera, 96, 72, { samples: 2, meshOf: (s: { id: number }) => r.meshOf(s.id) });
    };
    const box = render('<Shape><Appearance><Material diffuseColor="0.9 0.6 0.3"/></Appearance><Box/></Shape>'), mesh = render(cube(faces));
    let covered = 0, worst = 0;
    for (let i = 0; i < 96 * 72; i++) {
      if (box.id[i] === 0) covered++;
      expect(mesh.id[i]).toBe(box.id[i]);
      if (box.pure[i] && mesh.pure[i]) for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(box.rgb[i * 3 + c]! - mesh.rgb[i * 3 + c]!));
    }
    expect(covered).toBeGreaterThan(500);
    expect(worst).toBeLessThan(1e-9);
    // the lights reach it
    const lit = [...box.rgb].filter((v, i) => i % 3 === 0 && v > 0.05);
    expect(lit.length).toBeGreaterThan(300);
  });
});

describe('the silhouette measure', () => {
  it('reads a known outline offset to within 0.05 px (a disc drawn δ px too large)', () => {
    const W = 160, H = 160;
    const disc = (r: number) => {
      const id = new Int32Array(W * H).fill(-1), coverage = new Float32Array(W * H), rgb = new Float32Array(W * H * 3), pure = new Uint8Array(W * H);
      for (let y = 0; y < H; y++) {
        for (let x = 0; x < W; x++) {
          const i = y * W + x;
          let c = 0;
          for (let a = 0; a < 8; a++) for (let b = 0; b < 8; b++) if ((x + (a + 0.5) / 8 - 80) ** 2 + (y + (b + 0.5) / 8 - 80) ** 2 <= r * r) c++;
          coverage[i] = c / 64;
          pure[i] = c === 0 || c === 64 ? 1 : 0;
          if ((x + 0.5 - 80) ** 2 + (y + 0.5 - 80) ** 2 <= r * r) id[i] = 0;
        }
      }
      return { width: W, height: H, id, coverage, rgb, pure };
    };
    for (const [r, d] of [[12, 0.25], [50, 0.1], [50, 0.5], [70, 1]] as const) {
      const svg = (extra: string): string => `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}"><circle cx="80" cy="80" r="${r + d}" fill="rgb(1,0,0)" ${extra}/></svg>`;
      const m = compare(disc(r), rasterize(svg('')), rasterize(svg('shape-rendering="crispEdges"')));
      expect(Math.abs(m.silhouettePx - d)).toBeLessThan(0.05);
    }
  });
});

describe('x3d-svg against the reference', () => {
  it('keeps the silhouettes of curved primitives within the 0.5 px tolerance, near and far', () => {
    for (const z of ['0', '-20', '-60']) {
      const { metrics } = measure(`<Transform translation="0 0 ${z}">${lit('<Sphere/>')}${
        '<Transform translation="2.5 0 0">'}${lit('<Cylinder radius="0.8"/>')}</Transform>${
        '<Transform translation="-2.5 0 0">'}${lit('<Cone/>')}</Transform></Transform>`);
      // Mean outline distance in px. Chords that stray at most 0.5 px from the arc
      // stray 2/3 of that on average (≤ 0.33 px); the measure reads within 0.05 px.
      expect(metrics.silhouettePx).toBeLessThan(0.38);
      // separate convex objects: away from the outlines every pixel shows the right one
      expect(metrics.wrongInterior).toBe(0);
    }
  });

  it('shades flat faces exactly under directional light (only 8-bit rounding left)', () => {
    const { metrics } = measure('<Transform rotation="1 1 0 0.6">' + lit('<Box/>', 'diffuseColor="0.9 0.5 0.2"') + '</Transform>'
      + '<DirectionalLight direction="1 -1 -1" color="0.5 0.7 1"/>');
    expect(metrics.meanColor).toBeLessThan(0.6);
    expect(metrics.p99Color).toBeLessThan(1.5);
  });

  it('draws a smooth IndexedFaceSet ball and an ElevationGrid close to the reference (per-pixel lighting of the same mesh)', () => {
    const { metrics } = measure(readFileSync('scenes/creased-and-smooth.x3d', 'utf8').replace(/^[\s\S]*<Scene>|<\/Scene>[\s\S]*$/g, ''), 256, 192);
    // the outlines are the mesh's own: only rounding to 0.1 px and anti-aliasing differ
    expect(metrics.silhouettePx).toBeLessThan(0.2);
    expect(metrics.wrongInterior).toBe(0);
    // Gouraud against per-pixel lighting of 128-face balls: a few steps on average
    expect(metrics.meanColor).toBeLessThan(6);
  });

  it('follows a broad highlight that saturates to white: its edge close to per-pixel lighting, from the eye it is seen from', () => {
    const scene = '<DirectionalLight direction="-0.3 -0.4 -1"/>' + lit('<Sphere/>', 'diffuseColor="0.5 0.1 0.1" specularColor="1 1 1" shininess="0.05"');
    // drawn from its 128 tessellated faces alone the highlight is a polygon, more than these bounds off
    const { metrics } = measure(scene);
    expect(metrics.meanColor).toBeLessThan(6);
    expect(metrics.p99Color).toBeLessThan(25);
    // refined for the eye: not again when it stays; while it moves frame after frame the base mesh is drawn (the
    // frame says so), and the view it rests at is refined by the next render
    const state = new SceneState(parseXml(x3d(scene)));
    const r = new Renderer(state), camera = cameraFor(state);
    r.render(camera, 256, 192);
    const first = r.meshOf(0)!;
    expect(first.faceCount).toBeGreaterThan(500);
    r.invalidate();
    r.render(camera, 256, 192);
    expect(r.meshOf(0)).toBe(first);
    expect(r.frame.stats.refinementsHeld).toBe(0);
    camera.position[0] = 3;
    expect(r.render(camera, 256, 192)).toBe(true);
    expect(r.frame.stats.refinementsHeld).toBe(1);
    expect(r.meshOf(0)!.faceCount).toBeLessThan(200);
    expect(r.render(camera, 256, 192)).toBe(true);
    expect(r.frame.stats.refinementsHeld).toBe(0);
    expect(r.meshOf(0)).not.toBe(first);
    expect(r.meshOf(0)!.faceCount).toBeGreaterThan(500);
    expect(r.render(camera, 256, 192)).toBe(false);
  });

  it('needs fewer polygons than the cheapest fixed tessellation that is as accurate', () => {
    // small far spheres and a large near one: auto tessellates each for its size
    const far = [-3, -1.5, 0, 1.5, 3].map((x) => `<Transform translation="${x} -2 -30">${lit('<Sphere/>')}</Transform>`).join('');
    const scene = far + '<Transform translation="1 0 4">' + lit('<Sphere radius="1.5"/>') + '</Transform>';
    // the tessellations' own outlines (a round primitive's mask is its true outline: see below)
    const auto = measure(scene, 256, 192, { outlineMasks: false });
    expect(auto.metrics.silhouettePx).toBeLessThan(0.38);
    const fixed = [8, 12, 16, 24, 32, 48, 64, 96].map((n) => measure(scene, 256, 192, { tessellation: { segments: n }, outlineMasks: false }));
    const asGood = fixed.find((f) => f.metrics.silhouettePx <= auto.metrics.silhouettePx)!;
    expect(asGood).toBeDefined();
    expect(auto.stats.polygonsIn).toBeLessThan(asGood.stats.polygonsIn * 0.75);
    // drawn masked by their true outlines (pipeline/outlines.ts), the small spheres' outlines are exact, from as many polygons
    const masked = measure(scene);
    expect(masked.stats.polygonsIn).toBe(auto.stats.polygonsIn);
    expect(masked.metrics.silhouettePx).toBeLessThan(0.1);
    expect(masked.metrics.silhouettePx).toBeLessThan(auto.metrics.silhouettePx / 2);
  });
});
