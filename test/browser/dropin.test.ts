// A page that uses only the script tag (dist/x3d-svg.iife.js), in Debian's
// headless Chromium: <x3d-svg> elements and an inline <X3D> block side by
// side, driven with the mouse, the wheel and the keyboard; broken and
// missing scenes beside working ones; the lazily loaded WALK mode.
import { mkdirSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';

const BROKEN = `<X3D>
<Scene>
  <Shape><Box size="1 1 1"></Shape>
</Scene>
</X3D>`;

const WALK = `<X3D><Scene>
  <WorldInfo title="A street to walk"/>
  <NavigationInfo type='"WALK" "ANY"' speed="4"/>
  <Viewpoint position="0 1.6 10"/>
  <DirectionalLight direction="-0.3 -1 -0.5"/>
  <Transform translation="0 -0.05 0"><Shape><Appearance><Material diffuseColor="0.4 0.6 0.3"/></Appearance><Box size="40 0.1 40"/></Shape></Transform>
  <Transform translation="-3 1 0"><Shape><Box size="2 2 2"/></Shape></Transform>
  <Transform translation="3 1 -4"><Shape><Sphere/></Shape></Transform>
</Scene></X3D>`;

const PAGE = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<body style="margin:0;background:#fff">
<x3d-svg id="seed" src="scenes/seed.x3d" toolbar width="480" height="360"><p id="fallback">A sphere, a cone, a box and a cylinder.</p></x3d-svg>
<x3d-svg id="broken" src="broken.x3d" width="300" height="200"></x3d-svg>
<x3d-svg id="missing" src="nowhere/missing.x3d" width="300" height="120"></x3d-svg>
<X3D id="inline" width="320px" height="240px" toolbar>
  <Scene>
    <WorldInfo title="Inline box" info='"A red box and a sphere"'/>
    <NavigationInfo transitionType='"LINEAR"' transitionTime="0.6"/>
    <Viewpoint description="Near" position="0 0 6"/>
    <Viewpoint description="Far" position="0 0 20"/>
    <Shape><Box/><Appearance><Material diffuseColor="1 0 0"/></Appearance></Shape>
    <Transform translation="2.5 0 0"><Shape><Sphere radius="0.8"/></Shape></Transform>
  </Scene>
</X3D>
<X3D id="x3domstyle" width="320px" height="240px">
  <Scene>
    <Background skyColor="0.2 0.3 0.8"/>
    <TimeSensor DEF="clock" cycleInterval="4" loop="true"/>
    <Viewpoint position="0 0 8"/>
    <Fog visibilityRange="30"/>
    <Transform DEF="left" translation="-2 0 0"><Shape><Appearance><Material diffuseColor="0 0 1"/></Appearance><Box/></Shape></Transform>
    <PositionInterpolator DEF="path" key="0 1" keyValue="-2 0 0 2 0 0"/>
    <ROUTE fromNode="clock" fromField="fraction_changed" toNode="path" toField="set_fraction"/>
    <Transform translation="2 0 0"><Shape><Sphere/><Appearance><Material diffuseColor="0 1 0"/></Appearance></Shape></Transform>
  </Scene>
</X3D>
<x3d-svg id="walk" src="walk.x3d" width="320" height="240"></x3d-svg>
<script src="dist/x3d-svg.iife.js"></script>
<script>window.pageErrors = []; window.addEventListener('error', (e) => window.pageErrors.push(String(e.message)));</script>
</body>`;

let browser: Browser;
let page: Page;
let site: Awaited<ReturnType<typeof serve>>;
const consoleErrors: string[] = [];

/** Runs in the page: the <svg> inside an element's shadow root (or inside the <x3d-svg> of an inline block). */
const svgOf = (id: string): Promise<string> => page.evaluate((i) => {
  const host = document.getElementById(i)!;
  const el = (host.localName === 'x3d-svg' ? host : host.querySelector('x3d-svg'))!;
  return el.shadowRoot!.querySelector('svg')?.innerHTML ?? '';
}, id);

const viewerCall = <T>(id: string, body: string): Promise<T> => page.evaluate(([i, b]) => {
  const host = document.getElementById(i!)!;
  const el = (host.localName === 'x3d-svg' ? host : host.querySelector('x3d-svg')) as any;
  return new Function('el', 'v', b!)(el, el.viewer);
}, [id, body]);

const frames = (n = 2): Promise<void> => page.evaluate((k) => new Promise<void>((r) => {
  const step = (left: number): void => { if (left === 0) r(); else requestAnimationFrame(() => step(left - 1)); };
  step(k);
}), n);

beforeAll(async () => {
  site = await serve('.', { '/page.html': PAGE, '/head.html': HEAD_PAGE, '/broken.x3d': BROKEN, '/walk.x3d': WALK }, {
    // the page arrives in two parts, split inside the block: the parser has read the element and
    // half of its block when it stops for the rest
    '/split.html': async () => (async function* () {
      yield `<!doctype html><meta charset="utf-8"><script src="dist/x3d-svg.iife.js"></script><body>
<x3d-svg id="split" width="200" height="150"><X3D><Scene><Viewpoint position="0 0 8"></Viewpoint>`;
      await new Promise((r) => setTimeout(r, 600));
      yield `<Shape><Box></Box></Shape><Transform translation="2 0 0"><Shape><Sphere></Sphere></Shape></Transform></Scene></X3D></x3d-svg></body>`;
    })(),
  });
  browser = await launch();
  mkdirSync('test-output', { recursive: true });
  page = await browser.newPage({ viewport: { width: 900, height: 900 } });
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  // the 404 of the missing scene is the browser's own console error; it is expected
  await page.goto(`${site.url}/page.html`);
  await page.waitForFunction(() => {
    const el = document.getElementById('seed') as any;
    return el?.viewer && el.viewer.stats?.drawn > 50 && el.shadowRoot.querySelectorAll('svg > g > path, svg > g > polygon, svg > g > g > path, svg > g > g > polygon').length > 0;
  });
  await page.waitForFunction(() => (document.getElementById('missing') as any)?.error);
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

const unexpected = (): string[] => consoleErrors.filter((e) => !/404|Failed to load resource/.test(e));

describe('the script tag alone', () => {
  it('draws <x3d-svg src> at its attribute size and hides the fallback content', async () => {
    const r = await page.evaluate(() => {
      const el = document.getElementById('seed')!;
      const box = el.getBoundingClientRect();
      const svg = el.shadowRoot!.querySelector('svg')!;
      const bar = el.shadowRoot!.querySelector('.toolbar')!.getBoundingClientRect();
      const pic = svg.getBoundingClientRect();
      return {
        width: box.width, height: box.height, viewBox: svg.getAttribute('viewBox'),
        bar: [bar.top - box.top, bar.height], picture: [pic.top - box.top, pic.width, pic.height],
        fallbackShown: (document.getElementById('fallback') as HTMLElement).offsetParent !== null,
        label: svg.getAttribute('aria-label'), desc: svg.querySelector('desc')?.textContent ?? '',
        tabindex: svg.getAttribute('tabindex'),
      };
    });
    expect([r.width, r.height]).toEqual([480, 360]);
    // the toolbar above, the picture below it, filling the rest
    expect(r.bar[0]).toBe(0);
    expect(r.bar[1]).toBeGreaterThan(10);
    expect(r.picture[0]).toBeCloseTo(r.bar[1]!, 0);
    expect(r.picture[1]).toBe(480);
    expect(r.picture[2]! + r.bar[1]!).toBeCloseTo(360, 0);
    expect(r.viewBox).toBe(`0 0 480 ${Math.round(r.picture[2]!)}`);
    expect(r.fallbackShown).toBe(false);
    expect(r.label).toBe('Sphere, cone, box and cylinder');
    expect(r.tabindex).toBe('0');
    expect(r.desc).toMatch(/Home resets/);
  });

  it('orbits on a drag, keeping the distance to the centre of rotation, with no console error', async () => {
    const before = await svgOf('seed');
    const d0 = await viewerCall<number>('seed', 'const p = v.camera.position, c = v.camera.centerOfRotation; return Math.hypot(p[0]-c[0], p[1]-c[1], p[2]-c[2]);');
    const box = (await page.locator('#seed').boundingBox())!;
    await page.mouse.move(box.x + 240, box.y + 200);
    await page.mouse.down();
    await page.mouse.move(box.x + 330, box.y + 230, { steps: 8 });
    await page.mouse.up();
    await frames(3);
    expect(await svgOf('seed')).not.toBe(before);
    const d1 = await viewerCall<number>('seed', 'const p = v.camera.position, c = v.camera.centerOfRotation; return Math.hypot(p[0]-c[0], p[1]-c[1], p[2]-c[2]);');
    expect(d1).toBeCloseTo(d0, 6);
    expect(unexpected()).toEqual([]);
    expect(await page.evaluate(() => (window as any).pageErrors)).toEqual([]);
  });

  it('draws full quality again once the drag ends', async () => {
    await page.waitForFunction(() => {
      const v = (document.getElementById('seed') as any).viewer;
      return v.quality === 0 && !v.transitioning && v.stats.gradients > 0;
    });
  });

  it('zooms in on the wheel', async () => {
    const distance = 'const p = v.camera.position, c = v.camera.centerOfRotation; return Math.hypot(p[0]-c[0], p[1]-c[1], p[2]-c[2]);';
    const d0 = await viewerCall<number>('seed', distance);
    const box = (await page.locator('#seed').boundingBox())!;
    await page.mouse.move(box.x + 240, box.y + 180);
    await page.mouse.wheel(0, -300);
    await frames(3);
    const d1 = await viewerCall<number>('seed', distance);
    expect(d1).toBeLessThan(d0 * 0.8);
    expect(d1).toBeGreaterThan(0);
  });

  it('moves with the keys once focused, and Home goes back to the Viewpoint', async () => {
    await page.locator('#seed').click({ position: { x: 240, y: 300 } });
    expect(await page.evaluate(() => document.getElementById('seed')!.shadowRoot!.activeElement?.localName)).toBe('svg');
    const moved = await svgOf('seed');
    await page.keyboard.press('ArrowLeft');
    await frames(2);
    const left = await svgOf('seed');
    expect(left).not.toBe(moved);
    await page.keyboard.press('Home');
    await page.waitForFunction(() => !(document.getElementById('seed') as any).viewer.transitioning);
    const home = await viewerCall<number[]>('seed', 'return [...v.camera.position];');
    expect(home[0]).toBeCloseTo(0, 6);
    expect(home[2]).toBeCloseTo(14, 6); // seed.x3d's Viewpoint: 0 1 14
    await page.locator('#seed').screenshot({ path: 'test-output/dropin-seed.png' });
  });

  it('shows a broken scene\'s error with its line and column while the scene beside it renders', async () => {
    const r = await page.evaluate(() => {
      const el = document.getElementById('broken') as any;
      const status = el.shadowRoot.querySelector('.status');
      return { text: status.textContent, role: status.getAttribute('role'), visible: !status.hidden, svg: !!el.shadowRoot.querySelector('svg'), error: el.error?.name };
    });
    expect(r.visible).toBe(true);
    expect(r.role).toBe('alert');
    expect(r.error).toBe('X3DParseError');
    expect(r.text).toMatch(/^Could not show broken\.x3dline 3, column \d+: malformed XML/);
    expect(r.svg).toBe(false);
    expect((await svgOf('seed')).length).toBeGreaterThan(1000);
    await page.locator('#broken').screenshot({ path: 'test-output/dropin-broken.png' });
  });

  it('says why a scene did not load', async () => {
    const text = await page.evaluate(() => (document.getElementById('missing') as any).shadowRoot.querySelector('.status').textContent);
    expect(text).toMatch(/Could not load missing\.x3d: the server answered 404/);
  });

  it('upgrades an inline <X3D> block in place, reading what the HTML parser did to it', async () => {
    const r = await page.evaluate(() => {
      const x3d = document.getElementById('inline')!;
      const el = x3d.querySelector('x3d-svg') as any;
      const fills = [...el.shadowRoot.querySelectorAll('svg > g > path, svg > g > polygon, svg > g > g > path, svg > g > g > polygon')].map((p: Element) => p.getAttribute('fill'));
      return { parent: el.parentElement === x3d, shapes: el.viewer.scene.shapes.length, warnings: el.warnings.length, fills, title: el.viewer.svg.getAttribute('aria-label'), desc: el.viewer.svg.querySelector('desc').textContent };
    });
    expect(r.parent).toBe(true);
    expect(r.shapes).toBe(2);
    expect(r.warnings).toBe(0);
    // <Box/> is not closed in HTML: the Appearance after it must still colour the box red
    expect(r.fills.some((f: string | null) => !!f && /^#[c-f][0-9a-f]0{4}$/.test(f))).toBe(true);
    expect(r.title).toBe('Inline box');
    expect(r.desc).toMatch(/A red box and a sphere.*Viewpoints: Near, Far\./);
  });

  it('draws an X3DOM-style block whole: self-closed nodes it does not draw swallow none of their siblings', async () => {
    const r = await page.evaluate(() => {
      const el = document.getElementById('x3domstyle')!.querySelector('x3d-svg') as any;
      const shapes = el.viewer.scene.shapes.map((s: any) => [s.geometry.nodeType, ...s.material.diffuse]);
      const drawn = el.shadowRoot.querySelectorAll('svg > g > path, svg > g > polygon, svg > g > g > path, svg > g > g > polygon').length;
      return { shapes, drawn, codes: el.warnings.map((w: { code: string; node: string }) => `${w.code} ${w.node}`) };
    });
    // the box after <Background/> <TimeSensor/> <Fog/> and the sphere after <ROUTE/>, each with its own Appearance
    expect(r.shapes).toEqual([['Box', 0, 0, 1], ['Sphere', 0, 1, 0]]);
    expect(r.drawn).toBeGreaterThan(2);
    expect(r.codes.filter((c: string) => !c.startsWith('unsupported-node'))).toEqual([]);
  });

  it('animates a Viewpoint switch from the toolbar menu', async () => {
    const z = 'return v.camera.position[2];';
    expect(await viewerCall<number>('inline', z)).toBeCloseTo(6, 9);
    const select = page.locator('#inline x3d-svg').locator('select[aria-label=Viewpoint]');
    await select.selectOption({ label: 'Far' });
    const seen: number[] = [];
    for (let i = 0; i < 60; i++) {
      seen.push(await viewerCall<number>('inline', z));
      if (!(await viewerCall<boolean>('inline', 'return v.transitioning;'))) break;
      await frames(1);
    }
    expect(seen.some((s) => s > 6.5 && s < 19.5)).toBe(true); // frames between the two
    expect(await viewerCall<number>('inline', z)).toBeCloseTo(20, 9);
    expect(await viewerCall<number>('inline', 'return v.viewpoint;')).toBe(1);
    expect(await page.evaluate(() => document.querySelector('#inline x3d-svg')!.shadowRoot!.querySelector('[aria-live]')!.textContent)).toBe('Viewpoint: Far');
  });

  it('walks in WALK mode, loading its code only then, and keeps the height and the up vector', async () => {
    await page.waitForFunction(() => (document.getElementById('walk') as any).viewer?.mode === 'WALK');
    const loaded = await page.evaluate(() => performance.getEntriesByType('resource').some((e) => e.name.endsWith('/dist/x3d-svg.travel.js')));
    expect(loaded).toBe(true);
    const start = await viewerCall<number[]>('walk', 'return [...v.camera.position];');
    const box = (await page.locator('#walk').boundingBox())!;
    await page.mouse.move(box.x + 160, box.y + 120);
    await page.mouse.down();
    await page.mouse.move(box.x + 170, box.y + 40, { steps: 4 }); // up and a little right: ahead, turning right
    await page.waitForTimeout(400);
    await page.mouse.up();
    await frames(2);
    const end = await viewerCall<number[]>('walk', 'return [...v.camera.position];');
    const up = await viewerCall<number[]>('walk', 'const u = new Float64Array(3); v.camera.up(u); return [...u];');
    expect(end[2]).toBeLessThan(start[2]! - 0.3); // walked ahead (−z)
    expect(end[1]).toBeCloseTo(start[1]!, 9); // same height
    expect(up[1]).toBeCloseTo(1, 9); // level: no pitch or roll
    expect(unexpected()).toEqual([]);
    await page.screenshot({ path: 'test-output/dropin-page.png' });
  });
});

describe('layout and focus', () => {
  it('follows its size when CSS changes it', async () => {
    await page.evaluate(() => { document.getElementById('seed')!.style.width = '300px'; });
    await page.waitForFunction(() => document.getElementById('seed')!.shadowRoot!.querySelector('svg')!.getAttribute('viewBox')!.startsWith('0 0 300 '));
    await page.evaluate(() => { document.getElementById('seed')!.style.width = ''; });
    await page.waitForFunction(() => document.getElementById('seed')!.shadowRoot!.querySelector('svg')!.getAttribute('viewBox')!.startsWith('0 0 480 '));
  });

  it('can be reached with Tab and shows that it has focus', async () => {
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    const outline = async (): Promise<string> => page.evaluate(() => {
      const svg = document.getElementById('seed')!.shadowRoot!.querySelector('svg')!;
      return getComputedStyle(svg).outlineStyle;
    });
    expect(await outline()).toBe('none');
    // Tab through the page until the picture (inside the element's shadow tree) has focus
    for (let i = 0; i < 20; i++) {
      await page.keyboard.press('Tab');
      const on = await page.evaluate(() => document.getElementById('seed')!.shadowRoot!.activeElement?.localName ?? null);
      if (on === 'svg') break;
    }
    expect(await page.evaluate(() => document.getElementById('seed')!.shadowRoot!.activeElement?.localName)).toBe('svg');
    expect(await outline()).toBe('solid');
  });
});

const HEAD_PAGE = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<script src="dist/x3d-svg.iife.js"></script>
<body>
<x3d-svg id="nested" width="200" height="150"><X3D><Scene><Shape><Sphere></Sphere></Shape></Scene></X3D></x3d-svg>
<x3d-svg id="changing" src="scenes/timing-cone.x3d" width="200" height="150"></x3d-svg>
</body>`;

describe('with the script in <head>', () => {
  it('reads an <X3D> block inside <x3d-svg> that the parser reaches after the element is defined', async () => {
    const p = await browser.newPage();
    const errors: string[] = [];
    p.on('pageerror', (e) => errors.push(String(e)));
    await p.goto(`${site.url}/head.html`);
    await p.waitForFunction(() => (document.getElementById('nested') as any).viewer?.scene?.shapes.length === 1);
    expect(await p.evaluate(() => (document.getElementById('nested') as any).error)).toBeNull();

    // a load replaced by a newer one still settles its `ready`, and the newer one wins
    const r = await p.evaluate(async () => {
      const el = document.getElementById('changing') as any;
      await el.ready;
      el.setAttribute('src', 'nowhere/missing.x3d');
      const first = el.ready;
      el.setAttribute('src', 'scenes/seed.x3d');
      await first;
      await el.ready;
      return { shapes: el.viewer.scene.shapes.length, error: el.error, status: el.shadowRoot.querySelector('.status').hidden };
    });
    expect(r).toEqual({ shapes: 4, error: null, status: true });
    expect(errors).toEqual([]);
    await p.close();
  });

  it('reads the whole block when the page arrives in parts, split inside it', async () => {
    const p = await browser.newPage();
    const errors: string[] = [];
    p.on('pageerror', (e) => errors.push(String(e)));
    await p.goto(`${site.url}/split.html`, { waitUntil: 'commit' });
    // the first part is parsed: the element is there, with half of its block
    await p.waitForFunction(() => document.getElementById('split')?.querySelector('Viewpoint, viewpoint'));
    await p.waitForFunction(() => (document.getElementById('split') as any)?.viewer?.scene);
    expect(await p.evaluate(() => (document.getElementById('split') as any).viewer.scene.shapes.length)).toBe(2);
    expect(await p.evaluate(() => (document.getElementById('split') as any).error)).toBeNull();
    expect(errors).toEqual([]);
    await p.close();
  });
});
