/**
 * Textured faces under perspective, in SVG. SVG maps an image onto the
 * screen by an affine transform (a <pattern>'s patternTransform); a
 * perspective view maps a face's texture by a projective one. So each
 * polygon of a textured face is drawn as pieces, each filled with the
 * image under an affine map, cut until that map is within `tolerance`
 * pixels of the projective one over the piece (Heckbert, "Fundamentals of
 * Texture Mapping and Image Warping", 1989: piecewise affine mapping,
 * subdivided to bound the error).
 *
 * The face's texture frame (Mesh.texFrames: its point at (s, t) is
 * O + s·S + t·T), carried by the shape's clip matrix, gives the homography
 * H from texture coordinates to homogeneous pixels, (s, t, 1) ↦ (X, Y, W).
 * Its inverse takes a screen point back to (s, t), and to q ∝ 1/W, which is
 * affine on the screen. Along a line of constant W the projective map is
 * affine; across such lines it bends, by about L·ln(K)/4 pixels over a band
 * L pixels long between two such lines whose W differ by the ratio K. So:
 *
 * - the polygon is first cut to the picture (what lies off it is never
 *   seen, however far off its map would be);
 * - a piece's map is the least-squares fit of where the texture truly
 *   falls at its corners, three points along each edge and its centre, and
 *   its error is the largest miss among them;
 * - a piece over the tolerance is cut along lines of constant W into bands
 *   of equal ratio of W, as many as its error is times the tolerance, and
 *   each band is judged again. A face seen head on has one W and needs no
 *   cut; one running away from the eye, bands.
 *
 * Bands are drawn in order of falling q (near to far), each reaching
 * OVERLAP_PX past its far cut under the band drawn next, which covers it
 * there: no background shows along a cut, and what shows of each band is
 * its own part, within the tolerance.
 *
 * The pieces are written into the frame before the face's own polygon,
 * which becomes the light over them: layerRuns puts the lights of a run of
 * textured faces into one layer that multiplies what is under it, and the
 * emissive and specular terms into one that adds (scene/texture.ts).
 */

import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { Frame } from '../pipeline/frame.js';
import { BLEND_ADD, BLEND_LAYER, BLEND_MULTIPLY, BLEND_NORMAL } from '../pipeline/frame.js';
import type { ShapeInstance } from '../scene/state.js';
import type { TextureImage } from '../scene/texture.js';

/** How far the affine map of a piece may be from the projective one, in pixels. */
export const TEXTURE_TOLERANCE_PX = 0.5;
/** How far neighbouring pieces of one polygon reach over each other across their cut, in pixels. */
const OVERLAP_PX = 1;
/** Most pieces one polygon is cut into; most cuts deep. */
const MAX_PIECES = 4096;
/**
 * Most pieces cutting may add in one frame (the picture's elements grow
 * with them): past it, a polygon is drawn in the pieces it has, each off
 * by more than the tolerance, rather than a frame of millions of elements.
 */
export const MAX_FRAME_PIECES = 200_000;
const MAX_DEPTH = 6;
/** The thinnest band a cut makes, in pixels. */
const MIN_BAND_PX = 0.005;
/** Most strips one cut makes. */
const MAX_STRIPS = 512;
/** How far past 0 or 1 a clamped coordinate may run and still be drawn from the plain tile (the seam overlap's reach). */
const CLAMP_SLACK = 0.01;
const IDENTITY = new Float64Array([1, 0, 0, 1, 0, 0]);
/** Grey of the pieces' colour (Frame.color) when the image's mean is not known. */
const UNKNOWN_MEAN = 0x808080;

/** The texturing of the shape being drawn: its image, and per face the homography. */
export class TextureFaces {
  /** The shape's image number (TextureImage.id), or −1 while the shape is not textured. */
  image = -1;
  /** Pieces are cut until within this many pixels (RenderOptions.textureTolerance). */
  tolerance = TEXTURE_TOLERANCE_PX;
  private frames: Float64Array | null = null;
  private shapeId = -1;
  private added = false;
  private mean = UNKNOWN_MEAN;
  private clampS = false;
  private clampT = false;
  private readonly m = mat4.create();
  /** H and its inverse, row-major 3 × 3. */
  private readonly h = new Float64Array(9);
  private readonly hi = new Float64Array(9);
  /** The texture transform's inverse (s' t' → s t), a b c d e f. */
  private readonly back = new Float64Array(6);
  /** Per polygon corner: x y s t q; the stack of bands still to judge (from, to, level each). */
  private buf = new Float64Array(5 * 64);
  private stack = new Float64Array(3 * 1024);
  private readonly fit = new Float64Array(6);

  /** Starts a shape: textured when it has an image and its mesh texture frames. `matrix` maps its object space to clip X Y W. */
  begin(s: ShapeInstance, mesh: Mesh, matrix: mat4.Mat4): void {
    const img = s.texture.image;
    this.image = -1;
    if (img && mesh.texFrames && s.fill.filled) this.beginImage(img, mesh.texFrames, matrix, s.id, s.texture.matrix, s.texture.overlay !== null);
  }

  /**
   * Starts drawing `image` over faces whose texture frames are `frames`
   * (Mesh.texFrames), through `matrix` to clip X Y W, as shape `shape`'s
   * pieces; `transform` is the texture transform (ResolvedTexture.matrix),
   * `overlay` whether emissive and specular terms are added over them.
   */
  beginImage(image: TextureImage, frames: Float64Array, matrix: mat4.ReadonlyMat4, shape: number, transform: Float64Array = IDENTITY, overlay = false): void {
    const a = transform, det = a[0]! * a[3]! - a[1]! * a[2]!, b = this.back;
    if (!(Math.abs(det) > 1e-300)) { this.image = -1; return; }
    this.image = image.id;
    this.frames = frames;
    this.shapeId = shape;
    this.added = overlay;
    this.mean = image.mean >= 0 ? image.mean : UNKNOWN_MEAN;
    this.clampS = !image.repeatS;
    this.clampT = !image.repeatT;
    this.m.set(matrix);
    b[0] = a[3]! / det; b[1] = -a[1]! / det; b[2] = -a[2]! / det; b[3] = a[0]! / det;
    b[4] = -(b[0]! * a[4]! + b[2]! * a[5]!);
    b[5] = -(b[1]! * a[4]! + b[3]! * a[5]!);
  }

  end(): void {
    this.image = -1;
    this.frames = null;
  }

  /**
   * The polygon being written (the frame's vertices since its last polygon,
   * not yet closed) as the image's pieces, as face f's texture falls on
   * them, each closed as a polygon of its own; the polygon's vertices are
   * then written again, for the caller to close. Returns false (writing
   * nothing) when the face's texture frame is degenerate or seen edge on.
   * The pieces carry face number `face` (default f).
   */
  under(frame: Frame, f: number, alpha: number, depth: number, face = f): boolean {
    if (!this.homography(f)) return false;
    const n = frame.pending, a = frame.start[frame.count]!, xy = frame.xy;
    if (n < 3) return false;
    if (this.buf.length < n * 5) this.buf = new Float64Array(n * 10);
    const buf = this.buf;
    for (let k = 0; k < n; k++) {
      const x = xy[(a + k) * 2]!, y = xy[(a + k) * 2 + 1]!;
      buf[k * 5] = x;
      buf[k * 5 + 1] = y;
      if (!this.toTexture(buf, k * 5, x, y)) return false;
    }
    frame.discard();
    this.first = frame.count;
    // the polygon's part in the picture (what lies off it is never seen, however far off its map)
    const m = this.inPicture(buf, n, frame.width, frame.height);
    let made = 0;
    if (m >= 3) {
      // Pieces are bands of it between two values of q (lines of constant W), cut depth first from
      // a stack of (from, to, level); each is judged as it is.
      const v = this.view, sign = v[4]! < 0 ? -1 : 1, grad = qGradient(v, 0, m);
      const d = grad * OVERLAP_PX;
      // no more pieces than the polygon has pixels, nor bands thinner than MIN_BAND_PX (a sliver, however
      // stretched its texture, is not cut into thousands)
      const most = Math.min(MAX_PIECES, Math.max(1, Math.ceil(area(v, m))));
      this.thinnest = grad * MIN_BAND_PX;
      const stack = this.stack;
      let top = 0;
      stack[top++] = -Infinity; stack[top++] = Infinity; stack[top++] = 0;
      while (top > 0) {
        const level = stack[--top]!, to = stack[--top]!, from = stack[--top]!;
        const k = this.band(v, m, from, to, sign, this.piece);
        if (k < 3) continue;
        const err = this.fitPiece(this.piece, 0, k);
        if (err > this.tolerance && level < MAX_DEPTH && made + 2 <= most && this.budget > 0) {
          const strips = this.cut(this.piece, k, from, to, err, level, top);
          if (strips > 0) { top += strips * 3; this.budget -= strips - 1; continue; }
        }
        // The stack gives the bands in order of falling q, each drawn before the one beyond its lower
        // cut: it reaches OVERLAP_PX past that cut, under that band, which covers it there (so what it
        // shows of its own map is its own band only, and no background shows along the cut).
        const g = this.fit, e0 = g[0]!, e1 = g[1]!, e2 = g[2]!, e3 = g[3]!, e4 = g[4]!, e5 = g[5]!;
        const wide = this.band(v, m, from - d, to, sign, this.piece);
        if (wide >= 3) {
          this.emit(frame, this.piece, wide, alpha, depth, face, e0, e1, e2, e3, e4, e5);
          made++;
        }
      }
    }
    frame.stats.textureCuts += Math.max(0, made - 1);
    // the polygon itself again, pending
    frame.reserve(n);
    for (let k = 0; k < n; k++) frame.vertex(buf[k * 5]!, buf[k * 5 + 1]!);
    return true;
  }

  /** The frame index of the first piece of the polygon last cut (lightOver). */
  first = 0;
  /** The thinnest band, in q (MIN_BAND_PX across). */
  private thinnest = 0;
  /** Pieces cutting may still add this frame (MAX_FRAME_PIECES). */
  private budget = MAX_FRAME_PIECES;

  /** A new frame: the cutting budget afresh. */
  beginFrame(): void {
    this.budget = MAX_FRAME_PIECES;
  }

  /** The overlay colour of face f is drawn by the caller: whether the shape has one. */
  get overlay(): boolean {
    return this.image >= 0 && this.added;
  }

  /** The polygon's part within the picture (a pixel beyond each edge), x y s t q each, into this.view; returns its corners. */
  private view = new Float64Array(5 * 64);
  private inPicture(src: Float64Array, n: number, w: number, h: number): number {
    if (this.view.length < (n + 8) * 5) this.view = new Float64Array((n + 8) * 10);
    let a = src, m = n, b = this.view;
    const tmp = this.buf2(n + 8);
    // x ≥ −1, x ≤ w + 1, y ≥ −1, y ≤ h + 1, each clip from one buffer to the other
    for (let edge = 0; edge < 4; edge++) {
      const out = edge % 2 === 0 ? b : tmp, axis = edge < 2 ? 0 : 1, sign = edge % 2 === 0 ? 1 : -1;
      const at = edge % 2 === 0 ? -1 : (axis === 0 ? w : h) + 1;
      let k = 0;
      for (let i = 0; i < m; i++) {
        const p = i * 5, q = ((i + 1) % m) * 5;
        const dp = sign * (a[p + axis]! - at), dq = sign * (a[q + axis]! - at);
        if (dp >= 0) { for (let c = 0; c < 5; c++) out[k * 5 + c] = a[p + c]!; k++; }
        if ((dp >= 0) !== (dq >= 0)) {
          const u = dp / (dp - dq);
          this.point(out, k * 5, a[p]! + (a[q]! - a[p]!) * u, a[p + 1]! + (a[q + 1]! - a[p + 1]!) * u);
          k++;
        }
      }
      a = out;
      m = k;
      if (m < 3) return 0;
    }
    // four clips end in `tmp`: the part into this.view
    this.view.set(a.subarray(0, m * 5));
    return m;
  }

  /** Scratch for a band's first clip (clipBand), room for m corners. */
  midBand(m: number): Float64Array {
    if (this.mid.length < (m + 4) * 5) this.mid = new Float64Array((m + 4) * 10);
    return this.mid;
  }
  private mid = new Float64Array(5 * 64);

  /** H for face f (through the texture transform's inverse) and its inverse; false when degenerate. */
  private homography(f: number): boolean {
    const fr = this.frames!, o = f * 9, m = this.m, b = this.back, h = this.h;
    if (!(fr[o] === fr[o])) return false;
    // P(s', t') = O + S·s + T·t with (s, t) = back(s', t'): O' = O + e·S + f·T, S' = a·S + b·T, T' = c·S + d·T
    for (let r = 0; r < 3; r++) {
      // rows X, Y, W of the clip matrix (column-major: element (row, col) at col·4 + row)
      const row = r === 2 ? 3 : r;
      const mx = m[row]!, my = m[4 + row]!, mz = m[8 + row]!, mw = m[12 + row]!;
      const cS = mx * fr[o + 3]! + my * fr[o + 4]! + mz * fr[o + 5]!;
      const cT = mx * fr[o + 6]! + my * fr[o + 7]! + mz * fr[o + 8]!;
      const cO = mx * fr[o]! + my * fr[o + 1]! + mz * fr[o + 2]! + mw;
      h[r * 3] = b[0]! * cS + b[1]! * cT;
      h[r * 3 + 1] = b[2]! * cS + b[3]! * cT;
      h[r * 3 + 2] = cO + b[4]! * cS + b[5]! * cT;
    }
    return invert3(this.hi, h);
  }

  /** Screen (x, y) to s t q at out[o + 2 …]: q is 1/W up to a constant factor. */
  private toTexture(out: Float64Array, o: number, x: number, y: number): boolean {
    const hi = this.hi;
    const a = hi[0]! * x + hi[1]! * y + hi[2]!, b = hi[3]! * x + hi[4]! * y + hi[5]!, c = hi[6]! * x + hi[7]! * y + hi[8]!;
    if (!(Math.abs(c) > 1e-300)) return false;
    out[o + 2] = a / c;
    out[o + 3] = b / c;
    out[o + 4] = c;
    return Number.isFinite(a / c) && Number.isFinite(b / c);
  }

  /** Sample points of the piece being judged: x y s t each. */
  private samples = new Float64Array(4 * 64);

  /**
   * The affine map from texture to screen that fits the piece at p[base …]
   * (m corners: x y s t q) best in least squares over sample points (its
   * corners, three points along each edge, its centre: where the texture
   * truly falls there), into this.fit (a b c d e f: x = a s + c t + e,
   * y = b s + d t + f); returns the largest distance of a sample from
   * where the fit puts its texture point, or Infinity when there is no fit.
   */
  private fitPiece(p: Float64Array, base: number, m: number): number {
    const need = 4 * (4 * m + 1);
    if (this.samples.length < need) this.samples = new Float64Array(need * 2);
    const q = this.samples;
    let n = 0, cx = 0, cy = 0;
    for (let i = 0; i < m; i++) {
      const a = base + i * 5, b = base + ((i + 1) % m) * 5;
      q[n * 4] = p[a]!; q[n * 4 + 1] = p[a + 1]!; q[n * 4 + 2] = p[a + 2]!; q[n * 4 + 3] = p[a + 3]!;
      n++;
      cx += p[a]!; cy += p[a + 1]!;
      for (let k = 1; k <= 3; k++) {
        const u = k / 4;
        if (this.sample(q, n * 4, p[a]! + (p[b]! - p[a]!) * u, p[a + 1]! + (p[b + 1]! - p[a + 1]!) * u)) n++;
      }
    }
    if (this.sample(q, n * 4, cx / m, cy / m)) n++;
    // normal equations of x ≈ a s + c t + e (and y likewise), about the samples' mean texture point
    let ms = 0, mt = 0;
    for (let i = 0; i < n; i++) { ms += q[i * 4 + 2]!; mt += q[i * 4 + 3]!; }
    ms /= n; mt /= n;
    let ss = 0, st = 0, tt = 0, xs = 0, xt = 0, ys = 0, yt = 0, mx = 0, my = 0;
    for (let i = 0; i < n; i++) {
      const ds = q[i * 4 + 2]! - ms, dt = q[i * 4 + 3]! - mt, x = q[i * 4]!, y = q[i * 4 + 1]!;
      ss += ds * ds; st += ds * dt; tt += dt * dt;
      xs += x * ds; xt += x * dt; ys += y * ds; yt += y * dt;
      mx += x; my += y;
    }
    mx /= n; my /= n;
    const det = ss * tt - st * st;
    if (!(Math.abs(det) > 1e-30 * (ss * tt + 1e-300))) return Infinity;
    const g = this.fit;
    g[0] = (xs * tt - xt * st) / det; g[2] = (xt * ss - xs * st) / det;
    g[1] = (ys * tt - yt * st) / det; g[3] = (yt * ss - ys * st) / det;
    g[4] = mx - g[0] * ms - g[2] * mt;
    g[5] = my - g[1] * ms - g[3] * mt;
    let err = 0;
    for (let i = 0; i < n; i++) {
      const s = q[i * 4 + 2]!, t = q[i * 4 + 3]!;
      err = Math.max(err, Math.hypot(g[0] * s + g[2] * t + g[4] - q[i * 4]!, g[1] * s + g[3] * t + g[5] - q[i * 4 + 1]!));
    }
    return Number.isFinite(err) ? err : Infinity;
  }

  /** Screen point (x, y) and its texture point into out[o …] (x y s t); false when it has none. */
  private sample(out: Float64Array, o: number, x: number, y: number): boolean {
    const hi = this.hi, w = hi[6]! * x + hi[7]! * y + hi[8]!;
    const s = (hi[0]! * x + hi[1]! * y + hi[2]!) / w, t = (hi[3]! * x + hi[4]! * y + hi[5]!) / w;
    if (!(Number.isFinite(s) && Number.isFinite(t))) return false;
    out[o] = x; out[o + 1] = y; out[o + 2] = s; out[o + 3] = t;
    return true;
  }

  /**
   * Cuts the band from … to (its corners in p, k of them, error `err`) into
   * strips of equal ratio of W, as many as the error is times the
   * tolerance (the error grows with the logarithm of the ratio), pushed on
   * the stack from `top` with their level; returns how many (0: the band
   * has one W, and no cut helps).
   */
  private cut(p: Float64Array, k: number, from: number, to: number, err: number, level: number, top: number): number {
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < k; i++) {
      const q = Math.abs(p[i * 5 + 4]!);
      if (q < lo) lo = q;
      if (q > hi) hi = q;
    }
    if (!(hi > lo * (1 + 1e-12))) return 0;
    lo = Math.max(lo, from);
    hi = Math.min(hi, to);
    const thickest = Math.floor((hi - lo) / this.thinnest);
    if (thickest < 2) return 0;
    const strips = Math.max(2, Math.min(MAX_STRIPS, thickest, Number.isFinite(err) ? Math.ceil(err / this.tolerance) : 2));
    if (this.stack.length < top + strips * 3) {
      const grown = new Float64Array((top + strips * 3) * 2);
      grown.set(this.stack);
      this.stack = grown;
    }
    const stack = this.stack;
    for (let j = 0; j < strips; j++) {
      stack[top++] = j === 0 ? from : lo * (hi / lo) ** (j / strips);
      stack[top++] = j === strips - 1 ? to : lo * (hi / lo) ** ((j + 1) / strips);
      stack[top++] = level + 1;
    }
    return strips;
  }

  /** The part of polygon v (m corners) where from ≤ |q| ≤ to, into out; returns its corners. */
  private band(v: Float64Array, m: number, from: number, to: number, sign: number, out: Float64Array): number {
    if (out.length < (m + 4) * 5) this.piece = out = new Float64Array((m + 4) * 10);
    return (clipBand(v, m, from, to, sign, out, 0, this) / 5) | 0;
  }

  /** The band being judged or drawn, x y s t q per corner. */
  private piece = new Float64Array(5 * 64);

  private scratch = new Float64Array(5 * 64);
  private buf2(m: number): Float64Array {
    if (this.scratch.length < m * 5) this.scratch = new Float64Array(m * 10);
    return this.scratch;
  }

  /** A point on the cut: its texture coordinates from the screen. */
  point(out: Float64Array, o: number, x: number, y: number): void {
    out[o] = x;
    out[o + 1] = y;
    this.toTexture(out, o, x, y);
  }

  /** The piece (m corners in p) as a closed polygon of the frame, filled with the image under the map (a b c d e f). */
  private emit(frame: Frame, p: Float64Array, m: number, alpha: number, depth: number, f: number,
    a: number, b: number, c: number, d: number, e: number, g: number): void {
    frame.reserve(m);
    for (let i = 0; i < m; i++) frame.vertex(p[i * 5]!, p[i * 5 + 1]!);
    frame.polygon(this.mean, alpha, depth, this.shapeId, f);
    // a piece whose coordinates run past the image on an axis that clamps takes the clamped tile (svg/textures.ts)
    let s0 = Infinity, t0 = Infinity, s1 = -Infinity, t1 = -Infinity;
    for (let i = 0; i < m; i++) {
      const s = p[i * 5 + 2]!, t = p[i * 5 + 3]!;
      if (s < s0) s0 = s;
      if (s > s1) s1 = s;
      if (t < t0) t0 = t;
      if (t > t1) t1 = t;
    }
    const past = (this.clampS && (s0 < -CLAMP_SLACK || s1 > 1 + CLAMP_SLACK)) || (this.clampT && (t0 < -CLAMP_SLACK || t1 > 1 + CLAMP_SLACK));
    frame.textureLast(this.image * 2 + (past ? 1 : 0), a, b, c, d, e, g, s0, t0, s1, t1);
  }
}

/** The area of polygon p (m corners, x y first of each 5), in square pixels. */
function area(p: Float64Array, m: number): number {
  let a = 0;
  for (let i = 0; i < m; i++) {
    const j = (i + 1) % m;
    a += p[i * 5]! * p[j * 5 + 1]! - p[j * 5]! * p[i * 5 + 1]!;
  }
  return Math.abs(a) / 2;
}

/** |∇q| in q per pixel over the piece (q is affine on the screen). */
function qGradient(p: Float64Array, base: number, m: number): number {
  let best = 0, gx = 0, gy = 0;
  const x0 = p[base]!, y0 = p[base + 1]!, q0 = Math.abs(p[base + 4]!);
  for (let j = 1; j + 1 < m; j++) {
    const a = base + j * 5, b = base + (j + 1) * 5;
    const x1 = p[a]! - x0, y1 = p[a + 1]! - y0, q1 = Math.abs(p[a + 4]!) - q0;
    const x2 = p[b]! - x0, y2 = p[b + 1]! - y0, q2 = Math.abs(p[b + 4]!) - q0;
    const det = x1 * y2 - x2 * y1;
    if (Math.abs(det) > best) {
      best = Math.abs(det);
      gx = (q1 * y2 - q2 * y1) / det;
      gy = (x1 * q2 - x2 * q1) / det;
    }
  }
  return Math.hypot(gx, gy);
}

/**
 * The part of polygon `src` (m corners, x y s t q) where from ≤ sign·q ≤ to,
 * written to out from `top`; returns the new top. New corners on the lines
 * are placed on the screen and given their texture point through `tex`.
 */
function clipBand(src: Float64Array, m: number, from: number, to: number, sign: number, out: Float64Array, top: number, tex: TextureFaces): number {
  // the lower bound into the scratch band, then the upper bound from it into out
  const mid = tex.midBand(m);
  let n = 0;
  for (let i = 0; i < m; i++) {
    const a = i * 5, b = ((i + 1) % m) * 5;
    const da = sign * src[a + 4]! - from, db = sign * src[b + 4]! - from;
    if (da >= 0) { for (let k = 0; k < 5; k++) mid[n * 5 + k] = src[a + k]!; n++; }
    if ((da >= 0) !== (db >= 0)) {
      const u = da / (da - db);
      tex.point(mid, n * 5, src[a]! + (src[b]! - src[a]!) * u, src[a + 1]! + (src[b + 1]! - src[a + 1]!) * u);
      n++;
    }
  }
  for (let i = 0; i < n; i++) {
    const a = i * 5, b = ((i + 1) % n) * 5;
    const da = to - sign * mid[a + 4]!, db = to - sign * mid[b + 4]!;
    if (da >= 0) { for (let k = 0; k < 5; k++) out[top + k] = mid[a + k]!; top += 5; }
    if ((da >= 0) !== (db >= 0)) {
      const u = da / (da - db);
      tex.point(out, top, mid[a]! + (mid[b]! - mid[a]!) * u, mid[a + 1]! + (mid[b + 1]! - mid[a + 1]!) * u);
      top += 5;
    }
  }
  return top;
}

/** The inverse of the row-major 3 × 3 matrix m into out; false when singular. */
function invert3(out: Float64Array, m: Float64Array): boolean {
  const a = m[0]!, b = m[1]!, c = m[2]!, d = m[3]!, e = m[4]!, f = m[5]!, g = m[6]!, h = m[7]!, i = m[8]!;
  const A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const det = a * A + b * B + c * C;
  if (!(Math.abs(det) > 1e-300) || !Number.isFinite(det)) return false;
  out[0] = A / det; out[1] = -(b * i - c * h) / det; out[2] = (b * f - c * e) / det;
  out[3] = B / det; out[4] = (a * i - c * g) / det; out[5] = -(a * f - c * d) / det;
  out[6] = C / det; out[7] = -(a * h - b * g) / det; out[8] = (a * e - b * d) / det;
  return true;
}

/**
 * After the face's own polygon is closed over its pieces (pieces
 * first … frame.count − 2; the polygon is its light: Frame.color, or its
 * gradient), makes it the light that multiplies them, and marks the pieces
 * with the run they may join (layerRuns): faces whose emissive and specular
 * terms are added over them, or faces without. A light that is white
 * everywhere (an unlit texture shows as it is) is dropped, when nothing is
 * added over it.
 */
export function lightOver(frame: Frame, first: number, added: boolean): void {
  const p = frame.count - 1;
  const white = frame.paint[p] === 1 ? frame.stops[p * 2] === 0xffffff && frame.stops[p * 2 + 1] === 0xffffff : frame.color[p] === 0xffffff;
  // the pieces' own colour (Frame.color, what the regions and pen-and-ink styles fill and tone with):
  // the image's mean colour times the light
  const light = frame.color[p]!;
  for (let q = first; q < p; q++) if (frame.paint[q] === 3) frame.color[q] = multiplied(frame.color[q]!, light);
  if (white && !added) { frame.dropLast(); return; }
  frame.blendLast(BLEND_MULTIPLY);
  for (let q = first; q < p; q++) if (frame.paint[q] === 3) frame.blend[q] = added ? BLEND_ADD : BLEND_MULTIPLY;
}

/**
 * Closes a copy of the face's outline in colour c (its emissive and
 * specular terms, black for none), added over it; the pieces first … (see
 * lightOver) take it into their own colour.
 */
export function addOver(frame: Frame, first: number, c: number): void {
  for (let q = first; q < frame.count; q++) if (frame.paint[q] === 3) frame.color[q] = added(frame.color[q]!, c);
  frame.copyLast(c);
  frame.blendLast(BLEND_ADD);
}

/** 0xRRGGBB times 0xRRGGBB, channel by channel; and their sum, clamped. */
function multiplied(a: number, b: number): number {
  let out = 0;
  for (let k = 16; k >= 0; k -= 8) out |= Math.round((((a >>> k) & 0xff) * ((b >>> k) & 0xff)) / 255) << k;
  return out;
}
function added(a: number, b: number): number {
  let out = 0;
  for (let k = 16; k >= 0; k -= 8) out |= Math.min(255, ((a >>> k) & 0xff) + ((b >>> k) & 0xff)) << k;
  return out;
}

/** A run's parts in the order they are painted: the pieces (−1), the lights, the added terms. */
const RUN_PARTS = [-1, BLEND_MULTIPLY, BLEND_ADD] as const;

/**
 * Puts the textured faces' lights in blend layers, so they multiply the
 * image as one group (svg writers: mix-blend-mode on the layer's group):
 * per face, each light would darken the seam overlap where it reaches
 * under a neighbour's light a second time. Each run of consecutive polygons
 * in the draw order that are pieces, lights and added terms of lit
 * textured faces of one kind is reordered (stably) into its pieces, then
 * its lights (one multiplying layer), then its added terms (one adding
 * layer). Where polygons overlap, the one painted last is the same in each
 * of the three, so every pixel shows its face's image, times its light,
 * plus its terms: as drawing face by face would, but with each light and
 * each term painted once. Returns the runs.
 */
export function layerRuns(frame: Frame, scratch: { order: Uint32Array }): number {
  const order = frame.order, n = frame.count, paint = frame.paint, blend = frame.blend;
  if (scratch.order.length < n) scratch.order = new Uint32Array(n * 2);
  const tmp = scratch.order;
  let runs = 0;
  for (let i = 0; i < n;) {
    const p0 = order[i]!, kind = paint[p0] === 3 ? blend[p0]! : 0;
    if (kind === 0) { i++; continue; }
    let j = i + 1;
    for (; j < n; j++) {
      const q = order[j]!;
      if (paint[q] === 3 ? blend[q] !== kind : blend[q] === BLEND_NORMAL) break;
    }
    let k = 0;
    for (const want of RUN_PARTS) {
      for (let u = i; u < j; u++) {
        const q = order[u]!, is = paint[q] === 3 ? -1 : blend[q]!;
        if (is === want) tmp[k++] = q;
      }
    }
    for (let u = i; u < j; u++) {
      const q = (order[u] = tmp[u - i]!);
      if (paint[q] !== 3) frame.layer[q] = BLEND_LAYER + runs * 2 + (blend[q] === BLEND_ADD ? 1 : 0);
    }
    runs++;
    i = j;
  }
  return runs;
}
