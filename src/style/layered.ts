/**
 * What the regions and pen-and-ink styles share: their pictures are a few
 * path layers (svg/layers.ts) made from the frame's planar map, written as
 * text by svg/layers.ts and into a live <svg> by svg/paths-dom.ts. The code
 * that draws them (styles.ts) is loaded on first use; this, which writes
 * them, is always here.
 */

import { labelsText, strokesText } from '../svg/format.js';
import { PathsDomWriter } from '../svg/paths-dom.js';
import { layersToSvg } from '../svg/layers.js';
import { LabelLayer, StrokeLayer } from '../svg/strokes-dom.js';
import type { Picture, PictureText, PictureWriter } from './picture.js';

export function layeredSvg(p: Picture, o: PictureText): string {
  const l = p.layers!;
  // lines and dots stay lines and dots, over the regions
  return layersToSvg(l.layers, p.frame.width, p.frame.height, o.background, o.title, l.patterns, l.links ?? [],
    strokesText(p.frame.strokes, o.precision) + labelsText(p.frame.labels, o.precision), l.defs ?? '');
}

/** Layers into an <svg> in place (svg/paths-dom.ts). */
export class LayeredWriter implements PictureWriter {
  private readonly dom: PathsDomWriter;
  private readonly strokes: StrokeLayer;
  private readonly labels: LabelLayer;
  constructor(svg: SVGSVGElement) {
    this.dom = new PathsDomWriter(svg);
    this.strokes = new StrokeLayer(svg);
    this.labels = new LabelLayer(svg);
  }

  write(p: Picture, precision: number, background: string | null, title: string): number {
    const l = p.layers!;
    return this.dom.write(l.layers, p.frame.width, p.frame.height, background, title, l.patterns, l.defs ?? '') + this.strokes.write(p.frame.strokes, precision)
      + this.labels.write(p.frame.labels, precision);
  }

  /** The layers are a handful of paths: not counted as the shaded style's elements are. */
  get elements(): null {
    return null;
  }

  remove(): void {
    this.dom.remove();
    this.strokes.group.remove();
    this.labels.group.remove();
  }
}
