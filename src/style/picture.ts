/**
 * What the drawing-style stage hands on: a picture — one frame drawn in a
 * style — and what writes pictures into a live <svg>. draw.ts is the stage.
 */

import type { Style } from '../options.js';
import type { Frame } from '../pipeline/frame.js';
import type { PathLayer, Pattern } from '../svg/layers.js';

export interface StyleStats {
  /** Regions in the map (and see-through ones over it), and the polygons that needed clipping against nearer ones. */
  regions: number;
  overlays: number;
  clipped: number;
  /** Pen and ink: tone strokes, outline pieces, and regions filled solid. */
  strokes: number;
  outlines: number;
  solid: number;
  /** Time for the map, and for strokes and outlines, ms. */
  mapMs: number;
  inkMs: number;
}

/** Where a link is in a layered picture: the outline of what its shapes show, and where it goes. */
export interface LinkArea {
  readonly d: string;
  readonly href: string;
  readonly target: string | null;
  readonly title: string;
}

/** A layered style's drawing of one frame. */
export interface Layers {
  layers: PathLayer[];
  /** The Anchors' url links over the drawing (empty without them). */
  links?: LinkArea[];
  /** Hatch patterns the layers use (FillProperties in the regions style). */
  patterns: Pattern[];
  /** What else the layers refer to, as markup for <defs>: a textured region's images and windows (style/regions.ts). */
  defs?: string;
  stats: StyleStats;
}

/** One frame drawn in a style: the frame, and for the layered styles their layers. */
export interface Picture {
  readonly style: Style;
  readonly frame: Frame;
  readonly layers: Layers | null;
}

/** What a picture's SVG text says besides the picture. */
export interface PictureText {
  precision: number;
  /** null: transparent. */
  background: string | null;
  title: string;
  idPrefix?: string | undefined;
  /** Per shape instance, the link its polygons make (shaded style). */
  links?: readonly ({ href: string; target: string | null; title: string } | null)[] | undefined;
}

/** A live <svg>'s contents for one style, rewritten in place for each picture. */
export interface PictureWriter {
  /** Writes the picture; returns how many attributes changed. */
  write(p: Picture, precision: number, background: string | null, title: string): number;
  /** Elements the picture uses (null where the style does not count them). */
  readonly elements: number | null;
  remove(): void;
}

