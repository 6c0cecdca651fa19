import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import type { ShapeNode, SphereNode, TransformNode } from '../../src/x3d/graph.js';
import { X3DParseError } from '../../src/x3d/parse.js';
import { BOTH, parseDom, parseXml, x3d } from '../helpers/parse.js';
import { NODE_SPECS } from '../../src/x3d/nodes.js';
import { X3D4_NODES } from '../../src/x3d/x3d4-nodes.js';

function parseError(fn: () => unknown): X3DParseError {
  try {
    fn();
  } catch (e) {
    if (e instanceof X3DParseError) return e;
    throw e;
  }
  throw new Error('no error was thrown');
}

describe.each(BOTH)('parseX3D with %s', (_name, parse) => {
  it('reads nodes, fields and spec defaults into a typed graph', () => {
    const s = parse(x3d(`<Transform translation="1 2 3"><Shape>
      <Appearance><Material diffuseColor="1 0 0"/></Appearance><Sphere radius="2"/></Shape></Transform>`));
    expect(s.warnings).toEqual([]);
    const t = s.children[0] as TransformNode;
    expect(t.nodeType).toBe('Transform');
    expect(t.translation).toEqual([1, 2, 3]);
    expect(t.rotation).toEqual([0, 0, 1, 0]);
    expect(t.scale).toEqual([1, 1, 1]);
    const shape = t.children[0] as ShapeNode;
    expect(shape.appearance?.material?.diffuseColor).toEqual([1, 0, 0]);
    expect(shape.appearance?.material?.ambientIntensity).toBe(0.2);
    expect(shape.geometry).toMatchObject({ nodeType: 'Sphere', radius: 2, solid: true, line: 4 });
  });

  it('reports malformed XML with line and column', () => {
    const e = parseError(() => parse('<X3D>\n<Scene>\n  <Shape></Scene>\n</X3D>', { file: 'bad.x3d' }));
    expect(e.line).toBe(3);
    expect(e.column).toBeGreaterThan(0);
    expect(e.message).toMatch(/^bad\.x3d:3:\d+: malformed XML: /);
  });

  it('reports a root other than <X3D> at the root', () => {
    const e = parseError(() => parse('<?xml version="1.0"?>\n<svg><g/></svg>', { file: 'a.svg' }));
    expect([e.line, e.column]).toEqual([2, 1]);
    expect(e.message).toBe('a.svg:2:1: the root element is <svg>; an X3D document starts with <X3D>');
  });

  it.each([
    ['a boolean attribute with no value', '<X3D><Scene><Shape><Box solid/></Shape></Scene></X3D>'],
    ['a raw & in a value', '<X3D><Scene><WorldInfo title="a & b"/></Scene></X3D>'],
    ['a raw < in a value', '<X3D><Scene><WorldInfo title="a < b"/></Scene></X3D>'],
    ['an undefined entity', '<X3D><Scene><WorldInfo title="&foo;"/></Scene></X3D>'],
    ['an entity declaration', '<!DOCTYPE X3D [<!ENTITY s "1 1 1">]><X3D><Scene><Shape><Box size="&s;"/></Shape></Scene></X3D>'],
    ['nesting beyond maxDepth', `<X3D><Scene>${'<Group>'.repeat(600)}${'</Group>'.repeat(600)}</Scene></X3D>`],
  ])('rejects %s as malformed (regression: the Node front end accepted it)', (_what, text) => {
    const e = parseError(() => parse(text, { file: 'm.x3d' }));
    expect(e.line).toBe(1);
    expect(e.column).toBeGreaterThan(1);
  });

  it('accepts nesting up to maxDepth (regression: the Node front end stopped at 100)', () => {
    const s = parse(`<X3D><Scene>${'<Group>'.repeat(300)}<Shape><Box/></Shape>${'</Group>'.repeat(300)}</Scene></X3D>`);
    expect(s.warnings).toEqual([]);
    expect(s.children).toHaveLength(1);
  });

  it('reports an empty document', () => {
    expect(parseError(() => parse('  \n')).reason).toBe('the document is empty');
  });

  it('warns about a bad value, names node, field and line, and uses the default', () => {
    const s = parse(x3d('<Shape>\n<Sphere radius="abc"/>\n</Shape>\n<Shape><Box size="-1 2 2"/></Shape>\n<Shape><Cone height="NaN"/></Shape>'));
    const [a, b, c] = s.warnings;
    expect(a).toMatchObject({ code: 'bad-value', node: 'Sphere', field: 'radius', line: 4 });
    expect(a!.message).toBe('field \'radius\' of <Sphere>: "abc" is not a finite number (SFFloat); the default 1 is used');
    expect(b).toMatchObject({ code: 'out-of-range', node: 'Box', field: 'size', line: 6 });
    expect(b!.message).toBe('field \'size\' of <Box>: -1 is outside (0, ∞); the default "2 2 2" is used');
    expect(c).toMatchObject({ code: 'bad-value', node: 'Cone', field: 'height', line: 7 });
    const shapes = s.children as ShapeNode[];
    expect((shapes[0]!.geometry as SphereNode).radius).toBe(1);
    expect(shapes[1]!.geometry).toMatchObject({ size: [2, 2, 2] });
  });

  it('warns once per unsupported node type, counts them, and keeps the rest', () => {
    const s = parse(x3d(`<Shape><Arc2D radius="2"/></Shape>\n<Shape><Arc2D/></Shape>\n<Shape><Box/></Shape>\n<Frobnicate/>`));
    const kinds = s.warnings.map((w) => [w.code, w.node, w.count]);
    expect(kinds).toEqual([['unsupported-node', 'Arc2D', 2], ['unknown-node', 'Frobnicate', 1]]);
    expect(s.warnings[0]!.message).toBe('<Arc2D> (X3D node) is not supported yet; it is skipped (2 in the file)');
    expect(s.warnings[0]!.line).toBe(3);
    expect((s.children[2] as ShapeNode).geometry?.nodeType).toBe('Box');
  });

  it('knows every X3D 4.0 node: one it does not draw is unsupported, never "not an X3D node"', () => {
    const names = Object.keys(X3D4_NODES);
    expect(names.length).toBe(260);
    // nodes of every component, the 4.0 additions among them
    for (const n of ['SphereSensor', 'ViewpointGroup', 'BallJoint', 'PhysicalMaterial', 'Gain', 'HAnimMotion', 'TextureProjector']) {
      expect(names, n).toContain(n);
    }
    const s = parse(x3d(names.filter((n) => !NODE_SPECS.has(n)).map((n) => `<${n}/>`).join('')));
    expect(s.warnings.filter((w) => w.code === 'unknown-node')).toEqual([]);
    expect(s.warnings.find((w) => w.node === 'ViewpointGroup')?.message).toBe('<ViewpointGroup> (X3D node) is not supported yet; it is skipped');
  });

  it('names a field that is read but not drawn once per node type, with how many times the file gives it', () => {
    const group = '<Transform bboxDisplay="true"><Shape><Box/></Shape></Transform>';
    const s = parse(x3d(group + group + group + '<Group bboxDisplay="true"/>'));
    const fields = s.warnings.filter((w) => w.code === 'unsupported-field').map((w) => [w.node, w.field, w.count, w.message]);
    expect(fields).toEqual([
      ['Transform', 'bboxDisplay', 3, "field 'bboxDisplay' of <Transform> is read but not drawn yet (3 in the file)"],
      ['Group', 'bboxDisplay', 1, "field 'bboxDisplay' of <Group> is read but not drawn yet"],
    ]);
  });

  it('names every node type inside a skipped subtree', () => {
    const s = parse(x3d('<GeoTransform><Shape><Arc2D/></Shape><Shape><Disk2D/></Shape></GeoTransform>'));
    expect(s.warnings.map((w) => w.node)).toEqual(['GeoTransform', 'Arc2D', 'Disk2D']);
  });

  it('warns about an unknown field and ignores it', () => {
    const s = parse(x3d('<Shape><Sphere radius="2" colour="red"/></Shape>'));
    expect(s.warnings).toHaveLength(1);
    expect(s.warnings[0]).toMatchObject({ code: 'unknown-field', node: 'Sphere', field: 'colour' });
    expect(((s.children[0] as ShapeNode).geometry as SphereNode).radius).toBe(2);
  });

  it('reads the wrong case of a node or field name, with a warning', () => {
    const s = parse(x3d('<shape><Appearance><Material diffusecolor="0 1 0"/></Appearance><Cone bottomradius="2"/></shape>'));
    expect(s.warnings.map((w) => w.code)).toEqual(['node-name-case', 'field-name-case', 'field-name-case']);
    const shape = s.children[0] as ShapeNode;
    expect(shape.appearance?.material?.diffuseColor).toEqual([0, 1, 0]);
    expect(shape.geometry).toMatchObject({ nodeType: 'Cone', bottomRadius: 2 });
  });

  it('makes a USE share the very node of its DEF', () => {
    const s = parse(x3d('<Shape DEF="ball"><Sphere/></Shape><Transform translation="3 0 0"><Shape USE="ball"/></Transform>'));
    expect(s.warnings).toEqual([]);
    const t = s.children[1] as TransformNode;
    expect(t.children[0]).toBe(s.children[0]);
    expect((s.children[0] as ShapeNode).DEF).toBe('ball');
  });

  it('warns about a USE of an unknown name, of the wrong type, or inside its own DEF', () => {
    const s = parse(x3d('<Shape USE="nothing"/><Shape DEF="s"><Sphere/></Shape><Group><Transform USE="s"/></Group>'
      + '<Group DEF="g"><Group USE="g"/></Group>'));
    expect(s.warnings.map((w) => w.code)).toEqual(['unknown-use', 'unknown-use', 'use-cycle']);
    expect(s.warnings[0]!.message).toBe("USE='nothing' names no DEF before it; the node is skipped");
  });

  it('warns about a node in a field that cannot take it', () => {
    const s = parse(x3d('<Shape><Material/><Box/><Sphere/></Shape>'));
    expect(s.warnings.map((w) => [w.code, w.node])).toEqual([['misplaced-node', 'Material'], ['misplaced-node', 'Sphere']]);
    expect((s.children[0] as ShapeNode).geometry?.nodeType).toBe('Box');
  });

  it('reads FillProperties and LineProperties into the Appearance, with their spec defaults', () => {
    const s = parse(x3d(`<Shape><Appearance><Material/><FillProperties/><LineProperties/></Appearance><Box/></Shape>
      <Shape><Appearance><FillProperties filled="false" hatchColor="1 0 0" hatched="false" hatchStyle="6"/>
        <LineProperties applied="false" linetype="3" linewidthScaleFactor="2.5"/></Appearance><Box/></Shape>
      <Shape><Appearance><Material/></Appearance><Box/></Shape>`));
    expect(s.warnings).toEqual([]);
    const [a, b, c] = (s.children as ShapeNode[]).map((shape) => shape.appearance!);
    expect(a!.fillProperties).toMatchObject({ nodeType: 'FillProperties', filled: true, hatchColor: [1, 1, 1], hatched: true, hatchStyle: 1 });
    expect(a!.lineProperties).toMatchObject({ nodeType: 'LineProperties', applied: true, linetype: 1, linewidthScaleFactor: 0 });
    expect(b!.fillProperties).toMatchObject({ filled: false, hatchColor: [1, 0, 0], hatched: false, hatchStyle: 6, line: 4 });
    expect(b!.lineProperties).toMatchObject({ applied: false, linetype: 3, linewidthScaleFactor: 2.5 });
    expect([c!.fillProperties, c!.lineProperties]).toEqual([null, null]);
  });

  it('warns about a hatchStyle it does not draw, and about values outside their range', () => {
    const s = parse(x3d(`<Shape><Appearance>\n<FillProperties hatchStyle="12"/></Appearance><Box/></Shape>
      <Shape><Appearance><FillProperties hatchStyle="7"/></Appearance><Box/></Shape>
      <Shape><Appearance><FillProperties hatchStyle="0" hatchColor="2 0 0"/><LineProperties linetype="0"/></Appearance><Box/></Shape>
      <Shape><Appearance><FillProperties hatchStyle="-1"/></Appearance><Box/></Shape>`));
    expect(s.warnings.map((w) => [w.code, w.node, w.field])).toEqual([
      ['unsupported-value', 'FillProperties', 'hatchStyle'],
      ['out-of-range', 'FillProperties', 'hatchColor'],
      ['unsupported-value', 'FillProperties', 'hatchStyle'],
      ['out-of-range', 'LineProperties', 'linetype'],
      ['out-of-range', 'FillProperties', 'hatchStyle'],
    ]);
    expect(s.warnings[0]!.message).toBe("field 'hatchStyle' of <FillProperties>: style 12 is not one x3d-svg draws (1–7); it is drawn as 1 (horizontal lines)");
    expect(s.warnings[0]!.line).toBe(4);
    expect(s.warnings[2]!.message).toMatch(/style 0 is not one/);
    // the value is kept as written: the spec allows it, only the drawing differs
    expect((s.children[0] as ShapeNode).appearance!.fillProperties!.hatchStyle).toBe(12);
    expect((s.children[3] as ShapeNode).appearance!.fillProperties!.hatchStyle).toBe(1);
  });

  it('takes FillProperties and LineProperties only in their own Appearance fields', () => {
    const s = parse(x3d(`<Shape><FillProperties/><Appearance><FillProperties containerField="material"/>
      <Material containerField="fillProperties"/><LineProperties/><LineProperties/></Appearance><Box/></Shape>`));
    expect(s.warnings.map((w) => [w.code, w.node])).toEqual([
      ['misplaced-node', 'FillProperties'], ['misplaced-node', 'FillProperties'], ['misplaced-node', 'Material'], ['misplaced-node', 'LineProperties'],
    ]);
  });

  it('reads head meta, and decodes entities and character references', () => {
    const s = parse(x3d('<WorldInfo title="a &amp; b &#x263A;"/>', '<head><meta name="title" content="T&lt;1&gt;"/></head>'));
    expect(s.meta).toEqual({ title: 'T<1>' });
    expect(s.children[0]).toMatchObject({ nodeType: 'WorldInfo', title: 'a & b ☺' });
  });
});

describe('the two XML front ends', () => {
  it.each([
    ['a reference to character 0', '<X3D><Scene><WorldInfo title="&#0;"/></Scene></X3D>', '1:31: malformed XML: &#0; refers to a character XML does not allow'],
    ['a reference to a lone surrogate', '<X3D><Scene><WorldInfo title="&#xD800;"/></Scene></X3D>', '1:31: malformed XML: &#xD800; refers to a character XML does not allow'],
    ['a reference beyond Unicode', '<X3D><Scene><WorldInfo title="&#x110000;"/></Scene></X3D>', '1:31: malformed XML: &#x110000; refers to a character XML does not allow'],
    ['a raw control character', '<X3D><Scene><WorldInfo title="a\u0001"/></Scene></X3D>', '1:32: malformed XML: character U+0001 is not allowed in XML'],
    ["'--' inside a comment", '<X3D><Scene><!-- a -- b --><Shape><Box/></Shape></Scene></X3D>', "1:20: malformed XML: '--' is not allowed inside a comment"],
    ["']]>' in text", '<X3D><Scene>]]><Shape><Box/></Shape></Scene></X3D>', "1:13: malformed XML: ']]>' is not allowed in text"],
    ['a second root element', '<X3D><Scene/></X3D><X3D/>', '1:20: malformed XML: a second root element'],
    ['a prefix with no namespace', '<X3D><Scene><a:Box/></Scene></X3D>', "1:13: malformed XML: the prefix 'a' of <a:Box> has no namespace"],
    ['an end tag that closes nothing', '<X3D><Scene/></X3D></a>', '1:20: malformed XML: </a> closes nothing'],
    ['a mismatched end tag', '<X3D>\n<Scene></Group></X3D>', '2:8: malformed XML: </Group> does not close <Scene> (opened at line 2, column 1)'],
    ['a repeated attribute', '<X3D><Scene><Shape><Box size="1 1 1" size="2 2 2"/></Shape></Scene></X3D>', "1:38: malformed XML: attribute 'size' is repeated"],
    ['an element never closed', '<X3D><Scene>\n<Shape><Box/></Scene>', '2:14: malformed XML: </Scene> does not close <Shape> (opened at line 2, column 1)'],
    ['text after the root', '<X3D/>oops', '1:7: malformed XML: text after the root element'],
  ])('reject %s at the same place with the same message (regression: the Node front end let it through)', (_what, text, message) => {
    const errors = BOTH.map(([, parse]) => {
      try {
        parse(text, { file: 'f.x3d' });
      } catch (e) {
        return (e as Error).message;
      }
      return 'no error';
    });
    expect(errors).toEqual([`f.x3d:${message}`, `f.x3d:${message}`]);
  });

  it('accept a prefix declared on an ancestor, as X3D files declare xsd:', () => {
    const text = '<X3D xmlns:xsd="http://www.w3.org/2001/XMLSchema-instance" xsd:noNamespaceSchemaLocation="x.xsd"><Scene/></X3D>';
    for (const [, parse] of BOTH) expect(parse(text).warnings).toEqual([]);
  });

  const files = [
    ...readdirSync('scenes').filter((f) => f.endsWith('.x3d')).map((f) => join('scenes', f)),
  ];
  it.each(files)('give the same graph and warnings for %s', (file) => {
    const text = readFileSync(file, 'utf8');
    const a = parseDom(text, { file });
    const b = parseXml(text, { file });
    expect(JSON.stringify(a)).toBe(JSON.stringify(b));
    expect(a.children.length).toBeGreaterThan(0);
  });

  it('give the same graph for a file full of awkward XML', () => {
    const text = `<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "http://www.web3d.org/specifications/x3d-3.3.dtd">
<X3D xmlns:xsd="http://www.w3.org/2001/XMLSchema-instance" xsd:noNamespaceSchemaLocation="x.xsd">
<!-- a comment with <Box/> inside -->
<Scene><WorldInfo title='single "quoted"' info='"a&#10;b" "c"'/>
<Transform rotation="0,1,0,
 1.57" DEF="t&amp;"><Shape><Box size="1 1 1"></Box></Shape></Transform>
<Transform USE="t&amp;"/><Unknown x="1"/><![CDATA[ <Sphere/> ]]>
</Scene></X3D>`;
    const a = parseDom(text), b = parseXml(text);
    expect(JSON.stringify(a)).toBe(JSON.stringify(b));
    expect(a.warnings.map((w) => [w.code, w.line])).toEqual([['unknown-node', 8]]);
  });
});
