/**
 * The command's texture images (scene/texture.ts). Each ImageTexture's
 * urls are tried in order (18.4.1) as local files, relative to the file
 * that names them: the first that is a readable file is the image. The
 * picture references it by a path relative to the output file (the
 * working directory for standard output), or, with --embed-images, holds
 * it as a data: URL; a PNG or PDF always embeds (the converter reads no
 * files). http and https urls are referenced as they are, and read only
 * with --network when they are to be embedded. An image none of whose urls
 * can be read is a warning, and its shapes are drawn untextured.
 */

import { readFileSync, statSync } from 'node:fs';
import { dirname, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { SceneState } from '../scene/state.js';
import type { TextureImage } from '../scene/texture.js';

export interface ImagePlacement {
  /** Where the output file goes (its directory is what relative hrefs are relative to), or null for standard output. */
  output: string | null;
  embed: boolean;
  /** The input file's URL, what the scene's own relative urls resolve against. */
  base: string;
  /** Reads an http(s) url's bytes (only with --network), or throws. */
  fetch: ((url: string) => Uint8Array) | null;
  maxBytes: number;
}

/** Sets each image's href (see the header); returns the warnings, one per image left untextured. */
export function placeImages(state: SceneState, p: ImagePlacement): string[] {
  const warnings: string[] = [];
  for (const image of state.textures) {
    if (image.node.nodeType !== 'ImageTexture') continue;
    const why: string[] = [];
    const href = firstReadable(image, p, why);
    if (href === null) {
      warnings.push(`${image.label}: ${why.join('; ') || 'it has no url'}; its shapes are drawn untextured`);
      state.textureFailed(image);
      continue;
    }
    image.href = href;
  }
  return warnings;
}

function firstReadable(image: TextureImage, p: ImagePlacement, why: string[]): string | null {
  for (const u of image.urls) {
    if (/^data:/i.test(u)) return u;
    let url: URL;
    try {
      url = new URL(u, image.base ?? p.base);
    } catch {
      why.push(`'${u}' is not a url`);
      continue;
    }
    if (url.protocol === 'http:' || url.protocol === 'https:') {
      if (!p.embed) return url.href;
      if (!p.fetch) { why.push(`${url.href} is on the network (--network reads it)`); continue; }
      try {
        const bytes = p.fetch(url.href);
        const type = imageType(bytes, url.pathname);
        if (type) return dataUrl(bytes, type);
        why.push(`${url.href} is not a PNG, JPEG, GIF, WebP or SVG image`);
      } catch (e) {
        why.push(`${url.href}: ${(e as Error).message}`);
      }
      continue;
    }
    if (url.protocol !== 'file:') { why.push(`${url.protocol} urls are not read`); continue; }
    const path = fileURLToPath(url);
    let bytes: Uint8Array | null = null;
    try {
      const st = statSync(path);
      if (!st.isFile()) { why.push(`${u}: not a regular file`); continue; }
      if (st.size > p.maxBytes) { why.push(`${u}: larger than ${p.maxBytes} bytes (maxBytes)`); continue; }
      // the first bytes tell whether it is an image at all
      bytes = readFileSync(path);
    } catch (e) {
      why.push(`${u}: cannot read (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
      continue;
    }
    const type = imageType(bytes, path);
    if (!type) { why.push(`${u} is not a PNG, JPEG, GIF, WebP or SVG image`); continue; }
    if (p.embed) return dataUrl(bytes, type);
    const from = p.output === null ? process.cwd() : dirname(p.output);
    const rel = relative(from, path).split(sep).map(encodeURIComponent).join('/');
    return rel || encodeURIComponent(path);
  }
  return null;
}

/** The image's MIME type from its first bytes (an SVG by its name or its text), or null. */
export function imageType(b: Uint8Array, name: string): string | null {
  if (b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) return 'image/png';
  if (b[0] === 0xff && b[1] === 0xd8 && b[2] === 0xff) return 'image/jpeg';
  if (b[0] === 0x47 && b[1] === 0x49 && b[2] === 0x46 && b[3] === 0x38) return 'image/gif';
  if (b[0] === 0x52 && b[1] === 0x49 && b[2] === 0x46 && b[3] === 0x46 && b[8] === 0x57 && b[9] === 0x45 && b[10] === 0x42 && b[11] === 0x50) return 'image/webp';
  const head = new TextDecoder().decode(b.subarray(0, 512));
  if (/\.svgz?$/i.test(name) || /<svg[\s>]/.test(head)) return 'image/svg+xml';
  return null;
}

function dataUrl(bytes: Uint8Array, type: string): string {
  return `data:${type};base64,${Buffer.from(bytes).toString('base64')}`;
}
