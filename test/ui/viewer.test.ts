// @vitest-environment jsdom
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Viewer } from '../../src/ui/viewer.js';
import { X3DParseError } from '../../src/x3d/parse.js';

const seed = readFileSync('scenes/seed.x3d', 'utf8');

function viewer(): Viewer {
  const host = document.createElement('div');
  document.body.appendChild(host);
  return new Viewer(host, { width: 400, height: 300 });
}

/** What is on screen: the visible polygons in order (hidden pool elements left out). */
const picture = (v: Viewer): string => [...v.svg.querySelectorAll('polygon:not([display])')]
  .map((p) => `${p.getAttribute('points')} ${p.getAttribute('fill')}`).join('\n');

describe('Viewer', () => {
  it('loads a scene into a live <svg> with the WorldInfo title', () => {
    const v = viewer();
    const scene = v.load(seed, { file: 'seed.x3d' });
    expect(scene.warnings).toEqual([]);
    expect(v.svg.getAttribute('viewBox')).toBe('0 0 400 300');
    expect(v.svg.querySelector('title')?.textContent).toBe('Sphere, cone, box and cylinder');
    expect(v.stats?.drawn).toBeGreaterThan(50);
    expect(v.stats?.drawn).toBe(v.svg.querySelectorAll('polygon:not([display])').length);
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
