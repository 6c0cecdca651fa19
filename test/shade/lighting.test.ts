import { describe, expect, it } from 'vitest';
import type { ResolvedMaterial } from '../../src/scene/state.js';
import { LightSet, shade } from '../../src/shade/lighting.js';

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

function lights(...add: Parameters<LightSet['add']>[]): LightSet {
  const l = new LightSet();
  l.add(0, 0, -1, 1, 1, 1, 1, 0, true); // headlight, slot 0
  for (const a of add) l.add(...a);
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
