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
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon, #stage svg > g > g > path, #stage svg > g > g > polygon');
    expect(await page.inputValue('#scene')).toMatch(/seed\.x3d$/);
    const front = await page.locator('#stage svg').innerHTML();
    await page.click('[data-view=top]');
    await page.waitForFunction((before) => document.querySelector('#stage svg')!.innerHTML !== before, front);
    await page.click('[data-view=reset]');
    await page.waitForFunction(() => [...document.querySelectorAll('#stage svg > g > path, #stage svg > g > polygon, #stage svg > g > g > path, #stage svg > g > g > polygon')].filter((p) => p.getAttribute('display') !== 'none')
      .reduce((n, p) => n + (p.localName === 'polygon' ? 1 : p.getAttribute('d')!.split('M').length - 1), 0) > 50);
    expect(await page.textContent('#stats')).toMatch(/\d+ polygons in/);
    await page.screenshot({ path: 'test-output/demo.png' });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('draws a picture after every change of Drawing, Shading, Tessellation and Visibility, alone on the stage', async () => {
    const { page, errors } = await open('index.html');
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon, #stage svg > g > g > path, #stage svg > g > g > polygon');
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

  it('on a phone: the picture above the fold, the menus folded behind a button that unfolds them, and ? lists the keys', async () => {
    const context = await browser.newContext({ viewport: { width: 375, height: 667 }, isMobile: true, hasTouch: true, deviceScaleFactor: 2 });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${site.url}/dist-site/index.html`);
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon, #stage svg > g > g > path, #stage svg > g > g > polygon');
    const layout = () => page.evaluate(() => {
      const stage = document.getElementById('stage')!.getBoundingClientRect();
      const help = document.getElementById('help')!.getBoundingClientRect();
      return {
        stage: [stage.top, stage.bottom, stage.width], screen: [innerWidth, innerHeight],
        wide: document.documentElement.scrollWidth > innerWidth, help: [help.right <= stage.right, help.top >= stage.top, help.height],
        controls: [...document.querySelectorAll<HTMLElement>('#controls select, #controls input, #controls button')]
          .filter((c) => c.getClientRects().length > 0).map((c) => c.getBoundingClientRect()).filter((r) => r.left < 0 || r.right > innerWidth).length,
      };
    });
    const folded = await layout();
    expect(folded.screen).toEqual([375, 667]);
    expect(folded.stage[0]).toBeGreaterThanOrEqual(0);
    expect(folded.stage[0]).toBeLessThan(667);
    expect(folded.stage[1]).toBeLessThanOrEqual(667); // the whole picture, not just its top
    expect(folded.stage[2]).toBeGreaterThanOrEqual(0.6 * 375);
    expect(folded.wide).toBe(false);
    expect(folded.help).toEqual([true, true, expect.any(Number)]);
    expect(folded.help[2]).toBeGreaterThanOrEqual(32);
    const fold = page.getByRole('button', { name: 'Scene and view' });
    expect(await fold.getAttribute('aria-expanded')).toBe('false');
    expect(await page.locator('#controls').isVisible()).toBe(false);
    // unfolded, the menus work and fit the screen
    await fold.tap();
    expect(await fold.getAttribute('aria-expanded')).toBe('true');
    expect(await page.locator('#scene').isVisible()).toBe(true);
    const open = await layout();
    expect(open.controls).toBe(0);
    expect(open.wide).toBe(false);
    const before = await page.locator('#stage svg').innerHTML();
    await page.tap('[data-view=top]');
    await page.waitForFunction((b) => document.querySelector('#stage svg')!.innerHTML !== b, before);
    await fold.tap();
    expect(await page.locator('#controls').isVisible()).toBe(false);
    // the ? button shows the keys, Escape closes them and focus goes back to the button
    const help = page.getByRole('button', { name: 'Keys' });
    await help.tap();
    const dialog = page.getByRole('dialog', { name: 'Keys' });
    expect(await dialog.isVisible()).toBe(true);
    expect(await help.getAttribute('aria-expanded')).toBe('true');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('keys');
    expect(await dialog.textContent()).toMatch(/Homeback to the Viewpoint/);
    const box = (await dialog.boundingBox())!, stage = (await page.locator('#stage').boundingBox())!;
    expect(box.x).toBeGreaterThanOrEqual(stage.x);
    expect(box.x + box.width).toBeLessThanOrEqual(stage.x + stage.width + 0.5);
    await page.screenshot({ path: 'test-output/demo-phone.png' });
    await page.keyboard.press('Escape');
    expect(await dialog.isVisible()).toBe(false);
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('help');
    // and ? on the picture, which its description mentions
    await page.focus('#stage svg');
    await page.keyboard.press('?');
    expect(await dialog.isVisible()).toBe(true);
    await page.keyboard.press('?');
    expect(await dialog.isVisible()).toBe(false);
    expect(await page.evaluate(() => document.activeElement?.localName)).toBe('svg');
    expect(await page.locator('#stage svg desc').textContent()).toMatch(/\? lists the keys\.$/);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('keeps the menus unfolded on a wide screen, with no fold button', async () => {
    const { page, errors } = await open('index.html');
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon, #stage svg > g > g > path, #stage svg > g > g > polygon');
    expect(await page.locator('#fold').isVisible()).toBe(false);
    expect(await page.locator('#controls').isVisible()).toBe(true);
    expect(await page.locator('#help').isVisible()).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('turns dark with the system, keeping its text readable', async () => {
    for (const path of ['index.html', 'gallery.html', 'api.html']) {
      const { page, errors } = await open(path);
      await page.emulateMedia({ colorScheme: 'dark' });
      const c = await page.evaluate(() => {
        const st = (s: string): [string, string] => { const e = getComputedStyle(document.querySelector(s)!); return [e.backgroundColor, e.color]; };
        return { page: [getComputedStyle(document.documentElement).backgroundColor, getComputedStyle(document.body).color],
          muted: st('header p'), button: document.querySelector('button') ? st('button') : null, pre: document.querySelector('.api pre') ? st('.api pre') : null };
      });
      const lum = (css: string): number => {
        const [r, g, b] = css.match(/[\d.]+/g)!.slice(0, 3).map((x) => { const v = Number(x) / 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; }) as [number, number, number];
        return 0.2126 * r + 0.7152 * g + 0.0722 * b;
      };
      const ratio = (a: number, b: number): number => (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
      const bg = lum(c.page[0]!);
      expect(bg, path).toBeLessThan(0.05);
      expect(lum(c.page[1]!), path).toBeGreaterThan(0.6);
      expect(ratio(bg, lum(c.muted[1])), `${path} header text`).toBeGreaterThan(4.5);
      if (c.button) expect(ratio(lum(c.button[0]), lum(c.button[1])), `${path} button`).toBeGreaterThan(4.5);
      if (c.pre) expect(ratio(lum(c.pre[0]), lum(c.pre[1])), `${path} code`).toBeGreaterThan(4.5);
      expect(errors, path).toEqual([]);
      await page.close();
    }
  });

  it('switches scenes with the picker and shows warnings and errors in place', async () => {
    const { page, errors } = await open('index.html');
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon, #stage svg > g > g > path, #stage svg > g > g > polygon');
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

  it('has Play and Pause for a scene that moves, and none for one that does not', async () => {
    const { page, errors } = await open('index.html');
    await page.waitForSelector('#stage svg > g > path, #stage svg > g > polygon, #stage svg > g > g > path, #stage svg > g > g > polygon');
    expect(await page.locator('#play').isHidden()).toBe(true);
    await page.selectOption('#scene', { label: 'animation.x3d' });
    await expect.poll(() => page.locator('#play').textContent(), { timeout: 10_000 }).toBe('Pause');
    const moving = (): Promise<string> => page.locator('#stage svg').innerHTML();
    const first = await moving();
    await expect.poll(moving, { timeout: 10_000 }).not.toBe(first);
    await page.click('#play');
    expect(await page.locator('#play').textContent()).toBe('Play');
    await page.waitForTimeout(100);
    const held = await moving();
    await page.waitForTimeout(300);
    expect(await moving()).toBe(held);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('gallery of scenes/', () => {
  it('has a card for every scene, and draws each, through the script tag, as it scrolls into view', async () => {
    const { page, errors } = await open('gallery.html');
    const files = readdirSync('scenes').filter((f) => /\.(x3d|x3dv)$/.test(f)).sort();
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
    expect(n).toBe(12);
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
    expect(links.length).toBe(12);
    for (const href of links) {
      const svg = readFileSync(join('dist-site', href), 'utf8');
      expect(svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg"'), href).toBe(true);
    }
    // the textured scene's exports reference its images where the site has them, relative to the export
    const regions = readFileSync(join('dist-site', 'styles/textures.regions.svg'), 'utf8');
    const hrefs = [...new Set([...regions.matchAll(/<image id="[^"]+" href="([^"]+)"/g)].map((m) => m[1]!))];
    expect(hrefs.length).toBeGreaterThan(1);
    for (const href of hrefs.filter((h) => !h.startsWith('data:'))) expect(existsSync(join('dist-site/styles', href)), href).toBe(true);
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
    expect(readdirSync(join(SITE, 'scenes')).filter((f) => /\.(x3d|x3dv)$/.test(f)).sort()).toEqual(readdirSync('scenes').filter((f) => /\.(x3d|x3dv)$/.test(f)).sort());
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
    // the images the NIST scenes name (vts.jpg for their textures, sky1.jpg and the like for a Background's) are not in
    // the corpus: those requests fail (and what names them is drawn untextured); every other request answers
    const missing: string[] = [];
    page.on('response', (r) => { if (r.status() >= 400) missing.push(new URL(r.url()).pathname); });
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
    expect(missing.filter((u) => !/\.(jpe?g|png|gif)$/i.test(u))).toEqual([]);
    expect(errors.filter((e) => !(missing.length > 0 && /^Failed to load resource: the server responded with a status of 404/.test(e)))).toEqual([]);
    await page.close();
  });
});
