// X3D JSON (ISO/IEC 19776-5) through x3d/json.ts: its rules against the XML
// text that says the same, and every error with its line and column.
import { describe, expect, it } from 'vitest';
import type { ShapeNode, TransformNode, X3DScene } from '../../src/x3d/graph.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { graphOf, parseErrorOf } from '../helpers/parse.js';

const json = (scene: unknown, head?: unknown): X3DScene =>
  parseX3D(JSON.stringify({ X3D: { encoding: 'UTF-8', '@profile': 'Interchange', '@version': '4.0', ...(head ? { head } : {}), Scene: scene } }, null, 2), { file: 'f.x3dj' });
const xml = (body: string): X3DScene => parseX3D(`<X3D profile="Interchange" version="4.0"><Scene>${body}</Scene></X3D>`, { parser: 'xml' });
const graph = graphOf;
const error = (text: string) => parseErrorOf(text, { file: 'f.json' });


describe('X3D JSON', () => {
  it('reads fields, node fields and statements as the XML encoding of the same scene', () => {
    const a = json({
      '-children': [
        { '#comment': 'a comment among the nodes' },
        { Transform: { '@DEF': 'T', '@translation': [1, 2, 3], '-children': [
          { Shape: { '-appearance': { Appearance: { '-material': { Material: { '@diffuseColor': [1, 0, 0], '@transparency': 0.5 } } } },
            '-geometry': { Text: { '@string': ['say "hi"', 'a\\b'], '@solid': true } } } },
          { Group: { '@USE': 'T_none' } },
        ] } },
        { ROUTE: { '@fromNode': 'T', '@fromField': 'translation', '@toNode': 'T', '@toField': 'set_translation' } },
      ],
    });
    const b = xml(`<Transform DEF="T" translation="1 2 3"><Shape><Appearance><Material diffuseColor="1 0 0" transparency="0.5"/></Appearance>
      <Text string='"say \\"hi\\"" "a\\\\b"' solid="true"/></Shape><Group USE="T_none"/></Transform>
      <ROUTE fromNode="T" fromField="translation" toNode="T" toField="set_translation"/>`);
    expect(graph(a)).toEqual(graph(b));
    expect(a.warnings.map((w) => w.message)).toEqual(b.warnings.map((w) => w.message));
    expect(a.encoding).toBe('json');
    expect(((a.children[0] as TransformNode).children[0] as ShapeNode).geometry).toMatchObject({ string: ['say "hi"', 'a\\b'] });
  });

  it('head: meta, component and unit; the profile and version', () => {
    const s = json({ '-children': [] }, { meta: [{ '@name': 'title', '@content': 'T' }, { '@name': 'creator', '@content': 'me' }], component: [{ '@name': 'Core', '@level': 1 }] });
    expect(s.meta).toEqual({ title: 'T', creator: 'me' });
    expect([s.profile, s.version]).toEqual(['Interchange', '4.0']);
  });

  it('numbers keep their text; \\u escapes and null read as JSON says', () => {
    const s = json({ '-children': [{ WorldInfo: { '@title': 'caf\u00e9 \\u00e9', '@info': ['1e-3'] } }, { Shape: { '-geometry': { Sphere: { '@radius': 1e-3 } }, '-appearance': null } }] });
    expect(s.children[0]).toMatchObject({ title: 'café \\u00e9', info: ['1e-3'] });
    const text = '{"X3D":{"Scene":{"-children":[{"WorldInfo":{"@title":"\\u0041\\n"}},{"Shape":{"-geometry":{"Sphere":{"@radius":2.5E+1}}}}]}}}';
    const t = parseX3D(text);
    expect(t.children[0]).toMatchObject({ title: 'A\n' });
    expect((t.children[1] as ShapeNode).geometry).toMatchObject({ radius: 25 });
  });

  it('refuses with the line and column of what is wrong', () => {
    const cases: [string, number, number, RegExp][] = [
      ['{ "X3D": { "Scene": { "-children": [ { "Shape": {} } ] } }', 1, 59, /expected ',' or '}' in the object, found the end/],
      ['{ "X3D": {\n  "Scene": { "-children": [ { "Shape": { "@x": { } } } ] } } }', 2, 48, /field "x" holds a value, not an object/],
      ['{ "X3D": {\n  "Scene": { "-children": [ 7 ] } } }', 2, 29, /holds node objects, found '7/],
      ['{ "X3D": { "Scene": { "-children": [ { "Shape": { "@a": tru } } ] } } }', 1, 57, /expected a value of field "a"/],
      ['{ "X3D": { "Scene": { "-children": [ { "WorldInfo": { "@title": "a\\qb" } } ] } } }', 1, 67, /'\\q' is not an escape of JSON/],
      ['{ "X3D": { "Scene": "x" } }', 1, 21, /"Scene" holds an object or an array of objects/],
      ['{ "X3D": { } } x', 1, 16, /text after the end of the document/],
      ['{ "x3d": { } }', 1, 1, /the document has no "X3D" object/],
      ['{ "X3D": { "Scene": { "-children": [ { "WorldInfo": { "@title": "a\nb" } } ] } } }', 1, 67, /a control character inside a string/],
    ];
    for (const [text, line, column, message] of cases) {
      const e = error(text);
      expect(e.message, text).toMatch(message);
      expect([e.line, e.column], `${text}: ${e.message}`).toEqual([line, column]);
    }
  });

  it('nodes nest as deep as in XML: maxDepth counts elements, not JSON\'s objects and arrays', () => {
    const deep = (n: number, open: (k: number) => string, close: string) => `${Array.from({ length: n }, (_, k) => open(k)).join('')}${close.repeat(n)}`;
    const json = `{"X3D":{"Scene":{"-children":[${deep(400, () => '{"Group":{"-children":[', ']}}')}]}}}`;
    const x = `<X3D><Scene>${'<Group>'.repeat(400)}${'</Group>'.repeat(400)}</Scene></X3D>`;
    expect(graph(parseX3D(json))).toEqual(graph(xml(x.slice(12, -14))));
  });

  it('elements carry the line and column of their type key', () => {
    const s = parseX3D('{ "X3D": { "Scene": { "-children": [\n  { "Shape": {\n    "-geometry": { "Box": { "@size": [1, 2] } } } } ] } } }');
    expect(s.warnings[0]).toMatchObject({ code: 'bad-value', node: 'Box', line: 3, column: 20 });
  });
});
