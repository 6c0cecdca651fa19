// Outlines anti-aliased once (pipeline/outlines.ts), in Debian's headless
// Chromium: small shiny spheres and cylinders, each polygon of which the
// browser anti-aliases on its own, cover what their exact silhouettes
// cover. The covered share of each pixel is read from the picture drawn
// before black and before white; the exact one is cast (4 × 4 rays a
// pixel, primitives exactly: test/reference/raycast.mjs).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { parseXml } from '../helpers/parse.js';
import { launch, serve } from '../helpers/browser.js';
import { raycast } from '../reference/raycast.mjs';

const W = 320, H = 240;
const PAGE = `<!doctype html><meta charset="utf-8"><body style="margin:0"><div id="out"></div><script src="/dist/x3d-svg.iife.js"></script></body>`;

let browser: Browser;
let page: Page;
let site: Awaited<ReturnType<typeof serve>>;

beforeAll(async () => {
  site = await serve('.', { '/outlines.html': PAGE });
  browser = await launch();
  page = await browser.newPage({ viewport: { width: W, height: H } });
  await page.goto(`${site.url}/outlines.html`);
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

function scene(sky: string): string {
  let shapes = '';
  for (let i = 0; i < 6; i++) {
    const geometry = i % 2 === 0 ? '<Sphere radius="0.6"/>' : '<Cylinder radius="0.45" height="1.1"/>';
    shapes += `<Transform translation="${(i - 2.5) * 1.45} ${(i % 3) * 0.3 - 0.3} 0" rotation="1 0.3 0 ${0.4 * i}"><Shape><Appearance>`
      + `<Material diffuseColor="0.5 0.1 0.1" specularColor="1 1 1" shininess="${0.1 + 0.15 * i}"/></Appearance>${geometry}</Shape></Transform>`;
  }
  return `<X3D><Scene><Viewpoint position="0 0 10"/><DirectionalLight direction="-0.3 -0.4 -1"/>${sky}${shapes}</Scene></X3D>`;
}

/** The picture's covered share per pixel, drawn by Chromium with these options. */
async function coverage(options: object): Promise<Float32Array> {
  const shot = async (text: string): Promise<Uint8Array> => {
    await page.evaluate(([t, o, w, h]) => {
      document.getElementById('out')!.innerHTML = (window as any).X3DSVG.renderToString(t, { width: w, height: h, ...(o as object) });
    }, [text, options, W, H] as const);
    return PNG.sync.read(await page.locator('#out svg').screenshot()).data;
  };
  const black = await shot(scene('')), white = await shot(scene('<Background skyColor="1 1 1"/>'));
  const a = new Float32Array(W * H);
  for (let i = 0; i < W * H; i++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d += white[i * 4 + c]! - black[i * 4 + c]!;
    a[i] = Math.min(1, Math.max(0, 1 - d / 765));
  }
  return a;
}

describe('small round shapes in Chromium', () => {
  it('cover what their exact silhouettes cover, rim pixels too, where drawn face by face they come out fat', async () => {
    const state = new SceneState(parseXml(scene('')));
    const r = new Renderer(state);
    r.render(cameraFor(state), W, H);
    const exact = raycast(state, cameraFor(state), W, H, { samples: 4, meshOf: (s: { id: number }) => r.meshOf(s.id) }).coverage as Float32Array;
    /** Σ|a − exact| / Σ max(a, exact), and the covered area over the exact one. */
    const measure = (a: Float32Array): { mismatch: number; area: number } => {
      let only = 0, union = 0, area = 0, want = 0;
      for (let i = 0; i < W * H; i++) {
        only += Math.abs(a[i]! - exact[i]!);
        union += Math.max(a[i]!, exact[i]!);
        area += a[i]!;
        want += exact[i]!;
      }
      return { mismatch: only / union, area: area / want };
    };
    const masked = measure(await coverage({})), faceByFace = measure(await coverage({ outlineMasks: false }));
    // the cast's own 4 × 4 samples a pixel leave about 0.3 % on outlines this long
    expect(masked.mismatch).toBeLessThan(0.008);
    expect(Math.abs(masked.area - 1)).toBeLessThan(0.004);
    // each face anti-aliased on its own, the rim pixels' partial coverages add up
    expect(faceByFace.area - 1).toBeGreaterThan(0.008);
    expect(faceByFace.mismatch).toBeGreaterThan(2 * masked.mismatch);
  }, 60_000);
});
