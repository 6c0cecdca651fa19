/**
 * The lighting as refinement (tessellate/refine.ts) asks for it: the
 * colour at any point of one shape, and whether a light's peak — where a
 * spot's axis meets a face, where a near light's pool is brightest, where
 * a highlight is centred — falls on a face. Set up once per shape and
 * frame; it allocates nothing per call.
 */

import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { ResolvedMaterial } from '../scene/appearance.js';
import type { RefineProbe } from '../tessellate/refine.js';
import { DIRECTIONAL, SPOT, shadeInto, type LightSet } from './lighting.js';

/** What the probe needs of a shape: where it is and what it is made of. */
export interface ProbedShape {
  readonly object: mat4.Mat4;
  readonly inverse: mat4.Mat4;
  readonly normal: mat4.Mat4;
  readonly material: ResolvedMaterial;
  readonly lights: readonly number[];
}

export class LightingProbe implements RefineProbe {
  private s: ProbedShape | null = null;
  private lights: LightSet | null = null;
  private headlight = true;
  private eye: Float64Array = new Float64Array(3);
  private twoSided = false;
  private specular = false;
  /** The eye and the positional lights' locations (and spots' directions) in the shape's own space. */
  private readonly eyeLocal = new Float64Array(3);
  private local = new Float64Array(24);
  private readonly w = new Float64Array(6);
  private readonly q = new Float64Array(3);

  /** For shape s this frame: its lights, the headlight, the eye (world) and whether both sides are lit. */
  set(s: ProbedShape, lights: LightSet, headlight: boolean, eye: Float64Array, twoSided: boolean): this {
    this.s = s;
    this.lights = lights;
    this.headlight = headlight;
    this.eye = eye;
    this.twoSided = twoSided;
    const sp = s.material.specular;
    this.specular = s.material.lit && (sp[0]! > 0 || sp[1]! > 0 || sp[2]! > 0);
    mat4.transformPointInto(this.eyeLocal, 0, s.inverse, eye[0]!, eye[1]!, eye[2]!);
    if (this.local.length < s.lights.length * 6) this.local = new Float64Array(s.lights.length * 12);
    for (let k = 0; k < s.lights.length; k++) {
      const i = s.lights[k]! + 1;
      mat4.transformPointInto(this.local, k * 6, s.inverse, lights.location[i * 3]!, lights.location[i * 3 + 1]!, lights.location[i * 3 + 2]!);
      mat4.transformDirectionInto(this.local, k * 6 + 3, s.inverse, lights.direction[i * 3]!, lights.direction[i * 3 + 1]!, lights.direction[i * 3 + 2]!);
    }
    return this;
  }

  /** Whether anything about the shape's lighting can be far from linear across a face: a point or spot light on it, or a highlight. */
  needed(): boolean {
    const s = this.s!, lights = this.lights!;
    if (!s.material.lit) return false;
    if (this.specular) return true;
    for (const j of s.lights) if (lights.type[j + 1] !== DIRECTIONAL && lights.on[j + 1] === 1) return true;
    return false;
  }

  colour(out: Float64Array, px: number, py: number, pz: number, nx: number, ny: number, nz: number, col: Float64Array | null, ci: number): void {
    const s = this.s!, w = this.w;
    mat4.transformDirectionInto(w, 0, s.normal, nx, ny, nz);
    mat4.transformPointInto(w, 3, s.object, px, py, pz);
    let len = 1 / (Math.hypot(w[0]!, w[1]!, w[2]!) || 1);
    // a two-sided surface is lit on the side the eye sees
    if (this.twoSided && w[0]! * (this.eye[0]! - w[3]!) + w[1]! * (this.eye[1]! - w[4]!) + w[2]! * (this.eye[2]! - w[5]!) < 0) len = -len;
    shadeInto(out, 0, s.material, w[0]! * len, w[1]! * len, w[2]! * len, w[3]!, w[4]!, w[5]!, this.eye, this.lights!, this.headlight, s.lights, col, ci);
  }

  peak(mesh: Mesh, f: number): boolean {
    const s = this.s!, lights = this.lights!, pl = mesh.facePlanes, local = this.local, q = this.q;
    const nx = pl[f * 4]!, ny = pl[f * 4 + 1]!, nz = pl[f * 4 + 2]!, d = pl[f * 4 + 3]!;
    for (let k = 0; k < s.lights.length; k++) {
      const i = s.lights[k]! + 1;
      if (lights.on[i] === 0 || lights.type[i] === DIRECTIONAL) continue;
      const lx = local[k * 6]!, ly = local[k * 6 + 1]!, lz = local[k * 6 + 2]!;
      const h = nx * lx + ny * ly + nz * lz - d; // the light's height over the face's plane
      if (!(h > 0) && !this.twoSided) continue;
      // the brightest point of its pool: under the light
      q[0] = lx - h * nx; q[1] = ly - h * ny; q[2] = lz - h * nz;
      if (inside(mesh, f, q)) return true;
      if (lights.type[i] === SPOT) {
        // where the spot's axis meets the plane
        const dx = local[k * 6 + 3]!, dy = local[k * 6 + 4]!, dz = local[k * 6 + 5]!, along = nx * dx + ny * dy + nz * dz;
        if (along !== 0) {
          const t = -h / along;
          if (t > 0) {
            q[0] = lx + t * dx; q[1] = ly + t * dy; q[2] = lz + t * dz;
            if (inside(mesh, f, q)) return true;
          }
        }
      }
    }
    return this.specular && this.highlightOn(mesh, f);
  }

  /**
   * Whether a highlight is centred on face f: on a curved face (its corner
   * normals differ), when the half vector at its centre lies within the
   * cone of its corner normals, widened by the highlight's own half-width;
   * on a flat one, when the mirror point of a light (where the eye sees it
   * reflected) is on the face.
   */
  private highlightOn(mesh: Mesh, f: number): boolean {
    const s = this.s!, lights = this.lights!, w = this.w, nrm = mesh.normals, idx = mesh.indices;
    const a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!;
    // the corner normals in world space, their mean, and the cone about it
    let mx = 0, my = 0, mz = 0;
    for (let k = a; k < b; k++) {
      const v = idx[k]!;
      mat4.transformDirectionInto(w, 0, s.normal, nrm[v * 3]!, nrm[v * 3 + 1]!, nrm[v * 3 + 2]!);
      const l = Math.hypot(w[0]!, w[1]!, w[2]!) || 1;
      mx += w[0]! / l; my += w[1]! / l; mz += w[2]! / l;
    }
    const ml = Math.hypot(mx, my, mz) || 1;
    mx /= ml; my /= ml; mz /= ml;
    let cone = 1;
    for (let k = a; k < b; k++) {
      const v = idx[k]!;
      mat4.transformDirectionInto(w, 0, s.normal, nrm[v * 3]!, nrm[v * 3 + 1]!, nrm[v * 3 + 2]!);
      const l = Math.hypot(w[0]!, w[1]!, w[2]!) || 1;
      cone = Math.min(cone, (w[0]! * mx + w[1]! * my + w[2]! * mz) / l);
    }
    const c = mesh.faceCenters;
    mat4.transformPointInto(w, 3, s.object, c[f * 3]!, c[f * 3 + 1]!, c[f * 3 + 2]!);
    const px = w[3]!, py = w[4]!, pz = w[5]!, eye = this.eye;
    let vx = eye[0]! - px, vy = eye[1]! - py, vz = eye[2]! - pz;
    const vl = Math.hypot(vx, vy, vz) || 1;
    vx /= vl; vy /= vl; vz /= vl;
    // the angle at which the highlight falls to half: cos^e(α) = 1/2
    const e = Math.max(1, s.material.shininess * 128), halfWidth = Math.acos(Math.pow(0.5, 1 / e));
    const curved = cone < Math.cos(1e-3);
    const reach = Math.cos(Math.min(Math.PI, Math.acos(Math.min(1, cone)) + halfWidth));
    const n = s.lights.length + 1;
    for (let k = this.headlight ? 0 : 1; k < n; k++) {
      const i = k === 0 ? 0 : s.lights[k - 1]! + 1;
      if (lights.on[i] === 0) continue;
      let lx: number, ly: number, lz: number;
      if (lights.type[i] === DIRECTIONAL) {
        lx = lights.toLight[i * 3]!; ly = lights.toLight[i * 3 + 1]!; lz = lights.toLight[i * 3 + 2]!;
      } else {
        lx = lights.location[i * 3]! - px; ly = lights.location[i * 3 + 1]! - py; lz = lights.location[i * 3 + 2]! - pz;
        const l = Math.hypot(lx, ly, lz) || 1;
        lx /= l; ly /= l; lz /= l;
      }
      let hx = lx + vx, hy = ly + vy, hz = lz + vz;
      const hl = Math.hypot(hx, hy, hz);
      if (!(hl > 0)) continue;
      hx /= hl; hy /= hl; hz /= hl;
      const along = hx * mx + hy * my + hz * mz;
      if (curved) {
        if (along >= reach) return true;
      } else if (this.mirrorOn(mesh, f, i, mx, my, mz, px, py, pz)) return true;
    }
    return false;
  }

  /** Whether the point of flat face f (world normal m, a point p of it) where the eye sees light i reflected lies on the face. */
  private mirrorOn(mesh: Mesh, f: number, i: number, mx: number, my: number, mz: number, px: number, py: number, pz: number): boolean {
    const lights = this.lights!, eye = this.eye, q = this.q, s = this.s!;
    const d = mx * px + my * py + mz * pz, he = mx * eye[0]! + my * eye[1]! + mz * eye[2]! - d;
    if (!(he > 0)) return false;
    let rx: number, ry: number, rz: number; // the ray from the eye that is reflected to the light
    if (lights.type[i] === DIRECTIONAL) {
      const ux = lights.toLight[i * 3]!, uy = lights.toLight[i * 3 + 1]!, uz = lights.toLight[i * 3 + 2]!, un = ux * mx + uy * my + uz * mz;
      if (!(un > 0)) return false;
      rx = 2 * un * mx - ux; ry = 2 * un * my - uy; rz = 2 * un * mz - uz;
    } else {
      const lx = lights.location[i * 3]!, ly = lights.location[i * 3 + 1]!, lz = lights.location[i * 3 + 2]!;
      const hl = mx * lx + my * ly + mz * lz - d;
      if (!(hl > 0)) return false;
      // towards the light's mirror image under the plane
      rx = lx - 2 * hl * mx - eye[0]!; ry = ly - 2 * hl * my - eye[1]!; rz = lz - 2 * hl * mz - eye[2]!;
    }
    const down = rx * mx + ry * my + rz * mz;
    if (!(down < 0)) return false;
    const t = -he / down;
    mat4.transformPointInto(q, 0, s.inverse, eye[0]! + t * rx, eye[1]! + t * ry, eye[2]! + t * rz);
    return inside(mesh, f, q);
  }
}

/** Whether point q (object space, on or near the plane of face f) lies within the convex face. */
function inside(mesh: Mesh, f: number, q: Float64Array): boolean {
  const a = mesh.faceStart[f]!, b = mesh.faceStart[f + 1]!, pos = mesh.positions, idx = mesh.indices, pl = mesh.facePlanes;
  const nx = pl[f * 4]!, ny = pl[f * 4 + 1]!, nz = pl[f * 4 + 2]!;
  for (let k = a; k < b; k++) {
    const p = idx[k]! * 3, r = idx[k + 1 < b ? k + 1 : a]! * 3;
    const ex = pos[r]! - pos[p]!, ey = pos[r + 1]! - pos[p + 1]!, ez = pos[r + 2]! - pos[p + 2]!;
    const qx = q[0]! - pos[p]!, qy = q[1]! - pos[p + 1]!, qz = q[2]! - pos[p + 2]!;
    // (e × (q − p)) · n: positive on the inner side of a counter-clockwise edge
    if (nx * (ey * qz - ez * qy) + ny * (ez * qx - ex * qz) + nz * (ex * qy - ey * qx) < 0) return false;
  }
  return true;
}
