/**
 * The lighting as refinement (tessellate/refine.ts) asks for it: the
 * colour at any point of one shape, whether a light's peak — where a
 * spot's axis meets a face, where a near light's pool is brightest — falls
 * on a face, and how far normals may turn along an edge for a highlight to
 * be followed. Without an eye all of it is the same from wherever the
 * shape is seen: the colour is the diffuse and ambient light of the
 * scene's lights (no headlight, no highlight), so a refined mesh holds
 * while the viewer moves; a highlight's size is the material's, so the
 * turn allowed comes from the shininess alone. With an eye (follow()), the
 * colour is the whole lighting equation seen from there, headlight and
 * highlights too: a broad highlight that saturates to white has an edge
 * no interpolation of vertex colours draws round unless vertices follow
 * it. Set up once per shape; it allocates nothing per call.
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

/**
 * How far normals may turn between neighbouring vertices for the
 * material's highlight to be drawn round: half the angle at which it falls
 * to half, cos^e(α) = 1/2 with e = 128 × shininess (17.2.2.4), so a few
 * vertices span it wherever it falls. π for a material with none.
 */
export function highlightTurn(m: ResolvedMaterial): number {
  const sp = m.specular;
  if (!m.lit || !(sp[0]! > 0 || sp[1]! > 0 || sp[2]! > 0)) return Math.PI;
  return Math.acos(Math.pow(0.5, 1 / Math.max(1, m.shininess * 128))) / 2;
}

export class LightingProbe implements RefineProbe {
  private s: ProbedShape | null = null;
  private lights: LightSet | null = null;
  private twoSided = false;
  private specular = false;
  /** The eye the highlights are followed for (world space), and whether the headlight is on; null: the matte colour alone. */
  private eye: Float64Array | null = null;
  private headlight = false;
  /** The material without its highlight: refinement follows the light that does not depend on the eye. */
  private readonly matte: ResolvedMaterial = {
    lit: true, diffuse: new Float64Array(3), emissive: new Float64Array(3), specular: new Float64Array(3), ambientIntensity: 0, shininess: 0, transparency: 0,
  };
  maxTurn = Math.PI;
  /** Pixels on screen per object unit: the same everywhere on the shape (its nearest point's, as the cache keys it). */
  private perUnit = 1;
  private readonly back = new Float64Array(3);
  /** The positional lights' locations and spots' directions in the shape's own space. */
  private local = new Float64Array(24);
  private readonly w = new Float64Array(6);
  private readonly q = new Float64Array(3);

  /** For shape s: its lights and whether both sides are lit. Enough for needed(); prepare() does the rest. */
  set(s: ProbedShape, lights: LightSet, twoSided: boolean): this {
    this.s = s;
    this.lights = lights;
    this.twoSided = twoSided;
    const sp = s.material.specular;
    this.specular = s.material.lit && (sp[0]! > 0 || sp[1]! > 0 || sp[2]! > 0);
    this.eye = null;
    return this;
  }

  /** Whether the shape has a highlight, which is seen only from an eye. */
  get highlights(): boolean {
    return this.specular;
  }

  /** From now on the colour is the whole lighting equation seen from `eye` (world space), with the headlight if it is on. */
  follow(eye: Float64Array, headlight: boolean): void {
    this.eye = eye;
    this.headlight = headlight;
  }

  /** Ready to refine shape s, `perUnit` pixels on screen per object unit: its matte material, its highlight's turn, its lights in its own space. */
  prepare(perUnit: number): void {
    const s = this.s!, lights = this.lights!, m = s.material, matte = this.matte;
    this.perUnit = perUnit;
    matte.lit = m.lit; matte.diffuse.set(m.diffuse); matte.emissive.set(m.emissive);
    matte.ambientIntensity = m.ambientIntensity; matte.shininess = m.shininess; matte.transparency = m.transparency;
    this.maxTurn = highlightTurn(m);
    if (this.local.length < s.lights.length * 6) this.local = new Float64Array(s.lights.length * 12);
    for (let k = 0; k < s.lights.length; k++) {
      const i = s.lights[k]! + 1;
      mat4.transformPointInto(this.local, k * 6, s.inverse, lights.location[i * 3]!, lights.location[i * 3 + 1]!, lights.location[i * 3 + 2]!);
      mat4.transformDirectionInto(this.local, k * 6 + 3, s.inverse, lights.direction[i * 3]!, lights.direction[i * 3 + 1]!, lights.direction[i * 3 + 2]!);
    }
  }

  /**
   * Whether the shape's lighting can be far from linear across its faces: a
   * point or spot light on it, or (`curved`: a mesh from a file, which no
   * finer tessellation is made of) a highlight.
   */
  needed(curved: boolean): boolean {
    const s = this.s!, lights = this.lights!;
    if (!s.material.lit) return false;
    if (this.specular && curved) return true;
    for (const j of s.lights) if (lights.type[j + 1] !== DIRECTIONAL && lights.on[j + 1] === 1) return true;
    return false;
  }

  colour(out: Float64Array, px: number, py: number, pz: number, nx: number, ny: number, nz: number, col: Float64Array | null, ci: number): void {
    const s = this.s!, w = this.w;
    mat4.transformDirectionInto(w, 0, s.normal, nx, ny, nz);
    mat4.transformPointInto(w, 3, s.object, px, py, pz);
    const len = 1 / (Math.hypot(w[0]!, w[1]!, w[2]!) || 1);
    // without an eye, the matte material, which has no highlight: the eye does not matter (w stands in)
    const eye = this.eye, m = eye ? s.material : this.matte, at = eye ?? w, head = eye !== null && this.headlight;
    shadeInto(out, 0, m, w[0]! * len, w[1]! * len, w[2]! * len, w[3]!, w[4]!, w[5]!, at, this.lights!, head, s.lights, col, ci);
    if (!this.twoSided) return;
    // a two-sided surface: the brighter of its two sides, each channel (the side lit is the one that needs its pool followed)
    const back = this.back;
    shadeInto(back, 0, m, -w[0]! * len, -w[1]! * len, -w[2]! * len, w[3]!, w[4]!, w[5]!, at, this.lights!, head, s.lights, col, ci);
    for (let c = 0; c < 3; c++) if (back[c]! > out[c]!) out[c] = back[c]!;
  }

  scale(): number {
    return this.perUnit;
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
    return false;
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
