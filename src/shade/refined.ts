/**
 * Each shape's mesh refined for its lighting (tessellate/refine.ts), kept
 * until something the refinement depends on changes: the base mesh, the
 * shape's matrix, its material, the lights on it, its size on screen in
 * powers of two, and for a shape with highlights the direction it is seen
 * from, in steps of a third of the highlight's half-width. Gouraud shading
 * only: flat faces have one colour each anyway.
 */

import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { View } from '../pipeline/view.js';
import { refineMesh } from '../tessellate/refine.js';
import { DIRECTIONAL, type LightSet } from './lighting.js';
import { LightingProbe, type ProbedShape } from './probe.js';

/** Pieces are split no shorter than this on screen, in pixels (at the shape's nearest point). */
const MIN_EDGE_PX = 2;
/** Colour error left where refinement stops, in 1/255. */
const TOLERANCE = 2;
/** Passes of subdivision at most (each halves the edges it splits). */
const LEVELS = 6;
/** A refined mesh has at most this many times the base mesh's faces, and at least this many faces allowed. */
const GROWTH = 16, LEAST_FACES = 4096;

export interface RefinedShape extends ProbedShape {
  readonly id: number;
  readonly bounds: Float64Array;
}

interface Entry {
  base: Mesh;
  mesh: Mesh;
  key: Float64Array;
}

export class Refinements {
  private readonly entries: (Entry | undefined)[] = [];
  private readonly probe = new LightingProbe();
  private key = new Float64Array(64);

  /**
   * The mesh to draw shape s with this frame: `base`, refined when its
   * lighting needs it (and `base` itself when not).
   */
  meshFor(s: RefinedShape, base: Mesh, solid: boolean, view: View, lights: LightSet, headlight: boolean): Mesh {
    const probe = this.probe.set(s, lights, headlight, view.eye, !solid);
    if (base.faceCount === 0 || !probe.needed()) {
      this.entries[s.id] = undefined;
      return base;
    }
    const n = this.keyOf(s, view, lights, headlight);
    const old = this.entries[s.id];
    if (old && old.base === base && same(old.key, this.key, n)) return old.mesh;
    const perUnit = 2 ** this.key[0]!; // pixels per object unit, in powers of two (see keyOf)
    const mesh = refineMesh(base, probe, {
      tolerance: TOLERANCE / 255, minEdge: MIN_EDGE_PX / perUnit, levels: LEVELS, maxFaces: Math.max(LEAST_FACES, base.faceCount * GROWTH),
    });
    this.entries[s.id] = { base, mesh, key: this.key.slice(0, n) };
    return mesh;
  }

  /** Forgets every refined mesh. */
  clear(): void {
    this.entries.length = 0;
  }

  /** What the refinement of s depends on, into this.key; returns its length. */
  private keyOf(s: RefinedShape, view: View, lights: LightSet, headlight: boolean): number {
    const m = s.material, o = s.object;
    const need = 1 + 16 + 11 + (s.lights.length + 1) * 20;
    if (this.key.length < need) this.key = new Float64Array(need * 2);
    const k = this.key;
    let i = 0;
    // the shape's size on screen at its nearest point: pixels per object unit, rounded to a power of two
    const distance = Math.max(Math.hypot(s.bounds[0]! - view.eye[0]!, s.bounds[1]! - view.eye[1]!, s.bounds[2]! - view.eye[2]!) - s.bounds[3]!, view.near);
    k[i++] = Math.round(Math.log2(Math.max(1e-9, (view.focal * mat4.maxScale(o)) / distance)));
    for (let j = 0; j < 16; j++) k[i++] = o[j]!;
    for (let j = 0; j < 3; j++) { k[i++] = m.diffuse[j]!; k[i++] = m.specular[j]!; k[i++] = m.emissive[j]!; }
    k[i++] = m.shininess; k[i++] = m.ambientIntensity;
    const sp = m.specular, specular = sp[0]! > 0 || sp[1]! > 0 || sp[2]! > 0;
    // with highlights: the direction the shape is seen from, and the headlight's, in steps of a third of the highlight's half-width
    const step = specular ? Math.acos(Math.pow(0.5, 1 / Math.max(1, m.shininess * 128))) / 3 : 0;
    const quantum = (x: number): number => (step > 0 ? Math.round(x / step) : 0);
    const ex = view.eye[0]! - s.bounds[0]!, ey = view.eye[1]! - s.bounds[1]!, ez = view.eye[2]! - s.bounds[2]!, el = Math.hypot(ex, ey, ez) || 1;
    k[i++] = quantum(ex / el); k[i++] = quantum(ey / el); k[i++] = quantum(ez / el);
    for (let j = -1; j < s.lights.length; j++) {
      const l = j < 0 ? 0 : s.lights[j]! + 1;
      if (j < 0 && !headlight) { k[i++] = -1; continue; }
      k[i++] = lights.type[l]!; k[i++] = lights.on[l]!; k[i++] = lights.intensity[l]!; k[i++] = lights.ambient[l]!;
      for (let c = 0; c < 3; c++) k[i++] = lights.color[l * 3 + c]!;
      if (lights.type[l] === DIRECTIONAL) {
        for (let c = 0; c < 3; c++) k[i++] = specular ? quantum(lights.toLight[l * 3 + c]!) : j < 0 ? 0 : lights.toLight[l * 3 + c]!;
      } else {
        for (let c = 0; c < 3; c++) { k[i++] = lights.location[l * 3 + c]!; k[i++] = lights.direction[l * 3 + c]!; k[i++] = lights.attenuation[l * 3 + c]!; }
        k[i++] = lights.radius[l]!; k[i++] = lights.beamWidth[l]!; k[i++] = lights.cutOffAngle[l]!;
      }
    }
    return i;
  }
}

function same(a: Float64Array, b: Float64Array, n: number): boolean {
  if (a.length !== n) return false;
  for (let i = 0; i < n; i++) if (a[i] !== b[i]) return false;
  return true;
}
