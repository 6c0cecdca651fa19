/**
 * The live writer's layers (pipeline/frame.ts, Frame.layer): each run of
 * element slots that paints one layer goes in a <g> with the layer's
 * opacity, its elements opaque inside it, so a see-through layer is
 * blended once however its polygons overlap at their seams; a masked
 * layer's group is masked by its outline (pipeline/outlines.ts), a <mask>
 * of the run's own in the writer's <defs>. Only the elements that
 * are not where the runs put them move (a run that shifts by a slot moves
 * the slots at its ends); a frame with the same runs as the last moves
 * nothing.
 */

const SVG_NS = 'http://www.w3.org/2000/svg';

export class LayerGroups {
  private readonly groups: SVGGElement[] = [];
  private readonly opacities: string[] = [];
  /** Per run: its mask's path and that path's data, and the group's mask attribute ('' none). */
  private readonly maskPaths: (SVGPathElement | null)[] = [];
  private readonly outlines: string[] = [];
  private readonly maskRefs: string[] = [];
  /** Per run: the group's style ('' none): a blend layer's mix-blend-mode. */
  private readonly styles: string[] = [];

  /** Masks go in `defs`, with ids made from `idPrefix`. */
  constructor(private readonly defs: SVGDefsElement | null = null, private readonly idPrefix = '') {}
  /** Per slot: the run it goes in this frame (−1: the root). */
  private wanted = new Int32Array(0);
  private runs = 0;

  /**
   * Puts slots 0 … n − 1 of `pool` in the root or in their layer's group:
   * layerOf(i) is slot i's layer (−1: none), opacityOf(i) its opacity text
   * ('' opaque), outlineOf(i) its outline's path data ('' unmasked),
   * styleOf(i) its group's style ('' none: a blend layer's mix-blend-mode).
   * `any`: some slot has a layer. Returns the elements moved and attributes written.
   */
  place(
    root: SVGGElement, pool: readonly Element[], n: number, any: boolean, layerOf: (i: number) => number, opacityOf: (i: number) => string,
    outlineOf: (i: number) => string = () => '', styleOf: (i: number) => string = () => '',
  ): number {
    if (!any && this.runs === 0) return 0;
    if (this.wanted.length < pool.length) this.wanted = new Int32Array(pool.length * 2);
    const wanted = this.wanted;
    let runs = 0, last = -1, written = 0;
    for (let i = 0; i < pool.length; i++) {
      const l = i < n ? layerOf(i) : -1;
      if (l >= 0 && l !== last) {
        const o = opacityOf(i);
        if (runs >= this.groups.length) {
          this.groups.push(root.ownerDocument.createElementNS(SVG_NS, 'g') as SVGGElement);
          this.opacities.push('');
          this.maskPaths.push(null);
          this.outlines.push('');
          this.maskRefs.push('');
          this.styles.push('');
        }
        const g = this.groups[runs]!;
        if (this.opacities[runs] !== o) {
          if (o) g.setAttribute('opacity', o);
          else g.removeAttribute('opacity');
          this.opacities[runs] = o;
          written++;
        }
        written += this.mask(runs, g, this.defs ? outlineOf(i) : '');
        const style = styleOf(i);
        if (this.styles[runs] !== style) {
          if (style) g.setAttribute('style', style);
          else g.removeAttribute('style');
          this.styles[runs] = style;
          written++;
        }
        runs++;
      }
      wanted[i] = l >= 0 ? runs - 1 : -1;
      last = l;
    }
    // in paint order: each element after the one before it, in the root or in its run's group (the group
    // after the element before the run); only what is not there already moves
    let before: Node | null = null, inGroup: Node | null = null, open = -1;
    for (let i = 0; i < pool.length; i++) {
      const r = wanted[i]!, el = pool[i]!;
      if (r >= 0) {
        const g = this.groups[r]!;
        if (r !== open) {
          if (g.parentNode !== root || g.previousSibling !== before) { root.insertBefore(g, before ? before.nextSibling : root.firstChild); written++; }
          before = g;
          inGroup = null;
          open = r;
        }
        if (el.parentNode !== g || el.previousSibling !== inGroup) { g.insertBefore(el, inGroup ? inGroup.nextSibling : g.firstChild); written++; }
        inGroup = el;
      } else {
        if (el.parentNode !== root || el.previousSibling !== before) { root.insertBefore(el, before ? before.nextSibling : root.firstChild); written++; }
        before = el;
        open = -1;
      }
    }
    for (let r = runs; r < this.runs; r++) this.groups[r]!.remove();
    this.runs = runs;
    return written;
  }

  /** Run r's group g masked by the outline of path data d ('' none); returns the attributes written. */
  private mask(r: number, g: SVGGElement, d: string): number {
    let written = 0;
    if (d) {
      let path = this.maskPaths[r];
      if (!path) {
        const doc = g.ownerDocument, mask = doc.createElementNS(SVG_NS, 'mask');
        mask.setAttribute('id', `${this.idPrefix}m${r}`);
        path = doc.createElementNS(SVG_NS, 'path') as SVGPathElement;
        path.setAttribute('fill', '#fff');
        mask.appendChild(path);
        this.defs!.appendChild(mask);
        this.maskPaths[r] = path;
        written += 2;
      }
      if (this.outlines[r] !== d) { path.setAttribute('d', d); this.outlines[r] = d; written++; }
    }
    const ref = d ? `url(#${this.idPrefix}m${r})` : '';
    if (this.maskRefs[r] !== ref) {
      if (ref) g.setAttribute('mask', ref);
      else g.removeAttribute('mask');
      this.maskRefs[r] = ref;
      written++;
    }
    return written;
  }
}
