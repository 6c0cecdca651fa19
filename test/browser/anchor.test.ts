// An Anchor in a standalone SVG, clicked in Debian's headless Chromium: the
// link goes where the Anchor says, and only where its shape is seen.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { renderToString } from '../../src/render-to-string.js';
import { launch, serve } from '../helpers/browser.js';

// a linked box on the left, half hidden behind an unlinked box nearer the eye on the right
const SCENE = `<X3D><Scene><Viewpoint position="0 0 10"/>
  <Anchor url='"arrived.html"' description="Go on"><Transform translation="-1 0 0"><Shape><Box size="3 3 3"/></Shape></Transform></Anchor>
  <Transform translation="1.5 0 2"><Shape><Box size="2 4 1"/></Shape></Transform>
</Scene></X3D>`;

let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;

beforeAll(async () => {
  site = await serve('.', { '/arrived.html': '<!doctype html><title>arrived</title>' });
  browser = await launch();
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

describe('a standalone SVG with an Anchor, in Chromium', () => {
  it('follows the link from the linked shape, and not from the shape in front of it', async () => {
    const page = await browser.newPage({ viewport: { width: 400, height: 300 } });
    // the SVG inline in a page, as an author would put it
    await page.setContent(`<!doctype html><body style="margin:0">${renderToString(SCENE, { width: 400, height: 300, parser: 'xml' })
      .replace(/^<\?xml[^>]*>/, '')}</body>`);
    await page.evaluate((base) => {
      const b = document.createElement('base');
      b.href = base + '/';
      document.head.append(b);
    }, site.url);
    const title = await page.locator('a > title').textContent();
    expect(title).toBe('Go on');
    // the unlinked box is in front on the right: clicking it goes nowhere
    await page.mouse.click(250, 150);
    expect(page.url()).toBe('about:blank');
    // the linked box's left part is seen
    await Promise.all([page.waitForURL(/arrived\.html$/), page.mouse.click(130, 150)]);
    expect(await page.title()).toBe('arrived');
    await page.close();
  });
});
