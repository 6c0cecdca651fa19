// Text through the script-tag bundle in Debian's headless Chromium: the
// glyph data is fetched from fonts/ beside the bundle once the scene asks
// for it, and the picture is drawn again with the letters.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';

let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;

beforeAll(async () => {
  site = await serve('.', {
    '/page.html': `<!doctype html><meta charset="utf-8"><script src="/dist/x3d-svg.iife.js"></script>
      <body><x3d-svg width="320" height="240"><X3D><Scene><Viewpoint position="0 0 6"/>
      <Shape><Appearance><Material diffuseColor="1 0.5 0"/></Appearance><Text string='"Ab"'><FontStyle family='"SANS"' justify='"MIDDLE" "MIDDLE"'></FontStyle></Text></Shape>
      </Scene></X3D></x3d-svg>
      <script>document.querySelector('x3d-svg').addEventListener('load', (e) => {
        const svg = e.target.shadowRoot.querySelector('svg');
        window.atLoad = [...svg.querySelectorAll('polygon, path')].filter((x) => x.getAttribute('display') !== 'none').length;
      });</script></body>`,
  });
  browser = await launch();
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

describe('Text in a page, in Chromium', () => {
  it('fetches the face once and draws the letters when it arrives', async () => {
    const page = await browser.newPage({ viewport: { width: 400, height: 300 } });
    const errors: string[] = [];
    const fetched: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('request', (r) => { if (r.url().includes('/fonts/')) fetched.push(new URL(r.url()).pathname); });
    await page.goto(`${site.url}/page.html`);
    await page.waitForFunction(() => {
      const svg = document.querySelector('x3d-svg')?.shadowRoot?.querySelector('svg');
      return !!svg && [...svg.querySelectorAll('polygon, path')].filter((e) => e.getAttribute('display') !== 'none').length > 0;
    }, null, { timeout: 20_000 });
    expect(fetched).toEqual(['/dist/fonts/sans-plain.json']);
    // the element's load event comes with the letters drawn
    await page.waitForFunction(() => (window as unknown as { atLoad?: number }).atLoad !== undefined, null, { timeout: 10_000 });
    expect(await page.evaluate(() => (window as unknown as { atLoad: number }).atLoad)).toBeGreaterThan(0);
    // the letters' triangles lie within the picture, centred (justify MIDDLE MIDDLE)
    const box = await page.evaluate(() => {
      const svg = document.querySelector('x3d-svg')!.shadowRoot!.querySelector('svg')!;
      const els = [...svg.querySelectorAll('polygon, path')].filter((e) => e.getAttribute('display') !== 'none') as SVGGraphicsElement[];
      const bs = els.map((e) => e.getBBox());
      return { x0: Math.min(...bs.map((b) => b.x)), x1: Math.max(...bs.map((b) => b.x + b.width)), y0: Math.min(...bs.map((b) => b.y)), y1: Math.max(...bs.map((b) => b.y + b.height)) };
    });
    expect(Math.abs((box.x0 + box.x1) / 2 - 160)).toBeLessThan(6);
    expect(box.x1 - box.x0).toBeGreaterThan(40);
    expect(errors).toEqual([]);
  }, 40_000);

  it('hands the faces to a drawing worker, which draws the letters', async () => {
    const page = await browser.newPage({ viewport: { width: 400, height: 300 } });
    const errors: string[] = [];
    const asked: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('request', (r) => asked.push(new URL(r.url()).pathname));
    await page.goto(`${site.url}/page.html`);
    const drawn = await page.evaluate(async () => {
      const host = document.createElement('div');
      document.body.append(host);
      const reports: string[] = [];
      const X = (window as unknown as { X3DSVG: typeof import('../../src/iife/iife.js') }).X3DSVG;
      const v = new X.Viewer(host, { width: 200, height: 150, worker: true, onError: (e: Error) => reports.push(e.message) });
      v.load('<X3D><Scene><Viewpoint position="0 0 6"/><Shape><Text string=\'"Hi"\'><FontStyle family=\'"TYPEWRITER"\' justify=\'"MIDDLE" "MIDDLE"\'/></Text></Shape></Scene></X3D>');
      for (let i = 0; i < 100; i++) {
        await new Promise((r) => setTimeout(r, 100));
        const n = [...host.querySelectorAll('polygon, path')].filter((e) => e.getAttribute('display') !== 'none').length;
        if (n > 0) return { n, reports };
      }
      return { n: 0, reports };
    });
    expect(drawn.n).toBeGreaterThan(0);
    expect(drawn.reports).toEqual([]);
    expect(asked).toContain('/dist/x3d-svg.worker.js');
    expect(asked.filter((p) => p.endsWith('typewriter-plain.json'))).toHaveLength(1); // the page's fetch; the worker reads none
    expect(errors).toEqual([]);
  }, 40_000);
});
