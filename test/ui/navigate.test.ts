import { describe, expect, it } from 'vitest';
import * as quat from '../../src/math/quat.js';
import { Camera } from '../../src/scene/camera.js';
import { SceneState } from '../../src/scene/state.js';
import { cameraFor } from '../../src/render.js';
import {
  ease, fitDistance, fitSphere, fly, interpolate, lookAt, orbit, pan, standardView, turn, walk, zoom,
} from '../../src/ui/navigate.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { rng } from '../reference/random-scenes.mjs';

const v3 = (): Float64Array => new Float64Array(3);
const dot = (a: ArrayLike<number>, b: ArrayLike<number>): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
const dist = (a: ArrayLike<number>, b: ArrayLike<number>): number => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);

/** A camera somewhere, looking somewhere, with up along +Y. */
function randomCamera(rand: () => number): Camera {
  const c = new Camera();
  c.position.set([rand() * 20 - 10, rand() * 20 - 10, rand() * 20 - 10]);
  c.centerOfRotation.set([rand() * 4 - 2, rand() * 4 - 2, rand() * 4 - 2]);
  quat.lookRotation(c.orientation, c.centerOfRotation[0]! - c.position[0]!, c.centerOfRotation[1]! - c.position[1]!,
    c.centerOfRotation[2]! - c.position[2]!, 0, 1, 0);
  return c;
}

/** The camera's right axis is at right angles to worldUp: no roll. */
function roll(c: Camera): number {
  const right = v3();
  quat.rotateInto(right, 0, c.orientation, 1, 0, 0);
  return Math.abs(dot(right, c.worldUp));
}

describe('examining', () => {
  it('orbit keeps the distance to the centre and the centre in the middle of the view', () => {
    const rand = rng(7);
    for (let i = 0; i < 200; i++) {
      const c = randomCamera(rand);
      const d0 = dist(c.position, c.centerOfRotation);
      orbit(c, c.centerOfRotation, rand() * 6 - 3, rand() * 6 - 3);
      expect(dist(c.position, c.centerOfRotation)).toBeCloseTo(d0, 9);
      const f = v3();
      c.forward(f);
      const to = [c.centerOfRotation[0]! - c.position[0]!, c.centerOfRotation[1]! - c.position[1]!, c.centerOfRotation[2]! - c.position[2]!];
      expect(dot(f, to) / d0).toBeCloseTo(1, 9);
    }
  });

  it('pan moves camera and centre together across the view, without turning', () => {
    const c = randomCamera(rng(3));
    const q = [...c.orientation], p0 = [...c.position], c0 = [...c.centerOfRotation];
    pan(c, 2, -1);
    expect([...c.orientation]).toEqual(q);
    const moved = [c.position[0]! - p0[0]!, c.position[1]! - p0[1]!, c.position[2]! - p0[2]!];
    expect(Math.hypot(...moved)).toBeCloseTo(Math.sqrt(5), 9);
    expect(c.centerOfRotation[0]! - c0[0]!).toBeCloseTo(moved[0]!, 12);
    const f = v3();
    c.forward(f);
    expect(dot(f, moved)).toBeCloseTo(0, 9); // across, not into, the view
  });

  it('zoom scales the distance to the centre and ignores factors that are not positive and finite', () => {
    const c = randomCamera(rng(5));
    const d0 = dist(c.position, c.centerOfRotation);
    zoom(c, c.centerOfRotation, 0.5);
    expect(dist(c.position, c.centerOfRotation)).toBeCloseTo(d0 / 2, 9);
    const p = [...c.position];
    for (const bad of [0, -1, NaN, Infinity]) zoom(c, c.centerOfRotation, bad);
    expect([...c.position]).toEqual(p);
  });

  it('zoom from a camera standing on the centre moves along the view', () => {
    const c = new Camera();
    c.position.set([0, 0, 0]);
    zoom(c, c.centerOfRotation, 0.5);
    expect(c.position[2]).toBeCloseTo(-0.5, 12);
    expect(c.position.every(Number.isFinite)).toBe(true);
  });

  it('standard views sit at the same distance on their side, looking at the centre', () => {
    const c = randomCamera(rng(9));
    const d0 = dist(c.position, c.centerOfRotation);
    standardView(c, c.centerOfRotation, 'left');
    expect(dist(c.position, c.centerOfRotation)).toBeCloseTo(d0, 9);
    expect(c.position[0]! - c.centerOfRotation[0]!).toBeCloseTo(-d0, 9);
    const f = v3();
    c.forward(f);
    expect(f[0]).toBeCloseTo(1, 9);
  });
});

describe('travelling', () => {
  it('WALK keeps the height and the up vector, whatever turns and steps are taken', () => {
    const rand = rng(11);
    const c = new Camera();
    c.position.set([0, 1.6, 10]);
    const up = v3();
    for (let i = 0; i < 500; i++) {
      turn(c, rand() * 2 - 1, rand() * 0.4 - 0.2);
      walk(c, rand() * 4 - 2, rand() * 2 - 1);
      expect(c.position[1]).toBeCloseTo(1.6, 9);
      expect(roll(c)).toBeLessThan(1e-9);
      c.up(up);
      expect(up[1]).toBeGreaterThan(0); // never upside down
    }
  });

  it('WALK walks on the ground plane of a tilted world up, even looking steeply down', () => {
    const c = new Camera();
    const u = [0, Math.SQRT1_2, Math.SQRT1_2];
    c.worldUp.set(u);
    quat.lookRotation(c.orientation, 0, -1, 0.3, u[0]!, u[1]!, u[2]!);
    const h0 = dot(c.position, u);
    walk(c, 3, 1);
    expect(dot(c.position, u)).toBeCloseTo(h0, 9);
    expect(dist(c.position, [0, 0, 10])).toBeCloseTo(Math.sqrt(10), 9);
  });

  it('turning stops one degree short of straight up or down, and stays level', () => {
    const c = new Camera();
    const f = v3();
    turn(c, 0, 10);
    c.forward(f);
    expect(Math.acos(f[1]!)).toBeCloseTo(Math.PI / 180, 6);
    turn(c, 0.7, -10);
    c.forward(f);
    expect(Math.acos(-f[1]!)).toBeCloseTo(Math.PI / 180, 6);
    expect(roll(c)).toBeLessThan(1e-9);
  });

  it('turns from a view straight down (the top view) without a jump or a flip', () => {
    const c = new Camera();
    standardView(c, c.centerOfRotation, 'top');
    const upBefore = v3(), upAfter = v3();
    c.up(upBefore);
    turn(c, 0, 0);
    c.up(upAfter);
    expect(dot(upBefore, upAfter)).toBeGreaterThan(0.999);
    expect(roll(c)).toBeLessThan(1e-9);
  });

  it('FLY moves along the view direction itself', () => {
    const c = randomCamera(rng(13));
    const f = v3();
    c.forward(f);
    const p0 = [...c.position];
    fly(c, 2.5, 0);
    for (let i = 0; i < 3; i++) expect(c.position[i]! - p0[i]!).toBeCloseTo(f[i]! * 2.5, 12);
  });
});

describe('framing and transitions', () => {
  it('fit puts a sphere just inside the smaller side of the picture', () => {
    const c = new Camera();
    c.fieldOfView = 0.8;
    fitSphere(c, 1, 2, 3, 2);
    const d = dist(c.position, [1, 2, 3]);
    // the sphere's silhouette seen from d subtends asin(r/d) = half the field of view
    expect(Math.asin(2 / d)).toBeCloseTo(0.4, 9);
    expect(d).toBeCloseTo(fitDistance(c, 2), 12);
    expect([...c.centerOfRotation]).toEqual([1, 2, 3]);
  });

  it('LOOKAT turns to the object, level, and fills the view with it', () => {
    const c = new Camera();
    c.position.set([5, 3, 9]);
    lookAt(c, -2, 0, 1, 0.5);
    const f = v3();
    c.forward(f);
    const to = [-2 - c.position[0]!, 0 - c.position[1]!, 1 - c.position[2]!];
    expect(dot(f, to) / Math.hypot(...to)).toBeCloseTo(1, 9);
    expect(Math.hypot(...to)).toBeCloseTo(fitDistance(c, 0.5), 9);
    expect(roll(c)).toBeLessThan(1e-9);
  });

  it('interpolation starts and ends exactly at its cameras and stays a rotation between', () => {
    const rand = rng(17);
    const a = randomCamera(rand), b = randomCamera(rand), out = new Camera();
    b.fieldOfView = 1.2;
    interpolate(out, a, b, 0);
    expect(dist(out.position, a.position)).toBeLessThan(1e-12);
    interpolate(out, a, b, 1);
    expect(dist(out.position, b.position)).toBeLessThan(1e-12);
    const q4 = (p: Float64Array, q: Float64Array): number => p[0]! * q[0]! + p[1]! * q[1]! + p[2]! * q[2]! + p[3]! * q[3]!;
    expect(Math.abs(q4(out.orientation, b.orientation))).toBeCloseTo(1, 12); // the same rotation (q and −q are one)
    expect(out.fieldOfView).toBe(1.2);
    for (const t of [0.25, 0.5, 0.75]) {
      interpolate(out, a, b, t);
      expect(Math.hypot(...out.orientation)).toBeCloseTo(1, 12);
    }
  });

  it('goes round the centre, not through it, from the front view to the back one', () => {
    const a = new Camera(), b = new Camera(), out = new Camera();
    standardView(b, b.centerOfRotation, 'back');
    for (const t of [0.25, 0.5, 0.75]) {
      interpolate(out, a, b, t);
      expect(dist(out.position, out.centerOfRotation)).toBeCloseTo(10, 9);
      const f = v3();
      out.forward(f);
      // still looking at the centre all the way
      expect(-dot(f, out.position) / 10).toBeCloseTo(1, 9);
    }
  });

  it('moves in a straight line between two cameras looking the same way', () => {
    const a = new Camera(), b = new Camera(), out = new Camera();
    b.position.set([4, 2, 10]);
    b.centerOfRotation.set([4, 2, 0]);
    interpolate(out, a, b, 0.5);
    expect([...out.position]).toEqual([2, 1, 10]);
  });

  it('eases linearly or in and out, clamped to [0, 1]', () => {
    expect(ease(0.25, 'LINEAR')).toBe(0.25);
    expect(ease(0.25, 'ANIMATE')).toBeLessThan(0.25);
    expect(ease(0.5, 'ANIMATE')).toBe(0.5);
    expect(ease(-1, 'ANIMATE')).toBe(0);
    expect(ease(3, 'LINEAR')).toBe(1);
  });
});

describe('the up vector', () => {
  it('is the bound Viewpoint\'s parent +Y, so WALK stays level in a tilted world', () => {
    const state = new SceneState(parseX3D(`<X3D><Scene>
      <Transform rotation="1 0 0 0.5"><Viewpoint position="0 0 10"/></Transform>
      <Shape><Box/></Shape></Scene></X3D>`));
    const c = cameraFor(state);
    expect(c.worldUp[1]).toBeCloseTo(Math.cos(0.5), 12);
    expect(c.worldUp[2]).toBeCloseTo(Math.sin(0.5), 12);
    const h0 = dot(c.position, c.worldUp);
    walk(c, 4, -2);
    expect(dot(c.position, c.worldUp)).toBeCloseTo(h0, 9);
  });
});
