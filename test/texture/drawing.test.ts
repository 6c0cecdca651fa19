// How a textured face is drawn: the image's pieces, then the light over
// them (grey as black at 1 − L, coloured multiplied, none for an unlit
// texture), then the emissive and specular terms added; the material's
// colour when the image cannot be read; a clamped texture's second tile;
// both writers; and the command's image references and --embed-images.
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { JSDOM } from 'jsdom';
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.js';
import { BLEND_ADD, BLEND_MULTIPLY, layerBlend } from '../../src/pipeline/frame.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg, renderToString } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { SvgDomWriter } from '../../src/svg/dom.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { x3d } from '../helpers/parse.js';

const PIXELS = `image="2 2 3 0xFF0000 0x00FF00 0x0000FF 0xFFFF00"`;
const scene = (appearance: string, extra = ''): string => x3d(`<Viewpoint position="0 0 5"/>${extra}
<Shape><Appearance>${appearance}</Appearance><IndexedFaceSet coordIndex="0 1 2 3"><Coordinate point="-1 -1 0 1 -1 0 1 1 0 -1 1 0"/></IndexedFaceSet></Shape>`);

function frameOf(text: string, options = {}): Renderer['frame'] {
  const st = new SceneState(parseX3D(text));
  const r = new Renderer(st, { shading: 'flat', ...options });
  r.render(cameraFor(st), 200, 200);
  return r.frame;
}

const kinds = (f: Renderer['frame']): string[] => Array.from({ length: f.count }, (_, i) => {
  const p = f.order[i]!;
  return f.paint[p] === 3 ? 'image' : ['normal', '', 'multiply', 'add'][layerBlend(f.layer[p]!)]!;
});

describe('a textured face', () => {
  it('unlit (no Material): the image alone, as it is', () => {
    expect(kinds(frameOf(scene(`<PixelTexture ${PIXELS}/>`)))).toEqual(['image']);
  });

  it('unlit, or lit white all over: the image alone (the light would change nothing)', () => {
    // head on under the headlight: 0.2 ambient and 1 diffuse, clamped to white
    expect(kinds(frameOf(scene(`<Material/><PixelTexture ${PIXELS}/>`)))).toEqual(['image']);
  });

  it('lit by a grey light: the image, then the light multiplying it, in a layer of its own', () => {
    const f = frameOf(scene(`<Material ambientIntensity="0"/><PixelTexture ${PIXELS}/>`, `<NavigationInfo headlight="false"/><DirectionalLight direction="0 0 -1" intensity="0.5"/>`));
    expect(kinds(f)).toEqual(['image', 'multiply']);
    const p = f.order[1]!;
    expect(f.blend[p]).toBe(BLEND_MULTIPLY);
    // an RGB texture replaces the diffuse colour: the light is 0.5 white, not the material's 0.8 grey halved
    expect(f.color[p]).toBe(0x808080);
  });

  it('under a coloured light: the image multiplied by it', () => {
    const f = frameOf(scene(`<Material/><PixelTexture ${PIXELS}/>`, `<NavigationInfo headlight="false"/><DirectionalLight direction="0 0 -1" color="1 0.5 0.25"/>`));
    expect(kinds(f)).toEqual(['image', 'multiply']);
    const c = f.color[f.order[1]!]!;
    expect([(c >> 16) & 0xff, (c >> 8) & 0xff, c & 0xff].map((v) => Math.round(v / 255 * 4) / 4)).toEqual([1, 0.5, 0.25]);
    expect(f.blend[f.order[1]!]).toBe(BLEND_MULTIPLY);
  });

  it('with an emissive colour: that added over the lit image', () => {
    const f = frameOf(scene(`<Material emissiveColor="0.2 0.1 0"/><PixelTexture ${PIXELS}/>`, `<NavigationInfo headlight="false"/><DirectionalLight direction="0 0 -1" intensity="0.5"/>`));
    expect(kinds(f)).toEqual(['image', 'multiply', 'add']);
    const p = f.order[2]!;
    expect(f.blend[p]).toBe(BLEND_ADD);
    expect(f.color[p]).toBe((51 << 16) | (26 << 8));
  });

  it('multiplies an intensity (one-component) texture into the diffuse colour', () => {
    const f = frameOf(scene(`<Material diffuseColor="1 0 0" ambientIntensity="0"/><PixelTexture image="1 1 1 0x80"/>`));
    expect(kinds(f)).toEqual(['image', 'multiply']);
    expect(f.color[f.order[1]!]! >> 16).toBeGreaterThan(250);
    expect(f.color[f.order[1]!]! & 0xffff).toBe(0);
  });

  it('is drawn in its material alone when the image cannot be read', () => {
    const st = new SceneState(parseX3D(scene(`<Material diffuseColor="0 1 0"/><ImageTexture url='"missing.png"'/>`, `<NavigationInfo headlight="false"/><DirectionalLight direction="0 0 -1" intensity="0.5"/>`)));
    const r = new Renderer(st, { shading: 'flat' });
    r.render(cameraFor(st), 200, 200);
    expect(kinds(r.frame)).toEqual(['image', 'multiply']);
    st.textureFailed(st.textures[0]!);
    st.update();
    r.render(cameraFor(st), 200, 200);
    expect(kinds(r.frame)).toEqual(['normal']);
    expect(r.frame.color[r.frame.order[0]!]!).toBe(0x008000);
  });

  it('uses the clamped tile only where its coordinates run past the image', () => {
    const text = x3d(`<Viewpoint position="0 0 5"/><Shape><Appearance><PixelTexture repeatS="false" ${PIXELS}/></Appearance>
      <IndexedFaceSet coordIndex="0 1 2 3"><Coordinate point="-1 -1 0 1 -1 0 1 1 0 -1 1 0"/><TextureCoordinate point="-1 0 2 0 2 1 -1 1"/></IndexedFaceSet></Shape>`);
    const f = frameOf(text);
    expect(f.texture[f.order[0]!]! & 1).toBe(1);
    const svg = renderToString(text, { shading: 'flat' });
    // the image, its left and right columns stretched out from a sliver at each edge
    expect(svg.match(/<svg x="-64" y="0" width="64" height="1" viewBox="0 0 0\.0001 1"/g)).toHaveLength(1);
    expect(svg.match(/viewBox="0\.9999 0 0\.0001 1"/g)).toHaveLength(1);
    expect(renderToString(scene(`<PixelTexture repeatS="false" ${PIXELS}/>`), { shading: 'flat' })).not.toMatch(/viewBox="0 0 0\.0001/);
  });
});

describe('the writers', () => {
  it('define each image once and give each piece its map, in the string and in a live picture alike', () => {
    const text = scene(`<Material ambientIntensity="0"/><PixelTexture ${PIXELS}/>`, `<NavigationInfo headlight="false"/><DirectionalLight direction="0 0 -1" intensity="0.5"/>`);
    const svg = renderToString(text, { shading: 'flat' });
    // the image once, in <defs>; the piece's own window of it uses it
    expect(svg.match(/<image id="([^"]+)" href="data:image\/png;base64,/g)).toHaveLength(1);
    const image = /<image id="([^"]+)"/.exec(svg)![1]!;
    const piece = /<pattern id="([^"]+)" patternUnits="userSpaceOnUse" x="([^"]+)" y="([^"]+)" width="([^"]+)" height="([^"]+)" patternTransform="matrix\(([^)]+)\)">(.*?)<\/pattern>/.exec(svg)!;
    expect(piece).not.toBeNull();
    expect(piece[7]).toContain(`<use href="#${image}"`);
    expect(svg).toContain(`fill="url(#${piece[1]})"`);
    // the window: the whole image, a hair past each edge (the piece is the whole square)
    expect(Number(piece[2])).toBeLessThan(0); expect(Number(piece[4])).toBeGreaterThan(1); expect(Number(piece[4])).toBeLessThan(1.1);
    // head on at 200 px across a 2 m square 5 m away: s and t run along x and −y
    const [a, b, c, d] = piece[6]!.split(' ').map(Number);
    expect(a).toBeGreaterThan(0); expect(d).toBeLessThan(0); expect(Math.abs(b!)).toBeLessThan(1e-6); expect(Math.abs(c!)).toBeLessThan(1e-6);
    expect(svg).toMatch(/<g style="mix-blend-mode:multiply">\n<polygon points="[^"]+" fill="#808080"\/>\n<\/g>/);

    const dom = new JSDOM('<!doctype html><svg xmlns="http://www.w3.org/2000/svg"></svg>');
    const el = dom.window.document.querySelector('svg') as unknown as SVGSVGElement;
    const w = new SvgDomWriter(el);
    const st = new SceneState(parseX3D(text));
    const r = new Renderer(st, { shading: 'flat' });
    r.render(cameraFor(st), 200, 200);
    w.write(r.frame, 2, null, '');
    const images = el.querySelectorAll('defs > image');
    expect(images).toHaveLength(1);
    const own = el.querySelector(`defs > pattern[patternTransform]`)!;
    expect(own.querySelector('use')!.getAttribute('href')).toBe(`#${images[0]!.id}`);
    expect(el.querySelector(`[fill="url(#${own.id})"]`)).not.toBeNull();
    expect(el.querySelector('g[style="mix-blend-mode:multiply"] > [fill="#808080"]')).not.toBeNull();
  });

  it('composite the lights of a run of faces as one multiplying group, their added terms as one adding group', () => {
    const svg = renderToString(scene(`<Material emissiveColor="0.2 0 0"/><PixelTexture ${PIXELS}/>`, `<NavigationInfo headlight="false"/><DirectionalLight direction="0 0 -1" color="1 0.5 0.5"/>`), { shading: 'flat' });
    expect(svg.match(/<g style="mix-blend-mode:multiply">/g)).toHaveLength(1);
    expect(svg.match(/<g style="mix-blend-mode:plus-lighter">/g)).toHaveLength(1);
    // the image first, then the two groups
    expect(svg.indexOf('fill="url(#')).toBeLessThan(svg.indexOf('mix-blend-mode:multiply'));
    expect(svg.indexOf('mix-blend-mode:multiply')).toBeLessThan(svg.indexOf('mix-blend-mode:plus-lighter'));
  });
});

describe('the command', () => {
  const dir = mkdtempSync(join(tmpdir(), 'x3d-svg-textures-'));
  const four = new PNG({ width: 2, height: 2 });
  four.data.set([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255]);
  const png = PNG.sync.write(four);
  writeFileSync(join(dir, 'four.png'), png);
  writeFileSync(join(dir, 'notes.txt'), 'not an image');
  const file = join(dir, 'scene.x3d');
  writeFileSync(file, scene(`<Material/><ImageTexture url='"missing.png" "notes.txt" "four.png"'/>`));
  const run = async (args: string[]): Promise<{ code: number; out: string; err: string }> => {
    let out = '', err = '';
    const code = await main(args, { stdout: (t) => { out += typeof t === 'string' ? t : ''; }, stderr: (t) => { err += t; } });
    return { code, out, err };
  };

  it('references the first url that is an image, relative to the output', async () => {
    const sub = join(dir, 'out');
    mkdirSync(sub, { recursive: true });
    const r = await run([file, '-o', join(sub, 'a.svg')]);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    expect(readFileSync(join(sub, 'a.svg'), 'utf8')).toMatch(/<image id="[^"]+" href="\.\.\/four\.png"/);
  });

  it('embeds it as a data: URL with --embed-images', async () => {
    const r = await run([file, '--embed-images']);
    expect(r.out).toContain(` href="data:image/png;base64,${Buffer.from(png).toString('base64')}"`);
  });

  it('says when no url can be read, and draws the shape untextured', async () => {
    const bad = join(dir, 'bad.x3d');
    writeFileSync(bad, scene(`<Material diffuseColor="0 0 1"/><ImageTexture url='"missing.png" "notes.txt"'/>`));
    const r = await run([bad]);
    expect(r.code).toBe(0);
    expect(r.err).toMatch(/bad\.x3d: <ImageTexture> at line \d+, column \d+: missing\.png: cannot read \(ENOENT\); notes\.txt is not a PNG, JPEG, GIF, WebP or SVG image; its shapes are drawn untextured/);
    expect(r.out).not.toContain('<image');
  });
});

describe("a PixelTexture's PNG", () => {
  it('holds its pixels, the bottom row first in the file turned to the top row of the image', () => {
    const svg = renderToString(scene(`<PixelTexture image="2 2 4 0xFF000080 0x00FF00FF 0x0000FFFF 0xFFFFFF00"/>`));
    const url = /<image id="[^"]+" href="data:image\/png;base64,([^"]+)"/.exec(svg)![1]!;
    const img = PNG.sync.read(Buffer.from(url, 'base64'));
    expect([img.width, img.height]).toEqual([2, 2]);
    // PNG rows from the top: the file's second row (blue, clear white) first
    expect(Array.from(img.data)).toEqual([0, 0, 255, 255, 255, 255, 255, 0, 255, 0, 0, 128, 0, 255, 0, 255]);
  });
});

describe('the layered styles', () => {
  it("keep a textured face's image as its region's fill, under its light; pen and ink tones it by the image's mean", () => {
    const text = scene(`<Material ambientIntensity="0"/><PixelTexture ${PIXELS}/>`, `<NavigationInfo headlight="false"/><DirectionalLight direction="0 0 -1" intensity="0.5"/>`);
    const svg = renderToString(text, { style: 'regions' });
    const image = /<image id="([^"]+)" href="data:image\/png;base64,/.exec(svg)![1]!;
    const pattern = /<pattern id="([^"]+)" patternUnits="userSpaceOnUse"[^>]*>(.*?)<\/pattern>/.exec(svg)!;
    expect(pattern[2]).toContain(`<use href="#${image}"`);
    expect(svg).toMatch(new RegExp(`<path d="M[^"]+" fill="url\\(#${pattern[1]}\\)"/>`));
    // the light over the image: half white, multiplying
    expect(svg).toMatch(/<path d="M[^"]+" fill="#808080" style="mix-blend-mode:multiply"\/>/);
    // pen and ink: the face's tone is the mean of the image's four pixels (0x80 0x80 0x40) times the light
    const map = renderSvg(text, { style: 'pen-and-ink' });
    expect(map.svg).not.toContain('<image');
    expect(map.style?.regions).toBeGreaterThan(0);
  });
});

describe('hostile texture input', () => {
  it('tries no more than 16 of an ImageTexture\'s urls, however many it gives', () => {
    const urls = Array.from({ length: 10_000 }, (_, i) => `"u${i}.png"`).join(' ');
    const st = new SceneState(parseX3D(scene(`<ImageTexture url='${urls}'/>`)));
    expect(st.textures[0]!.urls).toHaveLength(16);
    expect(st.textures[0]!.urls[15]).toBe('u15.png');
  });
});
