/**
 * Where an <x3d-svg> reads its scene from: `src`, or, as X_ITE's
 * <x3d-canvas> takes it, `url` — an MFString of alternatives (X3D 4,
 * 9.2.1: "the first one that can be read is used"), tried in order until
 * one answers.
 */

import { LimitError } from '../limits.js';
import { DEFAULT_LIMITS } from '../options.js';
import { decodeX3D } from '../x3d/decode.js';
import { inflateX3D } from '../x3d/inflate.js';
import { readBody } from '../x3d/fetch.js';
import { parseField } from '../x3d/fields.js';
import { X3DParseError } from '../x3d/parse.js';

const PROTOCOLS = new Set(['http:', 'https:', 'file:', 'blob:', 'data:']);

/** The files the element is asked for: `src`, else the entries of `url`. */
export function sourcesOf(el: Element): string[] {
  const src = el.getAttribute('src');
  if (src !== null && src.trim() !== '') return [src.trim()];
  const url = el.getAttribute('url');
  if (url === null || url.trim() === '') return [];
  const r = parseField('MFString', url);
  return (r.ok ? (r.value as string[]) : [url]).map((s) => s.trim()).filter((s) => s !== '');
}

/** A file's name for messages: the last part of its path. */
export function fileLabel(src: string): string {
  return src.split(/[?#]/)[0]!.split('/').pop() || src;
}

/**
 * The text of the first of `urls` that can be read, and which one it was. A file that is read
 * but is not X3D text, or is past maxBytes, ends the search (it answered,
 * wrongly); one that cannot be fetched gives way to the next. Rejects with
 * every reason when none can be read, and with the AbortError if aborted.
 */
export async function fetchScene(urls: readonly string[], name: string, baseURI: string, abort: AbortController | null): Promise<{ text: string; src: string }> {
  const reasons: string[] = [];
  const say = (src: string, why: string): void => { reasons.push(urls.length > 1 ? `${src}: ${why}` : why); };
  for (const src of urls) {
    let url: URL;
    try {
      url = new URL(src, baseURI);
    } catch {
      say(src, `'${src}' is not a valid URL`);
      continue;
    }
    if (!PROTOCOLS.has(url.protocol)) {
      say(src, `${url.protocol} URLs are not loaded`);
      continue;
    }
    try {
      const res = await fetch(url, abort ? { signal: abort.signal } : {});
      if (!res.ok) {
        say(src, `the server answered ${res.status} ${res.statusText}`.trim());
        continue;
      }
      const charset = /charset\s*=\s*"?([\w.-]+)/i.exec(res.headers.get('content-type') ?? '')?.[1];
      const label = urls.length > 1 ? fileLabel(src) : name;
      const bytes = await inflateX3D(await readBody(res, DEFAULT_LIMITS.maxBytes, abort), DEFAULT_LIMITS.maxBytes, label);
      return { text: decodeX3D(bytes, label, charset), src };
    } catch (e) {
      if ((e as Error)?.name === 'AbortError' || e instanceof X3DParseError || e instanceof LimitError) throw e;
      const message = e instanceof Error ? e.message : String(e);
      say(src, typeof location !== 'undefined' && location.protocol === 'file:'
        ? 'browsers do not let a page opened from a file load other files; serve the page over http'
        : `the request failed (${message}): the network, or a server that does not allow this page to read it`);
    }
  }
  throw new Error(`Could not load ${name}: ${reasons.join('; ')}`);
}
