/**
 * A live picture's texture images (scene/texture.ts). Before the first
 * frame, each image's urls are made absolute against the file they were
 * read from (an Inline's, or the scene's), so the picture references them
 * wherever the page is. Then each image is tried as the page loads it
 * (CORS rules apply, as for any image): its urls in order (18.4.1), the
 * first that loads kept; one none of whose urls loads is a warning (among
 * the scene's, code 'image-failed'), and its shapes are drawn untextured,
 * in their material's colour — never a hole in the picture. An image the page may read the pixels of (same
 * origin, or served for CORS) gives its mean colour, which the regions
 * and pen-and-ink styles use.
 */

import type { SceneState } from '../scene/state.js';
import { absolute, type TextureImage } from '../scene/texture.js';

export interface ImageHost {
  /** The scene still shown is this one. */
  current(state: SceneState): boolean;
  /** A texture image could not be read: a warning (its shapes are drawn in their material). */
  warn(message: string, image: TextureImage): void;
  /** Draws again: an image's address or state changed. */
  redraw(): void;
}

/** The image's urls as the page reads them: absolute against its file, or `base` (data: URLs as they are). */
export function absoluteUrls(image: TextureImage, base: string): string[] {
  return image.urls.map((u) => (/^data:/i.test(u) ? u : absolute(u, image.base ?? base)));
}

/** Points every image of the scene at its first url, made absolute (before the first frame). */
export function placeImages(state: SceneState, base: string): void {
  for (const image of state.textures) {
    if (image.node.nodeType !== 'ImageTexture') continue;
    image.href = absoluteUrls(image, base)[0] ?? null;
  }
}

/** Tries each image of the scene (see the header). */
export function loadImages(state: SceneState, base: string, host: ImageHost): void {
  if (typeof Image !== 'function') return;
  for (const image of state.textures) {
    const urls = absoluteUrls(image, base);
    if (urls.length === 0) continue;
    const tryUrl = (k: number): void => {
      if (!host.current(state)) return;
      if (k >= urls.length) {
        state.textureFailed(image);
        host.warn(`${image.label}: ${urls.length > 1 ? `none of its ${urls.length} urls could` : `'${shortUrl(urls[0]!)}' could not`} be read as an image; `
          + 'its shapes are drawn untextured', image);
        host.redraw();
        return;
      }
      const img = new Image();
      img.crossOrigin = 'anonymous';
      img.onload = () => {
        if (!host.current(state)) return;
        let changed = image.href !== urls[k];
        image.href = urls[k]!;
        const mean = meanOf(img);
        if (mean >= 0 && mean !== image.mean) { state.textureRead(image, image.components, mean); changed = true; }
        if (changed) host.redraw();
      };
      img.onerror = () => tryUrl(k + 1);
      img.src = urls[k]!;
    };
    tryUrl(0);
  }
}

const shortUrl = (u: string): string => (u.length > 80 ? `${u.slice(0, 80)}…` : u);

/** The image's mean colour from a 1 × 1 drawing of it, or −1 where the page may not read its pixels. */
function meanOf(img: HTMLImageElement): number {
  try {
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 1;
    const ctx = canvas.getContext('2d');
    if (!ctx) return -1;
    ctx.drawImage(img, 0, 0, 1, 1);
    const d = ctx.getImageData(0, 0, 1, 1).data;
    return (d[0]! << 16) | (d[1]! << 8) | d[2]!;
  } catch {
    return -1;
  }
}
