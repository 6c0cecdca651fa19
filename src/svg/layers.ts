/**
 * Pictures made of path layers (the regions and pen-and-ink styles) as SVG
 * text: a short list of <path> elements, each holding every ring or stroke
 * of one paint. Merging by paint keeps the document small and easy to edit
 * (one fill is one object in Illustrator or Inkscape), and since the
 * regions never overlap there is no overdraw: a cutting plotter or a print
 * shop gets each area once. The styles make the layers (style/); this
 * writes them, and paths-dom.ts writes them into a live <svg>.
 */

import type { Paths64 } from '../regions/clip.js';
import { SCALE } from '../regions/map.js';
import { escapeXml, formatNumber, hatchPattern, hexColor } from './format.js';

export interface PathLayer {
  d: string;
  /** Fill colour, or null for none (a stroked path). */
  fill: string | null;
  fillOpacity?: string;
  stroke?: string;
  strokeWidth?: string;
  dash?: string;
  /** CSS for the path (a textured region's light: its mix-blend-mode). */
  style?: string;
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
  if (l.style) a += ` style="${l.style}"`;
  return a + '/>';
}

export function layersToSvg(layers: readonly PathLayer[], width: number, height: number, background: string | null, title: string,
  patterns: readonly Pattern[] = [], links: readonly { d: string; href: string; target: string | null; title: string }[] = [],
  strokes = '', defs = ''): string {
  const w = formatNumber(width, 3), h = formatNumber(height, 3);
  const parts = [`<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">`];
  if (title) parts.push(`<title>${escapeXml(title)}</title>`);
  // the hatch patterns, and the textured regions' images and windows of them (style/regions.ts)
  if (patterns.length > 0 || defs) parts.push(`<defs>${patterns.map((p) => hatchPattern(p.id, p.style, p.color)).join('')}${defs}</defs>`);
  if (background !== null) parts.push(`<rect width="${w}" height="${h}" fill="${escapeXml(background)}"/>`);
  parts.push('<g fill-rule="nonzero">');
  for (const l of layers) if (l.d) parts.push(layerElement(l));
  parts.push('</g>');
  if (strokes) parts.push(strokes);
  // the Anchors' links over the drawing: what their shapes show, painted with nothing, taking the clicks
  for (const l of links) {
    if (!l.d) continue;
    const target = l.target ? ` target="${escapeXml(l.target)}"` : '';
    const name = l.title ? `<title>${escapeXml(l.title)}</title>` : '';
    parts.push(`<a href="${escapeXml(l.href)}"${target}>${name}<path d="${l.d}" fill="transparent"/></a>`);
  }
  parts.push('</svg>');
  return parts.join('\n') + '\n';
}
