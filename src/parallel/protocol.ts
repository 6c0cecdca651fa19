/**
 * What the Viewer and its drawing worker say to each other. The scene goes
 * over once, as the parsed graph (structured clone keeps its shared DEF/USE
 * nodes shared); each frame is asked for with a camera, and comes back as
 * the frame's typed arrays, cut to the polygons drawn and transferred, not
 * copied — and, for the regions and pen-and-ink styles, the style's layers.
 */

import type { StyleStats } from '../style/picture.js';
import type { OutputOptions } from '../options.js';
import { Frame, type FrameStats, type FrameTexture } from '../pipeline/frame.js';
import { Strokes } from '../pipeline/strokes.js';
import type { FaceData } from '../text/fonts.js';
import type { PathLayer, Pattern } from '../svg/layers.js';
import type { X3DScene } from '../x3d/graph.js';

export interface LoadMessage {
  type: 'load';
  scene: X3DScene;
  /** The options that shape the frame (no callbacks: they do not cross). */
  options: OutputOptions;
  precision: number;
  /** Object groups: this worker draws the shapes whose group (`of[shape]`, or shape id modulo count) is `index`. */
  group?: { index: number; count: number; of?: Int32Array | null };
  /** The glyph data of the faces the scene's Text uses, read by the page (text/): a worker reads none itself. */
  faces?: Record<string, FaceData>;
}

export interface FrameRequest {
  type: 'frame';
  /** Increasing per request: results are shown in this order, never an older one after a newer. */
  id: number;
  /** Camera.snapshot(): position, orientation, centre of rotation, field of view, near. */
  camera: Float64Array;
  width: number;
  height: number;
  draft: number;
}

export interface FrameResult {
  type: 'frame';
  id: number;
  /** False when nothing that affects the picture changed since the worker's last frame. */
  changed: boolean;
  frame?: PackedFrame;
  styled?: { layers: PathLayer[]; patterns: Pattern[]; stats: StyleStats };
  /** Time the worker spent, ms. */
  workMs: number;
}

export interface FailureResult {
  type: 'error';
  id: number;
  message: string;
  name: string;
}

export type FromWorker = FrameResult | FailureResult | { type: 'loaded' };
export type ToWorker = LoadMessage | FrameRequest;

export interface PackedFrame {
  width: number;
  height: number;
  overlap: number;
  count: number;
  patterns: number;
  xy: Float64Array<ArrayBuffer>;
  start: Uint32Array<ArrayBuffer>;
  color: Uint32Array<ArrayBuffer>;
  paint: Uint8Array<ArrayBuffer>;
  blend: Uint8Array<ArrayBuffer>;
  texture: Int32Array<ArrayBuffer>;
  affine: Float64Array<ArrayBuffer>;
  texBox: Float64Array<ArrayBuffer>;
  textures: FrameTexture[];
  pattern: Uint32Array<ArrayBuffer>;
  patternStyle: Uint8Array<ArrayBuffer>;
  patternColor: Uint32Array<ArrayBuffer>;
  gradient: Float64Array<ArrayBuffer>;
  stops: Uint32Array<ArrayBuffer>;
  gradientKey: Int32Array<ArrayBuffer>;
  alpha: Float32Array<ArrayBuffer>;
  depth: Float64Array<ArrayBuffer>;
  shape: Int32Array<ArrayBuffer>;
  face: Int32Array<ArrayBuffer>;
  order: Uint32Array<ArrayBuffer>;
  group: Int32Array<ArrayBuffer>;
  layer: Int32Array<ArrayBuffer>;
  mask: Int32Array<ArrayBuffer>;
  outlines: number;
  outlineStart: Uint32Array<ArrayBuffer>;
  outlineXY: Float64Array<ArrayBuffer>;
  followStart: Uint32Array<ArrayBuffer>;
  follows: Int32Array<ArrayBuffer>;
  backdropAlpha: number;
  strokes: PackedStrokes;
  stats: FrameStats;
}

/** A frame's lines and dots (pipeline/strokes.ts), cut to what they hold. */
export interface PackedStrokes {
  count: number;
  styles: number;
  xy: Float64Array<ArrayBuffer>;
  style: Uint32Array<ArrayBuffer>;
  shape: Int32Array<ArrayBuffer>;
  styleColor: Uint32Array<ArrayBuffer>;
  styleAlpha: Float32Array<ArrayBuffer>;
  styleWidth: Float32Array<ArrayBuffer>;
  styleType: Uint8Array<ArrayBuffer>;
  order: Uint32Array<ArrayBuffer>;
  styleStart: Uint32Array<ArrayBuffer>;
}

function packStrokes(s: Strokes): PackedStrokes {
  const n = s.count, k = s.styles;
  return {
    count: n, styles: k, xy: s.xy.slice(0, n * 4), style: s.style.slice(0, n), shape: s.shape.slice(0, n),
    styleColor: s.styleColor.slice(0, k), styleAlpha: s.styleAlpha.slice(0, k), styleWidth: s.styleWidth.slice(0, k),
    styleType: s.styleType.slice(0, k), order: s.order.slice(0, n), styleStart: s.styleStart.slice(0, k + 1),
  };
}

function unpackStrokes(p: PackedStrokes, into: Strokes): void {
  into.begin();
  Object.assign(into, p);
}

/** The frame's arrays cut to what it holds (copies, so the renderer keeps its own), and their buffers to transfer. */
export function packFrame(f: Frame): { packed: PackedFrame; transfer: ArrayBuffer[] } {
  const n = f.count, v = f.start[n]!;
  const packed: PackedFrame = {
    width: f.width, height: f.height, overlap: f.overlap, count: n, patterns: f.patterns,
    xy: f.xy.slice(0, v * 2), start: f.start.slice(0, n + 1), color: f.color.slice(0, n), paint: f.paint.slice(0, n),
    blend: f.blend.slice(0, n), texture: f.texture.slice(0, n), affine: f.affine.slice(0, n * 6), texBox: f.texBox.slice(0, n * 4),
    textures: f.textures.map((t) => ({ id: t.id, href: t.href, repeatS: t.repeatS, repeatT: t.repeatT, nearest: t.nearest === true })),
    pattern: f.pattern.slice(0, n), patternStyle: f.patternStyle.slice(0, f.patterns), patternColor: f.patternColor.slice(0, f.patterns),
    gradient: f.gradient.slice(0, n * 4), stops: f.stops.slice(0, n * 2), gradientKey: f.gradientKey.slice(0, n), alpha: f.alpha.slice(0, n), depth: f.depth.slice(0, n),
    shape: f.shape.slice(0, n), face: f.face.slice(0, n), order: f.order.slice(0, n), group: f.group.slice(0, n), layer: f.layer.slice(0, n),
    mask: f.mask.slice(0, n), outlines: f.outlines.count, outlineStart: f.outlines.start.slice(0, f.outlines.count + 1),
    outlineXY: f.outlines.xy.slice(0, f.outlines.start[f.outlines.count]! * 2),
    followStart: f.followStart.slice(0, n + 1), follows: f.follows.slice(0, f.followStart[n]!),
    backdropAlpha: f.backdropAlpha,
    strokes: packStrokes(f.strokes), stats: { ...f.stats },
  };
  const st = packed.strokes;
  const transfer = [packed.xy, packed.start, packed.color, packed.paint, packed.blend, packed.texture, packed.affine, packed.texBox, packed.pattern, packed.patternStyle, packed.patternColor,
    packed.gradient, packed.stops, packed.gradientKey, packed.alpha, packed.depth, packed.shape, packed.face, packed.order, packed.group, packed.layer,
    packed.mask, packed.outlineStart, packed.outlineXY, packed.followStart, packed.follows, st.xy, st.style, st.shape, st.styleColor, st.styleAlpha, st.styleWidth, st.styleType, st.order, st.styleStart].map((a) => a.buffer as ArrayBuffer);
  return { packed, transfer };
}

/**
 * The frames of several object groups as one frame, in `into`. Each group
 * holds whole clusters of intersecting shapes (the page assigns them so),
 * so its own draw order is right; the groups' orders are merged back to
 * front by centre depth, taking from each in its own order — between
 * groups, as painter's order does. Patterns are renumbered.
 */
export function mergeFrames(parts: readonly PackedFrame[], into: Frame): Frame {
  let n = 0, v = 0;
  for (const p of parts) { n += p.count; v += p.start[p.count]!; }
  const cap = <T extends { length: number }>(a: T, need: number, make: (k: number) => T): T => (a.length >= need ? a : make(need * 2));
  into.xy = cap(into.xy, v * 2, (k) => new Float64Array(k));
  into.start = cap(into.start, n + 1, (k) => new Uint32Array(k));
  into.color = cap(into.color, n, (k) => new Uint32Array(k));
  into.paint = cap(into.paint, n, (k) => new Uint8Array(k));
  into.blend = cap(into.blend, n, (k) => new Uint8Array(k));
  into.texture = cap(into.texture, n, (k) => new Int32Array(k));
  into.affine = cap(into.affine, n * 6, (k) => new Float64Array(k));
  into.texBox = cap(into.texBox, n * 4, (k) => new Float64Array(k));
  into.pattern = cap(into.pattern, n, (k) => new Uint32Array(k));
  into.gradient = cap(into.gradient, n * 4, (k) => new Float64Array(k));
  into.stops = cap(into.stops, n * 2, (k) => new Uint32Array(k));
  into.gradientKey = cap(into.gradientKey, n, (k) => new Int32Array(k));
  into.alpha = cap(into.alpha, n, (k) => new Float32Array(k));
  into.depth = cap(into.depth, n, (k) => new Float64Array(k));
  into.shape = cap(into.shape, n, (k) => new Int32Array(k));
  into.face = cap(into.face, n, (k) => new Int32Array(k));
  into.order = cap(into.order, n, (k) => new Uint32Array(k));
  into.group = cap(into.group, n, (k) => new Int32Array(k));
  into.layer = cap(into.layer, n, (k) => new Int32Array(k));
  into.mask = cap(into.mask, n, (k) => new Int32Array(k));
  into.outlines.begin();
  let follows = 0;
  for (const p of parts) follows += p.followStart[p.count]!;
  into.followStart = cap(into.followStart, n + 1, (k) => new Uint32Array(k));
  into.follows = cap(into.follows, follows, (k) => new Int32Array(k));
  into.followStart[0] = 0;
  into.width = parts[0]!.width;
  into.height = parts[0]!.height;
  into.overlap = parts[0]!.overlap;
  into.patterns = 0;
  // every group reads the one scene: its texture images are the same
  into.textures = parts[0]!.textures;
  // the first group draws the sky and ground
  into.backdropAlpha = parts[0]!.backdropAlpha;
  const stats = into.stats;
  for (const k of Object.keys(stats) as (keyof FrameStats)[]) stats[k] = 0;
  const base: number[] = [];
  let q = 0, w = 0, o = 0, keys = 0;
  into.start[0] = 0;
  for (const p of parts) {
    base.push(q);
    const remap = Array.from({ length: p.patterns }, (_, k) => into.patternOf(p.patternStyle[k]!, p.patternColor[k]!));
    const vp = p.start[p.count]!;
    into.xy.set(p.xy.subarray(0, vp * 2), w * 2);
    for (let i = 0; i < p.count; i++) {
      into.start[q + i + 1] = w + p.start[i + 1]!;
      into.pattern[q + i] = p.paint[i] === 2 ? remap[p.pattern[i]!]! : 0;
    }
    into.color.set(p.color, q);
    into.paint.set(p.paint, q);
    into.blend.set(p.blend, q);
    into.texture.set(p.texture, q);
    into.affine.set(p.affine, q * 6);
    into.texBox.set(p.texBox, q * 4);
    into.gradient.set(p.gradient, q * 4);
    into.stops.set(p.stops, q * 2);
    // a patch's key, made apart from the other groups' keys
    let most = -1;
    for (let i = 0; i < p.count; i++) {
      const k = p.gradientKey[i]!;
      into.gradientKey[q + i] = k < 0 ? -1 : keys + k;
      if (k > most) most = k;
    }
    keys += most + 1;
    into.alpha.set(p.alpha, q);
    into.depth.set(p.depth, q);
    into.shape.set(p.shape, q);
    into.face.set(p.face, q);
    into.layer.set(p.layer, q); // a layer number is made from the shape's id: the same in every group
    const first = into.outlines.append(p.outlines, p.outlineStart, p.outlineXY);
    for (let i = 0; i < p.count; i++) into.mask[q + i] = p.mask[i]! < 0 ? -1 : first + p.mask[i]!;
    // a group number is the frame index of the group's first polygon: moved with it, it stays the group's own
    for (let i = 0; i < p.count; i++) into.group[q + i] = p.group[i]! < 0 ? -1 : q + p.group[i]!;
    // the orders within a group, moved with their polygons
    for (let i = 0; i < p.count; i++) into.followStart[q + i + 1] = o + p.followStart[i + 1]!;
    for (let k = 0, m = p.followStart[p.count]!; k < m; k++) into.follows[o + k] = q + p.follows[k]!;
    o += p.followStart[p.count]!;
    for (const k of Object.keys(stats) as (keyof FrameStats)[]) {
      // the groups work side by side: the frame took as long as the slowest; counts add up
      stats[k] = k === 'computeMs' || k === 'writeMs' || k === 'simplifiedPx' ? Math.max(stats[k], p.stats[k]) : stats[k] + p.stats[k];
    }
    q += p.count;
    w += vp;
  }
  // every group holds the whole scene; the structure is built once per group
  stats.shapes = parts[0]!.stats.shapes;
  stats.rebuilds = Math.max(...parts.map((p) => p.stats.rebuilds));
  into.count = n;
  // each group's lines, hidden by its own polygons (a scene with lines is drawn by one group: see RemoteRenderer)
  into.strokes.begin();
  const lines = new Strokes();
  for (const p of parts) { unpackStrokes(p.strokes, lines); into.strokes.append(lines); }
  into.strokes.finish();
  into.labels.begin();
  // k-way merge of the groups' own orders, farthest head first (ties: the lower group)
  const heads = parts.map(() => 0);
  for (let i = 0; i < n; i++) {
    let best = -1, bestDepth = -Infinity;
    for (let g = 0; g < parts.length; g++) {
      const p = parts[g]!;
      if (heads[g]! >= p.count) continue;
      const d = p.depth[p.order[heads[g]!]!]!;
      if (d > bestDepth) { best = g; bestDepth = d; }
    }
    const p = parts[best]!;
    into.order[i] = base[best]! + p.order[heads[best]!++]!;
  }
  return into;
}

/** A Frame made of the arrays that came back (its arrays are the packed ones). */
export function unpackFrame(p: PackedFrame, into = new Frame()): Frame {
  into.width = p.width;
  into.overlap = p.overlap;
  into.height = p.height;
  into.count = p.count;
  into.patterns = p.patterns;
  into.xy = p.xy;
  into.start = p.start;
  into.color = p.color;
  into.paint = p.paint;
  into.blend = p.blend;
  into.texture = p.texture;
  into.affine = p.affine;
  into.texBox = p.texBox;
  into.textures = p.textures;
  into.pattern = p.pattern;
  into.patternStyle = p.patternStyle;
  into.patternColor = p.patternColor;
  into.gradient = p.gradient;
  into.stops = p.stops;
  into.gradientKey = p.gradientKey;
  into.alpha = p.alpha;
  into.depth = p.depth;
  into.shape = p.shape;
  into.face = p.face;
  into.order = p.order;
  into.group = p.group;
  into.layer = p.layer;
  into.mask = p.mask;
  into.outlines.begin();
  into.outlines.append(p.outlines, p.outlineStart, p.outlineXY);
  into.followStart = p.followStart;
  into.follows = p.follows;
  into.backdropAlpha = p.backdropAlpha;
  unpackStrokes(p.strokes, into.strokes);
  into.labels.begin(); // a scene with Text is drawn on the page (ui/worker-link.ts): a worker's frame has none
  Object.assign(into.stats, p.stats);
  return into;
}
