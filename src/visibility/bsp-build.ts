/**
 * The build of a binary space partition (Fuchs, Kedem & Naylor 1980) of
 * one cluster of intersecting objects, in world space from their faces:
 * the pieces it starts from, peeling, the choice of splitters and the
 * budgets that bound it. What a frame uses — the tree frozen into flat
 * arrays and traversed, one plane read per node for a camera change — is
 * ClusterBsp, in ./bsp.ts.
 *
 * The tree is built over convex pieces rather than bare polygons. A piece
 * is the part of one convex object's surface on one side of the planes
 * above it (a face of a mesh that is not convex is a piece by itself);
 * its faces lie on the boundary of a convex body, so they need no order
 * among themselves — the back-facing ones first, then the front-facing
 * ones, is right from every eye position. A node is only needed where two
 * pieces meet, and the tree stops as soon as a cell holds one piece. A
 * face cut by a splitter becomes two fragments that keep their face's
 * identity (shape, face), so they are shaded as the face and drawn without
 * the edge between them.
 *
 * One more free order: when every other piece of a cell lies inside the
 * convex body of one piece Y (tested on Y's whole tessellated object), the
 * cell needs no plane at all — Y's back-facing faces, then the rest, then
 * Y's front-facing faces, since any ray meets Y's front before and its back
 * after everything inside.
 *
 * The splitters make such nests: a cell is peeled into one of its pieces,
 * Y, by cutting off what pokes out of Y's object with Y's own face planes,
 * deepest poke first, until the rest nests in Y. What is cut off lies in
 * front of Y's plane, where Y is not, and is usually one piece. Y is the
 * piece that costs fewest cuts. A small shape poking into a large one is
 * then cut a few times by the large one's planes, instead of the large
 * one's faces being cut along every plane of the small one: on the
 * visibility benchmark's grids of intersecting primitives this keeps
 * clearly fewer fragments than choosing each splitter by a score of the
 * work it leaves (BENCHMARKS.md, "How clusters are split", has the
 * counts). That score still chooses where peeling does not fit: cells
 * mostly of single faces of meshes that are not convex, and past peeling's
 * work budget.
 *
 * Classification uses a tolerance `eps` relative to the cluster's size: a
 * vertex within eps of a plane is on it, and faces on a splitter's plane
 * stay at its node, drawn between the two sides in a fixed order, so
 * coplanar faces resolve the same way in every frame.
 *
 * Everything a build keeps while it runs — what it has read against its
 * budgets, the splitters and nodes made so far, scratch — is held by one
 * Build, made for that build alone; ClusterBsp keeps only the nodes and
 * splitters it leaves.
 */

import { worldFaces, type BspMember, type Fragment } from './fragments.js';

interface Hull {
  readonly planes: Float64Array;
  /** The plane to try first when testing containment. */
  hint: number;
}

interface Piece {
  readonly frags: Fragment[];
  /** The whole object the piece is part of: its world face planes (a b c d each). */
  readonly hull: Hull;
  /** A ball around the piece's vertices: centre x y z, radius. */
  readonly ball: Float64Array;
}

function piece(frags: Fragment[], hull: Hull): Piece {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (const g of frags) {
    const p = g.pts;
    for (let k = 0; k < p.length; k += 3) {
      const x = p[k]!, y = p[k + 1]!, z = p[k + 2]!;
      if (x < x0) x0 = x; if (x > x1) x1 = x;
      if (y < y0) y0 = y; if (y > y1) y1 = y;
      if (z < z0) z0 = z; if (z > z1) z1 = z;
    }
  }
  const ball = Float64Array.of((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2, Math.hypot(x1 - x0, y1 - y0, z1 - z0) / 2);
  return { frags, hull, ball };
}

const FRONT = 1, BACK = 2, SPLIT = 3, ON = 0;
/** What classify says instead of a side when the vertices it would read take the build past its work budget. */
const OVER = 4;
/**
 * Vertex coordinates peeling may read per face of the cluster, and in all:
 * past that the build goes on with the sampled choice alone, so peeling
 * never makes a cluster fall back to the sorted order.
 */
const PEEL_PER_FACE = 20_000, PEEL_CAP = 5e7;
/**
 * The build's work budget, in vertex coordinates read: per face, well above
 * what any cluster of the random test scenes reads; the cap bounds what any
 * one cluster may cost, however many faces it has.
 */
const BUDGET_PER_FACE = 30_000, BUDGET_FLOOR = 1e6, BUDGET_CAP = 1e8;
/** Node kinds: a splitting plane, a leaf, a nest (own fragments around one child), and the sorted fallback. */
export const PLANE = 0, LEAF = 1, NEST = 2, SORTED = 3;

/** Beyond this depth a cell is drawn as it is (only degenerate input gets there). */
const MAX_DEPTH = 400;
/** Face planes sampled per node as splitter candidates, spread over its pieces (at least one per piece, beside each piece's hint). */
const CANDIDATES = 12;
/** Faces per piece a splitter's score is estimated from (the stride rounds down, so up to twice this). */
const SCORE_SAMPLE = 24;

/** A node while the tree is built: its plane (PLANE only), children (−1 for none) and own fragments. */
export interface TreeNode {
  readonly kind: number;
  readonly plane: number[] | null;
  front: number;
  back: number;
  readonly frags: Fragment[];
}

/** The one node of a build that went over its budget or was never begun: its faces whole, in the order they came. */
export function sortedNode(frags: Fragment[]): TreeNode {
  return { kind: SORTED, plane: null, front: -1, back: -1, frags };
}

/**
 * What a build of `facesIn` faces may read, splitting and peeling, when the
 * caller gives it `given`; whether it is begun at all (not when it cannot
 * fit: `hopeless`); and whether it gets less than its own budgets. When the
 * caller allows less than both of those, the two share what it allows, and
 * the build is marked starved (a later build with more would not be the
 * same).
 */
export function budgets(given: number, facesIn: number, least: number): { split: number; peel: number; hopeless: boolean; starved: boolean } {
  const limit = Math.min(given, BUDGET_CAP, Math.max(BUDGET_FLOOR, BUDGET_PER_FACE * facesIn));
  const hopeless = limit <= 0 || least > limit;
  const ownLimit = Math.min(BUDGET_CAP, Math.max(BUDGET_FLOOR, BUDGET_PER_FACE * facesIn));
  const ownPeel = Math.min(PEEL_CAP, PEEL_PER_FACE * facesIn);
  const short = given < ownLimit + ownPeel;
  const peel = short ? Math.min(ownPeel, Math.max(0, given / 2)) : ownPeel;
  const split = short ? Math.min(ownLimit, given - peel) : ownLimit;
  return { split, peel, hopeless, starved: short && (!hopeless || least <= ownLimit) };
}

/**
 * The pieces a cluster's build starts from: a convex member's faces make
 * one piece, a member that is not convex one piece per face (the tests run
 * a Build on them directly, as ClusterBsp does).
 */
export function piecesOf(members: readonly BspMember[], objectSpace: boolean): Piece[] {
  const pieces: Piece[] = [];
  for (const m of members) {
    const frags = worldFaces(m.shape, m.mesh, objectSpace);
    if (m.mesh.convex) {
      const planes = new Float64Array(frags.length * 4);
      frags.forEach((g, i) => { planes[i * 4] = g.a; planes[i * 4 + 1] = g.b; planes[i * 4 + 2] = g.c; planes[i * 4 + 3] = g.d; });
      pieces.push(piece(frags, { planes, hint: 0 }));
    } else {
      // A mesh that is not convex: each face is a piece of its own, whose
      // "object" is the half-space behind its plane (what lies there is
      // drawn before the face when the face is seen from the front, after
      // it from the back — the nest order, right for one face too).
      for (const g of frags) pieces.push(piece([g], { planes: Float64Array.of(g.a, g.b, g.c, g.d), hint: 0 }));
    }
  }
  return pieces;
}

/** A peeling in progress: the object the others are made to nest in, and those of its planes they may still poke out of. */
interface Peel {
  readonly hull: Hull | null;
  readonly planes: Int32Array | null;
  /** The splitter this cell gets. */
  readonly plane: number[];
  /** Faces the needed planes cut, summed: what choosing Y is judged by. */
  readonly cost: number;
}

/**
 * One build of a cluster's tree, with all it keeps while it runs: the work
 * read against its budgets, the splitters and nodes made so far, and
 * scratch for splitting. No two builds share any of it, so a build can be
 * run while another is under way, and each step can be run on its own.
 *
 * Running out of budget is a state, not an exception. The step whose reads
 * take `work` past the budget sets `over` and returns at once (classify
 * answers OVER; the others whatever is at hand), and every step that called
 * one that reads under the budget tests `over` straight after and returns
 * too, so once it is set nothing more is read, cut or added: the build
 * stands where the budget ran out, `work` and `cuts` included, and run()
 * gives the sorted fallback instead of the nodes.
 */
export class Build {
  /** Vertex coordinates read under the work budget (nesting, scoring and splitting), and those peeling read under its own. */
  work = 0;
  peelWork = 0;
  /** Set when `work` passed the budget: the build has stopped. */
  over = false;
  /** The splitters made, each twice: facing its front side, then facing its back (ClusterBsp.cutPlanes). */
  readonly cuts: number[] = [];
  readonly nodes: TreeNode[] = [];
  /** Signed distances of the vertices of the fragment being split (splitInto), grown as larger ones come. */
  private sides = new Float64Array(64);

  /**
   * `eps`: a vertex within it of a plane is on the plane. `budget`: the
   * most vertex coordinates nesting, scoring and splitting may read before
   * the build stops; `peelBudget`: those peeling may read before it is
   * left to the score.
   */
  constructor(private readonly eps: number, private readonly budget: number, private readonly peelBudget: number) {}

  /**
   * The tree of the pieces, root first (no nodes for no pieces), or when
   * the build went over its budget, one SORTED node holding every piece's
   * faces as they came.
   */
  run(pieces: Piece[]): TreeNode[] {
    if (pieces.length === 0) return this.nodes;
    this.cell(pieces, 0, null);
    if (this.over) {
      this.nodes.length = 0;
      this.nodes.push(sortedNode(pieces.flatMap((p) => p.frags)));
    }
    return this.nodes;
  }

  /** Adds the node of a cell and those below it; returns its index (of no use once over budget). */
  private cell(cell: Piece[], depth: number, plan: Peel | null): number {
    const nodes = this.nodes, index = nodes.length;
    if (cell.length <= 1 || depth >= MAX_DEPTH) return this.leaf(cell);
    const outer = this.nestOuter(cell);
    if (this.over) return index;
    if (outer >= 0) {
      nodes.push({ kind: NEST, plane: null, front: -1, back: -1, frags: cell[outer]!.frags });
      nodes[index]!.front = this.cell(cell.filter((_, i) => i !== outer), depth + 1, null);
      return index;
    }
    let peel = this.choose(cell, plan);
    if (this.over) return index;
    if (!peel) return this.leaf(cell);
    // the splitter facing each side, for the edges it cuts (Fragment.edges)
    const cut = this.cuts.length / 4;
    let parts = this.divide(cell, peel.plane, cut);
    if (!parts) return index;
    if (peel.hull && parts.on.length === 0 && (parts.fronts.length === 0 || parts.backs.length === 0)) {
      // A peeling plane that left the cell whole: a face bent out of its
      // own plane by more than eps (meshes pass as convex within a looser
      // tolerance) can poke out in front. The score decides this cell.
      const plane = this.chooseSplitter(cell);
      if (this.over) return index;
      if (!plane) return this.leaf(cell);
      peel = { hull: null, planes: null, plane, cost: 0 };
      parts = this.divide(cell, plane, cut);
      if (!parts) return index;
    }
    const { on, fronts, backs } = parts;
    const plane = peel.plane;
    this.cuts.push(plane[0]!, plane[1]!, plane[2]!, plane[3]!, -plane[0]!, -plane[1]!, -plane[2]!, -plane[3]!);
    nodes.push({ kind: PLANE, plane, front: -1, back: -1, frags: on });
    // what was cut off lies outside Y: a fresh start; behind lies Y, still to be peeled
    const front = fronts.length > 0 ? this.cell(fronts, depth + 1, null) : -1;
    if (this.over) return index;
    const back = backs.length > 0 ? this.cell(backs, depth + 1, peel.hull ? peel : null) : -1;
    nodes[index]!.front = front;
    nodes[index]!.back = back;
    return index;
  }

  /** A leaf of the cell's faces; returns its index. */
  private leaf(cell: Piece[]): number {
    this.nodes.push({ kind: LEAF, plane: null, front: -1, back: -1, frags: cell.flatMap((p) => p.frags) });
    return this.nodes.length - 1;
  }

  /** The side of a plane a fragment is on, or OVER (and `over` set) when reading it takes the build past its budget. */
  classify(g: Fragment, p: number[]): number {
    const a = p[0]!, b = p[1]!, c = p[2]!, d = p[3]!, eps = this.eps;
    let front = false, back = false;
    const pts = g.pts;
    if ((this.work += pts.length) > this.budget) {
      this.over = true;
      return OVER;
    }
    for (let i = 0; i < pts.length; i += 3) {
      const s = a * pts[i]! + b * pts[i + 1]! + c * pts[i + 2]! - d;
      if (s > eps) front = true;
      else if (s < -eps) back = true;
    }
    return front ? (back ? SPLIT : FRONT) : back ? BACK : ON;
  }

  /** Splits a fragment the plane cuts into its parts in front and behind (cut edges named after splitter `cut`), added to `fronts` and `backs`. */
  splitInto(g: Fragment, p: number[], cut: number, fronts: Fragment[], backs: Fragment[]): void {
    const a = p[0]!, b = p[1]!, c = p[2]!, d = p[3]!, eps = this.eps;
    const pts = g.pts, edges = g.edges, made = g.corners, n = pts.length / 3;
    const f: number[] = [], k: number[] = [], fe: number[] = [], ke: number[] = [], fc: number[] = [], kc: number[] = [];
    // a cut edge names the splitter as seen from its own side: −1 − (plane number)
    const onFront = -1 - cut, onBack = -2 - cut;
    let sides = this.sides;
    if (sides.length < n) this.sides = sides = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) sides[i] = a * pts[i * 3]! + b * pts[i * 3 + 1]! + c * pts[i * 3 + 2]! - d;
    let px = pts[(n - 1) * 3]!, py = pts[(n - 1) * 3 + 1]!, pz = pts[(n - 1) * 3 + 2]!;
    let ps = sides[n - 1]!, pe = edges[n - 1]!;
    for (let i = 0; i < n; i++) {
      const x = pts[i * 3]!, y = pts[i * 3 + 1]!, z = pts[i * 3 + 2]!;
      const s = sides[i]!, next = sides[i + 1 < n ? i + 1 : 0]!, e = edges[i]!;
      if ((ps > eps && s < -eps) || (ps < -eps && s > eps)) {
        const t = ps / (ps - s);
        const ix = px + t * (x - px), iy = py + t * (y - py), iz = pz + t * (z - pz);
        // from the cut point the edge goes on where this vertex is, else along the splitter
        f.push(ix, iy, iz);
        fe.push(s > eps ? pe : onFront);
        fc.push(-1);
        k.push(ix, iy, iz);
        ke.push(s < -eps ? pe : onBack);
        kc.push(-1);
      }
      if (s >= -eps) { f.push(x, y, z); fe.push(s <= eps && next < -eps ? onFront : e); fc.push(made[i]!); }
      if (s <= eps) { k.push(x, y, z); ke.push(s >= -eps && next > eps ? onBack : e); kc.push(made[i]!); }
      px = x; py = y; pz = z; ps = s; pe = e;
    }
    if (f.length >= 9) fronts.push({ ...g, pts: f, edges: fe, corners: fc });
    if (k.length >= 9) backs.push({ ...g, pts: k, edges: ke, corners: kc });
  }

  /**
   * A piece whose object contains every vertex of the cell's other pieces, or
   * −1 (also when over budget). Plane by plane, starting with the one that
   * last failed for that object: down a chain of cells the same plane tends
   * to fail again, so a "no" usually costs one pass over the vertices.
   */
  nestOuter(cell: Piece[]): number {
    const eps = this.eps, budget = this.budget;
    for (let o = 0; o < cell.length; o++) {
      const hull = cell[o]!.hull, planes = hull.planes, count = planes.length / 4;
      let all = true;
      for (let j = 0; j < count && all; j++) {
        const q = ((hull.hint + j) % count) * 4;
        const a = planes[q]!, b = planes[q + 1]!, c = planes[q + 2]!, d = planes[q + 3]! + eps;
        for (let i = 0; i < cell.length && all; i++) {
          if (i === o) continue;
          for (const g of cell[i]!.frags) {
            const p = g.pts;
            if ((this.work += p.length) > budget) {
              this.over = true;
              return -1;
            }
            for (let k = 0; k < p.length; k += 3) {
              if (a * p[k]! + b * p[k + 1]! + c * p[k + 2]! > d) { all = false; break; }
            }
            if (!all) { hull.hint = q / 4; break; }
          }
        }
      }
      if (all) return o;
    }
    return -1;
  }

  /**
   * The splitter for a cell of two or more pieces: the one that leaves the
   * least work — each face cut, and each face left in a cell that still holds
   * several pieces, counts one — among a spread-out sample of the cell's face
   * planes and, for each piece, the plane of its object that another piece
   * was last found poking through (nestOuter's hint: the plane that cuts off
   * what stops a nest). Only when none of those has pieces on both sides are
   * the other face planes searched for one that does; null when none has:
   * then every piece lies within every other one's object, and they coincide.
   * Null too when over budget.
   */
  chooseSplitter(cell: Piece[]): number[] | null {
    const per = Math.max(1, Math.ceil(CANDIDATES / cell.length));
    let best: number[] | null = null, bestScore = Infinity;
    for (const piece of cell) {
      const h = piece.hull.planes, q = piece.hull.hint * 4;
      const hint = [h[q]!, h[q + 1]!, h[q + 2]!, h[q + 3]!];
      const score = this.score(cell, hint, true);
      if (this.over) return null;
      if (score < bestScore) { bestScore = score; best = hint; }
      const frags = piece.frags;
      const stride = Math.max(1, Math.floor(frags.length / per));
      for (let i = 0; i < frags.length; i += stride) {
        const g = frags[i]!, plane = [g.a, g.b, g.c, g.d];
        const score = this.score(cell, plane, false);
        if (this.over) return null;
        if (score < bestScore) { bestScore = score; best = plane; }
      }
    }
    if (best) return best;
    for (const piece of cell) {
      for (const g of piece.frags) {
        const plane = [g.a, g.b, g.c, g.d];
        const splits = this.splitsCell(cell, plane);
        if (this.over) return null;
        if (splits) return plane;
      }
    }
    return null;
  }

  /** A candidate splitter's score: workLeft's, or for a hint the sample misses that does split the cell, a poor but finite one. */
  private score(cell: Piece[], plane: number[], hint: boolean): number {
    const score = this.workLeft(cell, plane);
    // a hint may cut off only a few faces, which the sampled score can miss
    if (score === Infinity && hint && !this.over && this.splitsCell(cell, plane)) return 1e15;
    return score;
  }

  /** The faces on a plane, and the pieces in front of and behind it (cut edges named after splitter `cut`); null when over budget. */
  divide(cell: Piece[], plane: number[], cut: number): { on: Fragment[]; fronts: Piece[]; backs: Piece[] } | null {
    const on: Fragment[] = [], fronts: Piece[] = [], backs: Piece[] = [];
    for (const p of cell) {
      const f: Fragment[] = [], b: Fragment[] = [];
      for (const g of p.frags) {
        const side = this.classify(g, plane);
        if (side === ON) on.push(g);
        else if (side === FRONT) f.push(g);
        else if (side === BACK) b.push(g);
        else if (side === OVER) return null;
        else this.splitInto(g, plane, cut, f, b);
      }
      // a piece the plane leaves whole keeps its ball
      if (f.length > 0) fronts.push(b.length === 0 && f.length === p.frags.length ? p : piece(f, p.hull));
      if (b.length > 0) backs.push(f.length === 0 && b.length === p.frags.length ? p : piece(b, p.hull));
    }
    return { on, fronts, backs };
  }

  /**
   * The splitter of a cell that needs one, as a peeling step (its `hull` null
   * when the plane is not one): peeling while it is within its budget and
   * the cell is mostly bodies, else the sampled score. Null when no plane
   * separates the pieces — they coincide (coplanar duplicates) and are drawn
   * in a fixed order — and when over budget.
   */
  choose(cell: Piece[], plan: Peel | null): Peel | null {
    // Peeling is for bodies; where most pieces are single faces (of meshes
    // that are not convex, each with a half-space for its object), the
    // score decides.
    let faces = 0;
    for (const p of cell) if (p.hull.planes.length === 4) faces++;
    const peel = this.peelWork < this.peelBudget && 2 * faces <= cell.length ? this.peeling(cell, plan) : null;
    if (peel) return peel;
    const plane = this.chooseSplitter(cell);
    return plane ? { hull: null, planes: null, plane, cost: 0 } : null;
  }

  /**
   * Peeling: the cell's pieces are made to nest in one of them, Y, by cutting
   * off what pokes out of Y's object with Y's own planes. What is cut off
   * lies in front of the plane, Y behind it; the back side carries the
   * peeling on (`plan`), with only the planes the others still poke out of —
   * a plane nothing pokes out of is never needed further down, as the pieces
   * there only shrink. Y is the piece whose peeling cuts fewest faces (summed
   * over the planes it needs); each cell's plane is the one the others poke
   * out of deepest, which cuts off most of them at once. Between two pieces,
   * a plane with the other wholly in front of it cuts nothing and is taken
   * at once. Null when no piece's planes cut the others (they are nested,
   * or coincide). Peeling reads under its own budget only, so it never
   * takes the build over.
   */
  peeling(cell: Piece[], plan: Peel | null): Peel | null {
    const y = plan ? cell.findIndex((p) => p.hull === plan.hull) : -1;
    if (y >= 0) {
      const p = this.peelOne(cell, y, plan!.planes, Infinity);
      if (p) return p;
    }
    let best: Peel | null = null;
    for (let k = 0; k < cell.length && this.peelWork <= this.peelBudget; k++) {
      const p = this.peelOne(cell, k, null, best ? best.cost : Infinity);
      if (p && (!best || p.cost < best.cost)) best = p;
      if (best && best.cost === 0) break;
    }
    return best;
  }

  /**
   * Peeling the cell into piece y through the given planes of its object (all
   * of them when null): the planes still needed, the deepest of them, and the
   * faces they cut; null when none is needed, or when the count passes
   * `bound`.
   */
  peelOne(cell: Piece[], y: number, only: Int32Array | null, bound: number): Peel | null {
    const eps = this.eps;
    const hull = cell[y]!.hull, planes = hull.planes, count = only ? only.length : planes.length / 4;
    const needed: number[] = [];
    let cost = 0, deepest = -1, depth = eps;
    for (let i = 0; i < count; i++) {
      const j = only ? only[i]! : i;
      const q = j * 4, a = planes[q]!, b = planes[q + 1]!, c = planes[q + 2]!, d = planes[q + 3]!;
      let out = 0;
      for (let x = 0; x < cell.length; x++) {
        if (x === y) continue;
        const other = cell[x]!, ball = other.ball;
        const s = a * ball[0]! + b * ball[1]! + c * ball[2]! - d;
        if (s < -ball[3]! - eps) continue;
        if (s > ball[3]! + eps) {
          // wholly in front: cut off without a cut (and with one other piece, a free cut)
          if (cell.length === 2) return { hull, planes: null, plane: [a, b, c, d], cost: 0 };
          if (s - ball[3]! > out) out = s - ball[3]!;
          continue;
        }
        for (const g of other.frags) {
          const p = g.pts;
          this.peelWork += p.length;
          let front = false, back = false;
          for (let k = 0; k < p.length; k += 3) {
            const t = a * p[k]! + b * p[k + 1]! + c * p[k + 2]! - d;
            if (t > eps) { front = true; if (t > out) out = t; } else if (t < -eps) back = true;
          }
          if (front && back) cost++;
        }
      }
      // past the bound, or past peeling's budget (checked per plane: one call can be long)
      if (cost >= bound || this.peelWork > this.peelBudget) return null;
      if (out > eps) {
        needed.push(j);
        if (out > depth) { depth = out; deepest = j; }
      }
    }
    if (deepest < 0) return null;
    const q = deepest * 4;
    return { hull, planes: Int32Array.from(needed), plane: [planes[q]!, planes[q + 1]!, planes[q + 2]!, planes[q + 3]!], cost };
  }

  /** True when the plane has some piece's faces (all of them checked) on each side; false when over budget. */
  splitsCell(cell: Piece[], plane: number[]): boolean {
    let front = false, back = false;
    for (const p of cell) {
      for (const g of p.frags) {
        const side = this.classify(g, plane);
        if (side === OVER) return false;
        if (side === FRONT || side === SPLIT) front = true;
        if (side === BACK || side === SPLIT) back = true;
      }
      if (front && back) return true;
    }
    return false;
  }

  /**
   * The score of a splitter (lower is better), estimated from about
   * SCORE_SAMPLE (fewer than twice that) faces per piece; Infinity when
   * it has every piece on one side, and when over budget.
   */
  workLeft(cell: Piece[], plane: number[]): number {
    let splits = 0, frontFrags = 0, backFrags = 0, frontPieces = 0, backPieces = 0;
    for (const p of cell) {
      let f = 0, b = 0;
      const frags = p.frags, stride = Math.max(1, Math.floor(frags.length / SCORE_SAMPLE));
      for (let i = 0; i < frags.length; i += stride) {
        const side = this.classify(frags[i]!, plane);
        if (side === FRONT) f += stride;
        else if (side === BACK) b += stride;
        else if (side === SPLIT) { splits += stride; f += stride; b += stride; }
        else if (side === OVER) return Infinity;
      }
      frontFrags += f; backFrags += b;
      if (f > 0) frontPieces++;
      if (b > 0) backPieces++;
    }
    const P = cell.length;
    if ((frontPieces === 0 && backPieces === P) || (backPieces === 0 && frontPieces === P)) return Infinity;
    return splits + (frontPieces > 1 ? frontFrags : 0) + (backPieces > 1 ? backFrags : 0);
  }
}
