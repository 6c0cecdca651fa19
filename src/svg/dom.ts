/**
 * Writes frames into one live <svg>, in place. The frame's polygons are
 * gathered into batches (pipeline/batch.ts: polygons of one fill that may
 * be painted in any order among themselves), and each batch is one <path>,
 * a subpath per polygon, or a <polygon> when it holds one polygon. The
 * elements form a pool reused in paint order: element i shows the i-th
 * batch back to front (and is swapped for one of the other kind when the
 * batch at i changes between one polygon and several). Each element's last
 * written attribute values are remembered, and an attribute is set only
 * when its text changes, so a frame that moves only part of the picture
 * touches only that part of the DOM. Elements are created only when a
 * frame has more batches than any frame before it; spare ones are hidden,
 * not removed.
 *
 * Gradient fills (Gouraud shading) are pooled the same way: slot i owns at
 * most one <linearGradient>, made the first time slot i needs one and
 * then only updated, and the batch's fill points at it (a gradient-filled
 * polygon is a batch of its own). Hatch patterns
 * (FillProperties) follow the frame's list of them: <pattern> k shows the
 * frame's pattern k, made when first needed, updated when the style or
 * colour at k changes, removed when the frame has fewer. Ids carry a
 * prefix unique to the writer, so several pictures share a page.
 */

import { room } from '../base/buffers.js';
import type { Frame } from '../pipeline/frame.js';
import { Batches } from '../pipeline/batch.js';
import { SvgChrome } from './chrome.js';
import { LabelLayer, StrokeLayer } from './strokes-dom.js';
import { LayerGroups } from './layer-groups.js';
import { CoordinateTexts, HATCH_TILE, POW10, hatchPath, hatchTransform, hexColor, opacityText, outlineText, pointsText } from './format.js';
import { layerBlend } from '../pipeline/frame.js';
import { affineText, blendStyle, imageId, pieceWindow, tileId, tilePatternText } from './textures.js';

const SVG_NS = 'http://www.w3.org/2000/svg';

/** Writers made so far: each takes the next number for its gradient ids. */
let writers = 0;
const PAGE_TAG = Math.floor(Math.random() * 36 ** 4).toString(36).padStart(4, '0') + '-';
/** Fill state of a slot whose polygon points at its gradient; at pattern k, PATTERN_FILL − k. */
const GRADIENT_FILL = -2;
const PATTERN_FILL = -3;
/** Fill state of a slot filled with its image pattern (a large negative, below any PATTERN_FILL − k). */
const TEXTURE_FILL = -0x40000000;


const GRADIENT_ATTRIBUTES = ['x1', 'y1', 'x2', 'y2'];

export class SvgDomWriter {
  readonly svg: SVGSVGElement;
  private readonly chrome: SvgChrome;
  private readonly group: SVGGElement;
  private readonly defs: SVGDefsElement;
  /** Gradient id prefix (slot number follows; for a pattern, 'h' and its number). */
  readonly idPrefix: string;
  /** Per slot: its gradient and the gradient's two stops, once made. */
  private gradients: (SVGLinearGradientElement | null)[] = [];
  private stopEls: SVGStopElement[] = [];
  /** Per slot: last written gradient coordinates (rounded, as keys) and stop colours (−1: none yet). */
  private gradientKeys = new Float64Array(0);
  private stopColors = new Float64Array(0);
  /** Per pattern: its element, its lines, and the style and colour last written. */
  private readonly patterns: SVGPatternElement[] = [];
  private readonly patternPaths: SVGPathElement[] = [];
  private readonly patternStyles: number[] = [];
  private readonly patternColors: number[] = [];
  /** Texture images' one <image> each, by FrameTexture.id, with the address and magnification last written. */
  private readonly images = new Map<number, { el: Element; key: string }>();
  /** The images this frame's pieces use (the others' elements are removed after it). */
  private readonly imagesUsed = new Set<number>();
  /** Texture tiles by frame variant (2 × image + clamped), with the image address they were made for. */
  private readonly tiles = new Map<number, { el: SVGPatternElement; key: string }>();
  /** Per slot: its image pattern once made, and what it last held: its window (or the tile it refers to), the window's content, and its map (three texts per slot). */
  private readonly texturePatterns: (SVGPatternElement | undefined)[] = [];
  private readonly textureTexts: string[] = [];
  /** Per slot: its element, a <polygon> for a batch of one polygon or a <path>, and the slot's element of the other kind once made. */
  private readonly pool: (SVGPolygonElement | SVGPathElement)[] = [];
  private readonly others: (SVGPolygonElement | SVGPathElement | null)[] = [];
  private readonly batches = new Batches();
  private readonly layers: LayerGroups;
  private hidden: boolean[] = [];
  /** Per pool slot: fill as 0xRRGGBB, GRADIENT_FILL or PATTERN_FILL − k (−1: none yet), and opacity in thousandths (−1: none yet). */
  private colors = new Float64Array(0);
  private alphas = new Float64Array(0);
  /** The same for the slot's element of the other kind. */
  private otherColors = new Float64Array(0);
  private otherAlphas = new Float64Array(0);
  /** Rounded coordinates of this and the last frame, slot by slot. */
  private keys = new Float64Array(1024);
  private keyStart = new Uint32Array(257);
  private oldKeys = new Float64Array(1024);
  private oldKeyStart = new Uint32Array(257);
  /** Polygons and precision of the last frame written. */
  private count = 0;
  private precision = -1;
  private texts: CoordinateTexts | null = null;
  private textsWidth = -1;
  private textsHeight = -1;
  /** A see-through Background's group, its polygons, their last points and fill texts, and its last opacity ('' hidden). */
  private skyGroup: SVGGElement | null = null;
  private readonly skyEls: SVGPolygonElement[] = [];
  private readonly skyTexts: string[] = [];
  private skyOpacity = '';
  /** Lines and dots, over the polygons. */
  private readonly strokes: StrokeLayer;
  /** The Text's strings as text, over all. */
  private readonly labels: LabelLayer;

  constructor(svg: SVGSVGElement) {
    this.svg = svg;
    const doc = svg.ownerDocument;
    this.chrome = new SvgChrome(svg);
    this.group = doc.createElementNS(SVG_NS, 'g') as SVGGElement;
    this.defs = doc.createElementNS(SVG_NS, 'defs') as SVGDefsElement;
    // a number per writer, and a random part for writers from other copies of this module on the page
    this.idPrefix = `x3dsvg${PAGE_TAG}${++writers}-g`;
    this.layers = new LayerGroups(this.defs, this.idPrefix);
    this.strokes = new StrokeLayer(svg);
    this.labels = new LabelLayer(svg);
    svg.append(this.chrome.titleEl, this.defs, this.chrome.backgroundEl, this.group);
  }

  /** Writes the frame; returns how many attributes it changed. */
  write(frame: Frame, precision: number, background: string | null, title: string): number {
    let written = 0;
    written += this.chrome.write(frame.width, frame.height, background, title);

    written += this.writePatterns(frame);
    // a see-through Background's sky and ground, first in the order, go in a group of their own with its opacity
    let sky = 0;
    if (frame.backdropAlpha < 1) while (sky < frame.count && frame.shape[frame.order[sky]!] === -1) sky++;
    written += this.writeSky(frame, sky, precision);
    // polygons that share a fill and may be painted in any order among themselves share an element
    const batches = this.batches;
    batches.build(frame, sky);
    const n = batches.count, first = batches.start, members = batches.members;
    const doc = this.svg.ownerDocument;
    while (this.pool.length < n) {
      const el = doc.createElementNS(SVG_NS, 'polygon') as SVGPolygonElement;
      this.group.appendChild(el);
      this.pool.push(el);
      this.others.push(null);
      this.hidden.push(false);
    }
    if (this.colors.length < this.pool.length) this.growSlots(this.pool.length);

    // This frame's rounded coordinates, slot by slot in paint order, each
    // polygon's led by its corner count. Comparing them as numbers with the
    // last frame's finds what changed without building a string for
    // anything that did not.
    const scale = POW10[precision]!;
    if (!this.texts || this.texts.scale !== scale || frame.width !== this.textsWidth || frame.height !== this.textsHeight) {
      // the clipper keeps coordinates within one viewport of each edge
      const guard = Math.max(frame.width, frame.height) + 1;
      this.texts = new CoordinateTexts(scale, -guard, Math.max(frame.width, frame.height) + guard);
      this.textsWidth = frame.width;
      this.textsHeight = frame.height;
    }
    const texts = this.texts;
    const xy = frame.xy, start = frame.start;
    // the batches hold every polygon of the frame once: their vertices, and a count each
    const total = start[frame.count]! * 2 + frame.count;
    this.keys = room(this.keys, total);
    this.keyStart = room(this.keyStart, n + 1);
    const keys = this.keys, keyStart = this.keyStart, old = this.oldKeys, oldStart = this.oldKeyStart;
    const samePrecision = precision === this.precision;
    // a new precision changes every key: write every gradient again
    if (!samePrecision) this.gradientKeys.fill(NaN);
    let k = 0, layered = false;
    for (let i = 0; i < n; i++) {
      // A batch of one is a <polygon>: Chromium parses a path's d as a style
      // property, which costs a style recalculation per path changed.
      const single = first[i + 1]! - first[i]! === 1;
      let el = this.pool[i]!, swapped = false;
      if ((el.localName === 'polygon') !== single) {
        const other = this.others[i] ?? (doc.createElementNS(SVG_NS, single ? 'polygon' : 'path') as SVGPolygonElement | SVGPathElement);
        if (!this.hidden[i]) other.removeAttribute('display');
        el.replaceWith(other);
        this.others[i] = el;
        this.pool[i] = el = other;
        // each element keeps the fill and opacity it last showed; its corners are written again
        const c = this.colors[i]!, a = this.alphas[i]!;
        this.colors[i] = this.otherColors[i]!;
        this.alphas[i] = this.otherAlphas[i]!;
        this.otherColors[i] = c;
        this.otherAlphas[i] = a;
        swapped = true;
        written++;
      }
      keyStart[i] = k;
      for (let m = first[i]!, e = first[i + 1]!; m < e; m++) {
        const q = members[m]!;
        keys[k++] = start[q + 1]! - start[q]!;
        for (let v = start[q]! * 2, w = start[q + 1]! * 2; v < w; v++) keys[k++] = Math.round(xy[v]! * scale);
      }
      if (this.hidden[i]) {
        el.removeAttribute('display');
        this.hidden[i] = false;
        written++;
      }
      let changed = swapped || !samePrecision || i >= this.count || oldStart[i + 1]! - oldStart[i]! !== k - keyStart[i]!;
      for (let a = keyStart[i]!, b = oldStart[i]!; !changed && a < k; a++, b++) changed = keys[a] !== old[b];
      if (changed && single) {
        // one template literal per corner: Chromium takes the text up faster than one built by += (bench:dom-writes)
        const a = keyStart[i]! + 1;
        let text = k > a ? `${texts.text(keys[a]!)},${texts.text(keys[a + 1]!)}` : '';
        for (let c = a + 2; c < k; c += 2) text = `${text} ${texts.text(keys[c]!)},${texts.text(keys[c + 1]!)}`;
        el.setAttribute('points', text);
        written++;
      } else if (changed) {
        let text = '';
        for (let a = keyStart[i]!; a < k;) {
          const e = a + 1 + keys[a]! * 2;
          if (e === a + 1) { a = e; continue; } // no corners, no subpath
          text = `${text}M${texts.text(keys[a + 1]!)},${texts.text(keys[a + 2]!)}`;
          for (a += 3; a < e; a += 2) text = `${text} ${texts.text(keys[a]!)},${texts.text(keys[a + 1]!)}`;
          text = `${text}Z`;
        }
        el.setAttribute('d', text);
        written++;
      }
      // a batch's fill is that of each of its polygons (a gradient's batch is its polygon alone, or a patch's polygons, which share it)
      const p = members[first[i]!]!;
      const paint = frame.paint[p]!;
      if (paint === 3) {
        written += this.writeTexture(i, frame, p, precision);
        if (this.colors[i] !== TEXTURE_FILL) {
          el.setAttribute('fill', `url(#${this.idPrefix}p${i})`);
          this.colors[i] = TEXTURE_FILL;
          written++;
        }
      } else if (paint === 1) {
        written += this.writeGradient(i, frame, p, scale, texts);
        if (this.colors[i] !== GRADIENT_FILL) {
          el.setAttribute('fill', `url(#${this.idPrefix}${i})`);
          this.colors[i] = GRADIENT_FILL;
          written++;
        }
      } else if (paint === 2) {
        const k = frame.pattern[p]!;
        if (this.colors[i] !== PATTERN_FILL - k) {
          el.setAttribute('fill', `url(#${this.idPrefix}h${k})`);
          this.colors[i] = PATTERN_FILL - k;
          written++;
        }
      } else {
        const color = frame.color[p]!;
        if (color !== this.colors[i]) {
          el.setAttribute('fill', hexColor(color));
          this.colors[i] = color;
          written++;
        }
      }
      // a see-through layer's elements are opaque in its group, which has the opacity
      const alpha = frame.alpha[p]! >= 1 || frame.layer[p]! >= 0 ? 1000 : Math.round(frame.alpha[p]! * 1000);
      if (frame.layer[p]! >= 0) layered = true;
      if (alpha !== this.alphas[i]) {
        if (alpha >= 1000) el.removeAttribute('fill-opacity');
        else el.setAttribute('fill-opacity', opacityText(frame.alpha[p]!));
        this.alphas[i] = alpha;
        written++;
      }
    }
    keyStart[n] = k;
    // an image no piece uses any more (its shapes drawn untextured, or out of view) leaves <defs>
    for (const [id, entry] of this.images) {
      if (this.imagesUsed.has(id)) continue;
      entry.el.remove();
      this.images.delete(id);
      written++;
    }
    this.imagesUsed.clear();
    written += this.layers.place(this.group, this.pool, n, layered, (i) => frame.layer[members[first[i]!]!]!, (i) => {
      const p = members[first[i]!]!, a = frame.alpha[p]!;
      return a < 1 && layerBlend(frame.layer[p]!) === 0 ? opacityText(a) || '0' : '';
    }, (i) => {
      const m = frame.mask[members[first[i]!]!]!;
      return m >= 0 ? outlineText(frame.outlines, m, precision) : '';
    }, (i) => blendStyle(layerBlend(frame.layer[members[first[i]!]!]!)));
    // this frame's keys become the next frame's old ones (buffers swap, none made)
    this.keys = old;
    this.oldKeys = keys;
    this.keyStart = oldStart;
    this.oldKeyStart = keyStart;
    this.count = n;
    this.precision = precision;
    for (let i = n; i < this.pool.length; i++) {
      if (!this.hidden[i]) {
        this.pool[i]!.setAttribute('display', 'none');
        this.hidden[i] = true;
        written++;
      }
    }
    return written + this.strokes.write(frame.strokes, precision) + this.labels.write(frame.labels, precision);
  }

  /**
   * The first `n` polygons of the order (a see-through Background's) into
   * their group, flat, with the group's opacity; none: the group is hidden.
   * Returns the attributes written.
   */
  private writeSky(frame: Frame, n: number, precision: number): number {
    let written = 0;
    if (n === 0 && !this.skyGroup) return 0;
    const doc = this.svg.ownerDocument;
    if (!this.skyGroup) {
      this.skyGroup = doc.createElementNS(SVG_NS, 'g') as SVGGElement;
      this.group.before(this.skyGroup);
    }
    const g = this.skyGroup, els = this.skyEls, texts = this.skyTexts;
    const opacity = n > 0 ? opacityText(frame.backdropAlpha) || '0' : '';
    if (opacity !== this.skyOpacity) {
      if (n > 0) g.setAttribute('opacity', opacity); else g.setAttribute('display', 'none');
      if (n > 0 && this.skyOpacity === '') g.removeAttribute('display');
      this.skyOpacity = opacity;
      written++;
    }
    for (let i = 0; i < n; i++) {
      const p = frame.order[i]!;
      let el = els[i];
      if (!el) {
        el = doc.createElementNS(SVG_NS, 'polygon') as SVGPolygonElement;
        g.appendChild(el);
        els.push(el);
        texts.push('', '');
      }
      const points = pointsText(frame, p, precision), fill = hexColor(frame.color[p]!);
      if (points !== texts[i * 2]) { el.setAttribute('points', points); texts[i * 2] = points; written++; }
      if (fill !== texts[i * 2 + 1]) { el.setAttribute('fill', fill); texts[i * 2 + 1] = fill; written++; }
      if (el.hasAttribute('display')) { el.removeAttribute('display'); written++; }
    }
    for (let i = n; i < els.length; i++) {
      if (!els[i]!.hasAttribute('display')) { els[i]!.setAttribute('display', 'none'); texts[i * 2] = ''; written++; }
    }
    return written;
  }

  /** Brings slot i's gradient up to frame polygon p's; returns the attributes written. */
  private writeGradient(i: number, frame: Frame, p: number, scale: number, texts: CoordinateTexts): number {
    let written = 0;
    let el = this.gradients[i] ?? null;
    if (!el) {
      const doc = this.svg.ownerDocument;
      el = doc.createElementNS(SVG_NS, 'linearGradient') as SVGLinearGradientElement;
      el.setAttribute('id', this.idPrefix + i);
      el.setAttribute('gradientUnits', 'userSpaceOnUse');
      for (let k = 0; k < 2; k++) {
        const stop = doc.createElementNS(SVG_NS, 'stop') as SVGStopElement;
        stop.setAttribute('offset', String(k));
        el.appendChild(stop);
        this.stopEls[i * 2 + k] = stop;
      }
      this.defs.appendChild(el);
      this.gradients[i] = el;
      written += 3;
    }
    const g = frame.gradient, keys = this.gradientKeys;
    for (let k = 0; k < 4; k++) {
      const key = Math.round(g[p * 4 + k]! * scale);
      if (key !== keys[i * 4 + k]) {
        el.setAttribute(GRADIENT_ATTRIBUTES[k]!, texts.text(key));
        keys[i * 4 + k] = key;
        written++;
      }
    }
    for (let k = 0; k < 2; k++) {
      const c = frame.stops[p * 2 + k]!;
      if (c !== this.stopColors[i * 2 + k]) {
        this.stopEls[i * 2 + k]!.setAttribute('stop-color', hexColor(c));
        this.stopColors[i * 2 + k] = c;
        written++;
      }
    }
    return written;
  }

  /**
   * Brings slot i's image pattern up to frame polygon p's: its own window
   * of the image, or the image's tile by href (svg/textures.ts), and its
   * map; returns the attributes written.
   */
  private writeTexture(i: number, frame: Frame, p: number, precision: number): number {
    let written = 0;
    const doc = this.svg.ownerDocument, v = frame.texture[p]!;
    let el = this.texturePatterns[i];
    if (!el) {
      el = doc.createElementNS(SVG_NS, 'pattern') as SVGPatternElement;
      el.setAttribute('id', `${this.idPrefix}p${i}`);
      el.setAttribute('patternUnits', 'userSpaceOnUse');
      this.defs.appendChild(el);
      this.texturePatterns[i] = el;
      for (let k = 0; k < 3; k++) this.textureTexts[i * 3 + k] = '';
      written++;
    }
    const w = pieceWindow(frame, p, precision), texts = this.textureTexts;
    if (w) {
      const box = `${w.x} ${w.y} ${w.width} ${w.height}`;
      if (texts[i * 3] !== box) {
        if (texts[i * 3]!.startsWith('#') || texts[i * 3] === '') el.removeAttribute('href');
        el.setAttribute('x', w.x); el.setAttribute('y', w.y); el.setAttribute('width', w.width); el.setAttribute('height', w.height);
        texts[i * 3] = box;
        written += 4;
      }
      // its copies of the image: <use> of the image's one element, kept, their transforms set
      written += this.writeImage(frame, w.image);
      const kids = el.children, ref = `#${imageId(this.idPrefix, w.image)}`;
      while (kids.length > w.images.length) { el.lastElementChild!.remove(); written++; }
      if (texts[i * 3 + 1] !== ref) {
        for (const k of kids) k.setAttribute('href', ref);
        texts[i * 3 + 1] = ref;
      }
      for (let k = 0; k < w.images.length; k++) {
        let use = kids[k];
        if (!use) {
          use = doc.createElementNS(SVG_NS, 'use');
          use.setAttribute('href', ref);
          el.appendChild(use);
          written += 2;
        }
        if (use.getAttribute('transform') !== w.images[k]) { use.setAttribute('transform', w.images[k]!); written++; }
      }
    } else {
      // the image's tile, once per image and variant (made again if the image's address changed)
      const texture = frame.textures[v >> 1], key = texture?.href ?? '';
      let tile = this.tiles.get(v);
      if (!tile || tile.key !== key) {
        tile?.el.remove();
        const holder = doc.createElementNS(SVG_NS, 'g');
        holder.innerHTML = texture?.href ? tilePatternText(tileId(this.idPrefix, v), texture, (v & 1) === 1) : '';
        const made = (holder.firstElementChild as SVGPatternElement | null) ?? (doc.createElementNS(SVG_NS, 'pattern') as SVGPatternElement);
        made.setAttribute('id', tileId(this.idPrefix, v));
        this.defs.appendChild(made);
        this.tiles.set(v, (tile = { el: made, key }));
        written += 3;
      }
      const href = `#${tileId(this.idPrefix, v)}`;
      if (texts[i * 3] !== href) {
        for (const a of ['x', 'y', 'width', 'height']) el.removeAttribute(a);
        if (el.firstChild) el.replaceChildren();
        texts[i * 3 + 1] = '';
        el.setAttribute('href', href);
        texts[i * 3] = href;
        written++;
      }
    }
    const map = affineText(frame, p, precision);
    if (map !== texts[i * 3 + 2]) { el.setAttribute('patternTransform', map); texts[i * 3 + 2] = map; written++; }
    return written;
  }

  /** Texture image k's one <image> in <defs>, made or brought up to its address; returns the attributes written. */
  private writeImage(frame: Frame, k: number): number {
    this.imagesUsed.add(k);
    const t = frame.textures[k]!, key = `${t.href ?? ''} ${t.nearest === true}`;
    let entry = this.images.get(k);
    if (entry && entry.key === key) return 0;
    if (!entry) {
      const img = this.svg.ownerDocument.createElementNS(SVG_NS, 'image');
      img.setAttribute('id', imageId(this.idPrefix, k));
      img.setAttribute('width', '1');
      img.setAttribute('height', '1');
      img.setAttribute('preserveAspectRatio', 'none');
      this.defs.appendChild(img);
      this.images.set(k, (entry = { el: img, key: '' }));
    }
    entry.el.setAttribute('href', t.href ?? '');
    if (t.nearest) { entry.el.setAttribute('image-rendering', 'optimizeSpeed'); entry.el.setAttribute('style', 'image-rendering:pixelated'); }
    else { entry.el.removeAttribute('image-rendering'); entry.el.removeAttribute('style'); }
    entry.key = key;
    return 2;
  }

  /** Brings the <pattern> elements up to the frame's list of patterns; returns the attributes written. */
  private writePatterns(frame: Frame): number {
    let written = 0;
    const doc = this.svg.ownerDocument;
    for (let k = 0; k < frame.patterns; k++) {
      const style = frame.patternStyle[k]!, color = frame.patternColor[k]!;
      let el = this.patterns[k];
      if (!el) {
        el = doc.createElementNS(SVG_NS, 'pattern') as SVGPatternElement;
        el.setAttribute('id', `${this.idPrefix}h${k}`);
        el.setAttribute('patternUnits', 'userSpaceOnUse');
        el.setAttribute('width', String(HATCH_TILE));
        el.setAttribute('height', String(HATCH_TILE));
        const path = doc.createElementNS(SVG_NS, 'path') as SVGPathElement;
        path.setAttribute('fill', 'none');
        path.setAttribute('stroke-width', '1');
        el.appendChild(path);
        this.defs.appendChild(el);
        this.patterns.push(el);
        this.patternPaths.push(path);
        this.patternStyles.push(0);
        this.patternColors.push(-1);
        written += 6;
      }
      const path = this.patternPaths[k]!;
      if (style !== this.patternStyles[k]) {
        const turn = hatchTransform(style);
        if (turn) el.setAttribute('patternTransform', turn);
        else el.removeAttribute('patternTransform');
        path.setAttribute('d', hatchPath(style));
        this.patternStyles[k] = style;
        written += 2;
      }
      if (color !== this.patternColors[k]) {
        path.setAttribute('stroke', hexColor(color));
        this.patternColors[k] = color;
        written++;
      }
    }
    // no polygon of this frame names a pattern past its list
    while (this.patterns.length > frame.patterns) {
      this.patterns.pop()!.remove();
      this.patternPaths.pop();
      this.patternStyles.pop();
      this.patternColors.pop();
      written++;
    }
    return written;
  }

  private growSlots(n: number): void {
    const grown = (a: Float64Array<ArrayBuffer>): Float64Array<ArrayBuffer> => {
      const b = new Float64Array(n * 2).fill(-1);
      b.set(a);
      return b;
    };
    this.colors = grown(this.colors);
    this.alphas = grown(this.alphas);
    this.otherColors = grown(this.otherColors);
    this.otherAlphas = grown(this.otherAlphas);
    // NaN never equals a key, so a new slot's gradient is written in full
    const keys = new Float64Array(n * 8).fill(NaN), stops = new Float64Array(n * 4).fill(-1);
    keys.set(this.gradientKeys);
    stops.set(this.stopColors);
    this.gradientKeys = keys;
    this.stopColors = stops;
  }

  /** Elements the last frame drew its polygons with (its batches). */
  get elements(): number {
    return this.count;
  }

  /** Elements in the pool (for tests and stats). */
  get poolSize(): number {
    return this.pool.length;
  }

  remove(): void {
    this.chrome.remove();
    this.defs.remove();
    this.skyGroup?.remove();
    this.group.remove();
    this.strokes.group.remove();
    this.labels.group.remove();
  }
}
