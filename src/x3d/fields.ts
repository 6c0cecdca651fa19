/**
 * X3D field types (ISO/IEC 19775-1 clause 5) as they are written in the XML
 * encoding (ISO/IEC 19776-1 clause 5): numbers separated by whitespace or
 * commas, booleans as true/false, MFString as a list of quoted strings.
 *
 * `parseField` never throws: it returns either a value or a short reason the
 * text is not a value of that type, so the caller can warn and fall back to
 * the field's default.
 */

export type FieldType =
  | 'SFBool' | 'SFInt32' | 'SFFloat' | 'SFDouble' | 'SFTime' | 'SFString'
  | 'SFVec2f' | 'SFVec3f' | 'SFVec3d' | 'SFRotation' | 'SFColor' | 'SFColorRGBA'
  | 'MFBool' | 'MFInt32' | 'MFFloat' | 'MFDouble' | 'MFString'
  | 'MFVec2f' | 'MFVec3f' | 'MFVec3d' | 'MFRotation' | 'MFColor' | 'MFColorRGBA'
  | 'SFImage' | 'SFNode' | 'MFNode';

export type FieldValue = boolean | number | string | number[] | string[] | boolean[];

export type ParseResult =
  | { ok: true; value: FieldValue; /** Entries only: the first token that is not a valid integer, and how many. */ bad?: string; badCount?: number }
  | { ok: false; reason: string };

/** How many numbers make one value of a numeric field type (0: not numeric). */
const TUPLE: Partial<Record<FieldType, number>> = {
  SFInt32: 1, SFFloat: 1, SFDouble: 1, SFTime: 1,
  SFVec2f: 2, SFVec3f: 3, SFVec3d: 3, SFRotation: 4, SFColor: 3, SFColorRGBA: 4,
  MFInt32: 1, MFFloat: 1, MFDouble: 1,
  MFVec2f: 2, MFVec3f: 3, MFVec3d: 3, MFRotation: 4, MFColor: 3, MFColorRGBA: 4,
};

export function tupleSize(type: FieldType): number {
  return TUPLE[type] ?? 0;
}

export function isMulti(type: FieldType): boolean {
  return type.charCodeAt(0) === 77; // 'M'
}

/**
 * Separates the values of a field: a comma or white space — every
 * character JavaScript's \s matches, so U+00A0 and the other spaces too
 * (the scan that counts values, ./xml.ts, uses the same test).
 */
export const separatesValues = (c: number): boolean => c === 44 || (c <= 32 ? c === 32 || (c >= 9 && c <= 13)
  : c === 0xa0 || c === 0x1680 || (c >= 0x2000 && c <= 0x200a) || c === 0x2028 || c === 0x2029
    || c === 0x202f || c === 0x205f || c === 0x3000 || c === 0xfeff);

/** Splits on white space and commas, dropping empty pieces. */
function tokens(text: string): string[] {
  const out: string[] = [];
  for (let i = 0, n = text.length; i < n;) {
    while (i < n && separatesValues(text.charCodeAt(i))) i++;
    const a = i;
    while (i < n && !separatesValues(text.charCodeAt(i))) i++;
    if (i > a) out.push(text.slice(a, i));
  }
  return out;
}

// A hexadecimal integer as X3D allows (decimals are told by isDecimal; no NaN, no Infinity words).
// Each part can match only one way, so a long run of digits cannot make it backtrack.
const HEX = /^[+-]?0[xX][0-9a-fA-F]+$/;

/**
 * Whether a token is a plain decimal number — [+-] digits [. digits] [e [+-] digits],
 * or .digits — checked by its characters (the regular expression's job,
 * done in a loop: a field can hold millions of tokens). Hexadecimal
 * tokens take the regular expression.
 */
function isDecimal(tok: string): boolean {
  const n = tok.length;
  let i = 0, c = tok.charCodeAt(0);
  if (c === 43 || c === 45) c = tok.charCodeAt(++i);
  let digits = 0;
  while (c >= 48 && c <= 57) { digits++; c = tok.charCodeAt(++i); }
  if (c === 46) {
    c = tok.charCodeAt(++i);
    while (c >= 48 && c <= 57) { digits++; c = tok.charCodeAt(++i); }
  }
  if (digits === 0) return false;
  if (c === 101 || c === 69) {
    c = tok.charCodeAt(++i);
    if (c === 43 || c === 45) c = tok.charCodeAt(++i);
    let e = 0;
    while (c >= 48 && c <= 57) { e++; c = tok.charCodeAt(++i); }
    if (e === 0) return false;
  }
  return i === n;
}

/** A token's value as X3D reads it (decimal or hexadecimal), or NaN when it is not a number. */
function valueOf(tok: string): number {
  return isDecimal(tok) ? Number(tok) : HEX.test(tok) ? parseInt(tok, 16) : NaN;
}

/**
 * Largest magnitude of a 32-bit float: the single-precision field types
 * (ISO/IEC 19775-1 5.3: SFFloat, SFVec3f, SFColor …) hold nothing beyond it,
 * and a value past it (1e308) would overflow the pipeline's arithmetic.
 */
const FLOAT32_MAX = 3.4028234663852886e38;
const SINGLE: ReadonlySet<FieldType> = new Set<FieldType>([
  'SFFloat', 'MFFloat', 'SFVec2f', 'MFVec2f', 'SFVec3f', 'MFVec3f', 'SFRotation', 'MFRotation',
  'SFColor', 'MFColor', 'SFColorRGBA', 'MFColorRGBA',
]);

function parseNumber(tok: string, integer: boolean): number | null {
  const v = valueOf(tok);
  if (!Number.isFinite(v)) return null;
  if (integer && (!Number.isInteger(v) || v < -2147483648 || v > 2147483647)) return null;
  return v;
}

/**
 * The numbers of a numeric field, read straight from the text (no list of
 * token strings, which for a field of millions of values would cost far
 * more than the numbers). Strict: the first token that is not a number of
 * the type is returned instead. Entries: a token that is not a number is
 * NaN, and a number outside the type's range or not whole is kept as it
 * is, for the node to judge entry by entry (index lists: ./indices.ts);
 * `bad` then counts them and names the first.
 */
function numbers(text: string, integer: boolean, entries: boolean): { nums: number[]; bad: string | null; badCount: number } {
  const nums: number[] = [];
  let bad: string | null = null, badCount = 0;
  for (let i = 0, n = text.length; i < n;) {
    while (i < n && separatesValues(text.charCodeAt(i))) i++;
    const a = i;
    while (i < n && !separatesValues(text.charCodeAt(i))) i++;
    if (i === a) break;
    const tok = text.slice(a, i);
    let v = parseNumber(tok, integer);
    if (v === null) {
      if (!entries) return { nums, bad: tok, badCount: 1 };
      const loose = valueOf(tok);
      v = Number.isFinite(loose) ? loose : NaN;
      bad ??= tok;
      badCount++;
    }
    nums.push(v);
  }
  return { nums, bad, badCount };
}

function parseBool(tok: string): boolean | null {
  // The XML encoding writes true/false; VRML's TRUE/FALSE is common in files
  // converted from VRML, so case is not held against the author.
  const t = tok.toLowerCase();
  if (t === 'true') return true;
  if (t === 'false') return false;
  return null;
}

/** One string as an item of an MFString in XML: quoted, with \" and \\ escaped (the inverse of parseMFString). */
export function quoteString(s: string): string {
  return `"${s.replace(/[\\"]/g, (c) => `\\${c}`)}"`;
}

/**
 * MFString in XML: `"EXAMINE" "ANY"` with \" and \\ escapes inside quotes.
 * A value with no quotes at all is taken as one string, as browsers do.
 */
function parseMFString(text: string): ParseResult {
  const s = text.trim();
  if (s === '') return { ok: true, value: [] };
  if (s[0] !== '"') return { ok: true, value: [s] };
  const out: string[] = [];
  let i = 0;
  while (i < s.length) {
    const c = s[i]!;
    if (c === ' ' || c === '\t' || c === '\n' || c === '\r' || c === ',') { i++; continue; }
    if (c !== '"') return { ok: false, reason: `expected a quoted string at character ${i + 1}` };
    let j = i + 1;
    let str = '';
    while (j < s.length && s[j] !== '"') {
      if (s[j] === '\\' && j + 1 < s.length) { str += s[j + 1]; j += 2; } else { str += s[j]; j++; }
    }
    if (j >= s.length) return { ok: false, reason: 'unterminated quoted string' };
    out.push(str);
    i = j + 1;
  }
  return { ok: true, value: out };
}

/**
 * SFImage (5.3.6): width, height and components, then one whole number per
 * pixel, often hexadecimal (0xFF00FF). A pixel of four components fills 32
 * bits, past SFInt32's range, so the numbers are read as unsigned.
 */
function parseImage(text: string): ParseResult {
  const { nums, bad } = numbers(text, false, false);
  if (bad !== null) return { ok: false, reason: `"${bad}" is not a whole number` };
  for (const v of nums) {
    if (!Number.isInteger(v) || v < 0 || v > 0xffffffff) return { ok: false, reason: `${v} is not a whole number from 0 to 0xFFFFFFFF` };
  }
  if (nums.length < 3) return { ok: false, reason: `expected width, height and components, found ${nums.length} number(s)` };
  return { ok: true, value: nums };
}

/**
 * `entries`: an MFInt32 index list, whose entries are judged one by one by
 * the node that holds it — an entry that is not an int32 does not cost the
 * whole list (see numbers()).
 */
export function parseField(type: FieldType, text: string, entries = false): ParseResult {
  switch (type) {
    case 'SFString':
      return { ok: true, value: text };
    case 'MFString':
      return parseMFString(text);
    case 'SFBool': {
      const t = tokens(text);
      if (t.length !== 1) return { ok: false, reason: 'expected true or false' };
      const b = parseBool(t[0]!);
      return b === null ? { ok: false, reason: `"${t[0]}" is not true or false` } : { ok: true, value: b };
    }
    case 'MFBool': {
      const out: boolean[] = [];
      for (const tok of tokens(text)) {
        const b = parseBool(tok);
        if (b === null) return { ok: false, reason: `"${tok}" is not true or false` };
        out.push(b);
      }
      return { ok: true, value: out };
    }
    case 'SFNode':
    case 'MFNode':
      return { ok: false, reason: 'node fields are given as child elements, not attributes' };
    case 'SFImage':
      return parseImage(text);
    default: {
      const n = TUPLE[type]!;
      const integer = type === 'SFInt32' || type === 'MFInt32';
      const { nums, bad, badCount } = numbers(text, integer, entries && type === 'MFInt32');
      if (bad !== null && !entries) return { ok: false, reason: `"${bad}" is not ${integer ? 'an integer' : 'a finite number'}` };
      if (SINGLE.has(type)) {
        for (const v of nums) if (Math.abs(v) > FLOAT32_MAX) return { ok: false, reason: `${v} is beyond what a 32-bit float holds (±3.4e38)` };
      }
      if (!isMulti(type)) {
        if (nums.length !== n) {
          return { ok: false, reason: `expected ${n} number${n > 1 ? 's' : ''}, found ${nums.length}` };
        }
        return { ok: true, value: n === 1 ? nums[0]! : nums };
      }
      if (nums.length % n !== 0) {
        return { ok: false, reason: `expected a multiple of ${n} numbers, found ${nums.length}` };
      }
      return bad === null ? { ok: true, value: nums } : { ok: true, value: nums, bad, badCount };
    }
  }
}

/** An allowed interval for every number of a field, e.g. (0,∞) or [0,1]. */
export interface Range {
  min: number;
  max: number;
  minOpen?: boolean;
  maxOpen?: boolean;
  /** Only check components [from, to) of each tuple (SFRotation: the angle is free). */
  components?: readonly [number, number];
}

export function rangeText(r: Range): string {
  const hi = r.max === Infinity ? '∞' : String(r.max);
  return `${r.minOpen ? '(' : '['}${r.min}, ${hi}${r.maxOpen || r.max === Infinity ? ')' : ']'}`;
}

/** Returns the first number outside the range, or null when all are inside. */
export function outOfRange(value: FieldValue, range: Range, tuple: number): number | null {
  const values = typeof value === 'number' ? [value] : Array.isArray(value) ? value : [];
  const [from, to] = range.components ?? [0, tuple || 1];
  for (let i = 0; i < values.length; i++) {
    const k = i % (tuple || 1);
    if (k < from || k >= to) continue;
    const v = values[i] as number;
    if (typeof v !== 'number') continue;
    if (range.minOpen ? v <= range.min : v < range.min) return v;
    if (range.maxOpen ? v >= range.max : v > range.max) return v;
  }
  return null;
}
