// <x3d-svg src> with Inlines in Debian's headless Chromium: the page draws
// the scene, then again as each inlined file arrives over the network,
// relative to the scene's file; and Tab reaches an Anchor of the picture.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';

const doc = (body: string): string => `<X3D version="4.0"><Scene>${body}</Scene></X3D>`;
let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;
let release: () => void = () => {};

beforeAll(async () => {
  site = await serve('.', {
    '/page.html': `<!doctype html><meta charset="utf-8"><script src="/dist/x3d-svg.iife.js"></script>
      <body><x3d-svg src="/worlds/main.x3d" width="320" height="240" toolbar></x3d-svg></body>`,
    '/worlds/main.x3d': doc(`<Viewpoint position="0 0 12"/>
      <Transform translation="-2 0 0"><Inline url='"parts/red.x3d"'/></Transform>
      <Transform translation="2 0 0"><Inline url='"parts/slow.x3d"'/></Transform>
      <Anchor url='"#Far"' description="Far away"><Transform translation="0 -3 0"><Shape><Box size="1 0.5 0.5"/></Shape></Transform></Anchor>
      <Viewpoint DEF="Far" position="0 0 40"/>`),
    '/worlds/parts/red.x3d': doc('<Shape><Appearance><Material diffuseColor="1 0 0"/></Appearance><Box/></Shape>'),
  }, {
    // held back until the test lets it go: the page draws what it has meanwhile
    '/worlds/parts/slow.x3d': () => new Promise((done) => { release = () => done(doc('<Viewpoint description="Inlined" position="0 0 30"/><Shape><Appearance><Material diffuseColor="0 0 1"/></Appearance><Sphere/></Shape>')); }),
  });
  browser = await launch();
}, 60_000);

afterAll(async () => {
  release();
  await browser?.close();
  await site?.close();
});

describe('<x3d-svg> with Inlines, in Chromium', () => {
  it('draws each inlined file as it arrives', async () => {
    const page = await browser.newPage({ viewport: { width: 400, height: 300 } });
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${site.url}/page.html`);
    const fills = async (): Promise<string[]> => page.evaluate(() => {
      const svg = document.querySelector('x3d-svg')!.shadowRoot!.querySelector('svg')!;
      return [...svg.querySelectorAll('polygon, path')].filter((e) => e.getAttribute('display') !== 'none').map((e) => e.getAttribute('fill') ?? '');
    });
    // the red box comes first, the blue sphere not yet
    await page.waitForFunction(() => {
      const svg = document.querySelector('x3d-svg')?.shadowRoot?.querySelector('svg');
      return !!svg && [...svg.querySelectorAll('polygon, path')].some((e) => /^#[89a-f][0-9a-f]0000$/i.test(e.getAttribute('fill') ?? ''));
    }, null, { timeout: 20_000 });
    expect((await fills()).some((f) => /^#0000[89a-f][0-9a-f]$/i.test(f))).toBe(false);
    const menu = (): Promise<number> => page.evaluate(() => document.querySelector('x3d-svg')!.shadowRoot!.querySelector('select')?.options.length ?? 0);
    expect(await menu()).toBe(2);
    release();
    await page.waitForFunction(() => {
      const svg = document.querySelector('x3d-svg')!.shadowRoot!.querySelector('svg')!;
      return [...svg.querySelectorAll('polygon, path')].some((e) => /url\(|^#0000/.test(e.getAttribute('fill') ?? '') && e.getAttribute('display') !== 'none');
    }, null, { timeout: 20_000 });
    // the inlined file's Viewpoint joins the menu
    await expect.poll(menu, { timeout: 10_000 }).toBe(3);
    // the Anchor's link takes the focus; Enter binds its Viewpoint, far back: the picture shrinks
    const width = (): Promise<number> => page.evaluate(() => {
      const svg = document.querySelector('x3d-svg')!.shadowRoot!.querySelector('svg')!;
      const xs = [...svg.querySelectorAll('polygon')].filter((e) => e.getAttribute('display') !== 'none')
        .flatMap((e) => (e.getAttribute('points') ?? '').trim().split(/\s+/).map((p) => Number(p.split(',')[0])));
      return Math.max(...xs) - Math.min(...xs);
    });
    const near = await width();
    const link = await page.evaluate(() => {
      const el = document.querySelector('x3d-svg')!.shadowRoot!.querySelector('[role="link"]') as SVGGElement;
      el.focus();
      return el.getAttribute('aria-label');
    });
    expect(link).toBe('Far away');
    await page.keyboard.press('Enter');
    await expect.poll(width, { timeout: 10_000 }).toBeLessThan(near / 2);
    expect(errors).toEqual([]);
    await page.close();
  });
});
