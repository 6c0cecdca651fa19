/**
 * The live writer's see-through layers (pipeline/frame.ts, Frame.layer):
 * each run of element slots that paints one layer goes in a <g> with the
 * layer's opacity, its elements opaque inside it, so the layer is blended
 * once however its polygons overlap at their seams. Elements move between
 * the groups only when the runs change; a frame with the same runs as the
 * last writes nothing.
 */

const SVG_NS = 'http://www.w3.org/2000/svg';

export class LayerGroups {
  private readonly groups: SVGGElement[] = [];
  private readonly opacities: string[] = [];
  /** Per slot: the run it was put in last (−1: the root), and this frame's. */
  private parents = new Int32Array(0);
  private wanted = new Int32Array(0);
  private runs = 0;

  /**
   * Puts slots 0 … n − 1 of `pool` in the root or in their layer's group:
   * layerOf(i) is slot i's layer (−1: none), opacityOf(i) its opacity text.
   * `any`: some slot has a layer. Returns the elements moved and attributes written.
   */
  place(root: SVGGElement, pool: readonly Element[], n: number, any: boolean, layerOf: (i: number) => number, opacityOf: (i: number) => string): number {
    if (!any && this.runs === 0) return 0;
    if (this.wanted.length < pool.length) {
      const grown = new Int32Array(pool.length * 2).fill(-1);
      grown.set(this.parents);
      this.parents = grown;
      this.wanted = new Int32Array(pool.length * 2);
    }
    const wanted = this.wanted;
    let runs = 0, last = -1, written = 0;
    for (let i = 0; i < pool.length; i++) {
      const l = i < n ? layerOf(i) : -1;
      if (l >= 0 && l !== last) {
        const o = opacityOf(i);
        if (runs >= this.groups.length) {
          this.groups.push(root.ownerDocument.createElementNS(SVG_NS, 'g') as SVGGElement);
          this.opacities.push('');
        }
        if (this.opacities[runs] !== o) { this.groups[runs]!.setAttribute('opacity', o); this.opacities[runs] = o; written++; }
        runs++;
      }
      wanted[i] = l >= 0 ? runs - 1 : -1;
      last = l;
    }
    let same = runs === this.runs;
    for (let i = 0; same && i < pool.length; i++) same = wanted[i] === this.parents[i];
    if (!same) {
      // in paint order: each element to the end of the root, or of its run's group (the group to the root's end first)
      let open = -1;
      for (let i = 0; i < pool.length; i++) {
        const r = wanted[i]!;
        if (r >= 0) {
          const g = this.groups[r]!;
          if (r !== open) { root.appendChild(g); open = r; }
          g.appendChild(pool[i]!);
        } else {
          root.appendChild(pool[i]!);
          open = -1;
        }
        this.parents[i] = r;
        written++;
      }
      for (let r = runs; r < this.runs; r++) this.groups[r]!.remove();
      this.runs = runs;
    }
    return written;
  }
}
