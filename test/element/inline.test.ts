// @vitest-environment jsdom
// Inline X3D as the HTML parser leaves it (lowercased names, `/>` ignored),
// read back into the X3D document the author wrote.
import { describe, expect, it } from 'vitest';
import { inlineX3DText } from '../../src/element/inline.js';
import type { ShapeNode, TransformNode, WorldInfoNode } from '../../src/x3d/graph.js';
import { parseX3D } from '../../src/x3d/parse.js';

function parseInline(html: string): ReturnType<typeof parseX3D> {
  const host = document.createElement('div');
  host.innerHTML = html; // the HTML parser, as on a page
  return parseX3D(inlineX3DText(host.querySelector('x3d')!), { file: 'inline' });
}

describe('inline <X3D>', () => {
  it('gets its node and field names back, with no case warnings', () => {
    const scene = parseInline(`<X3D profile="Interchange" width="300px"><Scene>
      <Transform DEF="Mover" translation="1 2 3" scaleOrientation="0 1 0 0.5">
        <Shape><Appearance><Material diffuseColor="1 0 0" specularColor="0 0 1"></Material></Appearance><Cone bottomRadius="2"></Cone></Shape>
      </Transform></Scene></X3D>`);
    expect(scene.warnings).toEqual([]);
    const t = scene.children[0] as TransformNode;
    expect(t.nodeType).toBe('Transform');
    expect(t.DEF).toBe('Mover');
    expect(t.translation).toEqual([1, 2, 3]);
    expect(t.scaleOrientation).toEqual([0, 1, 0, 0.5]);
    const shape = t.children[0] as ShapeNode;
    expect(shape.appearance?.material?.diffuseColor).toEqual([1, 0, 0]);
    expect(shape.appearance?.material?.specularColor).toEqual([0, 0, 1]);
    expect(shape.geometry?.nodeType).toBe('Cone');
  });

  it('moves what the HTML parser nested inside a self-closed leaf node back out after it', () => {
    // in HTML, <Box/> opens a Box that the Appearance and the next Shape's siblings fall into
    const scene = parseInline(`<X3D><Scene>
      <Viewpoint position="0 0 8"/>
      <Shape DEF="green"><Box/><Appearance><Material diffuseColor="0 1 0"/></Appearance></Shape>
      <Shape USE="green"/>
      <Transform translation="3 0 0"><Shape USE="green"/></Transform>
      <Shape USE="nothing-here"/>
    </Scene></X3D>`);
    // a USE node is self-closed too: the Transform after it is its sibling, not its child
    expect(scene.children.map((c) => c.nodeType)).toEqual(['Viewpoint', 'Shape', 'Shape', 'Transform']);
    expect((scene.children[3] as TransformNode).children[0]).toBe(scene.children[1]);
    const shape = scene.children[1] as ShapeNode;
    expect(shape.geometry?.nodeType).toBe('Box');
    expect(shape.appearance?.material?.diffuseColor).toEqual([0, 1, 0]);
    // the dangling USE is still reported, with its name
    expect(scene.warnings.map((w) => w.code)).toEqual(['unknown-use']);
  });

  it('gets FillProperties and LineProperties back, and moves what follows their self-closed tags out of them', () => {
    const scene = parseInline(`<X3D><Scene><Shape><Appearance>
      <FillProperties filled="false" hatchColor="0 0 1" hatchStyle="5"/><LineProperties linewidthScaleFactor="2"/><Material diffuseColor="1 0 0"/>
      </Appearance><Box/></Shape></Scene></X3D>`);
    expect(scene.warnings).toEqual([]);
    const appearance = (scene.children[0] as ShapeNode).appearance!;
    expect(appearance.fillProperties).toMatchObject({ nodeType: 'FillProperties', filled: false, hatchColor: [0, 0, 1], hatchStyle: 5 });
    expect(appearance.lineProperties).toMatchObject({ nodeType: 'LineProperties', linewidthScaleFactor: 2 });
    expect(appearance.material?.diffuseColor).toEqual([1, 0, 0]);
  });

  it('carries quotes, ampersands and angle brackets in values through unchanged', () => {
    const scene = parseInline(`<X3D><Scene><WorldInfo title='Tom &amp; "Jerry" <3' info='"one" "two &lt;b&gt;"'></WorldInfo></Scene></X3D>`);
    const w = scene.children[0] as WorldInfoNode;
    expect(w.title).toBe('Tom & "Jerry" <3');
    expect(w.info).toEqual(['one', 'two <b>']);
  });

  it('keeps unknown elements and attributes so the parser can name them', () => {
    const scene = parseInline(`<X3D><Scene><Shape><Sphere radius="1" wobble="3"></Sphere></Shape><Gizmo></Gizmo></Scene></X3D>`);
    expect(scene.warnings.map((w) => [w.code, w.message.includes('wobble') || w.message.includes('gizmo')])).toEqual([
      ['unknown-field', true], ['unknown-node', true],
    ]);
  });
});

describe('inline <X3D> written as X3DOM pages write it', () => {
  it('keeps every sibling of a self-closed node that x3d-svg does not draw, or that holds no nodes', () => {
    const scene = parseInline(`<X3D><Scene>
      <Background skyColor="0 0 1"/>
      <NavigationInfo type='"EXAMINE" "ANY"'/>
      <TimeSensor DEF="clock" cycleInterval="4" loop="true"/>
      <Viewpoint position="0 0 8"/>
      <Fog visibilityRange="20"/>
      <Transform DEF="spin"><Shape><Text string='"hi"'/><Appearance><Material diffuseColor="1 0 0"/></Appearance></Shape></Transform>
      <PositionInterpolator DEF="path" key="0 1" keyValue="0 0 0 1 0 0"/>
      <ROUTE fromNode="clock" fromField="fraction_changed" toNode="path" toField="set_fraction"/>
      <Shape><Sphere/><Appearance><Material diffuseColor="0 1 0"/></Appearance></Shape>
    </Scene></X3D>`);
    // every drawable node is where its author put it: nothing fell into a self-closed tag before it
    expect(scene.children.map((c) => c.nodeType)).toEqual(['Background', 'NavigationInfo', 'TimeSensor', 'Viewpoint', 'Fog', 'Transform', 'PositionInterpolator', 'Shape']);
    const spun = (scene.children[5] as TransformNode).children[0] as ShapeNode;
    expect(spun.appearance?.material?.diffuseColor).toEqual([1, 0, 0]); // the Appearance left the Text it fell into
    expect((scene.children[7] as ShapeNode).geometry?.nodeType).toBe('Sphere');
    // none named as unknown or misplaced, and the route joins the two (its attributes' names in the page's lower case)
    const codes = scene.warnings.map((w) => `${w.code} ${w.node}`);
    expect(codes.filter((c) => c.startsWith('misplaced') || c.startsWith('unknown') || c.startsWith('bad-route'))).toEqual([]);
    expect(scene.routes?.map((r) => `${r.fromNode.DEF}.${r.fromField} ${r.toNode.DEF}.${r.toField}`)).toEqual(['clock.fraction_changed path.set_fraction']);
  });

  it('holds a node only in a field it has: a Viewpoint keeps its NavigationInfo, not the Transform after it', () => {
    const scene = parseInline(`<X3D><Scene>
      <Viewpoint position="0 0 5"/><Transform translation="1 0 0"><Shape><Box/></Shape></Transform>
      <Group><Shape><Cone/></Shape><Shape><Cylinder/></Shape></Group>
    </Scene></X3D>`);
    expect(scene.children.map((c) => c.nodeType)).toEqual(['Viewpoint', 'Transform', 'Group']);
    expect(((scene.children[2] as TransformNode).children).map((c) => (c as ShapeNode).geometry?.nodeType)).toEqual(['Cone', 'Cylinder']);
  });
});
