// Textures in a page, in Debian's headless Chromium: <x3d-svg src> makes an
// ImageTexture's urls absolute against the scene's file and keeps the first
// that loads; one none of whose urls loads is reported and its shape drawn
// in its material; and the image shows on screen, under perspective, where
// the texture coordinates put it.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { PNG } from 'pngjs';
import { launch, serve } from '../helpers/browser.js';

const doc = (body: string): string => `<X3D version="3.3"><Scene>${body}</Scene></X3D>`;
let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;

beforeAll(async () => {
  site = await serve('.', {
    '/page.html': `<!doctype html><meta charset="utf-8"><script src="/dist/x3d-svg.iife.js"></script>
      <body style="margin:0"><x3d-svg src="/worlds/textured.x3d" width="320" height="240"></x3d-svg></body>`,
    // two quads side by side, head on: the left one's first url is missing (its second, the image, loads);
    // the right one names no image that exists, and is drawn in its blue material
    '/worlds/textured.x3d': doc(`<Viewpoint position="0 0 6"/><NavigationInfo headlight="false"/>
      <Transform translation="-1.1 0 0"><Shape><Appearance><ImageTexture url='"gone.png" "../scenes/images/checker.png"'/></Appearance>
        <IndexedFaceSet coordIndex="0 1 2 3"><Coordinate point="-1 -1 0 1 -1 0 1 1 0 -1 1 0"/></IndexedFaceSet></Shape></Transform>
      <Transform translation="1.1 0 0"><Shape><Appearance><Material diffuseColor="0 0 0" emissiveColor="0 0 1"/><ImageTexture url='"nothing.png"'/></Appearance>
        <IndexedFaceSet coordIndex="0 1 2 3"><Coordinate point="-1 -1 0 1 -1 0 1 1 0 -1 1 0"/></IndexedFaceSet></Shape></Transform>`),
  });
  browser = await launch();
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

describe('textures in a page, in Chromium', () => {
  it('loads the first url that is an image, relative to the file, and draws a shape whose image fails in its material', async () => {
    const page = await browser.newPage({ viewport: { width: 320, height: 240 } });
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${site.url}/page.html`);
    const live = (): Promise<{ hrefs: string[]; blue: boolean; warned: string[] }> => page.evaluate(() => {
      const el = document.querySelector('x3d-svg') as HTMLElement & { warnings: { code: string; message: string }[] };
      const svg = el.shadowRoot!.querySelector('svg')!;
      return {
        hrefs: [...new Set([...svg.querySelectorAll('defs image')].map((i) => i.getAttribute('href') ?? ''))],
        blue: [...svg.querySelectorAll('polygon, path')].some((p) => p.getAttribute('fill') === '#0000ff' && p.getAttribute('display') !== 'none'),
        warned: el.warnings.filter((w) => w.code === 'image-failed').map((w) => w.message),
      };
    });
    // the failed image: its shape in its own colour, once the page has tried its url
    await expect.poll(async () => (await live()).blue, { timeout: 20_000 }).toBe(true);
    expect((await live()).warned).toEqual([`<ImageTexture> at line 4, column 113: 'http://127.0.0.1:${new URL(site.url).port}/worlds/nothing.png' could not be read as an image; its shapes are drawn untextured`]);
    // the checker, at the absolute url of the first of its urls that loaded
    await expect.poll(async () => (await live()).hrefs, { timeout: 20_000 }).toEqual([`${site.url}/scenes/images/checker.png`]);
    // on screen: the left quad shows the checker's light and dark squares (unlit: the image as it is)
    await page.waitForTimeout(300);
    const shot = PNG.sync.read(await page.screenshot({ clip: { x: 0, y: 0, width: 320, height: 240 } }));
    const px = (x: number, y: number): number[] => Array.from(shot.data.subarray((y * 320 + x) * 4, (y * 320 + x) * 4 + 3));
    // the quad, x −2.1 … −0.1 and y −1 … 1 at 6 m under a 45° view of 240 px: 48.3 px a metre about the centre (160, 120)
    const f = 120 / Math.tan(Math.PI / 8) / 6, at = (s: number, t: number): number[] => px(Math.round(160 + (-2.1 + 2 * s) * f), Math.round(120 - (-1 + 2 * t) * f));
    // the centres of the squares (1, 0) and (0, 0) of the checker: light and dark
    const light = at(1.5 / 8, 0.5 / 8), dark = at(0.5 / 8, 0.5 / 8);
    expect(light.every((c) => c > 180)).toBe(true);
    expect(dark.every((c) => c < 80)).toBe(true);
    expect(errors).toEqual([]);
  }, 60_000);
});
