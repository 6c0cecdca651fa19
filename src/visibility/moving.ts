/**
 * Shapes that move with the viewer — those in a Billboard, turned every
 * frame — in the exact order.
 *
 * Building them into the tree of free cuts would rebuild the tree at every
 * camera move, so the tree holds only the static shapes, and each frame
 * every moving shape that is in view is slotted into the static order the
 * traversal made. What decides its slot is what it may hide or be hidden
 * by: the static items whose cones from the eye meet its own (two bounding
 * spheres overlap on screen only then). For each of those, a separating
 * plane (visibility/support.ts, with the exact primitives) says which of
 * the two is nearer — the one on the eye's side. The shape goes right
 * after the last item behind it; that is right unless an item in front of
 * it comes earlier still (the static order, one of the right ones, put two
 * items that do not overlap each other the other way round). Then the run
 * of the static order from the first item in front of it to the last one
 * behind joins it in a cluster for the frame, below (`conflicts` counts
 * these). Moving shapes that share a slot are ordered among themselves the
 * same way.
 *
 * A moving shape that intersects a static item (a sign planted in the
 * ground, a sprite through a wall) has no separating plane from it: the two
 * become a cluster for the frame, with a BSP built in world space that
 * frame (peeling the small shape out of the large one, so a ground is not
 * cut up), drawn in the item's place. Moving shapes that meet the same
 * items share the cluster. Its build is bounded by the scene's budget; a
 * cluster that passes it is drawn sorted (ClusterBsp).
 *
 * A moving shape's own faces are drawn as a static shape's are: a convex
 * body back faces first, a mesh that is not through its object-space BSP,
 * which turning does not change.
 */

import { grow, room } from '../base/buffers.js';
import type { Mesh } from '../geometry/mesh.js';
import type { View } from '../pipeline/view.js';
import type { ShapeInstance } from '../scene/state.js';
import { ClusterBsp } from './bsp.js';
import type { ExactVisibility } from './exact.js';
import { separate } from './support.js';

/** A cluster of the frame: moving shapes and a run of the static order (draw positions `at` … `last`) they cannot be placed among. */
export interface MovingCluster {
  /** Where it is drawn: the first static position of its run (or, with none, the slot of its moving shapes). */
  at: number;
  /** The run's last static position; below `at`: no static items. */
  last: number;
  moving: ShapeInstance[];
  bsp: ClusterBsp | null;
}

const plane = new Float64Array(4);
/** Static items one frame looks at for all its moving shapes, and moving shapes one is tested against in its slot. */
const PLACE_BUDGET = 4_000_000;
const SLOT_TESTS = 64;
/** The share of the scene's work budget the frame's clusters of moving shapes may spend (SCENE_BUDGET is seconds' worth). */
const CLUSTER_SHARE = 0.05;

export class MovingShapes {
  /** This frame's moving shapes in view, in draw order, and the static draw position each is drawn before (count: after all). */
  ids = new Int32Array(16);
  at = new Int32Array(16);
  count = 0;
  /** Moving shapes that had no slot between what is behind them and what is in front (clustered with that run of the order), and pairs that intersect. */
  conflicts = 0;
  intersecting = 0;
  /** This frame's clusters of moving shapes with what they intersect, by draw position; and per static draw position, 1 when a cluster drew it. */
  clusters: MovingCluster[] = [];
  absorbed = new Uint8Array(64);
  /** Static positions a moving shape intersects, found by against(). */
  private readonly hits: number[] = [];
  /** Last frame's clusters' BSPs by their members (reused while nothing in them moved). */
  private built = new Map<string, ClusterBsp>();

  /** The moving shapes among `shapes` (none: the common case costs one pass), as of the scene's placementVersion. */
  private list: ShapeInstance[] | null = null;
  private listFor: readonly ShapeInstance[] | null = null;
  private listVersion = -1;

  place(x: ExactVisibility, view: View, shapes: readonly ShapeInstance[], meshes: readonly (Mesh | null)[], visible: Uint8Array, eps: number, version = 0): void {
    this.count = 0;
    this.conflicts = 0;
    this.intersecting = 0;
    if (this.clusters.length > 0) this.clusters = [];
    // which shapes move can change too (SceneState.settleAnimated), and then the placement version does
    if (this.listFor !== shapes || this.listVersion !== version) {
      this.listFor = shapes;
      this.listVersion = version;
      const list = shapes.filter((s) => s.moving);
      this.list = list.length > 0 ? list : null;
      // no static item is drawn in a moving shape's cluster any more
      this.absorbed.fill(0);
    }
    if (!this.list) return;
    const e = view.eye;
    // a frame's budget of static items looked at (thousands of moving shapes among thousands of static ones)
    let left = PLACE_BUDGET;
    for (const m of this.list) {
      if (!m.drawable || visible[m.id] !== 1 || !meshes[m.id] || meshes[m.id]!.faceCount === 0) continue;
      if ((left -= x.count) < 0) {
        // past the budget: drawn over the static order, and counted
        this.conflicts++;
        this.insert(m, x.count, shapes, e, eps);
        continue;
      }
      // after the last static item behind it, before the first in front
      let after = 0, before = x.count;
      const hits = this.hits;
      hits.length = 0;
      for (let k = 0; k < x.count; k++) {
        const item = x.order[k]!;
        const relation = this.against(m, x, item, shapes, e, eps);
        if (relation === 2) hits.push(k);
        else if (relation > 0) after = k + 1;
        else if (relation < 0 && k < before) before = k;
      }
      // something in front of it comes before something behind it: no slot is right. The run of the
      // static order from the first of those to the last joins it in a cluster for the frame (what is
      // drawn before and after the run keeps its place); so does a run that holds what it intersects
      let lo = Infinity, hi = -1;
      for (const k of hits) { if (k < lo) lo = k; if (k > hi) hi = k; }
      if (after > before) {
        this.conflicts++;
        lo = Math.min(lo, before);
        hi = Math.max(hi, after - 1);
      }
      if (hi >= 0) {
        this.join(m, lo, hi, lo);
        continue;
      }
      this.insert(m, after, shapes, e, eps);
    }
    this.orderMoving(shapes, e, eps);
    this.absorbInto();
    this.absorbed = room(this.absorbed, x.count);
    this.absorbed.fill(0, 0, x.count);
    if (this.clusters.length > 0) this.buildClusters(x, shapes, meshes, eps);
    else if (this.built.size > 0) this.built.clear();
  }

  /**
   * Puts moving shapes in a cluster with the run lo … hi of the static order
   * (hi < lo: none), drawn at `slot`; clusters whose runs meet it merge.
   */
  private join(m: ShapeInstance | readonly ShapeInstance[], lo: number, hi: number, slot: number): void {
    const into: MovingCluster = { at: Math.min(slot, hi >= lo ? lo : slot), last: hi, moving: Array.isArray(m) ? [...m] : [m as ShapeInstance], bsp: null };
    for (let i = 0; i < this.clusters.length; i++) {
      const c = this.clusters[i]!;
      const meets = c.last >= c.at && into.last >= into.at ? c.at <= into.last && into.at <= c.last : c.at === into.at;
      if (!meets) continue;
      into.at = Math.min(into.at, c.at);
      into.last = Math.max(into.last, c.last);
      for (const s of c.moving) into.moving.push(s);
      this.clusters.splice(i, 1);
      i = -1; // the grown run may meet another
    }
    this.clusters.push(into);
  }

  /**
   * Moving shapes in different slots are in the order of their slots: one
   * drawn after another it lies behind (where the two overlap on screen)
   * is wrong. Each such pair joins a cluster with the run of the static
   * order between their slots. At most SLOT_TESTS shapes before each are
   * looked at.
   */
  private orderMoving(shapes: readonly ShapeInstance[], e: Float64Array, eps: number): void {
    const n = this.count, ids = this.ids, at = this.at;
    let dropped = 0;
    for (let j = 1; j < n; j++) {
      const b = shapes[ids[j]!]!;
      for (let i = j - 1; i >= 0 && j - i <= SLOT_TESTS; i--) {
        if (ids[i]! < 0 || at[i] === at[j]) continue; // gone, or ordered within their slot already
        const a = shapes[ids[i]!]!;
        if (!conesMeet(a.bounds, b.bounds, e) || this.relation(a, b, e, eps) !== 1) continue;
        // b lies behind a but is drawn after it
        this.conflicts++;
        this.join([a, b], at[i]!, at[j]! - 1, at[i]!);
        ids[i] = -1;
        ids[j] = -1;
        dropped += 2;
        break;
      }
    }
    if (dropped === 0) return;
    let w = 0;
    for (let r = 0; r < n; r++) {
      if (ids[r]! < 0) continue;
      ids[w] = ids[r]!;
      at[w] = at[r]!;
      w++;
    }
    this.count = w;
  }

  /**
   * A moving shape whose slot falls inside a cluster's run (after its first
   * static item) would be drawn after the whole run: it joins the cluster.
   */
  private absorbInto(): void {
    if (this.clusters.length === 0 || this.count === 0) return;
    const ids = this.ids, at = this.at, shapes = this.listFor!;
    let w = 0;
    for (let r = 0; r < this.count; r++) {
      const slot = at[r]!;
      const c = this.clusters.find((k) => k.last >= k.at && slot > k.at && slot <= k.last);
      if (c) { c.moving.push(shapes[ids[r]!]!); continue; }
      ids[w] = ids[r]!;
      at[w] = slot;
      w++;
    }
    this.count = w;
  }

  /** Each cluster's BSP (the last frame's when its members have not moved), and the static positions it takes over. */
  private buildClusters(x: ExactVisibility, shapes: readonly ShapeInstance[], meshes: readonly (Mesh | null)[], eps: number): void {
    const built = new Map<string, ClusterBsp>();
    for (const c of this.clusters) {
      const members: ShapeInstance[] = [...c.moving];
      for (let k = c.at; k <= c.last; k++) {
        this.absorbed[k] = 1;
        const item = x.order[k]!, id = x.itemShape(item);
        if (id >= 0) members.push(shapes[id]!);
        else for (const m of x.clusters[x.itemCluster(item)]!.members) members.push(shapes[m]!);
      }
      members.sort((a, b) => a.id - b.id);
      const key = members.map((s) => `${s.id}:${s.placementVersion}:${meshes[s.id]!.faceCount}`).join(',');
      c.bsp = this.built.get(key) ?? new ClusterBsp(members.map((s) => ({ shape: s, mesh: meshes[s.id]! })), eps,
        { budget: (x.budget * CLUSTER_SHARE) / this.clusters.length });
      built.set(key, c.bsp);
    }
    this.clusters.sort((a, b) => a.at - b.at);
    this.built = built;
  }

  /**
   * Where static item `item` lies against moving shape m from the eye: 1
   * behind it, −1 in front, 0 neither (they do not overlap on screen), 2
   * they intersect.
   */
  private against(m: ShapeInstance, x: ExactVisibility, item: number, shapes: readonly ShapeInstance[], e: Float64Array, eps: number): number {
    const b = x.itemSphere(item);
    if (!conesMeet(m.bounds, b, e)) return 0;
    const id = x.itemShape(item);
    if (id >= 0) return this.relation(m, shapes[id]!, e, eps);
    let behind = false, front = false;
    for (const member of x.clusters[x.itemCluster(item)]!.members) {
      const s = shapes[member]!;
      if (!conesMeet(m.bounds, s.bounds, e)) continue;
      const r = this.relation(m, s, e, eps);
      if (r === 2) return 2;
      if (r > 0) behind = true;
      else if (r < 0) front = true;
    }
    // a cluster both behind and in front of the shape has no one place: they are ordered together
    if (behind && front) return 2;
    return behind ? 1 : front ? -1 : 0;
  }

  /** 1 when s is behind m from the eye, −1 when in front (by a separating plane), 2 when they intersect. */
  private relation(m: ShapeInstance, s: ShapeInstance, e: Float64Array, eps: number): number {
    if (separate(m, s, eps, plane)) {
      // m behind the plane, s in front: s is nearer when the eye is on its side
      const eyeSide = plane[0]! * e[0]! + plane[1]! * e[1]! + plane[2]! * e[2]! - plane[3]!;
      return eyeSide > 0 ? -1 : 1;
    }
    this.intersecting++;
    return 2;
  }

  /** Whether moving shape s is nearer than m where they overlap on screen (two that intersect: by centre depth). */
  private inFront(m: ShapeInstance, s: ShapeInstance, e: Float64Array, eps: number): boolean {
    if (!conesMeet(m.bounds, s.bounds, e)) return false;
    const r = this.relation(m, s, e, eps);
    return r === 2 ? distance2(s.bounds, e) < distance2(m.bounds, e) : r < 0;
  }

  /** Adds m at static position `at`, after the moving shapes already there that lie behind it. */
  private insert(m: ShapeInstance, at: number, shapes: readonly ShapeInstance[], e: Float64Array, eps: number): void {
    const n = this.count;
    this.ids = grow(this.ids, n + 1);
    this.at = grow(this.at, n + 1);
    let k = n, tests = 0;
    // past the shapes in later slots, and those in this slot that are in front of m (at most SLOT_TESTS of them)
    while (k > 0 && (this.at[k - 1]! > at
      || (this.at[k - 1]! === at && ++tests <= SLOT_TESTS && this.inFront(m, shapes[this.ids[k - 1]!]!, e, eps)))) k--;
    this.ids.copyWithin(k + 1, k, n);
    this.at.copyWithin(k + 1, k, n);
    this.ids[k] = m.id;
    this.at[k] = at;
    this.count = n + 1;
  }
}

/** The cones from the eye around two bounding spheres (x y z r) meet: they may overlap on screen. */
function conesMeet(a: Float64Array, b: Float64Array, e: Float64Array): boolean {
  const ax = a[0]! - e[0]!, ay = a[1]! - e[1]!, az = a[2]! - e[2]!;
  const bx = b[0]! - e[0]!, by = b[1]! - e[1]!, bz = b[2]! - e[2]!;
  const da = Math.hypot(ax, ay, az), db = Math.hypot(bx, by, bz);
  if (da <= a[3]! || db <= b[3]!) return true; // the eye inside one
  const angle = Math.acos(Math.max(-1, Math.min(1, (ax * bx + ay * by + az * bz) / (da * db))));
  return angle <= Math.asin(a[3]! / da) + Math.asin(b[3]! / db);
}

function distance2(b: Float64Array, e: Float64Array): number {
  const x = b[0]! - e[0]!, y = b[1]! - e[1]!, z = b[2]! - e[2]!;
  return x * x + y * y + z * z;
}
