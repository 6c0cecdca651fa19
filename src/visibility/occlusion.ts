/**
 * Hidden-object removal: a shape or cluster whose whole picture lies inside
 * the silhouette of a nearer opaque, filled, closed convex shape is not drawn.
 *
 * "Nearer" comes from the exact order for free: when B follows A in the
 * back-to-front order of the tree of separating planes, a plane has A on
 * its far side and B on the eye's side, so wherever a ray from the eye
 * meets both it meets B first. B hides A entirely when A's projection lies
 * inside B's, which is the convex hull of B's projected vertices (B convex,
 * closed and wholly in front of the eye). A's projection is bounded by the
 * screen rectangle of its world box; the test asks that rectangle's four
 * corners to be inside B's hull.
 *
 * Only the few largest candidates on screen are tried as occluders, and
 * only when the scene has enough items for the test to pay.
 */

import { room } from '../base/buffers.js';
import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { View } from '../pipeline/view.js';
import type { ShapeInstance } from '../scene/state.js';
import type { ExactVisibility } from './exact.js';

/** Occluders tried per frame, and the fewest items worth the test. */
const OCCLUDERS = 4;
const MIN_ITEMS = 8;
/** Smallest occluder radius on screen worth trying, in pixels. */
const MIN_RADIUS_PX = 24;

export class Occlusion {
  /** Per position in the draw order: 1 when hidden this frame. */
  hidden = new Uint8Array(64);
  private hull = new Float64Array(512);
  private points = new Float64Array(512);
  /** Per position in the draw order: screen rectangles (x0 y0 x1 y1) and 0 unknown / 1 known / 2 unusable. */
  private rects = new Float64Array(256);
  private readonly xy = new Float64Array(2);
  private rectState = new Uint8Array(64);
  private readonly matrix = mat4.create();
  private readonly candidates = new Int32Array(OCCLUDERS);
  private readonly radii = new Float64Array(OCCLUDERS);

  /**
   * Marks hidden[i] for the items at positions i of x.order; returns the
   * number of shapes hidden that had passed frustum culling (`visible`).
   */
  run(x: ExactVisibility, view: View, shapes: readonly ShapeInstance[], meshes: readonly (Mesh | null)[], visible: Uint8Array): number {
    const n = x.count;
    if (this.hidden.length < n) {
      this.hidden = room(this.hidden, n);
      this.rectState = room(this.rectState, n);
      this.rects = room(this.rects, 4 * n);
    }
    this.hidden.fill(0, 0, n);
    if (n < MIN_ITEMS) return 0;
    this.rectState.fill(0, 0, n);
    // the largest closed, opaque, convex shapes on screen
    const cand = this.candidates, radii = this.radii;
    cand.fill(-1);
    radii.fill(0);
    const eye = view.eye;
    for (let i = 0; i < n; i++) {
      const id = x.itemShape(x.order[i]!);
      if (id < 0) continue;
      const s = shapes[id]!;
      // a shape that is not filled (FillProperties) shows what is behind it between its hatch lines
      if (s.material.transparency > 0 || !s.fill.filled || !closed(s)) continue;
      const b = s.bounds;
      const d = Math.hypot(b[0]! - eye[0]!, b[1]! - eye[1]!, b[2]! - eye[2]!);
      const r = (view.focal * b[3]!) / Math.max(d, 1e-300);
      if (r < MIN_RADIUS_PX) continue;
      for (let k = 0; k < OCCLUDERS; k++) {
        if (r > radii[k]!) {
          for (let j = OCCLUDERS - 1; j > k; j--) { radii[j] = radii[j - 1]!; cand[j] = cand[j - 1]!; }
          radii[k] = r;
          cand[k] = i;
          break;
        }
      }
    }
    let occluded = 0;
    for (let k = 0; k < OCCLUDERS; k++) {
      const j = cand[k]!;
      if (j < 0 || this.hidden[j] === 1) continue;
      const id = x.itemShape(x.order[j]!);
      const h = this.silhouette(shapes[id]!, meshes[id]!, view);
      if (h < 3) continue;
      for (let i = 0; i < j; i++) {
        if (this.hidden[i] === 1 || !this.screenRect(x, i, view)) continue;
        const r = this.rects, q = i * 4;
        if (this.inside(h, r[q]!, r[q + 1]!) && this.inside(h, r[q + 2]!, r[q + 1]!)
          && this.inside(h, r[q + 2]!, r[q + 3]!) && this.inside(h, r[q]!, r[q + 3]!)) {
          this.hidden[i] = 1;
          const item = x.order[i]!, c = x.itemCluster(item);
          if (c < 0) occluded += visible[x.itemShape(item)]!;
          else for (const m of x.clusters[c]!.members) occluded += visible[m]!;
        }
      }
    }
    return occluded;
  }

  /**
   * The convex hull of the shape's projected vertices into `hull` (x y,
   * counter-clockwise), by gift wrapping (Jarvis 1973): no sort, no
   * allocation, and few steps, since a primitive's outline has few vertices
   * next to its mesh. Returns its size, 0 when part of the shape is behind
   * the near plane.
   */
  private silhouette(s: ShapeInstance, mesh: Mesh, view: View): number {
    const nv = mesh.vertexCount;
    this.points = room(this.points, nv * 2);
    this.hull = room(this.hull, (nv + 2) * 2);
    const m = mat4.multiply(this.matrix, view.viewProjection, s.object), pos = mesh.positions, pts = this.points;
    const m0 = m[0]!, m4 = m[4]!, m8 = m[8]!, m12 = m[12]!;
    const m1 = m[1]!, m5 = m[5]!, m9 = m[9]!, m13 = m[13]!;
    const m3 = m[3]!, m7 = m[7]!, m11 = m[11]!, m15 = m[15]!;
    let start = 0;
    for (let v = 0; v < nv; v++) {
      const x = pos[v * 3]!, y = pos[v * 3 + 1]!, z = pos[v * 3 + 2]!;
      const W = m3 * x + m7 * y + m11 * z + m15;
      if (!(W > view.near)) return 0;
      const px = (m0 * x + m4 * y + m8 * z + m12) / W, py = (m1 * x + m5 * y + m9 * z + m13) / W;
      pts[v * 2] = px;
      pts[v * 2 + 1] = py;
      if (px < pts[start * 2]! || (px === pts[start * 2]! && py < pts[start * 2 + 1]!)) start = v;
    }
    const hull = this.hull;
    let h = 0, p = start;
    do {
      hull[h * 2] = pts[p * 2]!;
      hull[h * 2 + 1] = pts[p * 2 + 1]!;
      h++;
      const px = pts[p * 2]!, py = pts[p * 2 + 1]!;
      let q = p === 0 ? 1 : 0;
      for (let r = 0; r < nv; r++) {
        const qx = pts[q * 2]! - px, qy = pts[q * 2 + 1]! - py, rx = pts[r * 2]! - px, ry = pts[r * 2 + 1]! - py;
        const c = qx * ry - qy * rx;
        // r lies clockwise of p→q, or on that line and farther: q is not the next corner
        if (c < 0 || (c === 0 && rx * rx + ry * ry > qx * qx + qy * qy)) q = r;
      }
      p = q;
    } while (p !== start && h <= nv);
    return h <= nv ? h : 0;
  }

  /** True when (x, y) is inside the hull's h vertices (counter-clockwise in screen axes). */
  private inside(h: number, x: number, y: number): boolean {
    const p = this.hull;
    for (let i = 0; i < h; i++) {
      const j = i + 1 < h ? i + 1 : 0;
      if ((p[j * 2]! - p[i * 2]!) * (y - p[i * 2 + 1]!) - (p[j * 2 + 1]! - p[i * 2 + 1]!) * (x - p[i * 2]!) < 0) return false;
    }
    return true;
  }

  /**
   * The screen rectangle of the world box of the item at draw position i,
   * computed once per frame; false when part of it is behind the near plane.
   */
  private screenRect(x: ExactVisibility, i: number, view: View): boolean {
    if (this.rectState[i] !== 0) return this.rectState[i] === 1;
    const item = x.order[i]!, b = x.itemBox, m = view.viewProjection, r = this.rects, q = i * 4, xy = this.xy;
    r[q] = r[q + 1] = Infinity;
    r[q + 2] = r[q + 3] = -Infinity;
    this.rectState[i] = 2;
    for (let c = 0; c < 8; c++) {
      const wx = b[item * 6 + (c & 1)]!, wy = b[item * 6 + 2 + ((c >> 1) & 1)]!, wz = b[item * 6 + 4 + (c >> 2)]!;
      if (!(mat4.projectInto(xy, 0, m, wx, wy, wz) > view.near)) return false;
      const sx = xy[0]!, sy = xy[1]!;
      if (sx < r[q]!) r[q] = sx;
      if (sx > r[q + 2]!) r[q + 2] = sx;
      if (sy < r[q + 1]!) r[q + 1] = sy;
      if (sy > r[q + 3]!) r[q + 3] = sy;
    }
    this.rectState[i] = 1;
    return true;
  }
}

/** A primitive with every part present: its faces enclose it. */
function closed(s: ShapeInstance): boolean {
  const g = s.geometry;
  switch (g.nodeType) {
    case 'Box': case 'Sphere': return true;
    case 'Cylinder': return g.side && g.top && g.bottom;
    case 'Cone': return g.side && g.bottom;
    default: return false;
  }
}
