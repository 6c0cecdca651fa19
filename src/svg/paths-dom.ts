/**
 * The region and pen-and-ink styles written into a live <svg> in place: a
 * pool of <path> elements, one per layer, whose attributes are set only
 * when they change. A style frame is a handful of paths, so a camera change
 * costs a few attribute writes however many strokes it holds.
 */

import { SvgChrome } from './chrome.js';
import { HATCH_TILE, hatchPath, hatchTransform, hexColor } from './format.js';
import type { PathLayer, Pattern } from './layers.js';

const SVG_NS = 'http://www.w3.org/2000/svg';
const ATTRS = ['d', 'fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-dasharray', 'style'] as const;

export class PathsDomWriter {
  private readonly chrome: SvgChrome;
  private readonly group: SVGGElement;
  private readonly defs: SVGDefsElement;
  private raw: Element | null = null;
  private rawDefs = '';
  /** Hatch patterns made so far, by id (an id names one style and colour, so a pattern never changes). */
  private readonly patterns = new Set<string>();
  private readonly pool: SVGPathElement[] = [];
  /** Per pool element: the attribute values last written, in ATTRS order. */
  private values: (string | null)[][] = [];

  constructor(readonly svg: SVGSVGElement) {
    const doc = svg.ownerDocument;
    this.chrome = new SvgChrome(svg);
    this.group = doc.createElementNS(SVG_NS, 'g') as SVGGElement;
    this.group.setAttribute('fill-rule', 'nonzero');
    this.defs = doc.createElementNS(SVG_NS, 'defs') as SVGDefsElement;
    svg.append(this.chrome.titleEl, this.defs, this.chrome.backgroundEl, this.group);
  }

  /** Writes the layers; returns how many attributes changed. */
  write(layers: readonly PathLayer[], width: number, height: number, background: string | null, title: string,
    patterns: readonly Pattern[] = [], defs = ''): number {
    let written = 0;
    // the textured regions' images and windows (style/regions.ts), as one piece of markup
    if (defs !== this.rawDefs) {
      if (!this.raw) { this.raw = this.svg.ownerDocument.createElementNS(SVG_NS, 'g'); this.defs.appendChild(this.raw); }
      this.raw.innerHTML = defs;
      this.rawDefs = defs;
      written++;
    }
    for (const p of patterns) {
      if (this.patterns.has(p.id)) continue;
      this.patterns.add(p.id);
      const doc = this.svg.ownerDocument;
      const el = doc.createElementNS(SVG_NS, 'pattern');
      el.setAttribute('id', p.id);
      el.setAttribute('patternUnits', 'userSpaceOnUse');
      el.setAttribute('width', String(HATCH_TILE));
      el.setAttribute('height', String(HATCH_TILE));
      const turn = hatchTransform(p.style);
      if (turn) el.setAttribute('patternTransform', turn);
      const path = doc.createElementNS(SVG_NS, 'path');
      path.setAttribute('d', hatchPath(p.style));
      path.setAttribute('fill', 'none');
      path.setAttribute('stroke', hexColor(p.color));
      path.setAttribute('stroke-width', '1');
      el.appendChild(path);
      this.defs.appendChild(el);
      written += 9;
    }
    written += this.chrome.write(width, height, background, title);
    const shown = layers.filter((l) => l.d !== '');
    const doc = this.svg.ownerDocument;
    while (this.pool.length < shown.length) {
      const el = doc.createElementNS(SVG_NS, 'path') as SVGPathElement;
      this.group.appendChild(el);
      this.pool.push(el);
      this.values.push(ATTRS.map(() => null));
    }
    for (let i = 0; i < this.pool.length; i++) {
      const el = this.pool[i]!, old = this.values[i]!, l = shown[i];
      const next: (string | null)[] = l
        ? [l.d, l.fill ?? 'none', l.fillOpacity ?? null, l.stroke ?? null, l.stroke ? l.strokeWidth ?? '1' : null, l.dash ?? null, l.style ?? null]
        : ['', 'none', null, null, null, null, null];
      for (let a = 0; a < ATTRS.length; a++) {
        if (next[a] === old[a]) continue;
        old[a] = next[a]!;
        if (next[a] === null) el.removeAttribute(ATTRS[a]!);
        else el.setAttribute(ATTRS[a]!, next[a]!);
        written++;
      }
      const caps = l?.stroke ? 'round' : null;
      if ((el.getAttribute('stroke-linecap') ?? null) !== caps) {
        if (caps) { el.setAttribute('stroke-linecap', caps); el.setAttribute('stroke-linejoin', caps); } else {
          el.removeAttribute('stroke-linecap');
          el.removeAttribute('stroke-linejoin');
        }
      }
    }
    return written;
  }

  get poolSize(): number {
    return this.pool.length;
  }

  remove(): void {
    this.chrome.remove();
    this.defs.remove();
    this.group.remove();
  }
}
