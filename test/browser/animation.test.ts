// Animation in a page, in Debian's headless Chromium: a Viewer plays the
// scene's TimeSensors on load and pause() holds it still; a click on a
// shape under a TouchSensor steps a Switch (through a BooleanFilter and an
// IntegerSequencer) instead of starting navigation; a drag on a shape under
// a PlaneSensor moves it with the pointer; the element's toolbar has Play
// and Pause.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';

let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;

const doc = (body: string): string => `<X3D version="3.3"><Scene><Viewpoint position="0 0 8"/>${body}</Scene></X3D>`;
// a box that spins, on a two-second loop
const spinning = doc(`<Transform DEF="T"><Shape><Appearance><Material diffuseColor="1 0.5 0"/></Appearance><Box/></Shape></Transform>
  <TimeSensor DEF="C" cycleInterval="2" loop="true"/><OrientationInterpolator DEF="O" key="0 0.5 1" keyValue="0 1 0 0 0 1 0 3.1416 0 1 0 6.2832"/>
  <ROUTE fromNode="C" fromField="fraction_changed" toNode="O" toField="set_fraction"/><ROUTE fromNode="O" fromField="value_changed" toNode="T" toField="rotation"/>`);
// left: a click steps the Switch; right: a ball dragged in its plane
const touch = doc(`<Transform translation="-2 0 0"><TouchSensor DEF="Touch"/>
    <Switch DEF="S" whichChoice="0"><Shape><Appearance><Material diffuseColor="1 0 0"/></Appearance><Box/></Shape>
      <Shape><Appearance><Material diffuseColor="0 0 1"/></Appearance><Box/></Shape></Switch></Transform>
  <BooleanFilter DEF="F"/><IntegerSequencer DEF="Q" key="0 0.5" keyValue="0 1"/>
  <ROUTE fromNode="Touch" fromField="isActive" toNode="F" toField="set_boolean"/><ROUTE fromNode="F" fromField="inputTrue" toNode="Q" toField="next"/>
  <ROUTE fromNode="Q" fromField="value_changed" toNode="S" toField="whichChoice"/>
  <Transform translation="2 0 0"><PlaneSensor DEF="P"/><Transform DEF="B"><Shape><Appearance><Material diffuseColor="0 1 0"/></Appearance><Sphere radius="0.6"/></Shape></Transform></Transform>
  <ROUTE fromNode="P" fromField="translation_changed" toNode="B" toField="translation"/>`);

beforeAll(async () => {
  site = await serve('.', {
    '/viewer.html': '<!doctype html><meta charset="utf-8"><script src="/dist/x3d-svg.iife.js"></script><body style="margin:0"><div id="host"></div></body>',
    '/element.html': `<!doctype html><meta charset="utf-8"><script src="/dist/x3d-svg.iife.js"></script>
      <body style="margin:0"><x3d-svg src="/worlds/spin.x3d" width="320" height="240" toolbar></x3d-svg></body>`,
    '/worlds/spin.x3d': spinning,
  });
  browser = await launch();
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

async function viewerPage(text: string, options: object = {}): Promise<Page> {
  const page = await browser.newPage({ viewport: { width: 400, height: 300 } });
  page.on('pageerror', (e) => { throw e; });
  await page.goto(`${site.url}/viewer.html`);
  await page.evaluate(([t, o]) => {
    const w = window as unknown as { v: unknown; X3DSVG: { Viewer: new (el: Element, o: object) => { load(t: string): void } } };
    w.v = new w.X3DSVG.Viewer(document.getElementById('host')!, { width: 400, height: 300, ...o });
    (w.v as { load(t: string): void }).load(t);
  }, [text, options] as const);
  return page;
}

/** The fills of the visible polygons and paths. */
const fills = (page: Page): Promise<string[]> => page.evaluate(() => [...new Set([...document.querySelectorAll('#host svg g polygon, #host svg g path')]
  .filter((e) => e.getAttribute('display') !== 'none').map((e) => e.getAttribute('fill') ?? ''))].sort());
/** The picture's polygon text, to tell whether it changed. */
const picture = (page: Page): Promise<string> => page.evaluate(() => [...document.querySelectorAll('#host svg g polygon, #host svg g path')]
  .filter((e) => e.getAttribute('display') !== 'none').map((e) => e.getAttribute('points') ?? e.getAttribute('d')).join('|'));

describe('animation in Chromium', () => {
  it('plays on load; pause() holds the picture still, play() goes on', async () => {
    const page = await viewerPage(spinning);
    const first = await picture(page);
    await expect.poll(() => picture(page), { timeout: 10_000 }).not.toBe(first);
    expect(await page.evaluate(() => (window as unknown as { v: { paused: boolean } }).v.paused)).toBe(false);
    await page.evaluate(() => (window as unknown as { v: { pause(): void } }).v.pause());
    await page.waitForTimeout(100);
    const held = await picture(page);
    const t = await page.evaluate(() => (window as unknown as { v: { time: number } }).v.time);
    await page.waitForTimeout(400);
    expect(await picture(page)).toBe(held);
    expect(await page.evaluate(() => (window as unknown as { v: { time: number } }).v.time)).toBe(t);
    await page.evaluate(() => (window as unknown as { v: { play(): void } }).v.play());
    await expect.poll(() => picture(page), { timeout: 10_000 }).not.toBe(held);
    await page.close();
  });

  it('a click on a shape under a TouchSensor changes the Switch; a drag under a PlaneSensor moves the ball, and the camera stays', async () => {
    // flat, so the ball's polygons carry its green as their fill
    const page = await viewerPage(touch, { shading: 'flat' });
    await page.waitForTimeout(200);
    expect(await fills(page)).toContain('#ff0000');
    const camera = (): Promise<number[]> => page.evaluate(() => Array.from((window as unknown as { v: { camera: { position: Float64Array } } }).v.camera.position));
    const before = await camera();
    // the left box: 2 m left of centre at 8 m under a 45° view of 300 px
    const f = 150 / Math.tan(Math.PI / 8) / 8;
    await page.mouse.click(200 - 2 * f, 150);
    await expect.poll(() => fills(page), { timeout: 5_000 }).not.toContain('#ff0000');
    expect((await fills(page)).some((c) => /^#0000[0-9a-f]{2}$/.test(c))).toBe(true);
    const cursor = await page.evaluate(() => document.querySelector('#host svg')!.getAttribute('style'));
    expect(cursor).toMatch(/cursor: pointer/);
    // drag the ball 1 m up: the sensor's plane is z = the hit's, at about 7.4 m from the eye
    const ballTop = async (): Promise<number> => page.evaluate(() => {
      const ys = [...document.querySelectorAll('#host svg g polygon, #host svg g path')]
        .filter((e) => e.getAttribute('display') !== 'none' && /^#00[0-9a-f]{2}00$/.test(e.getAttribute('fill') ?? '') && e.getAttribute('fill') !== '#000000')
        .flatMap((e) => (e.getAttribute('points') ?? e.getAttribute('d') ?? '').match(/-?\d+(\.\d+)?/g)!.map(Number).filter((_, i) => i % 2 === 1));
      return Math.min(...ys);
    });
    const top = await ballTop();
    await page.mouse.move(200 + 2 * f, 150);
    await page.mouse.down();
    for (let k = 1; k <= 5; k++) await page.mouse.move(200 + 2 * f, 150 - k * 10);
    await page.mouse.up();
    await expect.poll(ballTop, { timeout: 5_000 }).toBeLessThan(top - 40);
    expect(await camera()).toEqual(before);
    await page.close();
  });

  it("the element's toolbar plays and pauses", async () => {
    const page = await browser.newPage({ viewport: { width: 320, height: 320 } });
    await page.goto(`${site.url}/element.html`);
    const button = page.locator('x3d-svg').locator('button', { hasText: /^(Play|Pause)$/ });
    await expect.poll(() => button.count(), { timeout: 20_000 }).toBe(1);
    expect(await button.textContent()).toBe('Pause');
    await button.click();
    expect(await button.textContent()).toBe('Play');
    expect(await page.evaluate(() => (document.querySelector('x3d-svg') as unknown as { paused: boolean }).paused)).toBe(true);
    await button.click();
    expect(await page.evaluate(() => (document.querySelector('x3d-svg') as unknown as { paused: boolean }).paused)).toBe(false);
    await page.close();
  });
});
