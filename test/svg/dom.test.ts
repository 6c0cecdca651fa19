// @vitest-environment jsdom
import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderToString } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { SvgDomWriter } from '../../src/svg/dom.js';
import { orbit } from '../../src/ui/navigate.js';
import { parseXml, x3d } from '../helpers/parse.js';
import { liveElements, livePolygons, poolElements } from '../helpers/svg.js';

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
    // a gradient fill compares by what it paints: its vector and stop colours
    const paint = (root: Element | Document, fill: string): string => {
      const id = /^url\(#(.+)\)$/.exec(fill)?.[1];
      if (!id) return fill;
      const g = root.querySelector(`linearGradient[id="${id}"]`)!;
      const stops = [...g.querySelectorAll('stop')].map((s) => `${s.getAttribute('offset')}:${s.getAttribute('stop-color')}`);
      return ['x1', 'y1', 'x2', 'y2'].map((a) => g.getAttribute(a)).join(',') + g.getAttribute('gradientUnits') + stops.join(',');
    };
    // the same polygons with the same paints (the order where it matters is pipeline/batch.ts's to keep: test/pipeline/batch.test.ts)
    // (the string writer too draws a run of one group's polygons of one plain fill as one path)
    const pick = (root: Element | Document): string[] => livePolygons(root).map((p) => `${p.points}|${paint(root, p.fill)}|${p.opacity}`).sort();
    expect(pick(svg)).toEqual(pick(fromString));
    expect(liveElements(svg)).toHaveLength(writer.elements);
    // flat-shaded, polygons of one fill share a path: fewer elements than polygons, the same polygons
    const flat = new SvgDomWriter(document.createElementNS('http://www.w3.org/2000/svg', 'svg'));
    const flatRenderer = new Renderer(scene, { shading: 'flat', seamOverlap: 0 });
    flatRenderer.render(cameraFor(scene), 512, 512);
    flat.write(flatRenderer.frame, 1, '#000000', '');
    expect(flat.elements * 3).toBeLessThan(flatRenderer.frame.count);
    const flatString = new DOMParser().parseFromString(renderToString(parseXml(SCENE), { shading: 'flat', seamOverlap: 0 }), 'image/svg+xml');
    expect(pick(flat.svg)).toEqual(pick(flatString));
    expect(pick(svg).length).toBeGreaterThan(10);
    // both kinds of fill are there, and every gradient a polygon names exists
    expect(pick(svg).some((p) => p.includes('userSpaceOnUse'))).toBe(true);
    expect(pick(svg).some((p) => /\|#[0-9a-f]{6}\|/.test(p))).toBe(true);
  });

  it('re-renders in place: no element created for a frame no bigger than before, and unchanged frames write nothing', () => {
    const { svg, writer, renderer, scene } = setup();
    const camera = cameraFor(scene);
    renderer.render(camera, 512, 512);
    const first = writer.write(renderer.frame, 1, '#000000', '');
    expect(first).toBeGreaterThan(0);
    const elements = poolElements(svg);
    const gradients = [...svg.querySelectorAll('linearGradient')];
    expect(gradients.length).toBeGreaterThan(10);
    // the same frame again: nothing to write
    expect(writer.write(renderer.frame, 1, '#000000', '')).toBe(0);
    // a camera change: attributes change, the very same elements are reused
    orbit(camera, camera.centerOfRotation, 0.05, 0);
    renderer.render(camera, 512, 512);
    const poolBefore = writer.poolSize;
    const second = writer.write(renderer.frame, 1, '#000000', '');
    expect(second).toBeGreaterThan(0);
    const after = poolElements(svg);
    // a slot keeps its element while its batch stays one polygon (a <polygon>) or several (a <path>)
    let kept = 0;
    for (let i = 0; i < elements.length; i++) {
      if (after[i]!.localName === elements[i]!.localName) { expect(after[i]).toBe(elements[i]); kept++; }
    }
    expect(kept).toBeGreaterThan(elements.length * 0.9);
    expect(writer.poolSize).toBe(Math.max(poolBefore, writer.elements));
    expect(after).toHaveLength(writer.poolSize);
    // gradients too: the same elements, at most one per slot, ids unique to this writer
    const gradientsAfter = [...svg.querySelectorAll('linearGradient')];
    for (let i = 0; i < gradients.length; i++) expect(gradientsAfter[i]).toBe(gradients[i]);
    expect(gradientsAfter.length).toBeLessThanOrEqual(writer.poolSize);
    const other = new SvgDomWriter(document.createElementNS('http://www.w3.org/2000/svg', 'svg'));
    expect(other.idPrefix).not.toBe(writer.idPrefix);
  });

  for (const shading of ['flat', 'gouraud'] as const) {
    it(`writes only the attributes that changed when one shape changes colour (${shading})`, () => {
      const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
      // the sphere that changes is nearer, so drawn after the other; of another colour, so their polygons share no batch
      const scene = new SceneState(parseXml(x3d(`<Transform DEF="left" translation="-2 0 0.5"><Shape><Appearance><Material DEF="paint"/></Appearance><Sphere/></Shape></Transform>
        <Transform translation="2 0 0"><Shape><Appearance><Material diffuseColor="0.2 0.4 1"/></Appearance><Sphere/></Shape></Transform>`)));
      const writer = new SvgDomWriter(svg), renderer = new Renderer(scene, { shading }), camera = cameraFor(scene);
      renderer.render(camera, 512, 512);
      writer.write(renderer.frame, 1, '#000000', '');
      // every attribute of every element, by element and name
      const snapshot = (): Map<string, string> => {
        const out = new Map<string, string>();
        [...svg.querySelectorAll('*')].forEach((e, i) => { for (const a of e.attributes) out.set(`${i} ${e.tagName} ${a.name}`, a.value); });
        return out;
      };
      const corners = (p: Element): string => p.getAttribute(p.localName === 'polygon' ? 'points' : 'd')!;
      const onRight = (): Element[] => liveElements(svg)
        .filter((p) => corners(p).replace(/^M/, '').split(/M/).every((sub) => Number(sub.split(',')[0]) > 256));
      const right = onRight();
      expect(right.length).toBeGreaterThan(3);
      const rightBefore = right.map((p) => `${corners(p)} ${p.getAttribute('fill')}`);
      const before = snapshot();
      // repaint the left sphere: same polygons in the same order, only colours change
      const paint = scene.shapes[0]!.shape.appearance!.material!;
      scene.setField(paint, 'diffuseColor', '1 0 0');
      renderer.render(camera, 512, 512);
      const written = writer.write(renderer.frame, 1, '#000000', '');
      const after = snapshot();
      let changed = 0;
      for (const [k, v] of after) if (before.get(k) !== v) changed++;
      for (const k of before.keys()) if (!after.has(k)) changed++;
      // each write changed an attribute, and only the left sphere's changed
      expect(written).toBeGreaterThan(0);
      expect(written).toBe(changed);
      expect(right.map((p) => `${corners(p)} ${p.getAttribute('fill')}`)).toEqual(rightBefore);
      expect(onRight()).toEqual(right);
    });
  }

  it('swaps a slot between <polygon> and <path> as its batch goes from one polygon to several, the picture right each time', () => {
    const { svg, writer, scene } = setup();
    const camera = cameraFor(scene);
    const flat = new Renderer(scene, { shading: 'flat', seamOverlap: 0 }), smooth = new Renderer(scene);
    const picture = (root: ParentNode): string[] => livePolygons(root).map((p) => `${p.points}|${p.fill.startsWith('url(') ? 'gradient' : p.fill}|${p.opacity}`).sort();
    const expected = (options: object): string[] => picture(new DOMParser().parseFromString(renderToString(scene, options), 'image/svg+xml'));
    const kinds = new Set<string>();
    for (let round = 0; round < 3; round++) {
      for (const [renderer, options] of [[flat, { shading: 'flat', seamOverlap: 0 }], [smooth, {}]] as const) {
        renderer.render(camera, 512, 512);
        writer.write(renderer.frame, 1, '#000000', '');
        expect(picture(svg)).toEqual(expected(options));
        for (const el of liveElements(svg)) kinds.add(el.localName);
        // a polygon never carries a path's corners, nor a path a polygon's
        for (const el of liveElements(svg)) expect(el.hasAttribute(el.localName === 'polygon' ? 'points' : 'd')).toBe(true);
      }
    }
    expect([...kinds].sort()).toEqual(['path', 'polygon']);
    expect(poolElements(svg)).toHaveLength(writer.poolSize);
  });

  it('hides spare elements when a frame has fewer polygons, and shows them again', () => {
    const { svg, writer, renderer, scene } = setup();
    const camera = cameraFor(scene);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    const full = writer.elements;
    // look away from the scene: nothing drawn, everything hidden, nothing removed
    camera.position.set([0, 0, -10]);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    expect(renderer.frame.count).toBe(0);
    expect(writer.elements).toBe(0);
    expect(poolElements(svg).length).toBe(full);
    expect(poolElements(svg).filter((e) => e.getAttribute('display') === 'none').length).toBe(full);
    camera.position.set([0, 0, 10]);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    expect(liveElements(svg).length).toBe(full);
  });
});

describe('gradient ids and precision', () => {
  it('gives two pictures different gradient ids, the same picture the same text, and checks a given prefix', () => {
    // (pictures whose gradients are all the same may share ids: they define them alike)
    const a = renderToString(parseXml(SCENE)), b = renderToString(parseXml(SCENE.replace('<Sphere/>', '<Sphere radius="0.9"/>')));
    const ids = (svg: string): string[] => [...svg.matchAll(/<linearGradient id="([^"]+)"/g)].map((m) => m[1]!);
    expect(ids(a).length).toBeGreaterThan(10);
    expect(ids(a).filter((id) => ids(b).includes(id))).toEqual([]);
    expect(renderToString(parseXml(SCENE))).toBe(a);
    expect(renderToString(parseXml(SCENE), { idPrefix: 'left-' })).toMatch(/id="left-\d+"/);
    expect(() => renderToString(parseXml(SCENE), { idPrefix: 'a"><script>' })).toThrow(/idPrefix must start with a letter/);
  });

  it('rewrites every gradient coordinate when the precision changes (regression: equal keys at another scale were skipped)', () => {
    const { svg, writer, renderer, scene } = setup();
    renderer.render(cameraFor(scene), 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    writer.write(renderer.frame, 2, '#000000', '');
    const fromString = new DOMParser().parseFromString(renderToString(parseXml(SCENE), { precision: 2 }), 'image/svg+xml');
    const coords = (root: ParentNode): string[] => [...root.querySelectorAll('linearGradient')]
      .map((g) => ['x1', 'y1', 'x2', 'y2'].map((a) => g.getAttribute(a)).join(' '));
    expect(coords(svg).slice(0, coords(fromString).length)).toEqual(coords(fromString));
  });
});

describe('hatch patterns in place', () => {
  const HATCHED = x3d(`<Transform translation="-1.5 0 0"><Shape><Appearance><Material/><FillProperties DEF="left" hatchStyle="3" hatchColor="1 0 0"/></Appearance><Sphere/></Shape></Transform>
<Transform translation="1.5 0 0"><Shape><Appearance><Material diffuseColor="0 0 1"/><FillProperties DEF="right" filled="false" hatchStyle="5"/></Appearance><Box/></Shape></Transform>`);
  const NS = 'http://www.w3.org/2000/svg';
  /** What a fill paints: a colour, a gradient's vector and stops, or a pattern's tile and lines. */
  const paint = (root: Element | Document, fill: string): string => {
    const id = /^url\(#(.+)\)$/.exec(fill)?.[1];
    if (!id) return fill;
    const el = root.querySelector(`[id="${id}"]`)!;
    const attrs = (e: Element, names: string[]): string => names.map((a) => `${a}=${e.getAttribute(a) ?? ''}`).join(' ');
    if (el.tagName === 'pattern') {
      return attrs(el, ['patternUnits', 'width', 'height', 'patternTransform']) + ' / ' + attrs(el.querySelector('path')!, ['d', 'fill', 'stroke', 'stroke-width']);
    }
    return attrs(el, ['x1', 'y1', 'x2', 'y2', 'gradientUnits']) + [...el.querySelectorAll('stop')].map((s) => attrs(s, ['offset', 'stop-color'])).join(',');
  };
  const picture = (root: Element | Document): string[] => livePolygons(root).map((p) => `${p.points}|${paint(root, p.fill)}|${p.opacity}`).sort();

  function setup(): { svg: SVGSVGElement; writer: SvgDomWriter; renderer: Renderer; scene: SceneState } {
    const svg = document.createElementNS(NS, 'svg');
    document.body.appendChild(svg);
    const scene = new SceneState(parseXml(HATCHED));
    return { svg, writer: new SvgDomWriter(svg), renderer: new Renderer(scene), scene };
  }

  it('writes the same picture as the string writer, patterns and all', () => {
    const { svg, writer, renderer, scene } = setup();
    renderer.render(cameraFor(scene), 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    const fromString = new DOMParser().parseFromString(renderToString(parseXml(HATCHED)), 'image/svg+xml');
    expect(picture(svg)).toEqual(picture(fromString));
    expect(picture(svg).filter((p) => p.includes('patternUnits=userSpaceOnUse') && p.includes(' / d=')).length).toBeGreaterThan(50);
    expect(svg.querySelectorAll('pattern')).toHaveLength(2);
    expect(svg.querySelector('pattern')!.id.startsWith(writer.idPrefix)).toBe(true);
  });

  it('updates its patterns in place, and removes and makes them as the hatching goes and comes', () => {
    const { svg, writer, renderer, scene } = setup();
    const camera = cameraFor(scene);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    const patterns = [...svg.querySelectorAll('pattern')];
    const polygons = poolElements(svg);
    const leftPattern = patterns.find((p) => p.querySelector('path')!.getAttribute('stroke') === '#ff0000')!;
    expect(leftPattern.getAttribute('patternTransform')).toBe('rotate(-45)');
    expect(writer.write(renderer.frame, 1, '#000000', '')).toBe(0);
    // a new style and colour: the same elements, three attributes (turn, lines, colour)
    const left = scene.shapes[0]!.shape.appearance!.fillProperties!, right = scene.shapes[1]!.shape.appearance!.fillProperties!;
    scene.setField(left, 'hatchStyle', 1);
    scene.setField(left, 'hatchColor', '0 1 0');
    renderer.render(camera, 512, 512);
    expect(writer.write(renderer.frame, 1, '#000000', '')).toBe(3);
    expect([...svg.querySelectorAll('pattern')]).toEqual(patterns);
    expect(leftPattern.hasAttribute('patternTransform')).toBe(false);
    expect(leftPattern.querySelector('path')!.getAttribute('stroke')).toBe('#00ff00');
    const fromString = (): Document => new DOMParser().parseFromString(renderToString(scene), 'image/svg+xml');
    expect(picture(svg)).toEqual(picture(fromString()));
    // no hatching: the patterns go, the path elements stay in the pool
    scene.setField(left, 'hatched', false);
    scene.setField(right, 'filled', true);
    scene.setField(right, 'hatched', false);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    expect(svg.querySelectorAll('pattern')).toHaveLength(0);
    expect(liveElements(svg).filter((e) => e.getAttribute('fill')!.includes(`${writer.idPrefix}h`))).toEqual([]);
    expect(picture(svg)).toEqual(picture(fromString()));
    // and back: made again under the same ids, reusing the path elements
    scene.setField(left, 'hatched', true);
    renderer.render(camera, 512, 512);
    writer.write(renderer.frame, 1, '#000000', '');
    expect([...svg.querySelectorAll('pattern')].map((p) => p.id)).toEqual([`${writer.idPrefix}h0`]);
    expect(picture(svg)).toEqual(picture(fromString()));
    const after = poolElements(svg);
    for (let i = 0; i < polygons.length; i++) if (after[i]!.localName === polygons[i]!.localName) expect(after[i]).toBe(polygons[i]);
    expect(after.length).toBe(writer.poolSize);
  });
});
