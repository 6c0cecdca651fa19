/**
 * Gouraud pieces: a polygon filled with an affine colour field (gouraud.ts)
 * as SVG linear gradients. A gradient varies along one direction only, so a
 * field one gradient cannot follow within the tolerance (a highlight, two
 * lights of different colours) is cut across into strips, each with its
 * own gradient; and a polygon whose vertex colours no single field fits is
 * drawn as the triangles of its fan, each with the exact field through its
 * own three vertices (an affine field on a screen triangle is exactly a
 * two-stop linearGradient in user space: triangleField).
 *
 * The polygons are screen records (pipeline/record.ts); a cut point's seam
 * values come from cutScreenPoint, and a finished piece goes to the
 * caller's PieceSink, which writes it.
 */

import * as record from '../pipeline/record.js';
import { cutScreenPoint } from '../pipeline/record.js';
import { FIELD, GRADIENT, fieldAt, gradientOf, packRgb } from './gouraud.js';

// The record slots (pipeline/record.ts) as this module's own constants: the
// hot loops read them as constants, where an imported binding is loaded anew
// at every use, which a Gouraud frame feels (node bench/builds.mjs shows it).
const { PV, SX, SY, S_IN_X, S_IN_Y, S_OUT_X, S_OUT_Y, S_TAG } = record;

/** Most strips a polygon is cut into so that one gradient per strip is close enough, and the narrowest (px). */
const MAX_STRIPS = 128;
const MIN_STRIP = 1;
/**
 * Polygon buffers: the one being cut, the strip cut off, the rest, a fan's
 * polygon, one spare; and the face a piece is part of, with its strip and
 * rest (REF on).
 */
const PIECES = 8, SPARE = 4, REF = 5;

/** Where the finished pieces go. */
export interface PieceSink {
  /**
   * One piece (m vertices in buf) in colour 0xRRGGBB; `gradient` when it
   * varies: x1 y1 x2 y2 of the gradient line, the end colours (rgb at 4 and 7).
   */
  piece(buf: Float64Array, m: number, color: number, gradient: Float64Array | null): void;
}

export class Strips {
  /** Largest colour error a piece may leave, 0–1; the overlap the edges between pieces get. */
  tolerance = 1.5 / 255;
  inner = 0;
  /** The field being drawn, its gradient over the current piece, the direction across, a colour. */
  readonly field = new Float64Array(FIELD);
  readonly gradient = new Float64Array(GRADIENT);
  private readonly across = new Float64Array(3);
  private readonly rgb = new Float64Array(3);
  /**
   * The face the field comes from: its screen vertices and their colours,
   * `sourceCount` of them; and the polygon being drawn, in pieces[0].
   */
  sourceXY = new Float64Array(2 * 64);
  sourceRGB = new Float64Array(3 * 64);
  sourceCount = 0;
  pieces: Float64Array[] = [];
  private size = 0;

  /** Room for polygons of `most` vertices. */
  reserve(most: number): void {
    if (this.size >= most) return;
    this.size = most * 2;
    this.pieces = Array.from({ length: PIECES }, () => new Float64Array(PV * this.size));
    this.sourceXY = new Float64Array(2 * this.size);
    this.sourceRGB = new Float64Array(3 * this.size);
  }

  /**
   * The polygon in pieces[0] as the triangles (0, k, k + 1), each with the
   * field through its own vertex colours (the source). Returns how many
   * pieces it made beyond one.
   */
  fan(n: number, sink: PieceSink): number {
    const rgb = this.sourceRGB;
    // keep the polygon and its colours: shade() overwrites pieces[0]
    const keep = this.pieces[SPARE]!;
    keep.set(this.pieces[0]!.subarray(0, n * PV));
    let extra = n - 3;
    for (let k = 1; k < n - 1; k++) {
      const tri = this.pieces[0]!;
      for (let j = 0; j < 3; j++) {
        const v = j === 0 ? 0 : k + j - 1;
        tri[j * PV + SX] = keep[v * PV + SX]!;
        tri[j * PV + SY] = keep[v * PV + SY]!;
        for (let c = 3; c < PV; c++) tri[j * PV + c] = keep[v * PV + c]!;
      }
      // wedge points belong to the polygon's own edges, not to the diagonals
      if (k !== n - 2) tri[S_IN_X] = tri[S_IN_Y] = NaN; // into vertex 0 from k + 1
      if (k !== 1) tri[S_OUT_X] = tri[S_OUT_Y] = NaN; // out of vertex 0 to k
      if (k !== 1) tri[PV + S_IN_X] = tri[PV + S_IN_Y] = NaN; // into k from 0
      if (k !== n - 2) tri[2 * PV + S_OUT_X] = tri[2 * PV + S_OUT_Y] = NaN; // out of k + 1 to 0
      // edge tags: 0→k is the polygon's edge 0 only for the first triangle, k+1→0 its last edge only for the last
      tri[S_TAG] = k === 1 ? keep[S_TAG]! : this.inner;
      tri[PV + S_TAG] = keep[k * PV + S_TAG]!;
      tri[2 * PV + S_TAG] = k === n - 2 ? keep[(n - 1) * PV + S_TAG]! : this.inner;
      triangleField(this.field, keep, PV, rgb, k);
      extra += this.shade(3, sink);
    }
    return extra;
  }

  /**
   * A piece of a face (pieces[0], n vertices) whose face no one field fits —
   * a fragment, or a face cut at the picture's edge: cut along the face's
   * fan diagonals (screen lines from its source vertex 0 to vertex k), each
   * part shaded with the exact field of its fan triangle, so it matches the
   * face drawn whole. Returns how many pieces it made beyond one.
   */
  fanCut(n: number, sink: PieceSink): number {
    const xy = this.sourceXY, rgb = this.sourceRGB, m = this.sourceCount;
    let rest = this.pieces[3]!, spare = this.pieces[4]!, m2 = n, extra = -1; // the face itself is one of them
    rest.set(this.pieces[0]!.subarray(0, n * PV));
    for (let k = 1; k <= m - 2; k++) {
      const piece = this.pieces[0]!;
      let np: number;
      if (k < m - 2) {
        // the diagonal from vertex 0 to vertex k + 1, oriented so vertex k is on the kept side
        const x0 = xy[0]!, y0 = xy[1]!, xj = xy[(k + 1) * 2]!, yj = xy[(k + 1) * 2 + 1]!;
        let a = -(yj - y0), b = xj - x0, c = a * x0 + b * y0;
        if (a * xy[k * 2]! + b * xy[k * 2 + 1]! - c < 0) { a = -a; b = -b; c = -c; }
        np = cutPolygon(rest, m2, a, b, c, this.inner, piece);
        const nr = cutPolygon(rest, m2, -a, -b, -c, this.inner, spare);
        const old = rest;
        rest = spare; spare = old; m2 = nr;
      } else {
        piece.set(rest.subarray(0, m2 * PV));
        np = m2;
      }
      if (np >= 3) {
        triangleField(this.field, xy, 2, rgb, k);
        extra += this.shade(np, sink, this.refTriangle(k)) + 1;
      }
      if (m2 < 3) break;
    }
    return extra;
  }

  /**
   * The polygon in pieces[0] (n vertices) filled with the field: one
   * gradient when it is close enough; else cut across the gradient into as
   * many strips as the error bound needs (it shrinks with the strips'
   * width), each with its own gradient — at most MAX_STRIPS. Returns how
   * many pieces it made beyond one.
   *
   * `ref` vertices (refFace or refTriangle put them in pieces[REF]): the
   * polygon is part of that face (a fragment, or what the picture's edge
   * leaves of it), and is shaded exactly as the face drawn whole would be
   * there — the face's strips and the face's gradient in each, cut to the
   * polygon — so a cut through a face cannot be seen.
   */
  shade(n: number, sink: PieceSink, ref = 0): number {
    const g = this.gradient, across = this.across, field = this.field;
    let current = this.pieces[0]!, m = n;
    // what the strips and gradients are made from: the face, or the polygon itself
    let face = ref > 0 ? this.pieces[REF]! : current, fm = ref > 0 ? ref : n;
    const error = gradientOf(field, face, fm, PV, g, across);
    let strips = error > this.tolerance ? Math.min(MAX_STRIPS, Math.ceil(error / this.tolerance)) : 1;
    const vx = across[0]!, vy = across[1]!;
    let qmin = Infinity, qmax = -Infinity;
    if (strips > 1) {
      for (let k = 0; k < fm; k++) {
        const q = vx * face[k * PV + SX]! + vy * face[k * PV + SY]!;
        if (q < qmin) qmin = q;
        if (q > qmax) qmax = q;
      }
      // no strip narrower than MIN_STRIP: what one pixel's width leaves out cannot be seen
      strips = Math.max(1, Math.min(strips, Math.floor((qmax - qmin) / MIN_STRIP)));
    }
    if (strips > 1) {
      const step = (qmax - qmin) / strips;
      let piece = this.pieces[1]!, rest = this.pieces[2]!, facePiece = this.pieces[REF + 1]!, faceRest = this.pieces[REF + 2]!;
      for (let k = 1; k < strips; k++) {
        const line = qmin + k * step;
        const np = cutPolygon(current, m, -vx, -vy, -line, this.inner, piece);
        const nr = cutPolygon(current, m, vx, vy, line, this.inner, rest);
        let fp = np;
        if (ref > 0) {
          fp = cutPolygon(face, fm, -vx, -vy, -line, 0, facePiece);
          const fr = cutPolygon(face, fm, vx, vy, line, 0, faceRest);
          const spare = face;
          face = faceRest; fm = fr; faceRest = spare;
        }
        if (np >= 3) {
          gradientOf(field, ref > 0 && fp >= 3 ? facePiece : piece, ref > 0 && fp >= 3 ? fp : np, PV, g, across);
          this.fill(piece, np, sink);
        }
        // the rest becomes the polygon to cut next
        const spare = current;
        current = rest; m = nr; rest = spare;
        if (m < 3) return strips - 1;
      }
      if (ref > 0 && fm >= 3) gradientOf(field, face, fm, PV, g, across);
      else gradientOf(field, current, m, PV, g, across);
    }
    this.fill(current, m, sink);
    return strips - 1;
  }

  /** The face the polygon being shaded is part of, from its source vertices (faceSource), as shade()'s `ref`; returns its vertex count. */
  refFace(): number {
    const out = this.pieces[REF]!, xy = this.sourceXY, m = this.sourceCount;
    for (let k = 0; k < m; k++) { out[k * PV + SX] = xy[k * 2]!; out[k * PV + SY] = xy[k * 2 + 1]!; }
    return m;
  }

  /** Triangle (0, k, k + 1) of the source face's fan as shade()'s `ref`; returns 3. */
  private refTriangle(k: number): number {
    const out = this.pieces[REF]!, xy = this.sourceXY;
    for (let j = 0; j < 3; j++) {
      const v = j === 0 ? 0 : k + j - 1;
      out[j * PV + SX] = xy[v * 2]!; out[j * PV + SY] = xy[v * 2 + 1]!;
    }
    return 3;
  }

  /** One piece with the gradient just found (flat when its ends round to one colour). */
  private fill(buf: Float64Array, m: number, sink: PieceSink): void {
    const g = this.gradient;
    const c1 = packRgb(g, 4), c2 = packRgb(g, 7);
    if (c1 === c2) {
      sink.piece(buf, m, c1, null);
      return;
    }
    fieldAt(this.field, (g[0]! + g[2]!) / 2, (g[1]! + g[3]!) / 2, this.rgb, 0);
    const mid = packRgb(this.rgb, 0);
    // A piece whose ends differ by a step at most in each channel is filled
    // flat in its middle colour, which is then within a step of every point
    // of it: an element and a gradient fewer, within the tolerance.
    if (this.tolerance * 255 >= 1.5 && near(c1, c2)) {
      sink.piece(buf, m, mid, null);
      return;
    }
    sink.piece(buf, m, mid, g);
  }
}

/** Two colours 0xRRGGBB within one step in every channel. */
function near(a: number, b: number): boolean {
  return Math.abs((a >>> 16) - (b >>> 16)) <= 1 && Math.abs(((a >>> 8) & 255) - ((b >>> 8) & 255)) <= 1 && Math.abs((a & 255) - (b & 255)) <= 1;
}

/**
 * The exact field of triangle (0, k, k + 1) of a polygon: screen x y of
 * each vertex `stride` values apart in xy, colours r g b in rgb.
 */
function triangleField(field: Float64Array, xy: Float64Array, stride: number, rgb: Float64Array, k: number): void {
  const x0 = xy[0]!, y0 = xy[1]!, x1 = xy[k * stride]!, y1 = xy[k * stride + 1]!, x2 = xy[(k + 1) * stride]!, y2 = xy[(k + 1) * stride + 1]!;
  const e1x = x1 - x0, e1y = y1 - y0, e2x = x2 - x0, e2y = y2 - y0;
  const d = e1x * e2y - e1y * e2x;
  field[0] = x0; field[1] = y0;
  for (let ch = 0; ch < 3; ch++) {
    const c0 = rgb[ch]!, c1 = rgb[k * 3 + ch]!, c2 = rgb[(k + 1) * 3 + ch]!;
    field[2 + ch] = c0;
    // the field's screen gradient: with e₁ = P₁ − P₀, e₂ = P₂ − P₀ and D = e₁ₓe₂ᵧ − e₁ᵧe₂ₓ,
    // gₓ = ((c₁ − c₀)e₂ᵧ − (c₂ − c₀)e₁ᵧ)/D and gᵧ = ((c₂ − c₀)e₁ₓ − (c₁ − c₀)e₂ₓ)/D
    field[5 + ch] = d !== 0 ? ((c1 - c0) * e2y - (c2 - c0) * e1y) / d : 0;
    field[8 + ch] = d !== 0 ? ((c2 - c0) * e1x - (c1 - c0) * e2x) / d : 0;
  }
}

/**
 * The part of the polygon (screen records) where a·x + b·y ≥ c, into out;
 * the new edge along the line joins the other half, so it gets the overlap
 * `inner`. Returns its vertex count.
 */
function cutPolygon(src: Float64Array, n: number, a: number, b: number, c: number, inner: number, out: Float64Array): number {
  let m = 0;
  let p = (n - 1) * PV;
  let pd = a * src[p + SX]! + b * src[p + SY]! - c;
  for (let i = 0; i < n; i++) {
    const q = i * PV;
    const cd = a * src[q + SX]! + b * src[q + SY]! - c;
    if ((cd >= 0) !== (pd >= 0)) {
      cutScreenPoint(out, m * PV, src, p, q, pd / (pd - cd), cd >= 0, inner);
      m++;
    }
    if (cd >= 0) {
      for (let j = 0; j < PV; j++) out[m * PV + j] = src[q + j]!;
      m++;
    }
    p = q; pd = cd;
  }
  return m;
}
