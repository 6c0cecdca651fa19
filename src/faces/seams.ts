/**
 * Seams: two anti-aliased polygons sharing an edge each cover an edge
 * pixel partly, and the background shows through between them. An edge a
 * polygon shares with another drawn face of its surface reaches `overlap`
 * pixels under that neighbour: the polygon gains the strip along the edge
 * that the neighbour's own edges at the edge's two ends close off (the
 * "wedge points"), so the overlap never leaves the neighbour and no corner
 * moves. Outline edges stay where they are, so outlines do not grow — but
 * on a shape drawn masked by its outline (pipeline/outlines.ts), whose
 * outline the mask draws, they reach past it (reachPastOutline). Where
 * the colour runs on smoothly across the edge (Gouraud, the faces sharing
 * the edge's vertices) both sides reach over, which cannot be seen; at a
 * crease only the face drawn first does (the lower face number: with exact
 * visibility a convex shape's faces are drawn in mesh order; painter's
 * order gets none there), so the later face's own edge stays exactly where
 * it is. Inside a cluster a face reaches under a neighbour only when all
 * of the neighbour's pieces come later. Edges without wedge points — cuts
 * made by the BSP or for shading, whose other side is the same face — move
 * their corners instead, along the edges next to them, and on the outline
 * only as far as it runs on nearly straight.
 *
 * The face loop (draw.ts) tags each polygon's edges and pins its corners
 * in its records (pipeline/record.ts) from what surface() finds of the
 * shape; writePiece() moves the edges as the tags say when the polygon,
 * or a piece of it, goes into the frame.
 */

import { room } from '../base/buffers.js';
import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { Frame } from '../pipeline/frame.js';
import * as record from '../pipeline/record.js';
import type { ShapeInstance } from '../scene/state.js';
import type { ClusterBsp } from '../visibility/bsp.js';
import type { FacePass, FaceScratch } from './context.js';

// The record slots (pipeline/record.ts) as this module's own constants: the
// hot loops read them as constants, where an imported binding is loaded anew
// at every use, which a Gouraud frame feels (node bench/builds.mjs shows it).
const {
  CLIP_STRIDE, IN_X, IN_Y, OUT_X, OUT_Y, OUTLINE, PIN, PV, RIM_PIN, S_IN_X, S_IN_Y, S_OUT_X, S_OUT_Y, S_PIN, S_ROOM, S_TAG, SX, SY,
  TAG, UNKNOWN_BEND, W, X, Y,
} = record;

/** Farthest a corner may stick out past the outline when it slides along it, in pixels. */
const OUTLINE_SLACK = 0.1;
/** A wedge point lies at most this many overlaps from its end (see wedgeReach). */
const WEDGE_REACH = 32;

/**
 * What the seam overlap needs of a shape, into the scratch arrays from
 * face slot `faces` and position slot `places` on: which way each face
 * faces, its thickness on screen and the shape's outline. `clip` holds the
 * shape's vertices in clip space (X Y W each). Sides are always found
 * (back-face culling reads them), the rest only with an overlap.
 */
export function surface(
  c: FacePass, s: ShapeInstance, mesh: Mesh, solid: boolean, clip: Float64Array, faces: number, places: number,
): void {
  const t = c.t, view = c.view;
  mat4.transformPointInto(t.eye, 0, s.inverse, view.eye[0]!, view.eye[1]!, view.eye[2]!);
  const ex = t.eye[0]!, ey = t.eye[1]!, ez = t.eye[2]!, planes = mesh.facePlanes, side = t.side;
  for (let f = 0; f < mesh.faceCount; f++) {
    side[faces + f] = planes[f * 4]! * ex + planes[f * 4 + 1]! * ey + planes[f * 4 + 2]! * ez - planes[f * 4 + 3]! > 0 ? 1 : -1;
  }
  if (c.overlap > 0) {
    // screen positions once per vertex (NaN behind the near plane)
    const n = mesh.vertexCount;
    t.screen = room(t.screen, 2 * n);
    const xy = t.screen, near = view.near;
    for (let v = 0; v < n; v++) {
      const W = clip[v * 3 + 2]!;
      xy[v * 2] = W >= near ? clip[v * 3]! / W : NaN;
      xy[v * 2 + 1] = W >= near ? clip[v * 3 + 1]! / W : NaN;
    }
    faceThickness(mesh, solid, t, faces, c.overlap);
    outlineBends(mesh, solid, t, faces, places);
  }
}

/**
 * The shape's outline on screen: every edge between a drawn face and one
 * facing the other way or none. Its positions are stamped in t.pins, and
 * each gets the sine of the angle the outline turns by there, from the
 * directions of the two outline edges meeting at it (1 when there are not
 * exactly two, or one is behind the eye).
 */
function outlineBends(mesh: Mesh, solid: boolean, t: FaceScratch, faces: number, at: number): void {
  const starts = mesh.faceStart, idx = mesh.indices, nb = mesh.neighbors, places = mesh.places, xy = t.screen;
  const side = t.side, pins = t.pins, ends = t.ends, dirs = t.directions, bends = t.bends, stamp = t.pinStamp;
  t.pinned = room(t.pinned, mesh.vertexCount);
  const pinned = t.pinned;
  let count = 0;
  for (let f = 0; f < mesh.faceCount; f++) {
    const sf = side[faces + f]!;
    if (sf < 0 && solid) continue;
    const a = starts[f]!, b = starts[f + 1]!;
    for (let k = a; k < b; k++) {
      const g = nb[k]!;
      // each outline edge once: from its front face, or from its one face on a boundary
      if (g >= 0 ? side[faces + g] === sf || sf < 0 : false) continue;
      t.rim[faces + f] = stamp;
      const v0 = idx[k]!, v1 = idx[k + 1 < b ? k + 1 : a]!;
      let ux = xy[v1 * 2]! - xy[v0 * 2]!, uy = xy[v1 * 2 + 1]! - xy[v0 * 2 + 1]!;
      const l = Math.hypot(ux, uy);
      // an edge with an end behind the eye (NaN) has no direction
      if (l > 0) { ux /= l; uy /= l; } else { ux = 0; uy = 0; }
      for (let e = 0; e < 2; e++) {
        const q = at + places[e === 0 ? v0 : v1]!;
        if (pins[q] !== stamp) { pins[q] = stamp; ends[q] = 0; pinned[count++] = q; }
        const c = ends[q]!;
        if (c < 2) { dirs[q * 4 + c * 2] = ux; dirs[q * 4 + c * 2 + 1] = uy; }
        if (c < 2) ends[q] = c + 1; else ends[q] = 3; // more than two: the turn is unknown
      }
    }
  }
  for (let i = 0; i < count; i++) {
    const q = pinned[i]!;
    const ax = dirs[q * 4]!, ay = dirs[q * 4 + 1]!, bx = dirs[q * 4 + 2]!, by = dirs[q * 4 + 3]!;
    const known = ends[q] === 2 && (ax !== 0 || ay !== 0) && (bx !== 0 || by !== 0);
    bends[q] = known ? Math.abs(ax * by - ay * bx) : 1;
  }
}

/**
 * Each face's thickness on screen, in pixels: twice its projected area over
 * its longest projected edge (a polygon's height across that edge), or for
 * a face of more than four corners that may be thin, its width (a disc
 * seen edge-on has short edges, so the height over one says little). An
 * edge reaches at most half its neighbour's thickness under it, so a
 * sliver at an outline is never reached past. Faces with a vertex behind
 * the near plane get no limit (their cut pieces are large).
 */
function faceThickness(mesh: Mesh, solid: boolean, t: FaceScratch, faces: number, overlap: number): void {
  const starts = mesh.faceStart, idx = mesh.indices, out = t.thickness, xy = t.screen, side = t.side;
  for (let f = 0; f < mesh.faceCount; f++) {
    // only a drawn face is reached under
    if (solid && side[faces + f]! < 0) continue;
    const a = starts[f]!, b = starts[f + 1]!;
    let area = 0, longest = 0, perimeter = 0;
    let v = idx[b - 1]!;
    let px = xy[v * 2]!, py = xy[v * 2 + 1]!;
    for (let k = a; k < b; k++) {
      v = idx[k]!;
      const x = xy[v * 2]!, y = xy[v * 2 + 1]!;
      area += px * y - x * py;
      const l = (x - px) * (x - px) + (y - py) * (y - py);
      if (l > longest) longest = l;
      perimeter += Math.sqrt(l);
      px = x; py = y;
    }
    let h = Math.abs(area) / Math.sqrt(longest);
    // A convex polygon is at least area / diameter wide, and its diameter is
    // at most half its perimeter (area here is twice the area): only a face
    // that may be thinner than the reach is measured.
    if (b - a > 4 && h === h && Math.abs(area) / perimeter < 2 * overlap) h = Math.min(h, width(idx, a, b, xy));
    // a vertex behind the near plane (NaN) or a degenerate face: no limit
    out[faces + f] = h === h && longest > 0 ? h : Infinity;
  }
}

/**
 * The width on screen of the polygon of corners idx[a..b) (xy: x y per
 * vertex): the least, over its edges, of the farthest corner from the
 * edge's line, found by rotating calipers (the farthest corner moves on
 * round the polygon as the edge does). Exact for a convex polygon; for one
 * that is not, the calipers can stop at a nearer corner, so less.
 */
function width(idx: Uint32Array, a: number, b: number, xy: Float64Array): number {
  const n = b - a;
  let least = Infinity, j = 1, steps = 0;
  for (let i = 0; i < n; i++) {
    const p = idx[a + i]! * 2, q = idx[a + ((i + 1) % n)]! * 2;
    const x0 = xy[p]!, y0 = xy[p + 1]!, dx = xy[q]! - x0, dy = xy[q + 1]! - y0, l = Math.hypot(dx, dy);
    if (!(l > 0)) continue;
    if (j < i + 1) j = i + 1;
    let w = idx[a + (j % n)]! * 2;
    // twice the triangle's area: the distance from the edge's line times l
    let d = Math.abs((xy[w]! - x0) * dy - (xy[w + 1]! - y0) * dx);
    while (steps < 2 * n) {
      w = idx[a + ((j + 1) % n)]! * 2;
      const e = Math.abs((xy[w]! - x0) * dy - (xy[w + 1]! - y0) * dx);
      if (e < d) break;
      d = e; j++; steps++;
    }
    if (d / l < least) least = d / l;
  }
  return least;
}

/**
 * The wedge points of face f's corners into the clipper points p:
 * for each pushed edge, at each end, the screen position `xy` of the
 * neighbour's corner next to that end across from the shared edge. The
 * overlap under the neighbour is then the strip along the edge that the
 * neighbour's own edges close off at both ends: it never leaves the
 * neighbour, so no corner has to move and no outline grows.
 */
export function wedges(
  mesh: Mesh, f: number, n: number, p: Float64Array, xy: Float64Array, nb: Int32Array, places: Uint32Array, t: FaceScratch,
): void {
  const a = mesh.faceStart[f]!, idx = mesh.indices;
  for (let k = 0; k < n; k++) {
    const o = k * CLIP_STRIDE;
    p[o + IN_X] = p[o + IN_Y] = p[o + OUT_X] = p[o + OUT_Y] = NaN;
    const prev = k > 0 ? k - 1 : n - 1, next = k + 1 < n ? k + 1 : 0;
    const v = idx[a + k]!;
    if (p[prev * CLIP_STRIDE + TAG]! > 0) {
      const w = wedgeVertex(mesh, nb[a + prev]!, places[v]!, places[idx[a + prev]!]!, places);
      if (w >= 0) { p[o + IN_X] = xy[w * 2]!; p[o + IN_Y] = xy[w * 2 + 1]!; }
    }
    if (p[o + TAG]! > 0) {
      const w = wedgeVertex(mesh, nb[a + k]!, places[v]!, places[idx[a + next]!]!, places);
      if (w >= 0) { p[o + OUT_X] = xy[w * 2]!; p[o + OUT_Y] = xy[w * 2 + 1]!; }
    }
  }
  limitReach(n, p, mesh.faceStart[f]!, nb, t, 0);
}

/**
 * A pushed edge reaches no further under the neighbour than reachUnder
 * allows. Without wedge points at both ends it moves its corners instead
 * (writePiece); with them, the neighbour's own edges close the strip at its
 * ends but not across: a neighbour seen nearly edge-on, thinner than the
 * overlap, would be reached past.
 */
function limitReach(n: number, p: Float64Array, corner0: number, nb: Int32Array, t: FaceScratch, base: number): void {
  for (let k = 0; k < n; k++) {
    const o = k * CLIP_STRIDE;
    if (!(p[o + TAG]! > 0)) continue;
    const g = nb[corner0 + k];
    if (g !== undefined && g >= 0) p[o + TAG] = Math.min(p[o + TAG]!, reachUnder(g, p[o + TAG]!, t, base));
  }
}

/**
 * Wedge points for a fragment's corners that are corners of its face, where
 * one of the face's own edges is pushed (t.matrix maps the shape to clip
 * space).
 */
export function fragmentWedges(mesh: Mesh, f: number, n: number, a: number, bsp: ClusterBsp, p: Float64Array, t: FaceScratch, base: number): void {
  const idx = mesh.indices, c0 = mesh.faceStart[f]!, m = mesh.faceStart[f + 1]! - c0, places = mesh.places;
  for (let k = 0; k < n; k++) {
    const o = k * CLIP_STRIDE, c = bsp.corners[a + k]!;
    if (c < 0) continue;
    const prev = k > 0 ? k - 1 : n - 1;
    const v = idx[c0 + c]!;
    for (let side = 0; side < 2; side++) {
      const edge = side === 0 ? bsp.edges[a + prev]! : bsp.edges[a + k]!, tag = side === 0 ? p[prev * CLIP_STRIDE + TAG]! : p[o + TAG]!;
      if (edge < 0 || !(tag > 0)) continue;
      // the face edge's other end: its start for the edge ending here, its end for the one starting here
      const otherCorner = side === 0 ? edge : (edge + 1) % m;
      const w = wedgeVertex(mesh, mesh.neighbors[c0 + edge]!, places[v]!, places[idx[c0 + otherCorner]!]!, places);
      if (w < 0) continue;
      // the wedge point on screen, when it is in front of the eye (else none: NaN stays)
      const pos = mesh.positions;
      mat4.projectInto(p, o + (side === 0 ? IN_X : OUT_X), t.matrix, pos[w * 3]!, pos[w * 3 + 1]!, pos[w * 3 + 2]!);
    }
  }
  // a pushed face edge reaches only as far as reachUnder allows (limitReach)
  for (let k = 0; k < n; k++) {
    const o = k * CLIP_STRIDE, e = bsp.edges[a + k]!;
    if (e < 0 || !(p[o + TAG]! > 0)) continue;
    p[o + TAG] = reachUnder(mesh.neighbors[c0 + e]!, p[o + TAG]!, t, base);
  }
}

/** The vertex of face g next to the corner at place `at` that is not at place `other` (−1 if none). */
function wedgeVertex(mesh: Mesh, g: number, at: number, other: number, places: Uint32Array): number {
  const a = mesh.faceStart[g]!, b = mesh.faceStart[g + 1]!, idx = mesh.indices;
  for (let k = a; k < b; k++) {
    if (places[idx[k]!] !== at) continue;
    const before = idx[k > a ? k - 1 : b - 1]!, after = idx[k + 1 < b ? k + 1 : a]!;
    if (places[before] !== other) return before;
    if (places[after] !== other) return after;
    return -1;
  }
  return -1;
}

/**
 * How far the fragment vertex k (clip space in p) is on screen from the
 * nearest end of the face edges it lies on — the face's own edges `before`
 * and `after` (edge codes; a cut has none) — or 0 when that cannot be told.
 * t.matrix maps the shape to clip space.
 */
export function roomOnEdges(mesh: Mesh, f: number, before: number, after: number, p: Float64Array, k: number, t: FaceScratch): number {
  const o = k * CLIP_STRIDE, w = p[o + W]!;
  if (!(w > 0)) return 0;
  const x = p[o + X]! / w, y = p[o + Y]! / w;
  const a = mesh.faceStart[f]!, n = mesh.faceStart[f + 1]! - a, m = t.matrix, pos = mesh.positions;
  let room = Infinity;
  for (let side = 0; side < 2; side++) {
    const e = side === 0 ? before : after;
    if (e < 0) continue;
    for (let end = 0; end < 2; end++) {
      const v = mesh.indices[a + ((e + end) % n)]! * 3, xy = t.onScreen;
      if (!(mat4.projectInto(xy, 0, m, pos[v]!, pos[v + 1]!, pos[v + 2]!) > 0)) return 0;
      room = Math.min(room, Math.hypot(xy[0]! - x, xy[1]! - y));
    }
  }
  return room;
}

/**
 * How far an edge reaches under face g (at slot `base + g`): the overlap,
 * but no more than half g's thickness when g has an outline edge, so a
 * sliver at the outline is never reached past, whether or not wedge
 * points close the overlap's ends along g's own edges. Elsewhere reaching
 * past a sliver only reaches into the surface beyond it.
 */
export function reachUnder(g: number, overlap: number, t: FaceScratch, base: number): number {
  return t.rim[base + g] === t.pinStamp ? Math.min(overlap, t.thickness[base + g]! / 2) : overlap;
}

/**
 * A face of a shape drawn masked by its outline (Frame.setLayer): its
 * outline edges (clip record p, n corners) reach `reach` pixels past the
 * outline — enough that every pixel the mask's outline crosses is covered
 * whole (FacePass.rimReach), so the mask alone decides how much of it the
 * shape covers — and its corners there move freely; writePiece hands
 * those corners, as they were, to the frame's outline.
 */
export function reachPastOutline(p: Float64Array, n: number, reach: number): void {
  for (let k = 0; k < n; k++) {
    const o = k * CLIP_STRIDE;
    if (p[o + TAG] === OUTLINE) p[o + TAG] = reach;
    const pin = p[o + PIN]!;
    if (pin >= 1 && pin <= 2) p[o + PIN] = RIM_PIN;
  }
}

/**
 * Writes the polygon's vertices (screen records in buf) to the frame, each
 * tagged edge pushed outwards by its overlap: an edge with wedge points by
 * the strip they close off, any other by moving its corners. A corner moves to where its two
 * moved edges cross: between a pushed edge and one that is not, it slides
 * along the latter. A corner on the shape's outline moves only along an
 * outline edge of its own polygon, and only so far that it sticks out
 * past the outline beyond it (which turns by β) by OUTLINE_SLACK at most.
 * A corner sharper than 60° between two pushed edges is cut off by a bevel
 * instead of a spike; no corner moves more than twice its overlap.
 */
export function writePiece(buf: Float64Array, n: number, frame: Frame): void {
  // on a masked shape's outline: its corners there are the outline's points, and may move (a sliver's tip)
  let tagged = false;
  if (frame.masking) {
    for (let k = 0; k < n; k++) {
      if (buf[k * PV + S_PIN] !== RIM_PIN) continue;
      frame.outlinePoint(buf[k * PV + SX]!, buf[k * PV + SY]!);
      tagged = true;
    }
  }
  for (let k = 0; k < n; k++) if (buf[k * PV + S_TAG]! > 0) { tagged = true; break; }
  if (!tagged) {
    frame.reserve(n);
    for (let k = 0; k < n; k++) frame.vertex(buf[k * PV + SX]!, buf[k * PV + SY]!);
    return;
  }
  frame.reserve(4 * n); // a corner may become two points (a bevel) or three (a tip) and an edge adds two (its wedge points)
  let area = 0;
  for (let k = 0; k < n; k++) {
    const j = k + 1 < n ? k + 1 : 0;
    area += buf[k * PV + SX]! * buf[j * PV + SY]! - buf[j * PV + SX]! * buf[k * PV + SY]!;
  }
  const sign = area >= 0 ? 1 : -1;
  // outward unit normal (nx, ny) and tag d of the edge starting at each vertex; the one ending at vertex 0 first
  let pnx = 0, pny = 0, pd = buf[(n - 1) * PV + S_TAG]!, pw = false;
  {
    const ex = buf[SX]! - buf[(n - 1) * PV + SX]!, ey = buf[SY]! - buf[(n - 1) * PV + SY]!, l = Math.sqrt(ex * ex + ey * ey);
    if (l > 1e-9) {
      pnx = (sign * ey) / l; pny = (-sign * ex) / l;
      pw = wedged(buf, n - 1, 0, pnx, pny);
      if (!pw) pd = narrowed(buf, n - 1, 0, pnx, pny, pd);
    } else pd = pd > 0 ? 0 : pd;
  }
  for (let k = 0; k < n; k++) {
    const o = k * PV, j = k + 1 < n ? k + 1 : 0, q = j * PV;
    const x = buf[o + SX]!, y = buf[o + SY]!, pin = buf[o + S_PIN]!;
    const ex = buf[q + SX]! - x, ey = buf[q + SY]! - y, l = Math.sqrt(ex * ex + ey * ey);
    let nx = 0, ny = 0, d = buf[o + S_TAG]!, w = false;
    if (l > 1e-9) {
      nx = (sign * ey) / l; ny = (-sign * ex) / l;
      w = wedged(buf, k, j, nx, ny);
      if (!w) d = narrowed(buf, k, j, nx, ny, d);
    } else d = d > 0 ? 0 : d;
    // an edge closed off by wedge points moves no corner: for the corners it is an edge inside the surface
    const t1 = pw ? 0 : pd, t2 = w ? 0 : d;
    const cos = pnx * nx + pny * ny, det = pnx * ny - pny * nx;
    const d1 = t1 > 0 ? t1 : 0, d2 = t2 > 0 ? t2 : 0;
    let most = 2 * (d1 > d2 ? d1 : d2), move: boolean;
    // a vertex of the mesh on the shape's outline (see pipeline/record.ts)
    const outline = pin >= 1 && pin <= 2;
    if (d1 > 0 && d2 > 0) move = !outline;
    else if (d1 > 0 || d2 > 0) {
      // one edge pushed: the corner slides along the other, inside the surface
      // anywhere off the outline, along the outline only as far as it stays close
      const other = d1 > 0 ? t2 : t1;
      if (other < 0 && pin > 0) {
        move = det >= 0.2 || det <= -0.2;
        const limit = outline ? OUTLINE_SLACK / Math.max(pin - 1, 1e-9) : pin === UNKNOWN_BEND ? buf[o + S_ROOM]! : 0;
        if (limit < most) most = limit;
      } else move = !outline;
    } else move = false;
    if (pin === RIM_PIN && cos < -0.5) {
      // the sharp tip of a sliver on a masked shape's outline (a fan's apex: a cone's tip, a sphere's
      // pole), between its neighbours': it reaches on past the outline, which its neighbours' edges,
      // pushed, would leave uncovered there
      const bx = pnx + nx, by = pny + ny, bl = Math.sqrt(bx * bx + by * by), reach = 2 * frame.outlines.reach;
      frame.vertex(x + pnx * d1, y + pny * d1);
      if (bl > 1e-9) frame.vertex(x + (bx / bl) * reach, y + (by / bl) * reach);
      frame.vertex(x + nx * d2, y + ny * d2);
    } else if (!move) frame.vertex(x, y);
    else if (d1 > 0 && d2 > 0 && cos < -0.5) {
      frame.vertex(x + pnx * d1, y + pny * d1);
      frame.vertex(x + nx * d2, y + ny * d2);
    } else if (det < 0.2 && det > -0.2) {
      // nearly straight on: δ·(n₁ + n₂)/(1 + n₁·n₂) lies δ from both moved edges;
      // nearly turning back (a sliver's tip): stay
      if (cos > 0) {
        // (on a masked shape's outline the two edges run on past it: the farther reach, so the outline's pixels are covered)
        const m = (pin === RIM_PIN ? (d1 > d2 ? d1 : d2) : (d1 + d2) / 2) / (1 + cos);
        frame.vertex(x + (pnx + nx) * m, y + (pny + ny) * m);
      } else frame.vertex(x, y);
    } else {
      // the point with n₁·p = d₁ and n₂·p = d₂
      let dx = (d1 * ny - d2 * pny) / det, dy = (pnx * d2 - nx * d1) / det;
      const len2 = dx * dx + dy * dy;
      if (len2 > most * most) { const k2 = most / Math.sqrt(len2); dx *= k2; dy *= k2; }
      frame.vertex(x + dx, y + dy);
    }
    if (w) {
      // the strip under the neighbour, closed off along the neighbour's own edges at both ends
      wedgePoint(frame, x, y, nx, ny, d, buf[o + S_OUT_X]!, buf[o + S_OUT_Y]!);
      wedgePoint(frame, buf[q + SX]!, buf[q + SY]!, nx, ny, d, buf[q + S_IN_X]!, buf[q + S_IN_Y]!);
    }
    pnx = nx; pny = ny; pd = d; pw = w;
  }
}

/**
 * The edge from vertex k to vertex j (outward normal nx, ny) is pushed and
 * has wedge points at both ends on the neighbour's side, and the strip they
 * close off does not cross itself — a neighbour seen nearly edge-on could
 * put the points past each other along the edge.
 */
function wedged(buf: Float64Array, k: number, j: number, nx: number, ny: number): boolean {
  const d = buf[k * PV + S_TAG]!;
  if (!(d > 0)) return false;
  const ax = buf[k * PV + SX]!, ay = buf[k * PV + SY]!, bx = buf[j * PV + SX]!, by = buf[j * PV + SY]!;
  const ta = reachAlong(ax, ay, buf[k * PV + S_OUT_X]!, buf[k * PV + S_OUT_Y]!, nx, ny, d, bx - ax, by - ay);
  const tb = reachAlong(bx, by, buf[j * PV + S_IN_X]!, buf[j * PV + S_IN_Y]!, nx, ny, d, ax - bx, ay - by);
  // both ends' points move towards the other end by less than the edge's length between them
  return ta === ta && tb === tb && ta + tb < 0.9 * ((bx - ax) * (bx - ax) + (by - ay) * (by - ay));
}

/**
 * The overlap of a pushed edge whose wedge points cannot close it off: no
 * more than half the neighbour's width at either end (how far its far
 * corners there lie from the edge), so it never reaches past a sliver.
 */
function narrowed(buf: Float64Array, k: number, j: number, nx: number, ny: number, d: number): number {
  if (!(d > 0)) return d;
  const wa = buf[k * PV + S_OUT_X]!, wb = buf[j * PV + S_IN_X]!;
  if (wa !== wa || wb !== wb) return d; // no wedge points: limited when tagged (reachUnder)
  const a = nx * (wa - buf[k * PV + SX]!) + ny * (buf[k * PV + S_OUT_Y]! - buf[k * PV + SY]!);
  const b = nx * (wb - buf[j * PV + SX]!) + ny * (buf[j * PV + S_IN_Y]! - buf[j * PV + SY]!);
  const width = Math.min(a, b);
  return width > 0 ? Math.min(d, width / 2) : 0;
}

/**
 * How far, along the edge towards its other end (ex, ey), the wedge point
 * at the end (x, y) lies, times the edge's length (NaN when there is no
 * wedge point on the neighbour's side).
 */
function reachAlong(x: number, y: number, wx: number, wy: number, nx: number, ny: number, d: number, ex: number, ey: number): number {
  const dx = wx - x, dy = wy - y, along = nx * dx + ny * dy;
  if (!(along > 1e-9)) return NaN;
  return wedgeReach(x, y, wx, wy, d, along) * (dx * ex + dy * ey);
}

/**
 * The point where the edge with outward normal (nx, ny), pushed by d, meets
 * the segment from its end (x, y) to the wedge point (wx, wy) — at most the
 * wedge point itself, when the neighbour is thinner than d there — written
 * to the frame; the end itself when the wedge point is not on the
 * neighbour's side.
 */
function wedgePoint(frame: Frame, x: number, y: number, nx: number, ny: number, d: number, wx: number, wy: number): void {
  const along = nx * (wx - x) + ny * (wy - y);
  if (!(along > 1e-9)) { frame.vertex(x, y); return; }
  const u = wedgeReach(x, y, wx, wy, d, along);
  frame.vertex(x + u * (wx - x), y + u * (wy - y));
}

/**
 * How far a wedge point goes from its end towards the wedge point (wx, wy)
 * of a neighbour's edge that leaves at `along` to the pushed edge's normal:
 * to the pushed edge (d / along), or all the way when the neighbour is
 * thinner — and never more than WEDGE_REACH overlaps from the end. A
 * neighbour seen nearly edge-on has an edge almost along this one, and the
 * pushed line would meet it far away (found by the property tests: 200 px);
 * stopping short stays on the neighbour's edge, so the strip only narrows.
 * 32 overlaps (16 px) leaves the sharp tips of cones and stars as they were;
 * 8 left 25 more crack pixels on the cone (npm run bench:seams).
 */
function wedgeReach(x: number, y: number, wx: number, wy: number, d: number, along: number): number {
  const len = Math.hypot(wx - x, wy - y);
  return Math.min(1, d / along, (WEDGE_REACH * d) / len);
}
