/**
 * Support functions of the X3D primitives, and a test that finds a plane
 * separating two of them.
 *
 * The support function of a convex body K in direction n is h(n) = max n·x
 * over x in K, and the point where it is reached is the support point. For
 * a unit primitive mapped to the world by an affine matrix M (x = A p + t),
 * h(n) = h_unit(Aᵀn) + n·t, so one closed form per primitive serves every
 * placement, scale and shear. The bodies are the exact primitives: every
 * tessellation has its vertices on the surface and so lies inside, which
 * makes a plane that separates the exact bodies separate every
 * tessellation of them too — a structure built from these planes does not
 * depend on the level of detail.
 *
 * Two convex bodies are disjoint exactly when some plane separates them
 * (the separating hyperplane theorem). The search tries the directions
 * where one usually lies — the line between the centres, each body's face
 * normals and the cross products of their edge directions (the separating
 * axes of two boxes, Gottschalk et al. 1996) — and then runs Gilbert's
 * distance iteration (Gilbert, Johnson & Keerthi 1988, in its simplest
 * form) on the Minkowski difference. A "no" only costs splitting work later;
 * a "yes" is always checked with the exact support functions.
 */

import type { Mat4 } from '../math/mat4.js';
import type { PrimitiveKind } from '../scene/bounds.js';

/** What the support functions need of a shape: its kind and unit → world matrix, and a mesh's points. */
export interface Body {
  readonly kind: PrimitiveKind;
  readonly object: Mat4;
  readonly normal: Mat4;
  /** Mesh geometry: the object-space points whose convex hull is the body (x y z each). */
  readonly hull?: Float64Array | null;
}

const unit = new Float64Array(3);
const EMPTY = new Float64Array(0);

/** Support point of the unit primitive (or a mesh's points) in direction (ux, uy, uz), into `unit`. */
function unitSupport(kind: PrimitiveKind, hull: Float64Array | null | undefined, ux: number, uy: number, uz: number): void {
  switch (kind) {
    case 'box':
      unit[0] = ux >= 0 ? 1 : -1;
      unit[1] = uy >= 0 ? 1 : -1;
      unit[2] = uz >= 0 ? 1 : -1;
      return;
    case 'sphere': {
      const l = Math.hypot(ux, uy, uz) || 1;
      unit[0] = ux / l; unit[1] = uy / l; unit[2] = uz / l;
      return;
    }
    case 'cylinder': {
      const r = Math.hypot(ux, uz);
      unit[0] = r > 0 ? ux / r : 0;
      unit[1] = uy >= 0 ? 1 : -1;
      unit[2] = r > 0 ? uz / r : 0;
      return;
    }
    case 'cone': {
      // apex (0, 1, 0) or a point of the base circle (radius 1 at y = −1)
      const r = Math.hypot(ux, uz);
      if (uy >= r - uy) { unit[0] = 0; unit[1] = 1; unit[2] = 0; return; }
      unit[0] = r > 0 ? ux / r : 1;
      unit[1] = -1;
      unit[2] = r > 0 ? uz / r : 0;
      return;
    }
    case 'mesh': {
      // the hull of a point set: its farthest point along u
      const p = hull ?? EMPTY;
      let best = -Infinity;
      unit[0] = unit[1] = unit[2] = 0;
      for (let i = 0; i + 2 < p.length; i += 3) {
        const h = ux * p[i]! + uy * p[i + 1]! + uz * p[i + 2]!;
        if (h > best) { best = h; unit[0] = p[i]!; unit[1] = p[i + 1]!; unit[2] = p[i + 2]!; }
      }
      return;
    }
  }
}

/** h(n) for the body; writes the support point into out[o..o+2] when out is given. */
export function support(b: Body, nx: number, ny: number, nz: number, out?: Float64Array, o = 0): number {
  const m = b.object;
  unitSupport(b.kind, b.hull,
    m[0]! * nx + m[1]! * ny + m[2]! * nz,
    m[4]! * nx + m[5]! * ny + m[6]! * nz,
    m[8]! * nx + m[9]! * ny + m[10]! * nz);
  const px = unit[0]!, py = unit[1]!, pz = unit[2]!;
  const x = m[0]! * px + m[4]! * py + m[8]! * pz + m[12]!;
  const y = m[1]! * px + m[5]! * py + m[9]! * pz + m[13]!;
  const z = m[2]! * px + m[6]! * py + m[10]! * pz + m[14]!;
  if (out) { out[o] = x; out[o + 1] = y; out[o + 2] = z; }
  return nx * x + ny * y + nz * z;
}

/** What one support() of the body costs, in points read: a mesh reads all its points. */
export const supportCost = (b: Body): number => (b.kind === 'mesh' ? (b.hull?.length ?? 0) / 3 + 1 : 1);

/** Support calls made by separate() (its cost is this times the bodies' supportCost). */
export interface SeparateWork { supports: number }

/**
 * If a plane with unit normal n has `a` wholly behind it and `b` wholly in
 * front (up to eps), returns the plane's offset d (n·x = d); otherwise NaN.
 */
function gapAlong(a: Body, b: Body, nx: number, ny: number, nz: number, eps: number, work: SeparateWork | undefined): number {
  if (work) work.supports += 2;
  const hiA = support(a, nx, ny, nz);
  const loB = -support(b, -nx, -ny, -nz);
  return hiA <= loB + eps ? (hiA + loB) / 2 : NaN;
}

const dirs = new Float64Array(3 * 32);
const pa = new Float64Array(3);
const pb = new Float64Array(3);

/**
 * Looks for a plane separating two bodies. On success writes its unit
 * normal and offset into out (nx ny nz d, `a` behind, `b` in front) and
 * returns true.
 */
export function separate(a: Body, b: Body, eps: number, out: Float64Array, work?: SeparateWork): boolean {
  const ma = a.object, mb = b.object, na = a.normal, nb = b.normal;
  let k = 0;
  const add = (x: number, y: number, z: number): void => {
    const l = Math.hypot(x, y, z);
    if (!(l > 1e-12)) return;
    dirs[k * 3] = x / l; dirs[k * 3 + 1] = y / l; dirs[k * 3 + 2] = z / l;
    k++;
  };
  add(mb[12]! - ma[12]!, mb[13]! - ma[13]!, mb[14]! - ma[14]!);
  for (let i = 0; i < 3; i++) {
    add(na[i * 4]!, na[i * 4 + 1]!, na[i * 4 + 2]!);
    add(nb[i * 4]!, nb[i * 4 + 1]!, nb[i * 4 + 2]!);
  }
  for (let i = 0; i < 3; i++) {
    const ax = ma[i * 4]!, ay = ma[i * 4 + 1]!, az = ma[i * 4 + 2]!;
    for (let j = 0; j < 3; j++) {
      const bx = mb[j * 4]!, by = mb[j * 4 + 1]!, bz = mb[j * 4 + 2]!;
      add(ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx);
    }
  }
  for (let i = 0; i < k; i++) {
    const x = dirs[i * 3]!, y = dirs[i * 3 + 1]!, z = dirs[i * 3 + 2]!;
    if (tryPlane(a, b, x, y, z, eps, out, work)) return true;
  }
  // Gilbert's iteration: v tends to the point of D = B − A nearest the
  // origin; the direction v separates as soon as all of D lies beyond it.
  let vx = mb[12]! - ma[12]!, vy = mb[13]! - ma[13]!, vz = mb[14]! - ma[14]!;
  for (let it = 0; it < 64; it++) {
    const vl = Math.hypot(vx, vy, vz);
    if (!(vl > eps)) return false;
    if (tryPlane(a, b, vx / vl, vy / vl, vz / vl, eps, out, work)) return true;
    // w: the point of D farthest against v
    if (work) work.supports += 2;
    support(b, -vx, -vy, -vz, pb);
    support(a, vx, vy, vz, pa);
    const wx = pb[0]! - pa[0]!, wy = pb[1]! - pa[1]!, wz = pb[2]! - pa[2]!;
    const ex = wx - vx, ey = wy - vy, ez = wz - vz;
    const ee = ex * ex + ey * ey + ez * ez;
    if (!(ee > 0)) return false;
    const t = Math.min(1, Math.max(0, -(vx * ex + vy * ey + vz * ez) / ee));
    if (t === 0) return false; // no progress: the origin is as near as it gets
    vx += t * ex; vy += t * ey; vz += t * ez;
  }
  return false;
}

function tryPlane(a: Body, b: Body, x: number, y: number, z: number, eps: number, out: Float64Array, work: SeparateWork | undefined): boolean {
  let d = gapAlong(a, b, x, y, z, eps, work);
  if (d === d) { out[0] = x; out[1] = y; out[2] = z; out[3] = d; return true; }
  d = gapAlong(a, b, -x, -y, -z, eps, work);
  if (d === d) { out[0] = -x; out[1] = -y; out[2] = -z; out[3] = d; return true; }
  return false;
}
