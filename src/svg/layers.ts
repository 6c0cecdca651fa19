/**
 * The region and pen-and-ink styles as SVG: a short list of <path>
 * elements, each holding every ring or stroke of one paint. Merging by
 * paint keeps the document small and easy to edit (one fill is one object
 * in Illustrator or Inkscape), and since the regions never overlap there is
 * no overdraw: a cutting plotter or a print shop gets each area once.
 */

import { union, type Paths64 } from '../regions/clip.js';
import { regionAt, type Illustration } from '../illustrate/pen.js';
import { SCALE, type Region, type RegionMap } from '../regions/map.js';
import { patternStyle, type SceneState } from '../scene/state.js';
import { packRgb } from '../shade/gouraud.js';
import { CoordinateTexts, escapeXml, formatNumber, hatchPattern, hexColor, opacityText } from './format.js';

export interface PathLayer {
  d: string;
  /** Fill colour, or null for none (a stroked path). */
  fill: string | null;
  fillOpacity?: string;
  stroke?: string;
  strokeWidth?: string;
  dash?: string;
}

/** A FillProperties hatch pattern the layers refer to as url(#id). */
export interface Pattern {
  readonly id: string;
  readonly style: number;
  readonly color: number;
}

/** The id of hatch style `style` in colour `color`: the same pattern always has the same id, so two pictures in one page cannot disagree. */
export function patternId(style: number, color: number): string {
  return `x3dsvg-hatch${style}-${hexColor(color).slice(1)}`;
}

/**
 * One path per fill colour (and opacity): the union of that fill's
 * regions. Shapes with FillProperties hatched get their hatch pattern over
 * their regions, one path per pattern. See-through shapes (transparent, or
 * unfilled and hatched) come last, over the regions behind them, a path per
 * shape and fill so their order holds.
 */
export function regionLayers(map: RegionMap, digits: number, scene: SceneState): { layers: PathLayer[]; patterns: Pattern[] } {
  const patterns = new Map<string, Pattern>();
  const layersOf = (list: readonly Region[], byShape: boolean): PathLayer[] => {
    const groups = new Map<string, { fill: string; alpha: number; rings: Paths64 }>();
    const add = (key: string, fill: string, alpha: number, rings: Paths64): void => {
      let g = groups.get(key);
      if (!g) groups.set(key, g = { fill, alpha, rings: [] });
      for (const r of rings) g.rings.push(r);
    };
    const hatches: [string, string, number, Paths64][] = [];
    for (const rg of list) {
      const f = scene.shapes[rg.shape]!.fill, own = byShape ? `${rg.shape}:` : '';
      if (f.filled) add(`${own}${rg.color}/${rg.alpha}`, hexColor(rg.color), rg.alpha, rg.rings);
      if (f.hatched) {
        const rgb = packRgb(f.hatchColor, 0);
        const style = patternStyle(f), id = patternId(style, rgb);
        if (!patterns.has(id)) patterns.set(id, { id, style, color: rgb });
        hatches.push([own, id, rg.alpha, rg.rings]);
      }
    }
    // the hatching over the fills, as the shaded style draws it over each polygon
    for (const [own, id, alpha, rings] of hatches) add(`${own}#${id}/${alpha}`, `url(#${id})`, alpha, rings);
    const out: PathLayer[] = [];
    for (const g of groups.values()) {
      const merged = g.rings.length > 1 ? union(g.rings) : g.rings;
      const op = opacityText(g.alpha);
      out.push({ d: ringsPath(merged, digits), fill: g.fill, ...(op ? { fillOpacity: op } : {}) });
    }
    return out;
  };
  // the partition, then what lies over it: each see-through shape by itself, back to front
  const layers = [...layersOf(map.regions, false), ...layersOf(map.overlays, true)];
  return { layers, patterns: [...patterns.values()] };
}

/** The illustration's layers: solid fills, then tone strokes by ink, then outlines by width, line type and ink. */
export function inkLayers(ill: Illustration, map: RegionMap, digits: number): PathLayer[] {
  const out: PathLayer[] = [];
  const solids = new Map<number, Paths64>();
  for (const s of ill.solid) {
    let r = solids.get(s.ink);
    if (!r) solids.set(s.ink, r = []);
    for (const ring of regionAt(map, s.region).rings) r.push(ring);
  }
  for (const [ink, rings] of solids) out.push({ d: ringsPath(union(rings), digits), fill: hexColor(ink) });

  const byInk = new Map<number, string[]>();
  const { points, start } = ill;
  // number texts are most of the work: each distinct value is formatted once
  const k = 10 ** digits, reach = Math.max(ill.width, ill.height);
  const absolute = texts(k, -reach, 2 * reach), relative = texts(k, -RELATIVE_PX, RELATIVE_PX);
  for (let s = 0; s < ill.strokeCount; s++) {
    const ink = ill.strokeInk[s]!;
    let parts = byInk.get(ink);
    if (!parts) byInk.set(ink, parts = []);
    // relative moves between rounded points: shorter text, and no rounding error adds up
    const a = start[s]!, b = start[s + 1]!;
    let px = Math.round(points[a * 2]! * k), py = Math.round(points[a * 2 + 1]! * k);
    let d = 'M' + absolute.text(px) + ' ' + absolute.text(py) + 'l';
    for (let v = a + 1; v < b; v++) {
      const x = Math.round(points[v * 2]! * k), y = Math.round(points[v * 2 + 1]! * k);
      const dx = relative.text(x - px), dy = relative.text(y - py);
      d += (v > a + 1 && x >= px ? ' ' : '') + dx + (y < py ? '' : ' ') + dy;
      px = x;
      py = y;
    }
    parts.push(d + 'z');
  }
  for (const [ink, parts] of byInk) out.push({ d: parts.join(''), fill: hexColor(ink) });

  const lines = new Map<string, { w: number; type: number; ink: number; d: string; x: number; y: number }>();
  for (let i = 0; i < ill.outlineCount; i++) {
    const w = Math.round(ill.outlineWidth[i]! * 10) / 10, type = ill.outlineType[i]!, ink = ill.outlineInk[i]!;
    const key = `${w}/${type}/${ink}`;
    let g = lines.get(key);
    if (!g) lines.set(key, g = { w, type, ink, d: '', x: NaN, y: NaN });
    const o = ill.outlines, x1 = o[i * 4]!, y1 = o[i * 4 + 1]!, x2 = o[i * 4 + 2]!, y2 = o[i * 4 + 3]!;
    // pieces of one boundary follow each other: continue the line where the last one ended
    if (!(Math.abs(x1 - g.x) <= 1e-9 && Math.abs(y1 - g.y) <= 1e-9)) g.d += 'M' + formatNumber(x1, digits) + ' ' + formatNumber(y1, digits);
    g.d += 'L' + formatNumber(x2, digits) + ' ' + formatNumber(y2, digits);
    g.x = x2;
    g.y = y2;
  }
  for (const g of lines.values()) {
    const dash = dashArray(g.type, g.w);
    out.push({ d: g.d, fill: null, stroke: hexColor(g.ink), strokeWidth: formatNumber(g.w, 1), ...(dash ? { dash } : {}) });
  }
  return out;
}

/** Relative moves up to this long (px) have their texts cached. */
const RELATIVE_PX = 64;
const textCaches = new Map<string, CoordinateTexts>();

/** A shared cache of coordinate texts for this scale and range (the cache keeps the last few). */
function texts(scale: number, min: number, max: number): CoordinateTexts {
  const key = `${scale}/${min}/${max}`;
  let t = textCaches.get(key);
  if (!t) {
    if (textCaches.size >= 8) textCaches.clear();
    textCaches.set(key, t = new CoordinateTexts(scale, min, max));
  }
  return t;
}

/** stroke-dasharray for X3D linetype (1 solid, 2 dashed, 3 dotted, 4 dash-dot, 5 dash-dot-dot), in line widths. */
export function dashArray(type: number, width: number): string {
  const u = (k: number): string => formatNumber(k * width, 2);
  switch (type) {
    case 2: return `${u(6)} ${u(4)}`;
    case 3: return `0 ${u(2.5)}`;
    case 4: return `${u(6)} ${u(3)} 0 ${u(3)}`;
    case 5: return `${u(6)} ${u(3)} 0 ${u(3)} 0 ${u(3)}`;
    default: return '';
  }
}

export function ringsPath(rings: Paths64, digits: number): string {
  let d = '';
  for (const ring of rings) {
    if (ring.length < 3) continue;
    d += 'M' + formatNumber(ring[0]!.x / SCALE, digits) + ' ' + formatNumber(ring[0]!.y / SCALE, digits);
    for (let i = 1; i < ring.length; i++) d += 'L' + formatNumber(ring[i]!.x / SCALE, digits) + ' ' + formatNumber(ring[i]!.y / SCALE, digits);
    d += 'Z';
  }
  return d;
}

/** A <path> element's text. */
export function layerElement(l: PathLayer): string {
  let a = `<path d="${l.d}"`;
  a += l.fill === null ? ' fill="none"' : ` fill="${l.fill}"`;
  if (l.fillOpacity) a += ` fill-opacity="${l.fillOpacity}"`;
  if (l.stroke) a += ` stroke="${l.stroke}" stroke-width="${l.strokeWidth ?? '1'}" stroke-linecap="round" stroke-linejoin="round"`;
  if (l.dash) a += ` stroke-dasharray="${l.dash}"`;
  return a + '/>';
}

export function layersToSvg(layers: readonly PathLayer[], width: number, height: number, background: string | null, title: string,
  patterns: readonly Pattern[] = []): string {
  const w = formatNumber(width, 3), h = formatNumber(height, 3);
  const parts = [`<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">`];
  if (title) parts.push(`<title>${escapeXml(title)}</title>`);
  if (patterns.length > 0) parts.push(`<defs>${patterns.map((p) => hatchPattern(p.id, p.style, p.color)).join('')}</defs>`);
  if (background !== null) parts.push(`<rect width="${w}" height="${h}" fill="${escapeXml(background)}"/>`);
  parts.push('<g fill-rule="nonzero">');
  for (const l of layers) if (l.d) parts.push(layerElement(l));
  parts.push('</g>', '</svg>');
  return parts.join('\n') + '\n';
}
