import { describe, expect, it } from 'vitest';
import { parseX3D } from '../../src/x3d/parse.js';
import { SceneState } from '../../src/scene/state.js';
import { Camera } from '../../src/scene/camera.js';
import { KeySensors } from '../../src/animate/keys.js';
import { EnvironmentSensors } from '../../src/animate/environment.js';
import type { FieldValue } from '../../src/x3d/fields.js';

const stateOf = (body: string): SceneState => new SceneState(parseX3D(`<X3D><Scene>${body}</Scene></X3D>`, { parser: 'xml' }));
const show = (v: FieldValue): string => (Array.isArray(v) ? v.map((x) => (typeof x === 'number' ? Math.round(x * 1000) / 1000 : x)).join(' ') : String(v));

describe('key device sensors (21.4)', () => {
  it('KeySensor: characters, action keys by number, modifiers, isActive', () => {
    const state = stateOf("<KeySensor DEF='K'/><KeySensor DEF='Off' enabled='false'/>");
    const sent: string[] = [];
    const keys = new KeySensors([...state.sensors.keys()], (s, f, v) => sent.push(`${s.DEF}.${f} ${show(v)}`));
    keys.key('a', true); keys.key('a', false); keys.key('ArrowLeft', true); keys.key('Shift', true); keys.key('Shift', false); keys.key('Tab', true);
    expect(sent).toEqual(['K.keyPress a', 'K.isActive true', 'K.keyRelease a', 'K.isActive false', 'K.actionKeyPress 19', 'K.isActive true',
      'K.shiftKey true', 'K.isActive true', 'K.shiftKey false', 'K.isActive false']);
  });

  it('StringSensor: text as typed, Backspace where allowed, Enter ends it', () => {
    const state = stateOf("<StringSensor DEF='S'/><StringSensor DEF='Keep' deletionAllowed='false'/>");
    const sent: string[] = [];
    const keys = new KeySensors([...state.sensors.keys()], (s, f, v) => sent.push(`${s.DEF}.${f} ${show(v)}`));
    for (const k of ['h', 'i', 'Backspace', 'o', 'Enter']) keys.key(k, true);
    expect(sent.filter((e) => e.startsWith('S.'))).toEqual(['S.isActive true', 'S.enteredText h', 'S.enteredText hi', 'S.enteredText h', 'S.enteredText ho', 'S.finalText ho', 'S.isActive false']);
    expect(sent.filter((e) => e.startsWith('Keep.'))).toEqual(['Keep.isActive true', 'Keep.enteredText h', 'Keep.enteredText hi', 'Keep.enteredText hio', 'Keep.finalText hio', 'Keep.isActive false']);
  });
});

describe('environmental sensors (22.4)', () => {
  const watch = (body: string) => {
    const state = stateOf(body), sent: string[] = [];
    const env = new EnvironmentSensors([...state.sensors.keys()], (s, out) => state.worldOf(out, state.sensors.get(s)!.parent), (s, f, v) => sent.push(`${s.DEF}.${f} ${show(v)}`));
    return { env, sent };
  };

  it('ProximitySensor: enter, the viewer in its coordinates while inside, exit', () => {
    const { env, sent } = watch("<Transform translation='10 0 0'><ProximitySensor DEF='P' size='4 4 4'/></Transform>");
    const camera = new Camera();
    camera.position.set([0, 0, 10]);
    env.observe(camera, 100, 100, 1);
    expect(sent).toEqual([]);
    camera.position.set([11, 0, 1]);
    env.observe(camera, 100, 100, 2);
    expect(sent).toEqual(['P.isActive true', 'P.enterTime 2', 'P.position_changed 1 0 1', 'P.orientation_changed 0 0 1 0', 'P.centerOfRotation_changed -10 0 0']);
    sent.length = 0;
    env.observe(camera, 100, 100, 3); // the viewer still: nothing
    camera.position.set([20, 0, 0]);
    env.observe(camera, 100, 100, 4);
    expect(sent).toEqual(['P.isActive false', 'P.exitTime 4']);
  });

  it('VisibilitySensor: active while its box is in the view frustum', () => {
    const { env, sent } = watch("<VisibilitySensor DEF='V' center='0 0 -5' size='1 1 1'/>");
    const camera = new Camera();
    camera.position.set([0, 0, 10]);
    env.observe(camera, 100, 100, 1);
    camera.position.set([0, 0, -20]); // past it, looking away
    env.observe(camera, 100, 100, 2);
    camera.position.set([40, 0, 10]); // off to the side: out of the 45° view
    env.observe(camera, 100, 100, 3);
    expect(sent).toEqual(['V.isActive true', 'V.enterTime 1', 'V.isActive false', 'V.exitTime 2']);
  });
});
