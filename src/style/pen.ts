/**
 * Pen-and-ink illustration from the planar map (Winkenbach and Salesin,
 * "Computer-Generated Pen-and-Ink Illustration", SIGGRAPH 1994).
 *
 * Tone: each region's darkness comes from the lighting equation (its flat
 * shaded colour) and is made of ink strokes. A stroke texture is a set of
 * hatching layers in priority order — hatching, then cross-hatching, then
 * two diagonals — and layers are added until the ink covers the region's
 * tone (§3.2, prioritized stroke textures). Within a layer the lines are
 * prioritized too: the lines of one layer are the level sets h(p) = c of a
 * linear function fixed to the object (so strokes stay on the surface as
 * the camera moves, and run on across the faces of a curved surface); a
 * line's rank is the bit-reversed index of its position (van der Corput
 * order), and a region of density m lines per period draws the lines of
 * rank below m, the last one thinner by the fraction left over. The lines
 * drawn at any density are then spread evenly, and a denser region only
 * adds lines between those of a lighter one — which is why the tone holds
 * at any output size: the density is set per region from the line spacing
 * it has on screen.
 *
 * Strokes: a path perturbed by waviness and drawn with a pressure that
 * varies the nib's width, S = (P(u) + C_w(u)) ∗ N(C_p(u)) (§3.1). Both
 * perturbations are value noise of the stroke's 3D position on the object,
 * seeded, so the same view always draws the same picture and a small camera
 * move moves the strokes with the surface.
 *
 * Strokes are clipped to their region (only where something in front hides
 * part of the face: elsewhere the face is the region). Outlines come from
 * the map's boundary: silhouettes and creases always; the other shared
 * edges only where the tones either side are too close to tell the regions
 * apart — where they differ, the change of texture already draws the edge
 * (§3.4, minimal outlines). Outlines on the side away from the light are
 * drawn thicker (accented outlines).
 */

import { grow, room } from '../base/buffers.js';
import * as mat4 from '../math/mat4.js';
import { bitReverse, valueNoise } from './noise.js';
import { DEFAULT_PEN, type PenOptions } from '../options.js';
import type { Mesh } from '../geometry/mesh.js';
import type { View } from '../pipeline/view.js';
import type { SceneState, ShapeInstance } from '../scene/state.js';
import { SCALE, insideRings, type Region, type RegionMap } from '../regions/map.js';

/**
 * Strokes reach at most max(0.95, nib·(1 + pressure)/2 + waviness) px
 * past their region: under a pixel at the defaults.
 */

/** What one shape asks of the illustration (FillProperties and LineProperties, resolved). */
export interface ShapeStyle {
  /** 'texture': tone by the default surface texture; 'hatch': tone by a screen hatch style; 'pattern': a fixed hatch pattern; 'none': no tone. */
  tone: 'texture' | 'hatch' | 'pattern' | 'none';
  /** hatchStyle 1–7 for 'hatch' and 'pattern'. */
  hatchStyle: number;
  /** Ink of the tone strokes. */
  ink: number;
  /** Outline width factor and dash pattern (X3D linetype 1–5). */
  lineScale: number;
  linetype: number;
}

export const DEFAULT_STYLE: ShapeStyle = { tone: 'texture', hatchStyle: 1, ink: 0, lineScale: 1, linetype: 1 };

export interface Illustration {
  readonly width: number;
  readonly height: number;
  /** Tone strokes as closed outlines: vertices x y, stroke s owns [start[s], start[s+1]) (see PenScratch for how long they hold). */
  strokeCount: number;
  points: Float64Array;
  start: Uint32Array;
  /** Per stroke: the region it textures (regionAt) and its ink. */
  strokeRegion: Int32Array;
  strokeInk: Uint32Array;
  /** Regions too dark for strokes, filled solid: region index (regionAt) and ink. */
  solid: { region: number; ink: number }[];
  /** Outline pieces: x1 y1 x2 y2, width px, X3D linetype, ink. */
  outlineCount: number;
  outlines: Float64Array;
  outlineWidth: Float32Array;
  outlineType: Uint8Array;
  outlineInk: Uint32Array;
  /** Per region (regionAt): the tone its strokes aim at (0–1), or −1 for a fixed pattern. */
  target: Float64Array;
}

/** What the pen reads of the scene and the frame. */
export interface Context {
  scene: SceneState;
  meshOf: (id: number) => Mesh | null;
  styleOf: (s: ShapeInstance) => ShapeStyle;
  view: View;
  draft: boolean;
}

/** Largest ink coverage one layer takes before the next layer starts. */
const LAYER_COVERAGE = 0.4;
/** Darker than this, a region is filled solid. */
const SOLID_TONE = 0.97;
/** Object-space period of a layer's lines (unit meshes span −1…1), and screen period of hatch styles, px. */
const OBJECT_PERIOD = 0.5, SCREEN_PERIOD = 64;
/** Spacing of the points along a stroke that carry its waviness and pressure, px (the noise's wavelength is 24 px). */
const SAMPLE_PX = 6;
/**
 * Farthest a stroke's outline may reach from its path (waviness and half
 * the width), px: under a pixel past its face at the default nib. A nib
 * wider than that reaches as far as it needs, so it still lays its ink.
 */
const MAX_REACH = 0.95;
/** Thinnest half-width a stroke is drawn with, px (waviness never turns a stroke inside out). */
const MIN_HALF = 0.05;
/** Faces are hatched in screen pieces this size, px, each with its own line density. */
const TILE_PX = 64;
/** How far past the picture's edge a face is hatched, px (strokes are clipped to the region there). */
const GUARD_PX = 2;
/** Bits of a line's index at the finest level it is seeded by (J at most this). */
const SEED_BITS = 20;
/** How far a face's line widths may be scaled to make its ink its coverage. */
const WIDTH_FIT = [0.5, 2] as const;
/** Numbers per segment in Pen.seg. */
const SEG = 15;
/** Where a layer's lines start within the period (a fraction far from simple ones: 1/π). */
const LATTICE_OFFSET = 0.3183098861837907;
/** Most lines one layer may put on one face. */
const MAX_LINES = 4096;
/** Fixed spacing of FillProperties patterns without tone (filled FALSE), px. */
const PATTERN_SPACING = 8;
/** Shared edges are outlined where the tones either side differ by less than this. */
export const TONE_DISTINCT = 0.12;
/** Faces meeting at more than this angle make a crease. */
export const CREASE_COS = Math.cos(Math.PI / 6);
/** Surface-texture directions in object space, in the order layers take them; a face skips those nearly along its normal. */
const AXES = [[0, 1, 0], [1, 0, 0], [0, 0, 1], [Math.SQRT1_2, Math.SQRT1_2, 0], [0, Math.SQRT1_2, Math.SQRT1_2], [Math.SQRT1_2, 0, Math.SQRT1_2]] as const;
const AXIS_MAX_COS = 0.97;
/** Screen directions (gradient of h) per X3D hatchStyle: 1 horizontal lines, 2 vertical, 3 positive slope, 4 negative, 5 and 6 crossed. */
const S = Math.SQRT1_2;
const HATCH_DIRS: Record<number, readonly (readonly [number, number])[]> = {
  1: [[0, 1]], 2: [[1, 0]], 3: [[S, S]], 4: [[S, -S]], 5: [[0, 1], [1, 0]], 6: [[S, S], [S, -S]], 7: [[S, S]],
};

/** The region of a stroke or solid fill: the map's regions are numbered first, then its overlays. */
export function regionAt(map: RegionMap, i: number): Region {
  return i < map.regions.length ? map.regions[i]! : map.overlays[i - map.regions.length]!;
}

/** Stroke buffers kept from frame to frame (one per Renderer): a steady stream of frames reuses them. */
export class PenScratch {
  points = new Float64Array(65536);
  start = new Uint32Array(4097);
  region = new Int32Array(4096);
  ink = new Uint32Array(4096);
}

/**
 * The tone strokes of the map (the outlines are outlines.ts's). The stroke
 * arrays are the scratch's: they hold until the next strokes() with the
 * same scratch.
 */
export function strokes(map: RegionMap, ctx: Context, o: PenOptions, scratch: PenScratch): Illustration {
  const nib = (o.nib ?? DEFAULT_PEN.nib) * (ctx.draft ? 2 : 1);
  const pen = new Pen(map, ctx, nib, ctx.draft ? 0 : (o.waviness ?? DEFAULT_PEN.waviness), ctx.draft ? 0 : (o.pressure ?? DEFAULT_PEN.pressure), o.seed ?? DEFAULT_PEN.seed, scratch);
  map.regions.forEach((rg, i) => pen.region(rg, i, o.ink ?? DEFAULT_PEN.ink));
  // see-through surfaces lie over the partition, with their own tone
  map.overlays.forEach((rg, i) => pen.region(rg, map.regions.length + i, o.ink ?? DEFAULT_PEN.ink));
  return pen.out;
}

class Pen {
  readonly out: Illustration;
  private pts: Float64Array;
  private starts: Uint32Array;
  private regs: Int32Array;
  private inks: Uint32Array;
  private nPts = 0;
  /** Clipped face corners: X Y W (homogeneous screen) and object x y z, 6 per corner. */
  private poly = new Float64Array(6 * 64);
  private tmp = new Float64Array(6 * 64);
  private readonly matrix = mat4.create();
  private matrixShape = -1;
  /** Object units per screen px at the shape, rounded to a power of two (the noise scale). */
  private noiseScale = 1;
  /** Where the line being drawn crosses the piece's edges: 6 numbers per crossing (as a corner). */
  private cross = new Float64Array(6 * 16);
  /** A layer's segments across the piece: corner A, corner B, width, seed, length on screen (SEG numbers each). */
  private seg = new Float64Array(SEG * 64);
  private segCount = 0;
  /** Scratch: parameters where a segment crosses its region's edges. */
  private readonly ts: number[] = [];
  /** The piece of the face being hatched, and scratch for clipping it. */
  private piece = new Float64Array(6 * 64);
  /** Farthest a stroke's outline reaches from its path, px. */
  private readonly reach: number;

  constructor(map: RegionMap, private readonly ctx: Context, private readonly nib: number,
    private readonly wave: number, private readonly pressure: number, private readonly seed: number, private readonly scratch: PenScratch) {
    this.reach = Math.max(MAX_REACH, nib / 2 * (1 + pressure) + wave);
    this.pts = scratch.points;
    this.starts = scratch.start;
    this.regs = scratch.region;
    this.inks = scratch.ink;
    this.out = {
      width: map.width, height: map.height, strokeCount: 0, points: this.pts, start: this.starts, strokeRegion: this.regs,
      strokeInk: this.inks, solid: [], outlineCount: 0, outlines: new Float64Array(0), outlineWidth: new Float32Array(0),
      outlineType: new Uint8Array(0), outlineInk: new Uint32Array(0), target: new Float64Array(map.regions.length + map.overlays.length),
    };
  }

  region(rg: Region, index: number, defaultInk: number): void {
    const s = this.ctx.scene.shapes[rg.shape]!, mesh = this.ctx.meshOf(rg.shape);
    const style = this.ctx.styleOf(s);
    if (!mesh || style.tone === 'none') return;
    const ink = style.tone === 'texture' ? defaultInk : style.ink;
    const n = this.facePolygon(s, mesh, rg.face);
    if (n < 3) return;
    const tone = style.tone === 'pattern' ? -1 : rg.tone;
    this.out.target[index] = tone;
    if (tone >= SOLID_TONE) {
      this.out.solid.push({ region: index, ink });
      return;
    }
    if (tone >= 0 && tone < 0.01) return;
    // layers and their coverages, in priority order: a screen hatch style's
    // directions, or the object axes that do not run along the face's normal
    const dirs = style.tone === 'texture' ? null : HATCH_DIRS[style.hatchStyle] ?? HATCH_DIRS[1]!;
    const axes = dirs ? [] : usableAxes(mesh, rg.face);
    const layers = dirs ? dirs.length : axes.length;
    if (layers === 0) return;
    const cover = coverages(tone < 0 ? 0 : tone, layers, dirs !== null);
    // The face is hatched in pieces of at most TILE_PX on screen, each with
    // the line density of its own foreshortening: a floor running away from
    // the camera needs denser lines near the horizon than at its feet.
    // Pieces end a little past the picture, where the region ends too.
    const w = this.ctx.view.width, h = this.ctx.view.height;
    const box = screenBox(this.poly, n);
    const x0 = Math.max(box[0], -GUARD_PX), y0 = Math.max(box[1], -GUARD_PX);
    const x1 = Math.min(box[2], w + GUARD_PX), y1 = Math.min(box[3], h + GUARD_PX);
    if (!(x1 > x0 && y1 > y0)) return;
    const tx = Math.max(1, Math.ceil((x1 - x0) / TILE_PX)), ty = Math.max(1, Math.ceil((y1 - y0) / TILE_PX));
    const cut = tx > 1 || ty > 1 || box[0] < x0 || box[1] < y0 || box[2] > x1 || box[3] > y1;
    for (let i = 0; i < tx; i++) {
      for (let j = 0; j < ty; j++) {
        const m = cut ? this.tile(n, x0 + (x1 - x0) * i / tx, y0 + (y1 - y0) * j / ty, x0 + (x1 - x0) * (i + 1) / tx, y0 + (y1 - y0) * (j + 1) / ty)
          : this.copyPiece(n);
        if (m < 3) continue;
        for (let k = 0; k < layers; k++) {
          const c = tone < 0 ? this.nib / PATTERN_SPACING : cover[k]!;
          if (!(c > 0)) break;
          const a = dirs ? dirs[k]! : AXES[axes[k]!]!;
          const gx = a[0], gy = a[1], gz = dirs ? 0 : (a as readonly number[])[2]!, screen = dirs !== null;
          this.layer(m, rg, index, k, gx, gy, gz, screen, c, ink, tone < 0 ? PATTERN_SPACING : 0);
        }
      }
    }
  }

  /** The face polygon (this.poly, n corners) as the piece to hatch. */
  private copyPiece(n: number): number {
    this.piece = room(this.piece, this.poly.length);
    this.piece.set(this.poly.subarray(0, n * 6));
    return n;
  }

  /** The part of the face polygon inside the screen box, into this.piece; returns its corners. */
  private tile(n: number, x0: number, y0: number, x1: number, y1: number): number {
    const need = (n + 4) * 6;
    this.piece = room(this.piece, need);
    this.tmp = room(this.tmp, need);
    // X ≥ x0·W, X ≤ x1·W, Y ≥ y0·W, Y ≤ y1·W: planes in homogeneous screen space, where every attribute is linear
    let m = clipInto(this.poly, n, this.piece, 1, 0, -x0);
    m = clipInto(this.piece, m, this.tmp, -1, 0, x1);
    m = clipInto(this.tmp, m, this.piece, 0, 1, -y0);
    m = clipInto(this.piece, m, this.tmp, 0, -1, y1);
    this.piece.set(this.tmp.subarray(0, m * 6));
    return m;
  }

  /**
   * The face's corners clipped to W ≥ near, into this.poly; returns how
   * many. Each corner keeps its homogeneous screen position and its object
   * position, both linear along the face, so any point between can be
   * found exactly.
   */
  private facePolygon(s: ShapeInstance, mesh: Mesh, face: number): number {
    const view = this.ctx.view;
    if (this.matrixShape !== s.id) {
      mat4.multiply(this.matrix, view.viewProjection, s.object);
      this.matrixShape = s.id;
      const b = s.bounds, vp = view.viewProjection;
      const w = vp[3]! * b[0]! + vp[7]! * b[1]! + vp[11]! * b[2]! + vp[15]!;
      const pxPerUnit = view.focal * mat4.maxScale(s.object) / Math.max(w, view.near);
      this.noiseScale = 2 ** Math.round(Math.log2(Math.max(pxPerUnit, 1e-9) / 24));
    }
    const m = this.matrix, first = mesh.faceStart[face]!, last = mesh.faceStart[face + 1]!;
    let n = last - first;
    if (this.poly.length < n * 12) {
      this.poly = new Float64Array(n * 12);
      this.tmp = new Float64Array(n * 12);
    }
    const poly = this.poly, pos = mesh.positions;
    let behind = 0;
    for (let c = 0; c < n; c++) {
      const v = mesh.indices[first + c]! * 3, x = pos[v]!, y = pos[v + 1]!, z = pos[v + 2]!, o = c * 6;
      mat4.clipInto(poly, o, m, x, y, z);
      poly[o + 3] = x; poly[o + 4] = y; poly[o + 5] = z;
      if (poly[o + 2]! < view.near) behind++;
    }
    if (behind === 0) return n;
    if (behind === n) return 0;
    // Sutherland–Hodgman against W = near
    const t = this.tmp, near = view.near;
    let k = 0;
    for (let c = 0; c < n; c++) {
      const a = c * 6, b = ((c + 1) % n) * 6;
      const wa = poly[a + 2]! - near, wb = poly[b + 2]! - near;
      if (wa >= 0) { for (let j = 0; j < 6; j++) t[k * 6 + j] = poly[a + j]!; k++; }
      if ((wa >= 0) !== (wb >= 0)) {
        const u = wa / (wa - wb);
        for (let j = 0; j < 6; j++) t[k * 6 + j] = poly[a + j]! + (poly[b + j]! - poly[a + j]!) * u;
        k++;
      }
    }
    poly.set(t.subarray(0, k * 6));
    n = k;
    return n;
  }

  /** One hatching layer over the piece of the face in this.piece (n corners). */
  private layer(n: number, rg: Region, index: number, k: number, gx: number, gy: number, gz: number, screen: boolean,
    coverage: number, ink: number, fixedSpacing: number): void {
    const poly = this.piece;
    const h = (c: number): number => {
      const o = c * 6;
      return screen ? gx * poly[o]! / poly[o + 2]! + gy * poly[o + 1]! / poly[o + 2]!
        : gx * poly[o + 3]! + gy * poly[o + 4]! + gz * poly[o + 5]!;
    };
    let hmin = Infinity, hmax = -Infinity;
    for (let c = 0; c < n; c++) {
      const v = h(c);
      if (v < hmin) hmin = v;
      if (v > hmax) hmax = v;
    }
    if (!(hmax > hmin)) return;
    // h-units per px across the face (1 for screen hatching): least-squares plane through the projected corners
    const grad = screen ? 1 : screenGradient(poly, n, h);
    if (!(grad > 0)) return;
    const period = screen ? SCREEN_PERIOD : OBJECT_PERIOD;
    // lines per px wanted, then per period
    const perPx = fixedSpacing > 0 ? 1 / fixedSpacing : coverage / this.nib;
    const m = perPx / grad * period;
    if (!(m > 0.02)) return;
    const J = Math.max(0, Math.ceil(Math.log2(Math.max(1, m)))), levels = 2 ** J, step = period / levels;
    if (J > SEED_BITS) return;
    // the lattice is shifted off round numbers: a box's edges and a cylinder's
    // facets sit at multiples of simple fractions, and a line on a face's edge
    // would fall to neither face (or to both)
    const offset = LATTICE_OFFSET * period;
    const j0 = Math.ceil((hmin - offset) / step), j1 = Math.floor((hmax - offset) / step);
    if (j1 - j0 > MAX_LINES) return;
    const lineSeed = (this.seed * 0x9e3779b1 + k * 0x85ebca77) | 0;
    this.segCount = 0;
    for (let j = j0; j <= j1; j++) {
      const rank = bitReverse(((j % levels) + levels) % levels, J);
      const width = Math.min(1, m - rank);
      if (width < 0.03) continue;
      // seeded by the line's index at the finest level, so it keeps its waviness as lines are added between
      this.line(n, h, offset + j * step, width, lineSeed + Math.imul((j * 2 ** (SEED_BITS - J)) | 0, 0x27d4eb2f), screen);
    }
    // The lines a face happens to hold are a sample of the layer: a narrow
    // face may hold one line where 1.7 are due. Their widths are scaled so
    // the face's ink is its coverage, within limits that keep the nib's look.
    let scale = 1;
    if (fixedSpacing === 0) {
      let ink0 = 0;
      for (let g = 0; g < this.segCount; g++) ink0 += this.seg[g * SEG + 14]! * this.seg[g * SEG + 12]! * this.nib;
      const area = screenArea(this.piece, n);
      if (ink0 > 0 && area > 0) scale = Math.max(WIDTH_FIT[0], Math.min(WIDTH_FIT[1], coverage * area / ink0));
    }
    const seg = this.seg;
    for (let g = 0; g < this.segCount; g++) {
      const o = g * SEG, width = seg[o + 12]! * scale, seed = seg[o + 13]!;
      if (rg.whole) this.stroke(o, o + 6, 0, 1, index, width, ink, seed);
      else this.clipped(o, o + 6, rg, index, width, ink, seed);
    }
  }

  /** The segments of the line h = value across the piece, into this.seg. */
  private line(n: number, h: (c: number) => number, value: number, width: number, lineSeed: number, screen: boolean): void {
    const poly = this.piece;
    this.cross = room(this.cross, n * 6);
    const cross = this.cross;
    let count = 0;
    for (let c = 0; c < n; c++) {
      const ha = h(c), hb = h((c + 1) % n);
      if ((ha <= value) === (hb <= value)) continue;
      // an object-space h is linear in homogeneous coordinates along the edge;
      // a screen-space h is linear on the screen, which is another fraction of the edge under perspective
      const a = c * 6, b = ((c + 1) % n) * 6, f = (value - ha) / (hb - ha);
      const u = screen ? toObject(f, poly[a + 2]!, poly[b + 2]!) : f;
      for (let j = 0; j < 6; j++) cross[count * 6 + j] = poly[a + j]! + (poly[b + j]! - poly[a + j]!) * u;
      count++;
    }
    if (count < 2) return;
    let order: number[] | null = null;
    if (count > 2) {
      // a face that is not convex: the crossings in order along the line (rare, so this may allocate)
      const x0 = cross[0]! / cross[2]!, y0 = cross[1]! / cross[2]!, dx = cross[6]! / cross[8]! - x0, dy = cross[7]! / cross[8]! - y0;
      const along = (i: number): number => (cross[i * 6]! / cross[i * 6 + 2]! - x0) * dx + (cross[i * 6 + 1]! / cross[i * 6 + 2]! - y0) * dy;
      order = Array.from({ length: count }, (_, i) => i).sort((p, q) => along(p) - along(q));
    }
    for (let i = 0; i + 1 < count; i += 2) {
      const A = (order ? order[i]! : i) * 6, B = (order ? order[i + 1]! : i + 1) * 6;
      this.seg = grow(this.seg, (this.segCount + 1) * SEG);
      const o = this.segCount++ * SEG, seg = this.seg;
      for (let j = 0; j < 6; j++) {
        seg[o + j] = cross[A + j]!;
        seg[o + 6 + j] = cross[B + j]!;
      }
      seg[o + 12] = width;
      seg[o + 13] = lineSeed;
      seg[o + 14] = Math.hypot(cross[A]! / cross[A + 2]! - cross[B]! / cross[B + 2]!, cross[A + 1]! / cross[A + 2]! - cross[B + 1]! / cross[B + 2]!);
    }
  }

  /** Parts of the segment A–B inside the region, as parameters along it in 3D. */
  private clipped(A: number, B: number, rg: Region, index: number, width: number, ink: number, lineSeed: number): void {
    const seg = this.seg;
    const ax = seg[A]! / seg[A + 2]!, ay = seg[A + 1]! / seg[A + 2]!, bx = seg[B]! / seg[B + 2]!, by = seg[B + 1]! / seg[B + 2]!;
    const ts = this.ts;
    ts.length = 0;
    ts.push(0, 1);
    const X = ax * SCALE, Y = ay * SCALE, DX = (bx - ax) * SCALE, DY = (by - ay) * SCALE;
    for (const ring of rg.rings) {
      for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
        const p = ring[j]!, q = ring[i]!;
        const ex = q.x - p.x, ey = q.y - p.y;
        const den = DX * ey - DY * ex;
        if (den === 0) continue;
        const t = ((p.x - X) * ey - (p.y - Y) * ex) / den;
        const u = ((p.x - X) * DY - (p.y - Y) * DX) / den;
        if (t > 0 && t < 1 && u >= 0 && u <= 1) ts.push(t);
      }
    }
    ts.sort((a, b) => a - b);
    for (let i = 0; i + 1 < ts.length; i++) {
      const s0 = ts[i]!, s1 = ts[i + 1]!;
      if (s1 - s0 < 1e-6) continue;
      const sm = (s0 + s1) / 2;
      if (!insideRings(rg.rings, X + DX * sm, Y + DY * sm)) continue;
      // screen parameter → 3D parameter (perspective: 1/W is linear on screen)
      this.stroke(A, B, toObject(s0, seg[A + 2]!, seg[B + 2]!), toObject(s1, seg[A + 2]!, seg[B + 2]!), index, width, ink, lineSeed);
    }
  }

  /** Appends the stroke from A + t0·(B − A) to A + t1·(B − A) (t along the 3D segment) as a closed outline. */
  private stroke(A: number, B: number, t0: number, t1: number, index: number, width: number, ink: number, lineSeed: number): void {
    const g = this.seg;
    const p0x = lerpScreen(g, A, B, t0, 0), p0y = lerpScreen(g, A, B, t0, 1), p1x = lerpScreen(g, A, B, t1, 0), p1y = lerpScreen(g, A, B, t1, 1);
    const len = Math.hypot(p1x - p0x, p1y - p0y);
    if (len < 0.05) return;
    const nx = -(p1y - p0y) / len, ny = (p1x - p0x) / len;
    const samples = this.wave === 0 && this.pressure === 0 ? 1 : Math.max(1, Math.ceil(len / SAMPLE_PX));
    const need = (this.nPts + (samples + 1) * 2) * 2;
    if (need > this.pts.length) this.grow(need);
    const s = this.out.strokeCount;
    if (s + 2 > this.starts.length) this.growStrokes(s + 2);
    const pts = this.pts, half = this.nib * width / 2, f = this.noiseScale;
    let o = this.nPts * 2;
    // left side forwards, then right side back
    const base = o;
    const total = samples + 1;
    for (let i = 0; i <= samples; i++) {
      const t = t0 + (t1 - t0) * i / samples;
      const W = g[A + 2]! + (g[B + 2]! - g[A + 2]!) * t;
      const x = (g[A]! + (g[B]! - g[A]!) * t) / W, y = (g[A + 1]! + (g[B + 1]! - g[A + 1]!) * t) / W;
      const ox = g[A + 3]! + (g[B + 3]! - g[A + 3]!) * t, oy = g[A + 4]! + (g[B + 4]! - g[A + 4]!) * t, oz = g[A + 5]! + (g[B + 5]! - g[A + 5]!) * t;
      const wv = this.wave === 0 ? 0 : this.wave * (2 * valueNoise(ox * f, oy * f, oz * f, lineSeed) - 1);
      const pr = this.pressure === 0 ? 1 : 1 + this.pressure * (2 * valueNoise(ox * f * 0.5, oy * f * 0.5, oz * f * 0.5, lineSeed ^ 0x5bd1e995) - 1);
      // the outline stays within `reach` of the path, which lies on the face
      const hw = Math.max(MIN_HALF, Math.min(half * pr, this.reach - Math.abs(wv))), cx = x + nx * wv, cy = y + ny * wv;
      pts[base + i * 2] = cx + nx * hw;
      pts[base + i * 2 + 1] = cy + ny * hw;
      pts[base + (2 * total - 1 - i) * 2] = cx - nx * hw;
      pts[base + (2 * total - 1 - i) * 2 + 1] = cy - ny * hw;
    }
    o += total * 4;
    this.nPts = o / 2;
    this.regs[s] = index;
    this.inks[s] = ink;
    this.starts[s + 1] = this.nPts;
    this.out.strokeCount = s + 1;
  }

  private grow(need: number): void {
    let n = this.pts.length;
    while (n < need) n *= 2;
    const p = new Float64Array(n);
    p.set(this.pts);
    this.pts = this.out.points = this.scratch.points = p;
  }

  private growStrokes(need: number): void {
    let n = this.starts.length;
    while (n < need) n *= 2;
    const st = new Uint32Array(n); st.set(this.starts); this.starts = this.out.start = this.scratch.start = st;
    const r = new Int32Array(n); r.set(this.regs); this.regs = this.out.strokeRegion = this.scratch.region = r;
    const k = new Uint32Array(n); k.set(this.inks); this.inks = this.out.strokeInk = this.scratch.ink = k;
  }
}

/** Indices into AXES of the directions a face can be hatched along (not nearly along its normal). */
function usableAxes(mesh: Mesh, face: number): number[] {
  const fp = mesh.facePlanes, q = face * 4, out: number[] = [];
  AXES.forEach((a, i) => {
    if (Math.abs(a[0] * fp[q]! + a[1] * fp[q + 1]! + a[2] * fp[q + 2]!) < AXIS_MAX_COS) out.push(i);
  });
  return out;
}

/**
 * Each layer's ink coverage for a tone, in priority order: a layer fills
 * up to LAYER_COVERAGE before the next begins (the union of crossing layers
 * covers 1 − Π(1 − cₖ)); if all layers at that cover are not dark enough,
 * they share the tone equally. A single-direction hatch style has one layer
 * and takes the whole tone.
 */
export function coverages(tone: number, layers: number, style: boolean): number[] {
  const out: number[] = [];
  if (layers === 1) return [Math.min(style ? 0.9 : LAYER_COVERAGE, tone)];
  let light = 1 - tone; // paper left showing
  let paper = 1;
  for (let k = 0; k < layers; k++) {
    if (paper <= light + 1e-12) break;
    // coverage c with paper·(1 − c) = light, at most LAYER_COVERAGE
    const c = Math.min(LAYER_COVERAGE, 1 - light / paper);
    out.push(c);
    paper *= 1 - c;
  }
  if (paper > light + 1e-9) {
    const c = 1 - Math.pow(1 - tone, 1 / layers);
    return Array.from({ length: layers }, () => c);
  }
  return out;
}

/** |∇h| in h-units per px over the face: least squares of h against the projected corners. */
function screenGradient(poly: Float64Array, n: number, h: (c: number) => number): number {
  let mx = 0, my = 0, mh = 0;
  const xs: number[] = [], ys: number[] = [], hs: number[] = [];
  for (let c = 0; c < n; c++) {
    const x = poly[c * 6]! / poly[c * 6 + 2]!, y = poly[c * 6 + 1]! / poly[c * 6 + 2]!, v = h(c);
    xs.push(x); ys.push(y); hs.push(v);
    mx += x; my += y; mh += v;
  }
  mx /= n; my /= n; mh /= n;
  let sxx = 0, sxy = 0, syy = 0, sxh = 0, syh = 0;
  for (let c = 0; c < n; c++) {
    const x = xs[c]! - mx, y = ys[c]! - my, v = hs[c]! - mh;
    sxx += x * x; sxy += x * y; syy += y * y; sxh += x * v; syh += y * v;
  }
  const det = sxx * syy - sxy * sxy;
  if (!(Math.abs(det) > 1e-12)) return 0;
  const a = (sxh * syy - syh * sxy) / det, b = (syh * sxx - sxh * sxy) / det;
  return Math.hypot(a, b);
}

/** The part of polygon src (n corners, 6 numbers each) where a·X + b·Y + c·W ≥ 0, into dst; returns its corners. */
function clipInto(src: Float64Array, n: number, dst: Float64Array, a: number, b: number, c: number): number {
  let k = 0;
  for (let i = 0; i < n; i++) {
    const p = i * 6, q = ((i + 1) % n) * 6;
    const dp = a * src[p]! + b * src[p + 1]! + c * src[p + 2]!, dq = a * src[q]! + b * src[q + 1]! + c * src[q + 2]!;
    if (dp >= 0) { for (let j = 0; j < 6; j++) dst[k * 6 + j] = src[p + j]!; k++; }
    if ((dp >= 0) !== (dq >= 0)) {
      const u = dp / (dp - dq);
      for (let j = 0; j < 6; j++) dst[k * 6 + j] = src[p + j]! + (src[q + j]! - src[p + j]!) * u;
      k++;
    }
  }
  return k;
}

/** Screen bounding box of a polygon: min x, min y, max x, max y. */
function screenBox(poly: Float64Array, n: number): [number, number, number, number] {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let c = 0; c < n; c++) {
    const x = poly[c * 6]! / poly[c * 6 + 2]!, y = poly[c * 6 + 1]! / poly[c * 6 + 2]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  return [x0, y0, x1, y1];
}

/** The face's area on screen, px² (shoelace over the projected corners). */
function screenArea(poly: Float64Array, n: number): number {
  let a = 0;
  for (let c = 0, p = n - 1; c < n; p = c++) {
    a += poly[p * 6]! / poly[p * 6 + 2]! * (poly[c * 6 + 1]! / poly[c * 6 + 2]!) - poly[c * 6]! / poly[c * 6 + 2]! * (poly[p * 6 + 1]! / poly[p * 6 + 2]!);
  }
  return Math.abs(a) / 2;
}

/** Screen x (axis 0) or y (1) of the point t of the way from the corner at g[A] to the one at g[B]. */
function lerpScreen(g: Float64Array, A: number, B: number, t: number, axis: number): number {
  return (g[A + axis]! + (g[B + axis]! - g[A + axis]!) * t) / (g[A + 2]! + (g[B + 2]! - g[A + 2]!) * t);
}

/** Screen parameter s along A–B → the 3D parameter of the same point (W at the ends wa, wb). */
function toObject(s: number, wa: number, wb: number): number {
  return s * wa / (s * wa + (1 - s) * wb);
}
