/**
 * gzip-compressed X3D files (.x3dz, .x3dvz, .wrz, .gz: RFC 1952), told
 * from their first two bytes, not their name. In a page they are inflated
 * with the platform's DecompressionStream; the command inflates with
 * node:zlib (cli/files.ts). Either way the inflated bytes are held to
 * maxBytes while they come out, so a small file that inflates to gigabytes
 * (a decompression bomb) stops at the limit with a LimitError.
 */

import { LimitError, count } from '../limits.js';
import { X3DParseError } from './xml.js';

/** True when the bytes begin as a gzip member does (1F 8B). */
export function isGzip(bytes: Uint8Array): boolean {
  return bytes[0] === 0x1f && bytes[1] === 0x8b;
}

/** The bytes of a gzip file inflated, at most maxBytes of them; other bytes as they are. */
export async function inflateX3D(bytes: Uint8Array, maxBytes: number, file?: string): Promise<Uint8Array> {
  if (!isGzip(bytes)) return bytes;
  if (typeof DecompressionStream === 'undefined') {
    throw new Error('this platform cannot inflate gzip files (it has no DecompressionStream)');
  }
  const stream = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('gzip'));
  const reader = stream.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.length;
      if (total > maxBytes) {
        reader.cancel().catch(() => {});
        throw inflatedTooLarge(maxBytes);
      }
      chunks.push(value);
    }
  } catch (e) {
    if (e instanceof LimitError) throw e;
    throw new X3DParseError(`the file is gzip-compressed, but its data is damaged (${(e as Error)?.message ?? String(e)})`, 1, 1, file);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) { out.set(c, at); at += c.length; }
  return out;
}

/** The LimitError of a file whose inflated bytes pass maxBytes. */
export function inflatedTooLarge(maxBytes: number): LimitError {
  return new LimitError(`the file inflates to more than ${count(maxBytes)} bytes (the limit maxBytes)`, 'maxBytes', maxBytes);
}
