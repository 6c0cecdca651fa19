/**
 * The X3D lighting equation (ISO/IEC 19775-1 v3.3, 17.2.2.4) for
 * directional lights (the headlight among them), point lights and spot
 * lights:
 *
 *   I = OE + Σᵢ onᵢ · attᵢ · spotᵢ · ILᵢ · (ambientᵢ + diffuseᵢ + specularᵢ)
 *   ambientᵢ  = Iaᵢ · OD · Ia
 *   diffuseᵢ  = Iᵢ · OD · max(N·L, 0)
 *   specularᵢ = Iᵢ · OS · max(N·(L+V)/|L+V|, 0)^(shininess·128)
 *
 * V is the unit vector from the point to the viewer and L the unit vector
 * towards the light: −direction for a DirectionalLight (att = spot = 1),
 * towards `location` for a PointLight or SpotLight, whose
 *
 *   attᵢ  = 1 / max(a₁ + a₂·d + a₃·d², 1)      d: distance point–light
 *   onᵢ   = 0 beyond `radius` (ambient included)
 *
 * and, for a SpotLight only, with spotAngle = arccos(−L · spotDirection):
 *
 *   spotᵢ = 0                                   spotAngle ≥ cutOffAngle
 *         = 1                                   spotAngle ≤ beamWidth
 *         = (spotAngle − cutOffAngle) / (beamWidth − cutOffAngle)   between
 *
 * which is the v3.3 text: linear in the angle between the two cones (the
 * beam is a hard-edged cone when beamWidth ≥ cutOffAngle, the default).
 *
 * A Color node's values replace OD where given (the renderer passes them
 * per vertex); geometry without a Material is unlit and shows those values,
 * or its emissive white without them (12.4.4, 11.4.2, 17.2.2.3).
 *
 * `shadeInto` writes clamped linear r g b in [0, 1], for renderers that
 * interpolate between vertices; `shade` packs the same as 0xRRGGBB.
 * Neither allocates.
 */

import type { ResolvedMaterial } from '../scene/appearance.js';
import type { LightInstance } from '../scene/lights.js';

/** Light types of a LightSet slot. */
export const DIRECTIONAL = 0;
export const POINT = 1;
export const SPOT = 2;
export type LightType = typeof DIRECTIONAL | typeof POINT | typeof SPOT;

const HALF_PI = Math.PI / 2;

/**
 * One light's fields as the lighting equation reads them (ISO/IEC 19775-1,
 * 17.2.2): an X3D light node has them all; attenuation for point and spot
 * lights, the angles for spot lights.
 */
export interface LightFields {
  readonly color: ArrayLike<number>;
  readonly intensity: number;
  readonly ambientIntensity: number;
  readonly on: boolean;
  readonly attenuation?: ArrayLike<number>;
  readonly beamWidth?: number;
  readonly cutOffAngle?: number;
}

const HEADLIGHT: LightFields = { color: [1, 1, 1], intensity: 1, ambientIntensity: 0, on: true };

/**
 * The lights of one frame, world space, in flat arrays. Slot 0 is the
 * headlight; scene light j (SceneState.lights[j]) is slot j + 1. The arrays
 * grow (by doubling) and are reused frame after frame.
 */
export class LightSet {
  count = 0;
  /** DIRECTIONAL, POINT or SPOT, 1 per light. */
  type = new Uint8Array(8);
  /** Directional lights: unit vector towards the light (L), 3 per light. */
  toLight = new Float64Array(24);
  /** Point and spot lights: world location, 3 per light. */
  location = new Float64Array(24);
  /** Spot lights: unit direction the light travels, 3 per light. */
  direction = new Float64Array(24);
  /** Point and spot lights: a₁ a₂ a₃, 3 per light. */
  attenuation = new Float64Array(24);
  /** Point and spot lights: farthest distance reached. */
  radius = new Float64Array(8);
  /** Spot lights: the cone angles in radians and their cosines. */
  beamWidth = new Float64Array(8);
  cutOffAngle = new Float64Array(8);
  cosBeamWidth = new Float64Array(8);
  cosCutOffAngle = new Float64Array(8);
  color = new Float64Array(24);
  intensity = new Float64Array(8);
  ambient = new Float64Array(8);
  on = new Uint8Array(8);

  reset(): void {
    this.count = 0;
  }

  /**
   * This frame's lights: slot 0 the headlight, a white directional light
   * along the view `forward` (ISO/IEC 19775-1, 23.4.4 NavigationInfo), then
   * the scene's lights in world space.
   */
  forFrame(forward: ArrayLike<number>, scene: readonly LightInstance[]): void {
    this.reset();
    this.add(forward, HEADLIGHT);
    for (const l of scene) {
      // a light behind a closed Switch choice or an invisible group is off (its slot stays: slot j + 1 is scene light j)
      const n = l.open ? l.node : { ...l.node, on: false };
      switch (n.nodeType) {
        case 'DirectionalLight': this.add(l.direction, n); break;
        case 'PointLight': this.addPoint(l.location, n, l.radius); break;
        case 'SpotLight': this.addSpot(l.location, l.direction, n, l.radius); break;
      }
    }
  }

  /** Adds a directional light travelling along `along`. */
  add(along: ArrayLike<number>, f: LightFields): void {
    const i = this.common(DIRECTIONAL, f);
    const dx = along[0]!, dy = along[1]!, dz = along[2]!;
    const len = Math.hypot(dx, dy, dz) || 1;
    this.toLight[i * 3] = -dx / len;
    this.toLight[i * 3 + 1] = -dy / len;
    this.toLight[i * 3 + 2] = -dz / len;
  }

  /** Adds a point light at `at`, reaching `radius`. */
  addPoint(at: ArrayLike<number>, f: LightFields, radius: number): void {
    const i = this.common(POINT, f);
    this.positional(i, at, f.attenuation!, radius);
  }

  /** Adds a spot light at `at` pointing along `along`; its angles in radians. */
  addSpot(at: ArrayLike<number>, along: ArrayLike<number>, f: LightFields, radius: number): void {
    const i = this.common(SPOT, f);
    this.positional(i, at, f.attenuation!, radius);
    const dx = along[0]!, dy = along[1]!, dz = along[2]!;
    const len = Math.hypot(dx, dy, dz) || 1;
    this.direction[i * 3] = dx / len;
    this.direction[i * 3 + 1] = dy / len;
    this.direction[i * 3 + 2] = dz / len;
    const bw = Math.min(f.beamWidth!, HALF_PI), co = Math.min(f.cutOffAngle!, HALF_PI);
    this.beamWidth[i] = bw;
    this.cutOffAngle[i] = co;
    this.cosBeamWidth[i] = Math.cos(bw);
    this.cosCutOffAngle[i] = Math.cos(co);
  }

  private common(type: LightType, f: LightFields): number {
    const i = this.count++;
    if (i >= this.intensity.length) this.growTo(i * 2);
    this.type[i] = type;
    this.color[i * 3] = f.color[0]!;
    this.color[i * 3 + 1] = f.color[1]!;
    this.color[i * 3 + 2] = f.color[2]!;
    this.intensity[i] = f.intensity;
    this.ambient[i] = f.ambientIntensity;
    this.on[i] = f.on ? 1 : 0;
    return i;
  }

  private positional(i: number, at: ArrayLike<number>, attenuation: ArrayLike<number>, radius: number): void {
    this.location[i * 3] = at[0]!;
    this.location[i * 3 + 1] = at[1]!;
    this.location[i * 3 + 2] = at[2]!;
    this.attenuation[i * 3] = attenuation[0]!;
    this.attenuation[i * 3 + 1] = attenuation[1]!;
    this.attenuation[i * 3 + 2] = attenuation[2]!;
    this.radius[i] = radius;
  }

  private growTo(n: number): void {
    const f = (a: Float64Array, k: number): Float64Array<ArrayBuffer> => { const b = new Float64Array(n * k); b.set(a); return b; };
    const u = (a: Uint8Array): Uint8Array<ArrayBuffer> => { const b = new Uint8Array(n); b.set(a); return b; };
    this.type = u(this.type);
    this.toLight = f(this.toLight, 3);
    this.location = f(this.location, 3);
    this.direction = f(this.direction, 3);
    this.attenuation = f(this.attenuation, 3);
    this.radius = f(this.radius, 1);
    this.beamWidth = f(this.beamWidth, 1);
    this.cutOffAngle = f(this.cutOffAngle, 1);
    this.cosBeamWidth = f(this.cosBeamWidth, 1);
    this.cosCutOffAngle = f(this.cosCutOffAngle, 1);
    this.color = f(this.color, 3);
    this.intensity = f(this.intensity, 1);
    this.ambient = f(this.ambient, 1);
    this.on = u(this.on);
  }
}

/**
 * The spot factor of 17.2.2.4 for cosA = −L·spotDirection. The cosines
 * decide the two plain cases without an arccos; only points in the band
 * between the cones pay for one.
 */
function spotFactor(lights: LightSet, i: number, cosA: number): number {
  if (cosA <= lights.cosCutOffAngle[i]!) return 0;
  if (cosA >= lights.cosBeamWidth[i]!) return 1;
  const co = lights.cutOffAngle[i]!, bw = lights.beamWidth[i]!;
  const angle = Math.acos(cosA > 1 ? 1 : cosA);
  if (angle >= co) return 0;
  if (angle <= bw) return 1;
  return (angle - co) / (bw - co);
}

const clamp01 = (c: number): number => (c <= 0 ? 0 : c >= 1 ? 1 : c);

/**
 * Colour of a surface point with unit normal (nx, ny, nz) at (px, py, pz),
 * all world space, lit by the headlight (when `headlight`) and the scene
 * lights numbered in `slots` (slot k + 1 for scene light k), written as
 * clamped linear r g b to out[o], out[o + 1], out[o + 2]. When `color` is
 * given, color[colorAt … colorAt + 2] is the point's Color node value: it
 * replaces the diffuse colour of a lit material, and is the output of an
 * unlit one.
 */
export function shadeInto(
  out: Float64Array, o: number,
  m: ResolvedMaterial, nx: number, ny: number, nz: number, px: number, py: number, pz: number,
  eye: Float64Array, lights: LightSet, headlight: boolean, slots: readonly number[],
  color: Float64Array | null, colorAt: number,
): void {
  if (!m.lit) {
    const c = color ?? m.emissive, k = color ? colorAt : 0;
    out[o] = clamp01(c[k]!);
    out[o + 1] = clamp01(c[k + 1]!);
    out[o + 2] = clamp01(c[k + 2]!);
    return;
  }
  let r = m.emissive[0]!, g = m.emissive[1]!, b = m.emissive[2]!;
  let vx = eye[0]! - px, vy = eye[1]! - py, vz = eye[2]! - pz;
  const vl = Math.hypot(vx, vy, vz) || 1;
  vx /= vl; vy /= vl; vz /= vl;
  const od = color ?? m.diffuse, d0 = color ? colorAt : 0;
  const odr = od[d0]!, odg = od[d0 + 1]!, odb = od[d0 + 2]!;
  const os = m.specular;
  const exponent = m.shininess * 128;
  const hasSpecular = os[0]! > 0 || os[1]! > 0 || os[2]! > 0;
  const n = slots.length + 1;
  for (let k = headlight ? 0 : 1; k < n; k++) {
    const i = k === 0 ? 0 : slots[k - 1]! + 1;
    if (lights.on[i] === 0) continue;
    let lx: number, ly: number, lz: number;
    let factor = 1; // attᵢ · spotᵢ
    const type = lights.type[i]!;
    if (type === DIRECTIONAL) {
      lx = lights.toLight[i * 3]!; ly = lights.toLight[i * 3 + 1]!; lz = lights.toLight[i * 3 + 2]!;
    } else {
      lx = lights.location[i * 3]! - px; ly = lights.location[i * 3 + 1]! - py; lz = lights.location[i * 3 + 2]! - pz;
      const d = Math.hypot(lx, ly, lz);
      if (d > lights.radius[i]!) continue; // out of reach: no ambient either
      if (d > 0) {
        lx /= d; ly /= d; lz /= d;
      } else {
        lx = nx; ly = ny; lz = nz; // a point at the light itself faces it
      }
      const a1 = lights.attenuation[i * 3]!, a2 = lights.attenuation[i * 3 + 1]!, a3 = lights.attenuation[i * 3 + 2]!;
      const q = a1 + a2 * d + a3 * d * d;
      factor = q > 1 ? 1 / q : 1;
      if (type === SPOT && d > 0) {
        const cosA = -(lx * lights.direction[i * 3]! + ly * lights.direction[i * 3 + 1]! + lz * lights.direction[i * 3 + 2]!);
        factor *= spotFactor(lights, i, cosA);
        if (factor === 0) continue;
      }
    }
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
    // factor is exactly 1 for directional lights, so their sums are unchanged bit for bit
    const cr = lights.color[i * 3]! * factor, cg = lights.color[i * 3 + 1]! * factor, cb = lights.color[i * 3 + 2]! * factor;
    r += cr * ((amb + dif) * odr + spec * os[0]!);
    g += cg * ((amb + dif) * odg + spec * os[1]!);
    b += cb * ((amb + dif) * odb + spec * os[2]!);
  }
  out[o] = clamp01(r);
  out[o + 1] = clamp01(g);
  out[o + 2] = clamp01(b);
}

const _rgb = new Float64Array(3);
const to255 = (c: number): number => (c >= 1 ? 255 : Math.round(c * 255));

/**
 * `shadeInto` packed as 0xRRGGBB (material colours only, no Color node),
 * for flat-shaded faces.
 */
export function shade(
  m: ResolvedMaterial, nx: number, ny: number, nz: number, px: number, py: number, pz: number,
  eye: Float64Array, lights: LightSet, headlight: boolean, slots: readonly number[],
): number {
  shadeInto(_rgb, 0, m, nx, ny, nz, px, py, pz, eye, lights, headlight, slots, null, 0);
  return (to255(_rgb[0]!) << 16) | (to255(_rgb[1]!) << 8) | to255(_rgb[2]!);
}
