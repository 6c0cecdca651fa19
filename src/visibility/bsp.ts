/**
 * A cluster's binary space partition as frames use it: the tree a Build
 * (./bsp-build.ts, which explains how the tree is made) leaves, frozen into
 * flat arrays, and its traversal — a camera change reads one plane per
 * node — with the sorted fallback for a cluster whose build ran out of
 * budget or was never begun.
 */

import { room } from '../base/buffers.js';
import { now } from '../base/clock.js';
import * as build from './bsp-build.js';
import { Build, PLANE, SORTED, budgets, piecesOf, sortedNode, type TreeNode } from './bsp-build.js';
import { fragmentArrays, meshFaceArrays, type BspMember, type Layout } from './fragments.js';
import { farthestFirst } from './painter.js';
import { solidOf } from '../scene/bounds.js';

export type { BspMember };
export { PLANE, LEAF, NEST, SORTED };

/** The flag beside a node's kind, and the values per node record (ClusterBsp.nodes). */
const TWO_SIDED = 4, NODE_STRIDE = 5;

/** What a build may cost, and in which space it works. */
export interface BspBuildOptions {
  /**
   * Most vertex coordinates the build may read (splitting and peeling
   * together) before it gives up and keeps the faces sorted (default: in
   * proportion to the faces, capped; see BUDGET_PER_FACE in bsp-build.ts).
   */
  budget?: number;
  /**
   * Build in the member's own space, from its mesh as it is: one shape,
   * whose BSP then serves every instance of its mesh, each traversed with
   * the eye in its own coordinates (an affine map keeps which side of a
   * plane a point is on).
   */
  objectSpace?: boolean;
}

/** The node kinds as this module's own constants, for the traversal's inner loop (see faces/draw.ts). */
const { LEAF, NEST } = build;

export class ClusterBsp {
  /** Fragments: vertices (x y z), start offsets, plane, origin, and whether back faces are culled. */
  readonly positions: Float64Array;
  /** Per fragment vertex: which of its face's edges starts there, or −1 − j for a cut along cutPlanes j (Fragment.edges). */
  readonly edges: Int32Array;
  /** Per fragment vertex: the face corner it is, or −1 when a split made it (Fragment.corners). */
  readonly corners: Int32Array;
  /**
   * The splitters, each twice (a b c d facing the front side, then facing
   * the back): a fragment whose cut plane faces away from the eye is drawn
   * before its sibling across the cut.
   */
  readonly cutPlanes: Float64Array;
  readonly start: Uint32Array;
  readonly planes: Float64Array;
  readonly shape: Int32Array;
  readonly face: Int32Array;
  readonly solid: Uint8Array;
  /**
   * (shape, face) pairs numbered densely over the cluster: fragment i is of
   * face slot `faceBase[i] + face[i]`, and face g of the same shape is slot
   * `faceBase[i] + g` — so a frame can note where each face is drawn.
   */
  readonly faceBase: Int32Array;
  readonly faceSlots: number;
  /** The member shapes, and where each one's faces and vertices start among the cluster's (faceBase; vertex slots likewise). */
  readonly memberShapes: Int32Array;
  readonly memberFaceBase: Int32Array;
  readonly memberVertexBase: Int32Array;
  readonly vertexSlots: number;
  /** Per fragment: where its shape's vertices start among the cluster's. */
  readonly vertexBase: Int32Array;
  /** Node planes, a b c d each (leaves and nests have none). */
  readonly nodePlane: Float64Array;
  /**
   * Nodes, NODE_STRIDE values each, together so a traversal reads one
   * record per node: kind, plus TWO_SIDED when the node's own fragments
   * include a shape drawn two-sided (solid FALSE); front and back children
   * (−1 for none); own fragments [first, last).
   */
  readonly nodes: Int32Array;
  /** Faces given, and fragments after splitting. */
  readonly facesIn: number;
  readonly fragments: number;
  readonly buildMs: number;
  /** Vertex coordinates the build read under its work budget, and those peeling read under its own. */
  readonly work: number;
  readonly peelWork: number;

  /**
   * True when building went over the work budget: the cluster's faces are
   * then kept whole and drawn farthest centre first every frame (a
   * centre-distance sort, right in most views, not in all).
   */
  readonly sorted: boolean;
  /** Built in its one member's own coordinates (BspBuildOptions.objectSpace): positions, planes and cuts are object space. */
  readonly objectSpace: boolean;
  /**
   * Built with less than its own budgets, because the caller had no more
   * to give: a build with more might come out otherwise (sorted or not).
   */
  readonly starved: boolean;
  /** The budget the caller gave (Infinity for none). */
  readonly budget: number;
  /** Fragment centroids, for the sorted fallback only. */
  private readonly centroids: Float64Array;

  constructor(members: readonly BspMember[], eps: number, options: BspBuildOptions = {}) {
    const t0 = now();
    const objectSpace = options.objectSpace === true;
    if (objectSpace && members.length !== 1) throw new Error('an object-space BSP has one member');
    const census = survey(members), layout = census.layout;
    const given = options.budget ?? Infinity;
    const plan = budgets(given, census.facesIn, census.least);
    const build = new Build(eps, plan.split, plan.peel);
    // a build that cannot fit its budget is not begun: the faces go straight to the sorted order
    const nodes = plan.hopeless ? [sortedNode([])] : build.run(piecesOf(members, objectSpace));
    const sorted = plan.hopeless || build.over;
    this.objectSpace = objectSpace;
    this.sorted = sorted;
    this.starved = plan.starved;
    this.budget = given;
    this.cutPlanes = Float64Array.from(build.cuts);

    // Freeze into flat arrays: fragments in node order, each node's own run.
    const f = plan.hopeless ? meshFaceArrays(members, objectSpace, layout) : fragmentArrays(nodes, layout, sorted);
    this.positions = f.positions;
    this.edges = f.edges;
    this.corners = f.corners;
    this.start = f.start;
    this.planes = f.planes;
    this.shape = f.shape;
    this.face = f.face;
    this.solid = f.solid;
    this.faceBase = f.faceBase;
    this.vertexBase = f.vertexBase;
    this.centroids = f.centroids;
    this.faceSlots = census.facesIn;
    this.vertexSlots = census.verticesIn;
    this.memberShapes = Int32Array.from(members, (m) => m.shape.id);
    this.memberFaceBase = Int32Array.from(members, (m) => layout.bases.get(m.shape.id)!);
    this.memberVertexBase = Int32Array.from(members, (m) => layout.vertexBases.get(m.shape.id)!);
    const all = f.start.length - 1;
    const records = nodeRecords(nodes, plan.hopeless ? { all, twoSided: members.some((m) => !solidOf(m.shape.geometry)) } : null, layout.solid);
    this.nodePlane = records.planes;
    this.nodes = records.nodes;
    this.facesIn = census.facesIn;
    this.fragments = all;
    this.work = build.work;
    this.peelWork = build.peelWork;
    this.buildMs = now() - t0;
  }

  /**
   * Appends the fragments to draw, back to front as seen from `eye`, to
   * out[count..] as runs — pairs of fragment indices [first, last), a run
   * that continues the one before merged into it (out needs room for two
   * values per fragment) — and returns the new count: the order alone. Where a node
   * holds only shapes drawn one-sided (solid), its fragments are appended
   * as they are, back faces too — culling them is the drawing's work, as in
   * painter's order, and costs the same there (drawFragments tests each
   * fragment once). Where a node holds a two-sided shape, its back-facing
   * fragments come first, then the front-facing ones, and solid shapes'
   * back faces are left out.
   */
  traverse(eye: Float64Array, out: Uint32Array, count: number, stack: Int32Array): number {
    const start = count;
    if (this.nodes.length === 0) return count;
    if (this.sorted) return this.farToNear(eye, out, count);
    const ex = eye[0]!, ey = eye[1]!, ez = eye[2]!;
    const planes = this.planes, solid = this.solid, nd = this.nodes, np = this.nodePlane;
    // The stack holds nodes to visit (≥ 0) and runs of a node's own
    // fragments that are due: −1 − (2·node + pass), pass 0 the back-facing
    // ones and pass 1 the front-facing ones (of a one-sided node: all).
    let top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const ref = stack[--top]!;
      if (ref >= 0) {
        const r = ref * NODE_STRIDE, flags = nd[r]!, k = flags & 3;
        // the back-facing pass only where back faces are drawn at all
        const own0 = -1 - 2 * ref, own1 = own0 - 1, both = (flags & TWO_SIDED) !== 0;
        if (k === LEAF) {
          if (!both) {
            // one-sided: the run as it is, now (nothing else comes between)
            count = run(out, start, count, nd[r + 3]!, nd[r + 4]!);
          } else {
            stack[top++] = own1;
            stack[top++] = own0;
          }
        } else if (k === NEST) {
          // outer back faces, what is inside, outer front faces
          stack[top++] = own1;
          stack[top++] = nd[r + 1]!;
          if (both) stack[top++] = own0;
        } else {
          const p = ref * 4;
          const inFront = np[p]! * ex + np[p + 1]! * ey + np[p + 2]! * ez - np[p + 3]! > 0;
          const near = inFront ? nd[r + 1]! : nd[r + 2]!;
          const far = inFront ? nd[r + 2]! : nd[r + 1]!;
          if (near >= 0) stack[top++] = near;
          const f = far * NODE_STRIDE;
          if (!both && (far < 0 || nd[f] === LEAF)) {
            // The usual step of a peeling: a one-sided node whose far side
            // is nothing or a one-sided leaf. Both runs now, as they would
            // be popped next.
            if (far >= 0) count = run(out, start, count, nd[f + 3]!, nd[f + 4]!);
            count = run(out, start, count, nd[r + 3]!, nd[r + 4]!);
          } else {
            stack[top++] = own1;
            if (both) stack[top++] = own0;
            if (far >= 0) stack[top++] = far;
          }
        }
        continue;
      }
      const code = -1 - ref, r = (code >> 1) * NODE_STRIDE;
      const end = nd[r + 4]!;
      if ((nd[r]! & TWO_SIDED) === 0) {
        count = run(out, start, count, nd[r + 3]!, end);
      } else if ((code & 1) === 1) {
        for (let g = nd[r + 3]!; g < end; g++) {
          const q = g * 4;
          if (planes[q]! * ex + planes[q + 1]! * ey + planes[q + 2]! * ez > planes[q + 3]!) count = run(out, start, count, g, g + 1);
        }
      } else {
        for (let g = nd[r + 3]!; g < end; g++) {
          const q = g * 4;
          if (solid[g] === 0 && !(planes[q]! * ex + planes[q + 1]! * ey + planes[q + 2]! * ez > planes[q + 3]!)) count = run(out, start, count, g, g + 1);
        }
      }
    }
    return count;
  }

  /** The fallback order: fragments drawn from the eye's side, farthest centroid first. */
  private farToNear(eye: Float64Array, out: Uint32Array, count: number): number {
    const ex = eye[0]!, ey = eye[1]!, ez = eye[2]!, planes = this.planes, c = this.centroids;
    distances = room(distances, this.fragments);
    picked = room(picked, this.fragments);
    ranked = room(ranked, this.fragments);
    let m = 0;
    for (let g = 0; g < this.fragments; g++) {
      const q = g * 4;
      const facing = planes[q]! * ex + planes[q + 1]! * ey + planes[q + 2]! * ez > planes[q + 3]!;
      if (!facing && this.solid[g] === 1) continue;
      const dx = c[g * 3]! - ex, dy = c[g * 3 + 1]! - ey, dz = c[g * 3 + 2]! - ez;
      distances[m] = dx * dx + dy * dy + dz * dz;
      picked[m++] = g;
    }
    farthestFirst(distances, m, ranked);
    for (let i = 0; i < m; i++) {
      const g = picked[ranked[i]!]!;
      count = run(out, count, count, g, g + 1);
    }
    return count;
  }

  /** Deepest stack traverse() can need. */
  get stackSize(): number {
    return (this.nodes.length / NODE_STRIDE) * 4 + 4;
  }
}

/** Appends the run [first, last) to out[start..count) (see traverse), merged into the last one when it continues it; returns the new count. */
function run(out: Uint32Array, start: number, count: number, first: number, last: number): number {
  if (first >= last) return count;
  if (count > start && out[count - 1] === first) {
    out[count - 1] = last;
    return count;
  }
  out[count] = first;
  out[count + 1] = last;
  return count + 2;
}

/**
 * Scratch for the sorted fallback's traversal (farToNear). It is shared
 * between all ClusterBsps, which is safe: it is only read within one
 * farToNear call, and nothing that call does can start another.
 */
let distances = new Float64Array(256);
let picked = new Uint32Array(256);
let ranked = new Uint32Array(256);

/** Where each member's faces and vertices go among the cluster's, and what a build would cost at the least. */
function survey(members: readonly BspMember[]): { layout: Layout; facesIn: number; verticesIn: number; least: number } {
  const solid = new Map<number, boolean>();
  const bases = new Map<number, number>(), vertexBases = new Map<number, number>();
  let verticesIn = 0;
  let facesIn = 0;
  let least = 0;
  for (const m of members) {
    solid.set(m.shape.id, solidOf(m.shape.geometry));
    bases.set(m.shape.id, facesIn);
    vertexBases.set(m.shape.id, verticesIn);
    verticesIn += m.mesh.vertexCount;
    facesIn += m.mesh.faceCount;
    // a mesh that is not convex is a piece per face: every level of the tree reads them all
    if (!m.mesh.convex) least += 3 * m.mesh.indices.length * Math.log2(m.mesh.faceCount + 1);
  }
  return { layout: { solid, bases, vertexBases }, facesIn, verticesIn, least };
}

/**
 * The nodes as flat records and planes (ClusterBsp.nodes, nodePlane), their
 * own fragments numbered in node order. `whole` is for a build that was not
 * begun: its one node holds all the cluster's faces, two-sided when any
 * member is.
 */
function nodeRecords(nodes: readonly TreeNode[], whole: { all: number; twoSided: boolean } | null, solid: ReadonlyMap<number, boolean>): { planes: Float64Array; nodes: Int32Array } {
  const nn = nodes.length;
  const planes = new Float64Array(nn * 4), records = new Int32Array(nn * NODE_STRIDE);
  let k = 0;
  nodes.forEach((n, i) => {
    if (n.plane) planes.set(n.plane, i * 4);
    const r = i * NODE_STRIDE;
    const twoSided = whole ? whole.twoSided : n.frags.some((g) => !solid.get(g.shape));
    records[r] = n.kind | (twoSided ? TWO_SIDED : 0);
    records[r + 1] = n.front;
    records[r + 2] = n.back;
    records[r + 3] = k;
    k += whole ? whole.all : n.frags.length;
    records[r + 4] = k;
  });
  return { planes, nodes: records };
}
