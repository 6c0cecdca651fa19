/**
 * The records a polygon travels in through the face stage, one vertex
 * after another in a Float64Array, and the names of their slots. A reader
 * takes a vertex's values into named locals (`p[o + TAG]`), never bare
 * offsets.
 *
 * The clip record, CLIP_STRIDE values per vertex (the clipper's points):
 * clip-space X Y W, the vertex colour r g b — both linear in clip space, so
 * a cut point gets the values of the 3D point it lies on — then what the
 * seam overlap needs (faces/seams.ts): the tag of the edge that starts at the
 * vertex; its pin, which says how it may move; its room along an outline
 * edge; and the wedge points of the edges ending and starting there.
 *
 * The screen record, PV values per vertex (the projected polygon and the
 * pieces cut from it for shading): screen x y, then the same seam values.
 */

import type { ClipRecord } from './clip.js';

// ── clip record ──
export const X = 0, Y = 1, W = 2, R = 3, G = 4, B = 5, TAG = 6, PIN = 7, ROOM = 8, IN_X = 9, IN_Y = 10, OUT_X = 11, OUT_Y = 12;
export const CLIP_STRIDE = 13;
/** The slots a clip cut interpolates: position and colour. */
const LINEAR = 6;

// ── screen record ──
export const SX = 0, SY = 1, S_TAG = 2, S_PIN = 3, S_ROOM = 4, S_IN_X = 5, S_IN_Y = 6, S_OUT_X = 7, S_OUT_Y = 8;
export const PV = 9;

/**
 * Edge tags, per vertex for the edge that starts there: > 0 the overlap in
 * pixels; EDGE_INSIDE (0) an edge inside the surface whose neighbour
 * reaches under this polygon instead, or a cut along the picture's edge;
 * OUTLINE an edge that must not move.
 */
export const OUTLINE = -1, EDGE_INSIDE = 0;
/**
 * Pins: 0 for a vertex inside the surface, 1 + sin(β) for one on the
 * shape's outline, which turns by β there, or UNKNOWN_BEND for a point cut
 * into an edge (by the BSP or for shading): the edge is straight, so along
 * an outline edge it may slide as far as its room.
 */
export const UNKNOWN_BEND = 3;
/**
 * The pin of a vertex on the outline of a shape drawn masked by it
 * (pipeline/outlines.ts): it moves freely, and is a point of the outline.
 */
export const RIM_PIN = 4;

/**
 * The clip record for the clipper: a point cut at a clipping plane keeps
 * its edge's tag when the edge goes on into the picture, and is an inside
 * edge when the edge runs along the plane; it is pinned nowhere, with
 * unlimited room and no wedge points.
 */
export const FACE_CLIP: ClipRecord = {
  stride: CLIP_STRIDE,
  linear: LINEAR,
  cut(out, o, src, p, entering) {
    out[o + TAG] = entering ? src[p + TAG]! : EDGE_INSIDE;
    out[o + PIN] = 0;
    out[o + ROOM] = Infinity;
    out[o + IN_X] = out[o + IN_Y] = out[o + OUT_X] = out[o + OUT_Y] = NaN;
  },
};

/**
 * A point cut into the screen record (for shading) at u along the edge from
 * the vertex at p to the one at q of src, into out at o: `kept` when the
 * edge comes from inside the kept part, so it keeps its tag; else the new
 * edge along the cut joins the other piece and gets the overlap `inner`.
 * Its room runs to the nearer end of the edge.
 */
export function cutScreenPoint(out: Float64Array, o: number, src: Float64Array, p: number, q: number, u: number, kept: boolean, inner: number): void {
  out[o + SX] = src[p + SX]! + u * (src[q + SX]! - src[p + SX]!);
  out[o + SY] = src[p + SY]! + u * (src[q + SY]! - src[p + SY]!);
  out[o + S_TAG] = kept ? src[p + S_TAG]! : inner;
  out[o + S_PIN] = UNKNOWN_BEND;
  out[o + S_ROOM] = Math.min(u, 1 - u) * Math.hypot(src[q + SX]! - src[p + SX]!, src[q + SY]! - src[p + SY]!);
  out[o + S_IN_X] = out[o + S_IN_Y] = out[o + S_OUT_X] = out[o + S_OUT_Y] = NaN;
}
