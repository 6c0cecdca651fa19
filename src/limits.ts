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
 */

import { OptionError } from './options.js';
import type { LimitName } from './x3d/xml.js';

export interface Limits {
  /** Bytes of one file (characters of a document given as text; default 128 MiB), checked while it is read. */
  maxBytes?: number;
  /** Deepest element nesting (default 512). */
  maxDepth?: number;
  /** Elements in one document (default 1,000,000). */
  maxElements?: number;
  /** Numbers (or strings) in one field (default 16,777,216). */
  maxValues?: number;
  /** Shapes the scene expands to, each USE of a group counting again (default 200,000). */
  maxShapes?: number;
  /** Lights the scene expands to, each USE counting again (default 1,024): every light is looked at for every shape. */
  maxLights?: number;
  /** Polygons in one frame, before culling (default 1,000,000); what meshes declare is counted before they are built. */
  maxPolygons?: number;
}

export const DEFAULT_LIMITS: Required<Limits> = {
  maxBytes: 128 * 1024 * 1024,
  maxDepth: 512,
  maxElements: 1_000_000,
  maxValues: 16_777_216,
  maxShapes: 200_000,
  maxLights: 1024,
  maxPolygons: 1_000_000,
};

/** A scene that needs more than a limit allows. */
export class LimitError extends RangeError {
  override name = 'LimitError';
  constructor(message: string, readonly limit: LimitName, readonly max: number) {
    super(message);
  }
}

/** A limit option: a positive integer, or the default. */
export function limitOf(options: Limits, name: keyof Limits): number {
  const v = options[name];
  if (v === undefined) return DEFAULT_LIMITS[name];
  if (!Number.isInteger(v) || v < 1) throw new OptionError(`${name} must be a positive integer (got ${String(v)})`);
  return v;
}

/** 1234567 → "1,234,567", for messages. */
export const count = (n: number): string => n.toLocaleString('en-US');
