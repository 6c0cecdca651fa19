import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseX3D } from '../../src/x3d/parse.js';
import { SceneState } from '../../src/scene/state.js';
import { Animation, FIXED_EPOCH, runTo } from '../../src/animate/animation.js';
import { renderToString } from '../../src/render-to-string.js';
import { cameraFor } from '../../src/render.js';
import type { X3DNode, X3DScene } from '../../src/x3d/graph.js';

const x3d = (body: string): string => `<X3D><Scene>${body}</Scene></X3D>`;
const parse = (body: string): X3DScene => parseX3D(x3d(body), { parser: 'xml' });
/** The node of DEF name `name`, found through every node-valued field. */
function named(scene: X3DScene, name: string): Record<string, unknown> {
  const seen = new Set<unknown>();
  const walk = (v: unknown): X3DNode | undefined => {
    if (!v || typeof v !== 'object' || seen.has(v)) return undefined;
    seen.add(v);
    if (Array.isArray(v)) {
      for (const x of v) { const f = walk(x); if (f) return f; }
      return undefined;
    }
    const n = v as X3DNode;
    if (!('nodeType' in n)) return undefined;
    if (n.DEF === name) return n;
    for (const x of Object.values(n)) { const f = walk(x); if (f) return f; }
    return undefined;
  };
  const n = walk(scene.children);
  if (!n) throw new Error(`no ${name}`);
  return n as unknown as Record<string, unknown>;
}
/** A scene, its state, and an animation of it whose ticks are seconds after 1000. */
function run(body: string): { scene: X3DScene; a: Animation; at: (t: number) => number } {
  const scene = parse(body), a = new Animation(scene, new SceneState(scene));
  return { scene, a, at: (t) => a.tick(1000 + t) };
}

describe('ROUTE statements', () => {
  it('joins fields by their names, set_ and _changed included, and checks both ends', () => {
    const scene = parse(`<Transform DEF='T'/><TimeSensor DEF='C'/><PositionInterpolator DEF='P'/><Script DEF='Touch'/><Material DEF='M'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='P' toField='set_fraction'/>
      <ROUTE fromNode='P' fromField='value_changed' toNode='T' toField='translation'/>
      <ROUTE fromNode='T' fromField='translation_changed' toNode='T' toField='set_scale'/>
      <ROUTE fromNode='P' fromField='value_changed' toNode='T' toField='rotation'/>
      <ROUTE fromNode='C' fromField='set_fraction' toNode='P' toField='set_fraction'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='Nobody' toField='set_fraction'/>
      <ROUTE fromNode='Touch' fromField='now' toNode='C' toField='startTime'/>
      <ROUTE fromNode='C' fromField='cycleTime' toNode='M' toField='shininess'/>
      <ROUTE fromNode='C' fromField='isActive' toNode='T' toField='bboxSize'/>`);
    expect(scene.routes!.map((r) => `${r.fromNode.DEF}.${r.fromField}>${r.toNode.DEF}.${r.toField}`)).toEqual([
      'C.fraction_changed>P.set_fraction', 'P.value_changed>T.translation', 'T.translation>T.scale',
    ]);
    const routes = scene.warnings.filter((w) => w.code === 'bad-route').map((w) => [w.line, w.message]);
    expect(routes).toEqual([
      [5, 'ROUTE P.value_changed TO T.rotation: P.value_changed sends SFVec3f, T.rotation takes SFRotation; the route is ignored'],
      [6, "ROUTE C.set_fraction TO P.set_fraction: <TimeSensor> has no field 'set_fraction'; the route is ignored"],
      [7, "ROUTE C.fraction_changed TO Nobody.set_fraction: no node is named 'Nobody' (DEF); the route is ignored"],
      [8, 'ROUTE Touch.now TO C.startTime: <Script> is not run; the route is ignored'],
      [9, 'ROUTE C.cycleTime TO M.shininess: C.cycleTime sends SFTime, M.shininess takes SFFloat; the route is ignored'],
      [10, "ROUTE C.isActive TO T.bboxSize: 'bboxSize' of <Transform> is set only when the node is made (initializeOnly); the route is ignored"],
    ]);
    expect(scene.warnings.some((w) => w.message.includes('statement'))).toBe(false);
    expect(scene.warnings.find((w) => w.node === 'Script')?.message).toMatch(/^<Script> is not run: .* the rest of the scene still animates$/);
  });

  it('are read from ClassicVRML and JSON as from XML', () => {
    const classic = parseX3D(`#X3D V3.3 utf8\nPROFILE Immersive\nDEF C TimeSensor { loop TRUE }\nDEF P ScalarInterpolator { key [0 1] keyValue [0 1] }\nDEF M Material {}\n`
      + 'ROUTE C.fraction_changed TO P.set_fraction\nROUTE P.value_changed TO M.set_transparency\n');
    const json = parseX3D(JSON.stringify({ X3D: { Scene: { '-children': [
      { TimeSensor: { '@DEF': 'C', '@loop': true } }, { ScalarInterpolator: { '@DEF': 'P', '@key': [0, 1], '@keyValue': [0, 1] } }, { Material: { '@DEF': 'M' } },
      { ROUTE: { '@fromNode': 'C', '@fromField': 'fraction_changed', '@toNode': 'P', '@toField': 'set_fraction' } },
      { ROUTE: { '@fromNode': 'P', '@fromField': 'value_changed', '@toNode': 'M', '@toField': 'set_transparency' } },
    ] } } }));
    for (const s of [classic, json]) expect(s.routes!.map((r) => `${r.fromNode.nodeType}.${r.fromField}>${r.toNode.nodeType}.${r.toField}`)).toEqual([
      'TimeSensor.fraction_changed>ScalarInterpolator.set_fraction', 'ScalarInterpolator.value_changed>Material.transparency',
    ]);
  });
});

/** A TimeSensor routed into a ScalarInterpolator that copies the fraction into a Material's transparency, so the fraction can be read after each tick. */
const clock = (fields: string): string => `<TimeSensor DEF='C' ${fields}/><ScalarInterpolator DEF='I' key='0 1' keyValue='0 1'/>
  <Shape><Appearance><Material DEF='M'/></Appearance><Box/></Shape>
  <ROUTE fromNode='C' fromField='fraction_changed' toNode='I' toField='set_fraction'/>
  <ROUTE fromNode='I' fromField='value_changed' toNode='M' toField='transparency'/>`;

describe('TimeSensor (8.4.1)', () => {
  const fractions = (fields: string, times: number[]): number[] => {
    const { scene, at } = run(clock(fields));
    const m = named(scene, 'M');
    return times.map((t) => { m.transparency = -1; at(t); return Math.round((m.transparency as number) * 1e6) / 1e6; });
  };

  it('runs one cycle from startTime, ends at fraction 1 and then sends nothing', () => {
    expect(fractions("startTime='1001' cycleInterval='2'", [0, 1, 1.5, 2, 2.9, 3, 4])).toEqual([-1, 0, 0.25, 0.5, 0.95, 1, -1]);
  });

  it('loops, with 1 (not 0) at the end of a cycle, and a stopTime ends it with the fraction there', () => {
    expect(fractions("startTime='1000' cycleInterval='2' loop='true' stopTime='1005.5'", [0, 1, 2, 3, 5, 5.5, 6])).toEqual([0, 0.5, 1, 0.5, 0.5, 0.75, -1]);
  });

  it('ignores a stopTime at or before startTime', () => {
    expect(fractions("startTime='1001' cycleInterval='4' loop='true' stopTime='1000.5'", [1, 2, 7])).toEqual([0, 0.25, 0.5]);
  });

  it('holds its fraction while paused and goes on from there on resume', () => {
    // elapsed: 1 s before the pause at 1002, none until 1005, then on; from the pause to the resume nothing is sent
    expect(fractions("startTime='1001' cycleInterval='4' pauseTime='1002' resumeTime='1005'", [1, 1.5, 2, 3, 4.9, 5, 6, 7])).toEqual([0, 0.125, -1, -1, -1, 0.25, 0.5, 0.75]);
  });

  it('reports isActive and isPaused as they change', () => {
    const scene = parse(`<TimeSensor DEF='C' startTime='1001' cycleInterval='4' pauseTime='1002' resumeTime='1003'/><BooleanToggle DEF='A'/><BooleanToggle DEF='P'/>
      <ROUTE fromNode='C' fromField='isActive' toNode='A' toField='set_boolean'/><ROUTE fromNode='C' fromField='isPaused' toNode='P' toField='set_boolean'/>`);
    const a = new Animation(scene, new SceneState(scene)), A = named(scene, 'A'), P = named(scene, 'P');
    const seen: string[] = [];
    for (const t of [0, 1, 2, 2.5, 3, 6]) { a.tick(1000 + t); seen.push(`${A.toggle}/${P.toggle}`); }
    // toggles flip on each TRUE: active at 1, paused at 2 (flip), resumed at 3 (FALSE: no flip), ended by 6 (FALSE)
    expect(seen).toEqual(['false/false', 'true/false', 'true/true', 'true/true', 'true/true', 'true/true']);
  });

  it('keeps a new startTime or cycleInterval for the next run while it runs', () => {
    const { scene, at } = run(clock("startTime='1000' cycleInterval='2'"));
    const c = named(scene, 'C'), m = named(scene, 'M');
    at(0.5);
    c.cycleInterval = 10;
    at(1);
    expect(m.transparency).toBeCloseTo(0.5);
  });

  it('a looping sensor started before the load starts its cycle at the load, whatever the clock', () => {
    for (const load of [1e9, 1.7e9 + 0.37]) {
      const scene = parse(clock("loop='true' cycleInterval='4'"));
      const a = new Animation(scene, new SceneState(scene)), m = named(scene, 'M');
      a.tick(load);
      a.tick(load + 1);
      expect(m.transparency).toBeCloseTo(0.25);
    }
  });
});

describe('interpolators and event utilities', () => {
  /** Sends fraction f into the node I of the scene and returns what reached the Transform's `field`. */
  const through = (interp: string, field: string, f: number): number[] => {
    const scene = parse(`<TimeSensor DEF='C' startTime='1000' cycleInterval='1'/>${interp}<Transform DEF='T'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='I' toField='set_fraction'/><ROUTE fromNode='I' fromField='value_changed' toNode='T' toField='${field}'/>`);
    const a = new Animation(scene, new SceneState(scene));
    a.tick(1000 + f);
    return (named(scene, 'T')[field] as number[]).map((x) => Math.round(x * 1e6) / 1e6);
  };

  it('PositionInterpolator: linear between keys, the end values outside them', () => {
    const p = "<PositionInterpolator DEF='I' key='0.2 0.6' keyValue='0 0 0 4 8 -4'/>";
    expect(through(p, 'translation', 0.1)).toEqual([0, 0, 0]);
    expect(through(p, 'translation', 0.3)).toEqual([1, 2, -1]);
    expect(through(p, 'translation', 0.9)).toEqual([4, 8, -4]);
  });

  it('OrientationInterpolator: the shorter arc, and halfway through a half turn is a quarter turn', () => {
    const half = "<OrientationInterpolator DEF='I' key='0 1' keyValue='0 1 0 0 0 1 0 3.14159265'/>";
    const r = through(half, 'rotation', 0.5);
    expect(r.slice(0, 3)).toEqual([0, 1, 0]);
    expect(r[3]).toBeCloseTo(Math.PI / 2, 5);
    // from +0.2 to −0.2 (written as 2π − 0.2) about y: through 0, not through π
    const short = through("<OrientationInterpolator DEF='I' key='0 1' keyValue='0 1 0 0.2 0 1 0 6.0831853'/>", 'rotation', 0.5);
    expect(Math.abs(short[3]!) < 1e-5 || Math.abs(short[3]! - 2 * Math.PI) < 1e-5).toBe(true);
    const quarter = through("<OrientationInterpolator DEF='I' key='0 1' keyValue='0 1 0 0.2 0 1 0 6.0831853'/>", 'rotation', 0.25);
    expect(quarter[1]! * quarter[3]!).toBeCloseTo(0.1, 5);
  });

  it('ColorInterpolator: in HSV, the hue the short way round', () => {
    const scene = parse(`<TimeSensor DEF='C' startTime='1000' cycleInterval='1'/>
      <ColorInterpolator DEF='I' key='0 1' keyValue='1 0 0.1667  1 0.1667 0'/><Shape><Appearance><Material DEF='M'/></Appearance><Box/></Shape>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='I' toField='set_fraction'/><ROUTE fromNode='I' fromField='value_changed' toNode='M' toField='diffuseColor'/>`);
    const a = new Animation(scene, new SceneState(scene));
    a.tick(1000.5);
    // 350° to 10°: halfway is pure red, not the cyan a straight hue line gives
    expect((named(scene, 'M').diffuseColor as number[]).map((x) => Math.round(x * 1000) / 1000)).toEqual([1, 0, 0]);
  });

  it('sequencers step, toggles flip, filters split, triggers fire', () => {
    const scene = parse(`<TimeSensor DEF='C' startTime='1000' cycleInterval='1'/>
      <IntegerSequencer DEF='Q' key='0 0.5' keyValue='2 0'/><Switch DEF='S' whichChoice='-1'/>
      <BooleanSequencer DEF='B' key='0 0.25' keyValue='false true'/><BooleanFilter DEF='F'/><BooleanToggle DEF='G'/>
      <TimeTrigger DEF='TT'/><IntegerTrigger DEF='IT' integerKey='7'/><Switch DEF='S2' whichChoice='0'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='Q' toField='set_fraction'/><ROUTE fromNode='Q' fromField='value_changed' toNode='S' toField='whichChoice'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='B' toField='set_fraction'/><ROUTE fromNode='B' fromField='value_changed' toNode='F' toField='set_boolean'/>
      <ROUTE fromNode='F' fromField='inputNegate' toNode='G' toField='set_boolean'/>
      <ROUTE fromNode='F' fromField='inputTrue' toNode='IT' toField='set_boolean'/><ROUTE fromNode='IT' fromField='triggerValue' toNode='S2' toField='whichChoice'/>`);
    const a = new Animation(scene, new SceneState(scene));
    const S = named(scene, 'S'), G = named(scene, 'G'), S2 = named(scene, 'S2');
    a.tick(1000.1);
    expect([S.whichChoice, G.toggle, S2.whichChoice]).toEqual([2, true, 0]);
    a.tick(1000.3);
    expect([S.whichChoice, G.toggle, S2.whichChoice]).toEqual([2, true, 7]);
    a.tick(1000.6);
    expect(S.whichChoice).toBe(0);
  });

  it('EaseInEaseOut eases the fraction within each segment', () => {
    const scene = parse(`<TimeSensor DEF='C' startTime='1000' cycleInterval='1'/><EaseInEaseOut DEF='E' key='0 1' easeInEaseOut='0 0.5 0.5 0'/>
      <ScalarInterpolator DEF='I' key='0 1' keyValue='0 1'/><Shape><Appearance><Material DEF='M'/></Appearance><Box/></Shape>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='E' toField='set_fraction'/><ROUTE fromNode='E' fromField='modifiedFraction_changed' toNode='I' toField='set_fraction'/>
      <ROUTE fromNode='I' fromField='value_changed' toNode='M' toField='transparency'/>`);
    const a = new Animation(scene, new SceneState(scene)), m = named(scene, 'M');
    const at = (t: number): number => { a.tick(1000 + t); return m.transparency as number; };
    // easeOut 0.5 and easeIn 0.5: t = 1, quadratic to 0.25 at 0.25, symmetric about the middle
    expect(at(0.25)).toBeCloseTo(0.125, 6);
    expect(at(0.5)).toBeCloseTo(0.5, 6);
    expect(at(0.75)).toBeCloseTo(0.875, 6);
  });

  it('a SplinePositionInterpolator passes through its keys on a Hermite curve', () => {
    const s = "<SplinePositionInterpolator DEF='I' key='0 0.5 1' keyValue='0 0 0  1 2 0  2 0 0'/>";
    expect(through(s, 'translation', 0)).toEqual([0, 0, 0]);
    expect(through(s, 'translation', 0.5)).toEqual([1, 2, 0]);
    const end = through(s, 'translation', 0.99999);
    expect(end[0]).toBeCloseTo(2, 4);
    expect(end[1]).toBeCloseTo(0, 4);
    // x at s = 0.5 of the first segment: tangent 0 at the open end, (2 − 0)/2 at the middle key (19.2.4):
    // h00·0 + h01·1 + h10·0 + h11·1 = 0.5 − 0.125
    expect(through(s, 'translation', 0.25)[0]).toBeCloseTo(0.375, 6);
  });
});

describe('the cascade', () => {
  it('breaks a loop of routes: each field sends once a timestamp', () => {
    const scene = parse(`<TimeSensor DEF='C' startTime='1000' cycleInterval='1'/><ScalarInterpolator DEF='I' key='0 1' keyValue='0 1'/>
      <Transform DEF='A'/><Transform DEF='B'/>
      <PositionInterpolator DEF='P' key='0 1' keyValue='0 0 0 2 2 2'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='P' toField='set_fraction'/>
      <ROUTE fromNode='P' fromField='value_changed' toNode='A' toField='translation'/>
      <ROUTE fromNode='A' fromField='translation_changed' toNode='B' toField='translation'/>
      <ROUTE fromNode='B' fromField='translation_changed' toNode='A' toField='translation'/>`);
    const a = new Animation(scene, new SceneState(scene));
    const events = a.tick(1000.5);
    expect(named(scene, 'A').translation).toEqual([1, 1, 1]);
    expect(named(scene, 'B').translation).toEqual([1, 1, 1]);
    // P→A, A→B, B→A (taken, but A has sent this timestamp already), and the first tick's routes
    expect(events).toBeLessThan(10);
  });

  it('an event outside a field\'s range is not taken, with a warning', () => {
    const { scene, a, at } = run(`${clock("startTime='1000' cycleInterval='1'")}<ScalarInterpolator DEF='J' key='0 1' keyValue='0 5'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='J' toField='set_fraction'/><ROUTE fromNode='J' fromField='value_changed' toNode='M' toField='shininess'/>`);
    at(0.1);
    at(0.5);
    expect(named(scene, 'M').shininess).toBeCloseTo(0.5);
    expect(a.warnings).toEqual(['an event gave M.shininess the value 2.5, outside [0, 1]; it is not taken']);
  });
});

describe('the scene at a time after its load', () => {
  const demo = readFileSync('scenes/animation.x3d', 'utf8');

  it('is the same picture every time, and moves with the time', () => {
    const at = (t: number): string => renderToString(demo, { time: t, width: 160, height: 120 });
    expect(at(1.2)).toBe(at(1.2));
    expect(at(1.2)).not.toBe(at(0));
  });

  it('runs the event graph from the load: the ball is where its interpolators put it', () => {
    const scene = parseX3D(demo);
    runTo(scene, new SceneState(scene), 0.8);
    // the bounce's cycle is 1.6 s: at 0.8 s it is at the top, whatever the easing
    expect((named(scene, 'Ball').translation as number[])[1]).toBeCloseTo(1.6, 5);
    expect(() => runTo(scene, new SceneState(scene), -1)).toThrow(RangeError);
    expect(FIXED_EPOCH).toBeGreaterThan(3600);
  });
});

describe('bindable nodes (7.2.2)', () => {
  it('set_bind binds a Background on top of its stack, FALSE gives the one under it back; isBound and bindTime say so', () => {
    const scene = parse(`<Background DEF='Blue' skyColor='0 0 1'/><Background DEF='Red' skyColor='1 0 0'/>
      <TimeSensor DEF='C' startTime='1000' cycleInterval='1'/><BooleanSequencer DEF='Q' key='0 0.5' keyValue='true false'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='Q' toField='set_fraction'/><ROUTE fromNode='Q' fromField='value_changed' toNode='Red' toField='set_bind'/>
      <BooleanToggle DEF='Seen'/><ROUTE fromNode='Red' fromField='isBound' toNode='Seen' toField='set_boolean'/>`);
    const state = new SceneState(scene), a = new Animation(scene, state);
    expect(state.backgroundColor()).toBe('#0000ff');
    a.tick(1000.1);
    expect(state.background?.node.DEF).toBe('Red');
    expect(state.backgroundColor()).toBe('#ff0000');
    expect(named(scene, 'Seen').toggle).toBe(true);
    a.tick(1000.6);
    expect(state.background?.node.DEF).toBe('Blue');
  });
});

describe('NavigationInfo binding', () => {
  it('set_bind makes another NavigationInfo the bound one: its headlight lights the scene', () => {
    const scene = parse(`<NavigationInfo DEF='Lit'/><NavigationInfo DEF='Dark' headlight='false'/>
      <TimeSensor DEF='C' startTime='1000' cycleInterval='1'/><BooleanSequencer DEF='Q' key='0 0.5' keyValue='true false'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='Q' toField='set_fraction'/><ROUTE fromNode='Q' fromField='value_changed' toNode='Dark' toField='set_bind'/>`);
    const state = new SceneState(scene), a = new Animation(scene, state);
    expect(state.navigationInfo?.DEF).toBe('Lit');
    a.tick(1000.1);
    expect(state.navigationInfo?.headlight).toBe(false);
    a.tick(1000.6);
    expect(state.navigationInfo?.DEF).toBe('Lit');
  });
});

describe('environmental sensors in a run with no viewer', () => {
  it('a ProximitySensor round the Viewpoint starts an animation at the load, in the picture of a later time', () => {
    const text = x3d(`<Viewpoint position='0 0 8'/><ProximitySensor DEF='Near' size='20 20 20'/>
      <TimeSensor DEF='C' cycleInterval='1'/><PositionInterpolator DEF='P' key='0 1' keyValue='0 0 0 0 2 0'/>
      <Transform DEF='T'><Shape><Box/></Shape></Transform>
      <ROUTE fromNode='Near' fromField='enterTime' toNode='C' toField='startTime'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='P' toField='set_fraction'/><ROUTE fromNode='P' fromField='value_changed' toNode='T' toField='translation'/>`);
    const scene = parseX3D(text, { parser: 'xml' }), state = new SceneState(scene);
    runTo(scene, state, 0.5, { state, camera: cameraFor(state), width: 100, height: 100 });
    // entered at the load: half a cycle later the box is half way up
    expect((named(scene, 'T').translation as number[])[1]).toBeCloseTo(1, 1);
    // and the picture of that time shows it so, not the file's still box
    expect(renderToString(text, { time: 0.5 })).not.toBe(renderToString(text, { time: 0 }));
  });
});
