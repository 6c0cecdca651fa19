// The element's toolbar and keys panel in Debian's headless Chromium,
// through the script-tag bundle: Save SVG and Save PNG download the view,
// Print prints it alone from a frame of its own, `?` lists the keys (with
// or without the toolbar), the toolbar wraps inside a 320-px element (with
// touch-sized controls on a touch screen), and the chrome turns dark with
// the system.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, BrowserContextOptions, Page } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';

const VIEWS = `<X3D><Scene>
  <WorldInfo title="Two views"/>
  <NavigationInfo type='"EXAMINE" "ANY"'/>
  <Viewpoint description="From far away, with a description long enough to fill a menu on its own" position="0 0 12"/>
  <Viewpoint description="Near" position="0 0 5"/>
  <Shape><Appearance><Material diffuseColor="0.8 0.3 0.2"/></Appearance><Box/></Shape>
</Scene></X3D>`;

const PAGE = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<body style="margin:0">
<x3d-svg id="seed" src="scenes/seed.x3d" toolbar width="480" height="360"></x3d-svg>
<x3d-svg id="bare" src="scenes/seed.x3d" width="300" height="200"></x3d-svg>
<x3d-svg id="narrow" src="views.x3d" toolbar width="320" height="240"></x3d-svg>
<script src="dist/x3d-svg.iife.js"></script>
<script>window.pageErrors = []; window.addEventListener('error', (e) => window.pageErrors.push(String(e.message)));</script>
</body>`;

let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;

beforeAll(async () => {
  site = await serve('.', { '/page.html': PAGE, '/views.x3d': VIEWS });
  browser = await launch();
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

async function open(options: BrowserContextOptions = {}): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  const context = await browser.newContext({ viewport: { width: 900, height: 900 }, acceptDownloads: true, ...options });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`${site.url}/page.html`);
  await page.evaluate(() => Promise.all([...document.querySelectorAll('x3d-svg')].map((e) => e.ready)));
  return { page, errors, close: () => context.close() };
}

/** A control of an element's toolbar, by its accessible name. */
const control = (page: Page, id: string, name: string) => page.locator(`#${id}`).getByRole('button', { name, exact: true });

/** Shapes' polygons drawn in an SVG (paths count their subpaths). */
const COUNT = `(root) => [...root.querySelectorAll('polygon, path')].filter((p) => p.getAttribute('display') !== 'none' && !p.closest('defs, clipPath'))
  .reduce((n, p) => n + (p.localName === 'polygon' ? 1 : (p.getAttribute('d') || '').split('M').length - 1), 0)`;

/** The width and height a PNG's IHDR chunk gives. */
function pngSize(bytes: Buffer): [number, number] {
  expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  expect(bytes.subarray(12, 16).toString('latin1')).toBe('IHDR');
  return [bytes.readUInt32BE(16), bytes.readUInt32BE(20)];
}

/** Relative luminance (WCAG 2) of a computed `rgb(…)` colour. */
function luminance(css: string): number {
  const [r, g, b] = css.match(/[\d.]+/g)!.slice(0, 3).map((c) => {
    const v = Number(c) / 255;
    return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
  }) as [number, number, number];
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}
const contrast = (a: string, b: string): number => {
  const [x, y] = [luminance(a), luminance(b)].sort((p, q) => q - p) as [number, number];
  return (x + 0.05) / (y + 0.05);
};

describe('Save SVG, Save PNG and Print', () => {
  it('Save SVG downloads the view as seed.svg, with the picture\'s polygons', async () => {
    const { page, errors, close } = await open();
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: 50_000 }), control(page, 'seed', 'Save SVG').click()]);
    expect(download.suggestedFilename()).toBe('seed.svg');
    const text = readFileSync((await download.path())!, 'utf8');
    const r = await page.evaluate(([svg, count]) => {
      const n = eval(count!) as (root: ParentNode) => number;
      const doc = new DOMParser().parseFromString(svg!, 'image/svg+xml');
      return {
        parses: doc.querySelector('parsererror') === null, root: doc.documentElement.localName,
        inFile: n(doc), onScreen: n(document.getElementById('seed')!.shadowRoot!.querySelector('svg')!),
      };
    }, [text, COUNT]);
    expect(r.parses).toBe(true);
    expect(r.root).toBe('svg');
    expect(r.inFile).toBeGreaterThan(50);
    expect(r.inFile).toBe(r.onScreen);
    // the object URL was handed out and nothing was left behind in the element
    expect(await page.evaluate(() => document.getElementById('seed')!.shadowRoot!.querySelectorAll('a').length)).toBe(0);
    expect(errors).toEqual([]);
    await close();
  });

  it('Save PNG downloads seed.png at twice the picture\'s size on a plain screen, at the density of a denser one', async () => {
    for (const [dpr, scale] of [[1, 2], [3, 3]] as const) {
      const { page, errors, close } = await open({ deviceScaleFactor: dpr });
      const [download] = await Promise.all([page.waitForEvent('download', { timeout: 50_000 }), control(page, 'seed', 'Save PNG').click()]);
      expect(download.suggestedFilename()).toBe('seed.png');
      const bytes = readFileSync((await download.path())!);
      const [w, h] = await page.evaluate(() => {
        const svg = document.getElementById('seed')!.shadowRoot!.querySelector('svg')!;
        return svg.getAttribute('viewBox')!.split(' ').slice(2).map(Number);
      });
      expect(pngSize(bytes), `devicePixelRatio ${dpr}`).toEqual([w! * scale, h! * scale]);
      expect(errors).toEqual([]);
      await close();
    }
  }, 120_000);

  it('says why a save failed in the status line, keeps the picture and throws nothing into the page', async () => {
    const { page, errors, close } = await open();
    await page.evaluate(() => {
      (document.getElementById('seed') as any).toBlob = () => Promise.reject(new Error('the canvas is too small today'));
    });
    await control(page, 'seed', 'Save PNG').click();
    const status = page.locator('#seed .status');
    await status.waitFor({ state: 'visible' });
    expect(await status.getAttribute('role')).toBe('alert');
    expect(await status.textContent()).toBe('Could not save seed.pngthe canvas is too small today');
    const r = await page.evaluate(() => {
      const el = document.getElementById('seed') as any;
      return { svg: !!el.shadowRoot.querySelector('.stage > svg'), error: el.error, alone: el.shadowRoot.querySelector('.status').classList.contains('alone') };
    });
    expect(r).toEqual({ svg: true, error: null, alone: false });
    // the next save that works clears the message
    await Promise.all([page.waitForEvent('download', { timeout: 50_000 }), control(page, 'seed', 'Save SVG').click()]);
    await status.waitFor({ state: 'hidden' });
    expect(await page.evaluate(() => (window as any).pageErrors)).toEqual([]);
    expect(errors).toEqual([]);
    await close();
  });

  it('Print prints a document holding only the picture, as SVG, fitted to one page', async () => {
    const { page, errors, close } = await open();
    // every frame's print() is recorded instead of opening the print dialog
    await page.evaluate(() => {
      const w = window as any;
      w.printed = [];
      const get = Object.getOwnPropertyDescriptor(HTMLIFrameElement.prototype, 'contentWindow')!.get!;
      Object.defineProperty(HTMLIFrameElement.prototype, 'contentWindow', {
        configurable: true,
        get() {
          const win = get.call(this);
          if (win) win.print = () => w.printed.push(this);
          return win;
        },
      });
    });
    await control(page, 'seed', 'Print').click();
    await page.waitForFunction(() => (window as any).printed.length === 1);
    const r = await page.evaluate((count) => {
      const n = eval(count) as (root: ParentNode) => number;
      const frame = (window as any).printed[0] as HTMLIFrameElement;
      const doc = frame.contentDocument!;
      const box = frame.getBoundingClientRect();
      return {
        inShadow: frame.getRootNode() === document.getElementById('seed')!.shadowRoot,
        visible: getComputedStyle(frame).visibility, size: [box.width, box.height],
        body: [...doc.body.children].map((c) => c.localName), svgNs: doc.querySelector('svg')!.namespaceURI,
        polygons: n(doc), onScreen: n(document.getElementById('seed')!.shadowRoot!.querySelector('svg')!),
        style: doc.querySelector('style')!.textContent, title: doc.title,
      };
    }, COUNT);
    expect(r.inShadow).toBe(true);
    expect(r.visible).toBe('hidden');
    expect(r.size).toEqual([0, 0]);
    expect(r.body).toEqual(['svg']);
    expect(r.svgNs).toBe('http://www.w3.org/2000/svg');
    expect(r.polygons).toBeGreaterThan(50);
    expect(r.polygons).toBe(r.onScreen);
    expect(r.style).toContain('@page { margin: 1cm }');
    expect(r.style).toMatch(/svg \{[^}]*width: 100%; height: auto; max-height: 100vh; page-break-inside: avoid/);
    expect(r.title).toBe('Sphere, cone, box and cylinder');
    // a second print replaces the frame of the first
    await control(page, 'seed', 'Print').click();
    await page.waitForFunction(() => (window as any).printed.length === 2);
    expect(await page.evaluate(() => document.getElementById('seed')!.shadowRoot!.querySelectorAll('iframe').length)).toBe(1);
    expect(errors).toEqual([]);
    await close();
  });

  it('prints the page with the picture and without the toolbar or the status line', async () => {
    const { page, close } = await open();
    await page.evaluate(() => { (document.getElementById('seed') as any).toBlob = () => Promise.reject(new Error('no')); });
    await control(page, 'seed', 'Save PNG').click();
    await page.locator('#seed .status').waitFor({ state: 'visible' });
    await page.emulateMedia({ media: 'print' });
    const r = await page.evaluate(() => {
      const root = document.getElementById('seed')!.shadowRoot!;
      const shown = (s: string): boolean => getComputedStyle(root.querySelector(s)!).display !== 'none';
      const svg = root.querySelector('svg')!.getBoundingClientRect(), host = document.getElementById('seed')!.getBoundingClientRect();
      return { toolbar: shown('.toolbar'), status: shown('.status'), svg: shown('svg'), fills: [svg.width / host.width, svg.height / host.height] };
    });
    expect(r).toEqual({ toolbar: false, status: false, svg: true, fills: [1, 1] });
    await page.emulateMedia({ media: 'screen' });
    expect(await page.locator('#seed .toolbar').isVisible()).toBe(true);
    await close();
  });
});

describe('the keys panel', () => {
  const panelState = (page: Page, id: string) => page.evaluate((i) => {
    const root = document.getElementById(i)!.shadowRoot!;
    const panel = root.querySelector<HTMLElement>('[role=dialog]')!;
    return {
      open: !panel.hidden && panel.getBoundingClientRect().height > 0, label: panel.getAttribute('aria-label'),
      focus: root.activeElement?.localName === 'svg' ? 'svg' : root.activeElement === panel ? 'panel' : root.activeElement?.textContent ?? null,
      keys: [...panel.querySelectorAll('dt')].map((d) => d.textContent), text: panel.textContent,
      expanded: root.querySelector('button.help')?.getAttribute('aria-expanded') ?? null,
    };
  }, id);

  it('opens on ? when the picture has focus, with focus in it, and Escape closes it, focus back on the picture', async () => {
    const { page, errors, close } = await open();
    await page.locator('#seed').click({ position: { x: 240, y: 300 } });
    expect((await panelState(page, 'seed')).open).toBe(false);
    await page.keyboard.press('?');
    let s = await panelState(page, 'seed');
    expect(s).toMatchObject({ open: true, label: 'Keys', focus: 'panel', expanded: 'true' });
    expect(s.keys).toEqual(expect.arrayContaining(['Drag', 'Home', 'A', '?', 'Page Up, Page Down']));
    await page.keyboard.press('Escape');
    s = await panelState(page, 'seed');
    expect(s).toMatchObject({ open: false, focus: 'svg', expanded: 'false' });
    // ? again from the picture, ? inside the panel closes it
    await page.keyboard.press('?');
    expect((await panelState(page, 'seed')).open).toBe(true);
    await page.keyboard.press('?');
    expect(await panelState(page, 'seed')).toMatchObject({ open: false, focus: 'svg' });
    expect(errors).toEqual([]);
    await close();
  });

  it('opens and closes from the toolbar\'s ? button, and lists the travel keys in WALK', async () => {
    const { page, errors, close } = await open();
    const help = control(page, 'seed', 'Keys');
    expect(await help.getAttribute('aria-expanded')).toBe('false');
    await help.click();
    expect(await panelState(page, 'seed')).toMatchObject({ open: true, focus: 'panel', expanded: 'true' });
    // the panel follows the mode
    await page.evaluate(() => (document.getElementById('seed') as any).viewer.setMode('WALK'));
    await page.waitForFunction(() => document.getElementById('seed')!.shadowRoot!.querySelector('[role=dialog]')!.textContent!.includes('walk ahead'));
    expect((await panelState(page, 'seed')).keys).toEqual(['Drag', 'Right drag', '↑ ↓', '← →', 'Wheel', 'Home', 'Page Up, Page Down', 'A', '?']);
    // its close button, then focus is back on the ? button
    await page.locator('#seed').getByRole('dialog', { name: 'Keys' }).getByRole('button', { name: 'Close' }).click();
    expect(await panelState(page, 'seed')).toMatchObject({ open: false, expanded: 'false', focus: '?' });
    await help.click();
    await help.click();
    expect((await panelState(page, 'seed')).open).toBe(false);
    expect(errors).toEqual([]);
    await close();
  });

  it('works without the toolbar, and the picture\'s description says so', async () => {
    const { page, errors, close } = await open();
    const desc = await page.evaluate(() => document.getElementById('bare')!.shadowRoot!.querySelector('svg desc')!.textContent);
    expect(desc).toMatch(/A shows all, \? lists the keys\.$/);
    await page.locator('#bare').click({ position: { x: 150, y: 100 } });
    await page.keyboard.press('?');
    expect(await panelState(page, 'bare')).toMatchObject({ open: true, focus: 'panel', expanded: null });
    await page.keyboard.press('Escape');
    expect(await panelState(page, 'bare')).toMatchObject({ open: false, focus: 'svg' });
    expect(errors).toEqual([]);
    await close();
  });
});

/** Every control of a toolbar inside the element's box, none overlapping another, nothing scrolled out of view. */
const layout = (page: Page, id: string) => page.evaluate((i) => {
  const el = document.getElementById(i)!, bar = el.shadowRoot!.querySelector<HTMLElement>('.toolbar')!;
  const host = el.getBoundingClientRect();
  const boxes = [...bar.querySelectorAll('button, select')].map((c) => {
    const r = c.getBoundingClientRect();
    return { name: c.getAttribute('aria-label') ?? c.textContent!, left: r.left, right: r.right, top: r.top, bottom: r.bottom, height: r.height };
  });
  const outside = boxes.filter((b) => b.left < host.left - 0.5 || b.right > host.right + 0.5 || b.top < host.top - 0.5 || b.bottom > host.bottom + 0.5).map((b) => b.name);
  const overlaps: string[] = [];
  for (let a = 0; a < boxes.length; a++) {
    for (let b = a + 1; b < boxes.length; b++) {
      const p = boxes[a]!, q = boxes[b]!;
      const w = Math.min(p.right, q.right) - Math.max(p.left, q.left), h = Math.min(p.bottom, q.bottom) - Math.max(p.top, q.top);
      if (w > 0.5 && h > 0.5) overlaps.push(`${p.name} × ${q.name}`);
    }
  }
  const svg = el.shadowRoot!.querySelector('svg')!.getBoundingClientRect();
  return {
    width: host.width, count: boxes.length, outside, overlaps, scrolls: bar.scrollWidth > bar.clientWidth, rows: new Set(boxes.map((b) => Math.round(b.top))).size,
    shortest: Math.min(...boxes.map((b) => b.height)), picture: [svg.top >= bar.getBoundingClientRect().bottom - 0.5, svg.height],
    coarse: matchMedia('(pointer: coarse)').matches,
  };
}, id);

describe('a narrow toolbar', () => {
  it('wraps inside a 320-px element: every control in the box, none overlapping, the picture below', async () => {
    const { page, errors, close } = await open();
    const r = await layout(page, 'narrow');
    expect(r.width).toBe(320);
    expect(r.count).toBe(14); // 8 views, 2 menus, 3 picture controls, ?
    expect(r.outside).toEqual([]);
    expect(r.overlaps).toEqual([]);
    expect(r.scrolls).toBe(false);
    expect(r.rows).toBeGreaterThan(1);
    expect(r.picture[0]).toBe(true);
    expect(r.picture[1]).toBeGreaterThan(120);
    expect(errors).toEqual([]);
    await close();
  });

  it('has controls at least 32 px tall on a touch screen, still wrapping cleanly', async () => {
    const { page, errors, close } = await open({ hasTouch: true, isMobile: true, viewport: { width: 375, height: 667 } });
    const r = await layout(page, 'narrow');
    expect(r.coarse).toBe(true);
    expect(r.shortest).toBeGreaterThanOrEqual(32);
    expect(r.outside).toEqual([]);
    expect(r.overlaps).toEqual([]);
    expect(r.scrolls).toBe(false);
    expect(errors).toEqual([]);
    await close();
  });
});

describe('dark mode', () => {
  it('turns the toolbar, its controls, the status line and the keys panel dark, with light text', async () => {
    const { page, errors, close } = await open({ colorScheme: 'light' });
    const colours = () => page.evaluate(() => {
      const root = document.getElementById('seed')!.shadowRoot!;
      const c = (s: string): [string, string] => { const st = getComputedStyle(root.querySelector(s)!); return [st.backgroundColor, st.color]; };
      return { toolbar: c('.toolbar'), button: c('.toolbar button'), help: c('.toolbar .help'), panel: c('[role=dialog]'), status: c('.status') };
    });
    const light = await colours();
    expect(luminance(light.toolbar[0])).toBeGreaterThan(0.7);
    await page.emulateMedia({ colorScheme: 'dark' });
    const dark = await colours();
    for (const [part, [bg, fg]] of Object.entries(dark)) {
      expect(luminance(bg), `${part} background ${bg}`).toBeLessThan(0.05);
      expect(luminance(fg), `${part} text ${fg}`).toBeGreaterThan(0.5);
      expect(contrast(bg, fg), part).toBeGreaterThan(7);
    }
    for (const [part, [bg, fg]] of Object.entries(light)) expect(contrast(bg, fg), part).toBeGreaterThan(4.5);
    expect(errors).toEqual([]);
    await close();
  });
});
