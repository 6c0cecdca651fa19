/**
 * A PixelTexture's image (SFImage, 5.3.6) as a PNG data URL, which a
 * picture can carry and every SVG reader shows. The PNG (ISO/IEC 15948)
 * is written here: its header, one IDAT chunk of the scanlines (filter
 * type 0) compressed by fflate's zlib, and its end; each chunk with its
 * CRC-32. fflate works the same in Node and in a page, and needs nothing
 * of either at load (the script-tag bundle carries it).
 */

import { zlibSync } from 'fflate';

/** PNG colour types by component count: grey, grey + alpha, RGB, RGBA. */
const COLOR_TYPE = [0, 0, 4, 2, 6];

/**
 * `image`: width, height, components, then a number per pixel from the
 * lower left, row by row upwards (0xRRGGBBAA for four components, 0xIIAA
 * for two). PNG rows run from the top, so the rows are turned over.
 */
export function pngDataUrl(image: readonly number[], w: number, h: number, c: number): string {
  const row = w * c + 1, raw = new Uint8Array(row * h);
  for (let y = 0; y < h; y++) {
    const o = (h - 1 - y) * row; // raw[o] = 0: no filter
    for (let x = 0; x < w; x++) {
      const p = image[3 + y * w + x]!;
      for (let k = 0; k < c; k++) raw[o + 1 + x * c + k] = (p >>> (8 * (c - 1 - k))) & 0xff;
    }
  }
  const header = new Uint8Array(13);
  const dv = new DataView(header.buffer);
  dv.setUint32(0, w);
  dv.setUint32(4, h);
  header[8] = 8; // bits per component
  header[9] = COLOR_TYPE[c]!;
  const png = concat([
    new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', header), chunk('IDAT', zlibSync(raw, { level: 6 })), chunk('IEND', new Uint8Array(0)),
  ]);
  return `data:image/png;base64,${base64(png)}`;
}

function chunk(type: string, data: Uint8Array): Uint8Array {
  const out = new Uint8Array(12 + data.length), dv = new DataView(out.buffer);
  dv.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(data, 8);
  dv.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
  return out;
}

let table: Uint32Array | null = null;

/** CRC-32 as PNG takes it (polynomial 0xEDB88320, reflected). */
function crc32(b: Uint8Array): number {
  if (!table) {
    table = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      table[n] = c >>> 0;
    }
  }
  let c = 0xffffffff;
  for (let i = 0; i < b.length; i++) c = table[(c ^ b[i]!) & 0xff]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function concat(parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) { out.set(p, o); o += p.length; }
  return out;
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}
