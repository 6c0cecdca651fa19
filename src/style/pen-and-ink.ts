/**
 * The pen-and-ink style: the planar map illustrated in tone strokes
 * (pen.ts) and outlines (outlines.ts), as path layers — solid fills, tone
 * strokes by ink, outlines by width, line type and ink.
 */

import { union, type Paths64 } from '../regions/clip.js';
import type { RegionMap } from '../regions/map.js';
import { CoordinateTexts, formatNumber, hexColor } from '../svg/format.js';
import { ringsPath, type PathLayer } from '../svg/layers.js';
import type { PenOptions } from '../options.js';
import type { Boundary } from '../regions/map.js';
import { outlineMap } from './outlines.js';
import { PenScratch, regionAt, strokes, type Context, type Illustration } from './pen.js';

/**
 * The illustration of the map: its strokes, then its outlines. Its stroke
 * arrays are the scratch's: they hold until the next illustrate() with the
 * same scratch.
 */
export function illustrate(map: RegionMap, boundary: Boundary, ctx: Context, o: PenOptions = {}, scratch = new PenScratch()): Illustration {
  const out = strokes(map, ctx, o, scratch);
  outlineMap(map, boundary, ctx, out, o);
  return out;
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

