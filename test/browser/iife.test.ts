// The browser build in a real browser (Debian's headless Chromium): the
// platform DOMParser path, its error positions, and the live in-place SVG.
import { mkdirSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';

const PAGE = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><body style="margin:0;background:#fff">
<div id="host"></div>
<script src="/dist/x3d-svg.iife.js"></script>
<script>
  window.errors = [];
  window.addEventListener('error', (e) => window.errors.push(String(e.message)));
</script></body>`;

let browser: Browser;
let page: Page;
let site: Awaited<ReturnType<typeof serve>>;
const consoleErrors: string[] = [];

beforeAll(async () => {
  site = await serve('.', { '/test.html': PAGE });
  browser = await launch();
  page = await browser.newPage({ viewport: { width: 700, height: 560 } });
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  await page.goto(`${site.url}/test.html`);
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

/**
 * Runs in a page with the bundle: a Viewer (in a worker or not) of a smooth
 * lumpy ball of 5,000 triangles, dragged until a frame shows the mesh
 * simplified (up to 20 s: the simplifier loads and makes its level
 * meanwhile), then let go until full quality is back.
 */
async function dragLargeMesh(worker: boolean): Promise<{
  full: number; draft: number; error: number; after: number; afterError: number; inWorker: boolean; loaded: number;
}> {
  const m = 64, n = 40, points: string[] = [], idx: string[] = [];
  for (let i = 0; i <= n; i++) {
    for (let j = 0; j < m; j++) {
      const phi = (Math.PI * i) / n, th = (2 * Math.PI * j) / m, r = 2 * (1 + 0.08 * Math.sin(3 * th) * Math.sin(2 * phi));
      points.push(`${r * Math.sin(phi) * Math.cos(th)} ${r * Math.cos(phi)} ${r * Math.sin(phi) * Math.sin(th)}`);
    }
  }
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < m; j++) {
      const a = i * m + j, b = i * m + ((j + 1) % m), c = b + m, d = a + m;
      idx.push(`${a} ${b} ${c} -1 ${a} ${c} ${d} -1`);
    }
  }
  const text = `<X3D><Scene><Viewpoint position="0 0 7"/><Shape><Appearance><Material/></Appearance><IndexedFaceSet creaseAngle="3" coordIndex="${idx.join(' ')}"><Coordinate point="${points.join(', ')}"/></IndexedFaceSet></Shape></Scene></X3D>`;
  const api = (window as any).X3DSVG;
  const frame = () => new Promise((r) => requestAnimationFrame(r));
  const host = document.createElement('div');
  document.body.append(host);
  const v = new api.Viewer(host, { width: 480, height: 360, worker });
  v.load(text);
  for (let k = 0; k < 600 && !v.stats; k++) await frame();
  const full = v.stats.drawn;
  const fire = (type: string, x: number) => v.svg.dispatchEvent(new PointerEvent(type, { pointerId: 1, clientX: x, clientY: 180, bubbles: true, isPrimary: true }));
  let x = 100;
  fire('pointerdown', x);
  const t0 = performance.now();
  while (!(v.stats.simplifiedPx > 0) && performance.now() - t0 < 20_000) {
    await frame();
    fire('pointermove', x += 2);
  }
  const draft = v.stats.drawn, error = v.stats.simplifiedPx;
  fire('pointerup', x);
  for (let k = 0; k < 600 && (v.quality !== 0 || v.stats.simplifiedPx > 0); k++) await frame();
  const result = { full, draft, error, after: v.stats.drawn, afterError: v.stats.simplifiedPx, inWorker: v.inWorker };
  v.destroy();
  host.remove();
  const loaded = performance.getEntriesByType('resource').filter((e) => e.name.endsWith('/dist/x3d-svg.simplify.js')).length;
  return { ...result, loaded };
}

describe('x3d-svg.iife.js in Chromium', () => {
  it('renders the seed scene into a live SVG, and dragging orbits it in place', async () => {
    const result = await page.evaluate(async () => {
      const text = await (await fetch('/scenes/seed.x3d')).text();
      const api = (window as any).X3DSVG;
      const viewer = new api.Viewer(document.getElementById('host'), { width: 640, height: 480 });
      (window as any).viewer = viewer;
      const scene = viewer.load(text, { file: 'seed.x3d' });
      // an element per batch: a polygon, or a path with a subpath per polygon
      const paths = [...document.querySelectorAll('#host svg > g > path, #host svg > g > polygon, #host svg > g > g > path, #host svg > g > g > polygon')].filter((p) => p.getAttribute('display') !== 'none');
      const subpaths = paths.reduce((n, p) => n + (p.localName === 'polygon' ? 1 : p.getAttribute('d')!.split('M').length - 1), 0);
      return { warnings: scene.warnings.length, drawn: viewer.stats.drawn, polygons: subpaths, elements: paths.length, batches: viewer.stats.elements };
    });
    expect(result.warnings).toBe(0);
    expect(result.drawn).toBeGreaterThan(50);
    expect(result.polygons).toBe(result.drawn);
    expect(result.elements).toBe(result.batches);

    const before = await page.evaluate(() => document.querySelector('#host svg')!.innerHTML);
    const first = await page.evaluate(() => document.querySelector('#host svg > g > path, #host svg > g > polygon, #host svg > g > g > path, #host svg > g > g > polygon'));
    expect(first).not.toBeNull();
    const box = (await page.locator('#host svg').boundingBox())!;
    await page.mouse.move(box.x + 300, box.y + 240);
    await page.mouse.down();
    await page.mouse.move(box.x + 360, box.y + 260, { steps: 5 });
    await page.mouse.up();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const after = await page.evaluate(() => ({
      html: document.querySelector('#host svg')!.innerHTML,
      svgCount: document.querySelectorAll('#host svg').length,
    }));
    expect(after.html).not.toBe(before);
    expect(after.svgCount).toBe(1);
    mkdirSync('test-output', { recursive: true });
    await page.locator('#host svg').screenshot({ path: 'test-output/iife-seed.png' });
    expect(consoleErrors).toEqual([]);
  });

  it('reports malformed XML from the real DOMParser with its line and column', async () => {
    const e = await page.evaluate(() => {
      try {
        (window as any).X3DSVG.parseX3D('<X3D>\n<Scene>\n  <Shape></Scene>\n</X3D>', { file: 'bad.x3d' });
        return null;
      } catch (err: any) {
        return { name: err.name, line: err.line, column: err.column, message: err.message };
      }
    });
    expect(e).not.toBeNull();
    expect(e!.name).toBe('X3DParseError');
    expect(e!.line).toBe(3);
    expect(e!.column).toBeGreaterThan(1);
    expect(e!.message).toMatch(/^bad\.x3d:3:\d+: malformed XML: /);
  });

  it('keeps the last good picture when a broken scene is loaded', async () => {
    const r = await page.evaluate(() => {
      const v = (window as any).viewer;
      const before = document.querySelector('#host svg')!.innerHTML;
      let message = '';
      try { v.load('<X3D><Scene><Box></Scene></X3D>', { file: 'broken.x3d' }); } catch (err: any) { message = err.message; }
      return { same: document.querySelector('#host svg')!.innerHTML === before, message };
    });
    expect(r.same).toBe(true);
    expect(r.message).toMatch(/^broken\.x3d:1:\d+: malformed XML/);
  });

  it('parses the same graph with the browser\'s DOMParser as Node does with fast-xml-parser', async () => {
    const { readFileSync } = await import('node:fs');
    const { parseXml } = await import('../helpers/parse.js');
    const text = readFileSync('scenes/seed.x3d', 'utf8');
    const inBrowser = await page.evaluate((t) => JSON.stringify((window as any).X3DSVG.parseX3D(t, { file: 'seed.x3d' })), text);
    expect(inBrowser).toBe(JSON.stringify(parseXml(text, { file: 'seed.x3d' })));
  });
  it('loads the styles script from beside the bundle: for a styled Viewer by itself, for renderToString on request', async () => {
    const result = await page.evaluate(async () => {
      const text = await (await fetch('/scenes/golf.x3d')).text();
      const api = (window as any).X3DSVG;
      let before = '';
      try { api.renderToString(text, { style: 'regions' }); } catch (e) { before = String((e as Error).message); }
      const host = document.createElement('div');
      document.body.append(host);
      const viewer = new api.Viewer(host, { width: 320, height: 240, style: 'pen-and-ink' });
      viewer.load(text);
      const early = host.querySelectorAll('g > path').length;
      await viewer.styleReady;
      const paths = host.querySelectorAll('g > path').length;
      await api.loadStyles();
      const svg = api.renderToString(text, { style: 'regions', width: 320, height: 240 });
      const loaded = performance.getEntriesByType('resource').filter((e) => e.name.endsWith('/dist/x3d-svg.styles.js')).length;
      viewer.destroy();
      host.remove();
      return { before, early, paths, regions: (svg.match(/<path /g) ?? []).length, loaded };
    });
    expect(result.before).toMatch(/await X3DSVG\.loadStyles\(\) before renderToString with a style/);
    expect(result.early).toBe(0);
    expect(result.paths).toBeGreaterThan(3);
    expect(result.regions).toBeGreaterThan(5);
    expect(result.loaded).toBe(1); // fetched once, shared
  });
  it('draws the same picture with its frames computed in a worker (x3d-svg.worker.js beside the bundle)', async () => {
    const result = await page.evaluate(async () => {
      const text = await (await fetch('/scenes/golf.x3d')).text();
      const api = (window as any).X3DSVG;
      const frame = () => new Promise((r) => requestAnimationFrame(r));
      const pictures: Record<string, string> = {};
      let inWorker = false;
      for (const worker of [false, true]) {
        for (const style of ['shaded', 'pen-and-ink']) {
          const host = document.createElement('div');
          document.body.append(host);
          const v = new api.Viewer(host, { width: 320, height: 240, worker, style, adaptive: false });
          v.load(text);
          await v.styleReady;
          if (worker) inWorker = v.inWorker;
          v.orbit(0.5, 0.1);
          v.render();
          // the worker's frame comes back on a later task: wait until none is
          // on its way (up to 10 s at 60 Hz; a loaded machine can take a while),
          // nor asked for (a frame that held refinements back is followed by one that makes them)
          for (let k = 0; k < 600; k++) {
            await frame();
            if (k >= 2 && !(v as any).workers.remote?.busy && !(v.stats?.refinementsHeld > 0)) break;
          }
          await frame();
          // each viewer's gradients have ids of their own, and which pooled definition a polygon's gradient
          // sits in depends on the frames written before: compare what each element paints, in order
          const svg = host.querySelector('svg')!;
          const paint = (el: Element): string => {
            const id = /^url\(#(.+)\)$/.exec(el.getAttribute('fill') ?? '')?.[1];
            const g = id ? svg.querySelector(`[id="${id}"]`) : null;
            return g ? [...g.attributes].filter((a) => a.name !== 'id').map((a) => `${a.name}=${a.value}`).join(' ') + g.innerHTML : el.getAttribute('fill') ?? '';
          };
          const masked = (el: Element): string => {
            const id = /^url\(#(.+)\)$/.exec(el.parentElement?.getAttribute('mask') ?? '')?.[1];
            return id ? svg.querySelector(`[id="${id}"]`)!.innerHTML : '';
          };
          pictures[`${worker}/${style}`] = [...svg.querySelectorAll('polygon, path')].filter((el) => el.getAttribute('display') !== 'none' && !el.closest('defs'))
            .map((el) => `${el.getAttribute('points') ?? el.getAttribute('d')} ${paint(el)} ${el.getAttribute('fill-opacity') ?? ''} ${masked(el)}`).join('\n');
          v.destroy();
          host.remove();
        }
      }
      const loaded = performance.getEntriesByType('resource').some((e) => e.name.endsWith('/dist/x3d-svg.worker.js'));
      return { pictures, inWorker, loaded };
    });
    expect(result.inWorker).toBe(true);
    expect(result.loaded).toBe(true);
    expect(result.pictures['true/shaded']).toBe(result.pictures['false/shaded']);
    expect(result.pictures['true/pen-and-ink']).toBe(result.pictures['false/pen-and-ink']);
    expect(result.pictures['true/shaded']!.length).toBeGreaterThan(1000);
  });

  it('draws a large mesh simplified while it is dragged (x3d-svg.simplify.js beside the bundle), in the page and in a worker, and whole when it stops', async () => {
    const out = { page: await page.evaluate(dragLargeMesh, false), worker: await page.evaluate(dragLargeMesh, true) };
    for (const [name, r] of Object.entries(out)) {
      expect(r.inWorker).toBe(name === 'worker');
      expect(r.error).toBeGreaterThan(0);
      expect(r.error).toBeLessThanOrEqual(8); // the coarsest draft level's tolerance, 16 × 0.5 px
      expect(r.draft).toBeLessThan(r.full / 2);
      // whole again (from the camera the drag left, which sees a few faces more or less)
      expect(r.afterError).toBe(0);
      expect(r.after).toBeGreaterThan(0.9 * r.full);
    }
    // fetched once by the page; the worker reads it with importScripts, which the page's resource list does not show
    expect(out.worker.loaded).toBe(1);
  }, 90_000);

  it('draws the same polygons with object groups in two workers', async () => {
    const result = await page.evaluate(async () => {
      const text = await (await fetch('/scenes/seed.x3d')).text();
      const api = (window as any).X3DSVG;
      const frame = () => new Promise((r) => requestAnimationFrame(r));
      const out: string[][] = [];
      for (const options of [{ worker: false }, { worker: true, workers: 2 }]) {
        const host = document.createElement('div');
        document.body.append(host);
        const v = new api.Viewer(host, { width: 320, height: 240, visibility: 'painter', adaptive: false, ...options });
        v.load(text);
        v.orbit(0.7, 0.2);
        v.render();
        // until no frame is on its way (see above)
        for (let k = 0; k < 600; k++) {
          await frame();
          if (k >= 2 && !(v as any).workers.remote?.busy && !(v.stats?.refinementsHeld > 0)) break;
        }
        await frame();
        out.push([...host.querySelectorAll('svg > g > path, svg > g > polygon, svg > g > g > path, svg > g > g > polygon')].filter((p) => p.getAttribute('display') !== 'none')
          .flatMap((p) => (p.localName === 'polygon' ? [p.getAttribute('points')!] : p.getAttribute('d')!.split('Z').filter((d) => d).map((d) => d.slice(1)))
            .map((points) => `${points} ${p.getAttribute('fill')}`.replace(/x3dsvg[\w.-]*?-g/g, 'ID'))).sort());
        v.destroy();
        host.remove();
      }
      return out;
    });
    expect(result[1]!.length).toBeGreaterThan(50);
    expect(result[1]).toEqual(result[0]);
  });
});

describe('x3d-svg.iife.js served from another origin', () => {
  it('still computes frames in a worker, through a page-made script that imports the worker', async () => {
    const cdn = await serve('.');
    const host = await serve('.', { '/cdn.html': `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><body>
<div id="host"></div><script src="${cdn.url}/dist/x3d-svg.iife.js"></script></body>` });
    try {
      const p = await browser.newPage();
      const errors: string[] = [];
      p.on('pageerror', (e) => errors.push(String(e)));
      await p.goto(`${host.url}/cdn.html`);
      const result = await p.evaluate(async () => {
        const text = await (await fetch('/scenes/seed.x3d')).text();
        const api = (window as any).X3DSVG;
        const frame = () => new Promise((r) => requestAnimationFrame(r));
        const messages: string[] = [];
        const v = new api.Viewer(document.getElementById('host'), { width: 200, height: 150, worker: true, onError: (e: Error) => messages.push(e.message) });
        v.load(text);
        const before = v.framesShown;
        v.orbit(0.4, 0);
        v.render();
        for (let k = 0; k < 60 && v.framesShown === before; k++) await frame();
        return { inWorker: v.inWorker, shown: v.framesShown - before, messages };
      });
      expect(result).toEqual({ inWorker: true, shown: 1, messages: [] });
      // the worker, started from a blob: URL, still finds the simplifier beside itself
      const drag = await p.evaluate(dragLargeMesh, true);
      expect(drag.inWorker).toBe(true);
      expect(drag.error).toBeGreaterThan(0);
      expect(drag.draft).toBeLessThan(drag.full / 2);
      expect(errors).toEqual([]);
      await p.close();
    } finally {
      await cdn.close();
      await host.close();
    }
  });
});
