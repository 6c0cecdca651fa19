// The built demo site (dist-site, made by `npm run build:site`, which
// `npm test` runs first) in headless Chromium: the pages load with no
// console error, the viewer draws and answers its buttons, the gallery of
// scenes/ draws every scene through the script-tag bundle, the conformance
// gallery renders scenes beside their descriptions. And, read in Node,
// every built page links only to files of the site, by relative URLs.
import { existsSync, mkdirSync, readFileSync, readdirSync } from 'node:fs';
import { dirname, join, normalize } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';
import { HAVE_CONFORMANCE } from '../helpers/conformance.js';
import { BUNDLES } from '../../demo/site-plugin.js';

let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;

beforeAll(async () => {
  // served under a sub-path, as on a static host: every URL must be relative
  site = await serve('.');
  browser = await launch();
  mkdirSync('test-output', { recursive: true });
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

async function open(path: string): Promise<{ page: Page; errors: string[] }> {
  const page = await browser.newPage({ viewport: { width: 1000, height: 900 } });
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${site.url}/dist-site/${path}`);
  return { page, errors };
}

describe('demo site', () => {
  it('shows the seed scene, and the perspective buttons change the picture', async () => {
    const { page, errors } = await open('index.html');
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon');
    expect(await page.inputValue('#scene')).toMatch(/seed\.x3d$/);
    const front = await page.locator('#stage svg').innerHTML();
    await page.click('[data-view=top]');
    await page.waitForFunction((before) => document.querySelector('#stage svg')!.innerHTML !== before, front);
    await page.click('[data-view=reset]');
    await page.waitForFunction(() => [...document.querySelectorAll('#stage svg > g > path, #stage svg > g > polygon')].filter((p) => p.getAttribute('display') !== 'none')
      .reduce((n, p) => n + (p.localName === 'polygon' ? 1 : p.getAttribute('d')!.split('M').length - 1), 0) > 50);
    expect(await page.textContent('#stats')).toMatch(/\d+ polygons in/);
    await page.screenshot({ path: 'test-output/demo.png' });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('draws a picture after every change of Drawing, Shading, Tessellation and Visibility, alone on the stage', async () => {
    const { page, errors } = await open('index.html');
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon');
    const menus = await page.evaluate(() => ['drawing', 'shading', 'tessellation', 'visibility']
      .map((id) => [id, [...(document.getElementById(id) as HTMLSelectElement).options].map((o) => o.value)] as [string, string[]]));
    for (const [id, values] of menus) {
      for (const value of [...values.slice(1), values[0]!]) {
        await page.selectOption(`#${id}`, value);
        // one <svg> on the stage, at the stage's size, with shapes drawn in it
        await page.waitForFunction(() => {
          const svgs = document.querySelectorAll('#stage > svg');
          const drawn = [...document.querySelectorAll('#stage svg path, #stage svg polygon')].filter((p) => p.getAttribute('display') !== 'none' && p.closest('defs') === null);
          return svgs.length === 1 && drawn.length > 10;
        }, null, { timeout: 10_000 });
        const box = await page.evaluate(() => {
          const s = document.querySelector('#stage > svg')!.getBoundingClientRect(), t = document.getElementById('stage')!.getBoundingClientRect();
          return { dx: Math.abs(s.top - t.top) + Math.abs(s.left - t.left), w: s.width / t.width };
        });
        expect(box.dx, `${id}=${value}`).toBeLessThan(2);
        expect(box.w, `${id}=${value}`).toBeGreaterThan(0.95);
      }
    }
    // and it still answers the buttons
    const before = await page.locator('#stage svg').innerHTML();
    await page.click('[data-view=top]');
    await page.waitForFunction((b) => document.querySelector('#stage svg')!.innerHTML !== b, before);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('switches scenes with the picker and shows warnings and errors in place', async () => {
    const { page, errors } = await open('index.html');
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon');
    await page.selectOption('#scene', { label: 'timing-spheres-10.x3d' });
    await page.waitForFunction(() => /\d+ polygons in/.test(document.getElementById('stats')!.textContent ?? ''));
    expect(await page.locator('.messages .error').count()).toBe(0);
    // a broken file opened from disk: the error is shown and the last picture stays
    const before = await page.locator('#stage svg').innerHTML();
    await page.setInputFiles('#file', { name: 'broken.x3d', mimeType: 'model/x3d+xml', buffer: Buffer.from('<X3D><Scene><Box></Scene></X3D>') });
    await page.waitForSelector('.messages .error');
    expect(await page.textContent('.messages .error')).toMatch(/^broken\.x3d:1:\d+: malformed XML/);
    expect(await page.locator('#stage svg').innerHTML()).toBe(before);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('gallery of scenes/', () => {
  it('has a card for every scene, and draws each, through the script tag, as it scrolls into view', async () => {
    const { page, errors } = await open('gallery.html');
    const files = readdirSync('scenes').filter((f) => f.endsWith('.x3d')).sort();
    const cards = await page.$$eval('figure.scene', (els) => els.map((e) => (e as HTMLElement).dataset.scene!));
    expect([...cards].sort()).toEqual(files);
    expect(await page.evaluate(() => typeof (window as unknown as { X3DSVG?: { Viewer?: unknown } }).X3DSVG?.Viewer)).toBe('function');
    // lazy: a card far below the window has no element yet
    expect(await page.locator('figure.scene').last().locator('x3d-svg').count()).toBe(0);
    const drawn: { file: string; error: string | null; polygons: number; toolbar: boolean }[] = [];
    for (let i = 0; i < cards.length; i++) {
      const card = page.locator('figure.scene').nth(i);
      await card.scrollIntoViewIfNeeded();
      const el = card.locator('x3d-svg');
      await el.waitFor({ state: 'attached' });
      drawn.push({ file: cards[i]!, ...await el.evaluate(async (x: any) => {
        await x.ready;
        const root = x.shadowRoot as ShadowRoot;
        return { error: x.error?.message ?? null, polygons: x.viewer?.stats?.drawn ?? 0, toolbar: !root.querySelector<HTMLElement>('.toolbar')!.hidden };
      }) });
    }
    expect(drawn.filter((d) => d.error !== null || d.polygons === 0 || !d.toolbar)).toEqual([]);
    // the WALK, FLY and LOOKAT code comes from beside the bundle, in the built site
    const first = page.locator('figure.scene x3d-svg').first();
    await first.evaluate((x: any) => x.viewer.setMode('WALK'));
    expect(await first.evaluate((x: any) => x.viewer.mode)).toBe('WALK');
    expect(await page.evaluate(() => performance.getEntriesByType('resource').some((e) => e.name.endsWith('/dist-site/x3d-svg.travel.js')))).toBe(true);
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.screenshot({ path: 'test-output/gallery.png', fullPage: true });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('drawing styles page', () => {
  it('draws each style scene shaded, as flat regions and in pen and ink, and links the exported files', async () => {
    const { page, errors } = await open('styles.html');
    const cards = page.locator('figure.scene');
    const n = await cards.count();
    expect(n).toBe(9);
    const drawn: { scene: string; drawing: string; polygons: number; paths: number; error: string | null }[] = [];
    for (let i = 0; i < n; i++) {
      const card = cards.nth(i);
      await card.scrollIntoViewIfNeeded();
      const el = card.locator('x3d-svg');
      await el.waitFor({ state: 'attached' });
      drawn.push({
        scene: (await card.getAttribute('data-scene'))!, drawing: (await card.getAttribute('data-drawing'))!,
        ...await el.evaluate(async (x: any) => {
          await x.ready;
          const root = x.shadowRoot as ShadowRoot;
          // the shaded style's batches count as elements; the other styles' paths do not
          return { polygons: x.viewer.stats?.elements ?? 0, paths: root.querySelectorAll('svg > g > path').length, error: x.error?.message ?? null };
        }),
      });
    }
    for (const d of drawn) {
      expect(d.error, `${d.scene} ${d.drawing}`).toBeNull();
      if (d.drawing === 'shaded') expect(d.polygons, d.scene).toBeGreaterThan(0);
      else {
        expect(d.polygons, `${d.scene} ${d.drawing}`).toBe(0);
        expect(d.paths, `${d.scene} ${d.drawing}`).toBeGreaterThan(0);
      }
    }
    const links = await page.$$eval('figcaption a[download]', (as) => as.map((a) => (a as HTMLAnchorElement).getAttribute('href')!));
    expect(links.length).toBe(9);
    for (const href of links) {
      const svg = readFileSync(join('dist-site', href), 'utf8');
      expect(svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg"'), href).toBe(true);
    }
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.screenshot({ path: 'test-output/styles.png', fullPage: true });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('API page', () => {
  it('loads with its styles and no console error', async () => {
    const { page, errors } = await open('api.html');
    await page.waitForLoadState('load');
    expect(await page.textContent('h1')).toBe('API reference');
    // pages.css reached the page: the tables are styled
    expect(await page.locator('#element-attributes').evaluate((t) => getComputedStyle(t).borderCollapse)).toBe('collapse');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('the built pages', () => {
  const SITE = 'dist-site';
  const PAGES = ['index.html', 'gallery.html', 'styles.html', 'conformance.html', 'bench.html', 'api.html'];
  const html = (name: string): string => readFileSync(join(SITE, name), 'utf8');
  /** The href and src values of the tags in `text` (not of markup shown as text, which is escaped). */
  const urls = (text: string): string[] => [...text.matchAll(/<[a-z][^>]*>/gi)]
    .flatMap((tag) => [...tag[0].matchAll(/\s(?:href|src)\s*=\s*(?:"([^"]*)"|'([^']*)')/g)].map((m) => m[1] ?? m[2]!));

  it('are the five pages', () => {
    expect(readdirSync(SITE).filter((f) => f.endsWith('.html')).sort()).toEqual([...PAGES].sort());
  });

  it('use relative URLs only, and each points at a file of the site (or an id on the page)', () => {
    const broken: string[] = [];
    for (const name of PAGES) {
      const text = html(name);
      expect(text, name).not.toMatch(/\s(?:src|href)\s*=\s*["']\//);
      expect(urls(text).length, name).toBeGreaterThan(4);
      for (const url of urls(text)) {
        if (/^data:/.test(url)) continue;
        if (/^[a-z][a-z0-9+.-]*:/i.test(url)) { broken.push(`${name}: ${url} leaves the site`); continue; }
        const [path, hash] = url.split('#') as [string, string | undefined];
        const file = path === '' ? join(SITE, name) : normalize(join(SITE, dirname(name), decodeURIComponent(path.split('?')[0]!)));
        if (!file.startsWith(SITE + '/') || !existsSync(file)) broken.push(`${name}: ${url}`);
        else if (hash && file.endsWith('.html') && !readFileSync(file, 'utf8').includes(`id="${hash}"`)) broken.push(`${name}: ${url} (no such id)`);
      }
    }
    expect(broken).toEqual([]);
  });

  it('link to each other from their headers', () => {
    for (const name of PAGES) {
      const nav = /<header>[\s\S]*?<nav class="site"[^>]*>([\s\S]*?)<\/nav>/.exec(html(name));
      expect(nav, name).not.toBeNull();
      expect(urls(nav![1]!), name).toEqual(PAGES.map((p) => `./${p}`));
    }
  });

  it('carry the script-tag bundles and every scene', () => {
    for (const f of BUNDLES) {
      expect(readFileSync(join(SITE, f)).equals(readFileSync(join('dist', f))), f).toBe(true);
    }
    expect(readdirSync(join(SITE, 'scenes')).filter((f) => f.endsWith('.x3d')).sort()).toEqual(readdirSync('scenes').filter((f) => f.endsWith('.x3d')).sort());
    // and the files they inline
    expect(readdirSync(join(SITE, 'scenes/parts')).sort()).toEqual(readdirSync('scenes/parts').sort());
    expect(html('gallery.html')).toMatch(/<script\s+src="\.\/x3d-svg\.iife\.js"><\/script>/);
  });
});

describe('benchmark page', () => {
  it('runs a row of the timing table, all three ways, and reports finite figures', async () => {
    const { page, errors } = await open('bench.html?auto&rows=cone&turns=1');
    await page.waitForFunction(() => (window as unknown as { __results?: unknown }).__results, null, { timeout: 60_000 });
    type Ratio = { median: number; low: number; high: number };
    const { rows } = await page.evaluate(() => (window as unknown as { __results: { rows: Record<string, unknown>[] } }).__results);
    expect(rows).toHaveLength(1);
    const row = rows[0]!;
    expect(row.polygons).toBe(32);
    for (const k of ['frame', 'threeFrame', 'floorFrame', 'shippedFrame', 'compute', 'dom', 'floorDom']) {
      expect(Number.isFinite(row[k]) && (row[k] as number) >= 0, k).toBe(true);
    }
    // one timed turn per way: each ratio is that turn's; x3d-svg draws no more elements than polygons
    const turns = row.turns as Record<string, number[]>;
    for (const k of ['ours', 'three', 'floor', 'shipped']) expect(turns[k], k).toHaveLength(1);
    expect((row.floorRatio as Ratio).median).toBeCloseTo(turns.ours![0]! / turns.floor![0]!, 9);
    expect((row.threeRatio as Ratio).median).toBeCloseTo(turns.three![0]! / turns.ours![0]!, 9);
    expect(row.writes).toBeGreaterThan(0);
    expect(row.elements).toBeGreaterThan(0);
    expect(row.elements).toBeLessThanOrEqual(row.drawn as number);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe.skipIf(!HAVE_CONFORMANCE)('conformance gallery', () => {
  it('lists every scene with its description and draws the ones in view', async () => {
    const { page, errors } = await open('conformance.html');
    await page.waitForSelector('.card .picture svg');
    expect(await page.locator('.card').count()).toBe(220);
    expect(await page.textContent('#summary')).toMatch(/^220 scenes: \d+ rendered fully, \d+ partly, \d+ not at all\.$/);
    const first = page.locator('.card').first();
    expect((await first.locator('p').nth(1).textContent())?.length).toBeGreaterThan(20);
    await page.selectOption('#filter', 'full');
    const shown = await page.locator('.card:not([hidden])').count();
    expect(shown).toBeGreaterThan(10);
    expect(shown).toBeLessThan(220);
    await page.screenshot({ path: 'test-output/conformance.png' });
    expect(errors).toEqual([]);
    await page.close();
  });
});
