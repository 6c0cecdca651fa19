/**
 * A Shape's texture as the renderer reads it (ISO/IEC 19775-1, 18): the
 * image (an ImageTexture's url, or a PixelTexture's pixels as a PNG), how
 * it wraps, the TextureTransform, and how it combines with the Material.
 *
 * Lighting with a texture (17.2.2.4, table 17.3): an RGB texture replaces
 * the diffuse colour, an intensity (one- or two-component) texture
 * multiplies it, and the emissive and specular terms are added on top.
 * So a textured face's colour is the image times the light it receives
 * from the ambient and diffuse terms, plus what the emissive and specular
 * terms give. The renderer draws it that way round: the image, under the
 * light (faces/texture.ts), and then the emissive and specular terms
 * added. `texturedMaterial` splits the material into the two parts.
 */

import { MAX_PIXEL_TEXTURE } from '../x3d/nodes.js';
import type { BackgroundNode, ImageTextureNode, PixelTextureNode, ShapeNode, TextureNode } from '../x3d/graph.js';
import { imageUrlKind } from '../x3d/urls.js';
import type { ResolvedMaterial } from './appearance.js';
import { pngDataUrl } from './png.js';

/** One texture image of the scene, shared by every shape that uses its node. */
export interface TextureImage {
  /** Its number in SceneState.textures (writers define it once under this number). */
  readonly id: number;
  readonly node: TextureNode;
  /** What messages name it by: `<ImageTexture> at line 3, column 5`, or a Background's side. */
  readonly label: string;
  /** The urls to try, in order, as written (ImageTexture), or the PixelTexture's data URL. */
  readonly urls: readonly string[];
  /** The file the urls are relative to (an Inline's, absolute), or null for the scene's own. */
  readonly base: string | null;
  /**
   * What the picture references: set by whoever draws (the first url that
   * loads, made absolute or relative to an output file), by default the
   * first url as written. null: no image (then the shape is drawn untextured).
   */
  href: string | null;
  repeatS: boolean;
  repeatT: boolean;
  /** Magnified by its nearest pixel (a PixelTexture: its pixels are the picture's, not samples to smooth). */
  readonly nearest: boolean;
  /** 1–4 components when known (a PixelTexture's, a decoded image's), else 0 (taken as RGB). */
  components: number;
  /** The image's mean colour 0xRRGGBB, when known (its pixels were read), else −1. */
  mean: number;
  /** No url could be read: the shape is drawn as if untextured. */
  failed: boolean;
}

/** A shape's texture after X3D's rules, shared by the Shape node's instances. */
export interface ResolvedTexture {
  /** The image, or null: untextured (no texture, no image, or it failed to load). */
  image: TextureImage | null;
  /**
   * The TextureTransform (18.4.9) as an affine map of texture coordinates,
   * a b c d e f: s' = a s + c t + e, t' = b s + d t + f (the texel a point
   * of coordinates s t shows).
   */
  readonly matrix: Float64Array;
  /** The emissive and specular terms, drawn over the lit image; null when they add nothing. */
  overlay: ResolvedMaterial | null;
}

export function emptyTexture(): ResolvedTexture {
  return { image: null, matrix: new Float64Array([1, 0, 0, 1, 0, 0]), overlay: null };
}

/** Most urls of one ImageTexture tried (18.4.1 tries them in order until one loads). */
export const MAX_IMAGE_URLS = 16;

/** The scene's texture images: one per texture node, numbered as met. */
export class TextureImages {
  readonly list: TextureImage[] = [];
  private readonly byNode = new Map<TextureNode, TextureImage>();

  of(node: TextureNode, base: string | null, label = `<${node.nodeType}> at line ${node.line}, column ${node.column}`): TextureImage {
    let image = this.byNode.get(node);
    if (!image) {
      // (the first MAX_IMAGE_URLS urls that can name an image: a file of a million urls is not a million requests)
      const urls = node.nodeType === 'ImageTexture'
        ? node.url.map((u) => u.trim()).filter((u) => imageUrlKind(u) !== null).slice(0, MAX_IMAGE_URLS) : pixelUrls(node);
      image = {
        id: this.list.length, node, label, urls, base, href: urls[0] ?? null, repeatS: node.repeatS, repeatT: node.repeatT,
        nearest: node.nodeType === 'PixelTexture',
        components: node.nodeType === 'PixelTexture' ? (node.image[2] ?? 0) : 0,
        mean: node.nodeType === 'PixelTexture' ? pixelMean(node) : -1, failed: urls.length === 0,
      };
      if (image.href && base && imageUrlKind(image.href) === 'url') image.href = absolute(image.href, base);
      this.byNode.set(node, image);
      this.list.push(image);
    }
    return image;
  }
}

/** The sides of a Background's panorama in the order backdrop/panorama.ts draws them. */
export const PANORAMA_SIDES = ['frontUrl', 'backUrl', 'leftUrl', 'rightUrl', 'topUrl', 'bottomUrl'] as const;

/**
 * A Background's six panorama images (24.4.1), each one of the scene's
 * texture images (so the page and the command read them as they read any
 * ImageTexture's), clamped at its edges; null for a side without one.
 * Made once per url list a side is given.
 */
export function panoramaImages(images: TextureImages, b: BackgroundNode): (TextureImage | null)[] {
  let sides = panoramas.get(b);
  if (!sides) panoramas.set(b, (sides = PANORAMA_SIDES.map(() => null)));
  return PANORAMA_SIDES.map((side, k) => {
    const urls = b[side];
    if (urls.length === 0) return null;
    let node = sides[k]!;
    if (!node || node.url !== urls) {
      node = { nodeType: 'ImageTexture', url: urls, repeatS: false, repeatT: false, line: b.line, column: b.column } as ImageTextureNode;
      sides[k] = node;
    }
    const image = images.of(node, null, `<Background> at line ${b.line}, column ${b.column}: its ${side}`);
    return image.failed || image.href === null ? null : image;
  });
}

const panoramas = new WeakMap<BackgroundNode, (ImageTextureNode | null)[]>();

/** A url made absolute against `base` (as it is, where it cannot be). */
export function absolute(url: string, base: string): string {
  try {
    return new URL(url, base).href;
  } catch {
    return url;
  }
}

/** A PixelTexture's image as a PNG data URL (none for an empty or bad image). */
function pixelUrls(n: PixelTextureNode): string[] {
  const [w = 0, h = 0, c = 0] = n.image;
  if (!(w > 0 && h > 0 && c >= 1 && c <= 4) || w * h > MAX_PIXEL_TEXTURE || n.image.length !== 3 + w * h) return [];
  return [pngDataUrl(n.image, w, h, c)];
}

/** The mean colour of a PixelTexture's pixels (alpha left out), 0xRRGGBB; −1 for none. */
function pixelMean(n: PixelTextureNode): number {
  const [w = 0, h = 0, c = 0] = n.image;
  if (!(w > 0 && h > 0 && c >= 1 && c <= 4) || n.image.length !== 3 + w * h) return -1;
  let r = 0, g = 0, b = 0;
  for (let i = 3; i < n.image.length; i++) {
    const p = n.image[i]!;
    if (c <= 2) {
      const v = c === 1 ? p & 0xff : (p >>> 8) & 0xff;
      r += v; g += v; b += v;
    } else {
      const q = c === 4 ? p >>> 8 : p;
      r += (q >>> 16) & 0xff; g += (q >>> 8) & 0xff; b += q & 0xff;
    }
  }
  const k = w * h;
  return (Math.round(r / k) << 16) | (Math.round(g / k) << 8) | Math.round(b / k);
}

/**
 * Resolves the shape's texture into `out`, its image from `images`: `base`
 * is the file its urls are relative to (an Inline's), null for the scene's.
 */
export function resolveTexture(out: ResolvedTexture, shape: ShapeNode, images: TextureImages, base: string | null): ResolvedTexture {
  const a = shape.appearance, node = a?.texture ?? null;
  const image = node ? images.of(node, base) : null;
  out.image = image && !image.failed && image.href !== null ? image : null;
  const m = out.matrix, tt = a?.textureTransform ?? null;
  if (!tt) {
    m.set([1, 0, 0, 1, 0, 0]);
  } else {
    // 18.4.9: Tc' = −C × S × R × C × T × Tc, applied right to left: s' = S·R·(s + T + C) − C (as X_ITE does;
    // bench:textures matches it within 2.5 of 255 on each of the five fields alone)
    const [cs, ct] = tt.center, [ss, st] = tt.scale, [ts, tq] = tt.translation;
    const cos = Math.cos(tt.rotation), sin = Math.sin(tt.rotation);
    m[0] = ss * cos; m[1] = st * sin; m[2] = -ss * sin; m[3] = st * cos;
    m[4] = m[0] * (ts + cs) + m[2] * (tq + ct) - cs;
    m[5] = m[1] * (ts + cs) + m[3] * (tq + ct) - ct;
  }
  return out;
}

/**
 * Splits a lit textured shape's material (see the header): `m` keeps the
 * ambient and diffuse terms (the diffuse colour white under an RGB image)
 * and loses the emissive and specular ones, which go to the overlay when
 * they add anything. An unlit or untextured material is left as it is.
 */
export function texturedMaterial(m: ResolvedMaterial, t: ResolvedTexture): void {
  t.overlay = null;
  if (!t.image || !m.lit) return;
  const adds = m.emissive.some((v) => v > 0) || m.specular.some((v) => v > 0);
  if (adds) {
    t.overlay = {
      lit: true, diffuse: new Float64Array(3), emissive: Float64Array.from(m.emissive), specular: Float64Array.from(m.specular),
      ambientIntensity: 0, shininess: m.shininess, transparency: m.transparency,
    };
  }
  m.emissive.fill(0);
  m.specular.fill(0);
  if (t.image.components !== 1 && t.image.components !== 2) m.diffuse.fill(1);
}
