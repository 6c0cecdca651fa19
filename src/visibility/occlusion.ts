/**
 * Hidden-object removal: a shape or cluster whose whole picture lies inside
 * the silhouette of a nearer opaque, closed convex shape is not drawn.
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
  private sortIndex = new Uint32Array(256);
  private readonly rect = new Float64Array(4);
  private readonly candidates = new Int32Array(OCCLUDERS);
  private readonly radii = new Float64Array(OCCLUDERS);

  /**
   * Marks hidden[i] for the items at positions i of x.order; returns the
   * number of shapes hidden.
   */
  run(x: ExactVisibility, view: View, shapes: readonly ShapeInstance[], meshes: readonly (Mesh | null)[]): number {
    const n = x.count;
    if (this.hidden.length < n) this.hidden = new Uint8Array(n * 2);
    this.hidden.fill(0, 0, n);
    if (n < MIN_ITEMS) return 0;
    // the largest closed, opaque, convex shapes on screen
    const cand = this.candidates, radii = this.radii;
    cand.fill(-1);
    radii.fill(0);
    const eye = view.eye;
    for (let i = 0; i < n; i++) {
      const id = x.itemShape(x.order[i]!);
      if (id < 0) continue;
      const s = shapes[id]!;
      if (s.material.transparency > 0 || !closed(s)) continue;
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
        if (this.hidden[i] === 1 || !this.screenRect(x, x.order[i]!, view)) continue;
        const r = this.rect;
        if (this.inside(h, r[0]!, r[1]!) && this.inside(h, r[2]!, r[1]!)
          && this.inside(h, r[2]!, r[3]!) && this.inside(h, r[0]!, r[3]!)) {
          this.hidden[i] = 1;
          const item = x.order[i]!, c = x.itemCluster(item);
          occluded += c >= 0 ? x.clusters[c]!.members.length : 1;
        }
      }
    }
    return occluded;
  }

  /** Convex hull of the shape's projected vertices into `hull` (x y, counter-clockwise); its size, 0 if unusable. */
  private silhouette(s: ShapeInstance, mesh: Mesh, view: View): number {
    const nv = mesh.vertexCount;
    if (this.points.length < nv * 2) {
      this.points = new Float64Array(nv * 4);
      this.hull = new Float64Array(nv * 4 + 4);
    }
    if (this.sortIndex.length < nv) this.sortIndex = new Uint32Array(nv * 2);
    const m = view.viewProjection, o = s.object, pos = mesh.positions, pts = this.points;
    for (let v = 0; v < nv; v++) {
      const x = pos[v * 3]!, y = pos[v * 3 + 1]!, z = pos[v * 3 + 2]!;
      const wx = o[0]! * x + o[4]! * y + o[8]! * z + o[12]!;
      const wy = o[1]! * x + o[5]! * y + o[9]! * z + o[13]!;
      const wz = o[2]! * x + o[6]! * y + o[10]! * z + o[14]!;
      const W = m[3]! * wx + m[7]! * wy + m[11]! * wz + m[15]!;
      if (!(W > view.near)) return 0;
      pts[v * 2] = (m[0]! * wx + m[4]! * wy + m[8]! * wz + m[12]!) / W;
      pts[v * 2 + 1] = (m[1]! * wx + m[5]! * wy + m[9]! * wz + m[13]!) / W;
    }
    // Andrew's monotone chain over the points sorted by x, then y.
    const index = this.sortIndex.subarray(0, nv);
    for (let v = 0; v < nv; v++) index[v] = v;
    sorting = pts;
    index.sort(byPosition);
    const hull = this.hull;
    let h = 0;
    for (let pass = 0; pass < 2; pass++) {
      const floor = h;
      for (let k = 0; k < nv; k++) {
        const v = index[pass === 0 ? k : nv - 1 - k]!;
        const px = pts[v * 2]!, py = pts[v * 2 + 1]!;
        while (h - floor >= 2 && cross(hull[(h - 2) * 2]!, hull[(h - 2) * 2 + 1]!, hull[(h - 1) * 2]!, hull[(h - 1) * 2 + 1]!, px, py) <= 0) h--;
        hull[h * 2] = px;
        hull[h * 2 + 1] = py;
        h++;
      }
      h--; // the last point of each chain starts the other
    }
    return h;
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

  /** Screen rectangle of an item's world box into rect; false when part of it is behind the near plane. */
  private screenRect(x: ExactVisibility, item: number, view: View): boolean {
    const b = x.itemBox, m = view.viewProjection, r = this.rect;
    r[0] = r[1] = Infinity;
    r[2] = r[3] = -Infinity;
    for (let c = 0; c < 8; c++) {
      const wx = b[item * 6 + (c & 1)]!, wy = b[item * 6 + 2 + ((c >> 1) & 1)]!, wz = b[item * 6 + 4 + (c >> 2)]!;
      const W = m[3]! * wx + m[7]! * wy + m[11]! * wz + m[15]!;
      if (!(W > view.near)) return false;
      const sx = (m[0]! * wx + m[4]! * wy + m[8]! * wz + m[12]!) / W;
      const sy = (m[1]! * wx + m[5]! * wy + m[9]! * wz + m[13]!) / W;
      if (sx < r[0]!) r[0] = sx;
      if (sx > r[2]!) r[2] = sx;
      if (sy < r[1]!) r[1] = sy;
      if (sy > r[3]!) r[3] = sy;
    }
    return true;
  }
}

let sorting = new Float64Array(0);
const byPosition = (a: number, b: number): number =>
  sorting[a * 2]! - sorting[b * 2]! || sorting[a * 2 + 1]! - sorting[b * 2 + 1]!;

function cross(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/** A primitive with every part present: its faces enclose it. */
function closed(s: ShapeInstance): boolean {
  const g = s.geometry;
  switch (g.nodeType) {
    case 'Box': case 'Sphere': return true;
    case 'Cylinder': return g.side && g.top && g.bottom;
    case 'Cone': return g.side && g.bottom;
  }
}
