// Billboard (ISO/IEC 19775-1, 23.4.1): the turn against hand-computed
// rotations, shapes facing the camera from every side, and their place in
// the exact order against the z-buffer reference while they turn.
import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/math/mat4.js';
import { View } from '../../src/pipeline/view.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { billboardTurn } from '../../src/scene/billboard.js';
import type { Camera } from '../../src/scene/camera.js';
import { SceneState } from '../../src/scene/state.js';
import { orbit } from '../../src/ui/navigate.js';
import { parseXml, x3d } from '../helpers/parse.js';
import { frameIds, idDifference, zbufferIds } from '../reference/zbuffer.mjs';

/** Renders the camera's frame and compares it with the z-buffer reference: pixels covered, and showing the wrong object. */
function againstZBuffer(state: SceneState, r: Renderer, camera: Camera, w: number, h: number): { covered: number; wrong: number } {
  r.render(camera, w, h);
  const view = new View();
  view.setup(camera, w, h);
  return idDifference(zbufferIds(state, r, view), frameIds(r.frame), w, h);
}

/** Where the turn sends the vector v. */
const apply = (m: Float64Array, v: number[]): number[] => [0, 1, 2].map((r) => m[r]! * v[0]! + m[4 + r]! * v[1]! + m[8 + r]! * v[2]!);

describe('Billboard', () => {
  it('turns about its axis so that Z lies in the plane of the axis and the viewer', () => {
    const m = mat4.create();
    expect(billboardTurn(m, [0, 1, 0], [10, 3, 0], [0, 1, 0])).toBe(true);
    expect(apply(m, [0, 0, 1]).map((v) => +v.toFixed(12))).toEqual([1, 0, 0]);
    expect(apply(m, [0, 1, 0]).map((v) => +v.toFixed(12))).toEqual([0, 1, 0]); // the axis stays
    billboardTurn(m, [0, 1, 0], [0, -5, -10], [0, 1, 0]);
    expect(apply(m, [0, 0, 1]).map((v) => +v.toFixed(12))).toEqual([0, 0, -1]);
    // a tilted axis: Z ends in the plane of the axis and the viewer, on the viewer's side
    const axis = [1, 1, 0].map((v) => v / Math.SQRT2), eye = [0, 0, 7];
    billboardTurn(m, axis, eye, [0, 1, 0]);
    const z = apply(m, [0, 0, 1]);
    const normal = [axis[1]! * eye[2]! - axis[2]! * eye[1]!, axis[2]! * eye[0]! - axis[0]! * eye[2]!, axis[0]! * eye[1]! - axis[1]! * eye[0]!];
    expect(z[0]! * normal[0]! + z[1]! * normal[1]! + z[2]! * normal[2]!).toBeCloseTo(0, 12);
    expect(z[2]!).toBeGreaterThan(0);
    // the viewer on the axis: undefined, the turn is kept
    const before = m.slice();
    expect(billboardTurn(m, [0, 1, 0], [0, 9, 0], [0, 1, 0])).toBe(false);
    expect(m).toEqual(before);
  });

  it('with axis 0 0 0 faces the viewer wholly, its Y along the viewer\'s up', () => {
    const m = mat4.create();
    billboardTurn(m, [0, 0, 0], [10, 0, 0], [0, 1, 0]);
    expect(apply(m, [0, 0, 1]).map((v) => +v.toFixed(12))).toEqual([1, 0, 0]);
    expect(apply(m, [0, 1, 0]).map((v) => +v.toFixed(12))).toEqual([0, 1, 0]);
    // looking down from above with the viewer's up along −Z
    billboardTurn(m, [0, 0, 0], [0, 10, 0], [0, 0, -1]);
    expect(apply(m, [0, 0, 1]).map((v) => +v.toFixed(12))).toEqual([0, 1, 0]);
    expect(apply(m, [0, 1, 0]).map((v) => +v.toFixed(12))).toEqual([0, 0, -1]);
    // a rolled viewer rolls the billboard with it
    billboardTurn(m, [0, 0, 0], [0, 0, 10], [1, 1, 0]);
    expect(apply(m, [0, 1, 0]).map((v) => +v.toFixed(12))).toEqual([Math.SQRT1_2, Math.SQRT1_2, 0].map((v) => +v.toFixed(12)));
  });

  it('faces the camera from every side, in its parent\'s coordinates, USEd in two places', () => {
    const text = x3d(`<Transform DEF="T" translation="3 0 0" rotation="0 0 1 0.3"><Billboard DEF="B"><Shape><Box size="2 1 0.1"/></Shape></Billboard></Transform>
      <Transform translation="-3 0 0"><Billboard USE="B"/></Transform>`);
    const state = new SceneState(parseXml(text));
    const r = new Renderer(state);
    const camera = cameraFor(state);
    for (let k = 0; k < 6; k++) {
      orbit(camera, new Float64Array(3), 1.1, k % 2 ? 0.4 : -0.3);
      r.render(camera, 64, 48);
      for (const s of state.shapes) {
        // the box's local Z (the Billboard's) in world space, and the way to the viewer, both across the axis (the parent's Y)
        const o = s.object, parent = state.worldOf(mat4.create(), s.parent >= 0 ? state.transformParents[s.parent]! : -1);
        const up = [parent[4]!, parent[5]!, parent[6]!];
        const upLen = Math.hypot(...up);
        const across = (v: number[]): number[] => {
          const d = (v[0]! * up[0]! + v[1]! * up[1]! + v[2]! * up[2]!) / upLen ** 2;
          const p = v.map((x, i) => x - d * up[i]!);
          const l = Math.hypot(...p);
          return p.map((x) => x / l);
        };
        const z = across([o[8]!, o[9]!, o[10]!]);
        const toEye = across([0, 1, 2].map((i) => camera.position[i]! - o[12 + i]!));
        expect(z[0]! * toEye[0]! + z[1]! * toEye[1]! + z[2]! * toEye[2]!).toBeCloseTo(1, 9);
      }
    }
  });

  it('takes its place in the exact order as it turns: the z-buffer agrees, and the static order is not rebuilt', () => {
    // signs among static boxes and spheres, one sign a mesh that is not convex, one planted through a box
    const sign = (x: number, z: number, inner: string): string => `<Transform translation="${x} 0 ${z}"><Billboard>${inner}</Billboard></Transform>`;
    const text = x3d(`
      <Shape><Box size="8 0.2 8"/></Shape>
      <Transform translation="1.5 0.6 1"><Shape><Sphere radius="0.5"/></Shape></Transform>
      <Transform translation="-1.5 0.7 -1"><Shape><Box size="0.8 1.2 0.8"/></Shape></Transform>
      ${sign(0, 0, '<Transform translation="0 1 0"><Shape><Box size="1.6 0.8 0.05"/></Shape></Transform><Transform translation="0 0.4 -0.1"><Shape><Cylinder radius="0.05" height="0.8"/></Shape></Transform>')}
      ${sign(-2, 2, '<Shape><IndexedFaceSet solid="false" coordIndex="0 1 2 3 4 5 -1"><Coordinate point="-0.6 0 0, 0.6 0 0, 0.6 0.3 0, -0.2 0.3 0, -0.2 1.2 0, -0.6 1.2 0"/></IndexedFaceSet></Shape>')}
      ${sign(2, -2, '<Transform translation="0 0.5 0"><Shape><Cone bottomRadius="0.4" height="1"/></Shape></Transform>')}
      ${sign(-1.5, -1, '<Transform translation="0 0.4 0.45"><Shape><Box size="1.2 0.6 0.05"/></Shape></Transform>')}`);
    const state = new SceneState(parseXml(text));
    const r = new Renderer(state, { seamOverlap: 0, tessellation: { segments: 16 } });
    const camera = cameraFor(state);
    camera.position.set([0, 3, 9]);
    let covered = 0, wrong = 0, rebuilds = 0, conflicts = 0;
    for (let k = 0; k < 16; k++) {
      orbit(camera, new Float64Array([0, 0.5, 0]), 0.39, k % 4 === 0 ? 0.15 : 0);
      const d = againstZBuffer(state, r, camera, 160, 120);
      if (k > 0) rebuilds += r.frame.stats.rebuilds;
      // the signs in view are drawn as moving shapes; one with no slot among the static order is clustered with that run of it, and counted
      expect(r.frame.stats.moving).toBeGreaterThan(0);
      conflicts += r.frame.stats.movingConflicts;
      covered += d.covered;
      wrong += d.wrong;
    }
    expect(covered).toBeGreaterThan(16 * 3000);
    expect(wrong / covered).toBeLessThanOrEqual(0.001);
    expect(rebuilds).toBe(0);
    // a sign between two static shapes that the static order puts the other way round (they do not overlap): rare
    expect(conflicts).toBeLessThanOrEqual(2);
  });

  it('orders moving shapes in different slots against each other', () => {
    // two signs at different depths; a static box far back that only the far sign overlaps puts them in different slots
    const text = x3d(`<Viewpoint position="0 0 0"/>
      <Transform translation="0 0 -10"><Billboard><Shape><Box size="2 2 0.2"/></Shape></Billboard></Transform>
      <Transform translation="4 0 -20"><Billboard><Shape><Box size="6 6 0.2"/></Shape></Billboard></Transform>
      <Transform translation="12 0 -40"><Shape><Box size="4 4 4"/></Shape></Transform>`);
    const state = new SceneState(parseXml(text));
    const r = new Renderer(state, { seamOverlap: 0 });
    const camera = cameraFor(state);
    let covered = 0, wrong = 0;
    for (const x of [0, 0.3, -0.3]) {
      camera.position.set([x, 0.2, 0]);
      const d = againstZBuffer(state, r, camera, 320, 240);
      covered += d.covered;
      wrong += d.wrong;
    }
    expect(covered).toBeGreaterThan(3 * 5000);
    expect(wrong / covered).toBeLessThanOrEqual(0.001);
  });
});
