/**
 * The frame's lines and dots in a live <svg>: one <path> per stroke style
 * (pipeline/strokes.ts), in a group over the polygons. Paths are pooled
 * like the polygons' elements: path i shows the frame's style i, each
 * attribute set only when its text changes, spare paths hidden. The group
 * joins the <svg> (last, over what is there) with the first frame that
 * has strokes, so a picture without lines keeps the document it had.
 */

import type { Strokes } from '../pipeline/strokes.js';
import type { Labels } from '../pipeline/labels.js';
import { LABEL_LAYER, labelAttributes, strokePaint, strokePath } from './format.js';

const SVG_NS = 'http://www.w3.org/2000/svg';
/** Every paint attribute a stroke path may carry. */
const PAINT = ['fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-opacity', 'stroke-dasharray', 'stroke-linecap', 'stroke-linejoin'];

export class StrokeLayer {
  readonly group: SVGGElement;
  private readonly paths: SVGPathElement[] = [];
  /** Per path: its last d, and its last paint as one text. */
  private readonly ds: string[] = [];
  private readonly paints: string[] = [];
  private readonly hidden: boolean[] = [];

  constructor(private readonly svg: SVGSVGElement) {
    this.group = svg.ownerDocument.createElementNS(SVG_NS, 'g') as SVGGElement;
    this.group.setAttribute('class', 'strokes');
  }

  /** Writes the strokes; returns how many attributes changed. */
  write(s: Strokes, precision: number): number {
    let written = 0, used = 0;
    if (s.styles === 0 && this.paths.length === 0) return 0;
    if (!this.group.parentNode) this.svg.append(this.group);
    for (let k = 0; k < s.styles; k++) {
      if (s.styleStart[k + 1] === s.styleStart[k]) continue;
      const i = used++;
      let el = this.paths[i];
      if (!el) {
        el = this.group.ownerDocument.createElementNS(SVG_NS, 'path') as SVGPathElement;
        this.group.appendChild(el);
        this.paths.push(el);
        this.ds.push('');
        this.paints.push('');
        this.hidden.push(false);
      }
      if (this.hidden[i]) { el.removeAttribute('display'); this.hidden[i] = false; written++; }
      const d = strokePath(s, k, precision);
      if (d !== this.ds[i]) { el.setAttribute('d', d); this.ds[i] = d; written++; }
      const paint = strokePaint(s, k);
      const key = paint.map(([n, v]) => `${n}=${v}`).join(';');
      if (key !== this.paints[i]) {
        for (const name of PAINT) if (!paint.some(([n]) => n === name)) el.removeAttribute(name);
        for (const [n, v] of paint) el.setAttribute(n, v);
        this.paints[i] = key;
        written++;
      }
    }
    for (let i = used; i < this.paths.length; i++) {
      if (this.hidden[i]) continue;
      this.paths[i]!.setAttribute('display', 'none');
      this.hidden[i] = true;
      written++;
    }
    return written;
  }
}

/**
 * The frame's Text strings in a live <svg> (pipeline/labels.ts): one
 * transparent <text> per line, pooled, each attribute and string set only
 * when it changes; the group joins the <svg> with the first frame that has
 * Text.
 */
export class LabelLayer {
  readonly group: SVGGElement;
  private readonly els: SVGTextElement[] = [];
  /** Per element: its last attributes as one text, and its last string. */
  private readonly keys: string[] = [];
  private readonly texts: string[] = [];

  constructor(private readonly svg: SVGSVGElement) {
    this.group = svg.ownerDocument.createElementNS(SVG_NS, 'g') as SVGGElement;
    for (const [n, v] of LABEL_LAYER) this.group.setAttribute(n, v);
  }

  /** Writes the labels; returns how many attributes and strings changed. */
  write(l: Labels, precision: number): number {
    if (l.count === 0 && this.els.length === 0) return 0;
    if (!this.group.parentNode) this.svg.append(this.group);
    let written = 0;
    for (let k = 0; k < l.count; k++) {
      let el = this.els[k];
      if (!el) {
        el = this.group.ownerDocument.createElementNS(SVG_NS, 'text') as SVGTextElement;
        this.group.appendChild(el);
        this.els.push(el);
        this.keys.push('');
        this.texts.push('');
      }
      const attrs = labelAttributes(l, k, precision);
      const key = attrs.map(([n, v]) => `${n}=${v}`).join(';');
      if (key !== this.keys[k]) {
        for (const name of ['textLength', 'lengthAdjust', 'transform']) if (!attrs.some(([n]) => n === name)) el.removeAttribute(name);
        for (const [n, v] of attrs) el.setAttribute(n, v);
        el.removeAttribute('display');
        this.keys[k] = key;
        written++;
      }
      if (l.text[k] !== this.texts[k]) { el.textContent = l.text[k]!; this.texts[k] = l.text[k]!; written++; }
    }
    for (let k = l.count; k < this.els.length; k++) {
      if (this.keys[k] === 'hidden') continue;
      this.els[k]!.setAttribute('display', 'none');
      this.keys[k] = 'hidden';
      written++;
    }
    return written;
  }
}
