import { describe, expect, it } from 'vitest';
import { outOfRange, parseField } from '../../src/x3d/fields.js';

const ok = (type: Parameters<typeof parseField>[0], text: string): unknown => {
  const r = parseField(type, text);
  if (!r.ok) throw new Error(r.reason);
  return r.value;
};
const reason = (type: Parameters<typeof parseField>[0], text: string): string => {
  const r = parseField(type, text);
  if (r.ok) throw new Error(`parsed: ${JSON.stringify(r.value)}`);
  return r.reason;
};

describe('parseField', () => {
  it('reads numbers separated by spaces, commas, tabs and newlines', () => {
    expect(ok('SFVec3f', '1 2.5 -3')).toEqual([1, 2.5, -3]);
    expect(ok('SFVec3f', ' 1,2 ,\n3e2 ')).toEqual([1, 2, 300]);
    expect(ok('MFVec3f', '0 0 0, 1 1 1')).toEqual([0, 0, 0, 1, 1, 1]);
    expect(ok('SFFloat', '.5')).toBe(0.5);
    expect(ok('SFInt32', '0x1F')).toBe(31);
    expect(ok('SFRotation', '0 1 0 3.14')).toEqual([0, 1, 0, 3.14]);
  });

  it('rejects words, NaN, infinities and wrong counts with a reason', () => {
    expect(reason('SFFloat', 'abc')).toBe('"abc" is not a finite number');
    expect(reason('SFFloat', 'NaN')).toBe('"NaN" is not a finite number');
    expect(reason('SFFloat', 'Infinity')).toBe('"Infinity" is not a finite number');
    expect(reason('SFFloat', '1e400')).toBe('"1e400" is not a finite number');
    expect(reason('SFVec3f', '1 2')).toBe('expected 3 numbers, found 2');
    expect(reason('MFVec3f', '1 2 3 4')).toBe('expected a multiple of 3 numbers, found 4');
    expect(reason('SFInt32', '1.5')).toBe('"1.5" is not an integer');
  });

  it('reads booleans in either case, and nothing else', () => {
    expect(ok('SFBool', 'true')).toBe(true);
    expect(ok('SFBool', 'FALSE')).toBe(false);
    expect(reason('SFBool', 'yes')).toBe('"yes" is not true or false');
  });

  it('reads MFString quoted lists with escapes, and a bare word as one string', () => {
    expect(ok('MFString', '"EXAMINE" "ANY"')).toEqual(['EXAMINE', 'ANY']);
    expect(ok('MFString', '"say \\"hi\\"", "a\\\\b"')).toEqual(['say "hi"', 'a\\b']);
    expect(ok('MFString', 'EXAMINE')).toEqual(['EXAMINE']);
    expect(ok('MFString', '')).toEqual([]);
    expect(reason('MFString', '"open')).toBe('unterminated quoted string');
  });

  it('outOfRange finds the first number outside an interval', () => {
    expect(outOfRange([-1, 2, 2], { min: 0, max: Infinity, minOpen: true }, 3)).toBe(-1);
    expect(outOfRange([1, 2, 2], { min: 0, max: Infinity, minOpen: true }, 3)).toBeNull();
    expect(outOfRange(0, { min: 0, max: Infinity, minOpen: true }, 1)).toBe(0);
    expect(outOfRange(1, { min: 0, max: 1 }, 1)).toBeNull();
  });
});
