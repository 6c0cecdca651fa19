import { describe, expect, it } from 'vitest';
import { SceneState } from '../../src/scene/state.js';
import type { TransformNode } from '../../src/x3d/graph.js';
import { parseXml, x3d } from '../helpers/parse.js';

describe('SceneState', () => {
  it('makes one instance per path to a Shape, so a USE is drawn where it is used', () => {
    const s = new SceneState(parseXml(x3d(
      '<Transform DEF="a" translation="1 0 0"><Shape DEF="s"><Sphere/></Shape></Transform>'
      + '<Transform translation="0 5 0"><Transform USE="a"/></Transform>')));
    expect(s.shapes).toHaveLength(2);
    expect(s.shapes[0]!.shape).toBe(s.shapes[1]!.shape);
    expect([...s.shapes[0]!.bounds.subarray(0, 3)]).toEqual([1, 0, 0]);
    expect([...s.shapes[1]!.bounds.subarray(0, 3)]).toEqual([1, 5, 0]);
  });

  it('sizes the unit mesh into the object matrix and bounds', () => {
    const s = new SceneState(parseXml(x3d('<Transform scale="2 2 2"><Shape><Sphere radius="3"/></Shape></Transform>')));
    expect(s.shapes[0]!.bounds[3]).toBeCloseTo(6, 12);
    expect(s.shapes[0]!.roundRadius).toBeCloseTo(6, 12);
  });

  it('does not display geometry under a zero scale', () => {
    const s = new SceneState(parseXml(x3d('<Transform scale="1 0 1"><Shape><Box/></Shape></Transform>')));
    expect(s.shapes[0]!.drawable).toBe(false);
  });

  it('scopes a DirectionalLight to its siblings and their descendants, unless global', () => {
    const s = new SceneState(parseXml(x3d(
      '<Group><DirectionalLight DEF="local"/><Shape><Box/></Shape><Transform><Shape><Box/></Shape></Transform></Group>'
      + '<Group><Shape><Sphere/></Shape><DirectionalLight global="true"/></Group>')));
    expect(s.lights).toHaveLength(2);
    expect(s.shapes.map((sh) => sh.lights)).toEqual([[0, 1], [0, 1], [1]]);
  });

  it('maps light directions through their transforms', () => {
    const s = new SceneState(parseXml(x3d('<Transform rotation="0 1 0 1.5707963267948966"><DirectionalLight direction="0 0 -1"/></Transform>')));
    const d = s.lights[0]!.direction;
    expect(d[0]).toBeCloseTo(-1, 12);
    expect(d[2]).toBeCloseTo(0, 12);
  });

  it('scopes a PointLight with global false to its siblings and their descendants', () => {
    const s = new SceneState(parseXml(x3d(
      '<Group><PointLight global="false"/><Transform><Shape><Box/></Shape></Transform></Group>'
      + '<Shape><Sphere/></Shape><SpotLight/>')));
    // lights are numbered level by level, each level's before its children's
    expect(s.lights.map((l) => l.node.nodeType)).toEqual(['SpotLight', 'PointLight']);
    expect(s.shapes.map((sh) => sh.lights)).toEqual([[1, 0], [0]]);
  });

  it('leaves a shape out of a point or spot light’s list when it lies wholly beyond the radius', () => {
    const s = new SceneState(parseXml(x3d(
      '<PointLight radius="5"/><DirectionalLight global="true"/>'
      + '<Transform translation="20 0 0"><Shape><Sphere/></Shape></Transform>'
      + '<Transform translation="5.9 0 0"><Shape><Sphere/></Shape></Transform>'
      + '<Transform translation="6.1 0 0"><Shape><Sphere/></Shape></Transform>')));
    // radius 5 + sphere radius 1: the one at 5.9 still touches, the one at 6.1 does not
    expect(s.shapes.map((sh) => sh.lights)).toEqual([[1], [0, 1], [1]]);
  });

  it('places point and spot lights in world space, the radius scaled by the largest stretch', () => {
    const s = new SceneState(parseXml(x3d(
      '<Transform translation="1 2 3" scale="2 3 1"><SpotLight location="1 0 0" direction="0 0 -2" radius="10"/></Transform>'
      + '<DirectionalLight/>')));
    const [directional, spot] = [s.lights[0]!, s.lights[1]!];
    expect(spot.node.nodeType).toBe('SpotLight');
    expect([...spot.location]).toEqual([3, 2, 3]);
    expect([...spot.direction]).toEqual([0, 0, -1]);
    expect(spot.radius).toBeCloseTo(30, 12);
    expect(directional.radius).toBe(Infinity);
  });

  it('updates the light lists when a light or a shape moves, or a light’s radius or scope changes', () => {
    const s = new SceneState(parseXml(x3d(
      '<Transform DEF="lamp"><PointLight DEF="bulb" radius="3"/></Transform>'
      + '<Transform DEF="ball"><Shape><Sphere/></Shape></Transform>'
      + '<Transform translation="20 0 0"><Shape><Sphere/></Shape></Transform>')));
    const [lamp, ball] = s.scene.children as TransformNode[];
    const bulb = lamp!.children[0]!;
    expect(s.shapes.map((sh) => sh.lights)).toEqual([[0], []]);
    s.setField(lamp!, 'translation', [20, 0, 0]);
    expect(s.update()).toBe(true);
    expect(s.shapes.map((sh) => sh.lights)).toEqual([[], [0]]);
    s.setField(ball!, 'translation', [18, 0, 0]);
    s.update();
    expect(s.shapes.map((sh) => sh.lights)).toEqual([[0], [0]]);
    s.setField(bulb, 'radius', 0.5);
    s.update();
    expect(s.shapes.map((sh) => sh.lights)).toEqual([[], [0]]);
    // not global: the light now reaches only what lies beside it in the lamp Transform, which is nothing
    s.setField(bulb, 'global', false);
    s.update();
    expect(s.shapes.map((sh) => sh.lights)).toEqual([[], []]);
  });

  it('recomputes only the shapes under a changed Transform', () => {
    const s = new SceneState(parseXml(x3d(
      '<Transform DEF="moved"><Shape><Box/></Shape></Transform><Transform><Shape><Box/></Shape></Transform>')));
    const moved = s.scene.children[0] as TransformNode;
    const other = s.shapes[1]!;
    const before = Float64Array.from(other.object);
    other.object[0] = 42; // a stale value that a full recompute would overwrite
    s.setField(moved, 'translation', [0, 3, 0]);
    expect(s.update()).toBe(true);
    expect(s.shapes[0]!.bounds[1]).toBe(3);
    expect(other.object[0]).toBe(42);
    other.object.set(before);
    expect(s.update()).toBe(false);
  });

  it('setField rejects unknown fields and bad values', () => {
    const s = new SceneState(parseXml(x3d('<Transform><Shape><Sphere/></Shape></Transform>')));
    const t = s.scene.children[0] as TransformNode;
    expect(() => s.setField(t, 'translation', [1, 2])).toThrow('expected 3 numbers, found 2');
    expect(() => s.setField(t, 'size', [1, 2, 3])).toThrow("<Transform> has no value field 'size'");
    expect(() => s.setField(s.shapes[0]!.geometry, 'radius', -1)).toThrow('-1 is outside (0, ∞)');
  });

  it('resolves fill and line properties, with X3D\'s plain fill where there is no FillProperties', () => {
    const s = new SceneState(parseXml(x3d(`<Shape><Box/></Shape>
      <Shape><Appearance><Material/></Appearance><Box/></Shape>
      <Shape><Appearance><FillProperties/><LineProperties/></Appearance><Box/></Shape>
      <Shape><Appearance><FillProperties filled="false" hatchColor="1 0.5 0" hatchStyle="7"/>
        <LineProperties applied="false" linetype="4" linewidthScaleFactor="3"/></Appearance><Box/></Shape>
      <Shape><Appearance><FillProperties hatched="false" hatchStyle="99"/><LineProperties linewidthScaleFactor="-2"/></Appearance><Box/></Shape>`)));
    const fills = s.shapes.map((i) => ({ ...i.fill, hatchColor: [...i.fill.hatchColor] }));
    const plain = { filled: true, hatched: false, hatchColor: [1, 1, 1], hatchStyle: 1, given: false };
    expect(fills).toEqual([
      plain, plain,
      { filled: true, hatched: true, hatchColor: [1, 1, 1], hatchStyle: 1, given: true },
      { filled: false, hatched: true, hatchColor: [1, 0.5, 0], hatchStyle: 7, given: true },
      // a style x3d-svg does not draw is drawn as 1
      { filled: true, hatched: false, hatchColor: [1, 1, 1], hatchStyle: 1, given: true },
    ]);
    expect(s.shapes.map(({ line: { applied, linetype, widthScale, given } }) => ({ applied, linetype, widthScale, given }))).toEqual([
      { applied: false, linetype: 1, widthScale: 1, given: false },
      { applied: false, linetype: 1, widthScale: 1, given: false },
      // linewidthScaleFactor 0 (the default) and below: the thinnest line
      { applied: true, linetype: 1, widthScale: 1, given: true },
      { applied: false, linetype: 4, widthScale: 3, given: true },
      { applied: true, linetype: 1, widthScale: 1, given: true },
    ]);
  });

  it('updates fill and line properties when their nodes change, and only the shapes using them', () => {
    const s = new SceneState(parseXml(x3d(`<Shape><Appearance><FillProperties DEF="hatch"/><LineProperties DEF="line"/></Appearance><Box/></Shape>
      <Transform translation="3 0 0"><Shape><Appearance><FillProperties USE="hatch"/></Appearance><Sphere/></Shape></Transform>
      <Shape><Appearance><FillProperties/></Appearance><Cone/></Shape>`)));
    const hatch = s.shapes[0]!.shape.appearance!.fillProperties!, line = s.shapes[0]!.shape.appearance!.lineProperties!;
    const version = s.version, placement = s.placementVersion;
    s.shapes[2]!.fill.hatchStyle = 42; // a stale value that resolving the cone again would overwrite
    s.setField(hatch, 'hatchStyle', 5);
    s.setField(hatch, 'hatchColor', '0 0 1');
    s.setField(hatch, 'filled', false);
    s.setField(line, 'linewidthScaleFactor', 2);
    expect(s.update()).toBe(true);
    expect(s.version).toBeGreaterThan(version);
    // a new look moves nothing
    expect(s.placementVersion).toBe(placement);
    for (const i of [s.shapes[0]!, s.shapes[1]!]) {
      expect([i.fill.filled, i.fill.hatchStyle, [...i.fill.hatchColor]]).toEqual([false, 5, [0, 0, 1]]);
    }
    expect(s.shapes[0]!.line.widthScale).toBe(2);
    expect([s.shapes[2]!.fill.filled, s.shapes[2]!.fill.hatchStyle]).toEqual([true, 42]);
    s.setField(hatch, 'hatchStyle', 8);
    s.update();
    expect(s.shapes[1]!.fill.hatchStyle).toBe(1);
    expect(() => s.setField(hatch, 'hatchStyle', -1)).toThrow('-1 is outside [0, ∞)');
    expect(() => s.setField(line, 'linetype', 0)).toThrow('0 is outside [1, ∞)');
  });

  it('takes the first NavigationInfo and the WorldInfo title', () => {
    const s = new SceneState(parseXml(x3d('<WorldInfo title="Hello"/><NavigationInfo headlight="false"/><NavigationInfo/>')));
    expect(s.navigationInfo?.headlight).toBe(false);
    expect(s.title).toBe('Hello');
  });
});
