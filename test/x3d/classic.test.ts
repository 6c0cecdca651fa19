// ClassicVRML (.x3dv) and VRML97 (.wrl): the tokenizer and grammar of
// x3d/vrml.ts, each feature against the XML text that says the same, and
// every error with its line and column.
import { describe, expect, it } from 'vitest';
import type { AnchorNode, CollisionNode, GroupNode, NavigationInfoNode, ShapeNode, SwitchNode, TextNode, TransformNode, X3DScene } from '../../src/x3d/graph.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { graphOf, parseErrorOf } from '../helpers/parse.js';

const classic = (body: string, header = '#X3D V3.3 utf8\nPROFILE Interchange\n'): X3DScene => parseX3D(header + body, { file: 'f.x3dv' });
const vrml97 = (body: string): X3DScene => parseX3D(`#VRML V2.0 utf8\n${body}`, { file: 'f.wrl' });
const xml = (body: string): X3DScene => parseX3D(`<X3D profile="Interchange" version="3.3"><Scene>${body}</Scene></X3D>`, { parser: 'xml' });
const graph = graphOf;
const error = (text: string, file = 'f.x3dv') => parseErrorOf(text, { file });


describe('ClassicVRML', () => {
  it('reads nodes and fields as the XML encoding of the same scene', () => {
    const a = classic(`DEF T Transform { translation 1 2 3 rotation 0 1 0 1.57
      children [ Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Sphere { radius 2 } }
                 USE T_none ] }`);
    const b = xml(`<Transform DEF="T" translation="1 2 3" rotation="0 1 0 1.57"><Shape><Appearance><Material diffuseColor="1 0 0"/></Appearance>
      <Sphere radius="2"/></Shape><Group USE="T_none"/></Transform>`);
    expect(graph(a)).toEqual(graph(b));
    expect(a.warnings.map((w) => w.message)).toEqual(b.warnings.map((w) => w.message));
    expect(a.profile).toBe('Interchange');
    expect(a.version).toBe('3.3');
  });

  it('white space, commas and # comments separate values; strings keep theirs', () => {
    const s = classic(`# a comment
      Shape { geometry IndexedFaceSet { coordIndex [ 0, 1, 2, -1, # first
        0 2 3 ] coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] } } }
      WorldInfo { title "a # not a comment, \\"quoted\\" and \\\\ kept" info [ "one", "two" ] }`);
    const ifs = (s.children[0] as ShapeNode).geometry as unknown as { coordIndex: number[] };
    expect(ifs.coordIndex).toEqual([0, 1, 2, -1, 0, 2, 3]);
    expect(s.children[1]).toMatchObject({ title: 'a # not a comment, "quoted" and \\ kept', info: ['one', 'two'] });
  });

  it('TRUE and FALSE, hexadecimal integers, single values for MF fields, empty lists', () => {
    const s = classic(`Shape { geometry Box { solid FALSE } }
      Switch { whichChoice 0x1 children [ Group {} Group {} ] }
      NavigationInfo { type "FLY" avatarSize [] headlight TRUE }`);
    expect(((s.children[0] as ShapeNode).geometry as { solid: boolean }).solid).toBe(false);
    expect((s.children[1] as SwitchNode).whichChoice).toBe(1);
    expect(s.children[2]).toMatchObject({ type: ['FLY'], avatarSize: [], headlight: true });
  });

  it('SFNode NULL, MFNode lists and single nodes, and each node field by its name', () => {
    const s = classic(`Shape { appearance NULL geometry Text { string "hi" fontStyle FontStyle { size 2 } } }
      Collision { proxy Shape { geometry Box {} } children Group {} }`);
    expect((s.children[0] as ShapeNode).appearance).toBeNull();
    expect((s.children[0] as ShapeNode).geometry).toMatchObject({ nodeType: 'Text', string: ['hi'], fontStyle: { size: 2 } });
    const c = s.children[1] as CollisionNode;
    expect(c.proxy?.nodeType).toBe('Shape');
    expect(c.children.map((n) => n.nodeType)).toEqual(['Group']);
  });

  it('USE names the node its DEF made, whatever its type', () => {
    const s = classic('DEF A Appearance { material Material {} } Shape { appearance USE A geometry Box {} } Shape { appearance USE A }');
    expect((s.children[0] as ShapeNode).appearance).toBe((s.children[1] as ShapeNode).appearance);
  });

  it('PROFILE, COMPONENT, UNIT and META go to the head', () => {
    const s = classic('Group {}', '#X3D V4.0 utf8\nPROFILE Immersive\nCOMPONENT Geospatial:1\nUNIT angle degree 0.0174532925199433\nMETA "title" "A title"\n');
    expect(s.profile).toBe('Immersive');
    expect(s.version).toBe('4.0');
    expect(s.meta).toEqual({ title: 'A title' });
  });

  it('UNIT converts the lengths and angles the file gives to metres and radians; defaults stay', () => {
    const header = '#X3D V3.3 utf8\nPROFILE Interchange\nUNIT length centimetre 0.01\nUNIT angle degree 0.017453292519943295\n';
    const s = classic(`Transform { translation 100 0 -50 rotation 0 1 0 90 children [ Shape { geometry Box { size 200 100 50 } } Shape { geometry Sphere {} } ] }
      Viewpoint { fieldOfView 60 position 0 0 1000 }
      Shape { geometry IndexedFaceSet { creaseAngle 180 coord Coordinate { point [ 0 0 0, 100 0 0, 0 100 0 ] } coordIndex [ 0 1 2 ] } }
      Background { skyColor [ 0 0 1, 1 1 1 ] skyAngle [ 90 ] }`, header);
    const t = s.children[0] as TransformNode;
    expect(t.translation).toEqual([1, 0, -0.5]);
    expect(t.rotation[3]).toBeCloseTo(Math.PI / 2, 12);
    expect(t.scale).toEqual([1, 1, 1]);
    expect(((t.children[0] as ShapeNode).geometry as { size: number[] }).size).toEqual([2, 1, 0.5]);
    // a default is in base units already
    expect(((t.children[1] as ShapeNode).geometry as { radius: number }).radius).toBe(1);
    expect(s.children[1]).toMatchObject({ position: [0, 0, 10] });
    expect((s.children[1] as unknown as { fieldOfView: number }).fieldOfView).toBeCloseTo(Math.PI / 3, 12);
    const ifs = (s.children[2] as ShapeNode).geometry as unknown as { creaseAngle: number; coord: { point: number[] } };
    expect(ifs.creaseAngle).toBeCloseTo(Math.PI, 12);
    expect(ifs.coord.point).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    // 90 degrees is within skyAngle's range once converted
    expect((s.children[3] as unknown as { skyAngle: number[] }).skyAngle[0]).toBeCloseTo(Math.PI / 2, 12);
    expect(s.warnings).toEqual([]);
    // the XML encoding's <unit> says the same
    const x = parseX3D(`<X3D><head><unit category="length" name="centimetre" conversionFactor="0.01"/><unit category="angle" name="degree" conversionFactor="0.017453292519943295"/></head>
      <Scene><Transform translation="100 0 -50" rotation="0 1 0 90"/></Scene></X3D>`, { parser: 'xml' });
    expect((graph(x) as object[])[0]).toEqual({ ...(graph(s) as object[])[0], children: [] });
  });

  it('a UNIT without a usable factor or category is warned of and ignored', () => {
    const s = classic('Transform { translation 1 2 3 }', '#X3D V3.3 utf8\nUNIT length inch 0\nUNIT colour red 2\n');
    expect((s.children[0] as TransformNode).translation).toEqual([1, 2, 3]);
    expect(s.warnings.map((w) => w.field)).toEqual(['conversionFactor', 'category']);
  });

  it('block comments from ClassicVRML 3.3 on; before, # is a line comment only', () => {
    const body = '#/* a block\n comment Shape { } */#\nGroup {} #/* one line */# Group {}';
    expect(classic(body).children.map((n) => n.nodeType)).toEqual(['Group', 'Group']);
    expect(classic(body, '#X3D V4.0 utf8\n').children).toHaveLength(2);
    expect(error(`#X3D V3.0 utf8\n${body}`).message).toMatch(/^f\.x3dv:3:10: expected '\{' after the node type 'comment'/);
    expect(error('#X3D V3.3 utf8\n#/* never closed\nGroup {}').message).toMatch(/^f\.x3dv:2:1: a block comment \(#\/\* …\) is not closed/);
  });

  it('COMPONENT name:level with or without spaces round the colon', () => {
    for (const c of ['Navigation:1', 'Navigation : 1', 'Navigation :1']) {
      const s = classic('Group {}', `#X3D V3.3 utf8\nPROFILE Interchange\nCOMPONENT ${c}\n`);
      expect(s.children.map((n) => n.nodeType), c).toEqual(['Group']);
    }
  });

  it('ROUTE, IMPORT and EXPORT are read as statements', () => {
    const s = classic('DEF T TimeSensor {} DEF G Group {} ROUTE T.fraction_changed TO G.set_x EXPORT G AS H DEF I Inline { url "x.x3dv" } IMPORT I.E AS F');
    expect(s.exports?.get('H')?.nodeType).toBe('Group');
    expect(s.imports).toMatchObject([{ inline: 'I', name: 'E', as: 'F' }]);
    expect(s.children.map((n) => n.nodeType)).toEqual(['TimeSensor', 'Group', 'Inline']);
    // Group has no field x: the route is left out, with a warning naming both ends
    expect(s.warnings.filter((w) => w.node === 'ROUTE').map((w) => [w.code, w.message])).toEqual([
      ['bad-route', "ROUTE T.fraction_changed TO G.set_x: <Group> has no field 'set_x'; the route is ignored"],
    ]);
  });

  it("a Script's interface declarations are read through, values and all", () => {
    const s = classic(`DEF S Script { inputOnly SFFloat set_f outputOnly SFBool b initializeOnly SFNode n USE G_none
      inputOutput MFString m [ "a" "}" ] url "ecmascript: function set_f(v) { }" } Group {}`);
    expect(s.children.map((n) => n.nodeType)).toEqual(['Group']);
    expect(s.warnings.find((w) => w.node === 'Script')?.message).toMatch(/^<Script> is not run: /);
  });

  it('an unknown node is read through by the shape of its values and reported once', () => {
    const s = classic('Wobble { a 1 2 3 b "x" c TRUE d [ 1 2 ] e Group {} f [ Group {} ] g USE X } Group {}');
    expect(s.children.map((n) => n.nodeType)).toEqual(['Group']);
    expect(s.warnings[0]).toMatchObject({ code: 'unknown-node', node: 'Wobble', line: 3, column: 1 });
  });

  it('refuses with the line and column of what is wrong', () => {
    const cases: [string, number, number, RegExp][] = [
      ['#X3D V3.3 utf8\nShape {\n  geometry Box { size 1 2 }\n}', 3, 27, /expected value 3 of 3 of field 'size' of 'Box'/],
      ['#X3D V3.3 utf8\nShape { geometry Box {}', 2, 1, /the node 'Shape' is not closed/],
      ['#X3D V3.3 utf8\nGroup { children [ Group {} ', 2, 18, /the list of field 'children' of 'Group' is not closed/],
      ['#X3D V3.3 utf8\nWorldInfo { title "open }', 2, 19, /a string is not closed/],
      ['#X3D V3.3 utf8\nBox { size 1 2 x3 }', 2, 16, /expected value 3 of 3 .*found 'x3'/],
      ['#X3D V3.3 utf8\nShape { geometry 12 }', 2, 18, /expected a node type, found '12'/],
      ['#X3D V3.3 utf8\nROUTE a.b c.d', 2, 11, /expected TO in the ROUTE/],
      ['#X3D V3.3 utf8\nBox { solid maybe }', 2, 13, /expected TRUE or FALSE for field 'solid' of 'Box'/],
      ['#X3D V3.3 utf8\nGroup { } }', 2, 11, /expected a node type, found '}'/],
      ['#X3D V3.3 utf8\nPROTO P [ SFFloat x 1 ] { Group {} }', 2, 11, /expected an access type/],
      ['#X3D V3.3 utf8\nBox { size 1e 1 1 }', 2, 12, /'1e' is not a number/],
    ];
    for (const [text, line, column, message] of cases) {
      const e = error(text);
      expect([e.line, e.column], `${text}: ${e.message}`).toEqual([line, column]);
      expect(e.message, text).toMatch(message);
      expect(e.message.startsWith(`f.x3dv:${line}:${column}: `)).toBe(true);
    }
  });

  it('lines end at CR, LF or CR LF alike', () => {
    for (const eol of ['\n', '\r\n', '\r']) {
      const e = error(['#X3D V3.3 utf8', 'Group {', '', '  children [ 7 ]', '}'].join(eol));
      expect([e.line, e.column], JSON.stringify(eol)).toEqual([4, 14]);
    }
  });
});

describe('VRML97', () => {
  it("renamed fields are read by their X3D names: Collision's collide, Switch's choice, LOD's level", () => {
    const s = vrml97('Collision { collide FALSE children Shape { geometry Box {} } } Switch { whichChoice 0 choice [ Group {} ] } LOD { range [ 10 ] level [ Group {} Shape {} ] }');
    expect((s.children[0] as CollisionNode).enabled).toBe(false);
    expect((s.children[1] as SwitchNode).children.map((n) => n.nodeType)).toEqual(['Group']);
    expect(graph({ children: [s.children[2]!] } as X3DScene)).toEqual(graph(xml('<LOD range="10"><Group/><Shape/></LOD>')));
    expect(s.warnings).toEqual([]);
  });

  it('a NavigationInfo without a type walks, as VRML97 says; with one it keeps it', () => {
    const s = vrml97('NavigationInfo {} NavigationInfo { type "EXAMINE" }');
    expect((s.children[0] as NavigationInfoNode).type).toEqual(['WALK', 'ANY']);
    expect((s.children[1] as NavigationInfoNode).type).toEqual(['EXAMINE']);
    // ClassicVRML keeps X3D's default
    expect((classic('NavigationInfo {}').children[0] as NavigationInfoNode).type).toEqual(['EXAMINE', 'ANY']);
  });

  it('eventIn, eventOut, field and exposedField declare prototype fields', () => {
    const s = vrml97(`PROTO P [ exposedField SFColor c 1 0 0 field SFFloat r 2 eventIn SFBool set_b eventOut SFTime t ]
      { Shape { appearance Appearance { material Material { diffuseColor IS c } } geometry Sphere { radius IS r } } }
      P { r 3 }`);
    const shape = s.children[0] as ShapeNode;
    expect(shape.appearance?.material?.diffuseColor).toEqual([1, 0, 0]);
    expect(shape.geometry).toMatchObject({ nodeType: 'Sphere', radius: 3 });
  });

  it('VRML 1.0 is named, not read', () => {
    expect(error('#VRML V1.0 ascii\nSeparator {}', 'f.wrl').message).toMatch(/VRML 1\.0/);
  });

  it('Anchor urls and descriptions as written', () => {
    const s = vrml97('Anchor { url [ "a.wrl#V", "b.wrl" ] description "go" parameter "target=_blank" children [] }');
    expect(s.children[0]).toMatchObject({ url: ['a.wrl#V', 'b.wrl'], description: 'go', parameter: ['target=_blank'] } satisfies Partial<AnchorNode>);
  });

  it('Text with MFString and escapes', () => {
    const s = vrml97('Shape { geometry Text { string [ "say \\"hi\\"", "back\\\\slash" ] } }');
    expect(((s.children[0] as ShapeNode).geometry as TextNode).string).toEqual(['say "hi"', 'back\\slash']);
  });

  it('nested Transforms keep their DEF names', () => {
    const s = vrml97('DEF A Transform { children DEF B Transform { children DEF C Group {} } }');
    const a = s.children[0] as TransformNode, b = a.children[0] as TransformNode;
    expect([a.DEF, b.DEF, (b.children[0] as GroupNode).DEF]).toEqual(['A', 'B', 'C']);
  });
});
