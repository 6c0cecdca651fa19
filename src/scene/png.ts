/**
 * A PixelTexture's image (SFImage, 5.3.6) as a PNG data URL, which a
 * picture can carry and every SVG reader shows. The PNG is written by
 * fast-png (its deflate is fflate's), the same in Node and in a page.
 */

import { encode } from 'fast-png';

/**
 * `image`: width, height, components, then a number per pixel from the
 * lower left, row by row upwards (0xRRGGBBAA for four components, 0xIIAA
 * for two). PNG rows run from the top, so the rows are turned over.
 */
export function pngDataUrl(image: readonly number[], w: number, h: number, c: number): string {
  const data = new Uint8Array(w * h * c);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const p = image[3 + y * w + x]!, o = ((h - 1 - y) * w + x) * c;
      for (let k = 0; k < c; k++) data[o + k] = (p >>> (8 * (c - 1 - k))) & 0xff;
    }
  }
  return `data:image/png;base64,${base64(encode({ width: w, height: h, data, channels: c, depth: 8 }))}`;
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}
