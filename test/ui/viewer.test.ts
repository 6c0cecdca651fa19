// @vitest-environment jsdom
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Viewer } from '../../src/ui/viewer.js';
import { X3DParseError } from '../../src/x3d/parse.js';
import { liveElements, livePolygons } from '../helpers/svg.js';

const seed = readFileSync('scenes/seed.x3d', 'utf8');

function viewer(): Viewer {
  const host = document.createElement('div');
  document.body.appendChild(host);
  return new Viewer(host, { width: 400, height: 300 });
}

/** What is on screen: the visible polygons in paint order (hidden pool elements left out). */
const picture = (v: Viewer): string => livePolygons(v.svg).map((p) => `${p.points} ${p.fill}`).join('\n');

describe('Viewer', () => {
  it('loads a scene into a live <svg> with the WorldInfo title', () => {
    const v = viewer();
    const scene = v.load(seed, { file: 'seed.x3d' });
    expect(scene.warnings).toEqual([]);
    expect(v.svg.getAttribute('viewBox')).toBe('0 0 400 300');
    expect(v.svg.querySelector('title')?.textContent).toBe('Sphere, cone, box and cylinder');
    expect(v.stats?.drawn).toBeGreaterThan(50);
    expect(v.stats?.drawn).toBe(livePolygons(v.svg).length);
    expect(v.stats?.elements).toBe(liveElements(v.svg).length);
    expect(v.stats!.elements).toBeGreaterThan(0);
  });

  it('keeps the last good picture when a new scene fails to load', () => {
    const v = viewer();
    v.load(seed);
    const before = picture(v);
    expect(() => v.load('<X3D><Scene><Shape></X3D>', { file: 'broken.x3d' })).toThrow(X3DParseError);
    expect(picture(v)).toBe(before);
    expect(v.render()).toBe(false); // still the old scene, nothing changed
  });

  it('re-renders on camera moves and writes nothing when nothing moved', () => {
    const v = viewer();
    v.load(seed);
    const before = picture(v);
    v.orbit(0.3, 0.1);
    expect(v.render()).toBe(true);
    expect(picture(v)).not.toBe(before);
    expect(v.stats?.attributesWritten).toBeGreaterThan(0);
    // the seed's shiny sphere was seen from elsewhere the frame before: drawn unrefined, then refined once
    expect(v.stats?.refinementsHeld).toBe(1);
    expect(v.render()).toBe(true);
    expect(v.stats?.refinementsHeld).toBe(0);
    expect(v.render()).toBe(false);
  });

  it('goes to the fixed views and back to the Viewpoint on reset', () => {
    const v = viewer();
    v.load(seed);
    const start = picture(v);
    v.view('top', { animate: false });
    v.render();
    const top = picture(v);
    expect(top).not.toBe(start);
    // the camera sits above the centre at the same distance, looking down
    expect(v.camera.position[1]).toBeCloseTo(Math.hypot(0, 1, 14), 9);
    v.view('reset', { animate: false });
    v.render();
    expect(picture(v)).toBe(start);
  });

  it('resets to the Viewpoint it was loaded with', () => {
    const v = viewer();
    v.load(`<X3D><Scene><Viewpoint position="0 0 10"/><Viewpoint description="side" position="10 0 0" orientation="0 1 0 1.5708"/>
      <Shape><Box/></Shape></Scene></X3D>`, { viewpoint: 'side' });
    const start = [...v.camera.position];
    v.orbit(1, 0.5);
    v.view('reset', { animate: false });
    expect([...v.camera.position]).toEqual(start);
    expect(start[0]).toBe(10);
  });

  it('orbits when dragged', () => {
    const v = viewer();
    v.load(seed);
    const before = picture(v);
    const fire = (type: string, x: number): void => {
      const e = new MouseEvent(type, { clientX: x, clientY: 100, bubbles: true }) as unknown as PointerEvent;
      Object.defineProperty(e, 'pointerId', { value: 1 });
      v.svg.dispatchEvent(e);
    };
    fire('pointerdown', 100);
    fire('pointermove', 160);
    fire('pointerup', 160);
    v.render();
    expect(picture(v)).not.toBe(before);
  });
});

describe('Viewer in the regions and pen-and-ink styles', () => {
  const styled = (style: 'regions' | 'pen-and-ink'): Viewer => {
    const host = document.createElement('div');
    document.body.appendChild(host);
    return new Viewer(host, { width: 320, height: 240, style, adaptive: false });
  };

  it('draws the same document as renderToString, in paths on white', async () => {
    const { renderToString } = await import('../../src/render-to-string.js');
    for (const style of ['regions', 'pen-and-ink'] as const) {
      const v = styled(style);
      v.load(seed);
      await v.styleReady;
      const paths = [...v.svg.querySelectorAll('g > path')].map((p) => p.getAttribute('d')).filter((d) => d);
      const expected = [...renderToString(seed, { style, width: 320, height: 240 }).matchAll(/<path d="([^"]*)"/g)].map((m) => m[1]);
      expect(paths).toEqual(expected);
      expect(v.svg.querySelector('rect')?.getAttribute('fill')).toBe('#ffffff');
      expect(v.styleStats?.regions).toBeGreaterThan(50);
      v.destroy();
    }
  });

  it('updates its paths in place on a camera move, and writes nothing when nothing moved', async () => {
    const v = styled('pen-and-ink');
    v.load(seed);
    await v.styleReady;
    const before = [...v.svg.querySelectorAll('g > path')];
    const d0 = before.map((p) => p.getAttribute('d'));
    v.orbit(0.3, 0);
    v.render();
    const after = [...v.svg.querySelectorAll('g > path')];
    expect(after.slice(0, before.length)).toEqual(before); // the same elements
    expect(after.map((p) => p.getAttribute('d'))).not.toEqual(d0);
    // a render with nothing changed touches no attribute
    const changes: MutationRecord[] = [];
    const watch = new MutationObserver((m) => changes.push(...m));
    watch.observe(v.svg, { attributes: true, subtree: true, childList: true });
    expect(v.render()).toBe(false);
    await new Promise((r) => setTimeout(r, 0));
    watch.disconnect();
    expect(changes).toEqual([]);
  });

  it('draws coarser strokes at a draft level and the full drawing after', async () => {
    const v = styled('pen-and-ink');
    v.load(seed);
    await v.styleReady;
    const full = v.styleStats!.strokes;
    const r = (v as unknown as { renderer: { setDraft(l: number): void } }).renderer;
    r.setDraft(1);
    v.orbit(0.01, 0);
    v.render();
    expect(v.styleStats!.strokes).toBeLessThan(full * 0.7);
    r.setDraft(0);
    v.orbit(-0.01, 0);
    v.render();
    expect(v.styleStats!.strokes).toBe(full);
  });

  it('draws nothing until the style code is here, then the frame it computed', async () => {
    const v = styled('regions');
    v.load(seed);
    expect(v.svg.querySelectorAll('g > path').length).toBe(0); // the code is still on its way
    await v.styleReady;
    expect(v.svg.querySelectorAll('g > path').length).toBeGreaterThan(10);
  });

  it('rejects an unknown style by name and leaves the page alone', () => {
    const host = document.createElement('div');
    expect(() => new Viewer(host, { style: 'sketch' as never })).toThrow(/style must be one of/);
    // several bad options: the first in the order size, precision, style, workers, pen, background, navigation
    expect(() => new Viewer(host, { worker: 'x' as never, pen: 5 as never })).toThrow(/worker must be true, false or 'auto'/);
    expect(() => new Viewer(host, { workers: 0, background: '??' })).toThrow(/workers must be a whole number/);
    expect(() => new Viewer(host, { style: 'sketch' as never, worker: 'x' as never })).toThrow(/style must be one of/);
    expect(() => new Viewer(host, { pen: 5 as never, navigation: 'SWIM' as never })).toThrow(/pen must be an object/);
    expect(host.children.length).toBe(0);
  });
});

describe('the element in a drawing style', () => {
  it('is ready once the styled picture is drawn, from source text and from an inline <X3D>', async () => {
    const { defineX3DSvg } = await import('../../src/element/define.js');
    defineX3DSvg();
    const el = document.createElement('x3d-svg') as HTMLElement & { source: string | null; ready: Promise<void> };
    el.setAttribute('drawing', 'regions');
    el.setAttribute('width', '200');
    el.setAttribute('height', '150');
    document.body.append(el);
    el.source = seed;
    await el.ready;
    expect(el.shadowRoot!.querySelectorAll('svg g > path').length).toBeGreaterThan(10);
    const inline = document.createElement('x3d-svg') as HTMLElement & { ready: Promise<void> };
    inline.setAttribute('drawing', 'pen-and-ink');
    inline.innerHTML = '<X3D><Scene><Viewpoint position="0 0 6"></Viewpoint><Shape><Appearance><Material></Material></Appearance><Sphere></Sphere></Shape></Scene></X3D>';
    document.body.append(inline);
    await inline.ready;
    expect(inline.shadowRoot!.querySelectorAll('svg g > path').length).toBeGreaterThan(1);
  });
});

describe('Viewer: Anchor links', () => {
  const scene = `<X3D><Scene><Viewpoint description="Near" position="0 0 8"/><Viewpoint DEF="far" description="Far" position="0 0 30"/>
    <Anchor url='"javascript:alert(1)" "sub/next.html"' parameter='"target=_blank"'><Shape><Box size="4 4 4"/></Shape></Anchor>
    <Anchor url='"#far"'><Transform translation="5 0 -5"><Shape><Sphere/></Shape></Transform></Anchor></Scene></X3D>`;

  it('follows a shape\'s link on a click: a url, relative to the file, in the window its target names; a #Viewpoint binds it', () => {
    const host = document.createElement('div');
    document.body.appendChild(host);
    const v = new Viewer(host, { width: 400, height: 300, adaptive: false });
    v.load(scene, { file: 'https://example.org/worlds/scene.x3d' });
    const opened: unknown[][] = [];
    const win = v.svg.ownerDocument.defaultView!;
    const open = win.open;
    win.open = ((...args: unknown[]) => { opened.push(args); return null; }) as typeof win.open;
    try {
      const follow = (x: number, y: number): boolean => (v as unknown as { follow(x: number, y: number): boolean }).follow(x, y);
      expect(follow(200, 150)).toBe(true); // the box, in the middle
      expect(opened).toEqual([['https://example.org/worlds/sub/next.html', '_blank', 'noopener']]);
      expect(follow(5, 5)).toBe(false); // nothing there: the mode's click
      expect(v.viewpoint).toBe(0);
      const sphere = v.scene!.shapes[1]!;
      expect(sphere.anchor?.url).toEqual(['#far']);
      // the sphere, right of the box (its centre 5 to the right at depth 13: about 139 px right of the middle): bind 'far'
      expect(follow(339, 150)).toBe(true);
      expect(v.viewpoint).toBe(1);
      expect(opened).toHaveLength(1);
    } finally {
      win.open = open;
      v.destroy();
    }
  });

  it('shows the link cursor over a linked shape, and not over the rest', async () => {
    const host = document.createElement('div');
    document.body.appendChild(host);
    const v = new Viewer(host, { width: 400, height: 300, adaptive: false });
    v.load(scene);
    // jsdom lays nothing out: client coordinates are picture pixels
    v.svg.getBoundingClientRect = () => ({ left: 0, top: 0, width: 400, height: 300, right: 400, bottom: 300, x: 0, y: 0, toJSON() {} });
    const hover = async (x: number, y: number): Promise<string> => {
      v.svg.dispatchEvent(new MouseEvent('pointermove', { clientX: x, clientY: y, bubbles: true }));
      await new Promise((r) => setTimeout(r, 40)); // the look-up waits for the next frame
      return v.svg.style.cursor;
    };
    expect(await hover(200, 150)).toBe('pointer'); // the box
    expect(await hover(5, 5)).toBe(''); // nothing
    expect(await hover(339, 150)).toBe('pointer'); // the sphere's #far link
    v.destroy();
    expect(v.svg.style.cursor).toBe('');
  });
});
