/**
 * Output options shared by renderToString, the Viewer and the CLI, checked
 * in one place: a bad option is a RangeError naming it, never a broken SVG.
 */

import { NORMAL_WEIGHTINGS } from './geometry/normals.js';
import type { Limits } from './limits.js';
import type { PenOptions } from './illustrate/pen.js';
import type { RenderOptions, Visibility } from './render.js';

/** Drawing styles (illustrate/style.ts): shaded polygons, the flat planar map, pen and ink. */
export type Style = 'shaded' | 'regions' | 'pen-and-ink';
export const STYLES: readonly Style[] = ['shaded', 'regions', 'pen-and-ink'];

/** The renderer options a style needs: the regions and pen-and-ink styles map flat faces without seam overlap. */
export function renderOptionsFor<T extends RenderOptions>(style: Style | undefined, o: T): T {
  return style === undefined || style === 'shaded' ? o : { ...o, shading: 'flat', seamOverlap: 0 };
}

export interface OutputOptions extends RenderOptions, Limits {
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
  /**
   * 'shaded' (default): shaded polygons in visibility order; 'regions': the
   * visible part of every face exactly once, flat, one path per fill (for
   * print, plotters and editing); 'pen-and-ink': the scene drawn in ink
   * strokes and outlines. The last two default to a white background.
   */
  style?: Style;
  /** Pen-and-ink: nib, waviness, pressure, outline, accent, seed, ink (see illustrate/pen.ts). */
  pen?: PenOptions;
}

export function checkStyle(v: Style | undefined): Style {
  if (v === undefined) return 'shaded';
  if (!(STYLES as readonly unknown[]).includes(v)) {
    throw new OptionError(`style must be one of ${STYLES.map((x) => `'${x}'`).join(', ')} (got ${JSON.stringify(v)})`);
  }
  return v;
}

const PEN_RANGES: Record<string, [number, number]> = {
  nib: [0.05, 20], waviness: [0, 20], pressure: [0, 1], outline: [0, 20], accent: [0, 10], seed: [-2147483648, 2147483647],
  ink: [0, 0xffffff],
};

export function checkPen(p: PenOptions | undefined): PenOptions {
  if (p === undefined) return {};
  if (typeof p !== 'object' || p === null) throw new OptionError(`pen must be an object (got ${String(p)})`);
  for (const [k, v] of Object.entries(p)) {
    const r = PEN_RANGES[k];
    if (!r) throw new OptionError(`pen.${k} is not a pen option (${Object.keys(PEN_RANGES).join(', ')})`);
    if (typeof v !== 'number' || !(v >= r[0] && v <= r[1])) throw new OptionError(`pen.${k} must be a number ${r[0]}–${r[1]} (got ${String(v)})`);
  }
  return p;
}

/** An SVG id prefix: a letter or _, then letters, digits, _ . - (so `url(#…)` needs no escaping). */
export function checkIdPrefix(v: string | undefined): string | undefined {
  if (v !== undefined && !(typeof v === 'string' && /^[A-Za-z_][\w.-]*$/.test(v))) {
    throw new OptionError(`idPrefix must start with a letter or _ and hold only letters, digits, _ . - (got ${JSON.stringify(v)})`);
  }
  return v;
}

/** A bad option value (size, precision, colour, Viewpoint, tessellation …). */
export class OptionError extends RangeError {
  override name = 'OptionError';
}

const COLOR = /^(#[0-9a-fA-F]{3,8}|rgba?\(\s*[\d.%\s,/]+\)|[a-zA-Z]{3,24})$/;

export function checkSize(name: string, v: number | undefined, fallback: number): number {
  if (v === undefined) return fallback;
  if (typeof v !== 'number' || !Number.isFinite(v) || v <= 0 || v > 1e6) {
    throw new OptionError(`${name} must be a positive number of pixels (got ${String(v)})`);
  }
  return v;
}

export function checkPrecision(v: number | undefined): number {
  if (v === undefined) return 1;
  if (!Number.isInteger(v) || v < 0 || v > 6) throw new OptionError(`precision must be an integer 0–6 (got ${String(v)})`);
  return v;
}

export function checkBackground(v: string | null | undefined, fallback = '#000000'): string | null {
  if (v === undefined) return fallback;
  if (v === null || v === 'none' || v === 'transparent') return null;
  if (typeof v !== 'string' || !COLOR.test(v.trim())) {
    throw new OptionError(`background must be a CSS colour such as #ffffff, rgb(…) or a colour name (got ${String(v)})`);
  }
  return v.trim();
}

export function checkTessellation(o: RenderOptions): void {
  const t = o.tessellation;
  if (t !== undefined && t !== 'auto' && t !== 'seed') {
    const ok = typeof t === 'object' && t !== null && Number.isInteger(t.segments) && t.segments >= 3 && t.segments <= 1024
      && (t.rings === undefined || (Number.isInteger(t.rings) && t.rings >= 2 && t.rings <= 1024));
    if (!ok) throw new OptionError(`tessellation must be 'auto', 'seed' or { segments: 3–1024, rings?: 2–1024 } (got ${JSON.stringify(t)})`);
  }
  if (o.tolerancePx !== undefined && !(typeof o.tolerancePx === 'number' && o.tolerancePx > 0 && o.tolerancePx < 1e6)) {
    throw new OptionError(`tolerancePx must be a positive number of pixels (got ${String(o.tolerancePx)})`);
  }
  if (o.maxSegments !== undefined && !(Number.isInteger(o.maxSegments) && o.maxSegments >= 8 && o.maxSegments <= 1024)) {
    throw new OptionError(`maxSegments must be a whole number 8–1024 (got ${String(o.maxSegments)})`);
  }
}

export function checkVisibility(v: Visibility | undefined): void {
  if (v !== undefined && v !== 'exact' && v !== 'painter') {
    throw new OptionError(`visibility must be 'exact' or 'painter' (got ${JSON.stringify(v)})`);
  }
}

export function checkShading(o: RenderOptions): void {
  if (o.shading !== undefined && o.shading !== 'gouraud' && o.shading !== 'flat') {
    throw new OptionError(`shading must be 'gouraud' or 'flat' (got ${JSON.stringify(o.shading)})`);
  }
  if (o.seamOverlap !== undefined && !(typeof o.seamOverlap === 'number' && o.seamOverlap >= 0 && o.seamOverlap <= 4)) {
    throw new OptionError(`seamOverlap must be a number of pixels 0–4 (got ${String(o.seamOverlap)})`);
  }
  if (o.shadingTolerance !== undefined
    && !(typeof o.shadingTolerance === 'number' && o.shadingTolerance >= 0.25 && o.shadingTolerance <= 255)) {
    throw new OptionError(`shadingTolerance must be a number of colour steps 0.25–255 (got ${String(o.shadingTolerance)})`);
  }
  if (o.normals !== undefined && !(NORMAL_WEIGHTINGS as readonly string[]).includes(o.normals)) {
    throw new OptionError(`normals must be one of ${NORMAL_WEIGHTINGS.map((w) => `'${w}'`).join(', ')} (got ${JSON.stringify(o.normals)})`);
  }
}
