/**
 * The one place numbers, colours and text become SVG. Every writer goes
 * through here so string and DOM output are identical character for
 * character, and tests can compare them.
 */

import type { Frame } from '../pipeline/frame.js';
import type { Labels } from '../pipeline/labels.js';
import type { Outlines } from '../pipeline/outlines.js';
import { DASHES, type Strokes } from '../pipeline/strokes.js';

/**
 * x rounded to `digits` decimals, shortest form ("12.5", "-3", never
 * "-0" or "1e-7"). Rounding to k/10ᵈ and printing gives the shortest
 * round-trip text of that double, which is exactly k/10ᵈ written out.
 */
export function formatNumber(x: number, digits: number): string {
  const s = POW10[digits] ?? 10 ** digits;
  const r = Math.round(x * s) / s;
  return r === 0 ? '0' : String(r);
}

export const POW10 = [1, 10, 100, 1000, 10000, 100000, 1000000];

/** The text of k / scale where k = Math.round(x · scale): the same as formatNumber(x, digits). */
export function formatScaled(k: number, scale: number): string {
  const r = k / scale;
  return r === 0 ? '0' : String(r);
}

/**
 * A cache of coordinate texts for one precision over a bounded range of
 * values: each distinct rounded coordinate is turned into text once, then
 * looked up. Picture coordinates are bounded (the clipper's guard band), so
 * after the first frames a camera move formats no numbers at all.
 */
export class CoordinateTexts {
  private readonly texts: (string | undefined)[];
  private readonly offset: number;

  /** Covers values in [min, max] pixels at `scale` (= 10^digits). */
  constructor(readonly scale: number, min: number, max: number) {
    this.offset = -Math.floor(min * scale);
    const size = Math.ceil(max * scale) + this.offset + 1;
    this.texts = size > 0 && size <= 4_000_000 ? new Array<string | undefined>(size) : [];
  }

  /** Text for k = Math.round(x · scale). */
  text(k: number): string {
    const i = k + this.offset;
    if (i < 0 || i >= this.texts.length) return formatScaled(k, this.scale);
    return this.texts[i] ?? (this.texts[i] = formatScaled(k, this.scale));
  }
}

const HEX: string[] = [];
for (let i = 0; i < 256; i++) HEX.push(i.toString(16).padStart(2, '0'));

const colorTexts = new Map<number, string>();

/** 0xRRGGBB → "#rrggbb" (cached: a flat-shaded picture repeats its colours). */
export function hexColor(c: number): string {
  let t = colorTexts.get(c);
  if (t === undefined) {
    if (colorTexts.size >= 65536) colorTexts.clear();
    t = '#' + HEX[(c >>> 16) & 255]! + HEX[(c >>> 8) & 255]! + HEX[c & 255]!;
    colorTexts.set(c, t);
  }
  return t;
}

/** Fill opacity text, or '' when opaque. */
export function opacityText(alpha: number): string {
  return alpha >= 1 ? '' : formatNumber(alpha, 3);
}

/** The `points` attribute of polygon p of the frame. */
export function pointsText(frame: Frame, p: number, digits: number): string {
  const xy = frame.xy;
  const a = frame.start[p]! * 2, b = frame.start[p + 1]! * 2;
  let s = formatNumber(xy[a]!, digits) + ',' + formatNumber(xy[a + 1]!, digits);
  for (let i = a + 2; i < b; i += 2) {
    s += ' ' + formatNumber(xy[i]!, digits) + ',' + formatNumber(xy[i + 1]!, digits);
  }
  return s;
}

/** Outline m of a frame's masked layers (pipeline/outlines.ts) as path data ('' when it has no area). */
export function outlineText(outlines: Outlines, m: number, digits: number): string {
  const xy = outlines.xy, a = outlines.start[m]! * 2, b = outlines.start[m + 1]! * 2;
  if (b - a < 6) return '';
  let s = 'M' + formatNumber(xy[a]!, digits) + ' ' + formatNumber(xy[a + 1]!, digits);
  for (let i = a + 2; i < b; i += 2) s += ' ' + formatNumber(xy[i]!, digits) + ' ' + formatNumber(xy[i + 1]!, digits);
  return s + 'Z';
}

/**
 * A mask that shows what its group paints inside one outline, anti-aliased
 * once (the mask region: the default, a tenth of the group's bounding box
 * around it, which holds the outline).
 */
export function outlineMask(id: string, d: string): string {
  return `<mask id="${id}"><path d="${d}" fill="#fff"/></mask>`;
}

/**
 * Hatch patterns (FillProperties): lines 8 px apart and 1 px wide in a tile
 * of 8 × 8 px of the picture's own pixels (patternUnits userSpaceOnUse), so
 * the hatching stays put on the screen as shapes move under it.
 */
export const HATCH_TILE = 8;

/**
 * Hatch style 1–6 as path data in one tile. Each line crosses the whole
 * tile, so the tiles join into unbroken lines; at 4.5 a 1 px line covers
 * whole pixels.
 */
export function hatchPath(style: number): string {
  return style === 2 ? 'M4.5 0V8' : style === 5 || style === 6 ? 'M0 4.5H8M4.5 0V8' : 'M0 4.5H8';
}

/**
 * The tile's turn for hatch style 1–6 ('' for none): the diagonal styles are
 * the horizontal (and vertical) lines turned by 45°, so they too lie 8 px
 * apart. Screen y points down, so lines of positive slope turn by −45°.
 */
export function hatchTransform(style: number): string {
  return style === 3 ? 'rotate(-45)' : style === 4 || style === 6 ? 'rotate(45)' : '';
}

/** A <pattern> of hatch style 1–6 in colour 0xRRGGBB, as the DOM writer builds it too. */
export function hatchPattern(id: string, style: number, color: number): string {
  const turn = hatchTransform(style);
  return `<pattern id="${id}" patternUnits="userSpaceOnUse" width="${HATCH_TILE}" height="${HATCH_TILE}"${turn ? ` patternTransform="${turn}"` : ''}>`
    + `<path d="${hatchPath(style)}" fill="none" stroke="${hexColor(color)}" stroke-width="1"/></pattern>`;
}

const ESCAPES: Record<string, string> = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&apos;' };

// Characters XML 1.0 does not allow at all, and lone UTF-16 surrogates.
const INVALID = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\uFFFE\uFFFF]|[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/g;

/** Text safe inside an XML element or a quoted attribute. */
export function escapeXml(text: string): string {
  return text.replace(INVALID, '').replace(/[&<>"']/g, (c) => ESCAPES[c]!);
}

/**
 * The `d` of stroke style k (pipeline/strokes.ts): its pieces in order,
 * one that starts where the last ended going on with L; dots as squares
 * of their size.
 */
export function strokePath(s: Strokes, k: number, digits: number): string {
  const xy = s.xy, order = s.order, a = s.styleStart[k]!, b = s.styleStart[k + 1]!;
  const parts: string[] = [];
  const f = (v: number): string => formatNumber(v, digits);
  if (s.styleType[k] === 0) {
    for (let i = a; i < b; i++) {
      const p = order[i]!, size = xy[p * 4 + 2]!;
      parts.push(`M${f(xy[p * 4]! - size / 2)} ${f(xy[p * 4 + 1]! - size / 2)}h${f(size)}v${f(size)}h${f(-size)}z`);
    }
    return parts.join('');
  }
  let ex = NaN, ey = NaN;
  for (let i = a; i < b; i++) {
    const p = order[i]!;
    const x1 = xy[p * 4]!, y1 = xy[p * 4 + 1]!, x2 = xy[p * 4 + 2]!, y2 = xy[p * 4 + 3]!;
    if (x1 !== ex || y1 !== ey) parts.push(`M${f(x1)} ${f(y1)}`);
    parts.push(`L${f(x2)} ${f(y2)}`);
    ex = x2;
    ey = y2;
  }
  return parts.join('');
}

/** The paint attributes of stroke style k, as name–value pairs (a dot style is filled, a line style stroked). */
export function strokePaint(s: Strokes, k: number): [string, string][] {
  const color = hexColor(s.styleColor[k]!), op = opacityText(s.styleAlpha[k]!);
  if (s.styleType[k] === 0) return op ? [['fill', color], ['fill-opacity', op]] : [['fill', color]];
  const w = s.styleWidth[k]!, type = s.styleType[k]!;
  const out: [string, string][] = [['fill', 'none'], ['stroke', color], ['stroke-width', formatNumber(w, 3)]];
  if (op) out.push(['stroke-opacity', op]);
  if (type > 1) out.push(['stroke-dasharray', DASHES[type]!.map((d) => formatNumber(d * w, 3)).join(' ')]);
  out.push(['stroke-linecap', type > 1 ? 'butt' : 'round'], ['stroke-linejoin', 'round']);
  return out;
}

/** The frame's strokes as <path> elements, one per style (empty when there are none). */
export function strokesText(s: Strokes, digits: number): string {
  if (s.styles === 0) return '';
  const parts = ['<g class="strokes">'];
  for (let k = 0; k < s.styles; k++) {
    if (s.styleStart[k + 1] === s.styleStart[k]) continue;
    const attrs = strokePaint(s, k).map(([n, v]) => ` ${n}="${v}"`).join('');
    parts.push(`<path d="${strokePath(s, k, digits)}"${attrs}/>`);
  }
  parts.push('</g>');
  return parts.join('\n');
}

/** The attributes of label k (pipeline/labels.ts) as name–value pairs: where it starts, its size, length and angle. */
export function labelAttributes(l: Labels, k: number, digits: number): [string, string][] {
  const x = formatNumber(l.x[k]!, digits), y = formatNumber(l.y[k]!, digits);
  const out: [string, string][] = [['x', x], ['y', y], ['font-size', formatNumber(l.size[k]!, 2)]];
  if (l.length[k]! > 0) out.push(['textLength', formatNumber(l.length[k]!, digits)], ['lengthAdjust', 'spacingAndGlyphs']);
  const a = formatNumber(l.angle[k]!, 2);
  if (a !== '0') out.push(['transform', `rotate(${a} ${x} ${y})`]);
  return out;
}

/** What every label layer carries: transparent text that takes no pointer events. */
export const LABEL_LAYER: readonly [string, string][] = [['class', 'labels'], ['fill', 'transparent'], ['pointer-events', 'none'], ['font-family', 'sans-serif']];

/** The frame's Text strings as transparent <text>, for searching and reading (empty when there are none). */
export function labelsText(l: Labels, digits: number): string {
  if (l.count === 0) return '';
  const parts = [`<g${LABEL_LAYER.map(([n, v]) => ` ${n}="${v}"`).join('')}>`];
  for (let k = 0; k < l.count; k++) {
    parts.push(`<text${labelAttributes(l, k, digits).map(([n, v]) => ` ${n}="${v}"`).join('')}>${escapeXml(l.text[k]!)}</text>`);
  }
  parts.push('</g>');
  return parts.join('\n');
}
