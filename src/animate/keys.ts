/**
 * The key device sensors (ISO/IEC 19775-1 v3.3, 21.4): KeySensor and
 * StringSensor, fed the keys pressed while the picture has the focus.
 *
 * - KeySensor: a printable key is keyPress / keyRelease (its character);
 *   an action key is actionKeyPress / actionKeyRelease with the spec's
 *   number (F1–F12 are 1–12, Home 13, End 14, PgUp 15, PgDn 16, Up 17,
 *   Down 18, Left 19, Right 20); Shift, Control and Alt are shiftKey,
 *   controlKey and altKey, TRUE pressed and FALSE released; isActive is
 *   TRUE on a press and FALSE on a release.
 * - StringSensor: printable keys build enteredText (isActive TRUE from the
 *   first); Backspace takes the last character off where deletionAllowed;
 *   Enter sends the text as finalText and ends it (isActive FALSE).
 */

import type { EventNode } from '../x3d/graph.js';
import type { FieldValue } from '../x3d/fields.js';

const ACTION_KEYS: Readonly<Record<string, number>> = {
  F1: 1, F2: 2, F3: 3, F4: 4, F5: 5, F6: 6, F7: 7, F8: 8, F9: 9, F10: 10, F11: 11, F12: 12,
  Home: 13, End: 14, PageUp: 15, PageDown: 16, ArrowUp: 17, ArrowDown: 18, ArrowLeft: 19, ArrowRight: 20,
};
const MODIFIERS: Readonly<Record<string, string>> = { Shift: 'shiftKey', Control: 'controlKey', Alt: 'altKey' };

export class KeySensors {
  private readonly texts = new Map<EventNode, string>();

  constructor(private readonly sensors: readonly EventNode[], private readonly send: (sensor: EventNode, field: string, value: FieldValue) => void) {}

  /** A key (as KeyboardEvent.key names it) went down (`down`) or up. */
  key(key: string, down: boolean): void {
    for (const s of this.sensors) {
      const f = s as unknown as Record<string, unknown>;
      if (f.enabled === false) continue;
      if (s.nodeType === 'KeySensor') this.keySensor(s, key, down);
      else if (down) this.stringSensor(s, key, f.deletionAllowed !== false);
    }
  }

  private keySensor(s: EventNode, key: string, down: boolean): void {
    const modifier = MODIFIERS[key], action = ACTION_KEYS[key];
    if (modifier) this.send(s, modifier, down);
    else if (action !== undefined) this.send(s, down ? 'actionKeyPress' : 'actionKeyRelease', action);
    else if ([...key].length === 1) this.send(s, down ? 'keyPress' : 'keyRelease', key);
    else return;
    this.send(s, 'isActive', down);
  }

  private stringSensor(s: EventNode, key: string, deletion: boolean): void {
    const text = this.texts.get(s);
    if (key === 'Enter') {
      if (text === undefined) return;
      this.send(s, 'finalText', text);
      this.send(s, 'isActive', false);
      this.texts.delete(s);
      return;
    }
    if (key === 'Backspace') {
      if (!deletion || !text) return;
      const next = [...text].slice(0, -1).join('');
      this.texts.set(s, next);
      this.send(s, 'enteredText', next);
      return;
    }
    if ([...key].length !== 1) return;
    if (text === undefined) this.send(s, 'isActive', true);
    const next = (text ?? '') + key;
    this.texts.set(s, next);
    this.send(s, 'enteredText', next);
  }
}
