import { describe, expect, it } from 'vitest';
import type { ResolvedMaterial } from '../../src/scene/appearance.js';
import { DIRECTIONAL, LightSet, POINT, SPOT, shade, shadeInto } from '../../src/shade/lighting.js';

function material(over: Partial<ResolvedMaterial> = {}): ResolvedMaterial {
  return {
    lit: true,
    diffuse: new Float64Array([0.8, 0.8, 0.8]),
    emissive: new Float64Array(3),
    specular: new Float64Array(3),
    ambientIntensity: 0.2,
    shininess: 0.2,
    transparency: 0,
    ...over,
  };
}

const unpack = (c: number): number[] => [(c >> 16) & 255, (c >> 8) & 255, c & 255];
const eye = new Float64Array([0, 0, 10]);

/** Directional lights, each given as dx dy dz r g b intensity ambientIntensity on. */
type Directional = [number, number, number, number, number, number, number, number, boolean];
const WHITE = { color: [1, 1, 1], intensity: 1, ambientIntensity: 0, on: true };

function lights(...add: Directional[]): LightSet {
  const l = new LightSet();
  l.add([0, 0, -1], WHITE); // headlight, slot 0
  for (const [dx, dy, dz, r, g, b, intensity, ambientIntensity, on] of add) l.add([dx, dy, dz], { color: [r, g, b], intensity, ambientIntensity, on });
  return l;
}

describe('the X3D lighting equation (17.2.2.4)', () => {
  it('gives 0.8·max(N·L, 0) for the default material under the headlight', () => {
    const l = lights();
    expect(unpack(shade(material(), 0, 0, 1, 0, 0, 0, eye, l, true, []))).toEqual([204, 204, 204]);
    // 60° away from the light: 0.8·cos 60° = 0.4 → 102
    const n = [Math.sin(Math.PI / 3), 0, Math.cos(Math.PI / 3)] as const;
    expect(unpack(shade(material(), n[0], n[1], n[2], 0, 0, 0, eye, l, true, []))).toEqual([102, 102, 102]);
    // facing away: nothing
    expect(unpack(shade(material(), 0, 0, -1, 0, 0, 0, eye, l, true, []))).toEqual([0, 0, 0]);
  });

  it('adds ambient = Iaᵢ·OD·Ia even where the light does not reach', () => {
    // a light with ambientIntensity 0.5 behind the surface: 0.5 · 0.8 · 0.2 = 0.08 → 20
    const l = lights([0, 0, 1, 1, 1, 1, 1, 0.5, true]);
    expect(unpack(shade(material(), 0, 0, 1, 0, 0, 0, eye, l, false, [0]))).toEqual([20, 20, 20]);
  });

  it('colours the light by ILᵢ and skips lights that are off or out of scope', () => {
    const l = lights([0, 0, -1, 0, 1, 0, 0.5, 0, true], [0, 0, -1, 1, 0, 0, 1, 0, false]);
    expect(unpack(shade(material(), 0, 0, 1, 0, 0, 0, eye, l, false, [0, 1]))).toEqual([0, 102, 0]);
    expect(unpack(shade(material(), 0, 0, 1, 0, 0, 0, eye, l, false, []))).toEqual([0, 0, 0]);
  });

  it('uses the half vector between L and V for the specular term, with exponent shininess·128', () => {
    // light from +x (L = (1,0,0)), viewer along +z from the point: H = (1,0,1)/√2;
    // normal along H: N·H = 1 → full specular; diffuse = 0.8·cos 45°
    const l = lights([-1, 0, 0, 1, 1, 1, 1, 0, true]);
    const m = material({ specular: new Float64Array([0.5, 0.5, 0.5]), diffuse: new Float64Array([0, 0, 0]) });
    const h = Math.SQRT1_2;
    expect(unpack(shade(m, h, 0, h, 0, 0, 0, eye, l, false, [0]))).toEqual([128, 128, 128]);
    // tilted 30° off H: (cos 30°)^(0.2·128) · 0.5
    const a = Math.PI / 4 + Math.PI / 6;
    const expected = Math.round(0.5 * Math.cos(Math.PI / 6) ** 25.6 * 255);
    expect(unpack(shade(m, Math.sin(a), 0, Math.cos(a), 0, 0, 0, eye, l, false, [0]))[0]).toBe(expected);
  });

  it('adds emissive colour and clamps at 1', () => {
    const m = material({ emissive: new Float64Array([0.5, 0, 1]) });
    expect(unpack(shade(m, 0, 0, 1, 0, 0, 0, eye, lights(), true, []))).toEqual([255, 204, 255]);
  });

  it('ignores lights for an unlit shape and shows its emissive colour', () => {
    const m = material({ lit: false, emissive: new Float64Array([1, 1, 1]) });
    expect(unpack(shade(m, 0, 0, -1, 0, 0, 0, eye, lights(), true, []))).toEqual([255, 255, 255]);
  });
});

/** Shades the point (px, 0, 0) with normal +z, no headlight, scene light slot 0. */
function at(l: LightSet, px = 0, m = material(), color: Float64Array | null = null, colorAt = 0): number[] {
  const out = new Float64Array(3);
  shadeInto(out, 0, m, 0, 0, 1, px, 0, 0, eye, l, false, [0], color, colorAt);
  return [...out];
}

function point(x: number, y: number, z: number, a: [number, number, number], radius = 100, ambient = 0): LightSet {
  const l = lights();
  l.addPoint([x, y, z], { color: [1, 1, 1], intensity: 1, ambientIntensity: ambient, on: true, attenuation: a }, radius);
  return l;
}

function spot(beamWidth: number, cutOffAngle: number, ambient = 0): LightSet {
  const l = lights();
  // 2 above the surface, pointing straight down at the origin
  l.addSpot([0, 0, 2], [0, 0, -1], { color: [1, 1, 1], intensity: 1, ambientIntensity: ambient, on: true, attenuation: [1, 0, 0], beamWidth, cutOffAngle }, 100);
  return l;
}

const close = (got: number[], want: number[]): void => {
  expect(got).toHaveLength(want.length);
  for (let i = 0; i < want.length; i++) expect(got[i]).toBeCloseTo(want[i]!, 12);
};

describe('point lights (17.4.3): att = 1 / max(a₁ + a₂·d + a₃·d², 1)', () => {
  it('attenuates by a constant, the distance or its square', () => {
    // light 2 straight above the point: N·L = 1, d = 2
    close(at(point(0, 0, 2, [1, 0, 0])), [0.8, 0.8, 0.8]);
    close(at(point(0, 0, 2, [0, 1, 0])), [0.4, 0.4, 0.4]);
    close(at(point(0, 0, 2, [0, 0, 1])), [0.2, 0.2, 0.2]);
    // the divisor never drops below 1: 0.25·2 = 0.5 → att 1
    close(at(point(0, 0, 2, [0, 0.25, 0])), [0.8, 0.8, 0.8]);
  });

  it('takes L towards the light’s location', () => {
    // light at (2, 0, 2): d = 2√2, N·L = cos 45°, att = 1/d → 0.8 · (√2/2) / (2√2) = 0.2
    close(at(point(2, 0, 2, [0, 1, 0])), [0.2, 0.2, 0.2]);
    // the same light seen from (4, 0, 0): symmetric, the same value
    close(at(point(2, 0, 2, [0, 1, 0]), 4), [0.2, 0.2, 0.2]);
  });

  it('contributes nothing beyond its radius, not even ambient', () => {
    close(at(point(0, 0, 2, [1, 0, 0], 1.5, 1)), [0, 0, 0]);
    // exactly at the radius it still reaches: ambient 1·0.8·0.2 + diffuse 0.8
    close(at(point(0, 0, 2, [1, 0, 0], 2, 1)), [0.96, 0.96, 0.96]);
  });
});

describe('spot lights (17.4.4): the spot factor of v3.3 17.2.2.4', () => {
  // the point (2·tan a, 0, 0) sees the light at spotAngle a, with N·L = cos a
  const xAt = (a: number): number => 2 * Math.tan(a);

  it('is 1 inside beamWidth', () => {
    close(at(spot(0.2, 0.6), 0), [0.8, 0.8, 0.8]);
    const v = 0.8 * Math.cos(0.15);
    close(at(spot(0.2, 0.6), xAt(0.15)), [v, v, v]);
  });

  it('falls linearly in the angle between beamWidth and cutOffAngle', () => {
    // (0.4 − 0.6) / (0.2 − 0.6) = 0.5
    const v = 0.8 * Math.cos(0.4) * 0.5;
    close(at(spot(0.2, 0.6), xAt(0.4)), [v, v, v]);
    // (0.5 − 0.6) / (0.2 − 0.6) = 0.25
    const w = 0.8 * Math.cos(0.5) * 0.25;
    close(at(spot(0.2, 0.6), xAt(0.5)), [w, w, w]);
  });

  it('is 0 outside cutOffAngle, ambient included', () => {
    close(at(spot(0.2, 0.6, 1), xAt(0.65)), [0, 0, 0]);
  });

  it('is a hard-edged cone with the defaults (beamWidth π/2 > cutOffAngle π/4)', () => {
    const v = 0.8 * Math.cos(0.75);
    close(at(spot(1.570796, 0.785398), xAt(0.75)), [v, v, v]);
    close(at(spot(1.570796, 0.785398), xAt(0.8)), [0, 0, 0]);
  });
});

describe('Color node values (11.4.2, 12.4.4)', () => {
  const colors = new Float64Array([9, 9, 9, 0.1, 0.5, 1]);

  it('replace the diffuse colour of a lit material', () => {
    // under a white light straight above: ambient 0.5·0.2·C + diffuse C = 1.1·C, clamped at 1
    const l = point(0, 0, 2, [1, 0, 0], 100, 0.5);
    close(at(l, 0, material(), colors, 3), [0.11, 0.55, 1]);
    // emissive is still added
    close(at(l, 0, material({ emissive: new Float64Array([0.2, 0, 0]) }), colors, 3), [0.31, 0.55, 1]);
  });

  it('are the colour of unlit geometry, whatever the lights', () => {
    const unlit = material({ lit: false, emissive: new Float64Array([1, 1, 1]) });
    close(at(spot(0.2, 0.6), 100, unlit, colors, 3), [0.1, 0.5, 1]);
    close(at(spot(0.2, 0.6), 100, unlit), [1, 1, 1]);
  });

  it('shade packs the same colour shadeInto writes', () => {
    const l = point(2, 0, 2, [0, 1, 0]);
    const c = shade(material(), 0, 0, 1, 0, 0, 0, eye, l, false, [0]);
    expect(unpack(c)).toEqual(at(l, 0).map((v) => Math.round(v * 255)));
  });
});

describe('LightSet', () => {
  it('grows past its first capacity and keeps every slot’s type and values', () => {
    const l = new LightSet();
    for (let i = 0; i < 20; i++) {
      if (i % 3 === 0) l.add([0, 0, -1], WHITE);
      else if (i % 3 === 1) l.addPoint([i, 0, 0], { ...WHITE, attenuation: [1, 0, 0] }, i);
      else l.addSpot([0, i, 0], [0, -2, 0], { ...WHITE, attenuation: [1, 0, 0], beamWidth: 0.1, cutOffAngle: 0.2 }, i);
    }
    expect(l.count).toBe(20);
    expect([...l.type.subarray(0, 6)]).toEqual([DIRECTIONAL, POINT, SPOT, DIRECTIONAL, POINT, SPOT]);
    expect(l.location[19 * 3]).toBe(19);
    expect(l.radius[19]).toBe(19);
    expect([...l.direction.subarray(17 * 3, 18 * 3)]).toEqual([0, -1, 0]);
    expect(l.cutOffAngle[17]).toBe(0.2);
    expect([...l.toLight.subarray(18 * 3, 19 * 3)].map((v) => v + 0)).toEqual([0, 0, 1]);
  });
});
