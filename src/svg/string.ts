/**
 * A frame as a standalone SVG document: the painter's order becomes
 * document order, one <polygon> per visible polygon (a run of one group's
 * polygons of one plain fill, as a Text's letters, one <path>; so is a run
 * of opaque polygons of one shared gradient, a patch's). Gradients (one per
 * polygon that has its own, one per patch) and hatch patterns (one per
 * style and colour) are defined first, in <defs>.
 */

import { layerBlend, type Frame } from '../pipeline/frame.js';
import { affineText, blendStyle, imageDefText, imageId, pieceWindow, tileId, tilePatternText, windowImageText } from './textures.js';
import {
  escapeXml, formatNumber, hatchPattern, hexColor, labelsText, opacityText, outlineMask, outlineText, pointsText, strokesText,
} from './format.js';

export interface SvgTextOptions {
  /** Decimals in coordinates. */
  precision: number;
  /** Fill behind the scene, or null for none (transparent). */
  background: string | null;
  title: string;
  /**
   * Prefix of gradient ids (the polygon's draw index follows) and pattern
   * ids ('h' and the pattern's number follow). By default one made from the
   * picture itself, so two different pictures inlined in one page do not
   * take each other's gradients or patterns and the same picture is the
   * same text every time.
   */
  idPrefix?: string;
  /** Per shape instance, the link its polygons make (an Anchor's), if any: they are wrapped in <a>. */
  links?: readonly (SvgLink | null)[];
}

/** A link in the picture: where it goes, in which window, and its title. */
export interface SvgLink {
  readonly href: string;
  readonly target: string | null;
  readonly title: string;
}

export function frameToSvg(frame: Frame, o: SvgTextOptions): string {
  const w = formatNumber(frame.width, 3), h = formatNumber(frame.height, 3);
  const parts: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">`,
  ];
  if (o.title) parts.push(`<title>${escapeXml(o.title)}</title>`);
  if (o.background !== null) parts.push(`<rect width="${w}" height="${h}" fill="${escapeXml(o.background)}"/>`);
  const order = frame.order, prefix = o.idPrefix ?? defaultPrefix(frame, o.precision);
  let defs = false;
  const shared = new Set<number>();
  for (let i = 0; i < frame.count; i++) {
    const p = order[i]!, key = frame.gradientKey[p]!;
    if (frame.paint[p] !== 1 || (key >= 0 && shared.has(key))) continue;
    if (key >= 0) shared.add(key);
    if (!defs) { parts.push('<defs>'); defs = true; }
    const g = frame.gradient, d = o.precision, c = frame.stops;
    parts.push(`<linearGradient id="${gradientId(frame, prefix, p, i)}" gradientUnits="userSpaceOnUse" x1="${formatNumber(g[p * 4]!, d)}" y1="${
      formatNumber(g[p * 4 + 1]!, d)}" x2="${formatNumber(g[p * 4 + 2]!, d)}" y2="${formatNumber(g[p * 4 + 3]!, d)
    }"><stop offset="0" stop-color="${hexColor(c[p * 2]!)}"/><stop offset="1" stop-color="${hexColor(c[p * 2 + 1]!)}"/></linearGradient>`);
  }
  // texture tiles, each once, then each image-filled polygon's own map (svg/textures.ts)
  const tiles = new Set<number>(), images = new Set<number>();
  for (let i = 0; i < frame.count; i++) {
    const p = order[i]!;
    if (frame.paint[p] !== 3 || !frame.textures[frame.texture[p]! >> 1]?.href) continue;
    if (!defs) { parts.push('<defs>'); defs = true; }
    const v = frame.texture[p]!;
    // its own window of the image where it lies within one period of it, else the image's tile
    const w = pieceWindow(frame, p, o.precision), map = affineText(frame, p, o.precision);
    if (w) {
      if (!images.has(w.image)) {
        images.add(w.image);
        parts.push(imageDefText(imageId(prefix, w.image), frame.textures[w.image]!));
      }
      parts.push(`<pattern id="${prefix}p${i}" patternUnits="userSpaceOnUse" x="${w.x}" y="${w.y}" width="${w.width}" height="${w.height}" patternTransform="${map}">${
        w.images.map((m) => windowImageText(prefix, w, m)).join('')}</pattern>`);
      continue;
    }
    if (!tiles.has(v)) {
      tiles.add(v);
      parts.push(tilePatternText(tileId(prefix, v), frame.textures[v >> 1]!, (v & 1) === 1));
    }
    parts.push(`<pattern id="${prefix}p${i}" href="#${tileId(prefix, v)}" patternTransform="${map}"/>`);
  }
  for (let k = 0; k < frame.patterns; k++) {
    if (!defs) { parts.push('<defs>'); defs = true; }
    parts.push(hatchPattern(`${prefix}h${k}`, frame.patternStyle[k]!, frame.patternColor[k]!));
  }
  // the outlines of the masked layers (pipeline/outlines.ts), those with an area
  const masks = frame.outlines, masked: boolean[] = [];
  for (let m = 0; m < masks.count; m++) {
    const d = outlineText(masks, m, o.precision);
    masked.push(d !== '');
    if (!d) continue;
    if (!defs) { parts.push('<defs>'); defs = true; }
    parts.push(outlineMask(`${prefix}m${m}`, d));
  }
  if (defs) parts.push('</defs>');
  parts.push('<g>');
  // a run of polygons of one link (in draw order) is one <a>: what paints over it is outside it, so a click goes to what is seen
  let link: SvgLink | null = null, layer = -1;
  // a see-through Background's sky and ground (first in the order) composited as one group
  let sky = frame.backdropAlpha < 1 && frame.count > 0 && frame.shape[order[0]!] === -1;
  if (sky) parts.push(`<g opacity="${opacityText(frame.backdropAlpha) || '0'}">`);
  for (let i = 0; i < frame.count; i++) {
    const p = order[i]!;
    if (sky && frame.shape[p] !== -1) {
      parts.push('</g>');
      sky = false;
    }
    const next = o.links?.[frame.shape[p]!] ?? null, lay = frame.layer[p]!;
    if (next !== link || lay !== layer) {
      // a see-through layer sits inside its shape's link
      if (layer >= 0) parts.push('</g>');
      if (next !== link) {
        if (link) parts.push('</a>');
        if (next) parts.push(linkOpen(next));
        link = next;
      }
      if (lay >= 0) {
        // a see-through layer's group has its opacity; a masked one's, its outline's mask
        const m = frame.mask[p]!, mode = blendStyle(layerBlend(lay));
        // (a blend layer's polygons, the light over textured faces, are opaque: faces/texture.ts)
        const opacity = frame.alpha[p]! < 1 && !mode ? ` opacity="${opacityText(frame.alpha[p]!) || '0'}"` : '';
        parts.push(`<g${opacity}${m >= 0 && masked[m] ? ` mask="url(#${prefix}m${m})"` : ''}${mode ? ` style="${mode}"` : ''}>`);
      }
      layer = lay;
    }
    // in a layer each polygon is opaque: the group has the opacity
    const op = lay >= 0 ? '' : opacityText(frame.alpha[p]!);
    const paint = frame.paint[p]!;
    if (paint === 3 && !frame.textures[frame.texture[p]! >> 1]?.href) continue;
    const fill = paint === 1 ? `url(#${gradientId(frame, prefix, p, i)})` : paint === 2 ? `url(#${prefix}h${frame.pattern[p]})`
      : paint === 3 ? `url(#${prefix}p${i})` : hexColor(frame.color[p]!);
    // polygons of one group (pipeline/frame.ts: painted in any order, nowhere over one another, as a Text's
    // glyph triangles) that share a plain fill are one <path>: no anti-aliased seam shows between them
    // (a patch's faces face one way, so one path paints their union as the polygons would, where opaque)
    const key = paint === 1 ? frame.gradientKey[p]! : -1, patch = key >= 0 && (frame.alpha[p]! >= 1 || lay >= 0);
    let run = i;
    while (((paint === 0 && frame.group[p]! >= 0) || patch) && run + 1 < frame.count) {
      const q = order[run + 1]!;
      const same = patch ? frame.paint[q] === 1 && frame.gradientKey[q] === key
        : frame.group[q] === frame.group[p] && frame.paint[q] === 0 && frame.color[q] === frame.color[p];
      if (!same || frame.alpha[q] !== frame.alpha[p] || frame.layer[q] !== lay || (o.links?.[frame.shape[q]!] ?? null) !== link) break;
      run++;
    }
    if (run > i) {
      const d: string[] = [];
      for (let k = i; k <= run; k++) d.push(`M${pointsText(frame, order[k]!, o.precision)}Z`);
      parts.push(`<path d="${d.join('')}" fill="${fill}"${op ? ` fill-opacity="${op}"` : ''}/>`);
      i = run;
      continue;
    }
    parts.push(`<polygon points="${pointsText(frame, p, o.precision)}" fill="${fill}"${op ? ` fill-opacity="${op}"` : ''}/>`);
  }
  if (layer >= 0) parts.push('</g>');
  if (link) parts.push('</a>');
  if (sky) parts.push('</g>');
  // lines and dots over every polygon (the parts of them polygons hide are cut away already)
  const strokes = strokesText(frame.strokes, o.precision);
  if (strokes) parts.push(strokes);
  // the Text's strings as text, over everything
  const labels = labelsText(frame.labels, o.precision);
  if (labels) parts.push(labels);
  parts.push('</g>', '</svg>');
  return parts.join('\n') + '\n';
}

/** The id of polygon p's gradient (drawn i-th): its own, or its patch's. */
function gradientId(frame: Frame, prefix: string, p: number, i: number): string {
  const key = frame.gradientKey[p]!;
  return key >= 0 ? `${prefix}k${key}` : `${prefix}${i}`;
}

function linkOpen(l: SvgLink): string {
  const target = l.target ? ` target="${escapeXml(l.target)}"` : '';
  const title = l.title ? `<title>${escapeXml(l.title)}</title>` : '';
  return `<a href="${escapeXml(l.href)}"${target}>${title}`;
}

/** 'x3d' and a hash (FNV-1a, 32 bits) of the gradients and patterns as written, then '-'. */
function defaultPrefix(frame: Frame, digits: number): string {
  let h = 0x811c9dc5;
  const mix = (v: number): void => {
    h ^= v & 0xffff;
    h = Math.imul(h, 0x01000193);
    h ^= v >>> 16;
    h = Math.imul(h, 0x01000193);
  };
  const scale = 10 ** digits;
  for (let i = 0; i < frame.count; i++) {
    const p = frame.order[i]!;
    if (frame.paint[p] !== 1) continue;
    mix(i);
    for (let k = 0; k < 4; k++) mix(Math.round(frame.gradient[p * 4 + k]! * scale) | 0);
    mix(frame.stops[p * 2]!);
    mix(frame.stops[p * 2 + 1]!);
  }
  for (let k = 0; k < frame.patterns; k++) {
    mix(frame.patternStyle[k]!);
    mix(frame.patternColor[k]!);
  }
  return `x3d${(h >>> 0).toString(36)}-`;
}
