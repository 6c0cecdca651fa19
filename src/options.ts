/**
 * Output options shared by renderToString, the Viewer and the CLI, checked
 * in one place: a bad option is a RangeError naming it, never a broken SVG.
 */

import type { RenderOptions } from './render.js';

export interface OutputOptions extends RenderOptions {
  /** Picture size in pixels (default 512 × 512 for string output). */
  width?: number;
  height?: number;
  /** Decimals in SVG coordinates (0–6, default 1: 0.05 px at most). */
  precision?: number;
  /**
   * Fill behind the scene: a CSS colour (hex, rgb()/rgba(), or a name), or
   * null for a transparent picture. Default black, X3D's default Background.
   */
  background?: string | null;
  /** Viewpoint to render: index in document order, or its description or DEF. */
  viewpoint?: number | string;
}

const COLOR = /^(#[0-9a-fA-F]{3,8}|rgba?\(\s*[\d.%\s,/]+\)|[a-zA-Z]{3,24})$/;

export function checkSize(name: string, v: number | undefined, fallback: number): number {
  if (v === undefined) return fallback;
  if (typeof v !== 'number' || !Number.isFinite(v) || v <= 0 || v > 1e6) {
    throw new RangeError(`${name} must be a positive number of pixels (got ${String(v)})`);
  }
  return v;
}

export function checkPrecision(v: number | undefined): number {
  if (v === undefined) return 1;
  if (!Number.isInteger(v) || v < 0 || v > 6) throw new RangeError(`precision must be an integer 0–6 (got ${String(v)})`);
  return v;
}

export function checkBackground(v: string | null | undefined): string | null {
  if (v === undefined) return '#000000';
  if (v === null || v === 'none' || v === 'transparent') return null;
  if (typeof v !== 'string' || !COLOR.test(v.trim())) {
    throw new RangeError(`background must be a CSS colour such as #ffffff, rgb(…) or a colour name (got ${String(v)})`);
  }
  return v.trim();
}
