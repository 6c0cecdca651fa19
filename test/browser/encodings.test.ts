// <x3d-svg src> with the other encodings in Debian's headless Chromium:
// ClassicVRML, VRML97 and X3D JSON files draw as their XML twin does; a
// VRML97 world's EXTERNPROTO file and its Inlined headerless part arrive
// over the network and join the picture, relative to the world's file.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, serve } from '../helpers/browser.js';

let browser: Browser;
let site: Awaited<ReturnType<typeof serve>>;

const XML = '<X3D><Scene><Viewpoint position="0 0 8"/><Shape><Appearance><Material diffuseColor="1 0 0"/></Appearance><Box/></Shape></Scene></X3D>';
const CLASSIC = '#X3D V3.3 utf8\nPROFILE Interchange\nViewpoint { position 0 0 8 }\nShape { appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box {} }\n';
const JSON_TEXT = JSON.stringify({ X3D: { '@version': '3.3', Scene: { '-children': [
  { Viewpoint: { '@position': [0, 0, 8] } },
  { Shape: { '-appearance': { Appearance: { '-material': { Material: { '@diffuseColor': [1, 0, 0] } } } }, '-geometry': { Box: {} } } },
] } } });

beforeAll(async () => {
  site = await serve('.', {
    '/page.html': '<!doctype html><meta charset="utf-8"><script src="/dist/x3d-svg.iife.js"></script><body></body>',
    '/w/box.x3d': XML,
    '/w/box.x3dv': CLASSIC,
    '/w/box.x3dj': JSON_TEXT,
    '/w/robot.wrl': `#VRML V2.0 utf8
      EXTERNPROTO Tint [ exposedField SFColor color ] "lib/tint.x3dv#Tint"
      Viewpoint { position 0 0 10 }
      Transform { translation -2 0 0 children Tint { color 0 0 1 } }
      Transform { translation 2 0 0 children Inline { url "parts/arm.wrl" } }`,
    '/w/lib/tint.x3dv': '#X3D V3.3 utf8\nPROTO Tint [ inputOutput SFColor color 1 1 1 ] { Shape { appearance Appearance { material Material { diffuseColor IS color } } geometry Sphere {} } }',
    // a part as CAD exporters write them: no header line; and a prototype of its own, from the same library
    '/w/parts/arm.wrl': 'EXTERNPROTO Tint [ exposedField SFColor color ] "../lib/tint.x3dv#Tint"\nTint { color 0 1 0 }',
  });
  browser = await launch();
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

/** The element's picture for `src` once `until` holds for its markup (or 10 s have passed). */
async function show(page: Page, src: string, until = '() => true'): Promise<{ svg: string; fills: string[]; error: string | null }> {
  return page.evaluate(async ([url, wait]) => {
    const el = document.createElement('x3d-svg') as HTMLElement & { ready: Promise<void>; error: Error | null };
    el.setAttribute('width', '160');
    el.setAttribute('height', '120');
    el.setAttribute('src', url!);
    document.body.append(el);
    await el.ready;
    const svg = el.shadowRoot!.querySelector('svg')!;
    const fills = (): string[] => [...svg.querySelectorAll('polygon, path')].filter((e) => e.getAttribute('display') !== 'none' && !e.closest('mask'))
      .map((e) => e.getAttribute('fill') ?? '');
    // eslint-disable-next-line no-new-func
    const done = new Function('svg', `return (${wait})(svg)`) as (svg: string) => boolean;
    for (let i = 0; i < 200 && !done(svg.innerHTML); i++) await new Promise((ok) => setTimeout(ok, 50));
    const r = { svg: svg.innerHTML.replace(/x3dsvg[0-9a-z]+-\d+/g, 'id'), fills: fills(), error: el.error?.message ?? null };
    el.remove();
    return r;
  }, [src, until]);
}

describe('<x3d-svg> with ClassicVRML, VRML97 and JSON files, in Chromium', () => {
  it('a .x3dv and a .x3dj file draw the picture of their .x3d twin', async () => {
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${site.url}/page.html`);
    const xml = await show(page, '/w/box.x3d');
    expect(xml.error).toBeNull();
    expect(xml.fills.length).toBeGreaterThan(0);
    for (const src of ['/w/box.x3dv', '/w/box.x3dj']) {
      const other = await show(page, src);
      expect(other.error, src).toBeNull();
      // the same picture, but for the accessible title, which names the file
      const untitled = (s: string): string => s.replace(/<title>[^<]*<\/title>/, '');
      expect(untitled(other.svg), src).toBe(untitled(xml.svg));
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  it("a VRML97 world draws its EXTERNPROTO's instances and its headerless Inlined part's, once their files arrive", async () => {
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${site.url}/page.html`);
    const blue = /(stop-color|fill)="#0000[4-9a-f][0-9a-f]"/i, green = /(stop-color|fill)="#00[4-9a-f][0-9a-f]00"/i;
    const r = await show(page, '/w/robot.wrl', `(svg) => ${blue}.test(svg) && ${green}.test(svg)`);
    expect(r.error).toBeNull();
    // the sphere from the EXTERNPROTO's file, blue as the instance says (shaded: gradients or blue fills)
    expect(r.svg).toMatch(blue);
    // the part's own instance, green
    expect(r.svg).toMatch(green);
    // and nothing white: the file's default colour is not the instance's
    expect(r.svg).not.toMatch(/(stop-color|fill)="#(f[0-9a-f]){3}"/i);
    expect(errors).toEqual([]);
    await page.close();
  });
});
