/**
 * Fog (ISO/IEC 19775-1, 24.4.1 and the lighting equation of 17.2.2.4): a
 * point's colour I is blended with the fog colour IF by its distance dV
 * from the viewer, measured in the Fog's own coordinates,
 *
 *   I' = IF × (1 − f0) + f0 × I
 *   LINEAR       f0 = (v − dV) / v              for dV < v, else 0
 *   EXPONENTIAL  f0 = exp(−dV / (v − dV))       for dV < v, else 0
 *
 * where v is visibilityRange (0: no fog, f0 = 1). Gouraud shading applies it
 * at each vertex, flat shading at the face centre. A shape wholly beyond v
 * is all fog: it is not drawn at all (beyond).
 */

import * as mat4 from '../math/mat4.js';
import type { FogNode } from '../x3d/graph.js';

/** The bound Fog for one frame. */
export class FogState {
  /** Fog is on: a Fog is bound and its visibilityRange is more than 0. */
  on = false;
  private readonly color = new Float64Array(3);
  private range = 0;
  private exponential = false;
  /** World → the Fog's coordinates, and the eye there. */
  private readonly inverse = mat4.create();
  private ex = 0;
  private ey = 0;
  private ez = 0;
  /** The most a world length can grow into the Fog's coordinates. */
  private stretch = 1;

  /** This frame's fog: `node` (null for none) under the world matrix `world`, seen from the world point `eye`. */
  set(node: FogNode | null, world: mat4.ReadonlyMat4, eye: ArrayLike<number>): void {
    this.on = node !== null && node.visibilityRange > 0 && mat4.invert(this.inverse, world) !== null;
    if (!this.on) return;
    this.color.set(node!.color);
    this.range = node!.visibilityRange;
    this.exponential = node!.fogType === 'EXPONENTIAL';
    const m = this.inverse;
    this.ex = m[0]! * eye[0]! + m[4]! * eye[1]! + m[8]! * eye[2]! + m[12]!;
    this.ey = m[1]! * eye[0]! + m[5]! * eye[1]! + m[9]! * eye[2]! + m[13]!;
    this.ez = m[2]! * eye[0]! + m[6]! * eye[1]! + m[10]! * eye[2]! + m[14]!;
    this.stretch = mat4.maxScale(m);
  }

  /** The viewer's distance from the world point (x, y, z), in the Fog's coordinates. */
  private distance(x: number, y: number, z: number): number {
    const m = this.inverse;
    const lx = m[0]! * x + m[4]! * y + m[8]! * z + m[12]!;
    const ly = m[1]! * x + m[5]! * y + m[9]! * z + m[13]!;
    const lz = m[2]! * x + m[6]! * y + m[10]! * z + m[14]!;
    return Math.hypot(lx - this.ex, ly - this.ey, lz - this.ez);
  }

  /** f0 at the world point (x, y, z): 1 is no fog, 0 all fog. */
  factor(x: number, y: number, z: number): number {
    const d = this.distance(x, y, z), v = this.range;
    if (!(d < v)) return 0;
    return this.exponential ? Math.exp(-d / (v - d)) : (v - d) / v;
  }

  /** The colour r g b at out[o…] of the world point (x, y, z), blended with the fog. */
  apply(out: Float64Array, o: number, x: number, y: number, z: number): void {
    const f = this.factor(x, y, z), c = this.color;
    out[o] = c[0]! * (1 - f) + f * out[o]!;
    out[o + 1] = c[1]! * (1 - f) + f * out[o + 1]!;
    out[o + 2] = c[2]! * (1 - f) + f * out[o + 2]!;
  }

  /** The world sphere (x, y, z, r) lies wholly beyond visibilityRange: it is all fog. */
  beyond(x: number, y: number, z: number, r: number): boolean {
    return this.on && this.distance(x, y, z) - r * this.stretch >= this.range;
  }
}
