// Random scene graphs, written out in XML, ClassicVRML and JSON, parse back
// to the same graph with the same warnings (fast-check, seeded). The nodes
// are drawn from the reader's node table, with random values for random
// fields of every type — strings with quotes, backslashes, #, braces and
// non-ASCII text, booleans, numbers in several forms — and random nodes in
// their node fields. The full run (`npm run test:properties`) checks more.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { quoteString, type FieldType } from '../../src/x3d/fields.js';
import type { X3DScene } from '../../src/x3d/graph.js';
import { NODE_SPECS, type FieldSpec, type NodeKind } from '../../src/x3d/nodes.js';
import { parseX3D } from '../../src/x3d/parse.js';
import type { XmlElement } from '../../src/x3d/xml.js';
import { toClassic, toJson, toXml } from '../helpers/encodings.js';

const FULL = process.env['X3DSVG_PROPERTY_RUNS'] === 'full';
const SEED = Number(process.env['X3DSVG_PROPERTY_SEED'] ?? 20261225);

// numbers as all three encodings may write them
const NUMBER = fc.constantFrom('0', '1', '-1', '0.5', '-2.25', '3', '1e-3', '12.5', '100', '-0.001', '7', '2.5E+2');
const CHARS = fc.constantFrom('a', 'Z', ' ', '"', '\\', '#', '{', '}', '[', ',', '&', '<', "'", 'é', '中', '9', '.');
const STRING = fc.array(CHARS, { maxLength: 8 }).map((c) => c.join(''));
const TUPLE: Partial<Record<FieldType, number>> = {
  SFVec2f: 2, SFVec3f: 3, SFVec3d: 3, SFRotation: 4, SFColor: 3, SFColorRGBA: 4,
  MFVec2f: 2, MFVec3f: 3, MFVec3d: 3, MFRotation: 4, MFColor: 3, MFColorRGBA: 4,
};

/** A random value of a field, as the XML encoding writes it. */
function valueOf(type: FieldType): fc.Arbitrary<string> {
  const n = TUPLE[type];
  switch (type) {
    case 'SFBool': return fc.constantFrom('true', 'false');
    case 'MFBool': return fc.array(fc.constantFrom('true', 'false'), { maxLength: 4 }).map((b) => b.join(' '));
    case 'SFString': return STRING.filter((s) => s.trim() === s);
    case 'MFString': return fc.array(STRING, { maxLength: 3 }).map((items) => items.map(quoteString).join(' '));
    case 'SFInt32': return fc.integer({ min: -5, max: 20 }).map(String);
    case 'MFInt32': return fc.array(fc.integer({ min: -1, max: 9 }), { maxLength: 8 }).map((v) => v.join(' '));
    case 'SFFloat': case 'SFDouble': case 'SFTime': return NUMBER;
    case 'MFFloat': case 'MFDouble': return fc.array(NUMBER, { maxLength: 6 }).map((v) => v.join(' '));
    // width, height, components, then a pixel each (hexadecimal or decimal); now and then a count that is wrong
    case 'SFImage': return fc.tuple(fc.integer({ min: 0, max: 2 }), fc.integer({ min: 0, max: 2 }), fc.integer({ min: 1, max: 4 }), fc.integer({ min: -1, max: 1 }))
      .chain(([w, h, c, off]) => fc.array(fc.constantFrom('0xFF00FF', '0x80', '255', '0', '0xFFFFFFFF'), { minLength: Math.max(0, w * h + (off > 0 ? 0 : off)), maxLength: Math.max(0, w * h + (off > 0 ? 0 : off)) })
        .map((px) => [w, h, c, ...px].join(' ')));
    default:
      if (n === undefined) return fc.constant('');
      if (type.startsWith('SF')) return fc.array(NUMBER, { minLength: n, maxLength: n }).map((v) => v.join(' '));
      return fc.array(fc.array(NUMBER, { minLength: n, maxLength: n }), { maxLength: 4 }).map((v) => v.map((t) => t.join(' ')).join(', '));
  }
}

const specsOf = (kind: NodeKind) => [...NODE_SPECS.values()].filter((s) => s.kind === kind);
const DEFS = fc.option(fc.constantFrom('A', 'B', 'node_1', 'Ünï'), { freq: 4 });

/** A random node of `kind`, nested at most `depth` deep. */
function nodeOf(kind: NodeKind, depth: number, container: string | null): fc.Arbitrary<XmlElement> {
  const specs = specsOf(kind);
  return fc.constantFrom(...specs).chain((spec) => {
    const plain = spec.fields.filter((f) => f.type !== 'SFNode' && f.type !== 'MFNode');
    const nodal = depth > 0 ? spec.fields.filter((f) => (f.type === 'SFNode' || f.type === 'MFNode') && f.accepts && specsOf(f.accepts).length > 0) : [];
    return fc.record({
      def: DEFS,
      values: fc.subarray(plain, { maxLength: Math.min(4, plain.length) }).chain((fs: FieldSpec[]) => fc.tuple(...fs.map((f) => valueOf(f.type).map((v) => [f.name, v] as [string, string])))),
      nodes: fc.subarray(nodal, { maxLength: Math.min(2, nodal.length) }).chain((fs: FieldSpec[]) => fc.tuple(...fs.map((f) => (f.type === 'MFNode'
        ? fc.array(nodeOf(f.accepts!, depth - 1, f.name), { maxLength: 2 })
        : nodeOf(f.accepts!, depth - 1, f.name).map((x) => [x]))))),
    }).map(({ def, values, nodes }): XmlElement => ({
      name: spec.name,
      attributes: [...(def !== null ? [['DEF', def] as [string, string]] : []), ...values, ...(container ? [['containerField', container] as [string, string]] : [])],
      children: nodes.flat(),
      line: 0,
      column: 0,
    }));
  });
}

const SCENE = fc.array(nodeOf('child', 3, null), { minLength: 1, maxLength: 4 });

const graph = (s: X3DScene): unknown => JSON.parse(JSON.stringify(s.children, (k, v) => (k === 'line' || k === 'column' ? undefined : v)));
const said = (s: X3DScene): unknown => s.warnings.map((w) => [w.code, w.node, w.field ?? '', w.message, w.count ?? 1]);

describe('one scene in three encodings', () => {
  it('XML, ClassicVRML and JSON parse to the same graph, with the same warnings', () => {
    fc.assert(fc.property(SCENE, (scene) => {
      const xml = parseX3D(toXml(scene), { parser: 'xml' });
      for (const [name, text] of [['ClassicVRML', toClassic(scene)], ['JSON', toJson(scene)]] as const) {
        const other = parseX3D(text);
        expect(graph(other), `${name}:\n${text}`).toEqual(graph(xml));
        expect(said(other), `${name}:\n${text}`).toEqual(said(xml));
      }
    }), { numRuns: FULL ? 3000 : 150, seed: SEED });
  }, FULL ? 3_600_000 : 120_000);

  it('the writers cover every node type and field type of the table', () => {
    // the property above can only be as wide as its nodes: every child, geometry and property node is among them
    const kinds = new Set<NodeKind>(['child']);
    for (const spec of NODE_SPECS.values()) for (const f of spec.fields) if (f.accepts && specsOf(f.accepts).length > 0) kinds.add(f.accepts);
    const reached = [...NODE_SPECS.values()].filter((s) => kinds.has(s.kind)).map((s) => s.name);
    expect(reached.length).toBe(NODE_SPECS.size);
    const types = new Set([...NODE_SPECS.values()].flatMap((s) => s.fields.map((f) => f.type)));
    for (const t of types) if (t !== 'SFNode' && t !== 'MFNode') expect(fc.sample(valueOf(t), { numRuns: 3, seed: 1 }).some((v) => v !== ''), t).toBe(true);
  });
});
