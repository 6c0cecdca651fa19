/**
 * Reading X3D files over the network in a page: a response's body within
 * maxBytes (stopped, not buffered, past it), and a file's text for
 * x3d/inlines.ts with the page's own rules (fetch's defaults: the page's
 * cookies for its own origin, CORS for others).
 */

import { checkBytes, decodeX3D } from './decode.js';
import { inflateX3D } from './inflate.js';

/** Schemes an Inline in a page may read. */
const READABLE = new Set(['http:', 'https:', 'file:', 'blob:']);

/** The text of the X3D file at `url` (absolute), at most maxBytes of it; throws with the reason in words. */
export async function fetchX3D(url: string, maxBytes: number): Promise<string> {
  const u = new URL(url);
  if (!READABLE.has(u.protocol)) throw new Error(`${u.protocol} urls are not read`);
  let res: Response;
  try {
    res = await fetch(u);
  } catch (e) {
    throw new Error(`the request failed (${(e as Error)?.message ?? String(e)})`);
  }
  if (!res.ok) throw new Error(`the server answered ${res.status} ${res.statusText}`.trim());
  const charset = /charset\s*=\s*"?([\w.-]+)/i.exec(res.headers.get('content-type') ?? '')?.[1];
  return decodeX3D(await inflateX3D(await readBody(res, maxBytes, null), maxBytes, url), url, charset);
}

/** A response body, refused past maxBytes (from its declared length, or as it streams in). */
export async function readBody(res: Response, maxBytes: number, abort: AbortController | null): Promise<Uint8Array> {
  const declared = Number(res.headers.get('content-length'));
  if (declared > 0) checkBytes(declared, maxBytes);
  const reader = res.body?.getReader?.();
  if (!reader) {
    const bytes = new Uint8Array(await res.arrayBuffer());
    checkBytes(bytes.length, maxBytes);
    return bytes;
  }
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > maxBytes) {
      abort?.abort();
      reader.cancel().catch(() => {});
      checkBytes(total, maxBytes);
    }
    chunks.push(value);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) { out.set(c, at); at += c.length; }
  return out;
}

