/**
 * The X3D lighting equation (ISO/IEC 19775-1 17.2.2.4) for directional
 * lights, the headlight among them:
 *
 *   I = OE + Σᵢ onᵢ · ILᵢ · (ambientᵢ + diffuseᵢ + specularᵢ)
 *   ambientᵢ  = Iaᵢ · OD · Ia
 *   diffuseᵢ  = Iᵢ · OD · max(N·L, 0)
 *   specularᵢ = Iᵢ · OS · max(N·(L+V)/|L+V|, 0)^(shininess·128)
 *
 * with L = −direction (a directional light has no attenuation or spot
 * factor), V the unit vector from the point to the viewer. Colours are
 * clamped to [0, 1] and packed as 0xRRGGBB.
 */

import type { ResolvedMaterial } from '../scene/state.js';

/**
 * The lights of one frame, world space, in flat arrays. Slot 0 is the
 * headlight; scene light j (SceneState.lights[j]) is slot j + 1.
 */
export class LightSet {
  count = 0;
  /** Unit vector towards the light (L), 3 per light. */
  toLight = new Float64Array(24);
  color = new Float64Array(24);
  intensity = new Float64Array(8);
  ambient = new Float64Array(8);
  on = new Uint8Array(8);

  reset(): void {
    this.count = 0;
  }

  add(dx: number, dy: number, dz: number, r: number, g: number, b: number,
    intensity: number, ambient: number, on: boolean): void {
    const i = this.count++;
    if (i >= this.intensity.length) this.growTo(i * 2);
    const len = Math.hypot(dx, dy, dz) || 1;
    this.toLight[i * 3] = -dx / len;
    this.toLight[i * 3 + 1] = -dy / len;
    this.toLight[i * 3 + 2] = -dz / len;
    this.color[i * 3] = r;
    this.color[i * 3 + 1] = g;
    this.color[i * 3 + 2] = b;
    this.intensity[i] = intensity;
    this.ambient[i] = ambient;
    this.on[i] = on ? 1 : 0;
  }

  private growTo(n: number): void {
    const f = (a: Float64Array, k: number): Float64Array<ArrayBuffer> => { const b = new Float64Array(n * k); b.set(a); return b; };
    this.toLight = f(this.toLight, 3);
    this.color = f(this.color, 3);
    this.intensity = f(this.intensity, 1);
    this.ambient = f(this.ambient, 1);
    const on = new Uint8Array(n);
    on.set(this.on);
    this.on = on;
  }
}

const clamp255 = (c: number): number => (c <= 0 ? 0 : c >= 1 ? 255 : Math.round(c * 255));

/**
 * Colour of a surface point with unit normal (nx, ny, nz) at (px, py, pz),
 * all world space, lit by the headlight (when `headlight`) and the scene
 * lights numbered in `slots`.
 */
export function shade(
  m: ResolvedMaterial, nx: number, ny: number, nz: number, px: number, py: number, pz: number,
  eye: Float64Array, lights: LightSet, headlight: boolean, slots: readonly number[],
): number {
  let r = m.emissive[0]!, g = m.emissive[1]!, b = m.emissive[2]!;
  if (m.lit) {
    let vx = eye[0]! - px, vy = eye[1]! - py, vz = eye[2]! - pz;
    const vl = Math.hypot(vx, vy, vz) || 1;
    vx /= vl; vy /= vl; vz /= vl;
    const od = m.diffuse, os = m.specular;
    const exponent = m.shininess * 128;
    const hasSpecular = os[0]! > 0 || os[1]! > 0 || os[2]! > 0;
    const n = slots.length + 1;
    for (let k = headlight ? 0 : 1; k < n; k++) {
      const i = k === 0 ? 0 : slots[k - 1]! + 1;
      if (lights.on[i] === 0) continue;
      const lx = lights.toLight[i * 3]!, ly = lights.toLight[i * 3 + 1]!, lz = lights.toLight[i * 3 + 2]!;
      const I = lights.intensity[i]!;
      const amb = lights.ambient[i]! * m.ambientIntensity;
      const ndl = nx * lx + ny * ly + nz * lz;
      const dif = ndl > 0 ? I * ndl : 0;
      let spec = 0;
      if (hasSpecular) {
        let hx = lx + vx, hy = ly + vy, hz = lz + vz;
        const hl = Math.hypot(hx, hy, hz);
        if (hl > 0) {
          hx /= hl; hy /= hl; hz /= hl;
          const ndh = nx * hx + ny * hy + nz * hz;
          spec = ndh > 0 ? I * Math.pow(ndh, exponent) : 0;
        }
      }
      const cr = lights.color[i * 3]!, cg = lights.color[i * 3 + 1]!, cb = lights.color[i * 3 + 2]!;
      r += cr * ((amb + dif) * od[0]! + spec * os[0]!);
      g += cg * ((amb + dif) * od[1]! + spec * os[1]!);
      b += cb * ((amb + dif) * od[2]! + spec * os[2]!);
    }
  }
  return (clamp255(r) << 16) | (clamp255(g) << 8) | clamp255(b);
}
