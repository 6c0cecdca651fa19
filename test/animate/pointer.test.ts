import { describe, expect, it } from 'vitest';
import { parseX3D } from '../../src/x3d/parse.js';
import { SceneState } from '../../src/scene/state.js';
import { PointerSensors, type Hit, type Ray } from '../../src/animate/pointer.js';
import type { EventNode } from '../../src/x3d/graph.js';
import type { FieldValue } from '../../src/x3d/fields.js';

/** A scene's state and pointer sensors, with every event they send kept as "DEF.field value". */
function sensed(body: string): { state: SceneState; p: PointerSensors; sent: string[]; events: [EventNode, string, FieldValue][] } {
  const state = new SceneState(parseX3D(`<X3D><Scene>${body}</Scene></X3D>`, { parser: 'xml' }));
  const sent: string[] = [], events: [EventNode, string, FieldValue][] = [];
  const round = (v: FieldValue): string => (Array.isArray(v) ? v.map((x) => (typeof x === 'number' ? Math.round(x * 1000) / 1000 : x)).join(' ') : String(v));
  const p = new PointerSensors({
    frameOf: (s, out) => state.worldOf(out, state.sensors.get(s)!.parent),
    send: (s, field, value) => { sent.push(`${s.DEF}.${field} ${round(value)}`); events.push([s, field, value]); },
    now: () => 42,
  });
  return { state, p, sent, events };
}
const ray = (ox: number, oy: number, oz: number, dx = 0, dy = 0, dz = -1): Ray => {
  const l = Math.hypot(dx, dy, dz);
  return { origin: [ox, oy, oz], direction: [dx / l, dy / l, dz / l] };
};
/** The hit of a ray straight down −z onto the plane z = z0 of shape i. */
const hitAt = (state: SceneState, i: number, x: number, y: number, z0: number): Hit => ({ shape: state.shapes[i]!, point: [x, y, z0], normal: [0, 0, 1], texCoord: [0.25, 0.75] });

describe('pointing device sensors (20.4)', () => {
  it('a shape is sensed by the innermost group\'s sensors only', () => {
    const { state } = sensed(`<Group><TouchSensor DEF='Outer'/><Shape><Box/></Shape>
      <Transform><TouchSensor DEF='Inner'/><PlaneSensor DEF='Drag'/><Shape><Sphere/></Shape></Transform></Group><Shape><Cone/></Shape>`);
    expect(state.shapes.map((s) => s.sensors.map((n) => n.DEF))).toEqual([['Outer'], ['Inner', 'Drag'], []]);
  });

  it('TouchSensor: isOver as the pointer comes and goes, the hit in its own coordinates, touchTime on a release over the shape', () => {
    const { state, p, sent } = sensed(`<Transform translation='1 0 0' scale='2 2 2'><TouchSensor DEF='T'/><Shape><Box/></Shape></Transform>`);
    const hit = hitAt(state, 0, 3, 1, 2);
    p.move(hit, ray(3, 1, 10));
    // world (3, 1, 2) in the Transform's coordinates: ((3 − 1)/2, 1/2, 2/2)
    expect(sent).toEqual(['T.isOver true', 'T.hitPoint_changed 1 0.5 1', 'T.hitNormal_changed 0 0 1', 'T.hitTexCoord_changed 0.25 0.75']);
    sent.length = 0;
    p.press(hit, ray(3, 1, 10));
    p.release(hit);
    expect(sent).toEqual(['T.isActive true', 'T.isActive false', 'T.touchTime 42']);
    sent.length = 0;
    p.press(hit, ray(3, 1, 10));
    p.release(null); // let go off the shape: no touchTime
    p.move(null, ray(9, 9, 10));
    expect(sent).toEqual(['T.isActive true', 'T.isActive false', 'T.isOver false']);
  });

  it('a disabled sensor neither senses nor takes the press', () => {
    const { state, p, sent } = sensed(`<TouchSensor DEF='T' enabled='false'/><Shape><Box/></Shape>`);
    expect(p.senses(hitAt(state, 0, 0, 0, 1))).toBe(false);
    p.move(hitAt(state, 0, 0, 0, 1), ray(0, 0, 10));
    expect(sent).toEqual([]);
  });

  it('PlaneSensor: the drag in the plane of the first hit, from its offset, within min and max, and autoOffset keeps it', () => {
    const { state, p, sent, events } = sensed(`<PlaneSensor DEF='P' minPosition='-1 0' maxPosition='1 -1' offset='0.5 0 0'/><Shape><Box/></Shape>`);
    const hit = hitAt(state, 0, 0, 0, 1);
    p.press(hit, ray(0, 0, 10));
    sent.length = 0;
    // along +x by 3 (clamped to 1) and +y by 2 (max < min: free)
    p.move(null, ray(0, 0, 10, 3, 2, -9));
    expect(sent).toEqual(['P.trackPoint_changed 3 2 1', 'P.translation_changed 1 2 0']);
    p.release(null);
    expect(events.at(-1)).toEqual([state.sensors.keys().next().value, 'offset', [1, 2, 0]]);
  });

  it('CylinderSensor: the turn about its Y axis, from the side and (looking along the axis) as a disk, within its angles', () => {
    const side = sensed(`<CylinderSensor DEF='C'/><Shape><Cylinder/></Shape>`);
    // hit the front of the cylinder (0, 0, 1); the ray then meets it a quarter turn round, at (1, 0, 0)
    side.p.press({ shape: side.state.shapes[0]!, point: [0, 0, 1], normal: [0, 0, 1], texCoord: [0, 0] }, ray(0, 0, 10));
    side.sent.length = 0;
    side.p.move(null, ray(1, 0, 10));
    expect(side.sent.at(-1)).toBe(`C.rotation_changed 0 1 0 ${Math.round((Math.PI / 2) * 1000) / 1000}`);
    const disk = sensed(`<CylinderSensor DEF='C' maxAngle='0.5' minAngle='-0.5'/><Shape><Cylinder/></Shape>`);
    // from above: the point (0, 1, 1) to (1, 1, 0) is a quarter turn, held to 0.5
    disk.p.press({ shape: disk.state.shapes[0]!, point: [0, 1, 1], normal: [0, 1, 0], texCoord: [0, 0] }, ray(0, 10, 1, 0, -1, 0));
    disk.sent.length = 0;
    disk.p.move(null, ray(1, 10, 0, 0, -1, 0));
    expect(disk.sent.at(-1)).toBe('C.rotation_changed 0 1 0 0.5');
  });

  it('SphereSensor: the turn taking the first hit to where the ray meets its sphere', () => {
    const { state, p, sent } = sensed(`<SphereSensor DEF='S'/><Shape><Sphere/></Shape>`);
    p.press({ shape: state.shapes[0]!, point: [0, 0, 1], normal: [0, 0, 1], texCoord: [0, 0] }, ray(0, 0, 10));
    sent.length = 0;
    // the ray through (sin 30°, 0, …) meets the unit sphere 30° round about +y
    p.move(null, ray(0.5, 0, 10));
    const [x, y, z, a] = sent.at(-1)!.split(' ').slice(1).map(Number);
    expect([x, y, z]).toEqual([0, 1, 0]);
    expect(a).toBeCloseTo(Math.PI / 6, 3);
  });
});
