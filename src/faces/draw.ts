/**
 * The face loop: a shape's vertices to homogeneous pixel space, then per
 * face — back-face test, frustum reject, clip, project, shade — and out
 * into the frame.
 *
 * The back-face test runs in the shape's own (object) space: the eye is
 * mapped there once per shape, and a face is back-facing when the eye is
 * not in front of its plane, n·eye − d ≤ 0 — a test with the eye's
 * position, not the view direction, which under perspective misjudges faces
 * away from the centre of the picture. An affine map keeps
 * which side of a plane a point is on, so the test is exact under any
 * scale, shear or mirroring without transforming a single normal.
 *
 * Shading is flat (the surface's normal at the face centre) or Gouraud:
 * the lighting equation at each vertex, once per vertex and frame, and the
 * colours interpolated over the screen by gradients (shade/strips.ts).
 * Where a polygon's colour field comes from is a handler the caller picks
 * (FieldSource): the polygon's own vertices, the whole face it is a piece
 * of, or none.
 *
 * The seam overlap (seams.ts) is set up here in each polygon's records:
 * which edges reach under a neighbour, and how far each corner may move.
 *
 * Fill (FillProperties, 12.4.2): a hatched shape's polygons are each drawn
 * a second time in its hatch pattern, unlit, over the fill; one that is not
 * filled is drawn in the pattern alone, with nothing to shade; one neither
 * filled nor hatched draws nothing.
 */

import { room } from '../base/buffers.js';
import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import { CUT, OUT_NEAR, REJECT, farCodes, outcode } from '../pipeline/clip.js';
import * as record from '../pipeline/record.js';
import type { Frame } from '../pipeline/frame.js';
import type { View } from '../pipeline/view.js';
import type { ShapeInstance } from '../scene/state.js';
import { fitField, GRADIENT, packRgb } from '../shade/gouraud.js';
import { shade, shadeInto } from '../shade/lighting.js';
import type { ClusterBsp } from '../visibility/bsp.js';
import { FacePass, shows, type FaceScratch, type FaceTarget } from './context.js';
import { fragmentWedges, reachPastOutline, reachUnder, roomOnEdges, surface, wedges, writePiece } from './seams.js';
import { solidOf } from '../scene/bounds.js';
import { closedConvex, roundOutline } from './outline.js';
import { addOver, lightOver } from './texture.js';

// The record slots (pipeline/record.ts) as this module's own constants: the
// hot loops read them as constants, where an imported binding is loaded anew
// at every use, which a Gouraud frame feels (node bench/builds.mjs shows it).
const {
  B, CLIP_STRIDE, G, IN_X, IN_Y, OUTLINE, OUT_X, OUT_Y, PIN, PV, R, ROOM, S_IN_X, S_IN_Y, S_OUT_X, S_OUT_Y,
  S_PIN, S_ROOM, S_TAG, SX, SY, TAG, UNKNOWN_BEND, W, X, Y,
} = record;

export type { FacePass };

/** The face stage of one renderer, filling `frame`. */
export function facePass(frame: Frame): FacePass {
  const c = new FacePass(frame);
  c.sink = new FaceSink(c);
  return c;
}

/** Which faces drawShape emits: all in mesh order, or the back-facing ones before the front-facing ones. */
export const ALL_FACES = 0, BACK_THEN_FRONT = 1;

/**
 * Where a Gouraud polygon's colour field comes from, picked by the caller
 * for each polygon. `before` runs on the clip records before clipping,
 * `after` on the projected polygon (pieces[0]) and its clipped records;
 * `after` returns how many source vertices the field is fitted to
 * (strips.sourceXY / sourceRGB), 0 for none (flat).
 */
interface FieldSource {
  before(t: FaceScratch, n: number, near: boolean): void;
  after(t: FaceScratch, n: number, near: boolean): number;
}

/**
 * The polygon's own vertex colours: its vertices as given, unless the near
 * plane cuts it, when only its clipped vertices are on screen.
 */
const OWN: FieldSource = {
  before(t, n, near) {
    if (near) return;
    const p = t.clipper.points, st = t.strips, xy = st.sourceXY, rgb = st.sourceRGB;
    for (let k = 0; k < n; k++) {
      const o = k * CLIP_STRIDE, w = p[o + W]!;
      xy[k * 2] = p[o + X]! / w;
      xy[k * 2 + 1] = p[o + Y]! / w;
      rgb[k * 3] = p[o + R]!; rgb[k * 3 + 1] = p[o + G]!; rgb[k * 3 + 2] = p[o + B]!;
    }
    st.sourceCount = n;
  },
  after(t, n, near) {
    const st = t.strips;
    if (!near) return st.sourceCount;
    // near-clipped: the clipped vertices, coloured along their edges
    const pts = t.clipper.points, poly = st.pieces[0]!, xy = st.sourceXY, rgb = st.sourceRGB;
    for (let k = 0; k < n; k++) {
      xy[k * 2] = poly[k * PV + SX]!;
      xy[k * 2 + 1] = poly[k * PV + SY]!;
      const o = k * CLIP_STRIDE;
      rgb[k * 3] = pts[o + R]!; rgb[k * 3 + 1] = pts[o + G]!; rgb[k * 3 + 2] = pts[o + B]!;
    }
    return (st.sourceCount = n);
  },
};

/** The whole face the polygon is a piece of, already in the source (faceSource). */
const FACE: FieldSource = {
  before() {},
  after(t) {
    return t.strips.sourceCount;
  },
};

/** No field: the polygon is shaded flat. */
const FLAT: FieldSource = {
  before() {},
  after() {
    return 0;
  },
};

/**
 * Draws a shape's mesh: every face, in mesh order or (BACK_THEN_FRONT, for
 * a convex shape) its back faces before its front faces.
 */
export function drawShape(c: FacePass, s: ShapeInstance, mesh: Mesh, solid: boolean, order: number = ALL_FACES): void {
  if (!shows(s)) return;
  const frame = c.frame, stats = frame.stats, t = c.t, view = c.view;
  stats.polygonsIn += mesh.faceCount;
  c.beginFill(s);
  t.reserve(mesh.vertexCount, mesh.maxFaceVertices);
  t.reserveSurface(mesh.faceCount, mesh.vertexCount);
  t.reserveFaces(mesh.faceCount);
  t.nextStamp();

  // Vertices → (X, Y, W) and outcodes.
  toClip(mat4.multiply(t.matrix, view.viewProjection, s.object), mesh.positions, 0, mesh.vertexCount, t.clip, 3, t.codes, view);
  c.tex.begin(s, mesh, t.matrix);
  const textured = c.tex.image >= 0;
  surface(c, s, mesh, solid, t.clip, 0, 0);
  const side = t.side;
  // A Text's glyph triangles lie in one plane and nowhere over one another:
  // painted in any order, those of one fill share an element, with no seam
  // between them to cover (so no overlap either).
  const flat = s.geometry.nodeType === 'Text';
  patchesOf(c, s, mesh, solid, 0);
  // Back-then-front order needs two passes only when back faces are drawn.
  const passes = order === BACK_THEN_FRONT && !solid ? 2 : 1;

  // Back-then-front order is given for convex shapes: the faces of one pass
  // of a primitive cannot overlap one another, but where one reaches under
  // its neighbour it is painted before it (Frame.mustFollow). (A mesh may
  // pass as convex and still overlap itself: a flat one with faces over faces.)
  // (a textured face is its pieces, then its light over them: in that order, so never a group's)
  const grouped = order === BACK_THEN_FRONT && (flat || s.kind !== 'mesh') && !textured;
  // a see-through convex body: each side one layer, composited whole (pipeline/frame.ts); with exact
  // visibility only, where a body's faces are drawn together (painter's order mixes them with others')
  const body = mesh.convex && (solid || passes === 2) && c.meshOrder;
  // a small convex body: each side one group masked by its outline (pipeline/outlines.ts)
  const masked = body && c.masks && c.overlap > 0 && !flat && !textured && fitsMask(t.screen, mesh.vertexCount) && closedConvex(s, mesh);
  // (a textured face's light is in a blend layer instead: faces/texture.ts)
  const layered = masked || (body && s.material.transparency > 0 && !textured);
  for (let pass = 0; pass < passes; pass++) {
    if (grouped) frame.beginGroup();
    // as in drawFragments: the front side 2·id, the back 2·id + 1 (two passes: the back first)
    if (layered) frame.setLayer(s.id * 2 + (passes === 2 && pass === 0 ? 1 : 0), masked);
    if (masked && c.trueOutlines) roundOutline(c, s);
    for (let f = 0; f < mesh.faceCount; f++) {
      const back = side[f]! < 0;
      t.polyOf[f] = -1;
      if (passes === 2 && back !== (pass === 0)) continue;
      if (back && solid) { stats.culledBackface++; continue; }
      c.patch = c.patches.of[f]!;
      drawFace(c, s, mesh, f, back, grouped);
      c.patch = -1;
    }
    if (grouped) frame.endGroup();
  }
  frame.setLayer(-1);
  c.tex.end();
}

/** The most pixels across, each way, a shape drawn masked by its outline may cover (a mask's cost grows with its area, its gain with the outline's share of it). */
export const MASK_MAX_PX = 256;

/** Whether the shape's n vertices (screen x y pairs, NaN behind the eye) lie within MASK_MAX_PX by MASK_MAX_PX. */
function fitsMask(xy: Float64Array, n: number): boolean {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let v = 0; v < n; v++) {
    const x = xy[v * 2]!, y = xy[v * 2 + 1]!;
    if (!(x === x && y === y)) return false;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  return x1 - x0 <= MASK_MAX_PX && y1 - y0 <= MASK_MAX_PX;
}

/**
 * The gradient patches of the shape's drawn faces (shade/patches.ts), face
 * f at slot base + f, with t.clip and t.side holding the shape's vertices
 * and sides: only with Gouraud shading of a filled shape. Computes every
 * drawn vertex's colour into the cache, for this stamp. Without patches,
 * every face is a patch of none (c.patches.of −1).
 */
function patchesOf(c: FacePass, s: ShapeInstance, mesh: Mesh, solid: boolean, base: number): void {
  const t = c.t, patches = c.patches;
  patches.of = room(patches.of, base + mesh.faceCount);
  if (!(c.gouraud && c.filled) || s.geometry.nodeType === 'Text' || mesh.faceCount < 2) {
    patches.of.fill(-1, base, base + mesh.faceCount);
    return;
  }
  const idx = mesh.indices, starts = mesh.faceStart, side = t.side;
  for (let f = 0; f < mesh.faceCount; f++) {
    const back = side[base + f]! < 0;
    if (back && solid) continue;
    for (let k = starts[f]!; k < starts[f + 1]!; k++) vertexColor(c, s, mesh, idx[k]!, back);
  }
  // screen positions: the seams' (surface()), or made here
  if (!(c.overlap > 0)) {
    t.screen = room(t.screen, 2 * mesh.vertexCount);
    const clip = t.clip, near = c.view.near;
    for (let v = 0; v < mesh.vertexCount; v++) {
      const W = clip[v * 3 + 2]!;
      t.screen[v * 2] = W >= near ? clip[v * 3]! / W : NaN;
      t.screen[v * 2 + 1] = W >= near ? clip[v * 3 + 1]! / W : NaN;
    }
  }
  patches.grow(mesh, base, side, solid, t.screen, t.vrgb, c.tolerance, c.nextKey, c.frame.width, c.frame.height);
}

/**
 * Face f of the shape whole, from its vertices in t.clip and t.codes, into
 * the frame: frustum reject, its seams set up, shaded. An edge reaches
 * under a neighbour drawn later (after it in mesh order), or across an
 * edge where the colour runs on. `grouped`: the face is in a run painted
 * in any order (Frame.beginGroup), so it is marked to follow the
 * neighbours that reach under it. Notes its first polygon in t.polyOf.
 */
function drawFace(c: FacePass, s: ShapeInstance, mesh: Mesh, f: number, back: boolean, grouped: boolean): void {
  const frame = c.frame, t = c.t, clip = t.clip, codes = t.codes;
  const starts = mesh.faceStart, idx = mesh.indices, nb = mesh.neighbors, shared = mesh.sharedEdges;
  const a = starts[f]!, b = starts[f + 1]!;
  let all = 0xffff, any = 0;
  for (let k = a; k < b; k++) {
    const code = codes[idx[k]!]!;
    all &= code;
    any |= code;
  }
  t.polyOf[f] = -1;
  if ((all & REJECT) !== 0) { frame.stats.culledFrustum++; return; }
  const flat = s.geometry.nodeType === 'Text';
  // a shape drawn in its hatch pattern alone has no colours to shade
  const gouraud = c.gouraud && c.filled, seams = c.overlap > 0 && !flat, overlap = c.overlap;
  const side = t.side, places = mesh.places, pins = t.pins, bends = t.bends, stamp = t.pinStamp;
  const p = t.clipper.points;
  for (let k = 0; k < b - a; k++) {
    const v = idx[a + k]!, o = k * CLIP_STRIDE;
    p[o + X] = clip[v * 3]!;
    p[o + Y] = clip[v * 3 + 1]!;
    p[o + W] = clip[v * 3 + 2]!;
    if (gouraud) {
      const rgb = vertexColor(c, s, mesh, v, back);
      p[o + R] = t.vrgb[rgb]!; p[o + G] = t.vrgb[rgb + 1]!; p[o + B] = t.vrgb[rgb + 2]!;
    }
    // reach under a drawn neighbour, never past its far side
    const g = nb[a + k]!;
    const smooth = gouraud && shared[a + k] === 1;
    p[o + TAG] = !seams || g < 0 || side[g] !== side[f] ? OUTLINE
      : (g > f && c.meshOrder) || smooth ? overlap : 0;
    // a neighbour before it in this run reaching under it (not across a smooth edge, where both reach and neither shows)
    if (grouped && seams && g >= 0 && g < f && !smooth && side[g] === side[f] && t.polyOf[g]! >= 0) {
      frame.mustFollow(t.polyOf[g]!);
    }
    p[o + PIN] = seams && pins[places[v]!] === stamp ? 1 + bends[places[v]!]! : 0;
    p[o + ROOM] = Infinity;
  }
  if (seams) wedges(mesh, f, b - a, p, t.screen, nb, places, t);
  if (seams && frame.masking) reachPastOutline(p, b - a, c.rimReach);
  t.strips.inner = seams ? Math.min(overlap, t.thickness[f]! / 2) : 0;
  const first = frame.count;
  emitFace(c, s, mesh, f, back, b - a, any, OWN);
  frame.dropFollows();
  t.polyOf[f] = frame.count > first ? first : -1;
}

/**
 * Draws pieces of faces cut by a cluster's BSP (visibility/bsp.ts), in the
 * order given: world-space vertices to (X, Y, W), then as any face. Each
 * fragment is shaded as the face it came from — flat in the face's colour,
 * or with the colour field of the whole face — so the pieces of one face
 * meet without a visible edge. `runs[from..to)` is the order as runs of
 * fragments (ClusterBsp.traverse). Back faces of solid shapes are culled
 * here; returns how many fragments are left. A BSP built in its mesh's own
 * space (shared by the mesh's instances) is drawn for `instance`: its
 * planes are tested against the eye in the instance's coordinates, and its
 * fragments are carried to the screen by the instance's matrix.
 */
export function drawFragments(
  c: FacePass, bsp: ClusterBsp, instance: ShapeInstance | null, runs: Uint32Array, from: number, to: number,
  shapes: readonly ShapeInstance[], meshes: readonly (Mesh | null)[],
): number {
  const frame = c.frame, t = c.t, view = c.view, overlap = c.overlap;
  const pos = bsp.positions, start = bsp.start, planes = bsp.planes, edges = bsp.edges;
  const local = bsp.objectSpace && instance !== null;
  if (local) mat4.transformPointInto(t.eye, 0, instance.inverse, view.eye[0]!, view.eye[1]!, view.eye[2]!);
  const ex = local ? t.eye[0]! : view.eye[0]!, ey = local ? t.eye[1]! : view.eye[1]!, ez = local ? t.eye[2]! : view.eye[2]!;
  // The fragments in order, less the back faces of solid shapes (the order
  // leaves them in), each one's side noted for the drawing below.
  t.fragmentIds = room(t.fragmentIds, bsp.fragments);
  t.fragmentBack = room(t.fragmentBack, bsp.fragments);
  const ids = t.fragmentIds, behind = t.fragmentBack, solid = bsp.solid;
  let kept = 0;
  for (let r = from; r < to; r += 2) {
    for (let g = runs[r]!, end = runs[r + 1]!; g < end; g++) {
      const q = g * 4;
      const back = !(planes[q]! * ex + planes[q + 1]! * ey + planes[q + 2]! * ez - planes[q + 3]! > 0);
      if (back && solid[g] === 1) continue;
      behind[kept] = back ? 1 : 0;
      ids[kept++] = g;
    }
  }
  let current = -1;
  if (overlap > 0) {
    // the seams need each member's face sides, thicknesses and outline, and
    // where each face's first piece is drawn in this order
    t.reserveSurface(bsp.faceSlots, bsp.vertexSlots);
    for (let m = 0; m < bsp.memberShapes.length; m++) {
      const s = local ? instance : shapes[bsp.memberShapes[m]!]!, mesh = meshes[s.id]!;
      t.reserve(mesh.vertexCount, mesh.maxFaceVertices);
      toClip(mat4.multiply(t.matrix, view.viewProjection, s.object), mesh.positions, 0, mesh.vertexCount, t.clip, 3, t.codes, view);
      surface(c, s, mesh, solidOf(s.geometry), t.clip, bsp.memberFaceBase[m]!, bsp.memberVertexBase[m]!);
    }
    t.firstDrawn = room(t.firstDrawn, bsp.faceSlots);
    t.firstDrawn.fill(-1, 0, bsp.faceSlots);
    for (let i = kept - 1; i >= 0; i--) t.firstDrawn[bsp.faceBase[ids[i]!]! + bsp.face[ids[i]!]!] = i;
  }
  // a mesh that is a cluster of its own: the gradient patches of its faces, with its vertex colours for this call
  let patched = -1;
  if (c.gouraud && bsp.memberShapes.length === 1) {
    const s = local ? instance : shapes[bsp.memberShapes[0]!]!, mesh = meshes[s.id]!;
    if (shows(s)) {
      const solid = solidOf(s.geometry);
      t.reserve(mesh.vertexCount, mesh.maxFaceVertices);
      if (!(overlap > 0)) {
        // (with the seams, the member's vertices and sides are in place already)
        t.reserveSurface(bsp.faceSlots, bsp.vertexSlots);
        toClip(mat4.multiply(t.matrix, view.viewProjection, s.object), mesh.positions, 0, mesh.vertexCount, t.clip, 3, t.codes, view);
        surface(c, s, mesh, solid, t.clip, bsp.memberFaceBase[0]!, bsp.memberVertexBase[0]!);
      }
      t.nextStamp();
      c.beginFill(s);
      patchesOf(c, s, mesh, solid, bsp.memberFaceBase[0]!);
      patched = s.id;
    }
  }
  for (let i = 0; i < kept; i++) {
    const g = ids[i]!;
    const a = start[g]!, n = start[g + 1]! - a;
    const s = local ? instance : shapes[bsp.shape[g]!]!, mesh = meshes[s.id]!, f = bsp.face[g]!;
    if (!shows(s)) { frame.stats.polygonsIn--; continue; }
    t.reserve(Math.max(n, mesh.vertexCount), Math.max(n, mesh.maxFaceVertices));
    if (s.id !== current) {
      // a new shape: its matrix, its eye, fresh vertex colours
      current = s.id;
      mat4.multiply(t.matrix, view.viewProjection, s.object);
      mat4.transformPointInto(t.eye, 0, s.inverse, view.eye[0]!, view.eye[1]!, view.eye[2]!);
      if (s.id !== patched) t.nextStamp();
      c.beginFill(s);
      c.tex.begin(s, mesh, t.matrix);
    }
    const codes = t.codes, p = t.clipper.points;
    toClip(local ? t.matrix : view.viewProjection, pos, a, n, p, CLIP_STRIDE, codes, view);
    let all = 0xffff, any = 0;
    for (let k = 0; k < n; k++) {
      all &= codes[k]!;
      any |= codes[k]!;
    }
    if ((all & REJECT) !== 0) { frame.stats.culledFrustum++; continue; }
    const back = behind[i] === 1;
    // a piece of a see-through convex body: its side's layer (pipeline/frame.ts)
    frame.setLayer(s.material.transparency > 0 && mesh.convex && c.tex.image < 0 ? s.id * 2 + (back ? 1 : 0) : -1);
    // Edge tags (pipeline/record.ts). A cut by the BSP joins another piece
    // of the same face: the piece on the far side of the splitter is drawn
    // first and reaches under the other. A face's own edge reaches under
    // its neighbour when every piece of the neighbour comes later in this
    // frame's order (t.firstDrawn): then whatever is drawn between them and
    // in front of the neighbour is drawn over the overlap too. Across an
    // edge where the colour runs on (Gouraud, the same two vertices) it
    // reaches over as well, as in a shape drawn whole: the overlap cannot be
    // seen there, and a face split by a splitter into pieces drawn before
    // and after its neighbour's would otherwise leave the edge open.
    const base = bsp.faceBase[g]!, vbase = bsp.vertexBase[g]!, side = t.side;
    const corner0 = mesh.faceStart[f]!;
    for (let k = 0; k < n; k++) {
      const e = edges[a + k]!, corner = bsp.corners[a + k]!, o = k * CLIP_STRIDE;
      let tag = OUTLINE, pin = 0;
      if (overlap > 0) {
        const reach = reachUnder(f, overlap, t, base);
        if (e < 0) {
          const q = (-1 - e) * 4, cp = bsp.cutPlanes;
          tag = cp[q]! * ex + cp[q + 1]! * ey + cp[q + 2]! * ez - cp[q + 3]! < 0 ? reach : 0;
        } else {
          const other = mesh.neighbors[corner0 + e]!;
          if (other >= 0 && side[base + other] === side[base + f]) {
            tag = t.firstDrawn[base + other]! > i || (c.gouraud && c.filled && mesh.sharedEdges[corner0 + e] === 1) ? overlap : 0;
          }
        }
        // a point a split made lies on an edge of the face or inside it; a corner may be on the outline
        const place = vbase + mesh.places[mesh.indices[corner0 + (corner < 0 ? 0 : corner)]!]!;
        pin = corner < 0 ? UNKNOWN_BEND : t.pins[place] === t.pinStamp ? 1 + t.bends[place]! : 0;
      }
      p[o + TAG] = tag;
      p[o + PIN] = pin;
      p[o + ROOM] = pin === UNKNOWN_BEND ? roomOnEdges(mesh, f, edges[a + (k > 0 ? k - 1 : n - 1)]!, edges[a + k]!, p, k, t) : Infinity;
      p[o + IN_X] = p[o + IN_Y] = p[o + OUT_X] = p[o + OUT_Y] = NaN;
    }
    if (overlap > 0) fragmentWedges(mesh, f, n, a, bsp, p, t, base);
    t.strips.inner = overlap > 0 ? Math.min(overlap, t.thickness[bsp.faceBase[g]! + f]! / 2) : 0;
    let field = FLAT;
    if (c.gouraud && c.filled) {
      field = FACE;
      if (faceSource(c, s, mesh, f, back) === 0) {
        // The face reaches behind the eye and has no field on screen: colour
        // the fragment's own vertices from the face's, in the face's plane,
        // and shade it as a polygon of its own (cut at the near plane if it must be).
        fragmentColors(c, s, mesh, f, back, pos, a, n, local);
        field = OWN;
      }
    }
    c.patch = s.id === patched ? c.patches.of[base + f]! : -1;
    emitFace(c, s, mesh, f, back, n, any, field);
    c.patch = -1;
  }
  frame.setLayer(-1);
  c.tex.end();
  return kept;
}

/**
 * The colours at fragment vertices a … a + n − 1 (world positions in pos,
 * or object positions when `local`) into the clip records: each the face's
 * vertex colours blended by its barycentric weights in the fan triangle
 * (0, k, k + 1) of face f holding it (the nearest, for a point just
 * outside all).
 */
function fragmentColors(
  c: FacePass, s: ShapeInstance, mesh: Mesh, f: number, back: boolean, pos: Float64Array, a: number, n: number, local: boolean,
): void {
  const t = c.t, p = t.clipper.points;
  const c0 = mesh.faceStart[f]!, m = mesh.faceStart[f + 1]! - c0, idx = mesh.indices, mp = mesh.positions;
  const inv = s.inverse, w = t.world;
  // the face's dominant axis: barycentric weights in the other two coordinates
  const pl = mesh.facePlanes, ax = Math.abs(pl[f * 4]!), ay = Math.abs(pl[f * 4 + 1]!), az = Math.abs(pl[f * 4 + 2]!);
  const u = ax >= ay && ax >= az ? 1 : 0, v = ax >= ay && ax >= az ? 2 : ay >= az ? 2 : 1;
  for (let k = 0; k < n; k++) {
    if (local) { w[0] = pos[(a + k) * 3]!; w[1] = pos[(a + k) * 3 + 1]!; w[2] = pos[(a + k) * 3 + 2]!; } else mat4.transformPointInto(w, 0, inv, pos[(a + k) * 3]!, pos[(a + k) * 3 + 1]!, pos[(a + k) * 3 + 2]!);
    const px = w[u]!, py = w[v]!;
    let best = -Infinity, b0 = 1, b1 = 0, b2 = 0, tri = 1;
    for (let j = 1; j + 1 < m; j++) {
      const i0 = idx[c0]! * 3, i1 = idx[c0 + j]! * 3, i2 = idx[c0 + j + 1]! * 3;
      const x0 = mp[i0 + u]!, y0 = mp[i0 + v]!, x1 = mp[i1 + u]!, y1 = mp[i1 + v]!, x2 = mp[i2 + u]!, y2 = mp[i2 + v]!;
      const d = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
      if (d === 0) continue;
      const l1 = ((px - x0) * (y2 - y0) - (x2 - x0) * (py - y0)) / d, l2 = ((x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)) / d;
      const l0 = 1 - l1 - l2, worst = Math.min(l0, l1, l2);
      if (worst > best) { best = worst; b0 = l0; b1 = l1; b2 = l2; tri = j; }
    }
    const ca = vertexColor(c, s, mesh, idx[c0]!, back);
    const cb = vertexColor(c, s, mesh, idx[c0 + tri]!, back);
    const cc = vertexColor(c, s, mesh, idx[c0 + tri + 1]!, back);
    for (let ch = 0; ch < 3; ch++) p[k * CLIP_STRIDE + R + ch] = b0 * t.vrgb[ca + ch]! + b1 * t.vrgb[cb + ch]! + b2 * t.vrgb[cc + ch]!;
  }
}

/**
 * Face f's projected vertices and their colours into the field source
 * (t.matrix must map the shape to clip space); returns how many, or 0 when
 * a vertex is behind the near plane and the face has no screen field.
 */
function faceSource(c: FacePass, s: ShapeInstance, mesh: Mesh, f: number, back: boolean): number {
  const t = c.t, m = t.matrix, pos = mesh.positions, idx = mesh.indices, st = t.strips, near = c.view.near;
  const a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!;
  st.sourceCount = 0;
  for (let k = a; k < b; k++) {
    const v = idx[k]!;
    if (!(mat4.projectInto(st.sourceXY, (k - a) * 2, m, pos[v * 3]!, pos[v * 3 + 1]!, pos[v * 3 + 2]!) >= near)) return 0;
    const rgb = vertexColor(c, s, mesh, v, back);
    st.sourceRGB[(k - a) * 3] = t.vrgb[rgb]!;
    st.sourceRGB[(k - a) * 3 + 1] = t.vrgb[rgb + 1]!;
    st.sourceRGB[(k - a) * 3 + 2] = t.vrgb[rgb + 2]!;
  }
  return (st.sourceCount = b - a);
}

/**
 * Vertex v's colour (lit from the back when `back`), computed once per
 * stamp; returns its offset in t.vrgb.
 */
function vertexColor(c: FacePass, s: ShapeInstance, mesh: Mesh, v: number, back: boolean): number {
  const t = c.t, slot = v * 2 + (back ? 1 : 0), o = slot * 3;
  if (t.vstamp[slot] === t.stamp) return o;
  t.vstamp[slot] = t.stamp;
  const nrm = mesh.normals, pos = mesh.positions, w = t.world;
  mat4.transformDirectionInto(w, 0, s.normal, nrm[v * 3]!, nrm[v * 3 + 1]!, nrm[v * 3 + 2]!);
  const len = (back ? -1 : 1) / (Math.hypot(w[0]!, w[1]!, w[2]!) || 1);
  mat4.transformPointInto(w, 3, s.object, pos[v * 3]!, pos[v * 3 + 1]!, pos[v * 3 + 2]!);
  shadeInto(t.vrgb, o, s.material, w[0]! * len, w[1]! * len, w[2]! * len, w[3]!, w[4]!, w[5]!, c.view.eye, c.lights, c.headlight,
    s.lights, mesh.colors, v * 3);
  if (c.fog.on) c.fog.apply(t.vrgb, o, w[3]!, w[4]!, w[5]!);
  return o;
}

/**
 * Face f's surface normal at its centre (world, unit; turned to the eye's
 * side for a back face) and its centre (world), into t.world [0..2] and
 * [3..5]: what the lighting equation at the face centre takes.
 */
function faceFrame(c: FacePass, s: ShapeInstance, mesh: Mesh, f: number, back: boolean): Float64Array {
  const normals = mesh.faceNormals, centres = mesh.faceCenters, w = c.t.world;
  mat4.transformDirectionInto(w, 0, s.normal, normals[f * 3]!, normals[f * 3 + 1]!, normals[f * 3 + 2]!);
  const len = (back ? -1 : 1) / (Math.hypot(w[0]!, w[1]!, w[2]!) || 1);
  w[0] = w[0]! * len; w[1] = w[1]! * len; w[2] = w[2]! * len;
  mat4.transformPointInto(w, 3, s.object, centres[f * 3]!, centres[f * 3 + 1]!, centres[f * 3 + 2]!);
  return w;
}

/** Face f's emissive and specular terms at its centre (a textured shape's overlay material), packed. */
function overlayOf(c: FacePass, s: ShapeInstance, mesh: Mesh, f: number, back: boolean): number {
  const w = faceFrame(c, s, mesh, f, back);
  return shade(s.texture.overlay!, w[0]!, w[1]!, w[2]!, w[3]!, w[4]!, w[5]!, c.view.eye, c.lights, c.headlight, s.lights);
}

/** Vertices first … first + count − 1 of `pos` (x y z) through m to (X, Y, W) in out (`stride` apart), and their outcodes. */
function toClip(
  m: mat4.Mat4, pos: Float64Array, first: number, count: number, out: Float64Array, stride: number, codes: Uint16Array, view: View,
): void {
  const m0 = m[0]!, m4 = m[4]!, m8 = m[8]!, m12 = m[12]!;
  const m1 = m[1]!, m5 = m[5]!, m9 = m[9]!, m13 = m[13]!;
  const m3 = m[3]!, m7 = m[7]!, m11 = m[11]!, m15 = m[15]!;
  for (let v = 0; v < count; v++) {
    const i = (first + v) * 3;
    const x = pos[i]!, y = pos[i + 1]!, z = pos[i + 2]!;
    const X = m0 * x + m4 * y + m8 * z + m12;
    const Y = m1 * x + m5 * y + m9 * z + m13;
    const W = m3 * x + m7 * y + m11 * z + m15;
    out[v * stride] = X;
    out[v * stride + 1] = Y;
    out[v * stride + 2] = W;
    codes[v] = outcode(X, Y, W, view);
  }
  if (view.far !== Infinity) farCodes(out, stride, count, codes, view.far);
}

/**
 * Where the pieces of the face being emitted go: its seams moved, into the
 * frame, with its hatching over it. One per pass; emitFace sets the face.
 */
class FaceSink implements FaceTarget {
  key = -1;
  alpha = 1;
  depth = 0;
  shape = 0;
  face = 0;
  constructor(private readonly c: FacePass) {}

  piece(buf: Float64Array, m: number, color: number, gradient: Float64Array | null): void {
    const c = this.c, frame = c.frame;
    writePiece(buf, m, frame);
    const textured = c.tex.image >= 0 && c.tex.under(frame, this.face, this.alpha, this.depth);
    frame.polygon(color, this.alpha, this.depth, this.shape, this.face);
    if (gradient) {
      frame.shadeLast(gradient[0]!, gradient[1]!, gradient[2]!, gradient[3]!, packRgb(gradient, 4), packRgb(gradient, 7), this.key);
      frame.stats.gradients++;
    }
    if (textured) overTexture(c);
    c.hatchOver();
  }
}

/**
 * The polygon in the clip records (n vertices, outcodes OR-ed in `any`):
 * cut where it must be, projected, shaded as face f of the mesh with the
 * colour field from `field`, and written to the frame.
 */
function emitFace(
  c: FacePass, s: ShapeInstance, mesh: Mesh, f: number, back: boolean, n: number, any: number, field: FieldSource,
): void {
  const frame = c.frame, stats = frame.stats, t = c.t, strips = t.strips;
  const near = (any & OUT_NEAR) !== 0;
  const shaded = c.gouraud && c.filled;
  if (shaded) field.before(t, n, near);
  let mask = any & CUT;
  const whole = mask === 0;
  if (!whole) {
    // A cut at the near plane can create vertices anywhere: check every plane.
    if ((mask & OUT_NEAR) !== 0) mask = CUT;
    n = t.clipper.clip(n, mask, c.view);
    stats.clipped++;
    if (n === 0) { stats.culledFrustum++; return; }
  }

  // Project; depth is the mean view depth of the drawn vertices.
  const pts = t.clipper.points, poly = strips.pieces[0]!;
  let depth = 0;
  for (let k = 0; k < n; k++) {
    const o = k * CLIP_STRIDE, q = k * PV, w = pts[o + W]!;
    poly[q + SX] = pts[o + X]! / w;
    poly[q + SY] = pts[o + Y]! / w;
    poly[q + S_TAG] = pts[o + TAG]!;
    poly[q + S_PIN] = pts[o + PIN]!;
    poly[q + S_ROOM] = pts[o + ROOM]!;
    poly[q + S_IN_X] = pts[o + IN_X]!;
    poly[q + S_IN_Y] = pts[o + IN_Y]!;
    poly[q + S_OUT_X] = pts[o + OUT_X]!;
    poly[q + S_OUT_Y] = pts[o + OUT_Y]!;
    depth += w;
  }
  depth /= n;
  const alpha = 1 - s.material.transparency;
  c.overlayColor = c.tex.overlay ? overlayOf(c, s, mesh, f, back) : 0;

  if (!c.filled) {
    // hatched, not filled: the outline in the pattern alone
    writePiece(poly, n, frame);
    frame.polygon(c.hatchColor, alpha, depth, s.id, f);
    frame.patternLast(c.pattern());
    return;
  }

  if (c.gouraud && c.patch >= 0 && !near) {
    // a face of a gradient patch: the patch's gradient, shared (shade/patches.ts)
    const sink = c.sink, patches = c.patches, g = t.patchGradient, o = c.patch * GRADIENT;
    for (let k = 0; k < GRADIENT; k++) g[k] = patches.gradient[o + k]!;
    sink.alpha = alpha; sink.depth = depth; sink.shape = s.id; sink.face = f; sink.key = patches.key[c.patch]!;
    sink.piece(poly, n, patches.color[c.patch]!, g);
    sink.key = -1;
    return;
  }
  if (c.gouraud) {
    const m = field.after(t, n, near);
    if (m >= 3) {
      const sink = c.sink;
      sink.alpha = alpha; sink.depth = depth; sink.shape = s.id; sink.face = f;
      const miss = fitField(strips.field, strips.sourceXY, strips.sourceRGB, m);
      // no one field fits the vertex colours: each triangle of the face's fan has its own
      if (miss > strips.tolerance && m > 3) stats.shadingPieces += field === OWN && whole ? strips.fan(n, sink) : strips.fanCut(n, sink);
      // a part of a face (a fragment, or the face cut at the picture's edge) is shaded as the face is there
      else stats.shadingPieces += strips.shade(n, sink, field === OWN && whole ? 0 : strips.refFace());
      return;
    }
  }

  // Flat shading with the surface's analytic normal at the face centre;
  // a visible back face (solid FALSE) is lit from its own side.
  const w = faceFrame(c, s, mesh, f, back), view = c.view, nx = w[0]!, ny = w[1]!, nz = w[2]!;
  let color: number;
  if (mesh.colors) {
    // a mesh with colours: the mean of the face's vertex colours stands in for the material's
    const cols = mesh.colors, rgb = t.rgb, a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!;
    rgb.fill(0);
    for (let k = a; k < b; k++) for (let ch = 0; ch < 3; ch++) rgb[ch] = rgb[ch]! + cols[mesh.indices[k]! * 3 + ch]! / (b - a);
    shadeInto(rgb, 0, s.material, nx, ny, nz, w[3]!, w[4]!, w[5]!, view.eye, c.lights, c.headlight, s.lights, rgb, 0);
    if (c.fog.on) c.fog.apply(rgb, 0, w[3]!, w[4]!, w[5]!);
    color = packRgb(rgb, 0);
  } else if (c.fog.on) {
    // fog at the face centre
    const rgb = t.rgb;
    shadeInto(rgb, 0, s.material, nx, ny, nz, w[3]!, w[4]!, w[5]!, view.eye, c.lights, c.headlight, s.lights, null, 0);
    c.fog.apply(rgb, 0, w[3]!, w[4]!, w[5]!);
    color = packRgb(rgb, 0);
  } else color = shade(s.material, nx, ny, nz, w[3]!, w[4]!, w[5]!, view.eye, c.lights, c.headlight, s.lights);
  writePiece(poly, n, frame);
  const textured = c.tex.image >= 0 && c.tex.under(frame, f, alpha, depth);
  frame.polygon(color, alpha, depth, s.id, f);
  if (textured) overTexture(c);
  c.hatchOver();
}

/** A textured face's own polygon, just closed over its pieces: its light over them, then its emissive and specular terms. */
function overTexture(c: FacePass): void {
  const added = c.tex.overlay;
  lightOver(c.frame, c.tex.first, added);
  if (added) addOver(c.frame, c.tex.first, c.overlayColor);
}
