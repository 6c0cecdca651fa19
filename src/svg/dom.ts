/**
 * Writes frames into one live <svg>, in place. Polygon elements form a pool
 * reused in draw order: element i shows the i-th polygon back to front.
 * Each element's last written attribute values are remembered, and an
 * attribute is set only when its text changes, so a frame that moves only
 * part of the picture touches only that part of the DOM. Elements are
 * created only when a frame has more polygons than any frame before it;
 * spare ones are hidden, not removed.
 */

import type { Frame } from '../pipeline/frame.js';
import { formatNumber, hexColor, opacityText, pointsText } from './format.js';

const SVG_NS = 'http://www.w3.org/2000/svg';

export class SvgDomWriter {
  readonly svg: SVGSVGElement;
  private readonly titleEl: SVGTitleElement;
  private readonly backgroundEl: SVGRectElement;
  private readonly group: SVGGElement;
  private readonly pool: SVGPolygonElement[] = [];
  private points: string[] = [];
  private fills: string[] = [];
  private opacities: string[] = [];
  private hidden: boolean[] = [];
  private size = '';
  private background: string | null = '\u0000';
  private title = '\u0000';

  constructor(svg: SVGSVGElement) {
    this.svg = svg;
    const doc = svg.ownerDocument;
    this.titleEl = doc.createElementNS(SVG_NS, 'title') as SVGTitleElement;
    this.backgroundEl = doc.createElementNS(SVG_NS, 'rect') as SVGRectElement;
    this.group = doc.createElementNS(SVG_NS, 'g') as SVGGElement;
    svg.append(this.titleEl, this.backgroundEl, this.group);
  }

  /** Writes the frame; returns how many attributes it changed. */
  write(frame: Frame, precision: number, background: string | null, title: string): number {
    let written = 0;
    const w = formatNumber(frame.width, 3), h = formatNumber(frame.height, 3);
    const size = `${w} ${h}`;
    if (size !== this.size) {
      this.size = size;
      this.svg.setAttribute('viewBox', `0 0 ${size}`);
      this.svg.setAttribute('width', w);
      this.svg.setAttribute('height', h);
      this.backgroundEl.setAttribute('width', w);
      this.backgroundEl.setAttribute('height', h);
      written += 5;
    }
    if (background !== this.background) {
      this.background = background;
      if (background === null) this.backgroundEl.setAttribute('display', 'none');
      else {
        this.backgroundEl.removeAttribute('display');
        this.backgroundEl.setAttribute('fill', background);
      }
      written++;
    }
    if (title !== this.title) {
      this.title = title;
      this.titleEl.textContent = title;
      written++;
    }

    const n = frame.count, order = frame.order;
    const doc = this.svg.ownerDocument;
    while (this.pool.length < n) {
      const el = doc.createElementNS(SVG_NS, 'polygon') as SVGPolygonElement;
      this.group.appendChild(el);
      this.pool.push(el);
      this.points.push('');
      this.fills.push('');
      this.opacities.push('');
      this.hidden.push(false);
    }
    for (let i = 0; i < n; i++) {
      const p = order[i]!, el = this.pool[i]!;
      if (this.hidden[i]) {
        el.removeAttribute('display');
        this.hidden[i] = false;
        written++;
      }
      const pts = pointsText(frame, p, precision);
      if (pts !== this.points[i]) {
        el.setAttribute('points', pts);
        this.points[i] = pts;
        written++;
      }
      const fill = hexColor(frame.color[p]!);
      if (fill !== this.fills[i]) {
        el.setAttribute('fill', fill);
        this.fills[i] = fill;
        written++;
      }
      const op = opacityText(frame.alpha[p]!);
      if (op !== this.opacities[i]) {
        if (op) el.setAttribute('fill-opacity', op);
        else el.removeAttribute('fill-opacity');
        this.opacities[i] = op;
        written++;
      }
    }
    for (let i = n; i < this.pool.length; i++) {
      if (!this.hidden[i]) {
        this.pool[i]!.setAttribute('display', 'none');
        this.hidden[i] = true;
        written++;
      }
    }
    return written;
  }

  /** Elements in the pool (for tests and stats). */
  get poolSize(): number {
    return this.pool.length;
  }

  remove(): void {
    this.titleEl.remove();
    this.backgroundEl.remove();
    this.group.remove();
  }
}
