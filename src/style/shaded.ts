/**
 * The shaded style, the default: the frame's polygons themselves, lit and
 * in visibility order, as the renderer computed them — written as text by
 * svg/string.ts and into a live <svg> by svg/dom.ts.
 */

import type { Renderer } from '../render.js';
import { SvgDomWriter } from '../svg/dom.js';
import { frameToSvg } from '../svg/string.js';
import type { Picture, PictureText, PictureWriter } from './picture.js';

/** The renderer's frame as the picture: nothing to draw beyond it. */
export function drawShaded(renderer: Renderer): Picture {
  return { style: 'shaded', frame: renderer.frame, layers: null };
}

export function shadedSvg(p: Picture, o: PictureText): string {
  return frameToSvg(p.frame, {
    precision: o.precision, background: o.background, title: o.title, ...(o.idPrefix ? { idPrefix: o.idPrefix } : {}), ...(o.links ? { links: o.links } : {}),
  });
}

/** Polygons into an <svg> in place (svg/dom.ts). */
export class ShadedWriter implements PictureWriter {
  private readonly dom: SvgDomWriter;
  constructor(svg: SVGSVGElement) {
    this.dom = new SvgDomWriter(svg);
  }

  write(p: Picture, precision: number, background: string | null, title: string): number {
    return this.dom.write(p.frame, precision, background, title);
  }

  get elements(): number {
    return this.dom.elements;
  }

  remove(): void {
    this.dom.remove();
  }
}
