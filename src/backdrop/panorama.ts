/**
 * The bound Background's panorama (24.4.1): six images on the faces of a
 * cube about the viewer, infinitely far away, between the sky and ground
 * and the scene. Like the sky, the cube turns with the Background's
 * coordinate system (the rotation of the Transforms around it) and not
 * with the viewer's position: its corners are directions, carried to
 * homogeneous pixels without a translation, clipped in front of the eye
 * and to the picture, and each face is drawn as its image's pieces
 * (faces/texture.ts) — under perspective like any textured face, the image
 * clamped at its edges. Each image is seen the right way up from inside
 * the cube, as X_ITE and X3DOM draw it: front (−Z), back (+Z), left (−X)
 * and right (+X) with +Y up; top (+Y) with −Z up, seen from below; bottom
 * (−Y) with +Z up, seen from above. Unlit: no light over them.
 */

import type { ReadonlyMat4 } from '../math/mat4.js';
import type { Frame } from '../pipeline/frame.js';
import type { View } from '../pipeline/view.js';
import type { TextureImage } from '../scene/texture.js';
import { TextureFaces } from '../faces/texture.js';
import { BACKDROP } from './sky.js';

/**
 * Per side: its texture frame (O, S, T: the direction at (s, t) is
 * O + s·S + t·T) and its corners' (s, t), counter-clockwise seen from inside.
 */
const FRAMES = new Float64Array([
  -1, -1, -1, 2, 0, 0, 0, 2, 0, // front (−Z): s along +X, t along +Y
  1, -1, 1, -2, 0, 0, 0, 2, 0, // back (+Z): s along −X
  -1, -1, 1, 0, 0, -2, 0, 2, 0, // left (−X): s along −Z
  1, -1, -1, 0, 0, 2, 0, 2, 0, // right (+X): s along +Z
  -1, 1, -1, 2, 0, 0, 0, 0, 2, // top (+Y): s along +X, t along +Z
  -1, -1, 1, 2, 0, 0, 0, 0, -2, // bottom (−Y): s along +X, t along −Z
]);
const CORNERS = [0, 0, 1, 0, 1, 1, 0, 1];
/** The pieces' face numbers: past any band the sky draws. */
export const PANORAMA_FACE = 1 << 20;
/** The margin the cut to the picture leaves beyond its edges, px (as the sky's). */
const MARGIN = 1;

export class Panorama {
  private readonly tex = new TextureFaces();
  private readonly matrix = new Float64Array(16);
  private poly = new Float64Array(3 * 16);
  private spare = new Float64Array(3 * 16);

  /** Draws the images' pieces after the sky (`world`: the Background's coordinate system); returns the pieces drawn. */
  draw(frame: Frame, view: View, images: readonly (TextureImage | null)[], world: ReadonlyMat4, tolerance: number): number {
    const before = frame.count, m = this.matrix, vp = view.viewProjection;
    // directions: the Background's rotation (its axes, unit length), then the view and projection, with no translation
    for (let c = 0; c < 3; c++) {
      const ax = world[c * 4]!, ay = world[c * 4 + 1]!, az = world[c * 4 + 2]!, l = Math.hypot(ax, ay, az) || 1;
      for (let r = 0; r < 4; r++) m[c * 4 + r] = (vp[r]! * ax + vp[4 + r]! * ay + vp[8 + r]! * az) / l;
    }
    m[12] = m[13] = m[14] = m[15] = 0;
    this.tex.tolerance = tolerance;
    for (let k = 0; k < 6; k++) {
      const image = images[k];
      if (!image) continue;
      const n = this.face(k, view);
      if (n < 3) continue;
      frame.reserve(n);
      for (let i = 0; i < n; i++) frame.vertex(this.poly[i * 3]! / this.poly[i * 3 + 2]!, this.poly[i * 3 + 1]! / this.poly[i * 3 + 2]!);
      this.tex.beginImage(image, FRAMES, m, BACKDROP);
      this.tex.under(frame, k, 1, Infinity, PANORAMA_FACE + k);
      frame.discard();
    }
    this.tex.end();
    return frame.count - before;
  }

  /** Side k's corners in homogeneous pixels, clipped in front of the eye and to the picture, into this.poly; returns the count. */
  private face(k: number, view: View): number {
    const m = this.matrix, p = this.poly, o = k * 9;
    for (let i = 0; i < 4; i++) {
      const s = CORNERS[i * 2]!, t = CORNERS[i * 2 + 1]!;
      const x = FRAMES[o]! + s * FRAMES[o + 3]! + t * FRAMES[o + 6]!;
      const y = FRAMES[o + 1]! + s * FRAMES[o + 4]! + t * FRAMES[o + 7]!;
      const z = FRAMES[o + 2]! + s * FRAMES[o + 5]! + t * FRAMES[o + 8]!;
      p[i * 3] = m[0]! * x + m[4]! * y + m[8]! * z;
      p[i * 3 + 1] = m[1]! * x + m[5]! * y + m[9]! * z;
      p[i * 3 + 2] = m[3]! * x + m[7]! * y + m[11]! * z;
    }
    const w = view.width, h = view.height, g = MARGIN;
    // W ≥ a hair (in front of the eye), then the picture's four sides
    let n = this.clip(4, 0, 0, 1, -1e-9);
    n = this.clip(n, 1, 0, 0, g);
    n = this.clip(n, -1, 0, 0, w + g);
    n = this.clip(n, 0, 1, 0, g);
    return this.clip(n, 0, -1, 0, h + g);
  }

  /** this.poly (n points) clipped to sx·X + sy·Y + sw·W + d·W ≥ 0 (d·W for the sides, sw = 1 and d < 0 for the eye); returns the count. */
  private clip(n: number, sx: number, sy: number, sw: number, d: number): number {
    if (this.spare.length < (n + 2) * 3) this.spare = new Float64Array((n + 8) * 3);
    const src = this.poly, out = this.spare;
    const side = (i: number): number => (sw === 1 ? src[i * 3 + 2]! + d : sx * src[i * 3]! + sy * src[i * 3 + 1]! + d * src[i * 3 + 2]!);
    let m = 0;
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n, a = side(i), b = side(j);
      if (a >= 0) { out[m * 3] = src[i * 3]!; out[m * 3 + 1] = src[i * 3 + 1]!; out[m * 3 + 2] = src[i * 3 + 2]!; m++; }
      if ((a >= 0) !== (b >= 0)) {
        const t = a / (a - b);
        for (let c = 0; c < 3; c++) out[m * 3 + c] = src[i * 3 + c]! + t * (src[j * 3 + c]! - src[i * 3 + c]!);
        m++;
      }
    }
    this.poly = out;
    this.spare = src;
    return m;
  }
}
