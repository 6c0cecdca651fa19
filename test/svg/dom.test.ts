// @vitest-environment jsdom
import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderToString } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { SvgDomWriter } from '../../src/svg/dom.js';
import { orbit } from '../../src/ui/navigate.js';
import { parseXml, x3d } from '../helpers/parse.js';

const SCENE = x3d(`<Shape><Appearance><Material/></Appearance><Sphere/></Shape>
<Transform translation="3 0 0"><Shape><Appearance><Material diffuseColor="1 0 0" transparency="0.5"/></Appearance><Box/></Shape></Transform>`);

function setup(): { svg: SVGSVGElement; writer: SvgDomWriter; renderer: Renderer; scene: SceneState } {
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  document.body.appendChild(svg);
  const scene = new SceneState(parseXml(SCENE));
  return { svg, writer: new SvgDomWriter(svg), renderer: new Renderer(scene), scene };
}

describe('SvgDomWriter', () => {
  it('writes the same picture as the string writer', () => {
    const { svg, writer, renderer, scene } = setup();
    renderer.render(cameraFor(scene), 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    const fromString = new DOMParser().parseFromString(renderToString(parseXml(SCENE)), 'image/svg+xml');
    const pick = (root: ParentNode): string[] => [...root.querySelectorAll('polygon')]
      .filter((p) => p.getAttribute('display') !== 'none')
      .map((p) => `${p.getAttribute('points')}|${p.getAttribute('fill')}|${p.getAttribute('fill-opacity') ?? ''}`);
    expect(pick(svg)).toEqual(pick(fromString));
    expect(pick(svg).length).toBeGreaterThan(10);
  });

  it('re-renders in place: no element created for a frame no bigger than before, and unchanged frames write nothing', () => {
    const { svg, writer, renderer, scene } = setup();
    const camera = cameraFor(scene);
    renderer.render(camera, 512, 512);
    const first = writer.write(renderer.frame, 1, '#000000', '');
    expect(first).toBeGreaterThan(0);
    const elements = [...svg.querySelectorAll('polygon')];
    // the same frame again: nothing to write
    expect(writer.write(renderer.frame, 1, '#000000', '')).toBe(0);
    // a camera change: attributes change, the very same elements are reused
    orbit(camera, camera.centerOfRotation, 0.05, 0);
    renderer.render(camera, 512, 512);
    const poolBefore = writer.poolSize;
    const second = writer.write(renderer.frame, 1, '#000000', '');
    expect(second).toBeGreaterThan(0);
    const after = [...svg.querySelectorAll('polygon')];
    expect(after.slice(0, elements.length)).toEqual(elements.slice(0, after.length));
    if (renderer.frame.count <= poolBefore) expect(writer.poolSize).toBe(poolBefore);
  });

  it('hides spare elements when a frame has fewer polygons, and shows them again', () => {
    const { svg, writer, renderer, scene } = setup();
    const camera = cameraFor(scene);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    const full = renderer.frame.count;
    // look away from the scene: nothing drawn, everything hidden, nothing removed
    camera.position.set([0, 0, -10]);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    expect(renderer.frame.count).toBe(0);
    expect(svg.querySelectorAll('polygon').length).toBe(full);
    expect(svg.querySelectorAll('polygon[display="none"]').length).toBe(full);
    camera.position.set([0, 0, 10]);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    expect(svg.querySelectorAll('polygon:not([display])').length).toBe(full);
  });
});
