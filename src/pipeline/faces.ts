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
 */

import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { ShapeInstance } from '../scene/state.js';
import { shade, type LightSet } from '../shade/lighting.js';
import { CUT, Clipper, OUT_NEAR, REJECT, outcode } from './clip.js';
import type { Frame } from './frame.js';
import type { View } from './view.js';
import type { ClusterBsp } from '../visibility/bsp.js';

/** Scratch space reused across shapes and frames. */
export class FaceScratch {
  clip = new Float64Array(3 * 256);
  codes = new Uint16Array(256);
  readonly matrix = mat4.create();
  readonly eye = new Float64Array(3);
  readonly world = new Float64Array(6);
  readonly clipper = new Clipper();

  reserve(vertices: number, faceVertices: number): void {
    if (this.codes.length < vertices) {
      let n = this.codes.length;
      while (n < vertices) n *= 2;
      this.clip = new Float64Array(3 * n);
      this.codes = new Uint16Array(n);
    }
    this.clipper.reserve(faceVertices);
  }
}

/** Which faces drawShape emits: all in mesh order, or the back-facing ones before the front-facing ones. */
export const ALL_FACES = 0, BACK_THEN_FRONT = 1;

export function drawShape(
  s: ShapeInstance, mesh: Mesh, solid: boolean, view: View, lights: LightSet, headlight: boolean,
  frame: Frame, t: FaceScratch, order: number = ALL_FACES,
): void {
  const stats = frame.stats;
  stats.polygonsIn += mesh.faceCount;
  t.reserve(mesh.vertexCount, mesh.maxFaceVertices);

  // Vertices → (X, Y, W) and outcodes.
  const clip = t.clip, codes = t.codes;
  toClip(mat4.multiply(t.matrix, view.viewProjection, s.object), mesh.positions, 0, mesh.vertexCount, clip, codes, view);

  mat4.transformPointInto(t.eye, 0, s.inverse, view.eye[0]!, view.eye[1]!, view.eye[2]!);
  const ex = t.eye[0]!, ey = t.eye[1]!, ez = t.eye[2]!;
  const planes = mesh.facePlanes, starts = mesh.faceStart, idx = mesh.indices;
  // Back-then-front order needs two passes only when back faces are drawn.
  const passes = order === BACK_THEN_FRONT && !solid ? 2 : 1;

  for (let pass = 0; pass < passes; pass++) {
    for (let f = 0; f < mesh.faceCount; f++) {
      const side = planes[f * 4]! * ex + planes[f * 4 + 1]! * ey + planes[f * 4 + 2]! * ez - planes[f * 4 + 3]!;
      const back = !(side > 0);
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
        const v = idx[a + k]! * 3;
        p[k * 3] = clip[v]!;
        p[k * 3 + 1] = clip[v + 1]!;
        p[k * 3 + 2] = clip[v + 2]!;
      }
      emitFace(s, mesh, f, back, b - a, any, view, lights, headlight, frame, t);
    }
  }
}

/**
 * Draws pieces of faces cut by a cluster's BSP (visibility/bsp.ts), in the
 * order given: world-space vertices to (X, Y, W), then as any face. Each
 * fragment is shaded as the face it came from, so the pieces of one face
 * meet without a visible edge.
 */
export function drawFragments(
  bsp: ClusterBsp, ids: Uint32Array, from: number, to: number, shapes: readonly ShapeInstance[],
  meshes: readonly (Mesh | null)[], view: View, lights: LightSet, headlight: boolean, frame: Frame, t: FaceScratch,
): void {
  const pos = bsp.positions, start = bsp.start, planes = bsp.planes;
  const ex = view.eye[0]!, ey = view.eye[1]!, ez = view.eye[2]!;
  for (let i = from; i < to; i++) {
    const g = ids[i]!;
    const a = start[g]!, n = start[g + 1]! - a;
    t.reserve(n, n);
    const codes = t.codes;
    toClip(view.viewProjection, pos, a, n, t.clipper.points, codes, view);
    let all = 0xffff, any = 0;
    for (let k = 0; k < n; k++) {
      all &= codes[k]!;
      any |= codes[k]!;
    }
    if ((all & REJECT) !== 0) { frame.stats.culledFrustum++; continue; }
    const q = g * 4;
    const back = !(planes[q]! * ex + planes[q + 1]! * ey + planes[q + 2]! * ez - planes[q + 3]! > 0);
    const s = shapes[bsp.shape[g]!]!;
    emitFace(s, meshes[s.id]!, bsp.face[g]!, back, n, any, view, lights, headlight, frame, t);
  }
}

/** Vertices first … first + count − 1 of `pos` (x y z) through m to (X, Y, W) in out, and their outcodes. */
function toClip(
  m: mat4.Mat4, pos: Float64Array, first: number, count: number, out: Float64Array, codes: Uint16Array, view: View,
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
    out[v * 3] = X;
    out[v * 3 + 1] = Y;
    out[v * 3 + 2] = W;
    codes[v] = outcode(X, Y, W, view);
  }
}

/**
 * The polygon in the clipper's points (n vertices, outcodes OR-ed in
 * `any`): cut where it must be, projected, shaded as face f of the mesh and
 * written to the frame.
 */
function emitFace(
  s: ShapeInstance, mesh: Mesh, f: number, back: boolean, n: number, any: number, view: View,
  lights: LightSet, headlight: boolean, frame: Frame, t: FaceScratch,
): void {
  const stats = frame.stats;
  let mask = any & CUT;
  if (mask !== 0) {
    // A cut at the near plane can create vertices anywhere: check every plane.
    if ((mask & OUT_NEAR) !== 0) mask = CUT;
    n = t.clipper.clip(n, mask, view);
    stats.clipped++;
    if (n === 0) { stats.culledFrustum++; return; }
  }

  // Project and write; depth is the mean view depth of the drawn vertices.
  const pts = t.clipper.points;
  frame.reserve(n);
  let depth = 0;
  for (let k = 0; k < n; k++) {
    const W = pts[k * 3 + 2]!;
    frame.vertex(pts[k * 3]! / W, pts[k * 3 + 1]! / W);
    depth += W;
  }

  // Flat shading with the surface's analytic normal at the face centre;
  // a visible back face (solid FALSE) is lit from its own side.
  const normals = mesh.faceNormals, centres = mesh.faceCenters, w = t.world;
  mat4.transformDirectionInto(w, 0, s.normal, normals[f * 3]!, normals[f * 3 + 1]!, normals[f * 3 + 2]!);
  let nx = w[0]!, ny = w[1]!, nz = w[2]!;
  const len = (back ? -1 : 1) / (Math.hypot(nx, ny, nz) || 1);
  nx *= len; ny *= len; nz *= len;
  mat4.transformPointInto(w, 3, s.object, centres[f * 3]!, centres[f * 3 + 1]!, centres[f * 3 + 2]!);
  const color = shade(s.material, nx, ny, nz, w[3]!, w[4]!, w[5]!, view.eye, lights, headlight, s.lights);
  frame.polygon(color, 1 - s.material.transparency, depth / n, s.id, f);
}
