/**
 * Frames of an animation as one SVG document that plays itself, with no
 * script: SMIL <animate> elements, discrete, looping.
 *
 * Each frame's polygons are gathered into batches as the live picture's are
 * (pipeline/batch.ts), each batch split by shape. A run is known across
 * frames by its shape and its place among that shape's runs, and each is one
 * element of the document (a "slot"), in an order that is every frame's
 * paint order at once: the frames' orders merged (a topological order of
 * "painted before" between each frame's neighbours). Where no order suits
 * every frame, the k-th run of every frame is the k-th element, which is
 * right for any frames. An attribute whose text is the same in every frame is written
 * once; one that changes gets an <animate> that holds each text from the
 * frame it first appears in until the next change, so a still part of the
 * scene costs what a still picture does and a moving one a text per frame
 * it moves in. A slot a frame does not use is hidden for that frame. The
 * same goes for each slot's gradient (its ends and stop colours) and for the
 * line styles' paths.
 *
 * What the animated document leaves out of a frame: texture images and
 * hatching (their faces show their colour), the see-through layers' group
 * opacity (each polygon keeps its own), the small bodies' outline masks,
 * and the Text strings for readers.
 */

import type { Frame } from '../pipeline/frame.js';
import { Batches } from '../pipeline/batch.js';
import { escapeXml, formatNumber, hexColor, opacityText, strokePaint, strokePath } from './format.js';

/** One slot's attribute texts in one frame. */
interface SlotFrame {
  d: string;
  fill: string;
  opacity: string;
  /** Its gradient's x1 y1 x2 y2 and two stop colours, or null for a flat fill. */
  gradient: string[] | null;
}

/** A line style's element in one frame: its path and its paint, as attribute name–value pairs. */
interface StrokeFrame {
  d: string;
  paint: [string, string][];
}

export class AnimatedSvg {
  /** Per frame: its slots in paint order, each slot's key (shape and place among its batches), and its line styles. */
  private readonly frames: { slots: SlotFrame[]; keys: string[]; strokes: StrokeFrame[] }[] = [];
  private readonly batches = new Batches();
  /** Polygons drawn in a colour for want of their texture or hatching, over all frames. */
  substituted = 0;

  constructor(private readonly width: number, private readonly height: number, private readonly precision: number,
    private readonly background: string | null, private readonly title: string, private readonly idPrefix = 'x3da') {}

  /** Takes the frame's picture (the frame may be drawn into again afterwards). */
  add(frame: Frame): void {
    const b = this.batches, digits = this.precision, xy = frame.xy, g = frame.gradient, c = frame.stops;
    b.build(frame, 0);
    const slots: SlotFrame[] = [], keys: string[] = [], seen = new Map<number, number>();
    for (let i = 0; i < b.count; i++) {
      // a batch's members may be painted in any order among themselves: a run per shape, so a shape that stays
      // still keeps its elements (a batch's key is its shape and its place among that shape's runs)
      const byShape = new Map<number, number[]>();
      for (let m = b.start[i]!; m < b.start[i + 1]!; m++) {
        const p = b.members[m]!, shape = frame.shape[p]!;
        const list = byShape.get(shape);
        if (list) list.push(p);
        else byShape.set(shape, [p]);
      }
      for (const [shape, run] of byShape) {
        const k = seen.get(shape) ?? 0;
        seen.set(shape, k + 1);
        keys.push(`${shape}:${k}`);
        let d = '';
        for (const p of run) {
          const a = frame.start[p]!, e = frame.start[p + 1]!;
          if (e === a) continue;
          d += `M${formatNumber(xy[a * 2]!, digits)},${formatNumber(xy[a * 2 + 1]!, digits)}`;
          for (let v = a + 1; v < e; v++) d += ` ${formatNumber(xy[v * 2]!, digits)},${formatNumber(xy[v * 2 + 1]!, digits)}`;
          d += 'Z';
        }
        const p = run[0]!, paint = frame.paint[p]!;
        if (paint === 2 || paint === 3) this.substituted += run.length;
        slots.push({
          d,
          fill: paint === 1 ? 'gradient' : hexColor(frame.color[p]!),
          opacity: opacityText(frame.alpha[p]!),
          gradient: paint === 1 ? [g[p * 4]!, g[p * 4 + 1]!, g[p * 4 + 2]!, g[p * 4 + 3]!].map((x) => formatNumber(x, digits)).concat(hexColor(c[p * 2]!), hexColor(c[p * 2 + 1]!)) : null,
        });
      }
    }
    const strokes: StrokeFrame[] = [];
    const s = frame.strokes;
    for (let k = 0; k < s.styles; k++) {
      if (s.styleStart[k + 1] === s.styleStart[k]) continue;
      strokes.push({ d: strokePath(s, k, digits), paint: strokePaint(s, k) });
    }
    this.frames.push({ slots, keys, strokes });
  }

  /** The document, playing its frames `fps` a second, over and over. */
  toString(fps: number): string {
    const n = this.frames.length, w = formatNumber(this.width, 3), h = formatNumber(this.height, 3);
    const dur = `${formatNumber(n / fps, 4)}s`;
    const times = Array.from({ length: n }, (_, k) => formatNumber(k / n, 6));
    /** An attribute over the frames: written once when it never changes, else an <animate> at its changes. */
    const animate = (name: string, values: (string | undefined)[]): { fixed: string | null; element: string } => {
      const at: number[] = [], texts: string[] = [];
      let last: string | undefined;
      for (let k = 0; k < n; k++) {
        const v = values[k] ?? last ?? '';
        if (k === 0 || v !== last) { at.push(k); texts.push(v); }
        last = v;
      }
      if (texts.length === 1) return { fixed: texts[0]!, element: '' };
      return {
        fixed: texts[0]!,
        element: `<animate attributeName="${name}" dur="${dur}" repeatCount="indefinite" calcMode="discrete" keyTimes="${at.map((k) => times[k]).join(';')}" values="${texts.map(escapeXml).join(';')}"/>`,
      };
    };
    const parts = [`<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">`];
    if (this.title) parts.push(`<title>${escapeXml(this.title)}</title>`);
    if (this.background !== null) parts.push(`<rect width="${w}" height="${h}" fill="${escapeXml(this.background)}"/>`);
    // the slots: by key in an order right for every frame, or else by place in the paint order
    const order = mergedOrder(this.frames.map((f) => f.keys));
    const placed = order ? this.frames.map((f) => { const m = new Map<string, SlotFrame>(); f.keys.forEach((k, i) => m.set(k, f.slots[i]!)); return m; }) : null;
    const slots = order ? order.length : Math.max(0, ...this.frames.map((f) => f.slots.length));
    const slotOf = (f: number, i: number): SlotFrame | undefined => (placed ? placed[f]!.get(order![i]!) : this.frames[f]!.slots[i]);
    for (let f = 0; f < n; f++) {
      for (let i = 0; i < slots; i++) {
        const s = slotOf(f, i);
        if (s && s.gradient && s.fill === 'gradient') s.fill = `url(#${this.idPrefix}${i})`;
      }
    }
    // gradients: a slot's, in the frames where it has one
    const defs: string[] = [];
    for (let i = 0; i < slots; i++) {
      const gs = this.frames.map((_, f) => slotOf(f, i)?.gradient ?? undefined);
      if (!gs.some((g) => g)) continue;
      const attr = (k: number): { fixed: string | null; element: string } => animate(['x1', 'y1', 'x2', 'y2'][k]!, gs.map((g) => g?.[k]));
      const ends = [0, 1, 2, 3].map(attr), stops = [4, 5].map((k) => animate('stop-color', gs.map((g) => g?.[k])));
      defs.push(`<linearGradient id="${this.idPrefix}${i}" gradientUnits="userSpaceOnUse" ${ends.map((e, k) => `${['x1', 'y1', 'x2', 'y2'][k]}="${e.fixed}"`).join(' ')}>`
        + ends.map((e) => e.element).join('')
        + stops.map((s, k) => `<stop offset="${k}" stop-color="${s.fixed}">${s.element}</stop>`).join('') + '</linearGradient>');
    }
    if (defs.length > 0) parts.push('<defs>', ...defs, '</defs>');
    parts.push('<g>');
    for (let i = 0; i < slots; i++) parts.push(this.element(this.frames.map((_, f) => slotOf(f, i)), animate));
    const strokeSlots = Math.max(0, ...this.frames.map((f) => f.strokes.length));
    if (strokeSlots > 0) parts.push('<g class="strokes">');
    for (let i = 0; i < strokeSlots; i++) {
      const per = this.frames.map((f) => f.strokes[i]);
      const d = animate('d', per.map((s) => s?.d)), shown = animate('display', per.map((s) => (s ? 'inline' : 'none')));
      // the paint of a line style's element: what its first frame has (a style's element changes style seldom)
      const paint = (per.find((s) => s)?.paint ?? []).map(([k, v]) => ` ${k}="${escapeXml(v)}"`).join('');
      parts.push(`<path d="${d.fixed}"${paint}${shown.fixed === 'none' ? ' display="none"' : ''}>${d.element}${shown.element}</path>`);
    }
    if (strokeSlots > 0) parts.push('</g>');
    parts.push('</g>', '</svg>');
    return parts.join('\n') + '\n';
  }

  private element(per: (SlotFrame | undefined)[], animate: (name: string, values: (string | undefined)[]) => { fixed: string | null; element: string }): string {
    const d = animate('d', per.map((s) => s?.d)), fill = animate('fill', per.map((s) => s?.fill));
    const opacity = animate('fill-opacity', per.map((s) => (s ? s.opacity || '1' : undefined)));
    const shown = animate('display', per.map((s) => (s ? 'inline' : 'none')));
    const op = opacity.fixed && opacity.fixed !== '1' ? ` fill-opacity="${opacity.fixed}"` : '';
    return `<path d="${d.fixed}" fill="${fill.fixed}"${op}${shown.fixed === 'none' ? ' display="none"' : ''}>`
      + `${d.element}${fill.element}${opacity.element}${shown.element}</path>`;
  }
}

/**
 * One order of all the keys that keeps every list's order (a topological
 * sort of the lists' neighbour pairs, ties to the key met first), or null
 * when the lists disagree (a cycle).
 */
function mergedOrder(lists: readonly (readonly string[])[]): string[] | null {
  const index = new Map<string, number>(), keys: string[] = [];
  for (const l of lists) for (const k of l) if (!index.has(k)) { index.set(k, keys.length); keys.push(k); }
  const after: Set<number>[] = keys.map(() => new Set()), before = new Int32Array(keys.length);
  for (const l of lists) {
    for (let i = 1; i < l.length; i++) {
      const a = index.get(l[i - 1]!)!, b = index.get(l[i]!)!;
      if (!after[a]!.has(b)) { after[a]!.add(b); before[b]!++; }
    }
  }
  // Kahn's algorithm, the ready keys taken in the order they were first met
  const ready: number[] = [];
  for (let k = 0; k < keys.length; k++) if (before[k] === 0) ready.push(k);
  const out: string[] = [];
  while (ready.length > 0) {
    let best = 0;
    for (let r = 1; r < ready.length; r++) if (ready[r]! < ready[best]!) best = r;
    const k = ready.splice(best, 1)[0]!;
    out.push(keys[k]!);
    for (const b of after[k]!) if (--before[b]! === 0) ready.push(b);
  }
  return out.length === keys.length ? out : null;
}
