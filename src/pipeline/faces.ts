/**
 * The per-shape polygon stage: vertices to homogeneous pixel space, then
 * per face — back-face test, frustum reject, clip, project, shade — and
 * out into the frame.
 *
 * The back-face test runs in the shape's own (object) space: the eye is
 * mapped there once per shape, and a face is back-facing when the eye is
 * not in front of its plane, n·eye − d ≤ 0 (REFERENCES.md: test with the eye
 * vector, not the view direction). An affine map keeps which side of a
 * plane a point is on, so the test is exact under any scale, shear or
 * mirroring without transforming a single normal.
 *
 * Shading is flat (the surface's normal at the face centre) or Gouraud:
 * the lighting equation at each vertex, once per vertex and frame, and the
 * colours interpolated over the screen by gradients (shade/gouraud.ts). A
 * polygon whose vertex colours no single affine field fits is drawn as
 * triangles; a field one gradient cannot follow closely (a highlight, two
 * lights of different colours) is cut across until it can.
 *
 * Seams: two anti-aliased polygons sharing an edge each cover an edge
 * pixel partly, and the background shows through between them. An edge a
 * polygon shares with another drawn face of its surface reaches `overlap`
 * pixels under that neighbour: the polygon gains the strip along the edge
 * that the neighbour's own edges at the edge's two ends close off (the
 * "wedge points"), so the overlap never leaves the neighbour and no corner
 * moves. Outline edges stay where they are, so outlines do not grow. Where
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
 * Fill (FillProperties, 12.4.2): a hatched shape's polygons are each drawn
 * a second time in its hatch pattern, unlit, over the fill; one that is not
 * filled is drawn in the pattern alone, with nothing to shade; one neither
 * filled nor hatched draws nothing.
 */

import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { ShapeInstance } from '../scene/state.js';
import { FIELD, GRADIENT, fieldAt, fitField, gradientOf, packRgb } from '../shade/gouraud.js';
import { shade, shadeInto, type LightSet } from '../shade/lighting.js';
import { CUT, Clipper, OUT_NEAR, REJECT, STRIDE, outcode } from './clip.js';
import type { Frame } from './frame.js';
import type { View } from './view.js';
import type { ClusterBsp } from '../visibility/bsp.js';

/**
 * Edge tags, per vertex for the edge that starts there (the clipper
 * carries them): > 0 the overlap in pixels; 0 an edge inside the surface
 * whose neighbour reaches under this polygon instead; OUTLINE an edge that
 * must not move.
 */
const OUTLINE = -1;
/**
 * Values per vertex of a polygon being drawn: x y; the tag of the edge
 * starting there; its pin — 0 for a vertex inside the surface, 1 + sin(β)
 * for one on the shape's outline, which turns by β there, or UNKNOWN_BEND;
 * and for UNKNOWN_BEND its room: how far it may slide along an outline
 * edge before it reaches that edge's end, in pixels; then for an outline
 * vertex, the wedge points of the edges ending and starting there (x y
 * each, NaN for none): the far end of the neighbour's other edge at the
 * vertex, along which the pushed edge's overlap is closed off.
 */
const PV = 9;
/** Farthest a corner may stick out past the outline when it slides along it, in pixels. */
const OUTLINE_SLACK = 0.1;
/**
 * The pin of a point cut into an edge (by the BSP or for shading): the edge
 * is straight, so along an outline edge it may slide as far as its room.
 */
const UNKNOWN_BEND = 3;

/** Most strips a polygon is cut into so that one gradient per strip is close enough, and the narrowest (px). */
const MAX_STRIPS = 128;
/** A wedge point lies at most this many overlaps from its end (see wedgeReach). */
const WEDGE_REACH = 32;
const MIN_STRIP = 1;
/** Polygon buffers: the one being cut, the strip cut off, the rest, a fan's polygon, and one spare. */
const PIECES = 5;

/** Scratch space reused across shapes and frames, and the shading settings. */
export class FaceScratch {
  /**
   * Gouraud shading (else flat); edge overlap in pixels (0: none); colour
   * error allowed, 0–1; whether a shape's faces reach the picture in mesh
   * order (exact visibility — painter's order sorts them, so a crease, where
   * only the face drawn first may reach under the other, gets no overlap).
   */
  meshOrder = true;
  gouraud = true;
  overlap = 0.5;
  tolerance = 1.5 / 255;

  clip = new Float64Array(3 * 256);
  codes = new Uint16Array(256);
  /** Per face of the current shape: 1 front-facing, −1 back-facing; its thickness on screen in pixels; stamped when it has an outline edge. */
  side = new Int8Array(256);
  thickness = new Float64Array(256);
  rim = new Uint32Array(256);
  /**
   * Per position of the current shape: the stamp when it was found on an
   * outline, how many outline edges meet there, their screen directions,
   * and the sine of the outline's turn there (1 where it is not two edges).
   */
  pins = new Uint32Array(256);
  ends = new Uint8Array(256);
  directions = new Float64Array(4 * 256);
  bends = new Float64Array(256);
  /** Screen x y of the current shape's vertices (NaN behind the near plane), and the outline positions found. */
  screen = new Float64Array(512);
  pinned = new Int32Array(256);
  /** Per face of the cluster being drawn: the order position of its first fragment (ClusterBsp.faceBase). */
  firstDrawn = new Int32Array(256);
  /** The fragments drawFragments draws, in order, and for each 1 when it faces away from the eye. */
  fragmentIds = new Uint32Array(256);
  fragmentBack = new Uint8Array(256);
  /** Overlap of the edges between pieces of the polygon being drawn (fan triangles, shading cuts). */
  inner = 0;
  /** Per vertex of the current shape: colour seen from the front and from the back (r g b each), and when it was computed. */
  vrgb = new Float64Array(6 * 256);
  vstamp = new Uint32Array(2 * 256);
  stamp = 0;
  /** The face a polygon's colour field comes from: its projected vertices and colours. */
  srcXY = new Float64Array(2 * 64);
  srcRGB = new Float64Array(3 * 64);
  srcN = 0;
  /** Polygons being cut for shading and drawn: PV values per vertex. */
  pieces: Float64Array[] = [];
  readonly field = new Float64Array(FIELD);
  readonly gradient = new Float64Array(GRADIENT);
  readonly across = new Float64Array(3);
  readonly rgb = new Float64Array(3);
  readonly matrix = mat4.create();
  readonly eye = new Float64Array(3);
  readonly world = new Float64Array(6);
  readonly clipper = new Clipper();
  /**
   * The shape being drawn: whether its polygons are filled, its hatch style
   * as drawn (0: not hatched) and colour 0xRRGGBB, and its pattern in the
   * frame's list, looked up at its first hatched polygon (−1 until then).
   */
  filled = true;
  hatchStyle = 0;
  hatchColor = 0;
  hatch = -1;
  private pieceSize = 0;

  reserve(vertices: number, faceVertices: number): void {
    if (this.codes.length < vertices) {
      let n = this.codes.length;
      while (n < vertices) n *= 2;
      this.clip = new Float64Array(3 * n);
      this.codes = new Uint16Array(n);
      this.vrgb = new Float64Array(6 * n);
      this.vstamp = new Uint32Array(2 * n);
      this.stamp = 1; // nothing is stamped 1 yet: every colour is computed afresh
    }
    this.clipper.reserve(faceVertices);
    // a clipped polygon has up to faceVertices + 5 vertices, and a strip or the rest one more
    const most = faceVertices + 6;
    if (this.pieceSize < most) {
      this.pieceSize = most * 2;
      this.pieces = Array.from({ length: PIECES }, () => new Float64Array(PV * this.pieceSize));
      this.srcXY = new Float64Array(2 * this.pieceSize);
      this.srcRGB = new Float64Array(3 * this.pieceSize);
    }
  }

  /** Stamp of the outline positions in `pins` (one per shape drawn whole, one per cluster). */
  pinStamp = 0;

  /** Room for the faces and vertices of a shape or a whole cluster in the per-face and per-position arrays. */
  reserveSurface(faces: number, vertices: number): void {
    if (this.side.length < faces) {
      this.side = new Int8Array(faces * 2);
      this.thickness = new Float64Array(faces * 2);
      this.rim = new Uint32Array(faces * 2);
      this.pinStamp = 0;
    }
    if (this.pins.length < vertices) {
      this.pins = new Uint32Array(vertices * 2);
      this.ends = new Uint8Array(vertices * 2);
      this.directions = new Float64Array(8 * vertices);
      this.bends = new Float64Array(vertices * 2);
      this.pinStamp = 0;
    }
    if (++this.pinStamp >= 0xffffffff) {
      this.pins.fill(0);
      this.rim.fill(0);
      this.pinStamp = 1;
    }
  }

  /** Starts a new vertex-colour cache generation (a new shape or camera). */
  nextStamp(): void {
    if (++this.stamp >= 0xffffffff) {
      this.vstamp.fill(0);
      this.stamp = 1;
    }
  }
}

/** Which faces drawShape emits: all in mesh order, or the back-facing ones before the front-facing ones. */
export const ALL_FACES = 0, BACK_THEN_FRONT = 1;

/** A shape whose polygons are neither filled nor hatched shows nothing, and hides nothing. */
const shows = (s: ShapeInstance): boolean => s.fill.filled || s.fill.hatched;

/** The scratch's fill settings for shape s. */
function beginFill(s: ShapeInstance, t: FaceScratch): void {
  const fill = s.fill;
  t.filled = fill.filled;
  // 7, the general-purpose section lining, is drawn as 3 (lines of positive slope)
  t.hatchStyle = !fill.hatched ? 0 : fill.hatchStyle === 7 ? 3 : fill.hatchStyle;
  t.hatchColor = packRgb(fill.hatchColor, 0);
  t.hatch = -1;
}

/** The current shape's hatch pattern in the frame's list. */
function patternOf(frame: Frame, t: FaceScratch): number {
  if (t.hatch < 0) t.hatch = frame.patternOf(t.hatchStyle, t.hatchColor);
  return t.hatch;
}

/** The polygon just closed again, in the current shape's hatch pattern, when it is hatched. */
function hatchOver(frame: Frame, t: FaceScratch): void {
  if (t.hatchStyle === 0) return;
  frame.hatchLast(patternOf(frame, t));
  frame.stats.hatches++;
}

export function drawShape(
  s: ShapeInstance, mesh: Mesh, solid: boolean, view: View, lights: LightSet, headlight: boolean,
  frame: Frame, t: FaceScratch, order: number = ALL_FACES,
): void {
  if (!shows(s)) return;
  const stats = frame.stats;
  stats.polygonsIn += mesh.faceCount;
  beginFill(s, t);
  t.reserve(mesh.vertexCount, mesh.maxFaceVertices);
  t.reserveSurface(mesh.faceCount, mesh.vertexCount);
  t.nextStamp();

  // Vertices → (X, Y, W) and outcodes.
  const clip = t.clip, codes = t.codes;
  toClip(mat4.multiply(t.matrix, view.viewProjection, s.object), mesh.positions, 0, mesh.vertexCount, clip, 3, codes, view);

  const starts = mesh.faceStart, idx = mesh.indices, nb = mesh.neighbors, shared = mesh.sharedEdges;
  const side = t.side;
  surface(s, mesh, solid, view, clip, t, 0, 0);
  // a shape drawn in its hatch pattern alone has no colours to shade
  const gouraud = t.gouraud && t.filled, seams = t.overlap > 0;
  const places = mesh.places, pins = t.pins, bends = t.bends, stamp = t.pinStamp;
  const thick = t.thickness, overlap = t.overlap;
  // Back-then-front order needs two passes only when back faces are drawn.
  const passes = order === BACK_THEN_FRONT && !solid ? 2 : 1;

  // Back-then-front order is given for convex shapes: the faces of one pass
  // of a primitive cannot overlap one another, unless they reach under their
  // neighbours. (A mesh may pass as convex and still overlap itself: a flat
  // one with faces over faces.)
  const grouped = order === BACK_THEN_FRONT && !seams && s.kind !== 'mesh';
  for (let pass = 0; pass < passes; pass++) {
    if (grouped) frame.beginGroup();
    for (let f = 0; f < mesh.faceCount; f++) {
      const back = side[f]! < 0;
      if (passes === 2 && back !== (pass === 0)) continue;
      if (back && solid) { stats.culledBackface++; continue; }

      const a = starts[f]!, b = starts[f + 1]!;
      let all = 0xffff, any = 0;
      for (let k = a; k < b; k++) {
        const c = codes[idx[k]!]!;
        all &= c;
        any |= c;
      }
      if ((all & REJECT) !== 0) { stats.culledFrustum++; continue; }
      const p = t.clipper.points;
      for (let k = 0; k < b - a; k++) {
        const v = idx[a + k]!, o = k * STRIDE;
        p[o] = clip[v * 3]!;
        p[o + 1] = clip[v * 3 + 1]!;
        p[o + 2] = clip[v * 3 + 2]!;
        if (gouraud) {
          const c = vertexColor(s, mesh, v, back, view, lights, headlight, t);
          p[o + 3] = t.vrgb[c]!; p[o + 4] = t.vrgb[c + 1]!; p[o + 5] = t.vrgb[c + 2]!;
        }
        // reach under a drawn neighbour, never past its far side
        const g = nb[a + k]!;
        p[o + 6] = !seams || g < 0 || side[g] !== side[f] ? OUTLINE
          : (g > f && t.meshOrder) || (gouraud && shared[a + k] === 1) ? overlap : 0;
        p[o + 7] = seams && pins[places[v]!] === stamp ? 1 + bends[places[v]!]! : 0;
        p[o + 8] = Infinity;
      }
      if (seams) wedges(mesh, f, b - a, p, t.screen, nb, places, t);
      t.inner = seams ? Math.min(overlap, thick[f]! / 2) : 0;
      t.srcN = -1; // the field comes from the polygon itself
      emitFace(s, mesh, f, back, b - a, any, view, lights, headlight, frame, t);
    }
  }
  if (grouped) frame.endGroup();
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
  bsp: ClusterBsp, instance: ShapeInstance | null, runs: Uint32Array, from: number, to: number, shapes: readonly ShapeInstance[],
  meshes: readonly (Mesh | null)[], view: View, lights: LightSet, headlight: boolean, frame: Frame, t: FaceScratch,
): number {
  const pos = bsp.positions, start = bsp.start, planes = bsp.planes, edges = bsp.edges;
  const local = bsp.objectSpace && instance !== null;
  if (local) mat4.transformPointInto(t.eye, 0, instance.inverse, view.eye[0]!, view.eye[1]!, view.eye[2]!);
  const ex = local ? t.eye[0]! : view.eye[0]!, ey = local ? t.eye[1]! : view.eye[1]!, ez = local ? t.eye[2]! : view.eye[2]!;
  // The fragments in order, less the back faces of solid shapes (the order
  // leaves them in), each one's side noted for the drawing below.
  if (t.fragmentIds.length < bsp.fragments) {
    t.fragmentIds = new Uint32Array(bsp.fragments * 2);
    t.fragmentBack = new Uint8Array(bsp.fragments * 2);
  }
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
  from = 0;
  to = kept;
  let current = -1;
  if (t.overlap > 0) {
    // the seams need each member's face sides, thicknesses and outline, and
    // where each face's first piece is drawn in this order
    t.reserveSurface(bsp.faceSlots, bsp.vertexSlots);
    for (let m = 0; m < bsp.memberShapes.length; m++) {
      const s = local ? instance : shapes[bsp.memberShapes[m]!]!, mesh = meshes[s.id]!;
      t.reserve(mesh.vertexCount, mesh.maxFaceVertices);
      toClip(mat4.multiply(t.matrix, view.viewProjection, s.object), mesh.positions, 0, mesh.vertexCount, t.clip, 3, t.codes, view);
      surface(s, mesh, s.geometry.solid, view, t.clip, t, bsp.memberFaceBase[m]!, bsp.memberVertexBase[m]!);
    }
    if (t.firstDrawn.length < bsp.faceSlots) t.firstDrawn = new Int32Array(bsp.faceSlots * 2);
    t.firstDrawn.fill(-1, 0, bsp.faceSlots);
    for (let i = to - 1; i >= from; i--) t.firstDrawn[bsp.faceBase[ids[i]!]! + bsp.face[ids[i]!]!] = i;
  }
  for (let i = from; i < to; i++) {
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
      t.nextStamp();
      beginFill(s, t);
    }
    const codes = t.codes, p = t.clipper.points;
    toClip(local ? t.matrix : view.viewProjection, pos, a, n, p, STRIDE, codes, view);
    let all = 0xffff, any = 0;
    for (let k = 0; k < n; k++) {
      all &= codes[k]!;
      any |= codes[k]!;
    }
    if ((all & REJECT) !== 0) { frame.stats.culledFrustum++; continue; }
    const back = behind[i] === 1;
    // Edge tags (see the header). A cut by the BSP joins another piece of
    // the same face: the piece on the far side of the splitter is drawn
    // first and reaches under the other. A face's own edge reaches under
    // its neighbour when every piece of the neighbour comes later in this
    // frame's order (t.firstDrawn): then whatever is drawn between them and
    // in front of the neighbour is drawn over the overlap too.
    const base = bsp.faceBase[g]!, vbase = bsp.vertexBase[g]!, side = t.side;
    const corner0 = mesh.faceStart[f]!;
    for (let k = 0; k < n; k++) {
      const e = edges[a + k]!, c = bsp.corners[a + k]!;
      let tag = OUTLINE, pin = 0;
      if (t.overlap > 0) {
        const reach = reachUnder(f, t.overlap, t, base);
        if (e < 0) {
          const q = (-1 - e) * 4, cp = bsp.cutPlanes;
          tag = cp[q]! * ex + cp[q + 1]! * ey + cp[q + 2]! * ez - cp[q + 3]! < 0 ? reach : 0;
        } else {
          const other = mesh.neighbors[corner0 + e]!;
          if (other >= 0 && side[base + other] === side[base + f]) {
            tag = t.firstDrawn[base + other]! > i ? t.overlap : 0;
          }
        }
        // a point a split made lies on an edge of the face or inside it; a corner may be on the outline
        const place = vbase + mesh.places[mesh.indices[corner0 + (c < 0 ? 0 : c)]!]!;
        pin = c < 0 ? UNKNOWN_BEND : t.pins[place] === t.pinStamp ? 1 + t.bends[place]! : 0;
      }
      p[k * STRIDE + 6] = tag;
      p[k * STRIDE + 7] = pin;
      p[k * STRIDE + 8] = pin === UNKNOWN_BEND ? roomOnEdges(mesh, f, edges[a + (k > 0 ? k - 1 : n - 1)]!, edges[a + k]!, p, k, t) : Infinity;
      p[k * STRIDE + 9] = p[k * STRIDE + 10] = p[k * STRIDE + 11] = p[k * STRIDE + 12] = NaN;
    }
    if (t.overlap > 0) fragmentWedges(mesh, f, n, a, bsp, p, t, base);
    t.inner = t.overlap > 0 ? Math.min(t.overlap, t.thickness[bsp.faceBase[g]! + f]! / 2) : 0;
    const shaded = t.gouraud && t.filled;
    t.srcN = shaded ? faceSource(s, mesh, f, back, view, lights, headlight, t) : 0;
    if (shaded && t.srcN === 0) {
      // The face reaches behind the eye and has no field on screen: colour
      // the fragment's own vertices from the face's, in the face's plane,
      // and shade it as a polygon of its own (cut at the near plane if it must be).
      fragmentColors(s, mesh, f, back, pos, a, n, p, view, lights, headlight, t, local);
      t.srcN = -1;
    }
    emitFace(s, mesh, f, back, n, any, view, lights, headlight, frame, t);
  }
  return kept;
}

/**
 * The colours at fragment vertices a … a + n − 1 (world positions in pos,
 * or object positions when `local`) into the clipper points p: each the
 * face's vertex colours blended by its barycentric weights in the fan
 * triangle (0, k, k + 1) of face f holding it (the nearest, for a point
 * just outside all).
 */
function fragmentColors(
  s: ShapeInstance, mesh: Mesh, f: number, back: boolean, pos: Float64Array, a: number, n: number, p: Float64Array,
  view: View, lights: LightSet, headlight: boolean, t: FaceScratch, local: boolean,
): void {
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
    const ca = vertexColor(s, mesh, idx[c0]!, back, view, lights, headlight, t);
    const cb = vertexColor(s, mesh, idx[c0 + tri]!, back, view, lights, headlight, t);
    const cc = vertexColor(s, mesh, idx[c0 + tri + 1]!, back, view, lights, headlight, t);
    for (let ch = 0; ch < 3; ch++) p[k * STRIDE + 3 + ch] = b0 * t.vrgb[ca + ch]! + b1 * t.vrgb[cb + ch]! + b2 * t.vrgb[cc + ch]!;
  }
}

/**
 * How far an edge reaches under face g (at slot `base + g`): the overlap,
 * but no more than half g's thickness when g has an outline edge, so a
 * sliver at the outline is never reached past, whether or not wedge
 * points close the overlap's ends along g's own edges. Elsewhere reaching
 * past a sliver only reaches into the surface beyond it.
 */
function reachUnder(g: number, overlap: number, t: FaceScratch, base: number): number {
  return t.rim[base + g] === t.pinStamp ? Math.min(overlap, t.thickness[base + g]! / 2) : overlap;
}

/**
 * The wedge points of face f's corners (see PV) into the clipper points p:
 * for each pushed edge, at each end, the screen position `xy` of the
 * neighbour's corner next to that end across from the shared edge. The
 * overlap under the neighbour is then the strip along the edge that the
 * neighbour's own edges close off at both ends: it never leaves the
 * neighbour, so no corner has to move and no outline grows.
 */
function wedges(
  mesh: Mesh, f: number, n: number, p: Float64Array, xy: Float64Array, nb: Int32Array, places: Uint32Array, t: FaceScratch,
): void {
  const a = mesh.faceStart[f]!, idx = mesh.indices;
  for (let k = 0; k < n; k++) {
    const o = k * STRIDE;
    p[o + 9] = p[o + 10] = p[o + 11] = p[o + 12] = NaN;
    const prev = k > 0 ? k - 1 : n - 1, next = k + 1 < n ? k + 1 : 0;
    const v = idx[a + k]!;
    if (p[prev * STRIDE + 6]! > 0) {
      const w = wedgeVertex(mesh, nb[a + prev]!, places[v]!, places[idx[a + prev]!]!, places);
      if (w >= 0) { p[o + 9] = xy[w * 2]!; p[o + 10] = xy[w * 2 + 1]!; }
    }
    if (p[o + 6]! > 0) {
      const w = wedgeVertex(mesh, nb[a + k]!, places[v]!, places[idx[a + next]!]!, places);
      if (w >= 0) { p[o + 11] = xy[w * 2]!; p[o + 12] = xy[w * 2 + 1]!; }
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
    const o = k * STRIDE;
    if (!(p[o + 6]! > 0)) continue;
    const g = nb[corner0 + k];
    if (g !== undefined && g >= 0) p[o + 6] = Math.min(p[o + 6]!, reachUnder(g, p[o + 6]!, t, base));
  }
}

/**
 * Wedge points for a fragment's corners that are corners of its face, where
 * one of the face's own edges is pushed (t.matrix maps the shape to clip
 * space).
 */
function fragmentWedges(mesh: Mesh, f: number, n: number, a: number, bsp: ClusterBsp, p: Float64Array, t: FaceScratch, base: number): void {
  const idx = mesh.indices, c0 = mesh.faceStart[f]!, m = mesh.faceStart[f + 1]! - c0, places = mesh.places;
  for (let k = 0; k < n; k++) {
    const o = k * STRIDE, c = bsp.corners[a + k]!;
    if (c < 0) continue;
    const prev = k > 0 ? k - 1 : n - 1;
    const v = idx[c0 + c]!;
    for (let side = 0; side < 2; side++) {
      const edge = side === 0 ? bsp.edges[a + prev]! : bsp.edges[a + k]!, tag = side === 0 ? p[prev * STRIDE + 6]! : p[o + 6]!;
      if (edge < 0 || !(tag > 0)) continue;
      // the face edge's other end: its start for the edge ending here, its end for the one starting here
      const otherCorner = side === 0 ? edge : (edge + 1) % m;
      const w = wedgeVertex(mesh, mesh.neighbors[c0 + edge]!, places[v]!, places[idx[c0 + otherCorner]!]!, places);
      if (w < 0) continue;
      const mm = t.matrix, pos = mesh.positions, x = pos[w * 3]!, y = pos[w * 3 + 1]!, z = pos[w * 3 + 2]!;
      const W = mm[3]! * x + mm[7]! * y + mm[11]! * z + mm[15]!;
      if (!(W > 0)) continue;
      p[o + 9 + side * 2] = (mm[0]! * x + mm[4]! * y + mm[8]! * z + mm[12]!) / W;
      p[o + 10 + side * 2] = (mm[1]! * x + mm[5]! * y + mm[9]! * z + mm[13]!) / W;
    }
  }
  // a pushed face edge reaches only as far as reachUnder allows (limitReach)
  for (let k = 0; k < n; k++) {
    const o = k * STRIDE, e = bsp.edges[a + k]!;
    if (e < 0 || !(p[o + 6]! > 0)) continue;
    p[o + 6] = reachUnder(mesh.neighbors[c0 + e]!, p[o + 6]!, t, base);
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
function roomOnEdges(mesh: Mesh, f: number, before: number, after: number, p: Float64Array, k: number, t: FaceScratch): number {
  const W = p[k * STRIDE + 2]!;
  if (!(W > 0)) return 0;
  const x = p[k * STRIDE]! / W, y = p[k * STRIDE + 1]! / W;
  const a = mesh.faceStart[f]!, n = mesh.faceStart[f + 1]! - a, m = t.matrix, pos = mesh.positions;
  let room = Infinity;
  for (let side = 0; side < 2; side++) {
    const e = side === 0 ? before : after;
    if (e < 0) continue;
    for (let end = 0; end < 2; end++) {
      const v = mesh.indices[a + ((e + end) % n)]! * 3;
      const px = pos[v]!, py = pos[v + 1]!, pz = pos[v + 2]!;
      const w = m[3]! * px + m[7]! * py + m[11]! * pz + m[15]!;
      if (!(w > 0)) return 0;
      const sx = (m[0]! * px + m[4]! * py + m[8]! * pz + m[12]!) / w, sy = (m[1]! * px + m[5]! * py + m[9]! * pz + m[13]!) / w;
      room = Math.min(room, Math.hypot(sx - x, sy - y));
    }
  }
  return room;
}

/**
 * What the seam overlap needs of a shape, into the scratch arrays from
 * face slot `faces` and position slot `places` on: which way each face
 * faces, its thickness on screen and the shape's outline. `clip` holds the
 * shape's vertices in clip space (X Y W each). Sides are always found
 * (back-face culling reads them), the rest only with an overlap.
 */
function surface(
  s: ShapeInstance, mesh: Mesh, solid: boolean, view: View, clip: Float64Array, t: FaceScratch, faces: number, places: number,
): void {
  mat4.transformPointInto(t.eye, 0, s.inverse, view.eye[0]!, view.eye[1]!, view.eye[2]!);
  const ex = t.eye[0]!, ey = t.eye[1]!, ez = t.eye[2]!, planes = mesh.facePlanes, side = t.side;
  for (let f = 0; f < mesh.faceCount; f++) {
    side[faces + f] = planes[f * 4]! * ex + planes[f * 4 + 1]! * ey + planes[f * 4 + 2]! * ez - planes[f * 4 + 3]! > 0 ? 1 : -1;
  }
  if (t.overlap > 0) {
    // screen positions once per vertex (NaN behind the near plane)
    const n = mesh.vertexCount;
    if (t.screen.length < 2 * n) t.screen = new Float64Array(4 * n);
    const xy = t.screen, near = view.near;
    for (let v = 0; v < n; v++) {
      const W = clip[v * 3 + 2]!;
      xy[v * 2] = W >= near ? clip[v * 3]! / W : NaN;
      xy[v * 2 + 1] = W >= near ? clip[v * 3 + 1]! / W : NaN;
    }
    faceThickness(mesh, solid, t, faces);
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
  if (t.pinned.length < mesh.vertexCount) t.pinned = new Int32Array(mesh.vertexCount * 2);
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
function faceThickness(mesh: Mesh, solid: boolean, t: FaceScratch, faces: number): void {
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
    if (b - a > 4 && h === h && Math.abs(area) / perimeter < 2 * t.overlap) h = Math.min(h, width(idx, a, b, xy));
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
 * Face f's projected vertices and their colours into the scratch source
 * (t.matrix must map the shape to clip space); returns how many, or 0 when
 * a vertex is behind the near plane and the face has no screen field.
 */
function faceSource(
  s: ShapeInstance, mesh: Mesh, f: number, back: boolean, view: View, lights: LightSet, headlight: boolean, t: FaceScratch,
): number {
  const m = t.matrix, pos = mesh.positions, idx = mesh.indices;
  const a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!;
  for (let k = a; k < b; k++) {
    const v = idx[k]!, x = pos[v * 3]!, y = pos[v * 3 + 1]!, z = pos[v * 3 + 2]!;
    const W = m[3]! * x + m[7]! * y + m[11]! * z + m[15]!;
    if (!(W >= view.near)) return 0;
    t.srcXY[(k - a) * 2] = (m[0]! * x + m[4]! * y + m[8]! * z + m[12]!) / W;
    t.srcXY[(k - a) * 2 + 1] = (m[1]! * x + m[5]! * y + m[9]! * z + m[13]!) / W;
    const c = vertexColor(s, mesh, v, back, view, lights, headlight, t);
    t.srcRGB[(k - a) * 3] = t.vrgb[c]!;
    t.srcRGB[(k - a) * 3 + 1] = t.vrgb[c + 1]!;
    t.srcRGB[(k - a) * 3 + 2] = t.vrgb[c + 2]!;
  }
  return b - a;
}

/**
 * Vertex v's colour (lit from the back when `back`), computed once per
 * stamp; returns its offset in t.vrgb.
 */
function vertexColor(
  s: ShapeInstance, mesh: Mesh, v: number, back: boolean, view: View, lights: LightSet, headlight: boolean, t: FaceScratch,
): number {
  const slot = v * 2 + (back ? 1 : 0), o = slot * 3;
  if (t.vstamp[slot] === t.stamp) return o;
  t.vstamp[slot] = t.stamp;
  const nrm = mesh.normals, pos = mesh.positions, w = t.world;
  mat4.transformDirectionInto(w, 0, s.normal, nrm[v * 3]!, nrm[v * 3 + 1]!, nrm[v * 3 + 2]!);
  const len = (back ? -1 : 1) / (Math.hypot(w[0]!, w[1]!, w[2]!) || 1);
  mat4.transformPointInto(w, 3, s.object, pos[v * 3]!, pos[v * 3 + 1]!, pos[v * 3 + 2]!);
  shadeInto(t.vrgb, o, s.material, w[0]! * len, w[1]! * len, w[2]! * len, w[3]!, w[4]!, w[5]!, view.eye, lights, headlight,
    s.lights, mesh.colors, v * 3);
  return o;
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
}

/**
 * The polygon in the clipper's points (n vertices, outcodes OR-ed in
 * `any`): cut where it must be, projected, shaded as face f of the mesh and
 * written to the frame. t.srcN says where a Gouraud colour field comes
 * from: −1 the polygon's own vertex colours, > 0 the face's vertices in
 * t.srcXY / t.srcRGB, 0 nowhere (flat).
 */
function emitFace(
  s: ShapeInstance, mesh: Mesh, f: number, back: boolean, n: number, any: number, view: View,
  lights: LightSet, headlight: boolean, frame: Frame, t: FaceScratch,
): void {
  const stats = frame.stats;
  const own = t.srcN < 0;
  const near = (any & OUT_NEAR) !== 0;
  // A polygon's own vertices give its field unless the near plane cuts it,
  // when only its clipped vertices are on screen.
  if (t.gouraud && t.filled && own && !near) {
    const p = t.clipper.points;
    for (let k = 0; k < n; k++) {
      const o = k * STRIDE, W = p[o + 2]!;
      t.srcXY[k * 2] = p[o]! / W;
      t.srcXY[k * 2 + 1] = p[o + 1]! / W;
      t.srcRGB[k * 3] = p[o + 3]!; t.srcRGB[k * 3 + 1] = p[o + 4]!; t.srcRGB[k * 3 + 2] = p[o + 5]!;
    }
    t.srcN = n;
  }
  let mask = any & CUT;
  const whole = mask === 0;
  if (!whole) {
    // A cut at the near plane can create vertices anywhere: check every plane.
    if ((mask & OUT_NEAR) !== 0) mask = CUT;
    n = t.clipper.clip(n, mask, view);
    stats.clipped++;
    if (n === 0) { stats.culledFrustum++; return; }
  }

  // Project; depth is the mean view depth of the drawn vertices.
  const pts = t.clipper.points, poly = t.pieces[0]!;
  let depth = 0;
  for (let k = 0; k < n; k++) {
    const o = k * STRIDE, W = pts[o + 2]!;
    poly[k * PV] = pts[o]! / W;
    poly[k * PV + 1] = pts[o + 1]! / W;
    poly[k * PV + 2] = pts[o + 6]!;
    poly[k * PV + 3] = pts[o + 7]!;
    poly[k * PV + 4] = pts[o + 8]!;
    for (let j = 5; j < PV; j++) poly[k * PV + j] = pts[o + 4 + j]!;
    depth += W;
  }
  depth /= n;
  const alpha = 1 - s.material.transparency;

  if (!t.filled) {
    // hatched, not filled: the outline in the pattern alone
    writePiece(poly, n, frame);
    frame.polygon(t.hatchColor, alpha, depth, s.id, f);
    frame.patternLast(patternOf(frame, t));
    return;
  }

  if (t.gouraud) {
    if (t.srcN < 0) {
      // near-clipped: the clipped vertices, coloured along their edges
      for (let k = 0; k < n; k++) {
        t.srcXY[k * 2] = poly[k * PV]!;
        t.srcXY[k * 2 + 1] = poly[k * PV + 1]!;
        t.srcRGB[k * 3] = pts[k * STRIDE + 3]!; t.srcRGB[k * 3 + 1] = pts[k * STRIDE + 4]!; t.srcRGB[k * 3 + 2] = pts[k * STRIDE + 5]!;
      }
      t.srcN = n;
    }
    if (t.srcN >= 3) {
      const miss = fitField(t.field, t.srcXY, t.srcRGB, t.srcN);
      if (miss > t.tolerance && t.srcN > 3) {
        // no one field fits the vertex colours: each triangle of the face's fan has its own
        if (own && whole) drawFan(poly, n, alpha, depth, s.id, f, frame, t);
        else drawFanCut(n, alpha, depth, s.id, f, frame, t);
        return;
      }
      shadePieces(n, alpha, depth, s.id, f, frame, t);
      return;
    }
  }

  // Flat shading with the surface's analytic normal at the face centre;
  // a visible back face (solid FALSE) is lit from its own side.
  const normals = mesh.faceNormals, centres = mesh.faceCenters, w = t.world;
  mat4.transformDirectionInto(w, 0, s.normal, normals[f * 3]!, normals[f * 3 + 1]!, normals[f * 3 + 2]!);
  let nx = w[0]!, ny = w[1]!, nz = w[2]!;
  const len = (back ? -1 : 1) / (Math.hypot(nx, ny, nz) || 1);
  nx *= len; ny *= len; nz *= len;
  mat4.transformPointInto(w, 3, s.object, centres[f * 3]!, centres[f * 3 + 1]!, centres[f * 3 + 2]!);
  let color: number;
  if (mesh.colors) {
    // a mesh with colours: the mean of the face's vertex colours stands in for the material's
    const cols = mesh.colors, rgb = t.rgb, a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!;
    rgb.fill(0);
    for (let k = a; k < b; k++) for (let ch = 0; ch < 3; ch++) rgb[ch] = rgb[ch]! + cols[mesh.indices[k]! * 3 + ch]! / (b - a);
    shadeInto(rgb, 0, s.material, nx, ny, nz, w[3]!, w[4]!, w[5]!, view.eye, lights, headlight, s.lights, rgb, 0);
    color = packRgb(rgb, 0);
  } else color = shade(s.material, nx, ny, nz, w[3]!, w[4]!, w[5]!, view.eye, lights, headlight, s.lights);
  writePiece(poly, n, frame);
  frame.polygon(color, alpha, depth, s.id, f);
  hatchOver(frame, t);
}

/** The polygon in pieces[0] as the triangles (0, k, k + 1), each with the field through its own vertex colours. */
function drawFan(poly: Float64Array, n: number, alpha: number, depth: number, shape: number, f: number, frame: Frame, t: FaceScratch): void {
  const rgb = t.srcRGB;
  // keep the polygon and its colours: shadePieces overwrites pieces[0] and the source
  const keep = t.pieces[PIECES - 1]!;
  keep.set(poly.subarray(0, n * PV));
  frame.stats.shadingPieces += n - 3;
  for (let k = 1; k < n - 1; k++) {
    const tri = t.pieces[0]!;
    for (let j = 0; j < 3; j++) {
      const v = j === 0 ? 0 : k + j - 1;
      tri[j * PV] = keep[v * PV]!;
      tri[j * PV + 1] = keep[v * PV + 1]!;
      for (let c = 3; c < PV; c++) tri[j * PV + c] = keep[v * PV + c]!;
    }
    // wedge points belong to the polygon's own edges, not to the diagonals
    if (k !== n - 2) tri[5] = tri[6] = NaN; // into vertex 0 from k + 1
    if (k !== 1) tri[7] = tri[8] = NaN; // out of vertex 0 to k
    if (k !== 1) tri[PV + 5] = tri[PV + 6] = NaN; // into k from 0
    if (k !== n - 2) tri[2 * PV + 7] = tri[2 * PV + 8] = NaN; // out of k + 1 to 0
    // edge tags: 0→k is the polygon's edge 0 only for the first triangle, k+1→0 its last edge only for the last
    tri[2] = k === 1 ? keep[2]! : t.inner;
    tri[PV + 2] = keep[k * PV + 2]!;
    tri[2 * PV + 2] = k === n - 2 ? keep[(n - 1) * PV + 2]! : t.inner;
    triangleField(t.field, keep, PV, rgb, k);
    shadePieces(3, alpha, depth, shape, f, frame, t);
  }
}

/**
 * A piece of a face (pieces[0], n vertices) whose face no one field fits —
 * a fragment, or a face cut at the picture's edge: cut along the face's fan
 * diagonals (screen lines from its source vertex 0 to vertex k, in
 * t.srcXY), each part shaded with the exact field of its fan triangle, so
 * it matches the face drawn whole.
 */
function drawFanCut(n: number, alpha: number, depth: number, shape: number, f: number, frame: Frame, t: FaceScratch): void {
  const xy = t.srcXY, rgb = t.srcRGB, m = t.srcN;
  let rest = t.pieces[3]!, spare = t.pieces[4]!, m2 = n;
  rest.set(t.pieces[0]!.subarray(0, n * PV));
  for (let k = 1; k <= m - 2; k++) {
    const piece = t.pieces[0]!;
    let np: number;
    if (k < m - 2) {
      // the diagonal from vertex 0 to vertex k + 1, oriented so vertex k is on the kept side
      const x0 = xy[0]!, y0 = xy[1]!, xj = xy[(k + 1) * 2]!, yj = xy[(k + 1) * 2 + 1]!;
      let a = -(yj - y0), b = xj - x0, c = a * x0 + b * y0;
      if (a * xy[k * 2]! + b * xy[k * 2 + 1]! - c < 0) { a = -a; b = -b; c = -c; }
      np = cutPolygon(rest, m2, a, b, c, t.inner, piece);
      const nr = cutPolygon(rest, m2, -a, -b, -c, t.inner, spare);
      const old = rest;
      rest = spare; spare = old; m2 = nr;
    } else {
      piece.set(rest.subarray(0, m2 * PV));
      np = m2;
    }
    if (np >= 3) {
      triangleField(t.field, xy, 2, rgb, k);
      shadePieces(np, alpha, depth, shape, f, frame, t);
      frame.stats.shadingPieces++;
    }
    if (m2 < 3) break;
  }
  frame.stats.shadingPieces--; // the face itself is one of them
}

/**
 * The exact field of triangle (0, k, k + 1) of a polygon: screen x y of
 * each vertex `stride` values apart in xy, colours r g b in rgb.
 */
function triangleField(field: Float64Array, xy: Float64Array, stride: number, rgb: Float64Array, k: number): void {
  const x0 = xy[0]!, y0 = xy[1]!, x1 = xy[k * stride]!, y1 = xy[k * stride + 1]!, x2 = xy[(k + 1) * stride]!, y2 = xy[(k + 1) * stride + 1]!;
  const e1x = x1 - x0, e1y = y1 - y0, e2x = x2 - x0, e2y = y2 - y0;
  const d = e1x * e2y - e1y * e2x;
  field[0] = x0; field[1] = y0;
  for (let ch = 0; ch < 3; ch++) {
    const c0 = rgb[ch]!, c1 = rgb[k * 3 + ch]!, c2 = rgb[(k + 1) * 3 + ch]!;
    field[2 + ch] = c0;
    // REFERENCES.md, "Smooth shading in SVG": the screen gradient of an affine field on a triangle
    field[5 + ch] = d !== 0 ? ((c1 - c0) * e2y - (c2 - c0) * e1y) / d : 0;
    field[8 + ch] = d !== 0 ? ((c2 - c0) * e1x - (c1 - c0) * e2x) / d : 0;
  }
}


/**
 * The polygon in pieces[0] (n vertices) filled with the field in t.field:
 * one gradient when it is close enough; else cut across the gradient into
 * as many strips as the error bound needs (it shrinks with the strips'
 * width), each with its own gradient — at most MAX_STRIPS.
 */
function shadePieces(n: number, alpha: number, depth: number, shape: number, f: number, frame: Frame, t: FaceScratch): void {
  const g = t.gradient, across = t.across, field = t.field;
  let current = t.pieces[0]!, m = n;
  const error = gradientOf(field, current, m, PV, g, across);
  let strips = error > t.tolerance ? Math.min(MAX_STRIPS, Math.ceil(error / t.tolerance)) : 1;
  const vx = across[0]!, vy = across[1]!;
  let qmin = Infinity, qmax = -Infinity;
  if (strips > 1) {
    for (let k = 0; k < m; k++) {
      const q = vx * current[k * PV]! + vy * current[k * PV + 1]!;
      if (q < qmin) qmin = q;
      if (q > qmax) qmax = q;
    }
    // no strip narrower than MIN_STRIP: what one pixel's width leaves out cannot be seen
    strips = Math.max(1, Math.min(strips, Math.floor((qmax - qmin) / MIN_STRIP)));
  }
  if (strips > 1) {
    const step = (qmax - qmin) / strips;
    let piece = t.pieces[1]!, rest = t.pieces[2]!;
    frame.stats.shadingPieces += strips - 1;
    for (let k = 1; k < strips; k++) {
      const line = qmin + k * step;
      const np = cutPolygon(current, m, -vx, -vy, -line, t.inner, piece);
      const nr = cutPolygon(current, m, vx, vy, line, t.inner, rest);
      if (np >= 3) {
        gradientOf(field, piece, np, PV, g, across);
        fillPiece(piece, np, alpha, depth, shape, f, frame, t);
      }
      // the rest becomes the polygon to cut next
      const spare = current;
      current = rest; m = nr; rest = spare;
      if (m < 3) return;
    }
    gradientOf(field, current, m, PV, g, across);
  }
  fillPiece(current, m, alpha, depth, shape, f, frame, t);
}

/** Writes one piece with the gradient in t.gradient (flat when its ends round to one colour). */
function fillPiece(buf: Float64Array, m: number, alpha: number, depth: number, shape: number, f: number, frame: Frame, t: FaceScratch): void {
  const g = t.gradient;
  const c1 = packRgb(g, 4), c2 = packRgb(g, 7);
  writePiece(buf, m, frame);
  if (c1 === c2) frame.polygon(c1, alpha, depth, shape, f);
  else {
    fieldAt(t.field, (g[0]! + g[2]!) / 2, (g[1]! + g[3]!) / 2, t.rgb, 0);
    frame.polygon(packRgb(t.rgb, 0), alpha, depth, shape, f);
    frame.shadeLast(g[0]!, g[1]!, g[2]!, g[3]!, c1, c2);
    frame.stats.gradients++;
  }
  hatchOver(frame, t);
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

/**
 * The part of the polygon (PV values per vertex) where a·x + b·y ≥ c, into
 * out; the new edge along the line joins the other half, so it gets the
 * overlap `inner`. Returns its vertex count.
 */
function cutPolygon(src: Float64Array, n: number, a: number, b: number, c: number, inner: number, out: Float64Array): number {
  let m = 0;
  let p = (n - 1) * PV;
  let pd = a * src[p]! + b * src[p + 1]! - c;
  for (let i = 0; i < n; i++) {
    const q = i * PV;
    const cd = a * src[q]! + b * src[q + 1]! - c;
    if ((cd >= 0) !== (pd >= 0)) {
      const u = pd / (pd - cd), o = m * PV;
      out[o] = src[p]! + u * (src[q]! - src[p]!);
      out[o + 1] = src[p + 1]! + u * (src[q + 1]! - src[p + 1]!);
      out[o + 2] = cd >= 0 ? src[p + 2]! : inner;
      out[o + 3] = UNKNOWN_BEND;
      // on the edge p → q: as far as its nearer end
      out[o + 4] = Math.min(u, 1 - u) * Math.hypot(src[q]! - src[p]!, src[q + 1]! - src[p + 1]!);
      for (let j = 5; j < PV; j++) out[o + j] = NaN;
      m++;
    }
    if (cd >= 0) {
      for (let j = 0; j < PV; j++) out[m * PV + j] = src[q + j]!;
      m++;
    }
    p = q; pd = cd;
  }
  return m;
}

/**
 * Writes the polygon's vertices (PV values each in buf) to the frame, each
 * tagged edge pushed outwards by its overlap: an edge with wedge points by
 * the strip they close off, any other by moving its corners. A corner moves to where its two
 * moved edges cross: between a pushed edge and one that is not, it slides
 * along the latter. A corner on the shape's outline moves only along an
 * outline edge of its own polygon, and only so far that it sticks out
 * past the outline beyond it (which turns by β) by OUTLINE_SLACK at most.
 * A corner sharper than 60° between two pushed edges is cut off by a bevel
 * instead of a spike; no corner moves more than twice its overlap.
 */
function writePiece(buf: Float64Array, n: number, frame: Frame): void {
  let tagged = false;
  for (let k = 0; k < n; k++) if (buf[k * PV + 2]! > 0) { tagged = true; break; }
  if (!tagged) {
    frame.reserve(n);
    for (let k = 0; k < n; k++) frame.vertex(buf[k * PV]!, buf[k * PV + 1]!);
    return;
  }
  frame.reserve(3 * n); // a corner may become two points (a bevel) and an edge adds two (its wedge points)
  let area = 0;
  for (let k = 0; k < n; k++) {
    const j = k + 1 < n ? k + 1 : 0;
    area += buf[k * PV]! * buf[j * PV + 1]! - buf[j * PV]! * buf[k * PV + 1]!;
  }
  const sign = area >= 0 ? 1 : -1;
  // outward unit normal (nx, ny) and tag d of the edge starting at each vertex; the one ending at vertex 0 first
  let pnx = 0, pny = 0, pd = buf[(n - 1) * PV + 2]!, pw = false;
  {
    const ex = buf[0]! - buf[(n - 1) * PV]!, ey = buf[1]! - buf[(n - 1) * PV + 1]!, l = Math.sqrt(ex * ex + ey * ey);
    if (l > 1e-9) {
      pnx = (sign * ey) / l; pny = (-sign * ex) / l;
      pw = wedged(buf, n - 1, 0, pnx, pny);
      if (!pw) pd = narrowed(buf, n - 1, 0, pnx, pny, pd);
    } else pd = pd > 0 ? 0 : pd;
  }
  for (let k = 0; k < n; k++) {
    const o = k * PV, j = k + 1 < n ? k + 1 : 0, q = j * PV;
    const x = buf[o]!, y = buf[o + 1]!, pin = buf[o + 3]!;
    const ex = buf[q]! - x, ey = buf[q + 1]! - y, l = Math.sqrt(ex * ex + ey * ey);
    let nx = 0, ny = 0, d = buf[o + 2]!, w = false;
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
    // a vertex of the mesh on the shape's outline (see PV)
    const outline = pin >= 1 && pin <= 2;
    if (d1 > 0 && d2 > 0) move = !outline;
    else if (d1 > 0 || d2 > 0) {
      // one edge pushed: the corner slides along the other, inside the surface
      // anywhere off the outline, along the outline only as far as it stays close
      const other = d1 > 0 ? t2 : t1;
      if (other < 0 && pin > 0) {
        move = det >= 0.2 || det <= -0.2;
        const limit = outline ? OUTLINE_SLACK / Math.max(pin - 1, 1e-9) : pin === UNKNOWN_BEND ? buf[o + 4]! : 0;
        if (limit < most) most = limit;
      } else move = !outline;
    } else move = false;
    if (!move) frame.vertex(x, y);
    else if (d1 > 0 && d2 > 0 && cos < -0.5) {
      frame.vertex(x + pnx * d1, y + pny * d1);
      frame.vertex(x + nx * d2, y + ny * d2);
    } else if (det < 0.2 && det > -0.2) {
      // nearly straight on: δ·(n₁ + n₂)/(1 + n₁·n₂) lies δ from both moved edges;
      // nearly turning back (a sliver's tip): stay
      if (cos > 0) {
        const m = (d1 + d2) / 2 / (1 + cos);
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
      wedgePoint(frame, x, y, nx, ny, d, buf[o + 7]!, buf[o + 8]!);
      wedgePoint(frame, buf[q]!, buf[q + 1]!, nx, ny, d, buf[q + 5]!, buf[q + 6]!);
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
  const d = buf[k * PV + 2]!;
  if (!(d > 0)) return false;
  const ax = buf[k * PV]!, ay = buf[k * PV + 1]!, bx = buf[j * PV]!, by = buf[j * PV + 1]!;
  const ta = reachAlong(ax, ay, buf[k * PV + 7]!, buf[k * PV + 8]!, nx, ny, d, bx - ax, by - ay);
  const tb = reachAlong(bx, by, buf[j * PV + 5]!, buf[j * PV + 6]!, nx, ny, d, ax - bx, ay - by);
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
  const wa = buf[k * PV + 7]!, wb = buf[j * PV + 5]!;
  if (wa !== wa || wb !== wb) return d; // no wedge points: limited when tagged (reachUnder)
  const a = nx * (wa - buf[k * PV]!) + ny * (buf[k * PV + 8]! - buf[k * PV + 1]!);
  const b = nx * (wb - buf[j * PV]!) + ny * (buf[j * PV + 6]! - buf[j * PV + 1]!);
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

