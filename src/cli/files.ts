/**
 * The command's files: reading an input with a byte limit, making the
 * output directory, telling whether an output is an input, and writing a
 * picture so that nothing partial is ever left — not by a failed write,
 * not by Ctrl-C or SIGTERM in the middle of one.
 */

import { closeSync, fstatSync, mkdirSync, openSync, readSync, renameSync, rmdirSync, statSync, unlinkSync, writeFileSync } from 'node:fs';
import { open } from 'node:fs/promises';
import { basename, dirname, join, resolve } from 'node:path';
import { gunzipSync } from 'node:zlib';
import { checkBytes, decodeX3D } from '../x3d/decode.js';
import { inflatedTooLarge, isGzip } from '../x3d/inflate.js';
import { X3DParseError } from '../x3d/xml.js';
import { limitOf, type Limits } from '../options.js';

/**
 * A file's bytes as text: inflated first when they are gzip-compressed
 * (x3d/inflate.ts; at most maxBytes come out), then decoded (x3d/decode.ts).
 */
export function textOfBytes(bytes: Uint8Array, label: string, limits: Pick<Limits, 'maxBytes'>): string {
  if (isGzip(bytes)) {
    const maxBytes = limitOf(limits, 'maxBytes');
    try {
      bytes = gunzipSync(bytes, { maxOutputLength: maxBytes });
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code === 'ERR_BUFFER_TOO_LARGE') throw inflatedTooLarge(maxBytes);
      throw new X3DParseError(`the file is gzip-compressed, but its data is damaged (${(e as Error).message})`, 1, 1, label);
    }
  }
  return decodeX3D(bytes, label, undefined, limits);
}

/** A read that asks for more than maxBytes stops at the first byte past it. */
const CHUNK = 1 << 20;

/**
 * The bytes of a file, a pipe or a device, read until its end or until
 * more than `maxBytes` have come (a LimitError: `/dev/zero` or an endless
 * pipe stop there, at once, instead of filling the memory). A regular file
 * larger than the limit is refused from its size before anything is read.
 */
export function readLimited(path: string, maxBytes: number): Uint8Array {
  const fd = openSync(path, 'r');
  try {
    const st = fstatSync(fd);
    if (st.isDirectory()) throw Object.assign(new Error('it is a directory'), { code: 'EISDIR' });
    if (st.isFile()) checkBytes(st.size, maxBytes);
    const chunks: Uint8Array[] = [];
    let total = 0;
    for (;;) {
      const buffer = new Uint8Array(Math.min(CHUNK, maxBytes - total + 1));
      const n = readSync(fd, buffer, 0, buffer.length, null);
      if (n === 0) break;
      total += n;
      checkBytes(total, maxBytes);
      chunks.push(n === buffer.length ? buffer : buffer.subarray(0, n));
    }
    if (chunks.length === 1) return chunks[0]!;
    const out = new Uint8Array(total);
    let at = 0;
    for (const c of chunks) { out.set(c, at); at += c.length; }
    return out;
  } finally {
    closeSync(fd);
  }
}

/**
 * The bytes of a stream (standard input) until its end, or a LimitError as
 * soon as more than `maxBytes` have come: an endless pipe is not read on.
 */
export async function readStream(stream: AsyncIterable<Uint8Array | string>, maxBytes: number): Promise<Uint8Array> {
  const chunks: Uint8Array[] = [];
  let total = 0;
  for await (const chunk of stream) {
    const bytes = typeof chunk === 'string' ? new TextEncoder().encode(chunk) : chunk;
    total += bytes.length;
    checkBytes(total, maxBytes); // leaving the loop stops the stream
    chunks.push(bytes);
  }
  return new Uint8Array(Buffer.concat(chunks));
}

/**
 * Makes a directory and the missing ones above it, one at a time, so that
 * any failure is an error at once (a recursive mkdir under /proc can go on
 * failing quietly forever). A part of the path that exists and is not a
 * directory is an ENOTDIR error. Returns the directories it made, the
 * outermost first.
 */
export function makeDirectory(dir: string): string[] {
  const missing: string[] = [];
  for (let d = resolve(dir); ; d = dirname(d)) {
    let st;
    try {
      st = statSync(d);
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'ENOENT' || dirname(d) === d) throw e;
      missing.push(d);
      continue;
    }
    if (!st.isDirectory()) throw Object.assign(new Error(`${d} is not a directory`), { code: 'ENOTDIR' });
    break;
  }
  const made: string[] = [];
  for (let i = missing.length - 1; i >= 0; i--) {
    try {
      mkdirSync(missing[i]!);
      made.push(missing[i]!);
    } catch (e) {
      // made meanwhile by someone else is fine; anything else is not
      if ((e as NodeJS.ErrnoException).code !== 'EEXIST' || !statSync(missing[i]!).isDirectory()) throw e;
    }
  }
  return made;
}

/** Removes the directories makeDirectory made that are still empty, innermost first. */
export function removeEmpty(made: readonly string[]): void {
  for (let i = made.length - 1; i >= 0; i--) {
    try {
      rmdirSync(made[i]!);
    } catch {
      return; // not empty (or gone): nor are the ones above it
    }
  }
}

/** The identity of a file that exists (device and inode, so links count as the same file), or null. */
export function fileIdentity(path: string): string | null {
  try {
    const st = statSync(path);
    return `${st.dev}:${st.ino}`;
  } catch {
    return null;
  }
}

/**
 * A path that names something other than a regular file or a directory —
 * a device (/dev/null, /dev/stdout), a FIFO, a socket — which is written
 * to as it is: a temporary file renamed over it would replace it.
 */
function isSpecial(path: string): boolean {
  try {
    const st = statSync(path);
    return !st.isFile() && !st.isDirectory();
  } catch {
    return false;
  }
}

/** The temporary file a picture is written to before it is renamed into place. */
function tempFor(path: string): string {
  return join(dirname(path), `.${basename(path)}.${process.pid}.tmp`);
}

/** Writes `text` (as UTF-8) or bytes to `path` atomically: a temporary file, then a rename. */
export function writeAtomic(path: string, text: string | Uint8Array): void {
  if (isSpecial(path)) {
    writeFileSync(path, text);
    return;
  }
  const tmp = tempFor(path);
  try {
    writeFileSync(tmp, text);
    renameSync(tmp, path);
  } catch (e) {
    try { unlinkSync(tmp); } catch { /* it was never created */ }
    throw e;
  }
}

/** Thrown by writeInterruptible when a signal stopped it; nothing was left behind. */
export class Interrupted extends Error {
  constructor(readonly signal: NodeJS.Signals) {
    super(`interrupted by ${signal}`);
  }
}

/**
 * writeAtomic for one large picture, in chunks, giving way between them so
 * that SIGINT or SIGTERM are heard mid-write: the temporary file is then
 * removed and Interrupted thrown, and the output is as it was.
 *
 * For the tests only: X3DSVG_TEST_STALL=1 stops after the first chunk until
 * a signal comes, saying so on standard error, so a test can interrupt a
 * write at a known point.
 */
export async function writeInterruptible(path: string, data: string | Uint8Array, stderr: (t: string) => void): Promise<void> {
  // a device or FIFO is written to itself; anything else through a temporary file renamed into place
  const special = isSpecial(path);
  const tmp = special ? path : tempFor(path);
  let signal: NodeJS.Signals | null = null;
  let wake: (() => void) | null = null;
  const onSignal = (s: NodeJS.Signals): void => {
    signal ??= s;
    wake?.();
  };
  process.on('SIGINT', onSignal);
  process.on('SIGTERM', onSignal);
  let made = false;
  try {
    const bytes = typeof data === 'string' ? new TextEncoder().encode(data) : data;
    const file = await open(tmp, 'w');
    made = true;
    try {
      for (let at = 0; at < bytes.length || at === 0; at += CHUNK) {
        await file.write(bytes, at, Math.min(CHUNK, bytes.length - at));
        if (at === 0 && process.env.X3DSVG_TEST_STALL === '1') {
          stderr('x3d-svg: stalled for a test\n');
          const alive = setInterval(() => {}, 1000); // a pending promise alone does not keep Node running
          await new Promise<void>((r) => { wake = r; if (signal) r(); });
          clearInterval(alive);
        }
        if (signal) throw new Interrupted(signal);
        if (bytes.length === 0) break;
      }
    } finally {
      await file.close();
    }
    if (!special) renameSync(tmp, path);
  } catch (e) {
    if (made && !special) try { unlinkSync(tmp); } catch { /* gone already */ }
    throw e;
  } finally {
    process.off('SIGINT', onSignal);
    process.off('SIGTERM', onSignal);
  }
}
