// Prototypes (x3d/protos.ts): declarations and instances in the XML and
// ClassicVRML encodings, expanded before the reader; defaults, given values,
// IS for every kind of field, nested and scoped prototypes, DEF names per
// instance, EXTERNPROTO through the caller's reader, and the limits.
import { describe, expect, it } from 'vitest';
import type { GroupNode, MaterialNode, ShapeNode, TransformNode, X3DScene } from '../../src/x3d/graph.js';
import { X3DParseError, parseX3D } from '../../src/x3d/parse.js';
import type { ParseOptions } from '../../src/options.js';

const xml = (body: string, options: ParseOptions = {}): X3DScene => parseX3D(`<X3D><Scene>${body}</Scene></X3D>`, { parser: 'xml', ...options });
const classic = (body: string, options: ParseOptions = {}): X3DScene => parseX3D(`#X3D V3.3 utf8\n${body}`, options);
const graph = (s: X3DScene): unknown => JSON.parse(JSON.stringify(s.children, (k, v) => (k === 'line' || k === 'column' ? undefined : v)));

const BOX_XML = `<ProtoDeclare name="ColorBox"><ProtoInterface>
    <field name="color" type="SFColor" accessType="inputOutput" value="1 0 0"/>
    <field name="size" type="SFVec3f" accessType="initializeOnly" value="1 1 1"/>
    <field name="look" type="SFNode" accessType="inputOutput"/>
    <field name="touched" type="SFTime" accessType="outputOnly"/>
  </ProtoInterface><ProtoBody>
    <Shape><Appearance><Material><IS><connect nodeField="diffuseColor" protoField="color"/></IS></Material></Appearance>
      <Box><IS><connect nodeField="size" protoField="size"/></IS></Box></Shape>
  </ProtoBody></ProtoDeclare>`;
const BOX_CLASSIC = `PROTO ColorBox [ inputOutput SFColor color 1 0 0 initializeOnly SFVec3f size 1 1 1 inputOutput SFNode look NULL outputOnly SFTime touched ]
  { Shape { appearance Appearance { material Material { diffuseColor IS color } } geometry Box { size IS size } } }`;

describe('prototypes', () => {
  it('an instance is its body with the defaults, or the values it gives', () => {
    const s = xml(`${BOX_XML}<ProtoInstance name="ColorBox"/><ProtoInstance name="ColorBox"><fieldValue name="color" value="0 0 1"/>
      <fieldValue name="size" value="2 3 4"/></ProtoInstance>`);
    const [a, b] = s.children as ShapeNode[];
    expect(a!.appearance?.material?.diffuseColor).toEqual([1, 0, 0]);
    expect(a!.geometry).toMatchObject({ nodeType: 'Box', size: [1, 1, 1] });
    expect(b!.appearance?.material?.diffuseColor).toEqual([0, 0, 1]);
    expect(b!.geometry).toMatchObject({ size: [2, 3, 4] });
    expect(s.warnings).toEqual([]);
  });

  it('ClassicVRML says the same as XML', () => {
    const a = classic(`${BOX_CLASSIC} ColorBox {} DEF B ColorBox { color 0 0 1 size 2 3 4 } Transform { children USE B }`);
    const b = xml(`${BOX_XML}<ProtoInstance name="ColorBox"/><ProtoInstance DEF="B" name="ColorBox"><fieldValue name="color" value="0 0 1"/>
      <fieldValue name="size" value="2 3 4"/></ProtoInstance><Transform><ProtoInstance USE="B"/></Transform>`);
    expect(graph(a)).toEqual(graph(b));
    // the instance's DEF is its node's, and USE shares it
    expect(((a.children[2] as TransformNode).children[0])).toBe(a.children[1]);
    expect(a.children[1]!.DEF).toBe('B');
  });

  it('node-valued fields: SFNode and MFNode defaults and values go where IS puts them', () => {
    const s = classic(`PROTO Holder [ inputOutput MFNode kids [ Shape { geometry Sphere {} } ] inputOutput SFNode mat Material { diffuseColor 0 1 0 } ]
      { Transform { children IS kids } }
      PROTO Skin [ inputOutput SFNode mat NULL ] { Shape { appearance Appearance { material IS mat } geometry Box {} } }
      Holder {}
      Holder { kids [ Group {} Group {} ] }
      Skin { mat Material { diffuseColor 0 0 1 } }`);
    const [a, b, c] = s.children as [TransformNode, TransformNode, ShapeNode];
    expect(a.children.map((n) => n.nodeType)).toEqual(['Shape']);
    expect(b.children.map((n) => n.nodeType)).toEqual(['Group', 'Group']);
    expect(c.appearance?.material?.diffuseColor).toEqual([0, 0, 1]);
  });

  it('one value placed twice in a body is one node', () => {
    const s = classic(`PROTO Twice [ inputOutput SFNode m Material {} ] { Group { children [
        Shape { appearance Appearance { material IS m } } Shape { appearance Appearance { material IS m } } ] } }
      Twice {}`);
    const [x, y] = (s.children[0] as GroupNode).children as ShapeNode[];
    expect(x!.appearance!.material).toBe(y!.appearance!.material);
    expect(s.warnings).toEqual([]);
  });

  it('each instance has DEF names of its own; USE inside a body names its own instance', () => {
    const s = classic(`PROTO Pair [] { Group { children [ DEF M Transform { translation 1 0 0 } USE M ] } }
      Pair {} Pair {} DEF M Group {} Transform { children USE M }`);
    const [p, q, m, t] = s.children as [GroupNode, GroupNode, GroupNode, TransformNode];
    expect(p.children[0]).toBe(p.children[1]);
    expect(q.children[0]).toBe(q.children[1]);
    expect(p.children[0]).not.toBe(q.children[0]);
    expect(t.children[0]).toBe(m);
    expect(s.warnings.filter((w) => w.code === 'duplicate-def')).toEqual([]);
  });

  it('nested prototypes: one body instantiates another, IS passing its own field on', () => {
    const s = classic(`${BOX_CLASSIC}
      PROTO Tinted [ inputOutput SFColor tint 0 1 0 ] { Transform { translation 0 1 0 children ColorBox { color IS tint } } }
      Tinted {} Tinted { tint 1 1 0 }`);
    const [a, b] = s.children as [TransformNode, TransformNode];
    expect(((a.children[0] as ShapeNode).appearance?.material as MaterialNode).diffuseColor).toEqual([0, 1, 0]);
    expect(((b.children[0] as ShapeNode).appearance?.material as MaterialNode).diffuseColor).toEqual([1, 1, 0]);
  });

  it('a prototype declared inside a body is known there only', () => {
    const s = classic(`PROTO Outer [] { Group { PROTO Inner [] { Shape { geometry Cone {} } } children [ Inner {} ] } }
      Outer {} Inner {}`);
    expect(((s.children[0] as GroupNode).children[0] as ShapeNode).geometry?.nodeType).toBe('Cone');
    expect(s.children).toHaveLength(1);
    expect(s.warnings.find((w) => w.node === 'Inner')?.code).toBe('unknown-node');
  });

  it('warns of what it cannot use, and goes on', () => {
    const s = xml(`${BOX_XML}<ProtoInstance name="Nope"/><ProtoInstance name="ColorBox"><fieldValue name="colour" value="0 0 1"/></ProtoInstance>
      <ProtoDeclare name="Empty"><ProtoBody></ProtoBody></ProtoDeclare><ProtoInstance name="Empty"/>`);
    expect(s.warnings.map((w) => w.code)).toEqual(['unknown-proto', 'unknown-field', 'bad-value']);
    expect(s.children.map((n) => n.nodeType)).toEqual(['Shape']);
  });

  it('EXTERNPROTO: the declaration is read from the file its url names, through the caller; defaults are that file\'s', () => {
    const files: Record<string, string> = { 'lib/boxes.x3dv': `#X3D V3.3 utf8\n${BOX_CLASSIC}`, 'lib/boxes.x3d': `<X3D><Scene>${BOX_XML}</Scene></X3D>` };
    const asked: string[] = [];
    const externProtos = (url: string): string | null => { asked.push(url); return files[url] ?? null; };
    for (const url of ['"missing.x3dv#ColorBox" "lib/boxes.x3dv#ColorBox"', '"lib/boxes.x3d"']) {
      asked.length = 0;
      const s = classic(`EXTERNPROTO ColorBox [ inputOutput SFColor color initializeOnly SFVec3f size ] [ ${url} ] ColorBox { size 5 5 5 }`, { externProtos });
      const shape = s.children[0] as ShapeNode;
      expect(shape.appearance?.material?.diffuseColor, url).toEqual([1, 0, 0]);
      expect(shape.geometry, url).toMatchObject({ size: [5, 5, 5] });
      expect(s.warnings, url).toEqual([]);
    }
    expect(asked).toEqual(['lib/boxes.x3d']);
    const none = classic('EXTERNPROTO B [ ] "nowhere.x3dv#B" B {} Group {}', { externProtos });
    expect(none.children.map((n) => n.nodeType)).toEqual(['Group']);
    expect(none.warnings[0]).toMatchObject({ code: 'inline-failed', node: 'ExternProtoDeclare', line: 2, column: 1 });
    expect(none.warnings[0]!.message).toMatch(/none of its urls could be read \(nowhere\.x3dv#B\)/);
  });

  it('a prototype that contains itself stops at maxDepth; one that multiplies its nodes at maxElements', () => {
    const self = () => xml('<ProtoDeclare name="B"><ProtoBody><Group><ProtoInstance name="B"/></Group></ProtoBody></ProtoDeclare><ProtoInstance name="B"/>');
    expect(self).toThrow(X3DParseError);
    expect(self).toThrow(/deeper than the limit of 512 \(maxDepth\)/);
    // one that is its own body's root does not nest deeper at all: the count of instances in instances stops it
    expect(() => xml('<ProtoDeclare name="R"><ProtoBody><ProtoInstance name="R"/></ProtoBody></ProtoDeclare><ProtoInstance name="R"/>'))
      .toThrow(/prototype instances are nested deeper than the limit of 512 \(maxDepth\): does 'R' contain itself\?/);
    let decls = '<ProtoDeclare name="P0"><ProtoBody><Shape><Box/></Shape></ProtoBody></ProtoDeclare>';
    for (let k = 1; k <= 6; k++) decls += `<ProtoDeclare name="P${k}"><ProtoBody><Group>${`<ProtoInstance name="P${k - 1}"/>`.repeat(10)}</Group></ProtoBody></ProtoDeclare>`;
    const bomb = () => xml(`${decls}<ProtoInstance name="P6"/>`, { maxElements: 50_000 });
    expect(bomb).toThrow(/expand to more than the limit of 50,000 elements \(maxElements\)/);
    // within the limit the same file expands whole: 10^4 boxes
    let small = '<ProtoDeclare name="P0"><ProtoBody><Shape><Box/></Shape></ProtoBody></ProtoDeclare>';
    for (let k = 1; k <= 4; k++) small += `<ProtoDeclare name="P${k}"><ProtoBody><Group>${`<ProtoInstance name="P${k - 1}"/>`.repeat(10)}</Group></ProtoBody></ProtoDeclare>`;
    const count = (n: { children?: unknown[]; nodeType?: string }): number => (n.nodeType === 'Shape' ? 1 : (n.children ?? []).reduce<number>((k, c) => k + count(c as never), 0));
    expect(count({ children: xml(`${small}<ProtoInstance name="P4"/>`).children })).toBe(10_000);
  });

  it('a ClassicVRML prototype cannot name itself in its own body', () => {
    const s = classic('PROTO B [] { Group { children B {} } } B {}');
    expect((s.children[0] as GroupNode).children).toEqual([]);
    expect(s.warnings[0]).toMatchObject({ code: 'unknown-node', node: 'B' });
  });

  it('a prototype declared in a body keeps its own IS connections, and takes the outer instance\'s values through its own', () => {
    const text = `PROTO Outer [ inputOutput SFColor oc 0 0 1 ] {
        PROTO Inner [ inputOutput SFColor c 1 0 0 ] { Shape { appearance Appearance { material Material { diffuseColor IS c } } geometry Box {} } }
        Inner { c IS oc } }
      Outer { oc 0 1 0 } Outer {}`;
    const s = classic(text);
    expect(s.warnings).toEqual([]);
    expect(s.children.map((n) => (n as ShapeNode).appearance?.material?.diffuseColor)).toEqual([[0, 1, 0], [0, 0, 1]]);
  });

  it('a DEF in a default node value is each instance\'s own: no duplicate-def', () => {
    const s = classic('PROTO P [ inputOutput SFNode g DEF B Box {} ] { Shape { geometry IS g } } P {} P {}');
    expect(s.warnings).toEqual([]);
    const [a, b] = s.children as ShapeNode[];
    expect(a!.geometry).not.toBe(b!.geometry);
  });

  it('an EXTERNPROTO file may use EXTERNPROTOs of its own, relative to itself', () => {
    const files: Record<string, string> = {
      'lib/colours.x3dv': `#X3D V3.3 utf8\nEXTERNPROTO ColorBox [ inputOutput SFColor color initializeOnly SFVec3f size ] "boxes.x3dv#ColorBox"
        PROTO Red [ initializeOnly SFVec3f size 1 1 1 ] { ColorBox { color 1 0 0 size IS size } }`,
      'lib/boxes.x3dv': `#X3D V3.3 utf8\n${BOX_CLASSIC}`,
    };
    const asked: string[] = [];
    const s = classic('EXTERNPROTO Red [ initializeOnly SFVec3f size ] "lib/colours.x3dv#Red" Red { size 3 3 3 }',
      { externProtos: (url) => { asked.push(url); return files[url] ?? null; } });
    expect(s.warnings).toEqual([]);
    expect(asked).toEqual(['lib/colours.x3dv', 'lib/boxes.x3dv']);
    const shape = s.children[0] as ShapeNode;
    expect(shape.appearance?.material?.diffuseColor).toEqual([1, 0, 0]);
    expect(shape.geometry).toMatchObject({ size: [3, 3, 3] });
  });

  it('expansion is held to maxDepth however it nests: a self-instance deep in a body, a chain of deep bodies', () => {
    const self = () => xml(`<ProtoDeclare name="P"><ProtoBody>${'<Transform>'.repeat(6)}<ProtoInstance name="P"/>${'</Transform>'.repeat(6)}</ProtoBody></ProtoDeclare><ProtoInstance name="P"/>`);
    expect(self).toThrow(X3DParseError);
    expect(self).toThrow(/nest deeper than the limit of 512 \(maxDepth\)/);
    let chain = 'PROTO P0 [] { Group {} }\n';
    for (let i = 1; i <= 60; i++) chain += `PROTO P${i} [] { ${'Transform { children '.repeat(20)} P${i - 1} {} ${'}'.repeat(20)} }\n`;
    expect(() => classic(`${chain}P60 {}`)).toThrow(/prototype instances make the scene nest deeper than the limit of 512 \(maxDepth\)/);
    expect(() => classic(`${'PROTO A [] {'.repeat(3000)} Group {} ${'}'.repeat(3000)}`)).toThrow(/prototypes are nested deeper than the limit of 512 \(maxDepth\)/);
  });

  it('every element a default value places counts against maxElements', () => {
    const text = `PROTO P [ inputOutput MFNode k [ Group { children [ ${'Group {} '.repeat(1000)}] } ] ] { Group { children IS k } }\n${'P {} '.repeat(2000)}`;
    expect(() => classic(text, { maxElements: 20_000 })).toThrow(/prototype instances expand to more than the limit of 20,000 elements \(maxElements\)/);
  });
});
