// @vitest-environment jsdom
// See-through surfaces are blended once: each side of a see-through convex
// body is composited as one group with its opacity, so the seam overlap
// along shared edges (painted twice) does not show as a lattice.
import { describe, expect, it } from 'vitest';
import { renderToString } from '../../src/render-to-string.js';
import { Viewer } from '../../src/ui/viewer.js';
import { rasterize } from '../reference/compare.mjs';
import { livePolygons, polygonsOf } from '../helpers/svg.js';
import { parseXml } from '../helpers/parse.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { SvgDomWriter } from '../../src/svg/dom.js';
import { frameToSvg } from '../../src/svg/string.js';
import { orbit } from '../../src/ui/navigate.js';

// a flat square of 6 × 6 quads, one unlit colour, half see-through, face on, over a white Background
const quads = (): string => {
  const pts: string[] = [], idx: string[] = [];
  for (let j = 0; j <= 6; j++) for (let i = 0; i <= 6; i++) pts.push(`${i / 3 - 1} ${j / 3 - 1} 0`);
  for (let j = 0; j < 6; j++) for (let i = 0; i < 6; i++) idx.push(`${j * 7 + i} ${j * 7 + i + 1} ${(j + 1) * 7 + i + 1} ${(j + 1) * 7 + i} -1`);
  return `<IndexedFaceSet convex="true" coordIndex="${idx.join(' ')}"><Coordinate point="${pts.join(', ')}"/></IndexedFaceSet>`;
};
const scene = (transparency: number, geometry = quads()): string => `<X3D><Scene><Background skyColor="1 1 1"/><Viewpoint position="0 0 3"/>
  <Shape><Appearance><Material diffuseColor="0 0 0" emissiveColor="0.1 0.3 0.9" transparency="${transparency}"/></Appearance>${geometry}</Shape></Scene></X3D>`;

/** Half of (0.1, 0.3, 0.9) over white, 0–255. */
const EXPECTED = [0.55, 0.65, 0.95].map((c) => c * 255);

/** The farthest any pixel well inside the square (its middle half) is from EXPECTED, in the worst channel. */
function worstInside(svg: string): number {
  const { width, height, pixels } = rasterize(svg);
  let worst = 0;
  for (let y = Math.round(height * 0.3); y < height * 0.7; y++) {
    for (let x = Math.round(width * 0.3); x < width * 0.7; x++) {
      const i = (y * width + x) * 4;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(pixels[i + c]! - EXPECTED[c]!));
    }
  }
  return worst;
}

describe('see-through layers', () => {
  it('blend a surface of many polygons once: one colour inside, that of the material over the background', () => {
    const svg = renderToString(scene(0.5), { width: 200, height: 200 });
    expect(svg).toMatch(/<g opacity="0\.5">/);
    // inside the group the polygons are opaque
    const group = svg.slice(svg.indexOf('<g opacity="0.5">'), svg.indexOf('</g>', svg.indexOf('<g opacity="0.5">')));
    expect(group).not.toMatch(/fill-opacity/);
    expect(polygonsOf(group)).toHaveLength(36);
    // no lattice: every pixel the blend of the material over white (to rounding, and the anti-aliasing where four corners meet)
    expect(worstInside(svg)).toBeLessThanOrEqual(3);
  });

  it('blended per polygon instead, the shared edges would show (the seams overlap): the test can tell', () => {
    const svg = renderToString(scene(0.5), { width: 200, height: 200 })
      .replace(/<g opacity="0\.5">/, '<g>').replace(/<polygon /g, '<polygon fill-opacity="0.5" ');
    expect(worstInside(svg)).toBeGreaterThan(20);
  });

  it('composite the back of a see-through body under its front, each once (solid FALSE)', () => {
    const svg = renderToString(scene(0.6, '<Sphere solid="false"/>'), { width: 200, height: 200 });
    expect((svg.match(/<g opacity="0\.4"[ >]/g) ?? []).length).toBe(2);
  });

  it('in the live picture, frame after frame as the view turns, paints what the string writer writes, moving only what changed layer', () => {
    // see-through spheres among opaque boxes: the layers' runs of slots shift as the view turns
    const text = `<X3D><Scene><Viewpoint position="0 0 9"/>
      <Transform translation="-1.2 0 0"><Shape><Appearance><Material diffuseColor="0.9 0.3 0.2" transparency="0.5"/></Appearance><Sphere/></Shape></Transform>
      <Transform translation="1.2 0 0"><Shape><Appearance><Material diffuseColor="0.2 0.5 0.9" transparency="0.3"/></Appearance><Sphere/></Shape></Transform>
      <Transform translation="0 0 -2"><Shape><Appearance><Material diffuseColor="0.8 0.8 0.2"/></Appearance><Box size="5 3 0.5"/></Shape></Transform>
      <Transform translation="0 0 1.5"><Shape><Appearance><Material diffuseColor="0.3 0.8 0.3"/></Appearance><Box size="0.6 0.6 0.6"/></Shape></Transform>
    </Scene></X3D>`;
    const state = new SceneState(parseXml(text));
    const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    const writer = new SvgDomWriter(svg), renderer = new Renderer(state), camera = cameraFor(state);
    const watch = new MutationObserver(() => {});
    watch.observe(svg, { childList: true, subtree: true });
    const added = (): number => watch.takeRecords().reduce((n, r) => n + r.addedNodes.length, 0);
    const key = (p: { points: string; fill: string; opacity: string }): string => `${p.points} ${p.fill.startsWith('url(') ? 'gradient' : p.fill} ${p.opacity || '1'}`;
    for (let step = 0; step < 6; step++) {
      renderer.render(camera, 300, 300);
      writer.write(renderer.frame, 1, '#000000', '');
      const moved = added();
      const written = polygonsOf(frameToSvg(renderer.frame, { precision: 1, background: '#000000', title: '' }))
        .map((p) => key({ points: p.points.map((q) => q.join(',')).join(' '), fill: p.fill, opacity: String(p.opacity) }));
      expect(livePolygons(svg).map(key), `step ${step}`).toEqual(written);
      // after the first frame, a small turn moves a few elements, not the whole picture
      if (step > 0) expect(moved, `step ${step}`).toBeLessThan(writer.poolSize / 4);
      orbit(camera, camera.centerOfRotation, 0.02, 0.01);
    }
    watch.disconnect();
  });

  it('in the live picture: the layer\'s elements sit in a group with its opacity, which goes when the surface is opaque', () => {
    const host = document.createElement('div');
    document.body.append(host);
    const v = new Viewer(host, { width: 200, height: 200, interactive: false });
    v.load(scene(0.25));
    v.render();
    const groups = (): Element[] => [...v.svg.querySelectorAll('g[opacity]')].filter((g) => g.querySelector('polygon, path'));
    expect(groups().map((g) => g.getAttribute('opacity'))).toEqual(['0.75']);
    expect(groups()[0]!.querySelectorAll('[fill-opacity]')).toHaveLength(0);
    // a turn redraws in place, the group stays
    v.orbit(0.3, 0.1);
    v.render();
    expect(groups()).toHaveLength(1);
    // opaque now: no group, every element back in the picture's own
    const material = v.scene!.shapes[0]!.shape.appearance!.material!;
    v.scene!.setField(material, 'transparency', 0);
    v.render();
    expect(groups()).toHaveLength(0);
    expect(livePolygons(v.svg).length).toBeGreaterThan(20);
    v.destroy();
  });
});
