/**
 * How finely to tessellate a curved primitive for the size it appears on
 * screen. An n-gon inscribed in a circle of radius ρ pixels misses the
 * circle by δ = ρ(1 − cos(π/n)) pixels (the sagitta of the chord each segment cuts), so
 * the fewest segments keeping the silhouette within `tolerancePx` is
 * n = π / acos(1 − tolerancePx/ρ). Levels are quantized so the unit-mesh
 * cache stays small and a slow zoom does not re-tessellate every frame.
 */

import type { TessellationOption } from '../options.js';
import type { Detail } from './unit-meshes.js';


/**
 * Segment counts 'auto' picks from. The coarsest ones serve objects a few
 * pixels across and draft frames while the camera moves (Renderer.setDraft).
 */
export const LEVELS: readonly number[] = [4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256];

/** The fixed counts of the SVG translator this project grew from ('seed' in options.ts). */
export const SEED_SPHERE: Detail = { segments: 8, rings: 8, fan: true };
export const SEED_ROUND: Detail = { segments: 16, rings: 8, fan: true };

export function segmentsFor(screenRadiusPx: number, tolerancePx: number): number {
  if (!(screenRadiusPx > tolerancePx)) return 3;
  return Math.PI / Math.acos(1 - tolerancePx / screenRadiusPx);
}

/**
 * The level index for a primitive whose circle appears `screenRadiusPx`
 * pixels in radius. `current` (or −1) adds hysteresis: a level is only
 * given up for a coarser one when a clearly coarser one suffices.
 */
export function chooseLevel(
  screenRadiusPx: number, tolerancePx: number, maxSegments: number, current: number, minSegments = 0,
): number {
  const need = Math.max(segmentsFor(screenRadiusPx, tolerancePx), minSegments);
  let level = 0;
  while (level < LEVELS.length - 1 && LEVELS[level]! < need && LEVELS[level + 1]! <= maxSegments) level++;
  if (current > level && current < LEVELS.length && need > LEVELS[current - 1]! * 0.8) return current;
  return level;
}

/**
 * Fewest segments for Gouraud shading of a curved surface: interpolating
 * N·L across a facet of angle 2π/n misses the true value by up to
 * 1 − cos(π/n) of the light (the chord's depth below the arc, as for
 * outlines), which 16 segments keep under 2 % (5 steps of 255). Below
 * GOURAUD_MIN_RADIUS pixels the outline tolerance alone decides: too few
 * pixels to see the shading.
 */
export const GOURAUD_MIN_SEGMENTS = 16;
export const GOURAUD_MIN_RADIUS = 4;

export function detailOf(option: TessellationOption, kind: 'sphere' | 'round', level: number): Detail {
  if (option === 'seed') return kind === 'sphere' ? SEED_SPHERE : SEED_ROUND;
  if (option === 'auto') {
    const n = LEVELS[level]!;
    return { segments: n, rings: Math.max(n < 8 ? 2 : 4, Math.round(n / 2)), fan: false };
  }
  const n = Math.max(3, Math.floor(option.segments));
  return { segments: n, rings: Math.max(2, Math.floor(option.rings ?? n / 2)), fan: option.fan ?? false };
}
