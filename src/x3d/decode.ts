/**
 * Bytes of an X3D file → text. XML says how a document is encoded (XML 1.0
 * §4.3.3, Appendix F): a byte order mark, or else the `encoding` of the
 * XML declaration, or else UTF-8. The bytes are decoded strictly: one that
 * is not valid in the encoding is an X3DParseError at its line and column,
 * never a silent U+FFFD in a DEF name or a number.
 */

import { LimitError, count } from '../limits.js';
import { limitOf, type Limits } from '../options.js';
import { formatOfBytes } from './sniff.js';
import { X3DParseError } from './xml.js';

/** Encodings X3D files are found in, by the names XML declarations give them. */
const ENCODINGS = new Map([
  ['utf-8', 'utf-8'], ['utf8', 'utf-8'], ['us-ascii', 'utf-8'], ['ascii', 'utf-8'],
  ['utf-16', 'utf-16le'], ['utf-16le', 'utf-16le'], ['utf-16be', 'utf-16be'],
  ['iso-8859-1', 'windows-1252'], ['latin1', 'windows-1252'], ['latin-1', 'windows-1252'],
  ['windows-1252', 'windows-1252'], ['cp1252', 'windows-1252'],
  ['iso-8859-15', 'iso-8859-15'],
]);

/**
 * `fallback`: the encoding to assume when the file names none (e.g. the
 * charset an HTTP server sent); otherwise UTF-8. More bytes than
 * `maxBytes` is a LimitError; a compressed or binary file an X3DParseError
 * naming its format.
 */
export function decodeX3D(bytes: Uint8Array, file?: string, fallback?: string, limits: Pick<Limits, 'maxBytes'> = {}): string {
  checkBytes(bytes.length, limitOf(limits, 'maxBytes'));
  const other = formatOfBytes(bytes);
  if (other) throw new X3DParseError(other, 1, 1, file);
  let encoding = (fallback && ENCODINGS.get(fallback.toLowerCase())) || 'utf-8', skip = 0;
  if ((bytes[0] === 0xff && bytes[1] === 0xfe && bytes[2] === 0 && bytes[3] === 0) || (bytes[0] === 0 && bytes[1] === 0 && bytes[2] === 0xfe && bytes[3] === 0xff)) {
    throw new X3DParseError('the file is in UTF-32 (its byte order mark says so), which x3d-svg does not read (UTF-8, UTF-16 and ISO-8859-1 are read)', 1, 1, file);
  }
  if (bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf) skip = 3;
  else if (bytes[0] === 0xff && bytes[1] === 0xfe) { encoding = 'utf-16le'; skip = 2; }
  else if (bytes[0] === 0xfe && bytes[1] === 0xff) { encoding = 'utf-16be'; skip = 2; }
  else if (bytes[0] === 0x3c && bytes[1] === 0x00 && bytes[2] === 0x3f && bytes[3] === 0x00) encoding = 'utf-16le';
  else if (bytes[0] === 0x00 && bytes[1] === 0x3c && bytes[2] === 0x00 && bytes[3] === 0x3f) encoding = 'utf-16be';
  else {
    // the declaration is ASCII in every encoding this reads without a mark
    const head = String.fromCharCode(...bytes.subarray(0, Math.min(bytes.length, 200)));
    const m = /^<\?xml[^>]*\sencoding\s*=\s*["']([A-Za-z][\w.-]*)["']/.exec(head);
    if (m) {
      let named = ENCODINGS.get(m[1]!.toLowerCase());
      // a declaration readable as ASCII cannot be UTF-16 (XML 1.0 Appendix F): a mislabelled UTF-8 file
      if (named === 'utf-16le' || named === 'utf-16be') named = 'utf-8';
      if (!named) {
        throw new X3DParseError(`the file declares encoding="${m[1]}", which x3d-svg does not read (UTF-8, UTF-16 and ISO-8859-1 are read)`,
          1, head.indexOf(m[1]!) + 1, file);
      }
      encoding = named;
    }
  }
  let body = bytes.subarray(skip);
  try {
    return new TextDecoder(encoding, { fatal: true }).decode(body);
  } catch {
    // A ClassicVRML or VRML97 comment is never read: bytes of another encoding there (a Shift_JIS
    // note in a "utf8" file) are blanked; anywhere else they are still an error.
    const vrml = encoding === 'utf-8' && /^#(VRML|X3D) V/.test(String.fromCharCode(...body.subarray(0, 8)));
    if (vrml) {
      body = blankComments(body);
      try {
        return new TextDecoder(encoding, { fatal: true }).decode(body);
      } catch { /* a bad byte outside the comments: said below */ }
    }
    // find the first bad byte, to say where it is
    const at = encoding === 'utf-8' ? firstBadUtf8(body) : encoding.startsWith('utf-16') ? firstBadUtf16(body, encoding === 'utf-16le') : 0;
    const before = new TextDecoder(encoding).decode(body.subarray(0, at));
    const line = before.split('\n').length, column = before.length - before.lastIndexOf('\n');
    const b = body[at] ?? 0;
    throw new X3DParseError(
      `byte 0x${b.toString(16).toUpperCase().padStart(2, '0')} is not ${encoding === 'utf-8' ? 'UTF-8' : encoding.toUpperCase()} text` +
      (encoding !== 'utf-8' ? '' : vrml ? ' (ClassicVRML and VRML97 files are UTF-8)' : ' (a file in another encoding must say so in <?xml … encoding="…"?>)'),
      line, column, file);
  }
}

/** A copy of ClassicVRML bytes with every byte past 0x7F inside a # comment (outside strings) made a space. */
function blankComments(b: Uint8Array): Uint8Array {
  const out = b.slice();
  let inString = false, inComment = false;
  for (let i = 0; i < out.length; i++) {
    const c = out[i]!;
    if (inComment) {
      if (c === 10 || c === 13) inComment = false;
      else if (c >= 0x80) out[i] = 0x20;
    } else if (inString) {
      if (c === 0x5c) i++;
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) inString = true;
    else if (c === 0x23) inComment = true;
  }
  return out;
}

/** Throws the maxBytes LimitError when `length` bytes are more than the limit. */
export function checkBytes(length: number, maxBytes: number): void {
  if (length > maxBytes) {
    throw new LimitError(`the file is more than ${count(maxBytes)} bytes long (the limit maxBytes)`, 'maxBytes', maxBytes);
  }
}

/** Offset of the first byte of an unpaired surrogate, or of a last half unit. */
function firstBadUtf16(b: Uint8Array, little: boolean): number {
  const units = b.length >> 1;
  for (let i = 0; i < units; i++) {
    const u = little ? b[2 * i]! | (b[2 * i + 1]! << 8) : (b[2 * i]! << 8) | b[2 * i + 1]!;
    if (u >= 0xd800 && u <= 0xdbff) {
      const n = i + 1 < units ? (little ? b[2 * i + 2]! | (b[2 * i + 3]! << 8) : (b[2 * i + 2]! << 8) | b[2 * i + 3]!) : -1;
      if (n >= 0xdc00 && n <= 0xdfff) { i++; continue; }
      return 2 * i;
    }
    if (u >= 0xdc00 && u <= 0xdfff) return 2 * i;
  }
  return 2 * units; // an odd byte at the end
}

/** Offset of the first byte that does not continue a valid UTF-8 sequence. */
function firstBadUtf8(b: Uint8Array): number {
  let i = 0;
  while (i < b.length) {
    const c = b[i]!;
    let n = 0, min = 0;
    if (c < 0x80) { i++; continue; }
    if (c >= 0xc2 && c <= 0xdf) { n = 1; min = 0x80; }
    else if (c >= 0xe0 && c <= 0xef) { n = 2; min = 0x800; }
    else if (c >= 0xf0 && c <= 0xf4) { n = 3; min = 0x10000; }
    else return i;
    let code = c & (0x3f >> n);
    for (let k = 1; k <= n; k++) {
      const d = b[i + k];
      if (d === undefined || (d & 0xc0) !== 0x80) return i;
      code = (code << 6) | (d & 0x3f);
    }
    if (code < min || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return i;
    i += n + 1;
  }
  return b.length;
}
