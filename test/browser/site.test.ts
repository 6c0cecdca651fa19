// The built demo site (dist-site, made by `npm run build:site`, which
// `npm test` runs first) in headless Chromium: both pages load with no
// console error, the viewer draws and answers its buttons, the gallery
// renders conformance scenes beside their descriptions.
import { mkdirSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';
import { HAVE_CONFORMANCE } from '../helpers/conformance.js';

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
    await page.waitForSelector('#stage svg polygon');
    expect(await page.inputValue('#scene')).toMatch(/seed\.x3d$/);
    const front = await page.locator('#stage svg').innerHTML();
    await page.click('[data-view=top]');
    await page.waitForFunction((before) => document.querySelector('#stage svg')!.innerHTML !== before, front);
    await page.click('[data-view=reset]');
    await page.waitForFunction(() => document.querySelectorAll('#stage svg polygon:not([display])').length > 50);
    expect(await page.textContent('#stats')).toMatch(/\d+ polygons in/);
    await page.screenshot({ path: 'test-output/demo.png' });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('switches scenes with the picker and shows warnings and errors in place', async () => {
    const { page, errors } = await open('index.html');
    await page.waitForSelector('#stage svg polygon');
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

describe('benchmark page', () => {
  it('runs a row of the timing table, all three ways, and reports finite figures', async () => {
    const { page, errors } = await open('bench.html?auto&rows=cone');
    await page.waitForFunction(() => (window as unknown as { __results?: unknown }).__results, null, { timeout: 60_000 });
    const { rows } = await page.evaluate(() => (window as unknown as { __results: { rows: Record<string, number>[] } }).__results);
    expect(rows).toHaveLength(1);
    expect(rows[0]!.polygons).toBe(32);
    for (const k of ['frame', 'threeFrame', 'floorFrame', 'compute', 'dom']) {
      expect(Number.isFinite(rows[0]![k]) && rows[0]![k]! >= 0).toBe(true);
    }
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
