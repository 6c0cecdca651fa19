/**
 * Texture images in SVG: each image is defined once as a <pattern> of one
 * tile in texture coordinates (s to the right, t up, the image's top row
 * at t = 1), and each image-filled polygon has a <pattern> of its own that
 * takes the tile by href and adds its affine map to the screen as its
 * patternTransform. A pattern repeats its tile, as repeatS and repeatT
 * TRUE ask (18.2.3). A texture that clamps has a second tile, for the
 * polygons whose coordinates run past 0 or 1 on a clamped axis: the image,
 * and each edge's outermost pixels stretched out to CLAMP_REACH (a nested
 * <svg> whose viewBox is a sliver at the image's edge), so a coordinate
 * past the edge takes the edge's colour.
 */

import type { Frame, FrameTexture } from '../pipeline/frame.js';
import { BLEND_ADD, BLEND_MULTIPLY } from '../pipeline/frame.js';
import { escapeXml, formatNumber } from './format.js';

/** How far past the image a clamped tile reaches, in texture units. */
const CLAMP_REACH = 64;
/** The sliver of the image an edge is stretched from (a pixel of an image up to 10,000 pixels across). */
const SLIVER = 1e-4;

export interface TilePart {
  /** Where on the tile, in image coordinates (x = s, y = 1 − t). */
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
  /** The part of the image shown there (x y width height of the unit image), or null for all of it. */
  readonly view: readonly [number, number, number, number] | null;
}

export interface Tile {
  /** The tile's extent in image coordinates. */
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
  readonly parts: readonly TilePart[];
}

/** The tile of a texture: `clamped` for the variant polygons past its edges use. */
export function textureTile(t: FrameTexture, clamped: boolean): Tile {
  const cs = clamped && !t.repeatS, ct = clamped && !t.repeatT;
  const xs = cs ? [-CLAMP_REACH, 0, 1] : [0], ys = ct ? [-CLAMP_REACH, 0, 1] : [0];
  const span = (v: number, clamp: boolean): [number, number, number] => (!clamp || v === 0 ? [v, 1, v === 0 ? 0 : 0]
    : v < 0 ? [v, CLAMP_REACH, 0] : [1, CLAMP_REACH, 1 - SLIVER]);
  const parts: TilePart[] = [];
  for (const x of xs) {
    for (const y of ys) {
      const [px, pw, vx] = span(x, cs), [py, ph, vy] = span(y, ct);
      const whole = x === 0 && y === 0;
      parts.push({
        x: px, y: py, width: pw, height: ph,
        view: whole ? null : [x === 0 ? 0 : vx, y === 0 ? 0 : vy, x === 0 ? 1 : SLIVER, y === 0 ? 1 : SLIVER],
      });
    }
  }
  return {
    x: cs ? -CLAMP_REACH : 0, y: ct ? -CLAMP_REACH : 0, width: cs ? 2 * CLAMP_REACH + 1 : 1, height: ct ? 2 * CLAMP_REACH + 1 : 1, parts,
  };
}

/** The id of texture k's tile (variant 0 or 1: clamped), under the writer's prefix. */
export const tileId = (prefix: string, variant: number): string => `${prefix}t${variant}`;

/** The tile pattern of frame texture variant `v` (2 × image id + clamped) as SVG text. */
export function tilePatternText(id: string, t: FrameTexture, clamped: boolean): string {
  const tile = textureTile(t, clamped), href = escapeXml(t.href ?? '');
  const parts = tile.parts.map((p) => {
    const image = `<image href="${href}" width="1" height="1" preserveAspectRatio="none"${t.nearest ? NEAREST : ''}/>`;
    if (!p.view) return image;
    return `<svg x="${p.x}" y="${p.y}" width="${p.width}" height="${p.height}" viewBox="${p.view.join(' ')}" preserveAspectRatio="none" overflow="hidden">${image}</svg>`;
  });
  // the tile in texture coordinates: t up, so the image is turned over about t = ½
  return `<pattern id="${id}" patternUnits="userSpaceOnUse" x="${tile.x}" y="${1 - tile.y - tile.height}" width="${tile.width}" height="${tile.height}">`
    + `<g transform="matrix(1 0 0 -1 0 1)">${parts.join('')}</g></pattern>`;
}

/** Polygon p's patternTransform: the affine map from texture coordinates to the screen. */
export function affineText(frame: Frame, p: number, digits: number): string {
  const a = frame.affine, o = p * 6;
  // the map's scale is pixels per texture unit: keep digits enough for a repeat far across the picture
  const d = digits + 3;
  return `matrix(${formatNumber(a[o]!, d)} ${formatNumber(a[o + 1]!, d)} ${formatNumber(a[o + 2]!, d)} ${formatNumber(a[o + 3]!, d)} ${
    formatNumber(a[o + 4]!, digits)} ${formatNumber(a[o + 5]!, digits)})`;
}

/** The CSS a polygon painted with blend mode `mode` needs ('' for none). */
export function blendStyle(mode: number): string {
  return mode === BLEND_MULTIPLY ? 'mix-blend-mode:multiply' : mode === BLEND_ADD ? 'mix-blend-mode:plus-lighter' : '';
}

/**
 * A piece's own tile, when its coordinates span less than two periods of
 * the image (the box of them, reaching WINDOW_PX past on screen): the
 * window of the image the piece shows, and the image's copies (one per
 * period it overlaps, where it repeats) in it. A browser draws a pattern by rasterizing its
 * whole tile at the scale it is shown at — the whole image for each piece,
 * however thin the piece — so a window the size of the piece costs what
 * the piece shows (bench:textures, "Dragging"). Null: the piece takes the
 * image's tile (it spans two periods or more, or runs past a clamped edge).
 */
export function pieceWindow(frame: Frame, p: number, digits: number): PieceWindow | null {
  const v = frame.texture[p]!, t = frame.textures[v >> 1];
  if (!t?.href || (v & 1) === 1) return null;
  const a = frame.affine, o = p * 6, box = frame.texBox, b = p * 4;
  // a pixel on screen, in texture units along each axis
  const ps = WINDOW_PX / (Math.hypot(a[o]!, a[o + 1]!) || 1), pt = WINDOW_PX / (Math.hypot(a[o + 2]!, a[o + 3]!) || 1);
  const s0 = box[b]! - ps, t0 = box[b + 1]! - pt, s1 = box[b + 2]! + ps, t1 = box[b + 3]! + pt;
  if (!(s1 - s0 < 2 && t1 - t0 < 2) || !Number.isFinite(s0 + s1 + t0 + t1)) return null;
  // the periods of the image the window overlaps (a clamped axis has one, the image itself)
  const cells = (lo: number, hi: number, repeat: boolean): number[] => {
    if (!repeat) return [0];
    const out: number[] = [];
    for (let k = Math.floor(lo); k <= Math.floor(hi); k++) out.push(k);
    return out;
  };
  const d = digits + 4, images: string[] = [];
  // each copy of the image over [ks, ks + 1] × [kt, kt + 1], its top row at t = kt + 1, in the tile's own coordinates (origin at s0, t0)
  for (const ks of cells(s0, s1, t.repeatS)) {
    for (const kt of cells(t0, t1, t.repeatT)) images.push(`matrix(1 0 0 -1 ${formatNumber(ks - s0, d)} ${formatNumber(kt - t0 + 1, d)})`);
  }
  return { x: formatNumber(s0, d), y: formatNumber(t0, d), width: formatNumber(s1 - s0, d), height: formatNumber(t1 - t0, d), image: t.id, images };
}

/** A piece's window of its image (pieceWindow): the tile's box in texture coordinates, and the transform of each copy of the image in it. */
export interface PieceWindow {
  readonly x: string;
  readonly y: string;
  readonly width: string;
  readonly height: string;
  /** The texture image (FrameTexture.id): its copies are <use> of its one <image> in <defs> (imageId). */
  readonly image: number;
  readonly images: readonly string[];
}

/** How an image is magnified by its nearest pixel: the attribute SVG readers know, and the CSS browsers follow. */
export const NEAREST = ' image-rendering="optimizeSpeed" style="image-rendering:pixelated"';

/** The id of texture image k's one <image> element, under the writer's prefix. */
export const imageId = (prefix: string, k: number): string => `${prefix}i${k}`;

/** Texture image t's one <image> element, as SVG text: the unit square, its top row at y = 0. */
export function imageDefText(id: string, t: FrameTexture): string {
  return `<image id="${id}" href="${escapeXml(t.href ?? '')}" width="1" height="1" preserveAspectRatio="none"${t.nearest ? NEAREST : ''}/>`;
}

/** A copy of the image in a piece's window, as SVG text. */
export function windowImageText(prefix: string, w: PieceWindow, transform: string): string {
  return `<use href="#${imageId(prefix, w.image)}" transform="${transform}"/>`;
}

/** How far past a piece its window of the image reaches, in pixels (its anti-aliased edge samples there). */
const WINDOW_PX = 2;
