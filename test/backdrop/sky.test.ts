// The Background's sky and ground (ISO/IEC 19775-1, 24.2.1 and 24.4.1)
// against the formula, pixel by pixel: at every sampled point of the
// picture, the colour drawn must be within the shading tolerance (1.5/255
// per channel) of the colour the spec gives to some direction within
// 0.5 px of that point — which holds exactly when the flat bands are within
// the tolerance and their edges (conics on screen) within 0.5 px of where
// they belong. Cameras look up, down, level, rolled, narrow and wide, and
// a Background turned by its Transform.
import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/math/mat4.js';
import * as quat from '../../src/math/quat.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { BACKDROP } from '../../src/backdrop/sky.js';
import type { Frame } from '../../src/pipeline/frame.js';
import { parseXml, x3d } from '../helpers/parse.js';

const W = 160, H = 120;
const TOLERANCE = 1.5 / 255;

/** The spec's colour at angle a from the pole, written here from 24.4.1 (independent of backdrop/bands.ts). */
function specColor(colors: number[], angles: number[], a: number): number[] {
  const n = angles.length + 1;
  const at = (i: number): number[] => colors.slice(i * 3, i * 3 + 3);
  if (a <= 0) return at(0);
  for (let i = 1; i < n; i++) {
    const a0 = i === 1 ? 0 : angles[i - 2]!, a1 = angles[i - 1]!;
    if (a <= a1) {
      const t = a1 > a0 ? (a - a0) / (a1 - a0) : 1;
      return [0, 1, 2].map((c) => at(i - 1)[c]! * (1 - t) + at(i)[c]! * t);
    }
  }
  return at(n - 1);
}

interface Case {
  name: string;
  background: string;
  viewpoint: string;
  around?: string;
}

function render(c: Case, w = W, h = H): { frame: Frame; reference: (x: number, y: number) => number[]; angle: (x: number, y: number) => number; state: SceneState } {
  const bg = `<Background ${c.background}/>`;
  const text = x3d(`<Viewpoint ${c.viewpoint}/>${c.around ? `<Transform ${c.around}>${bg}</Transform>` : bg}`);
  const state = new SceneState(parseXml(text));
  const renderer = new Renderer(state);
  const camera = cameraFor(state);
  renderer.render(camera, w, h);
  const node = state.background!.node;
  const world = state.worldOf(mat4.create(), state.background!.parent);
  const f = Math.min(w, h) / 2 / Math.tan(camera.fieldOfView / 2);
  const d = new Float64Array(3);
  const ground = node.groundColor.length / 3 > node.groundAngle.length;
  /** The angle from the Background's zenith of the ray through (x, y). */
  const angle = (x: number, y: number): number => {
    quat.rotateInto(d, 0, camera.orientation, (x - w / 2) / f, -(y - h / 2) / f, -1);
    // into the Background's coordinates: the transpose of its rotation
    const ly = world[4]! * d[0]! + world[5]! * d[1]! + world[6]! * d[2]!;
    const len = Math.hypot(world[4]!, world[5]!, world[6]!) * Math.hypot(d[0]!, d[1]!, d[2]!);
    return Math.acos(Math.max(-1, Math.min(1, ly / len)));
  };
  const reference = (x: number, y: number): number[] => {
    const phi = angle(x, y);
    if (ground && phi >= Math.PI / 2) return specColor(node.groundColor, node.groundAngle, Math.PI - phi);
    return specColor(node.skyColor, node.skyAngle, phi);
  };
  return { frame: renderer.frame, reference, angle, state };
}

/** Whether (x, y) is inside polygon p (even-odd: a keyhole's cut has no inside). */
function inside(frame: Frame, p: number, x: number, y: number): boolean {
  const xy = frame.xy, a = frame.start[p]!, b = frame.start[p + 1]!;
  let hit = false;
  for (let v = a, w = b - 1; v < b; w = v++) {
    const xv = xy[v * 2]!, yv = xy[v * 2 + 1]!, xw = xy[w * 2]!, yw = xy[w * 2 + 1]!;
    if ((yv > y) !== (yw > y) && x < ((xw - xv) * (y - yv)) / (yw - yv) + xv) hit = !hit;
  }
  return hit;
}

/** The backdrop polygons that hold (x, y), back to front. */
function covering(frame: Frame, x: number, y: number): number[] {
  const out: number[] = [];
  for (let i = 0; i < frame.count; i++) {
    const p = frame.order[i]!;
    if (frame.shape[p] === BACKDROP && inside(frame, p, x, y)) out.push(p);
  }
  return out;
}

const rgb = (c: number): number[] => [(c >> 16) & 255, (c >> 8) & 255, c & 255].map((v) => v / 255);

/** Largest, over the samples, of the least error within 0.5 px (see the header), of the topmost band; and how many samples nothing covered. */
function measure(c: Case, samples = 1500): { worst: number; uncovered: number; polygons: number } {
  const { frame, reference } = render(c);
  let seed = 12345;
  const random = (): number => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32);
  let worst = 0, uncovered = 0;
  for (let s = 0; s < samples; s++) {
    const x = random() * W, y = random() * H;
    const cover = covering(frame, x, y);
    if (cover.length === 0) { uncovered++; continue; }
    const drawn = rgb(frame.color[cover[cover.length - 1]!]!);
    let least = Infinity;
    for (let k = 0; k <= 24; k++) {
      const r = k === 0 ? 0 : 0.5, t = (2 * Math.PI * k) / 24;
      const ref = reference(x + r * Math.cos(t), y + r * Math.sin(t));
      least = Math.min(least, Math.max(...ref.map((v, ch) => Math.abs(v - drawn[ch]!))));
    }
    worst = Math.max(worst, least);
  }
  return { worst, uncovered, polygons: frame.stats.backdrop };
}

const SKY_AND_GROUND = 'skyColor="0 0.1 0.5, 0.3 0.5 0.9, 0.9 0.9 1" skyAngle="1.2 1.57" '
  + 'groundColor="0.1 0.2 0.05, 0.3 0.4 0.2, 0.6 0.55 0.4" groundAngle="0.9 1.5"';
const SKY_ONLY = 'skyColor="1 1 0.6, 0.2 0.6 1, 0.9 0.3 0.1, 0.1 0 0.2" skyAngle="0.8 1.9 2.6"';

const CASES: Case[] = [
  { name: 'level, looking a little up', background: SKY_AND_GROUND, viewpoint: 'orientation="1 0 0 0.25"' },
  { name: 'looking steeply down, rolled, wide', background: SKY_AND_GROUND, viewpoint: 'orientation="0.6 0.2 0.3 -1.2" fieldOfView="1.4"' },
  { name: 'looking up near the zenith', background: SKY_AND_GROUND, viewpoint: 'orientation="1 0.2 0 1.3" fieldOfView="1.2"' },
  { name: 'a sky below the horizon, very wide and rolled', background: SKY_ONLY, viewpoint: 'orientation="0.3 0.1 1 0.7" fieldOfView="2.6"' },
  { name: 'a sky below the horizon, looking at the nadir', background: SKY_ONLY, viewpoint: 'orientation="1 0 0 -1.5707963" fieldOfView="1.9"' },
  { name: 'narrow, at the horizon', background: SKY_AND_GROUND, viewpoint: 'orientation="1 0 0 0.01" fieldOfView="0.2"' },
  { name: 'a Background turned by its Transform', background: SKY_AND_GROUND, viewpoint: 'orientation="0 1 0 0.5"', around: 'rotation="0.2 0 1 0.6"' },
  { name: 'see-through', background: `${SKY_AND_GROUND} transparency="0.4"`, viewpoint: 'orientation="0 0 1 0.4" fieldOfView="1.3"' },
  { name: 'see-through, a sky below the horizon', background: `${SKY_ONLY} transparency="0.5"`, viewpoint: 'orientation="0.3 0.1 1 0.7" fieldOfView="2.6"' },
];

describe('the Background\'s sky and ground', () => {
  for (const c of CASES) {
    it(`${c.name}: within 1.5/255 of the formula, edges within 0.5 px`, () => {
      const m = measure(c);
      expect(m.polygons).toBeGreaterThan(3);
      expect(m.uncovered).toBe(0);
      expect(m.worst).toBeLessThanOrEqual(TOLERANCE + 1e-9);
    });
  }

  it('draws each band edge within 0.5 px of its conic, in a large wide picture', () => {
    // vertices on the rim lie on their cone; a chord's middle is off it by at most 0.5 px
    let chords = 0, worst = 0;
    for (const c of CASES.filter((k) => !k.background.includes('transparency'))) {
      const w = 1200, h = 900;
      const { frame, angle } = render(c, w, h);
      const onBorder = (x: number, y: number): boolean => x <= -1 + 1e-6 || y <= -1 + 1e-6 || x >= w + 1 - 1e-6 || y >= h + 1 - 1e-6;
      for (let p = 0; p < frame.count; p++) {
        if (frame.shape[p] !== BACKDROP) continue;
        const a = frame.start[p]!, n = frame.start[p + 1]! - a;
        for (let i = 0; i < n; i++) {
          const x0 = frame.xy[(a + i) * 2]!, y0 = frame.xy[(a + i) * 2 + 1]!;
          const j = (i + 1) % n, x1 = frame.xy[(a + j) * 2]!, y1 = frame.xy[(a + j) * 2 + 1]!;
          if (onBorder(x0, y0) || onBorder(x1, y1)) continue;
          const beta = angle(x0, y0);
          expect(angle(x1, y1)).toBeCloseTo(beta, 6);
          const mx = (x0 + x1) / 2, my = (y0 + y1) / 2, e = 1e-3;
          const g = Math.hypot(angle(mx + e, my) - angle(mx - e, my), angle(mx, my + e) - angle(mx, my - e)) / (2 * e);
          worst = Math.max(worst, Math.abs(angle(mx, my) - beta) / g);
          chords++;
        }
      }
    }
    expect(chords).toBeGreaterThan(1000);
    expect(worst).toBeLessThanOrEqual(0.5);
    expect(worst).toBeGreaterThan(0.01); // the chords are no finer than they need be
  });

  it('an error just past the tolerance is caught: a 4/255 sky band fails the same measure', () => {
    // the measure itself can fail: with a tolerance of 8 steps the bands are coarser than 1.5/255
    const { frame, reference } = render(CASES[0]!);
    void reference;
    const coarse = new Renderer(new SceneState(parseXml(x3d(`<Viewpoint orientation="1 0 0 0.25"/><Background ${SKY_AND_GROUND}/>`))), { shadingTolerance: 8 });
    const state = coarse.scene;
    coarse.render(cameraFor(state), W, H);
    expect(coarse.frame.stats.backdrop).toBeLessThan(frame.stats.backdrop);
    let worst = 0;
    for (let y = 0.5; y < H; y += 2) {
      const cover = covering(coarse.frame, W / 2, y);
      const drawn = rgb(coarse.frame.color[cover[cover.length - 1]!]!);
      worst = Math.max(worst, Math.max(...reference(W / 2, y).map((v, ch) => Math.abs(v - drawn[ch]!))));
    }
    expect(worst).toBeGreaterThan(TOLERANCE * 1.5);
  });

  it('composites a see-through Background as one group: the page shows through once, in every writer and style', async () => {
    const text = x3d(`<Viewpoint orientation="1 0 0 0.25"/><Background ${SKY_AND_GROUND} transparency="0.4"/><Shape><Box/></Shape>`);
    const out = renderSvg(text, { width: 64, height: 48, parser: 'xml' });
    // no background rectangle under it, and the bands (opaque, nested) in one group of opacity 0.6
    expect(out.svg).not.toMatch(/<rect/);
    const group = /<g opacity="0.6">((?:<polygon[^>]*\/>\n?)+)<\/g>/.exec(out.svg.replace(/\n/g, ''));
    expect(group).not.toBeNull();
    expect(group![1]!.match(/<polygon/g)!.length).toBe(out.stats.backdrop);
    expect(group![1]).not.toMatch(/fill-opacity/);
    // the regions style: each band's visible part once, with the opacity on it
    const regions = renderSvg(text, { width: 64, height: 48, parser: 'xml', style: 'regions' }).svg;
    expect(regions).toMatch(/fill-opacity="0.6"/);
    // the live writer: the same group, apart from the batched polygons
    const { JSDOM } = await import('jsdom');
    const { SvgDomWriter } = await import('../../src/svg/dom.js');
    const dom = new JSDOM('<svg xmlns="http://www.w3.org/2000/svg"></svg>', { contentType: 'image/svg+xml' });
    const svg = dom.window.document.documentElement as unknown as SVGSVGElement;
    const state = new SceneState(parseXml(text));
    const r = new Renderer(state);
    r.render(cameraFor(state), 64, 48);
    new SvgDomWriter(svg).write(r.frame, 1, null, '');
    const live = svg.querySelector('g[opacity="0.6"]')!;
    expect(live.querySelectorAll('polygon:not([display])').length).toBe(r.frame.stats.backdrop);
    expect(svg.querySelectorAll('polygon:not([display]), path:not([display])').length).toBeGreaterThan(r.frame.stats.backdrop);
  });

  it('draws no bands for a sky of one colour, nor when the background option replaces the Background', () => {
    const one = render({ name: '', background: 'skyColor="0.2 0.4 1"', viewpoint: '' });
    expect(one.frame.stats.backdrop).toBe(0);
    const text = x3d(`<Background ${SKY_AND_GROUND}/><Shape><Box/></Shape>`);
    const own = renderSvg(text, { width: 64, height: 48, parser: 'xml' });
    expect(own.stats.backdrop).toBeGreaterThan(3);
    const replaced = renderSvg(text, { width: 64, height: 48, parser: 'xml', background: '#ffffff' });
    expect(replaced.stats.backdrop).toBe(0);
    expect(replaced.svg).toContain('fill="#ffffff"');
  });

  it('keeps the bands as regions in the regions style, and leaves them out of pen and ink (paper)', () => {
    const text = x3d(`<Viewpoint orientation="1 0 0 0.25"/><Background ${SKY_AND_GROUND}/><Shape><Box/></Shape>`);
    const regions = renderSvg(text, { width: 64, height: 48, parser: 'xml', style: 'regions' }).svg;
    const ink = renderSvg(text, { width: 64, height: 48, parser: 'xml', style: 'pen-and-ink' }).svg;
    // a ground colour at the horizon: 0.6 0.55 0.4
    expect(regions).toContain('#998c66');
    expect(ink).not.toContain('#998c66');
  });

  it('warns of angles that decrease and of colours that do not match the angles', () => {
    const scene = parseXml(x3d('<Background skyColor="0 0 1, 1 1 1" skyAngle="1.2 0.9" groundColor="0 1 0" groundAngle="0.5"/>'));
    expect(scene.warnings.map((w) => [w.code, w.field])).toEqual([
      ['bad-value', 'skyAngle'], ['bad-value', 'skyColor'], ['bad-value', 'groundColor'],
    ]);
    expect(scene.warnings[1]!.message).toContain('the sky is drawn in its first colour');
    expect(scene.warnings[2]!.message).toContain('no ground');
  });
});

describe('a Background of very many angles', () => {
  it('is drawn with at most MAX_BANDS bands, and the parser says so', async () => {
    const { MAX_BANDS } = await import('../../src/x3d/nodes.js');
    const n = 20_000;
    const angles = Array.from({ length: n }, (_, i) => ((i + 1) * Math.PI) / (n + 1)).join(' ');
    const colors = Array.from({ length: n + 1 }, (_, i) => (i % 2 ? '1 1 1' : '0 0 0')).join(', ');
    const scene = parseXml(x3d(`<Viewpoint orientation="1 0 0 0.3"/><Background skyColor="${colors}" skyAngle="${angles}"/>`));
    expect(scene.warnings.map((w) => [w.code, w.field])).toEqual([['unsupported-value', 'skyAngle']]);
    const r = new Renderer(new SceneState(scene));
    r.render(cameraFor(r.scene), 200, 150);
    expect(r.frame.stats.backdrop).toBeGreaterThan(10);
    expect(r.frame.stats.backdrop).toBeLessThanOrEqual(MAX_BANDS + 1);
  });
});
