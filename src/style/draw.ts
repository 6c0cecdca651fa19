/**
 * The drawing-style stage: a computed frame becomes a picture in the chosen
 * style, and a picture becomes SVG text or the contents of a live <svg>.
 * The string renderer, the Viewer, the drawing worker and the command all
 * go through here (the picture itself: picture.ts); each style is a module
 * of its own:
 *
 *   shaded       shaded.ts       the frame's polygons as they are
 *   regions      regions.ts      the planar map, flat, one path per fill
 *   pen-and-ink  pen-and-ink.ts  the planar map in ink strokes and outlines
 *
 * The last two share their writers (layered.ts); the code that draws them
 * (styles.ts) is large and most pages never use it, so it is passed in
 * where it has been loaded (`styles`) rather than imported here.
 */

import type { PenOptions, Style } from '../options.js';
import type { Frame } from '../pipeline/frame.js';
import type { Renderer } from '../render.js';
import { LayeredWriter, layeredSvg } from './layered.js';
import type { Layers, Picture, PictureText, PictureWriter } from './picture.js';
import { ShadedWriter, drawShaded, shadedSvg } from './shaded.js';

/** The regions and pen-and-ink styles' drawing code (styles.ts), once loaded. */
export type LayeredStyles = typeof import('./styles.js');

/**
 * The renderer's current frame drawn in `style`; null when the style's
 * code is not loaded (`styles` null) for a style that needs it.
 */
export function drawPicture(
  renderer: Renderer, style: Style, precision: number, pen: PenOptions, styles: LayeredStyles | null,
): Picture | null {
  if (style === 'shaded') return drawShaded(renderer);
  if (!styles) return null;
  return { style, frame: renderer.frame, layers: styles.drawStyle(renderer, style, precision, pen) };
}

/** A picture made elsewhere (a worker's frame and layers); null for a layered style without its layers. */
export function pictureOf(style: Style, frame: Frame, layers: Layers | null): Picture | null {
  if (style === 'shaded') return { style, frame, layers: null };
  return layers ? { style, frame, layers } : null;
}

/** The picture as one standalone SVG document. */
export function pictureSvg(p: Picture, o: PictureText): string {
  return p.style === 'shaded' ? shadedSvg(p, o) : layeredSvg(p, o);
}

/** The writer that puts pictures of `style` into `svg`. */
export function pictureWriter(style: Style, svg: SVGSVGElement): PictureWriter {
  return style === 'shaded' ? new ShadedWriter(svg) : new LayeredWriter(svg);
}
