/**
 * Resource limits. A renderer on the open web takes files from anyone, so
 * what one file can make it do is bounded, and going past a bound is a
 * clear error naming the option that raises it. Each is checked from the
 * sizes the file declares, before the work and the memory it bounds: a
 * file past one stops within seconds, and within them all a file costs at
 * most what the pipeline spends on a million polygons (BENCHMARKS.md,
 * "Hostile input"). Limits on the text itself (nesting, elements, values in
 * one field, polygons a mesh declares) are X3DParseErrors with a line and
 * column; the others (bytes, what the scene expands to) are LimitErrors.
 * The limits themselves, their defaults and their check are options
 * (options.ts: Limits, DEFAULT_LIMITS, limitOf).
 */

import type { LimitName } from './options.js';

/** A scene that needs more than a limit allows. */
export class LimitError extends RangeError {
  override name = 'LimitError';
  constructor(message: string, readonly limit: LimitName, readonly max: number) {
    super(message);
  }
}

/** 1234567 → "1,234,567", for messages. */
export const count = (n: number): string => n.toLocaleString('en-US');
