// The ClassicVRML and JSON parsers on broken input: random scenes written
// out (test/helpers/encodings.ts), then cut, spliced and salted with the
// tokens that trip parsers up. Whatever comes in, the answer is a scene or
// an X3DParseError (or a LimitError) whose line and column are in the text —
// never another exception, never a hang. JSON.parse is the reference for
// JSON: text it refuses is refused. Then the hostile shapes each parser must
// stop early: nesting past maxDepth, values past maxValues, prototypes that
// multiply.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { LimitError } from '../../src/limits.js';
import { NODE_SPECS } from '../../src/x3d/nodes.js';
import { X3DParseError, parseX3D } from '../../src/x3d/parse.js';
import type { XmlElement } from '../../src/x3d/xml.js';
import { toClassic, toJson } from '../helpers/encodings.js';

const FULL = process.env['X3DSVG_PROPERTY_RUNS'] === 'full';
const SALT = ['{', '}', '[', ']', '"', '#', '\\', 'DEF ', 'USE ', 'PROTO ', ' IS ', 'ROUTE ', 'EXTERNPROTO ', '.', ',', '0x1F', '1e', '\n', '\r', 'NULL',
  'TRUE', ':', '"@a":', '"-children":', '-', 'null', '\u0000', '\ufeff', 'Group {', '[ Shape {} ]', '"\\u12', 'é'];

/** A few fixed scenes to break: every geometry node, nested groups, prototypes. */
function base(): XmlElement[] {
  const el = (name: string, attributes: [string, string][] = [], children: XmlElement[] = []): XmlElement => ({ name, attributes, children, line: 0, column: 0 });
  const shapes = [...NODE_SPECS.values()].filter((s) => s.kind === 'geometry')
    .map((g) => el('Shape', [], [el('Appearance', [['containerField', 'appearance']], [el('Material', [['diffuseColor', '1 0 0'], ['containerField', 'material']])]), el(g.name, [['containerField', 'geometry']])]));
  return [el('Transform', [['DEF', 'T'], ['translation', '1 2 3'], ['rotation', '0 1 0 1.5']], shapes), el('WorldInfo', [['title', 'a "q" \\ b'], ['info', '"x" "y"']])];
}

const broken = (text: string): fc.Arbitrary<string> => fc.array(fc.oneof(
  fc.record({ at: fc.nat(text.length), cut: fc.nat(40) }).map(({ at, cut }) => (t: string) => t.slice(0, at) + t.slice(at + cut)),
  fc.record({ at: fc.nat(text.length), salt: fc.constantFrom(...SALT) }).map(({ at, salt }) => (t: string) => t.slice(0, at) + salt + t.slice(at)),
  fc.record({ from: fc.nat(text.length), to: fc.nat(text.length), len: fc.nat(60) }).map(({ from, to, len }) => (t: string) => t.slice(0, to) + t.slice(from, from + len) + t.slice(to)),
), { minLength: 1, maxLength: 4 }).map((edits) => edits.reduce((t, e) => e(t), text));

/** The outcome of parsing: 'ok', or 'refused' with its position checked against the text. */
function outcome(text: string): 'ok' | 'refused' {
  try {
    parseX3D(text, { file: 'f' });
    return 'ok';
  } catch (e) {
    if (e instanceof LimitError) return 'refused';
    if (!(e instanceof X3DParseError)) throw new Error(`not an X3DParseError: ${String(e)}\n${JSON.stringify(text)}`);
    const lines = text.split(/\r\n|\r|\n/);
    expect(e.line, e.message).toBeGreaterThanOrEqual(1);
    expect(e.line, e.message).toBeLessThanOrEqual(lines.length);
    expect(e.column, e.message).toBeGreaterThanOrEqual(1);
    expect(e.column, e.message).toBeLessThanOrEqual((lines[e.line - 1]?.length ?? 0) + 1);
    expect(e.message.startsWith(`f:${e.line}:${e.column}: `)).toBe(true);
    return 'refused';
  }
}

describe('broken ClassicVRML and JSON', () => {
  it('ClassicVRML: a scene or a positioned X3DParseError, whatever the damage', () => {
    const text = toClassic(base());
    const seen = { ok: 0, refused: 0 };
    fc.assert(fc.property(broken(text), (t) => { seen[outcome(t)]++; }), { numRuns: FULL ? 20_000 : 1500, seed: 20261225 });
    expect(seen.ok).toBeGreaterThan(20);
    expect(seen.refused).toBeGreaterThan(200);
  });

  it('JSON: a scene or a positioned X3DParseError; what JSON.parse refuses is refused', () => {
    const text = toJson(base());
    const seen = { ok: 0, refused: 0 };
    fc.assert(fc.property(broken(text), (t) => {
      const r = outcome(t);
      seen[r]++;
      let valid = true;
      // a byte order mark before the text is the file's, not the JSON's (parseX3D drops it)
      try { JSON.parse(t.replace(/^\ufeff/, '')); } catch { valid = false; }
      if (!valid) expect(r, t).toBe('refused');
    }), { numRuns: FULL ? 20_000 : 1500, seed: 20261225 });
    expect(seen.ok).toBeGreaterThan(20);
    expect(seen.refused).toBeGreaterThan(200);
  });
});

describe('hostile ClassicVRML and JSON stop at the limits', () => {
  const refusal = (text: string, options = {}): string => {
    try {
      parseX3D(text, { file: 'f', ...options });
    } catch (e) {
      if (e instanceof X3DParseError || e instanceof LimitError) return e.message;
      throw e;
    }
    return 'no refusal';
  };

  it('nesting far past maxDepth, in nodes, lists and arrays', () => {
    const deep = 200_000;
    expect(refusal(`#X3D V3.3 utf8\n${'Group { children [ '.repeat(deep)}`)).toMatch(/nodes are nested deeper than the limit of 512 \(maxDepth\)/);
    expect(refusal(`{"X3D":{"Scene":{"-children":[${'{"Group":{"-children":['.repeat(deep)}`)).toMatch(/elements are nested deeper than the limit of 512 \(maxDepth\)/);
    expect(refusal(`{"X3D":{"Scene":{"-children":[{"Group":{"@a":${'['.repeat(deep)}`)).toMatch(/holds values, not arrays|nested deeper/);
    expect(refusal(`{"X3D":{"Scene":${'{"a":'.repeat(deep)}`)).toMatch(/elements are nested deeper than the limit of 512 \(maxDepth\)/);
    expect(refusal(`{"X3D":{"x":${'{"#c":'.repeat(deep)}`)).toMatch(/objects and arrays are nested deeper than the limit of 2,056 \(4 × maxDepth \+ 8\)/);
  });

  it('values past maxValues, in known and unknown fields', () => {
    const many = '1 '.repeat(2000);
    expect(refusal(`#X3D V3.3 utf8\nCoordinate { point [ ${many} ] }`, { maxValues: 1000 })).toMatch(/holds more than the limit of 1,000 values \(maxValues\)/);
    expect(refusal(`#X3D V3.3 utf8\nWobble { point [ ${many} ] }`, { maxValues: 1000 })).toMatch(/maxValues/);
    expect(refusal(`#X3D V3.3 utf8\nWobble { point ${many} }`, { maxValues: 1000 })).toMatch(/maxValues/);
    expect(refusal(`{"X3D":{"Scene":{"-children":[{"Coordinate":{"@point":[${'1,'.repeat(2000)}1]}}]}}}`, { maxValues: 1000 })).toMatch(/maxValues/);
  });

  it('elements past maxElements', () => {
    expect(refusal(`#X3D V3.3 utf8\n${'Group {} '.repeat(2000)}`, { maxElements: 1000 })).toMatch(/more than the limit of 1,000 nodes and statements \(maxElements\)/);
    expect(refusal(`{"X3D":{"Scene":{"-children":[${Array(2000).fill('{"Group":{}}').join(',')}]}}}`, { maxElements: 1000 })).toMatch(/more than the limit of 1,000 elements \(maxElements\)/);
  });

  it('a ClassicVRML prototype bomb: ten levels of ten instances', () => {
    let text = '#X3D V3.3 utf8\nPROTO P0 [] { Shape { geometry Box {} } }\n';
    for (let k = 1; k <= 10; k++) text += `PROTO P${k} [] { Group { children [ ${`P${k - 1} {} `.repeat(10)}] } }\n`;
    expect(refusal(`${text}P10 {}`)).toMatch(/prototype instances expand to more than the limit of 1,000,000 elements \(maxElements\)/);
  });
});
