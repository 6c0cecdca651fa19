/**
 * A Shape's Appearance as the renderer reads it: its Material, its
 * FillProperties and its LineProperties with X3D's rules for what is
 * missing applied (ISO/IEC 19775-1, 12.4), written into objects a shape
 * instance keeps (and shares across USE).
 */

import type { BackgroundNode, ShapeNode } from '../x3d/graph.js';
import { DRAWN_HATCH_STYLES } from '../x3d/nodes.js';

/** Material values after X3D's rules for missing Appearance/Material (12.4.4). */
export interface ResolvedMaterial {
  lit: boolean;
  diffuse: Float64Array;
  emissive: Float64Array;
  specular: Float64Array;
  ambientIntensity: number;
  shininess: number;
  transparency: number;
}

/**
 * FillProperties after X3D's rules (12.4.2): without the node a polygon is
 * filled plainly and not hatched (the field has no effect, 12.4.1).
 */
export interface ResolvedFill {
  filled: boolean;
  hatched: boolean;
  /** r g b, 0–1. */
  hatchColor: Float64Array;
  /** 1–7: a style x3d-svg does not draw is 1 (see DRAWN_HATCH_STYLES). */
  hatchStyle: number;
  /** A FillProperties node is present. */
  given: boolean;
}

/**
 * LineProperties after X3D's rules (12.4.3): the width and dashes of line
 * geometry and of the pen-and-ink style's outlines; and PointProperties
 * (12.4.6, X3D 4): the size of a PointSet's dots.
 */
export interface ResolvedLine {
  applied: boolean;
  linetype: number;
  /** linewidthScaleFactor; one that is 0 or less asks for the thinnest line, reported as 1. */
  widthScale: number;
  /** A LineProperties node is present. */
  given: boolean;
  /** PointProperties: dot size scaleFactor / (a0 + a1·r + a2·r²), clamped to [pointMin, pointMax] px; without the node 1 px. */
  pointScale: number;
  pointMin: number;
  pointMax: number;
  attenuation: Float64Array;
}

export function resolveMaterial(out: ResolvedMaterial, shape: ShapeNode): ResolvedMaterial {
  const m = shape.appearance?.material ?? null;
  out.lit = m !== null;
  if (m === null) {
    // No Appearance or no Material: unlit, colour (1, 1, 1) (12.4.4).
    out.diffuse.fill(0);
    out.specular.fill(0);
    out.emissive.fill(1);
    out.ambientIntensity = 0;
    out.shininess = 0;
    out.transparency = 0;
    return out;
  }
  out.diffuse.set(m.diffuseColor);
  out.emissive.set(m.emissiveColor);
  out.specular.set(m.specularColor);
  out.ambientIntensity = m.ambientIntensity;
  out.shininess = m.shininess;
  out.transparency = m.transparency;
  return out;
}

/** The pattern a fill's hatching is drawn in: 7, the general-purpose section lining, is drawn as 3 (lines of positive slope). */
export const patternStyle = (f: ResolvedFill): number => (f.hatchStyle === 7 ? 3 : f.hatchStyle);

export function resolveFill(out: ResolvedFill, shape: ShapeNode): ResolvedFill {
  const f = shape.appearance?.fillProperties ?? null;
  out.given = f !== null;
  if (f === null) {
    out.filled = true;
    out.hatched = false;
    out.hatchColor.fill(1);
    out.hatchStyle = 1;
    return out;
  }
  out.filled = f.filled;
  out.hatched = f.hatched;
  out.hatchColor.set(f.hatchColor);
  out.hatchStyle = f.hatchStyle >= 1 && f.hatchStyle <= DRAWN_HATCH_STYLES ? f.hatchStyle : 1;
  return out;
}

export function resolveLine(out: ResolvedLine, shape: ShapeNode): ResolvedLine {
  const l = shape.appearance?.lineProperties ?? null;
  out.given = l !== null;
  out.applied = l !== null && l.applied;
  out.linetype = l?.linetype ?? 1;
  out.widthScale = l !== null && l.linewidthScaleFactor > 0 ? l.linewidthScaleFactor : 1;
  const p = shape.appearance?.pointProperties ?? null;
  out.pointScale = p?.pointSizeScaleFactor ?? 1;
  out.pointMin = p?.pointSizeMinValue ?? 1;
  out.pointMax = Math.max(out.pointMin, p?.pointSizeMaxValue ?? 1);
  if (p) out.attenuation.set(p.attenuation);
  else out.attenuation.set([1, 0, 0]);
  return out;
}

/**
 * The Background's colour as CSS, the picture's own background: its first
 * sky colour with its transparency; null when wholly transparent, or when
 * it is see-through and drawn in bands (backdrop/sky.ts), which then cover the picture.
 */
export function backgroundCss(b: BackgroundNode): string | null {
  const alpha = 1 - b.transparency;
  if (!(alpha > 0)) return null;
  if (alpha < 1 && banded(b)) return null;
  const [r, g, bl] = [0, 1, 2].map((k) => Math.round(Math.min(1, Math.max(0, b.skyColor[k] ?? 0)) * 255));
  if (alpha >= 1) return `#${((1 << 24) | (r! << 16) | (g! << 8) | bl!).toString(16).slice(1)}`;
  return `rgba(${r}, ${g}, ${bl}, ${Math.round(alpha * 1000) / 1000})`;
}

/** Whether a see-through Background is drawn by the sky stage (bands, or its one colour), not as the picture's background colour. */
export function banded(b: BackgroundNode): boolean {
  return b.groundColor.length >= 3 * (b.groundAngle.length + 1) || (b.skyAngle.length > 0 && b.skyColor.length >= 6);
}
