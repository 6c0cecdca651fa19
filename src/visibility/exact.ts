/**
 * Exact visibility: a back-to-front order of the scene that is right for
 * intersecting and cyclically overlapping objects, computed once in world
 * space and only traversed per camera change.
 *
 * It uses what the geometry gives for free:
 *   - every X3D primitive is convex, and the faces of a convex body need no
 *     order among themselves — back-facing ones first, then front-facing
 *     ones, is right from any eye (a mesh that is not convex is a cluster
 *     of its own, below);
 *   - two disjoint convex bodies have a separating plane, and from the eye's
 *     side of it the far one can be drawn first without splitting anything.
 *
 * So the scene becomes a tree of free cuts: planes that split the shapes
 * into two groups without passing through any of them, found with the
 * shapes' exact support functions (visibility/support.ts), so the tree
 * holds at every tessellation level. Shapes that intersect are merged into
 * clusters first; a cluster is one leaf of the tree and gets its own BSP
 * over its faces (visibility/bsp-build.ts builds it, visibility/bsp.ts
 * holds it), the only place where anything is split. A group with no free
 * cut (a cyclic overlap) is merged into a cluster too.
 *
 * Rebuilding: the tree of free cuts is rebuilt when a shape moves, changes
 * size or geometry (a sweep over the shapes' boxes, a separating-plane test
 * per pair of overlapping boxes, and sorts per level); a cluster's BSP only
 * when one of its own shapes did, or changed tessellation level — with
 * 'auto' tessellation a zoom can do that, and the rebuild then happens in
 * that frame (its work budget bounds it). Materials, lights and viewpoints
 * rebuild nothing.
 *
 * Sharing and budgets: a cluster of one shape (a mesh that is not convex)
 * gets its BSP from its mesh, built once in the mesh's own coordinates and
 * traversed from each instance's eye, so a mesh USEd a thousand times is
 * split once. And one work budget bounds everything a prepare() builds —
 * the sweep, the separating planes, the tree of free cuts and every
 * cluster's BSP — however many shapes or clusters the scene has
 * (SCENE_BUDGET): a cluster the budget cannot cover is kept sorted for the
 * frame and built again in a later one, and a scene whose tree alone
 * passes its share (a hundred thousand shapes stacked in one place) is
 * drawn in painter's order (`fallback`).
 */

import { room } from '../base/buffers.js';
import type { Mesh } from '../geometry/mesh.js';
import * as mat4 from '../math/mat4.js';
import { sphereAround } from '../scene/bounds.js';
import type { SceneState, ShapeInstance } from '../scene/state.js';
import type { View } from '../pipeline/view.js';
import { ClusterBsp } from './bsp.js';
import { separate, support, supportCost, type SeparateWork } from './support.js';

/** Classification tolerance, relative to the size and distance from the origin of what is classified. */
const EPS = 1e-9;
/** Stored pair planes tried per tree node, beside the three axes. */
const PAIR_DIRECTIONS = 16;
/**
 * The work one prepare() may do, in the units of the BSP build's budget
 * (vertex coordinates read; a support point read counts three): a third
 * more than the visibility benchmark's largest scene, 300 groups of
 * intersecting primitives at 32 segments, reads in all, so that scene is
 * built whole in one prepare() (BENCHMARKS.md, "Exact visibility", has its
 * build time). Of it the tree of free cuts may take a fifth: a sane scene's
 * tree costs far less, and a pile of shapes all overlapping one another is
 * quadratic to sweep.
 */
export const SCENE_BUDGET = 1e9;
const TREE_SHARE = 0.2;

export interface Cluster {
  /** Shape ids, ascending. */
  readonly members: number[];
  /** World bounding sphere x y z r. */
  readonly bounds: Float64Array;
  bsp: ClusterBsp | null;
  /** The meshes and placement versions the BSP was built from. */
  meshes: (Mesh | null)[];
  versions: number[];
  /** Merged into a larger cluster: no longer drawn. */
  dead: boolean;
}

interface Item { readonly shape: number; readonly cluster: number; readonly bounds: Float64Array }

/** Counts for viewer.stats. */
export interface ExactStats {
  clusters: number;
  /** Fragments in all clusters' BSPs, and those beyond the input faces. */
  fragments: number;
  splits: number;
  /** Clusters whose BSP went over its work budget: kept whole, sorted by distance. */
  sorted: number;
  /** Cluster BSPs and free-cut trees built in the last prepare(). */
  rebuilds: number;
  /** Work the last prepare() did, against the budget. */
  work: number;
}

export class ExactVisibility {
  clusters: Cluster[] = [];
  readonly stats: ExactStats = { clusters: 0, fragments: 0, splits: 0, sorted: 0, rebuilds: 0, work: 0 };
  /**
   * The tree of free cuts went over the budget: the structure is empty and
   * the scene is drawn in painter's order until the shapes move again.
   */
  fallback = false;
  /** What is left of the budget in the prepare() under way, and what it has spent. */
  private left = 0;
  private spent = 0;
  /**
   * Set when the tree of free cuts passed its share of the budget: the
   * build stopped where it was, and prepare() clears what it made.
   */
  private treeOver = false;
  /** The clusters prepare() builds (reused). */
  private readonly stale: Cluster[] = [];
  /** Object-space BSPs of meshes that are clusters of their own, shared by every instance of the mesh. */
  private readonly meshBsps = new WeakMap<Mesh, ClusterBsp>();

  /** `budget`: the work one prepare() may do (default SCENE_BUDGET). */
  constructor(readonly budget: number = SCENE_BUDGET) {}
  /** World box of each item: min x, max x, min y, max y, min z, max z. */
  itemBox = new Float64Array(0);
  /** Per shape id: the cluster it belongs to, or −1. */
  clusterOf = new Int32Array(0);
  /** Tree: node planes, children (≥ 0 a node, < 0 the item −1 − ref), bounding spheres. */
  private nodePlane = new Float64Array(0);
  private nodeFront = new Int32Array(0);
  private nodeBack = new Int32Array(0);
  private nodeBounds = new Float64Array(0);
  private items: Item[] = [];
  /** The items as flat arrays, for traverse(): shape (−1 for a cluster), cluster (−1 for a shape), bounding sphere x y z r. */
  private itemShapes = new Int32Array(0);
  private itemClusters = new Int32Array(0);
  private itemBounds = new Float64Array(0);
  private root = 0;
  private builtVersion = -1;
  private stack = new Int32Array(64);
  /** Draw order of the last traversal: item indices. */
  order = new Int32Array(64);
  count = 0;
  /** Cluster fragment ids in draw order, and their stack. */
  fragments = new Uint32Array(256);
  private fragmentStack = new Int32Array(64);

  /**
   * Brings the structure up to date with the scene and the meshes chosen
   * for this frame (indexed by shape id; null where a shape is not drawn).
   */
  prepare(scene: SceneState, meshes: readonly (Mesh | null)[]): void {
    this.stats.rebuilds = 0;
    this.left = this.budget;
    this.spent = 0;
    if (scene.placementVersion !== this.builtVersion) {
      this.builtVersion = scene.placementVersion;
      this.stats.rebuilds++;
      this.fallback = false;
      this.treeOver = false;
      this.buildTree(scene, meshes);
      if (this.treeOver) {
        this.fallback = true;
        this.clear(scene);
      }
    }
    // The clusters to build, smallest first, each within what is left: the
    // many cheap ones are all built, and only the costliest can find the
    // budget spent — they are kept sorted for this frame and built in a
    // later one (a zoom that changes many clusters' tessellation at once
    // spreads their rebuilding over frames).
    const stale = this.stale;
    stale.length = 0;
    for (const c of this.clusters) {
      if (c.dead) continue;
      let old = !c.bsp || c.bsp.starved;
      for (let i = 0; i < c.members.length && !old; i++) {
        const s = scene.shapes[c.members[i]!]!;
        old = c.meshes[i] !== meshes[s.id] || c.versions[i] !== s.placementVersion;
      }
      if (old) stale.push(c);
    }
    if (stale.length > 1) {
      const faces = (c: Cluster): number => c.members.reduce((n, id) => n + (meshes[id]?.faceCount ?? 0), 0);
      stale.sort((a, b) => faces(a) - faces(b));
    }
    for (const c of stale) {
      c.bsp = this.bspOf(c, scene, meshes, Math.max(0, this.left));
      c.meshes = c.members.map((id) => meshes[id] ?? null);
      c.versions = c.members.map((id) => scene.shapes[id]!.placementVersion);
    }
    let splits = 0, fragments = 0, sorted = 0;
    let clusters = 0;
    for (const c of this.clusters) {
      if (c.dead) continue;
      clusters++;
      splits += c.bsp!.fragments - c.bsp!.facesIn;
      fragments += c.bsp!.fragments;
      if (c.bsp!.sorted) sorted++;
    }
    this.stats.sorted = sorted;
    this.stats.splits = splits;
    this.stats.fragments = fragments;
    this.stats.clusters = clusters;
    this.stats.work = this.spent;
  }

  /**
   * A cluster's BSP within `budget`: a mesh alone shares the one of its
   * mesh (object space), anything else is built in world space.
   */
  private bspOf(c: Cluster, scene: SceneState, meshes: readonly (Mesh | null)[], budget: number): ClusterBsp {
    if (c.members.length === 1) {
      const s = scene.shapes[c.members[0]!]!, mesh = meshes[s.id]!;
      const shared = this.meshBsps.get(mesh);
      // a shared BSP that had to be sorted for want of budget is tried again when there is more
      if (shared && (!shared.starved || budget <= shared.budget)) return shared;
      const h = s.hullBounds;
      const bsp = this.charge(new ClusterBsp([{ shape: s, mesh }], EPS * (h[3]! + Math.hypot(h[0]!, h[1]!, h[2]!)),
        { budget, objectSpace: true }));
      this.meshBsps.set(mesh, bsp);
      return bsp;
    }
    const members = c.members.map((id) => ({ shape: scene.shapes[id]!, mesh: meshes[id]! }));
    return this.charge(new ClusterBsp(members, EPS * (c.bounds[3]! + Math.hypot(c.bounds[0]!, c.bounds[1]!, c.bounds[2]!)), { budget }));
  }

  private charge(bsp: ClusterBsp): ClusterBsp {
    this.left -= bsp.work + bsp.peelWork;
    this.spent += bsp.work + bsp.peelWork;
    this.stats.rebuilds++;
    return bsp;
  }

  /**
   * Counts the tree's work against the budget. Past its share it sets
   * `treeOver` and returns true: the caller returns at once, and so does
   * each one above it, up to buildTree.
   */
  private spend(work: number): boolean {
    this.spent += work;
    this.left -= work;
    if (this.spent > TREE_SHARE * this.budget) {
      this.treeOver = true;
      return true;
    }
    return false;
  }

  /** No structure at all (the painter's-order fallback). */
  private clear(scene: SceneState): void {
    this.clusters = [];
    this.items = [];
    this.previous.clear();
    this.root = 0;
    this.itemShapes = new Int32Array(0);
    this.itemClusters = new Int32Array(0);
    this.itemBounds = new Float64Array(0);
    this.itemBox = new Float64Array(0);
    this.clusterOf = new Int32Array(scene.shapes.length).fill(-1);
    this.count = 0;
  }

  /**
   * Orders the items back to front for this view, leaving out subtrees
   * whose bounding sphere is outside the frustum and shapes not `visible`
   * (by shape id). Afterwards order[0..count) holds item indices;
   * itemShape/itemCluster say what each is.
   */
  traverse(view: View, visible: Uint8Array): void {
    this.count = 0;
    if (this.items.length === 0) return;
    this.order = room(this.order, this.items.length);
    const eye = view.eye, ex = eye[0]!, ey = eye[1]!, ez = eye[2]!;
    const np = this.nodePlane, nb = this.nodeBounds, stack = this.stack, itemShapes = this.itemShapes, ib = this.itemBounds;
    const fronts = this.nodeFront, backs = this.nodeBack, order = this.order;
    let top = 0;
    stack[top++] = this.root;
    while (top > 0) {
      const ref = stack[--top]!;
      if (ref < 0) {
        const item = -1 - ref, shape = itemShapes[item]!, q = item * 4;
        const shown = shape >= 0 ? visible[shape] === 1 : !view.sphereOutside(ib[q]!, ib[q + 1]!, ib[q + 2]!, ib[q + 3]!);
        if (shown) order[this.count++] = item;
        continue;
      }
      const q = ref * 4;
      if (view.sphereOutside(nb[q]!, nb[q + 1]!, nb[q + 2]!, nb[q + 3]!)) continue;
      const inFront = np[q]! * ex + np[q + 1]! * ey + np[q + 2]! * ez - np[q + 3]! > 0;
      // pushed near side first, so the far side is popped (drawn) first
      stack[top++] = inFront ? fronts[ref]! : backs[ref]!;
      stack[top++] = inFront ? backs[ref]! : fronts[ref]!;
    }
  }

  /** An item's world bounding sphere x y z r. */
  itemSphere(item: number): Float64Array {
    return this.items[item]!.bounds;
  }

  /** The classification tolerance for the scene last built. */
  get tolerance(): number {
    return this.eps;
  }

  /**
   * A shape's faces in draw order from the eye (ClusterBsp.traverse) into
   * `fragments`, from the BSP of its mesh built once in object space — for
   * a moving shape whose mesh is not convex; returns the values written.
   */
  shapeOrder(s: ShapeInstance, mesh: Mesh, view: View): number {
    const bsp = this.prepareMesh(s, mesh);
    this.fragments = room(this.fragments, bsp.fragments * 2);
    this.fragmentStack = room(this.fragmentStack, bsp.stackSize);
    const e = view.eye;
    mat4.transformPointInto(this.eye, 0, s.inverse, e[0]!, e[1]!, e[2]!);
    this.lastShapeBsp = bsp;
    return bsp.traverse(this.eye, this.fragments, 0, this.fragmentStack);
  }

  /**
   * The object-space BSP of a mesh that is a cluster of its own (or a
   * moving shape's), built now if it is not yet: a mesh the renderer knows
   * it will draw soon is prepared between frames.
   */
  prepareMesh(s: ShapeInstance, mesh: Mesh): ClusterBsp {
    let bsp = this.meshBsps.get(mesh);
    if (!bsp) {
      const h = s.hullBounds;
      bsp = new ClusterBsp([{ shape: s, mesh }], EPS * (h[3]! + Math.hypot(h[0]!, h[1]!, h[2]!)), { budget: this.budget, objectSpace: true });
      this.meshBsps.set(mesh, bsp);
    }
    return bsp;
  }

  /** Whether the object-space BSP of `mesh` is built already (prepareMesh, or a frame that drew it alone). */
  hasMeshOrder(mesh: Mesh): boolean {
    return this.meshBsps.has(mesh);
  }

  /** A world-space BSP's fragments in draw order from the eye into `fragments`; returns the values written. */
  orderOf(bsp: ClusterBsp, view: View): number {
    this.fragments = room(this.fragments, bsp.fragments * 2);
    this.fragmentStack = room(this.fragmentStack, bsp.stackSize);
    return bsp.traverse(view.eye, this.fragments, 0, this.fragmentStack);
  }

  /** The BSP the last shapeOrder() traversed. */
  lastShapeBsp: ClusterBsp | null = null;

  itemShape(item: number): number {
    return this.itemShapes[item]!;
  }

  itemCluster(item: number): number {
    return this.itemClusters[item]!;
  }

  /**
   * Fills `fragments` with a cluster's fragments in draw order, as runs
   * (ClusterBsp.traverse); returns the values written. An object-space BSP
   * is traversed from the eye in its instance's coordinates.
   */
  clusterOrder(cluster: number, view: View, shapes: readonly ShapeInstance[]): number {
    const c = this.clusters[cluster]!, bsp = c.bsp!;
    this.fragments = room(this.fragments, bsp.fragments * 2);
    this.fragmentStack = room(this.fragmentStack, bsp.stackSize);
    let eye = view.eye;
    if (bsp.objectSpace) {
      const e = view.eye;
      mat4.transformPointInto(this.eye, 0, shapes[c.members[0]!]!.inverse, e[0]!, e[1]!, e[2]!);
      eye = this.eye;
    }
    return bsp.traverse(eye, this.fragments, 0, this.fragmentStack);
  }

  /** The shape an object-space cluster BSP is drawn for (its one member), or null for a world-space one. */
  instanceOf(cluster: number, shapes: readonly ShapeInstance[]): ShapeInstance | null {
    const c = this.clusters[cluster]!;
    return c.bsp!.objectSpace ? shapes[c.members[0]!]! : null;
  }

  private readonly eye = new Float64Array(3);

  /**
   * The items, the clusters and the tree of free cuts over them. Running out
   * of the tree's share of the budget is a state, not an exception: spend()
   * sets `treeOver` and says so, and every step that spends returns at once,
   * up to here, so nothing more is read, counted or made; prepare() then
   * clears what the build had made.
   */
  private buildTree(scene: SceneState, meshes: readonly (Mesh | null)[]): void {
    // shapes that turn with the viewer are placed each frame instead (visibility/moving.ts)
    const shapes = scene.shapes.filter((s) => s.drawable && !s.moving && (meshes[s.id]?.faceCount ?? 0) > 0);
    const sceneBounds = scene.bounds();
    const eps = this.eps = EPS * (sceneBounds[3]! + Math.hypot(sceneBounds[0]!, sceneBounds[1]!, sceneBounds[2]!));

    // 1. Pairs whose boxes overlap (sweep and prune along x): intersecting
    //    ones join a cluster, the others keep the plane that separates them.
    const n = shapes.length;
    const box = new Float64Array(n * 6);
    // a support point read costs three coordinates, as the BSP's budget counts them
    const cost = shapes.map((s) => 3 * supportCost(s));
    const work: SeparateWork = { supports: 0 };
    for (let i = 0; i < n; i++) {
      const s = shapes[i]!;
      if (this.spend(6 * cost[i]!)) return;
      box[i * 6] = -support(s, -1, 0, 0); box[i * 6 + 1] = support(s, 1, 0, 0);
      box[i * 6 + 2] = -support(s, 0, -1, 0); box[i * 6 + 3] = support(s, 0, 1, 0);
      box[i * 6 + 4] = -support(s, 0, 0, -1); box[i * 6 + 5] = support(s, 0, 0, 1);
    }
    const byX = shapes.map((_, i) => i).sort((a, b) => box[a * 6]! - box[b * 6]! || a - b);
    const parent = shapes.map((_, i) => i);
    const find = (i: number): number => {
      while (parent[i] !== i) i = parent[i] = parent[parent[i]!]!;
      return i;
    };
    const pairDirs: { a: number; b: number; n: Float64Array }[] = [];
    const plane = new Float64Array(4);
    for (let u = 0; u < n; u++) {
      const i = byX[u]!;
      let swept = 0;
      for (let v = u + 1; v < n; v++) {
        const j = byX[v]!;
        // a pile of boxes that all overlap makes this quadratic: the budget stops it
        if ((++swept & 1023) === 0 && this.spend(4096)) return; // an iteration costs about four coordinates read
        if (box[j * 6]! > box[i * 6 + 1]! + eps) break;
        if (box[j * 6 + 2]! > box[i * 6 + 3]! + eps || box[i * 6 + 2]! > box[j * 6 + 3]! + eps) continue;
        if (box[j * 6 + 4]! > box[i * 6 + 5]! + eps || box[i * 6 + 4]! > box[j * 6 + 5]! + eps) continue;
        if (find(i) === find(j)) continue;
        work.supports = 0;
        const apart = separate(shapes[i]!, shapes[j]!, eps, plane, work);
        if (this.spend((work.supports * (cost[i]! + cost[j]!)) / 2)) return;
        if (apart) pairDirs.push({ a: i, b: j, n: plane.slice(0, 3) });
        else parent[find(i)] = find(j);
      }
    }

    // 2. Items: single shapes and clusters, each with its shapes.
    const groups = new Map<number, number[]>();
    for (let i = 0; i < n; i++) {
      const r = find(i);
      let g = groups.get(r);
      if (!g) groups.set(r, (g = []));
      g.push(i);
    }
    this.previous = new Map(this.clusters.map((c) => [c.members.join(','), c]));
    this.clusters = [];
    this.items = [];
    const itemOf = new Int32Array(n);
    const shapesOf: ShapeInstance[][] = [];
    const addItem = (members: ShapeInstance[]): number => {
      // a shape that is not convex needs a BSP of its own faces, even alone
      const cluster = members.length > 1 || !(meshes[members[0]!.id]?.convex ?? true) ? this.addCluster(members) : -1;
      const bounds = cluster >= 0 ? this.clusters[cluster]!.bounds : members[0]!.bounds;
      shapesOf.push(members);
      return this.items.push({ shape: cluster >= 0 ? -1 : members[0]!.id, cluster, bounds }) - 1;
    };
    for (const g of groups.values()) {
      const item = addItem(g.map((i) => shapes[i]!));
      for (const i of g) itemOf[i] = item;
    }
    // the separating directions known for each item's pairs
    const pairsOf: number[][] = this.items.map(() => []);
    pairDirs.forEach((p, k) => { pairsOf[itemOf[p.a]!]!.push(k); pairsOf[itemOf[p.b]!]!.push(k); });

    // 3. The tree of free cuts over the items.
    const planes: number[] = [], fronts: number[] = [], backs: number[] = [], bounds: number[] = [];
    const inSet = new Uint8Array(this.items.length);
    const lo = new Float64Array(this.items.length), hi = new Float64Array(this.items.length);
    const interval = (item: number, x: number, y: number, z: number): void => {
      let a = Infinity, b = -Infinity;
      for (const s of shapesOf[item]!) {
        if (this.spend(6 * supportCost(s))) return;
        a = Math.min(a, -support(s, -x, -y, -z));
        b = Math.max(b, support(s, x, y, z));
      }
      lo[item] = a;
      hi[item] = b;
    };
    // the node or item (−1 − item) for a set of items; of no use once treeOver is set
    const build = (set: number[]): number => {
      if (set.length === 1) return -1 - set[0]!;
      for (const it of set) inSet[it] = 1;
      const dirs: number[][] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
      for (let i = 0; i < set.length && dirs.length < 3 + PAIR_DIRECTIONS; i++) {
        for (const k of pairsOf[set[i]!]!) {
          const p = pairDirs[k]!, ia = itemOf[p.a]!, ib = itemOf[p.b]!;
          if (ia !== ib && inSet[ia] === 1 && inSet[ib] === 1) dirs.push([p.n[0]!, p.n[1]!, p.n[2]!]);
          if (dirs.length >= 3 + PAIR_DIRECTIONS) break;
        }
      }
      for (const it of set) inSet[it] = 0;
      let best: { back: number[]; front: number[]; plane: number[]; balance: number } | null = null;
      for (const [x, y, z] of dirs) {
        for (const it of set) {
          interval(it, x!, y!, z!);
          if (this.treeOver) return 0;
        }
        const sorted = set.slice().sort((a, b) => lo[a]! - lo[b]! || a - b);
        let reach = -Infinity;
        for (let k = 0; k + 1 < sorted.length; k++) {
          reach = Math.max(reach, hi[sorted[k]!]!);
          const next = lo[sorted[k + 1]!]!;
          if (reach > next + eps) continue;
          const balance = Math.abs(2 * (k + 1) - sorted.length);
          if (!best || balance < best.balance) {
            best = { back: sorted.slice(0, k + 1), front: sorted.slice(k + 1), plane: [x!, y!, z!, (reach + next) / 2], balance };
          }
        }
        if (best && best.balance <= 1) break;
      }
      if (!best) {
        // No free cut: a cyclic overlap (or one the candidates missed). One cluster.
        for (const it of set) {
          const c = this.items[it]!.cluster;
          if (c >= 0) this.clusters[c]!.dead = true;
        }
        return -1 - addItem(set.flatMap((it) => shapesOf[it]!));
      }
      const node = planes.length / 4;
      const b = sphereAround(set.map((it) => this.items[it]!.bounds));
      planes.push(...best.plane);
      bounds.push(b[0]!, b[1]!, b[2]!, b[3]!);
      fronts.push(0);
      backs.push(0);
      backs[node] = build(best.back);
      if (this.treeOver) return node;
      fronts[node] = build(best.front);
      return node;
    };
    const root = this.items.length > 0 ? build(this.items.map((_, i) => i)) : 0;
    if (this.treeOver) return;
    this.root = root;
    this.nodePlane = Float64Array.from(planes);
    this.nodeFront = Int32Array.from(fronts);
    this.nodeBack = Int32Array.from(backs);
    this.nodeBounds = Float64Array.from(bounds);
    this.stack = new Int32Array(2 * (fronts.length + 2));
    this.itemShapes = Int32Array.from(this.items, (it) => it.shape);
    this.itemClusters = Int32Array.from(this.items, (it) => it.cluster);
    this.itemBounds = new Float64Array(this.items.length * 4);
    this.items.forEach((it, k) => this.itemBounds.set(it.bounds, k * 4));
    this.itemBox = new Float64Array(this.items.length * 6);
    const slot = new Int32Array(scene.shapes.length).fill(-1);
    shapes.forEach((s, i) => { slot[s.id] = i; });
    this.items.forEach((it, k) => {
      const ids = it.cluster < 0 ? [it.shape] : this.clusters[it.cluster]!.members;
      for (let a = 0; a < 6; a += 2) {
        let lo = Infinity, hi = -Infinity;
        for (const id of ids) {
          lo = Math.min(lo, box[slot[id]! * 6 + a]!);
          hi = Math.max(hi, box[slot[id]! * 6 + a + 1]!);
        }
        this.itemBox[k * 6 + a] = lo;
        this.itemBox[k * 6 + a + 1] = hi;
      }
    });
    this.previous.clear(); // what was not reused goes
    this.clusterOf = new Int32Array(scene.shapes.length).fill(-1);
    this.clusters.forEach((c, i) => { if (!c.dead) for (const id of c.members) this.clusterOf[id] = i; });
  }

  private addCluster(shapes: ShapeInstance[]): number {
    const members = shapes.map((s) => s.id).sort((a, b) => a - b);
    // Reuse the BSP of an identical cluster from the last build.
    const old = this.previous.get(members.join(','));
    const cluster: Cluster = old ?? {
      members, bounds: sphereAround(shapes.map((s) => s.bounds)), bsp: null, meshes: [], versions: [], dead: false,
    };
    if (old) {
      sphereAround(shapes.map((s) => s.bounds), old.bounds);
      old.dead = false;
    }
    this.clusters.push(cluster);
    return this.clusters.length - 1;
  }

  private previous = new Map<string, Cluster>();
  private eps = 0;
}
