// Pictures to take away, in Debian's headless Chromium through the
// script-tag bundle: the element's and the Viewer's toSVG() is the view on
// screen as a document of its own, toBlob() rasterizes it at a scale, and
// X_ITE's `url` attribute (alternatives in order) is read beside `src`.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import type { X3DSvgElement } from '../../src/element/define.js';
import { launch, serve } from '../helpers/browser.js';

let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;

const PAGE = `<!doctype html><meta charset="utf-8"><script src="/dist/x3d-svg.iife.js"></script><body>
<x3d-svg id="a" src="/scenes/seed.x3d" width="300" height="200"></x3d-svg>
<x3d-svg id="alt" url='"/nowhere/missing.x3d" "/scenes/seed.x3d"' width="200" height="150"></x3d-svg>
<x3d-svg id="none" url='"/nowhere/a.x3d" "/nowhere/b.x3d"' width="200" height="150"></x3d-svg>
</body>`;

beforeAll(async () => {
  site = await serve('.', { '/page.html': PAGE });
  browser = await launch();
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

async function open(): Promise<{ page: Page; errors: string[] }> {
  const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${site.url}/page.html`);
  await page.evaluate(() => Promise.all(['a', 'alt', 'none'].map((id) => document.querySelector<X3DSvgElement>(`#${id}`)!.ready)));
  return { page, errors };
}

/** Shapes' polygons drawn in an SVG (paths count their subpaths). */
const COUNT = `(root) => [...root.querySelectorAll('polygon, path')].filter((p) => p.getAttribute('display') !== 'none' && !p.closest('defs, clipPath'))
  .reduce((n, p) => n + (p.localName === 'polygon' ? 1 : (p.getAttribute('d') || '').split('M').length - 1), 0)`;

describe('toSVG and toBlob', () => {
  it('toSVG() is the view on screen, and follows the camera', async () => {
    const { page, errors } = await open();
    const r = await page.evaluate(async (count) => {
      const n = eval(count) as (root: ParentNode) => number;
      const el = document.querySelector('x3d-svg')!; // typed: HTMLElementTagNameMap
      const doc = (text: string): Document => new DOMParser().parseFromString(text, 'image/svg+xml');
      const first = el.toSVG();
      const onScreen = n(el.shadowRoot!.querySelector('svg')!);
      el.viewer!.orbit(0.6, 0.3);
      el.viewer!.render();
      const turned = el.toSVG();
      const blob = await el.toBlob('image/svg+xml');
      return {
        parses: doc(first).querySelector('parsererror') === null, root: doc(first).documentElement.getAttribute('width'),
        inFile: n(doc(first)), onScreen, changed: turned !== first, blobType: blob.type, blobSame: (await blob.text()) === turned,
      };
    }, COUNT);
    expect(r.parses).toBe(true);
    expect(r.root).toBe('300');
    expect(r.onScreen).toBeGreaterThan(20);
    expect(r.inFile).toBe(r.onScreen);
    expect(r.changed).toBe(true);
    expect(r.blobType).toBe('image/svg+xml');
    expect(r.blobSame).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('toBlob() rasterizes at the scale asked, with the scene\'s colours, and says why it cannot', async () => {
    const { page, errors } = await open();
    const r = await page.evaluate(async () => {
      const el = document.querySelector('x3d-svg')!;
      const png = await el.toBlob('image/png', { scale: 2 });
      const bitmap = await createImageBitmap(png);
      const c = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
      c.drawImage(bitmap, 0, 0);
      const px = c.getImageData(0, 0, bitmap.width, bitmap.height).data;
      let lit = 0;
      for (let i = 0; i < px.length; i += 4) if (px[i]! + px[i + 1]! + px[i + 2]! > 60) lit++;
      const why = (p: Promise<unknown>): Promise<string> => p.then(() => 'resolved', (e: Error) => e.message);
      return {
        type: png.type, w: bitmap.width, h: bitmap.height, lit: lit / (bitmap.width * bitmap.height),
        badScale: await why(el.toBlob('image/png', { scale: 0 })), huge: await why(el.toBlob('image/png', { scale: 100 })),
        noScene: await why(document.querySelector<X3DSvgElement>('#none')!.toBlob()),
      };
    });
    expect(r).toMatchObject({ type: 'image/png', w: 600, h: 400 });
    // the seed scene's shapes cover a good share of the black background
    expect(r.lit).toBeGreaterThan(0.05);
    expect(r.lit).toBeLessThan(0.9);
    expect(r.badScale).toMatch(/scale must be a number above 0/);
    expect(r.huge).toMatch(/30000 × 20000 raster is past what a canvas holds/);
    expect(r.noScene).toMatch(/No scene is shown yet/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('reads the first of url\'s alternatives that answers, and names every one that did not', async () => {
    const { page, errors } = await open();
    const r = await page.evaluate(() => ({
      alt: document.querySelector<X3DSvgElement>('#alt')!.viewer?.scene?.shapes.length ?? 0,
      altError: document.querySelector<X3DSvgElement>('#alt')!.error,
      none: document.querySelector<X3DSvgElement>('#none')!.error?.message,
    }));
    expect(r.alt).toBe(4);
    expect(r.altError).toBeNull();
    expect(r.none).toBe('Could not load a.x3d (or 1 other): /nowhere/a.x3d: the server answered 404 Not Found; /nowhere/b.x3d: the server answered 404 Not Found');
    expect(errors).toEqual([]);
    await page.close();
  });
});

// type-level checks: these lines fail `npm run typecheck` if the element's types are lost
export function typed(): void {
  const el = document.querySelector('x3d-svg');
  el?.addEventListener('load', (e) => e.detail.warnings.length);
  el?.addEventListener('error', (e) => e.detail.error.message);
  // @ts-expect-error: a load event carries warnings, not an error
  el?.addEventListener('load', (e) => e.detail.error);
}
