/**
 * The bound Background's sky and ground, drawn into the frame before any
 * shape, in polygons of flat colour (bands.ts says how the colours are
 * cut into bands within the shading tolerance).
 *
 * The sky is infinitely far away and turns only with the viewer's
 * orientation and the Background's own (the rotation of the Transforms
 * around it; 24.2.1). The directions at angle β from a pole make a cone,
 * and the screen region of the cap φ ≤ β (for β ≤ π/2) is exactly the
 * image of the disk that closes the cone on the unit sphere: the rays
 * through the disk are the rays of the cap. So a cap is the disk's rim,
 * sampled finely enough that its chords stay within EDGE_PX of the conic
 * it projects to, clipped in homogeneous coordinates against the picture
 * (no divide by a depth near zero) and then projected. At β = π/2 the
 * disk passes through the eye and the cap is a half-plane: the picture
 * cut along the horizon line.
 *
 * The bands are painted as nested caps, the outermost first: the picture
 * in the colour of the horizon's band, then the caps towards each pole,
 * each in its own band's colour. Each edge then lies over the neighbouring
 * band's colour, so anti-aliasing leaves no seam. A see-through Background
 * (transparency) is the same caps, opaque, composited as one group with
 * its opacity (Frame.backdropAlpha): what shows through is the page,
 * once, everywhere.
 */

import type { ReadonlyMat4 } from '../math/mat4.js';
import type { Frame } from '../pipeline/frame.js';
import type { View } from '../pipeline/view.js';
import type { BackgroundNode } from '../x3d/graph.js';
import { banded } from '../scene/appearance.js';
import { Bands } from './bands.js';
import { grow, room } from '../base/buffers.js';

/** Largest distance of a band edge from its true conic, px. */
export const EDGE_PX = 0.5;
/** How far the drawn sky reaches past each edge of the picture, px. */
const MARGIN = 1;
const SAMPLES = 32;
const MAX_DEPTH = 14;
const HALF_PI = Math.PI / 2;

/** The sky and ground's polygons carry this shape id (no shape). */
export const BACKDROP = -1;

export class Sky {
  private readonly sky = new Bands();
  private readonly ground = new Bands();
  /** What the bands were made from (the node's arrays, the tolerance), and whether there are any. */
  private readonly inputs: unknown[] = [null, null, null, null, null];
  private hasSky = false;
  private hasGround = false;
  /** The up axis (the Background's +Y) in homogeneous pixel coordinates, and two axes across it. */
  private readonly axis = new Float64Array(9);
  /** The horizon line on screen: L(x, y) = a·x + b·y + c is the ray's dot product with up (times a positive factor). */
  private la = 0;
  private lb = 0;
  private lc = 0;
  private w = 1;
  private h = 1;
  /** Caps of this frame: screen loops, cap k's at [start[k], start[k + 1]). */
  private xy = new Float64Array(2048);
  private start = new Uint32Array(130);
  private caps = 0;
  /** Homogeneous samples of one rim, and the clip's two buffers. */
  private rim = new Float64Array(3 * 256);
  private clipA = new Float64Array(3 * 256);
  private clipB = new Float64Array(3 * 256);
  /** Per band edge: its cap this frame (−1: empty). */
  private skyCaps = new Int32Array(64);
  private groundCaps = new Int32Array(64);
  private readonly stack = new Float64Array(2 * (MAX_DEPTH + 2));

  /**
   * Draws the Background `node` (its Transforms' matrix `world`) for the
   * view into the frame, as polygons of shape BACKDROP; `tolerance` is the
   * largest colour error (0–1). A sky of one colour and no ground draws
   * nothing: the picture's background colour is that sky. Returns the
   * polygons drawn (each its own face number, so the regions style keeps the bands apart).
   */
  draw(frame: Frame, view: View, node: BackgroundNode, world: ReadonlyMat4, tolerance: number): number {
    const alpha = 1 - node.transparency;
    if (!(alpha > 0)) return 0;
    // the bands, again only when the Background's colours or angles were given new values
    const inputs = this.inputs;
    if (inputs[0] !== node.skyColor || inputs[1] !== node.skyAngle || inputs[2] !== node.groundColor || inputs[3] !== node.groundAngle
      || inputs[4] !== tolerance) {
      this.hasGround = this.ground.fill(node.groundColor, node.groundAngle, HALF_PI, tolerance);
      this.hasSky = this.sky.fill(node.skyColor, node.skyAngle, this.hasGround ? HALF_PI : Math.PI, tolerance);
      inputs[0] = node.skyColor; inputs[1] = node.skyAngle; inputs[2] = node.groundColor; inputs[3] = node.groundAngle; inputs[4] = tolerance;
    }
    const ground = this.hasGround, sky = this.hasSky;
    if (!ground && (!sky || this.sky.count <= 1)) {
      // one colour: the picture's background colour is the sky, except a see-through one, which is drawn here
      if (alpha >= 1 || !banded(node)) return 0;
      this.w = view.width;
      this.h = view.height;
      this.fillPicture(frame, sky ? this.sky.color[0]! : packed(node.skyColor));
      frame.backdropAlpha = alpha;
      return 1;
    }
    this.setup(view, world);
    this.caps = 0;
    this.start[0] = 0;
    const before = frame.count;
    const full = ground ? this.groundCapsOf() : -1;
    if (full >= 0) {
      // the ground fills the picture: no sky
      this.fillPicture(frame, this.ground.color[full - 1]!);
      this.paintGround(frame, full - 1);
    } else {
      if (sky) this.paintSky(frame);
      if (ground) this.paintGround(frame, this.ground.count);
    }
    frame.backdropAlpha = alpha;
    return frame.count - before;
  }

  /** The up axis and the horizon line for this view. */
  private setup(view: View, world: ReadonlyMat4): void {
    let ux = world[4]!, uy = world[5]!, uz = world[6]!;
    const len = Math.hypot(ux, uy, uz);
    if (len > 0) { ux /= len; uy /= len; uz /= len; } else { ux = 0; uy = 1; uz = 0; }
    // two unit axes across up
    let ax = Math.abs(ux) < 0.9 ? 1 : 0, ay = ax === 1 ? 0 : 1, az = 0;
    const dot = ax * ux + ay * uy + az * uz;
    ax -= dot * ux; ay -= dot * uy; az -= dot * uz;
    const al = Math.hypot(ax, ay, az);
    ax /= al; ay /= al; az /= al;
    const bx = uy * az - uz * ay, by = uz * ax - ux * az, bz = ux * ay - uy * ax;
    const m = view.viewProjection, a = this.axis;
    project(a, 0, m, ux, uy, uz);
    project(a, 3, m, ax, ay, az);
    project(a, 6, m, bx, by, bz);
    // the horizon: a pixel's ray (X, Y, W) = (x, y, 1)·W; its dot with up is linear in x and y
    const v = view.view;
    const vx = v[0]! * ux + v[4]! * uy + v[8]! * uz, vy = v[1]! * ux + v[5]! * uy + v[9]! * uz, vz = v[2]! * ux + v[6]! * uy + v[10]! * uz;
    const f = view.focal, w = view.width, h = view.height;
    // ray in view space: ((x − w/2)/f, −(y − h/2)/f, −1)
    this.la = vx / f;
    this.lb = -vy / f;
    this.lc = (-vx * w) / (2 * f) + (vy * h) / (2 * f) - vz;
    this.w = w;
    this.h = h;
  }

  // ── Opaque: nested caps ─────────────────────────────────────────────────

  /**
   * Caps at the edges j = from, from ± 1 … to of bands `b` about `pole`
   * (`flip`: the bands' angles are from the other pole), the
   * smallest first, into capOf[j], until one fills the picture; returns
   * that one's j, or −1. An empty cap is −1 in capOf (and all smaller are
   * empty too).
   */
  private capsOf(b: Bands, capOf: Int32Array, from: number, to: number, pole: number, flip: boolean): number {
    const step = from <= to ? 1 : -1;
    for (let j = from; j !== to + step; j += step) {
      const a = b.angle[j]!;
      const k = this.cap(pole, flip ? Math.PI - a : a);
      capOf[j] = k;
      if (k >= 0 && this.full(k)) return j;
    }
    return -1;
  }

  private paintSky(frame: Frame): void {
    const b = this.sky, n = b.count, capOf = this.skyCaps = room(this.skyCaps, n + 1).fill(-1);
    // the band at the horizon: the last one starting at or above it
    let hz = 0;
    while (hz < n - 1 && b.angle[hz + 1]! <= HALF_PI) hz++;
    // below the horizon (a sky without ground), caps about the nadir: cap j holds bands j …
    const low = hz + 1 <= n - 1 ? this.capsOf(b, capOf, n - 1, hz + 1, -1, true) : -1;
    if (low >= 0) {
      this.fillPicture(frame, b.color[low]!);
      for (let j = low + 1; j < n; j++) this.emitCap(frame, capOf[j]!, b.color[j]!);
      return;
    }
    // above it, caps about the zenith: cap j holds bands … j − 1
    const high = hz >= 1 ? this.capsOf(b, capOf, 1, hz, 1, false) : -1;
    this.fillPicture(frame, b.color[high >= 0 ? high - 1 : hz]!);
    for (let j = high >= 0 ? high - 1 : hz; j >= 1; j--) this.emitCap(frame, capOf[j]!, b.color[j - 1]!);
    if (high < 0) for (let j = hz + 1; j < n; j++) this.emitCap(frame, capOf[j]!, b.color[j]!);
  }

  /**
   * The ground's caps about the nadir (its last edge, the horizon, makes
   * the lower half-plane); returns the edge whose cap fills the picture, or −1.
   */
  private groundCapsOf(): number {
    const b = this.ground, n = b.count;
    this.groundCaps = room(this.groundCaps, n + 1).fill(-1);
    return this.capsOf(b, this.groundCaps, 1, n, -1, false);
  }

  /** The ground over the sky: caps about the nadir, the largest first (cap j in band j − 1's colour), from edge `top`. */
  private paintGround(frame: Frame, top: number): void {
    const b = this.ground, capOf = this.groundCaps;
    for (let j = top; j >= 1; j--) this.emitCap(frame, capOf[j]!, b.color[j - 1]!);
  }

  // ── Caps ────────────────────────────────────────────────────────────────

  /** The picture's rectangle (and margin) in one colour. */
  private fillPicture(frame: Frame, color: number): void {
    const m = MARGIN;
    frame.reserve(4);
    frame.vertex(-m, -m);
    frame.vertex(this.w + m, -m);
    frame.vertex(this.w + m, this.h + m);
    frame.vertex(-m, this.h + m);
    frame.polygon(color, 1, Infinity, BACKDROP, frame.count);
  }

  /** Cap k (none for −1) in one colour. */
  private emitCap(frame: Frame, k: number, color: number): void {
    if (k < 0) return;
    const a = this.start[k]!, b = this.start[k + 1]!;
    frame.reserve(b - a);
    for (let i = a; i < b; i++) frame.vertex(this.xy[i * 2]!, this.xy[i * 2 + 1]!);
    frame.polygon(color, 1, Infinity, BACKDROP, frame.count);
  }

  /** Cap k covers the whole picture. */
  private full(k: number): boolean {
    const a = this.start[k]!, n = this.start[k + 1]! - a;
    if (n < 3) return false;
    const m = MARGIN;
    return Math.abs(signedArea(this.xy, a, n)) >= (this.w + 2 * m) * (this.h + 2 * m) * (1 - 1e-9);
  }

  /**
   * The screen loop of the cap of directions within `beta` (0 < β ≤ π/2)
   * of the pole (+1 up, −1 down), as cap number k; −1 when it misses the
   * picture.
   */
  private cap(pole: number, beta: number): number {
    let n: number;
    if (Math.abs(beta - HALF_PI) < 1e-9) n = this.halfPlane(pole);
    else if (beta <= 0) n = 0;
    else n = this.clip(this.sampleRim(pole, beta));
    if (n < 3) return -1;
    const k = this.caps++;
    this.start = grow(this.start, k + 2);
    const at = this.start[k]!;
    this.xy = grow(this.xy, (at + n) * 2);
    const c = this.clipA;
    for (let i = 0; i < n; i++) {
      const w = c[i * 3 + 2]!;
      this.xy[(at + i) * 2] = c[i * 3]! / w;
      this.xy[(at + i) * 2 + 1] = c[i * 3 + 1]! / w;
    }
    this.start[k + 1] = at + n;
    return k;
  }

  /** The picture cut along the horizon, the pole's side kept, into clipA (W = 1); returns its corners. */
  private halfPlane(pole: number): number {
    const m = MARGIN, w = this.w, h = this.h;
    const src = this.clipB;
    src[0] = -m; src[1] = -m; src[3] = w + m; src[4] = -m; src[6] = w + m; src[7] = h + m; src[9] = -m; src[10] = h + m;
    src[2] = src[5] = src[8] = src[11] = 1;
    const a = this.la * pole, b = this.lb * pole, c = this.lc * pole;
    return clipPlane(src, 4, this.clipA, a, b, c);
  }

  /** The rim of the cap in homogeneous pixel coordinates (X, Y, W) into `rim`, adaptively sampled; returns the count. */
  private sampleRim(pole: number, beta: number): number {
    const cb = Math.cos(beta) * pole, sb = Math.sin(beta);
    let n = 0;
    const st = this.stack;
    for (let s = 0; s < SAMPLES; s++) {
      const t0 = (2 * Math.PI * s) / SAMPLES;
      n = this.put(n, t0, cb, sb);
      // intervals still to look at, depth first: (θ, depth) pairs, the far end on the stack
      let top = 0;
      st[top++] = (2 * Math.PI * (s + 1)) / SAMPLES;
      st[top++] = 0;
      let from = t0;
      while (top > 0) {
        const depth = st[--top]!, to = st[--top]!;
        if (depth < MAX_DEPTH && this.needsCut(from, to, cb, sb)) {
          const mid = (from + to) / 2;
          st[top++] = to; st[top++] = depth + 1;
          st[top++] = mid; st[top++] = depth + 1;
          continue;
        }
        if (top > 0) n = this.put(n, to, cb, sb);
        from = to;
      }
    }
    return n;
  }

  /** Appends the rim point at θ; returns the new count. */
  private put(n: number, theta: number, cb: number, sb: number): number {
    this.rim = grow(this.rim, (n + 1) * 3);
    rimPoint(this.rim, n * 3, this.axis, theta, cb, sb);
    return n + 1;
  }

  /** Whether the rim's chord from θ0 to θ1 strays more than EDGE_PX from its conic where it can be seen. */
  private needsCut(t0: number, t1: number, cb: number, sb: number): boolean {
    const p = scratch;
    rimPoint(p, 0, this.axis, t0, cb, sb);
    rimPoint(p, 3, this.axis, t1, cb, sb);
    rimPoint(p, 6, this.axis, (t0 + t1) / 2, cb, sb);
    const front = (p[2]! > 0 ? 1 : 0) + (p[5]! > 0 ? 1 : 0) + (p[8]! > 0 ? 1 : 0);
    if (front === 0) return false;
    // a chord that crosses behind the eye: cut until it is short (what is behind is clipped away)
    if (front < 3) return t1 - t0 > 0.02;
    const ax = p[0]! / p[2]!, ay = p[1]! / p[2]!, bx = p[3]! / p[5]!, by = p[4]! / p[5]!, mx = p[6]! / p[8]!, my = p[7]! / p[8]!;
    const g = MARGIN + EDGE_PX, w = this.w, h = this.h;
    // wholly off one side of the picture: it is clipped there
    if ((ax < -g && bx < -g && mx < -g) || (ax > w + g && bx > w + g && mx > w + g)
      || (ay < -g && by < -g && my < -g) || (ay > h + g && by > h + g && my > h + g)) return false;
    const qx = bx - ax, qy = by - ay, len = Math.hypot(qx, qy);
    const off = len > 0 ? Math.abs(qx * (my - ay) - qy * (mx - ax)) / len : Math.hypot(mx - ax, my - ay);
    // the middle's offset is about three quarters of a short conic arc's largest
    return off > EDGE_PX / 2;
  }

  /** Clips the rim (n points) against the picture's four sides in homogeneous coordinates into clipA; returns the count. */
  private clip(n: number): number {
    const g = MARGIN, w = this.w, h = this.h;
    this.clipA = room(this.clipA, (n + 8) * 3);
    this.clipB = room(this.clipB, (n + 8) * 3);
    let count = clipHomogeneous(this.rim, n, this.clipA, 1, 0, g); // X + g·W ≥ 0
    count = clipHomogeneous(this.clipA, count, this.clipB, -1, 0, w + g); // (w + g)·W − X ≥ 0
    count = clipHomogeneous(this.clipB, count, this.clipA, 0, 1, g); // Y + g·W ≥ 0
    count = clipHomogeneous(this.clipA, count, this.clipB, 0, -1, h + g); // (h + g)·W − Y ≥ 0
    const a = this.clipA, b = this.clipB;
    for (let i = 0; i < count * 3; i++) a[i] = b[i]!;
    return count;
  }
}

const scratch = new Float64Array(9);

/** The first colour of r g b triples as 0xRRGGBB (black for none). */
function packed(c: readonly number[]): number {
  let out = 0;
  for (let k = 0; k < 3; k++) out = (out << 8) | Math.round(Math.min(1, Math.max(0, c[k] ?? 0)) * 255);
  return out;
}

/** Direction d (world) → homogeneous pixel coordinates (X, Y, W) at out[o…], no translation. */
function project(out: Float64Array, o: number, m: ReadonlyMat4, x: number, y: number, z: number): void {
  out[o] = m[0]! * x + m[4]! * y + m[8]! * z;
  out[o + 1] = m[1]! * x + m[5]! * y + m[9]! * z;
  out[o + 2] = m[3]! * x + m[7]! * y + m[11]! * z;
}

/** cos β·up + sin β·(cos θ·A + sin θ·B), in homogeneous pixel coordinates. */
function rimPoint(out: Float64Array, o: number, axis: Float64Array, theta: number, cb: number, sb: number): void {
  const c = Math.cos(theta) * sb, s = Math.sin(theta) * sb;
  out[o] = cb * axis[0]! + c * axis[3]! + s * axis[6]!;
  out[o + 1] = cb * axis[1]! + c * axis[4]! + s * axis[7]!;
  out[o + 2] = cb * axis[2]! + c * axis[5]! + s * axis[8]!;
}

/** Sutherland–Hodgman against sx·X + sy·Y + d·W ≥ 0; returns the count written to out. */
function clipHomogeneous(src: Float64Array, n: number, out: Float64Array, sx: number, sy: number, d: number): number {
  let m = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const pa = sx * src[i * 3]! + sy * src[i * 3 + 1]! + d * src[i * 3 + 2]!;
    const pb = sx * src[j * 3]! + sy * src[j * 3 + 1]! + d * src[j * 3 + 2]!;
    if (pa >= 0) { out[m * 3] = src[i * 3]!; out[m * 3 + 1] = src[i * 3 + 1]!; out[m * 3 + 2] = src[i * 3 + 2]!; m++; }
    if ((pa >= 0) !== (pb >= 0)) {
      const t = pa / (pa - pb);
      for (let k = 0; k < 3; k++) out[m * 3 + k] = src[i * 3 + k]! + t * (src[j * 3 + k]! - src[i * 3 + k]!);
      m++;
    }
  }
  return m;
}

/** A screen polygon (X, Y, 1 triples) clipped to a·x + b·y + c ≥ 0. */
function clipPlane(src: Float64Array, n: number, out: Float64Array, a: number, b: number, c: number): number {
  return clipHomogeneous(src, n, out, a, b, c);
}

function signedArea(xy: Float64Array, a: number, n: number): number {
  let s = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    s += xy[(a + i) * 2]! * xy[(a + j) * 2 + 1]! - xy[(a + j) * 2]! * xy[(a + i) * 2 + 1]!;
  }
  return s / 2;
}
