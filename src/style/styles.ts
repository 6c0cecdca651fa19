/**
 * The drawing styles beside the default shaded polygons, composed from one
 * computed frame:
 *
 *   'regions'      the planar map (regions/map.ts): every visible region
 *                  exactly once, filled flat, one path per fill (regions.ts)
 *   'pen-and-ink'  the planar map drawn in ink strokes and outlines
 *                  (pen.ts, pen-and-ink.ts)
 *
 * Both need the frame flat-shaded and without seam overlap (the map is of
 * the faces as they are), which options.ts's renderOptionsFor() sets. This
 * module and what it imports are loaded when a picture first needs them
 * (ui/lazy.ts; x3d-svg.styles.js for the script-tag bundle); draw.ts is the
 * stage that calls it.
 */

import { now } from '../base/clock.js';
import type { PenOptions, Style } from '../options.js';
import type { Renderer } from '../render.js';
import { RegionMap } from '../regions/map.js';
import type { ShapeInstance } from '../scene/state.js';
import { packRgb } from '../shade/gouraud.js';
import type { Layers, LinkArea, StyleStats } from './picture.js';
import { union, type Paths64 } from '../regions/clip.js';
import { urlLinks } from '../scene/links.js';
import { ringsPath } from '../svg/layers.js';
import { DEFAULT_STYLE, PenScratch, type Illustration, type ShapeStyle } from './pen.js';
import { illustrate, inkLayers } from './pen-and-ink.js';
import { regionLayers } from './regions.js';
import { solidOf } from '../scene/bounds.js';

/** Each renderer's stroke buffers, reused frame after frame. */
const scratches = new WeakMap<Renderer, PenScratch>();

export type { Style } from '../options.js';
export type { StyleStats };

/** A layered style's drawing, with the planar map and the illustration it was made from. */
export interface Styled extends Layers {
  map: RegionMap;
  illustration: Illustration | null;
}

/** What a shape's FillProperties and LineProperties ask of the pen (X3D 12.4.3, 12.4.5). */
export function shapeStyle(s: ShapeInstance): ShapeStyle {
  const f = s.fill, l = s.line;
  if (!f.given && !l.given) return DEFAULT_STYLE;
  let tone: ShapeStyle['tone'] = 'texture';
  if (f.given) tone = f.filled ? (f.hatched ? 'hatch' : 'texture') : (f.hatched ? 'pattern' : 'none');
  // hatchColor defaults to white, which is no ink on white paper: the pen's own ink then
  const rgb = packRgb(f.hatchColor, 0);
  return {
    tone, hatchStyle: f.hatchStyle, ink: rgb === 0xffffff ? 0 : rgb,
    lineScale: l.given && l.applied ? l.widthScale : 1, linetype: l.given && l.applied ? l.linetype : 1,
  };
}

/** A shape whose drawn faces never overlap each other: a convex mesh with its back faces culled. */
export function convexAndSolid(renderer: Renderer, id: number): boolean {
  return (renderer.meshOf(id)?.convex ?? false) && solidOf(renderer.scene.shapes[id]!.geometry);
}


/** The layers of a non-shaded style for the renderer's current frame. */
export function drawStyle(renderer: Renderer, style: Exclude<Style, 'shaded'>, digits: number, pen: PenOptions = {}): Styled {
  const t0 = now();
  const scene = renderer.scene, shapes = scene.shapes;
  const map = RegionMap.build(renderer.frame, {
    convex: (id) => id >= 0 && convexAndSolid(renderer, id),
    // a shape with neither fill nor hatching shows nothing, and hides nothing;
    // the sky and ground (id −1) are regions of their own, and paper in pen and ink
    include: (id) => {
      if (id < 0) return style === 'regions';
      const f = shapes[id]!.fill;
      return f.filled || f.hatched;
    },
    filled: (id) => id < 0 || shapes[id]!.fill.filled,
  });
  const t1 = now();
  const links = linkAreas(map, shapes, digits);
  const stats: StyleStats = { regions: map.regions.length, overlays: map.overlays.length, clipped: map.clipped, strokes: 0, outlines: 0, solid: 0, mapMs: t1 - t0, inkMs: 0 };
  if (style === 'regions') return { ...regionLayers(map, digits, scene, renderer.frame.backdropAlpha, renderer.frame), links, map, illustration: null, stats };
  let scratch = scratches.get(renderer);
  if (!scratch) scratches.set(renderer, scratch = new PenScratch());
  const ill = illustrate(map, map.boundary(), {
    scene, meshOf: (id) => renderer.meshOf(id), styleOf: shapeStyle, view: renderer.currentView, draft: renderer.draft > 0,
  }, pen, scratch);
  const layers = inkLayers(ill, map, digits);
  stats.strokes = ill.strokeCount;
  stats.outlines = ill.outlineCount;
  stats.solid = ill.solid.length;
  stats.inkMs = now() - t1;
  return { layers, patterns: [], links, map, illustration: ill, stats };
}

/** Each url link's area: the union of what its shapes show in the map (regions and what lies over them). */
function linkAreas(map: RegionMap, shapes: readonly ShapeInstance[], digits: number): LinkArea[] {
  const per = urlLinks(shapes);
  if (!per) return [];
  const rings = new Map<NonNullable<(typeof per)[number]>, Paths64>();
  for (const r of [...map.regions, ...map.overlays]) {
    const link = r.shape >= 0 ? per[r.shape] : null;
    if (!link) continue;
    let list = rings.get(link);
    if (!list) rings.set(link, (list = []));
    for (const ring of r.rings) list.push(ring);
  }
  return [...rings].map(([l, list]) => ({ d: ringsPath(list.length > 1 ? union(list) : list, digits), href: l.href, target: l.target, title: l.title }));
}

