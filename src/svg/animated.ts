/**
 * Frames of an animation as one SVG document that plays itself, with no
 * script: SMIL <animate> elements, discrete, looping.
 *
 * A polygon is known across frames by its shape, its face and which piece
 * of that face it is (a "key"). The document's elements (slots) are kept in
 * one order, and each frame is laid over it as it arrives: the frame's keys
 * are matched to the slots' in order (a longest common subsequence of the
 * two), a matched polygon shows
 * in its slot, and one left over gets a new slot at its place in the order.
 * So every frame is painted in its own order exactly, and a polygon that
 * stays where it was keeps its element. An attribute whose text is the same
 * in every frame a slot shows in is written once; one that changes gets an
 * <animate> holding each text from the frame it first appears in until the
 * next change; a slot a frame does not use is hidden for that frame. A
 * still part of the scene costs what a still picture does, a moving one a
 * text per frame it moves in. Line styles are elements of their own, the
 * k-th style of each frame in the k-th.
 *
 * What the animated document leaves out of a frame: texture images and
 * hatching (their faces show their colour), the see-through layers' group
 * opacity (each polygon keeps its own), the small bodies' outline masks,
 * and the Text strings for readers.
 */

import type { Frame } from '../pipeline/frame.js';
import { escapeXml, formatNumber, hexColor, opacityText, strokePaint, strokePath } from './format.js';

/** One polygon's attribute texts in one frame. */
interface SlotFrame {
  d: string;
  fill: string;
  opacity: string;
  /** Its gradient's x1 y1 x2 y2 and two stop colours, or null for a flat fill. */
  gradient: string[] | null;
}

/** A slot: its key, the text of what it last showed, and what it shows in each frame (undefined: hidden then). */
interface Slot {
  readonly key: string;
  content: string;
  readonly frames: (SlotFrame | undefined)[];
}

/** All a polygon's attribute texts as one string: two polygons that paint the same have the same. */
const contentOf = (p: SlotFrame): string => `${p.d}|${p.fill}|${p.opacity}|${p.gradient?.join(' ') ?? ''}`;

/** A line style's element in one frame: its path and its paint, as attribute name–value pairs. */
interface StrokeFrame {
  d: string;
  paint: [string, string][];
}

export class AnimatedSvg {
  private slots: Slot[] = [];
  private readonly strokes: StrokeFrame[][] = [];
  private count = 0;
  /** Polygons drawn in a colour for want of their texture or hatching, over all frames. */
  substituted = 0;

  constructor(private readonly width: number, private readonly height: number, private readonly precision: number,
    private readonly background: string | null, private readonly title: string, private readonly idPrefix = 'x3da') {}

  /** Takes the frame's picture (the frame may be drawn into again afterwards). */
  add(frame: Frame): void {
    const digits = this.precision, order = frame.order, xy = frame.xy, g = frame.gradient, c = frame.stops;
    const polygons: SlotFrame[] = [], keys: string[] = [], seen = new Map<string, number>();
    for (let i = 0; i < frame.count; i++) {
      const p = order[i]!, a = frame.start[p]!, e = frame.start[p + 1]!;
      if (e === a) continue;
      const face = `${frame.shape[p]}:${frame.face[p]}`, k = seen.get(face) ?? 0;
      seen.set(face, k + 1);
      keys.push(`${face}:${k}`);
      let d = `M${formatNumber(xy[a * 2]!, digits)},${formatNumber(xy[a * 2 + 1]!, digits)}`;
      for (let v = a + 1; v < e; v++) d += ` ${formatNumber(xy[v * 2]!, digits)},${formatNumber(xy[v * 2 + 1]!, digits)}`;
      const paint = frame.paint[p]!;
      if (paint === 2 || paint === 3) this.substituted++;
      polygons.push({
        d: `${d}Z`,
        fill: paint === 1 ? '' : hexColor(frame.color[p]!),
        opacity: opacityText(frame.alpha[p]!),
        gradient: paint === 1 ? [g[p * 4]!, g[p * 4 + 1]!, g[p * 4 + 2]!, g[p * 4 + 3]!].map((x) => formatNumber(x, digits)).concat(hexColor(c[p * 2]!), hexColor(c[p * 2 + 1]!)) : null,
      });
    }
    this.merge(keys, polygons);
    const strokes: StrokeFrame[] = [], s = frame.strokes;
    for (let k = 0; k < s.styles; k++) {
      if (s.styleStart[k + 1] !== s.styleStart[k]) strokes.push({ d: strokePath(s, k, digits), paint: strokePaint(s, k) });
    }
    this.strokes.push(strokes);
    this.count++;
  }

  /** The frame's polygons laid over the slots: matched in order, the rest given slots where they fall. */
  private merge(keys: readonly string[], polygons: readonly SlotFrame[]): void {
    const f = this.count, old = this.slots;
    // a polygon goes to a slot that last showed the very same (whatever its key: a face cut into other pieces,
    // a polygon found again after a frame without it), else to one of its key
    const byContent = placesOf(old.map((s) => s.content)), byKey = placesOf(old.map((s) => s.key));
    const contents = polygons.map(contentOf);
    const matches = matchCandidates(keys.length, (j) => byContent.get(contents[j]!) ?? byKey.get(keys[j]!));
    const next: Slot[] = [];
    const fresh = (j: number): Slot => {
      const frames = new Array<SlotFrame | undefined>(f);
      frames.push(polygons[j]!);
      return { key: keys[j]!, content: contents[j]!, frames };
    };
    let i = 0, j = 0;
    const hideUpTo = (end: number): void => {
      for (; i < end; i++) { old[i]!.frames.push(undefined); next.push(old[i]!); }
    };
    for (const [a, b] of matches) {
      hideUpTo(a);
      for (; j < b; j++) next.push(fresh(j));
      old[a]!.frames.push(polygons[b]!);
      old[a]!.content = contents[b]!;
      next.push(old[a]!);
      i = a + 1;
      j = b + 1;
    }
    hideUpTo(old.length);
    for (; j < keys.length; j++) next.push(fresh(j));
    this.slots = next;
  }

  /** The document, playing its frames `fps` a second, over and over. */
  toString(fps: number): string {
    const n = this.count, w = formatNumber(this.width, 3), h = formatNumber(this.height, 3);
    const dur = `${formatNumber(n / fps, 4)}s`;
    const times = Array.from({ length: n }, (_, k) => formatNumber(k / n, 6));
    /** An attribute over the frames: written once when it never changes, else an <animate> at its changes. */
    const animate = (name: string, values: readonly (string | undefined)[]): { fixed: string; element: string } => {
      const at: number[] = [], texts: string[] = [];
      let last: string | undefined;
      // a frame the slot is hidden in keeps the text it had (or takes the next one's): no change there
      const first = values.find((v) => v !== undefined) ?? '';
      for (let k = 0; k < n; k++) {
        const v = values[k] ?? last ?? first;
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
    const defs: string[] = [], body: string[] = [];
    this.slots.forEach((slot, i) => {
      const per = slot.frames;
      const id = `${this.idPrefix}${i}`;
      if (per.some((s) => s?.gradient)) {
        const g = (k: number): (string | undefined)[] => per.map((s) => s?.gradient?.[k]);
        const ends = ['x1', 'y1', 'x2', 'y2'].map((name, k) => ({ name, a: animate(name, g(k)) }));
        const stops = [4, 5].map((k) => animate('stop-color', g(k)));
        defs.push(`<linearGradient id="${id}" gradientUnits="userSpaceOnUse" ${ends.map((e) => `${e.name}="${e.a.fixed}"`).join(' ')}>`
          + ends.map((e) => e.a.element).join('')
          + stops.map((s, k) => `<stop offset="${k}" stop-color="${s.fixed}">${s.element}</stop>`).join('') + '</linearGradient>');
      }
      const d = animate('d', per.map((s) => s?.d)), fill = animate('fill', per.map((s) => (s ? s.fill || `url(#${id})` : undefined)));
      const opacity = animate('fill-opacity', per.map((s) => (s ? s.opacity || '1' : undefined)));
      const shown = animate('display', Array.from({ length: n }, (_, k) => (per[k] ? 'inline' : 'none')));
      const op = opacity.fixed !== '1' ? ` fill-opacity="${opacity.fixed}"` : '';
      body.push(`<path d="${d.fixed}" fill="${fill.fixed}"${op}${shown.fixed === 'none' ? ' display="none"' : ''}>`
        + `${d.element}${fill.element}${opacity.element}${shown.element}</path>`);
    });
    if (defs.length > 0) {
      parts.push('<defs>');
      for (const d of defs) parts.push(d);
      parts.push('</defs>');
    }
    parts.push('<g>');
    for (const b of body) parts.push(b);
    const styles = this.strokes.reduce((most, s) => Math.max(most, s.length), 0);
    if (styles > 0) parts.push('<g class="strokes">');
    for (let i = 0; i < styles; i++) {
      const per = this.strokes.map((s) => s[i]);
      const d = animate('d', per.map((s) => s?.d)), shown = animate('display', per.map((s) => (s ? 'inline' : 'none')));
      // a line style's paint as its first frame has it (a style's element seldom changes style)
      const paint = (per.find((s) => s)?.paint ?? []).map(([k, v]) => ` ${k}="${escapeXml(v)}"`).join('');
      parts.push(`<path d="${d.fixed}"${paint}${shown.fixed === 'none' ? ' display="none"' : ''}>${d.element}${shown.element}</path>`);
    }
    if (styles > 0) parts.push('</g>');
    parts.push('</g>', '</svg>');
    return parts.join('\n') + '\n';
  }
}

/**
 * Pairs (i, j) of equal entries of a and b, in order, as many as there can
 * be: a longest common subsequence. Entries of b are all different (a
 * frame's keys), so it is a longest increasing run of the places in a of
 * b's entries (Hunt and Szymanski, 1977; the run found by patience sorting
 * in O(m log m)); an entry a holds several times offers each of its
 * places, latest first, so no entry of b is used twice.
 */
export function matchInOrder(a: readonly string[], b: readonly string[]): [number, number][] {
  const places = placesOf(a);
  return matchCandidates(b.length, (j) => places.get(b[j]!));
}

/** Each entry's places in the list. */
function placesOf(list: readonly string[]): Map<string, number[]> {
  const places = new Map<string, number[]>();
  list.forEach((key, i) => {
    const at = places.get(key);
    if (at) at.push(i);
    else places.set(key, [i]);
  });
  return places;
}

/**
 * matchInOrder with the places each of m entries may go to given
 * (ascending; undefined: none): pairs (place, entry), as many as there can
 * be in order, each place and entry used once.
 */
function matchCandidates(m: number, placesFor: (j: number) => readonly number[] | undefined): [number, number][] {
  // tails[l]: the index (into the candidates) ending the best run of length l + 1 found so far
  const candA: number[] = [], candB: number[] = [], previous: number[] = [], tails: number[] = [];
  for (let j = 0; j < m; j++) {
    const list = placesFor(j);
    if (!list) continue;
    for (let q = list.length - 1; q >= 0; q--) {
      const i = list[q]!;
      // the first run whose end is at or after i: this one ends it instead
      let lo = 0, hi = tails.length;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (candA[tails[mid]!]! < i) lo = mid + 1;
        else hi = mid;
      }
      const c = candA.push(i) - 1;
      candB.push(j);
      previous.push(lo > 0 ? tails[lo - 1]! : -1);
      tails[lo] = c;
    }
  }
  const pairs: [number, number][] = [];
  for (let c = tails.length > 0 ? tails[tails.length - 1]! : -1; c >= 0; c = previous[c]!) pairs.push([candA[c]!, candB[c]!]);
  return pairs.reverse();
}
