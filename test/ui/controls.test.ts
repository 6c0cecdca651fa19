// @vitest-environment jsdom
// The Viewer's navigation modes and input handling, with synthetic events.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Frame } from '../../src/pipeline/frame.js';
import { AdaptiveQuality, SLOW_MS, STALL_MS } from '../../src/ui/adaptive.js';
import { pickShape } from '../../src/ui/pick.js';
import { Camera } from '../../src/scene/camera.js';
import type { NavigationHost } from '../../src/ui/controls.js';
import { walkMode } from '../../src/ui/travel.js';
import { Viewer } from '../../src/ui/viewer.js';

const seed = readFileSync('scenes/seed.x3d', 'utf8');

/** A scene with the given NavigationInfo attributes; transitions off unless asked for. */
const scene = (nav: string): string => `<X3D><Scene>
  <NavigationInfo transitionType='"TELEPORT"' ${nav}/>
  <Viewpoint description="front" position="0 0 10"/>
  <Viewpoint description="side" position="10 0 0" orientation="0 1 0 1.5708"/>
  <Transform translation="-2 0 0"><Shape><Box/></Shape></Transform>
  <Transform translation="2 0 0"><Shape><Sphere/></Shape></Transform>
</Scene></X3D>`;

function viewer(text: string, options = {}): Viewer {
  const host = document.createElement('div');
  document.body.appendChild(host);
  const v = new Viewer(host, { width: 400, height: 300, ...options });
  v.load(text);
  return v;
}

function pointer(v: Viewer, type: string, x: number, y: number, id = 1, button = 0): void {
  const e = new MouseEvent(type, { clientX: x, clientY: y, button, bubbles: true }) as unknown as PointerEvent;
  Object.defineProperty(e, 'pointerId', { value: id });
  v.svg.dispatchEvent(e);
}

function key(v: Viewer, type: 'keydown' | 'keyup', k: string, shift = false): void {
  v.svg.dispatchEvent(new KeyboardEvent(type, { key: k, shiftKey: shift, bubbles: true }));
}

const position = (v: Viewer): number[] => [...v.camera.position];
const sleep = (ms: number): Promise<void> => new Promise((r) => setTimeout(r, ms));
/** Waits until `cond` holds (checked every frame or so), failing after two seconds. */
async function until(cond: () => boolean): Promise<void> {
  for (const t0 = Date.now(); !cond(); await sleep(16)) {
    if (Date.now() - t0 > 2000) throw new Error('timed out waiting');
  }
}

describe('navigation modes', () => {
  it('follow NavigationInfo type: the first listed mode, and every mode with ANY', () => {
    expect(viewer(seed).modes).toEqual(['EXAMINE', 'WALK', 'FLY', 'LOOKAT', 'NONE']); // default "EXAMINE" "ANY"
    const walk = viewer(scene(`type='"WALK"'`));
    expect(walk.mode).toBe('WALK');
    expect(walk.modes).toEqual(['WALK']);
    const two = viewer(scene(`type='"LOOKAT" "EXAMINE"'`));
    expect(two.mode).toBe('LOOKAT');
    expect(two.modes).toEqual(['EXAMINE', 'LOOKAT']);
    expect(viewer(scene(`type='"NONE"'`)).mode).toBe('NONE');
    expect(viewer(scene(`type='"WALK"'`), { navigation: 'FLY' }).mode).toBe('FLY');
    expect(() => viewer(seed, { navigation: 'SWIM' })).toThrow(/navigation must be one of EXAMINE, WALK, FLY, LOOKAT, NONE/);
  });

  it('NONE ignores drags, the wheel and arrow keys', () => {
    const v = viewer(scene(`type='"NONE"'`));
    const p0 = position(v);
    pointer(v, 'pointerdown', 100, 100);
    pointer(v, 'pointermove', 200, 150);
    pointer(v, 'pointerup', 200, 150);
    v.svg.dispatchEvent(new WheelEvent('wheel', { deltaY: 300, bubbles: true, cancelable: true }));
    key(v, 'keydown', 'ArrowLeft');
    expect(position(v)).toEqual(p0);
  });
});

describe('EXAMINE input', () => {
  it('pans with the right button: the view direction stays, the camera and centre slide', () => {
    const v = viewer(scene(''));
    const q = [...v.camera.orientation];
    pointer(v, 'pointerdown', 100, 100, 1, 2);
    pointer(v, 'pointermove', 150, 100, 1, 2);
    pointer(v, 'pointerup', 150, 100, 1, 2);
    expect([...v.camera.orientation]).toEqual(q);
    expect(v.camera.position[0]).toBeLessThan(-0.5); // dragged right: the scene follows, the camera goes left
    expect(v.camera.centerOfRotation[0]).toBeCloseTo(v.camera.position[0]!, 12);
  });

  it('pans with Shift held, too', () => {
    const v = viewer(scene(''));
    const q = [...v.camera.orientation];
    const e = (type: string, x: number): void => {
      const ev = new MouseEvent(type, { clientX: x, clientY: 100, shiftKey: true, bubbles: true }) as unknown as PointerEvent;
      Object.defineProperty(ev, 'pointerId', { value: 1 });
      v.svg.dispatchEvent(ev);
    };
    e('pointerdown', 100);
    e('pointermove', 150);
    e('pointerup', 150);
    expect([...v.camera.orientation]).toEqual(q);
    expect(v.camera.position[0]).toBeLessThan(-0.5);
  });

  it('forgets a pointer whose capture was lost, so the next touch orbits instead of pinching', () => {
    const v = viewer(scene(''));
    const d = (): number => Math.hypot(...v.camera.position.map((p, i) => p - v.camera.centerOfRotation[i]!));
    const d0 = d();
    pointer(v, 'pointerdown', 100, 100, 1);
    pointer(v, 'lostpointercapture', 100, 100, 1); // no pointerup ever comes
    pointer(v, 'pointerdown', 100, 100, 2);
    pointer(v, 'pointermove', 200, 100, 2);
    pointer(v, 'pointerup', 200, 100, 2);
    expect(d()).toBeCloseTo(d0, 9); // an orbit keeps the distance; a pinch would not
    expect(v.camera.position[0]).not.toBeCloseTo(0, 3);
  });

  it('leaves the wheel, touch scrolling and Ctrl shortcuts to the page where it does not use them', () => {
    const wheel = (v: Viewer, deltaY: number, deltaX = 0): boolean => {
      const e = new WheelEvent('wheel', { deltaY, deltaX, bubbles: true, cancelable: true });
      v.svg.dispatchEvent(e);
      return e.defaultPrevented;
    };
    const examineV = viewer(scene(''));
    expect(wheel(examineV, 100)).toBe(true);
    expect(wheel(examineV, 0, 100)).toBe(false); // a sideways swipe scrolls the page
    expect(examineV.svg.style.touchAction).toBe('none');
    const noneV = viewer(scene(`type='"NONE"'`));
    expect(wheel(noneV, 100)).toBe(false);
    expect(noneV.svg.style.touchAction).toBe('');
    const p0 = position(examineV);
    const ctrlA = new KeyboardEvent('keydown', { key: 'a', ctrlKey: true, bubbles: true, cancelable: true });
    examineV.svg.dispatchEvent(ctrlA);
    expect(ctrlA.defaultPrevented).toBe(false);
    expect(position(examineV)).toEqual(p0);
  });

  it('destroy() takes off what the viewer put on a caller\'s <svg>', () => {
    const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    document.body.append(svg);
    const v = new Viewer(svg, { width: 100, height: 100 });
    v.load(seed);
    expect(svg.getAttribute('tabindex')).toBe('0');
    v.destroy();
    expect(svg.getAttribute('style') ?? '').toBe('');
    expect(['role', 'tabindex', 'aria-label', 'aria-roledescription'].some((a) => svg.hasAttribute(a))).toBe(false);
    expect(svg.childElementCount).toBe(0);
  });

  it('destroy() removes the <svg> the viewer made in its element, so a new viewer there is the only picture', () => {
    const host = document.createElement('div');
    document.body.append(host);
    const a = new Viewer(host, { width: 100, height: 100 });
    a.load(seed);
    expect(host.querySelectorAll('svg')).toHaveLength(1);
    a.destroy();
    expect(host.childElementCount).toBe(0);
    const b = new Viewer(host, { width: 100, height: 100 });
    b.load(seed);
    expect([...host.children]).toEqual([b.svg]);
    b.destroy();
    host.remove();
  });

  it('a move to where the camera already is does not start a transition', () => {
    const v = viewer(seed); // LINEAR, 1 s transitions
    v.view('reset');
    expect(v.transitioning).toBe(false);
    v.view('top');
    expect(v.transitioning).toBe(true);
  });

  it('zooms when two pointers spread apart, and not when they hold still', () => {
    const v = viewer(scene(''));
    const d = (): number => Math.hypot(...v.camera.position.map((p, i) => p - v.camera.centerOfRotation[i]!));
    const d0 = d();
    pointer(v, 'pointerdown', 150, 150, 1);
    pointer(v, 'pointerdown', 250, 150, 2);
    pointer(v, 'pointermove', 250, 150, 2);
    expect(d()).toBeCloseTo(d0, 12);
    pointer(v, 'pointermove', 350, 150, 2); // twice as far apart
    pointer(v, 'pointerup', 350, 150, 2);
    pointer(v, 'pointerup', 150, 150, 1);
    expect(d()).toBeLessThan(d0 * 0.75);
  });

  it('turns on arrow keys, zooms on + and −, and Home, Page Down and A move between views', () => {
    const v = viewer(scene(''));
    const p0 = position(v);
    key(v, 'keydown', 'ArrowLeft');
    expect(position(v)).not.toEqual(p0);
    key(v, 'keydown', 'Home');
    expect(position(v)).toEqual(p0);
    key(v, 'keydown', '+');
    expect(v.camera.position[2]).toBeCloseTo(9, 12);
    key(v, 'keydown', 'PageDown');
    expect(v.viewpoint).toBe(1);
    expect(v.camera.position[0]).toBeCloseTo(10, 9);
    key(v, 'keydown', 'PageDown'); // wraps round
    expect(v.viewpoint).toBe(0);
    key(v, 'keydown', 'a');
    const b = v.scene!.bounds();
    expect([...v.camera.centerOfRotation]).toEqual([b[0], b[1], b[2]]);
  });
});

describe('travelling modes', () => {
  it('WALK: a held arrow key walks ahead at NavigationInfo speed per second, on the level, until let go', () => {
    const camera = new Camera();
    camera.position.set([0, 1.6, 10]);
    let moves = 0;
    const host: NavigationHost = {
      camera, width: 400, height: 300, speed: 5,
      moved: () => { moves++; }, pick: () => null, travelTo: () => {},
    };
    const walk = walkMode(host);
    expect(walk.key('ArrowUp', true, false)).toBe(true);
    expect(walk.key('ArrowUp', true, false)).toBe(true); // a key repeat changes nothing
    expect(walk.tick(0.25)).toBe(true);
    expect(walk.tick(0.25)).toBe(true);
    expect(camera.position[2]).toBeCloseTo(10 - 5 * 0.5, 12);
    expect(camera.position[1]).toBe(1.6);
    expect(walk.key('ArrowUp', false, false)).toBe(true);
    expect(walk.tick(0.25)).toBe(false); // nothing held: the motion loop stops
    expect(camera.position[2]).toBeCloseTo(7.5, 12);
    expect(moves).toBe(2);
  });

  it('WALK: held keys move through the viewer\'s own loop', async () => {
    const v = viewer(scene(`type='"WALK"' speed="5"`));
    await v.setMode('WALK');
    const z0 = v.camera.position[2]!;
    key(v, 'keydown', 'ArrowUp');
    await until(() => v.camera.position[2]! < z0 - 0.1);
    key(v, 'keyup', 'ArrowUp');
    const z1 = v.camera.position[2]!;
    await sleep(60);
    expect(v.camera.position[2]).toBe(z1); // stopped on key up
  });

  it('WALK: lifting one of two fingers carries on walking with the other', async () => {
    const v = viewer(scene(`type='"WALK"' speed="5"`));
    await v.setMode('WALK');
    pointer(v, 'pointerdown', 200, 150, 1);
    pointer(v, 'pointerdown', 260, 150, 2);
    pointer(v, 'pointerup', 260, 150, 2);
    const z0 = v.camera.position[2]!;
    pointer(v, 'pointermove', 200, 60, 1); // up: walk ahead
    await until(() => v.camera.position[2]! < z0 - 0.1);
    pointer(v, 'pointerup', 200, 60, 1);
  });

  it('LOOKAT: clicking an object turns to it and brings it close', async () => {
    const v = viewer(scene(`type='"LOOKAT"'`));
    await v.setMode('LOOKAT');
    v.render();
    // the sphere at x = 2 is right of the middle of the picture
    const frame = (v as unknown as { renderer: { frame: Frame } }).renderer.frame;
    const x = 200 + 2 * (150 / Math.tan(0.785398 / 2)) / 10;
    const sphere = v.scene!.shapes.findIndex((s) => s.geometry.nodeType === 'Sphere');
    expect(pickShape(frame, x, 150)).toBe(sphere);
    pointer(v, 'pointerdown', x, 150);
    pointer(v, 'pointerup', x, 150);
    const f = new Float64Array(3);
    v.camera.forward(f);
    const to = [2 - v.camera.position[0]!, -v.camera.position[1]!, -v.camera.position[2]!];
    const len = Math.hypot(...to);
    expect((f[0]! * to[0]! + f[1]! * to[1]! + f[2]! * to[2]!) / len).toBeCloseTo(1, 9);
    expect(len).toBeLessThan(5);
    expect([...v.camera.centerOfRotation]).toEqual([2, 0, 0]);
  });
});

describe('picking', () => {
  it('finds the front-most shape under a point, and nothing on the background', () => {
    const v = viewer(`<X3D><Scene><Viewpoint position="0 0 10"/>
      <Shape><Box size="4 4 0.1"/></Shape>
      <Transform translation="0 0 1"><Shape><Sphere radius="0.5"/></Shape></Transform></Scene></X3D>`);
    v.render();
    const frame = (v as unknown as { renderer: { frame: Frame } }).renderer.frame;
    expect(pickShape(frame, 200, 150)).toBe(1); // the sphere, in front of the box
    expect(pickShape(frame, 200 + 60, 150)).toBe(0); // the box beside it
    expect(pickShape(frame, 5, 5)).toBe(-1);
  });
});

describe('adaptive quality', () => {
  it('coarsens after two frames that missed 30 frames per second, two levels after a very slow one', () => {
    const a = new AdaptiveQuality(3);
    expect(a.begin()).toBe(0);
    expect(a.frame(16)).toBe(0);
    expect(a.frame(33)).toBe(0); // a 30 frames-per-second frame is on time
    expect(a.frame(SLOW_MS + 10)).toBe(0); // one slow frame is forgiven
    expect(a.frame(16)).toBe(0);
    expect(a.frame(SLOW_MS + 10)).toBe(0);
    expect(a.frame(SLOW_MS + 10)).toBe(1); // two in a row are not
    expect(a.frame(200)).toBe(3);
    expect(a.frame(300)).toBe(3); // no coarser level
    const b = new AdaptiveQuality(3);
    b.begin();
    expect(b.frame(STALL_MS + 500)).toBe(0); // one stall (a collection, a file loading) is forgiven
    expect(b.frame(16)).toBe(0);
    expect(b.frame(STALL_MS + 500)).toBe(0);
    expect(b.frame(STALL_MS + 500)).toBe(2); // a scene that slow, frame after frame, is not: two levels at once
    a.end();
    expect(a.begin()).toBe(3); // the next motion starts where this one ended
  });

  it('starts a scene\'s first motion at the level its first picture\'s cost suggests', () => {
    const a = new AdaptiveQuality(3);
    a.loaded(SLOW_MS / 2);
    expect(a.begin()).toBe(0);
    a.loaded(SLOW_MS * 2);
    expect(a.begin()).toBe(1);
    a.loaded(SLOW_MS * 5);
    expect(a.begin()).toBe(2);
    a.loaded(SLOW_MS * 20);
    expect(a.begin()).toBe(3);
    const two = new AdaptiveQuality(2);
    two.loaded(SLOW_MS * 20);
    expect(two.begin()).toBe(2); // no coarser level than it has
  });

  it('starts the next motion a level finer after a motion of quick frames', () => {
    const a = new AdaptiveQuality(3);
    a.begin();
    a.frame(60);
    a.frame(60);
    a.end();
    expect(a.begin()).toBe(1);
    for (let i = 0; i < 5; i++) a.frame(10);
    a.end();
    expect(a.begin()).toBe(0);
  });

  it('draft levels shade flat and then use fewer polygons; level 0 draws as before', () => {
    const v = viewer(seed, { adaptive: false });
    v.render();
    const full = v.svg.innerHTML, polygons = v.stats!.polygonsIn;
    expect(v.stats!.gradients).toBeGreaterThan(0);
    const r = (v as unknown as { renderer: { setDraft(l: number): void } }).renderer;
    r.setDraft(1);
    v.render();
    expect(v.stats!.gradients).toBe(0);
    expect(v.quality).toBe(1);
    r.setDraft(3);
    v.render();
    expect(v.stats!.polygonsIn).toBeLessThan(polygons / 2);
    r.setDraft(0);
    v.render();
    expect(v.stats!.polygonsIn).toBe(polygons);
    expect(v.svg.innerHTML).toBe(full);
  });
});

describe('errors between calls', () => {
  it('go to onError, not into the page: a failing frame and a failing input handler', async () => {
    const errors: string[] = [];
    const v = viewer(seed, { onError: (e: Error) => errors.push(e.message) });
    const internals = v as unknown as { renderer: { render(): boolean }; handler: { drag(): void } };
    internals.renderer.render = () => { throw new Error('frame failed'); };
    v.requestRender();
    await sleep(50);
    internals.handler.drag = () => { throw new Error('drag failed'); };
    pointer(v, 'pointerdown', 100, 100);
    pointer(v, 'pointermove', 160, 100);
    pointer(v, 'pointerup', 160, 100);
    expect(errors).toEqual(['frame failed', 'drag failed']);
  });
});
