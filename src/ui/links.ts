/**
 * The Anchors of a live picture as links the keyboard reaches and
 * assistive technology announces: one element per Anchor seen in the
 * frame, with role "link", its description (or its url) as its name, in
 * the order the keyboard's Tab takes (the scene's order). Each is a frame
 * drawn round the Anchor's shapes on screen, shown while it has the focus;
 * Enter or Space follows it as a click would. The pointer still goes to
 * the picture (the frames take no pointer events), and an Anchor out of
 * view is out of the Tab order too. Nothing is made for a scene without
 * Anchors; with them, each frame costs one pass over the polygons.
 */

import { cancelFrame, requestFrame } from '../base/clock.js';
import type { Frame } from '../pipeline/frame.js';
import { anchorLink, type AnchorLink } from '../scene/links.js';
import type { ShapeInstance } from '../scene/state.js';
import type { AnchorNode } from '../x3d/graph.js';

const SVG_NS = 'http://www.w3.org/2000/svg';

/**
 * A pointer over a shape that is a link (an Anchor's; `isLink` tells from
 * the pointer's page position) shows the link cursor: looked up once per
 * animation frame at most, and not while a button is held (a drag).
 * Returns what detaches it.
 */
export function hoverLinks(svg: SVGSVGElement, isLink: (clientX: number, clientY: number) => boolean): () => void {
  let pending = 0, x = 0, y = 0, shown = false;
  // the cursor is changed only as the pointer comes onto a link or leaves one (a sensor may have set it otherwise)
  const look = (): void => {
    pending = 0;
    const link = isLink(x, y);
    if (link !== shown) svg.style.cursor = link ? 'pointer' : '';
    shown = link;
  };
  const move = (e: PointerEvent): void => {
    if (e.buttons !== 0) return;
    x = e.clientX;
    y = e.clientY;
    if (!pending) pending = requestFrame(look);
  };
  svg.addEventListener('pointermove', move as EventListener);
  return () => {
    svg.removeEventListener('pointermove', move as EventListener);
    if (pending) cancelFrame(pending);
    svg.style.cursor = '';
  };
}

interface Item {
  readonly el: SVGGElement;
  readonly box: SVGRectElement;
  readonly link: AnchorLink;
  shown: boolean;
  /** The frame's x, y, width and height last written, in tenths of a pixel. */
  readonly at: Int32Array;
}

export class LinkLayer {
  private group: SVGGElement | null = null;
  private items: Item[] = [];
  /** Per shape instance: the item of its Anchor, or −1. */
  private itemOf = new Int32Array(0);
  private bounds = new Float64Array(0);
  private forShapes: readonly ShapeInstance[] | null = null;

  constructor(private readonly svg: SVGSVGElement, private readonly follow: (link: AnchorLink) => void) {}

  /** Brings the links up to date with the frame just written. */
  update(frame: Frame, shapes: readonly ShapeInstance[]): void {
    if (shapes !== this.forShapes) this.reset(shapes);
    const items = this.items, n = items.length;
    if (n === 0) return;
    // each Anchor's box on screen: min x, min y, max x, max y
    const b = this.bounds, itemOf = this.itemOf;
    for (let i = 0; i < n; i++) {
      b[i * 4] = b[i * 4 + 1] = Infinity;
      b[i * 4 + 2] = b[i * 4 + 3] = -Infinity;
    }
    for (let p = 0; p < frame.count; p++) {
      const id = frame.shape[p]!;
      const item = id >= 0 ? itemOf[id]! : -1;
      if (item < 0) continue;
      const k = item * 4;
      for (let v = frame.start[p]!; v < frame.start[p + 1]!; v++) {
        const x = frame.xy[v * 2]!, y = frame.xy[v * 2 + 1]!;
        if (x < b[k]!) b[k] = x;
        if (y < b[k + 1]!) b[k + 1] = y;
        if (x > b[k + 2]!) b[k + 2] = x;
        if (y > b[k + 3]!) b[k + 3] = y;
      }
    }
    for (let i = 0; i < n; i++) {
      const item = items[i]!, k = i * 4;
      const x0 = Math.max(0, b[k]!), y0 = Math.max(0, b[k + 1]!), x1 = Math.min(frame.width, b[k + 2]!), y1 = Math.min(frame.height, b[k + 3]!);
      const shown = x1 > x0 && y1 > y0;
      if (shown !== item.shown) {
        item.shown = shown;
        // out of view: out of the Tab order and of what is announced
        if (shown) { item.el.removeAttribute('display'); item.el.setAttribute('tabindex', '0'); } else { item.el.setAttribute('display', 'none'); item.el.removeAttribute('tabindex'); }
      }
      if (!shown) continue;
      // written only when the frame moved by a tenth of a pixel or more
      const at = item.at, nx = Math.round((x0 - 2) * 10), ny = Math.round((y0 - 2) * 10), nw = Math.round((x1 - x0 + 4) * 10), nh = Math.round((y1 - y0 + 4) * 10);
      if (at[0] === nx && at[1] === ny && at[2] === nw && at[3] === nh) continue;
      at[0] = nx; at[1] = ny; at[2] = nw; at[3] = nh;
      item.box.setAttribute('x', String(nx / 10));
      item.box.setAttribute('y', String(ny / 10));
      item.box.setAttribute('width', String(nw / 10));
      item.box.setAttribute('height', String(nh / 10));
    }
    // last in the picture, over it
    if (this.group && this.group !== this.svg.lastElementChild) this.svg.appendChild(this.group);
  }

  remove(): void {
    this.group?.remove();
    this.group = null;
    this.items = [];
  }

  /** A new scene: one link element per Anchor with a link, in the scene's order. */
  private reset(shapes: readonly ShapeInstance[]): void {
    this.remove();
    this.forShapes = shapes;
    this.itemOf = new Int32Array(shapes.length).fill(-1);
    const made = new Map<AnchorNode, number>();
    const doc = this.svg.ownerDocument;
    for (const s of shapes) {
      const a = s.anchor;
      if (!a) continue;
      const known = made.get(a);
      if (known !== undefined) { this.itemOf[s.id] = known; continue; }
      const link = anchorLink(a);
      made.set(a, link ? this.items.length : -1);
      if (!link) continue;
      this.itemOf[s.id] = this.items.length;
      this.group ??= doc.createElementNS(SVG_NS, 'g') as SVGGElement;
      const el = doc.createElementNS(SVG_NS, 'g') as SVGGElement;
      el.setAttribute('role', 'link');
      el.setAttribute('aria-label', link.title || (link.kind === 'url' ? link.href : `Viewpoint ${link.name}`));
      el.setAttribute('display', 'none');
      el.setAttribute('pointer-events', 'none');
      const box = doc.createElementNS(SVG_NS, 'rect') as SVGRectElement;
      box.setAttribute('fill', 'none');
      box.setAttribute('stroke', 'none');
      box.setAttribute('rx', '3');
      el.appendChild(box);
      el.addEventListener('focus', () => { box.setAttribute('stroke', '#1a73e8'); box.setAttribute('stroke-width', '2'); });
      el.addEventListener('blur', () => box.setAttribute('stroke', 'none'));
      el.addEventListener('keydown', (e: KeyboardEvent) => {
        if (e.key !== 'Enter' && e.key !== ' ') return;
        e.preventDefault();
        e.stopPropagation();
        this.follow(link);
      });
      this.group.appendChild(el);
      this.items.push({ el, box, link, shown: false, at: new Int32Array(4).fill(-1) });
    }
    this.bounds = new Float64Array(this.items.length * 4);
    if (this.group) this.svg.appendChild(this.group);
  }
}
