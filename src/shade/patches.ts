/**
 * Gradient patches: neighbouring faces of a smooth surface drawn with one
 * shared linear gradient. A two-stop linearGradient in user space is exact
 * for any colour field that is affine over the screen and changes along one
 * direction (gouraud.ts); Gouraud shading of a smooth surface is nearly
 * affine over a region of many faces, so instead of a gradient per face
 * (an element and a <linearGradient> each) a patch of faces shares one, and
 * its faces, of one paint, go into one <path> (pipeline/batch.ts).
 *
 * A patch grows greedily over the face adjacency from a seed face, in mesh
 * order, with a field: at first the seed's own (exact through a triangle's
 * three vertex colours, least squares through more), and as the patch
 * doubles, the least-squares field of all its vertices where every one
 * still fits it. A neighbour across an edge where the colour runs on (the
 * same two vertices) joins when every one of its vertex colours is within
 * half the shading tolerance of the field, and the patch stays narrow enough across the field's main
 * direction that one gradient along it leaves out at most the other half
 * (√λ₂ of the field's gradient times half the width across, as for a
 * strip: strips.ts). So every vertex of a patch is drawn within the
 * tolerance of its Gouraud colour, and so is every point, the field and
 * the Gouraud colours being both linear across each triangle. A patch of
 * one face is no patch: the face is shaded as it would be alone.
 *
 * Recomputed each frame from the screen positions and vertex colours the
 * face stage has anyway, in time linear in the faces.
 */

import { directionOf, fieldAt, FIELD, fitField, GRADIENT, packRgb } from './gouraud.js';
import { room } from '../base/buffers.js';
import type { Mesh } from '../geometry/mesh.js';

export class Patches {
  /** Per face slot: its patch this frame, or −1 (shaded alone). */
  of = new Int32Array(256);
  /** Patches so far this frame (the face stage starts them over per frame). */
  count = 0;
  /** Per patch: its gradient (GRADIENT values each, as strips.ts writes them), its mean colour 0xRRGGBB and its frame key. */
  gradient = new Float64Array(GRADIENT * 64);
  color = new Uint32Array(64);
  key = new Int32Array(64);

  private readonly field = new Float64Array(FIELD);
  private readonly rgb = new Float64Array(3);
  private queue = new Int32Array(256);
  private xy = new Float64Array(128);
  private colors = new Float64Array(192);

  /** Forgets this frame's patches. */
  begin(): void {
    this.count = 0;
  }

  /**
   * The patches of a shape's drawn faces (face f at slot base + f; `side`
   * per slot, 1 front, −1 back; back faces only where not `solid`), from
   * its vertices' screen positions (xy, NaN behind the eye) and colours
   * (vrgb: r g b at (2v + back) · 3, as the face stage caches them, filled
   * for every vertex of a drawn face). `tolerance` is the shading
   * tolerance (0–1); `nextKey` numbers each patch for the frame. Only faces
   * within half the picture's larger side of the picture (width × height)
   * join patches, so a gradient's ends stay near the picture (the clipper's
   * guard band reaches a whole side past it).
   */
  grow(
    mesh: Mesh, base: number, side: Int8Array, solid: boolean, xy: Float64Array, vrgb: Float64Array, tolerance: number,
    nextKey: () => number, width: number, height: number,
  ): void {
    const reach = Math.max(width, height) / 2;
    this.x0 = -reach; this.y0 = -reach; this.x1 = width + reach; this.y1 = height + reach;
    const faces = mesh.faceCount, starts = mesh.faceStart, idx = mesh.indices, nb = mesh.neighbors, shared = mesh.sharedEdges;
    this.of = room(this.of, base + faces);
    const of = this.of, field = this.field, half = tolerance / 2;
    of.fill(-1, base, base + faces);
    this.queue = room(this.queue, faces);
    const queue = this.queue;
    for (let f = 0; f < faces; f++) {
      if (of[base + f]! !== -1) continue;
      const s = side[base + f]!;
      if (solid && s < 0) continue;
      const back = s < 0 ? 1 : 0;
      // the seed's field
      const a = starts[f]!, n = starts[f + 1]! - a;
      if (this.xy.length < n * 2) { this.xy = new Float64Array(n * 4); this.colors = new Float64Array(n * 6); }
      let ok = true;
      for (let k = 0; k < n; k++) {
        const v = idx[a + k]!, c = (v * 2 + back) * 3;
        this.xy[k * 2] = xy[v * 2]!; this.xy[k * 2 + 1] = xy[v * 2 + 1]!;
        if (!this.near(xy[v * 2]!, xy[v * 2 + 1]!)) ok = false;
        this.colors[k * 3] = vrgb[c]!; this.colors[k * 3 + 1] = vrgb[c + 1]!; this.colors[k * 3 + 2] = vrgb[c + 2]!;
      }
      if (!ok || fitField(field, this.xy, this.colors, n) > half) continue;
      queue[0] = f;
      if (!this.measure(field, mesh, queue, 1, xy, half)) continue;
      const id = this.count;
      of[base + f] = id;
      this.sums.fill(0);
      this.add(mesh, f, xy, vrgb, back);
      let head = 0, tail = 1, refit = 4;
      while (head < tail) {
        const h = queue[head++]!, ha = starts[h]!, hn = starts[h + 1]! - ha;
        for (let e = 0; e < hn; e++) {
          const g = nb[ha + e]!;
          if (g < 0 || shared[ha + e] !== 1 || of[base + g]! !== -1 || side[base + g] !== s) continue;
          if (!this.fits(field, mesh, g, xy, vrgb, back, half) || !this.widen(mesh, g, xy, half)) continue;
          of[base + g] = id;
          queue[tail++] = g;
          this.add(mesh, g, xy, vrgb, back);
          // now and then the least-squares field of the whole patch, kept if every vertex still fits it:
          // centred on the patch, it lets the patch grow about twice as far as the seed's field would
          if (tail >= refit) {
            refit *= 2;
            if (this.fitSums() && this.fitsAll(this.trial, mesh, queue, tail, xy, vrgb, back, half)
              && this.measure(this.trial, mesh, queue, tail, xy, half)) field.set(this.trial);
            else this.measure(field, mesh, queue, tail, xy, half);
          }
        }
      }
      if (tail === 1) { of[base + f] = -1; continue; }
      // the gradient along the field's direction over the patch, through the middle of its width
      this.reserve(id + 1);
      const out = this.gradient, o = id * GRADIENT, ux = this.ux, uy = this.uy, vx = -uy, vy = ux;
      const ox = field[0]!, oy = field[1]!, qmid = (this.qmin + this.qmax) / 2;
      out[o] = ox + this.pmin * ux + qmid * vx; out[o + 1] = oy + this.pmin * uy + qmid * vy;
      out[o + 2] = ox + this.pmax * ux + qmid * vx; out[o + 3] = oy + this.pmax * uy + qmid * vy;
      fieldAt(field, out[o]!, out[o + 1]!, out, o + 4);
      fieldAt(field, out[o + 2]!, out[o + 3]!, out, o + 7);
      fieldAt(field, (out[o]! + out[o + 2]!) / 2, (out[o + 1]! + out[o + 3]!) / 2, this.rgb, 0);
      this.color[id] = packRgb(this.rgb, 0);
      this.key[id] = nextKey();
      this.count = id + 1;
    }
  }

  // The patch being grown: its extent along the field's direction (u) and across it, and its
  // least-squares sums (n, Σx, Σy, Σxx, Σxy, Σyy, and Σc, Σxc, Σyc per channel).
  private ux = 1;
  private uy = 0;
  private rest = 0;
  private pmin = 0;
  private pmax = 0;
  private qmin = 0;
  private qmax = 0;
  private readonly sums = new Float64Array(15);
  /** Where a patch's vertices may lie on screen. */
  private x0 = 0;
  private y0 = 0;
  private x1 = 0;
  private y1 = 0;

  /** (x, y) is a number within the patches' reach of the picture. */
  private near(x: number, y: number): boolean {
    return x >= this.x0 && x <= this.x1 && y >= this.y0 && y <= this.y1;
  }
  private readonly trial = new Float64Array(FIELD);

  /** The extents of the members' vertices for `field`; false when one gradient along it leaves out more than `half` across them. */
  private measure(field: Float64Array, mesh: Mesh, members: Int32Array, count: number, xy: Float64Array, half: number): boolean {
    const d = directionOf(field);
    this.ux = d.ux; this.uy = d.uy; this.rest = d.rest;
    this.pmin = this.qmin = Infinity;
    this.pmax = this.qmax = -Infinity;
    for (let m = 0; m < count; m++) this.widenBy(mesh, members[m]!, xy, field);
    return this.rest * (this.qmax - this.qmin) / 2 <= half;
  }

  /** Takes face g's vertices into the extents (of this.field) if the patch stays narrow enough; false (and unchanged) if not. */
  private widen(mesh: Mesh, g: number, xy: Float64Array, half: number): boolean {
    const p0 = this.pmin, p1 = this.pmax, q0 = this.qmin, q1 = this.qmax;
    this.widenBy(mesh, g, xy, this.field);
    if (this.rest * (this.qmax - this.qmin) / 2 <= half) return true;
    this.pmin = p0; this.pmax = p1; this.qmin = q0; this.qmax = q1;
    return false;
  }

  private widenBy(mesh: Mesh, g: number, xy: Float64Array, field: Float64Array): void {
    const idx = mesh.indices, ux = this.ux, uy = this.uy, ox = field[0]!, oy = field[1]!;
    for (let k = mesh.faceStart[g]!; k < mesh.faceStart[g + 1]!; k++) {
      const v = idx[k]!, dx = xy[v * 2]! - ox, dy = xy[v * 2 + 1]! - oy;
      const p = ux * dx + uy * dy, q = -uy * dx + ux * dy;
      if (p < this.pmin) this.pmin = p;
      if (p > this.pmax) this.pmax = p;
      if (q < this.qmin) this.qmin = q;
      if (q > this.qmax) this.qmax = q;
    }
  }

  /** Every vertex of face g is on screen and within `half` of the field, channel by channel. */
  private fits(field: Float64Array, mesh: Mesh, g: number, xy: Float64Array, vrgb: Float64Array, back: number, half: number): boolean {
    const idx = mesh.indices, ox = field[0]!, oy = field[1]!;
    for (let k = mesh.faceStart[g]!; k < mesh.faceStart[g + 1]!; k++) {
      const v = idx[k]!, x = xy[v * 2]!, y = xy[v * 2 + 1]!, c = (v * 2 + back) * 3;
      if (!this.near(x, y)) return false;
      const dx = x - ox, dy = y - oy;
      for (let ch = 0; ch < 3; ch++) {
        if (Math.abs(vrgb[c + ch]! - (field[2 + ch]! + field[5 + ch]! * dx + field[8 + ch]! * dy)) > half) return false;
      }
    }
    return true;
  }

  private fitsAll(
    field: Float64Array, mesh: Mesh, members: Int32Array, count: number, xy: Float64Array, vrgb: Float64Array, back: number, half: number,
  ): boolean {
    for (let m = 0; m < count; m++) if (!this.fits(field, mesh, members[m]!, xy, vrgb, back, half)) return false;
    return true;
  }

  /** Face g's vertices into the least-squares sums. */
  private add(mesh: Mesh, g: number, xy: Float64Array, vrgb: Float64Array, back: number): void {
    const idx = mesh.indices, S = this.sums;
    for (let k = mesh.faceStart[g]!; k < mesh.faceStart[g + 1]!; k++) {
      const v = idx[k]!, x = xy[v * 2]!, y = xy[v * 2 + 1]!, c = (v * 2 + back) * 3;
      S[0]! += 1; S[1]! += x; S[2]! += y; S[3]! += x * x; S[4]! += x * y; S[5]! += y * y;
      for (let ch = 0; ch < 3; ch++) {
        const col = vrgb[c + ch]!;
        S[6 + ch]! += col; S[9 + ch]! += x * col; S[12 + ch]! += y * col;
      }
    }
  }

  /** The least-squares field of the sums into this.trial; false when the points lie on one line. */
  private fitSums(): boolean {
    const S = this.sums, n = S[0]!, mx = S[1]! / n, my = S[2]! / n;
    const sxx = S[3]! - n * mx * mx, sxy = S[4]! - n * mx * my, syy = S[5]! - n * my * my;
    const det = sxx * syy - sxy * sxy;
    if (!(det > 1e-12 * (sxx + syy) * (sxx + syy))) return false;
    const out = this.trial;
    out[0] = mx; out[1] = my;
    for (let ch = 0; ch < 3; ch++) {
      const mc = S[6 + ch]! / n, sxc = S[9 + ch]! - n * mx * mc, syc = S[12 + ch]! - n * my * mc;
      out[2 + ch] = mc;
      out[5 + ch] = (syy * sxc - sxy * syc) / det;
      out[8 + ch] = (sxx * syc - sxy * sxc) / det;
    }
    return true;
  }

  private reserve(patches: number): void {
    if (this.color.length >= patches) return;
    const n = patches * 2, g = new Float64Array(GRADIENT * n), c = new Uint32Array(n), k = new Int32Array(n);
    g.set(this.gradient); c.set(this.color); k.set(this.key);
    this.gradient = g; this.color = c; this.key = k;
  }
}
