// The number-list fast path of the ClassicVRML and JSON parsers (x3d/numbers.ts).
import { describe, expect, it } from 'vitest';
import { scanNumbers } from '../../src/x3d/numbers.js';

const run = (t: string, json = false) => scanNumbers(t, 0, json);

describe('scanNumbers', () => {
  it('ClassicVRML: numbers between white space and commas, up to the list end', () => {
    expect(run('1 2.5, -3e2 +4 .5 6. ]')).toEqual({ end: 21, count: 6, bad: -1 });
    expect(run('1,,2 , ,3]')).toEqual({ end: 9, count: 3, bad: -1 });
    expect(run(' ]')).toEqual({ end: 1, count: 0, bad: -1 });
  });

  it('stops where the fast path cannot vouch for the text: a comment, hex, a letter', () => {
    for (const t of ['1 2 # c\n 3 ]', '0x1F 2 ]', '1 2a ]', '1 TRUE ]']) expect(t[run(t).end], t).not.toBe(']');
  });

  it('marks a malformed number', () => {
    expect(run('1 1e 2 ]').bad).toBe(2);
    expect(run('1 - 2 ]').bad).toBe(2);
    expect(run('1 . ]').bad).toBe(2);
  });

  it('JSON: one comma between numbers, and JSON\'s own numbers', () => {
    expect(run('1, 2.5,-3e2 ,0]', true)).toEqual({ end: 14, count: 4, bad: -1 });
    for (const t of ['1 2]', '1,,2]', ',1]', '1,]', '+1]', '.5]', '5.]', '01]', '-01]']) {
      const r = run(t, true);
      expect(r.bad >= 0 || t[r.end] !== ']', t).toBe(true);
      expect(() => JSON.parse(`[${t}`), t).toThrow();
    }
    for (const t of ['0]', '-0.5]', '1e5]', '1E+5, 2e-3]']) {
      expect(run(t, true).bad, t).toBe(-1);
      expect(() => JSON.parse(`[${t}`), t).not.toThrow();
    }
  });
});
