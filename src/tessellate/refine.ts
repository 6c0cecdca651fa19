/**
 * Refinement for lighting: Gouraud shading interpolates colours computed at
 * the vertices, so a light whose effect is not close to linear across a face
 * — the edge of a spot's cone, the pool of a near point light, a highlight —
 * comes out polygonal, or is missed when it falls between vertices. Faces
 * where that happens are subdivided until the lighting equation at the new
 * points agrees with the interpolation to within a tolerance, or the pieces
 * reach a size on screen below which a vertex more cannot be seen.
 *
 * The tests, with c(p, n) the lit colour at point p with normal n:
 *   - an edge is split when c at its midpoint (normal: the ends' normals
 *     averaged) differs from the mean of its ends' colours by more than the
 *     tolerance in any channel;
 *   - a face is split whole when c at its centroid differs from the mean of
 *     its corners' colours by more, or when the probe says a light's peak (a
 *     spot's axis, the foot of a light) falls on it — a pool smaller than
 *     the face has no vertex in it at all;
 *   - for highlights, whose place depends on the eye: an edge is split when
 *     its ends' normals turn by more than maxTurn (a fraction of the
 *     highlight's width), so a highlight anywhere on the surface spans a few
 *     vertices.
 * A split edge is split for both faces it borders (decisions are keyed by
 * the two positions), so no T-junction opens a crack: a triangle with one
 * or two edges split becomes two triangles, or a triangle and a quad; a
 * quad with two opposite edges split, two quads; one with all of them
 * split, a triangle or a quad, four of its kind; any other face with some
 * of its edges split, a fan about its centroid over its corners and the new
 * midpoints (fans of slivers leave seams the overlap does not always close). New points lie on the faces, so silhouettes, planes and
 * convexity are unchanged; normals and vertex colours are interpolated.
 * Faces that are not convex are left whole, and their edges unsplit.
 *
 * This runs when what it depends on changes (the shape's place, its lights,
 * its material, its size on screen in powers of two, and for a shape whose
 * highlight is followed the eye: shade/refined.ts), not per frame; the
 * renderer caches the result.
 */

import { MeshBuilder, type Mesh } from '../geometry/mesh.js';

/** What refinement asks of the lighting: the probe is the renderer's, set up for one shape and frame. */
export interface RefineProbe {
  /**
   * The lit colour, r g b in [0, 1] into out[0..2], at object-space point
   * (px, py, pz) with object-space normal (nx, ny, nz) (not unit), of
   * vertex colour col[ci..ci+2] (col null: the material's).
   */
  colour(out: Float64Array, px: number, py: number, pz: number, nx: number, ny: number, nz: number, col: Float64Array | null, ci: number): void;
  /** Whether a light's peak falls on face f of the mesh (a spot's axis through it, the foot of a light on it). */
  peak(mesh: Mesh, f: number): boolean;
  /** Pixels on screen per object unit at object-space point (px, py, pz). */
  scale(px: number, py: number, pz: number): number;
}

export interface RefineLimits {
  /** Largest colour error left, 0–1 per channel. */
  tolerance: number;
  /** Shortest edge that is split, in pixels on screen. */
  minEdge: number;
  /** An edge whose two ends' normals differ by more than this angle (radians) is split: a highlight spans a few vertices then. */
  maxTurn: number;
  /** …when it is longer than this on screen, in pixels (a highlight needs fewer vertices than a pool's edge). */
  minTurnEdge: number;
  /** Passes of subdivision at most. */
  levels: number;
  /** The most faces the refined mesh may have: a pass that would make more is not taken. */
  maxFaces: number;
}

/** Subdivides `base` where the probe's lighting needs it; returns `base` itself when nothing needs it. */
export function refineMesh(base: Mesh, probe: RefineProbe, limits: RefineLimits): Mesh {
  let mesh = base;
  for (let level = 0; level < limits.levels; level++) {
    const next = refineOnce(mesh, probe, limits);
    // a pass that would go past the budget is not taken: the mesh stays as the last pass left it
    if (next === mesh || next.faceCount > limits.maxFaces) break;
    mesh = next;
  }
  return mesh;
}

const rgb = new Float64Array(3);

/** One pass: the edges and faces to split, then the new mesh (or `mesh` when none). */
function refineOnce(mesh: Mesh, probe: RefineProbe, limits: RefineLimits): Mesh {
  const { positions: pos, normals: nrm, colors: col, faceStart: starts, indices: idx, places } = mesh;
  const tol = limits.tolerance, min2 = limits.minEdge * limits.minEdge, cosTurn = Math.cos(limits.maxTurn);
  // the colour at every vertex
  const vc = new Float64Array(mesh.vertexCount * 3);
  for (let v = 0; v < mesh.vertexCount; v++) {
    probe.colour(rgb, pos[v * 3]!, pos[v * 3 + 1]!, pos[v * 3 + 2]!, nrm[v * 3]!, nrm[v * 3 + 1]!, nrm[v * 3 + 2]!, col, v * 3);
    vc[v * 3] = rgb[0]!; vc[v * 3 + 1] = rgb[1]!; vc[v * 3 + 2] = rgb[2]!;
  }
  const P = mesh.vertexCount + 1;
  const edgeKey = (a: number, b: number): number => {
    const pa = places[a]!, pb = places[b]!;
    return pa < pb ? pa * P + pb : pb * P + pa;
  };
  const convex = new Uint8Array(mesh.faceCount);
  const locked = new Set<number>();
  for (let f = 0; f < mesh.faceCount; f++) {
    convex[f] = isConvex(mesh, f) ? 1 : 0;
    if (!convex[f]) for (let k = starts[f]!; k < starts[f + 1]!; k++) locked.add(edgeKey(idx[k]!, idx[k + 1 < starts[f + 1]! ? k + 1 : starts[f]!]!));
  }
  const split = new Set<number>();
  // an edge's length on screen, at its midpoint's distance
  const longer = (a: number, b: number, than2: number): boolean => {
    const dx = pos[a * 3]! - pos[b * 3]!, dy = pos[a * 3 + 1]! - pos[b * 3 + 1]!, dz = pos[a * 3 + 2]! - pos[b * 3 + 2]!;
    const k = probe.scale((pos[a * 3]! + pos[b * 3]!) / 2, (pos[a * 3 + 1]! + pos[b * 3 + 1]!) / 2, (pos[a * 3 + 2]! + pos[b * 3 + 2]!) / 2);
    return (dx * dx + dy * dy + dz * dz) * k * k > than2;
  };
  const long = (a: number, b: number): boolean => longer(a, b, min2);
  const turn2 = limits.minTurnEdge * limits.minTurnEdge;
  for (let f = 0; f < mesh.faceCount; f++) {
    if (!convex[f]) continue;
    const a = starts[f]!, b = starts[f + 1]!, n = b - a;
    // the face whole: its centroid, or a light's peak on it
    let whole = probe.peak(mesh, f);
    if (!whole) {
      let px = 0, py = 0, pz = 0, nx = 0, ny = 0, nz = 0, r = 0, g = 0, bl = 0, cr = 0, cg = 0, cb = 0;
      for (let k = a; k < b; k++) {
        const v = idx[k]!;
        px += pos[v * 3]!; py += pos[v * 3 + 1]!; pz += pos[v * 3 + 2]!;
        nx += nrm[v * 3]!; ny += nrm[v * 3 + 1]!; nz += nrm[v * 3 + 2]!;
        r += vc[v * 3]!; g += vc[v * 3 + 1]!; bl += vc[v * 3 + 2]!;
        if (col) { cr += col[v * 3]!; cg += col[v * 3 + 1]!; cb += col[v * 3 + 2]!; }
      }
      const mid = midColour(col, cr / n, cg / n, cb / n);
      probe.colour(rgb, px / n, py / n, pz / n, nx, ny, nz, mid, 0);
      whole = off(rgb, r / n, g / n, bl / n, tol);
    }
    for (let k = a; k < b; k++) {
      const v0 = idx[k]!, v1 = idx[k + 1 < b ? k + 1 : a]!;
      const key = edgeKey(v0, v1);
      if (split.has(key) || locked.has(key) || !long(v0, v1)) continue;
      let go = whole;
      if (!go && limits.maxTurn < Math.PI && longer(v0, v1, turn2)) {
        const ax = nrm[v0 * 3]!, ay = nrm[v0 * 3 + 1]!, az = nrm[v0 * 3 + 2]!, bx = nrm[v1 * 3]!, by = nrm[v1 * 3 + 1]!, bz = nrm[v1 * 3 + 2]!;
        go = ax * bx + ay * by + az * bz < cosTurn * Math.hypot(ax, ay, az) * Math.hypot(bx, by, bz);
      }
      if (!go) {
        const mid = col ? midColour(col, (col[v0 * 3]! + col[v1 * 3]!) / 2, (col[v0 * 3 + 1]! + col[v1 * 3 + 1]!) / 2, (col[v0 * 3 + 2]! + col[v1 * 3 + 2]!) / 2) : null;
        probe.colour(rgb, (pos[v0 * 3]! + pos[v1 * 3]!) / 2, (pos[v0 * 3 + 1]! + pos[v1 * 3 + 1]!) / 2, (pos[v0 * 3 + 2]! + pos[v1 * 3 + 2]!) / 2,
          nrm[v0 * 3]! + nrm[v1 * 3]!, nrm[v0 * 3 + 1]! + nrm[v1 * 3 + 1]!, nrm[v0 * 3 + 2]! + nrm[v1 * 3 + 2]!, mid, 0);
        go = off(rgb, (vc[v0 * 3]! + vc[v1 * 3]!) / 2, (vc[v0 * 3 + 1]! + vc[v1 * 3 + 1]!) / 2, (vc[v0 * 3 + 2]! + vc[v1 * 3 + 2]!) / 2, tol);
      }
      if (go) split.add(key);
    }
  }
  if (split.size === 0) return mesh;
  return rebuild(mesh, split, edgeKey, convex);
}

const one = new Float64Array(3);
/** A colour for the probe's col argument: the interpolated vertex colour, or null without vertex colours. */
function midColour(col: Float64Array | null, r: number, g: number, b: number): Float64Array | null {
  if (!col) return null;
  one[0] = r; one[1] = g; one[2] = b;
  return one;
}

/** Whether the colour at a point is farther than tol, in some channel, from the interpolated (r, g, b). */
function off(c: Float64Array, r: number, g: number, b: number, tol: number): boolean {
  return Math.abs(c[0]! - r) > tol || Math.abs(c[1]! - g) > tol || Math.abs(c[2]! - b) > tol;
}

/** Face f turns the same way at every corner (collinear corners allowed). */
function isConvex(mesh: Mesh, f: number): boolean {
  const a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!, n = b - a, pos = mesh.positions, idx = mesh.indices, pl = mesh.facePlanes;
  if (n === 3) return true;
  const nx = pl[f * 4]!, ny = pl[f * 4 + 1]!, nz = pl[f * 4 + 2]!;
  for (let k = 0; k < n; k++) {
    const p = idx[a + k]! * 3, q = idx[a + ((k + 1) % n)]! * 3, r = idx[a + ((k + 2) % n)]! * 3;
    const ux = pos[q]! - pos[p]!, uy = pos[q + 1]! - pos[p + 1]!, uz = pos[q + 2]! - pos[p + 2]!;
    const vx = pos[r]! - pos[q]!, vy = pos[r + 1]! - pos[q + 1]!, vz = pos[r + 2]! - pos[q + 2]!;
    const turn = nx * (uy * vz - uz * vy) + ny * (uz * vx - ux * vz) + nz * (ux * vy - uy * vx);
    if (turn < -1e-12 * (Math.abs(ux) + Math.abs(uy) + Math.abs(uz)) * (Math.abs(vx) + Math.abs(vy) + Math.abs(vz))) return false;
  }
  return true;
}

/** The mesh with the split edges' midpoints, and each face that has some as a fan, or as four of its kind. */
function rebuild(mesh: Mesh, split: Set<number>, edgeKey: (a: number, b: number) => number, convex: Uint8Array): Mesh {
  const { positions: pos, normals: nrm, colors: col, faceStart: starts, indices: idx, faceNormals: fn } = mesh;
  const b = new MeshBuilder();
  const add = (x: number, y: number, z: number, nx: number, ny: number, nz: number, r: number, g: number, bl: number): number =>
    col ? b.coloredVertex(x, y, z, nx, ny, nz, r, g, bl) : b.vertex(x, y, z, nx, ny, nz);
  for (let v = 0; v < mesh.vertexCount; v++) {
    add(pos[v * 3]!, pos[v * 3 + 1]!, pos[v * 3 + 2]!, nrm[v * 3]!, nrm[v * 3 + 1]!, nrm[v * 3 + 2]!,
      col ? col[v * 3]! : 0, col ? col[v * 3 + 1]! : 0, col ? col[v * 3 + 2]! : 0);
  }
  // one midpoint per pair of vertices: faces that share both vertices share it, faces across a crease get one each at the same place
  const mids = new Map<number, number>();
  const V = mesh.vertexCount;
  const midpoint = (p: number, q: number): number => {
    const key = p < q ? p * V + q : q * V + p;
    let m = mids.get(key);
    if (m === undefined) {
      // from the lower vertex first, so both orders give the same bits
      const [u, w] = p < q ? [p, q] : [q, p];
      m = add((pos[u * 3]! + pos[w * 3]!) / 2, (pos[u * 3 + 1]! + pos[w * 3 + 1]!) / 2, (pos[u * 3 + 2]! + pos[w * 3 + 2]!) / 2,
        nrm[u * 3]! + nrm[w * 3]!, nrm[u * 3 + 1]! + nrm[w * 3 + 1]!, nrm[u * 3 + 2]! + nrm[w * 3 + 2]!,
        col ? (col[u * 3]! + col[w * 3]!) / 2 : 0, col ? (col[u * 3 + 1]! + col[w * 3 + 1]!) / 2 : 0, col ? (col[u * 3 + 2]! + col[w * 3 + 2]!) / 2 : 0);
      mids.set(key, m);
    }
    return m;
  };
  const ring: number[] = [];
  for (let f = 0; f < mesh.faceCount; f++) {
    const a = starts[f]!, e = starts[f + 1]!, n = e - a;
    const fx = fn[f * 3]!, fy = fn[f * 3 + 1]!, fz = fn[f * 3 + 2]!;
    b.piecesOf(mesh, f);
    ring.length = 0;
    let cut = 0;
    for (let k = a; k < e; k++) {
      const v0 = idx[k]!, v1 = idx[k + 1 < e ? k + 1 : a]!;
      ring.push(v0);
      if (convex[f] && split.has(edgeKey(v0, v1))) { ring.push(midpoint(v0, v1)); cut++; }
    }
    if (cut === 0) { b.face(Array.from(idx.subarray(a, e)), fx, fy, fz); continue; }
    if (cut === n && n === 3) {
      const [p, ab, q, bc, r, ca] = ring as [number, number, number, number, number, number];
      b.face([p, ab, ca], fx, fy, fz); b.face([ab, q, bc], fx, fy, fz); b.face([ca, bc, r], fx, fy, fz); b.face([ab, bc, ca], fx, fy, fz);
      continue;
    }
    // split edges' midpoints flagged in the ring: a triangle with one or two, or a quad with two opposite, splits
    // into faces between them, with no new point inside and no sliver (a fan about the centroid would make them)
    if ((n === 3 && cut < 3) || (n === 4 && cut === 2)) {
      const cuts = ring.map((v) => v >= V);
      if (n === 3 || (cuts.indexOf(true) + 3 === cuts.lastIndexOf(true))) {
        splitAcross(b, ring, cuts, n, fx, fy, fz);
        continue;
      }
    }
    const c = centroid(mesh, f, add);
    if (cut === n && n === 4) {
      for (let k = 0; k < 8; k += 2) b.face([ring[k]!, ring[k + 1]!, c, ring[(k + 7) % 8]!], fx, fy, fz);
      continue;
    }
    for (let k = 0; k < ring.length; k++) b.face([ring[k]!, ring[(k + 1) % ring.length]!, c], fx, fy, fz);
  }
  return b.build({ convex: mesh.convex });
}

/**
 * A face (its ring of corners and midpoints, `cuts` flagging the midpoints,
 * all new vertices) with some edges split, as faces with corners only on
 * its own edges: a triangle with one midpoint, two triangles from the
 * opposite corner; with two, the triangle at the corner between them and
 * the quad left; a quad with two opposite midpoints, two quads.
 */
function splitAcross(b: MeshBuilder, ring: readonly number[], cuts: readonly boolean[], n: number, fx: number, fy: number, fz: number): void {
  // the ring turned to start at its first midpoint
  const s = cuts.indexOf(true), r = ring.map((_, k) => ring[(s + k) % ring.length]!), c = cuts.map((_, k) => cuts[(s + k) % cuts.length]!);
  if (n === 3 && r.length === 4) {
    // m, q, r, p: the midpoint m of p–q
    b.face([r[0]!, r[1]!, r[2]!], fx, fy, fz);
    b.face([r[0]!, r[2]!, r[3]!], fx, fy, fz);
  } else if (n === 3) {
    // m1, q, m2, r, p (m1 on p–q, m2 on q–r) or m1, q, r, m2, p (m2 on r–p)
    if (c[2]) {
      b.face([r[0]!, r[1]!, r[2]!], fx, fy, fz);
      b.face([r[0]!, r[2]!, r[3]!, r[4]!], fx, fy, fz);
    } else {
      b.face([r[3]!, r[4]!, r[0]!], fx, fy, fz);
      b.face([r[0]!, r[1]!, r[2]!, r[3]!], fx, fy, fz);
    }
  } else {
    // m1, c1, c2, m2, c3, c0: the line m1–m2 halves the quad
    b.face([r[0]!, r[1]!, r[2]!, r[3]!], fx, fy, fz);
    b.face([r[3]!, r[4]!, r[5]!, r[0]!], fx, fy, fz);
  }
}

/** A new vertex at face f's centroid, its normal and colour the corners' averaged. */
function centroid(
  mesh: Mesh, f: number, add: (x: number, y: number, z: number, nx: number, ny: number, nz: number, r: number, g: number, b: number) => number,
): number {
  const a = mesh.faceStart[f]!, e = mesh.faceStart[f + 1]!, n = e - a, pos = mesh.positions, nrm = mesh.normals, col = mesh.colors;
  let x = 0, y = 0, z = 0, nx = 0, ny = 0, nz = 0, r = 0, g = 0, bl = 0;
  for (let k = a; k < e; k++) {
    const v = mesh.indices[k]!;
    x += pos[v * 3]!; y += pos[v * 3 + 1]!; z += pos[v * 3 + 2]!;
    nx += nrm[v * 3]!; ny += nrm[v * 3 + 1]!; nz += nrm[v * 3 + 2]!;
    if (col) { r += col[v * 3]!; g += col[v * 3 + 1]!; bl += col[v * 3 + 2]!; }
  }
  return add(x / n, y / n, z / n, nx, ny, nz, r / n, g / n, bl / n);
}
