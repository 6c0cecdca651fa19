// The grouping nodes beside Group and Transform (ISO/IEC 19775-1, 10.4,
// 23.4.2, 9.4.1; visible from X3D 4.0): what each draws, and how a change of
// whichChoice or visible redraws without a new scene.
import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg } from '../../src/render-to-string.js';
import { lodLevel } from '../../src/scene/gates.js';
import { SceneState } from '../../src/scene/state.js';
import type { SwitchNode, TransformNode } from '../../src/x3d/graph.js';
import { BOTH, x3d } from '../helpers/parse.js';

/** Three shapes told apart by their geometry. */
const CHOICES = '<Shape><Box/></Shape><Shape><Sphere/></Shape><Shape><Cone/></Shape>';
const drawn = (s: SceneState): string[] => s.shapes.filter((i) => i.drawable).map((i) => i.geometry.nodeType);

describe.each(BOTH)('grouping nodes (%s)', (_name, parse) => {
  it('Switch draws only the child whichChoice names: none for −1 or past the last', () => {
    for (const [choice, want] of [[-1, []], [0, ['Box']], [1, ['Sphere']], [2, ['Cone']], [3, []], [99, []]] as const) {
      const s = new SceneState(parse(x3d(`<Switch whichChoice="${choice}">${CHOICES}</Switch>`)));
      expect(s.shapes).toHaveLength(3); // every choice is there, behind its gate
      expect(drawn(s), `whichChoice ${choice}`).toEqual(want);
    }
    // no whichChoice: the default −1 draws nothing
    expect(drawn(new SceneState(parse(x3d(`<Switch>${CHOICES}</Switch>`))))).toEqual([]);
  });

  it('a change of whichChoice or visible redraws the scene it has, and the visibility structure hears of it', () => {
    const s = new SceneState(parse(x3d(`<Transform DEF="t"><Switch DEF="sw" whichChoice="0">${CHOICES}</Switch></Transform>`)));
    const sw = (s.scene.children[0] as TransformNode).children[0] as SwitchNode;
    const placed = s.placementVersion, version = s.version;
    s.setField(sw, 'whichChoice', 2);
    s.update();
    expect(drawn(s)).toEqual(['Cone']);
    expect(s.version).toBeGreaterThan(version);
    expect(s.placementVersion).toBeGreaterThan(placed);
    s.setField(s.scene.children[0]!, 'visible', false);
    s.update();
    expect(drawn(s)).toEqual([]);
    s.setField(s.scene.children[0]!, 'visible', true);
    s.update();
    expect(drawn(s)).toEqual(['Cone']);
  });

  it('a Switch choice is a whole subtree: nested groups and USE of it follow the choice', () => {
    const s = new SceneState(parse(x3d(
      `<Switch DEF="sw" whichChoice="1"><Group><Shape><Box/></Shape></Group><Transform translation="1 0 0">${CHOICES}</Transform></Switch>`
      + '<Transform translation="0 5 0"><Switch USE="sw"/></Transform>')));
    // choice 1, the Transform's three shapes, for the Switch and for its USE; not the Group's Box of choice 0
    expect(drawn(s)).toEqual(['Box', 'Sphere', 'Cone', 'Box', 'Sphere', 'Cone']);
    expect(s.shapes.filter((i) => !i.drawable)).toHaveLength(2);
  });

  it('visible FALSE hides a group and everything below it; the others stay', () => {
    const s = new SceneState(parse(x3d(
      '<Group visible="false"><Shape><Box/></Shape><Transform><Shape><Sphere/></Shape></Transform></Group>'
      + '<Transform visible="true"><Shape><Cone/></Shape><Transform visible="false"><Shape><Cylinder/></Shape></Transform></Transform>')));
    expect(drawn(s)).toEqual(['Cone']);
  });

  it('Collision draws its children and never its proxy; StaticGroup and Anchor draw theirs', () => {
    const s = new SceneState(parse(x3d(
      '<Collision><Shape><Box/></Shape><Shape containerField="proxy"><Sphere radius="5"/></Shape></Collision>'
      + '<StaticGroup><Shape><Cone/></Shape></StaticGroup>'
      + '<Anchor url=\'"https://example.org/"\' description="a link"><Shape><Cylinder/></Shape></Anchor>')));
    expect(drawn(s)).toEqual(['Box', 'Cone', 'Cylinder']);
    expect(s.scene.warnings.filter((w) => w.code !== 'unsupported-field')).toEqual([]);
  });

  it('a light in a choice not taken shines on nothing, and shines again when it is chosen', () => {
    const text = x3d('<Switch DEF="sw" whichChoice="-1"><DirectionalLight global="true" direction="0 0 -1" color="1 0 0"/></Switch>'
      + '<NavigationInfo headlight="false"/><Shape><Appearance><Material diffuseColor="1 1 1"/></Appearance><Box/></Shape>');
    const s = new SceneState(parse(text));
    const dark = renderSvg(s, { width: 64, height: 64, shading: 'flat' }).svg;
    expect(dark).not.toMatch(/fill="#[1-9a-f][0-9a-f]0000"/);
    s.setField(s.scene.children[0]!, 'whichChoice', 0);
    s.update();
    expect(renderSvg(s, { width: 64, height: 64, shading: 'flat' }).svg).toMatch(/fill="#[1-9a-f][0-9a-f]0000"/);
  });

  it('one Renderer follows whichChoice from frame to frame, with exact visibility and with painter\'s order', () => {
    for (const visibility of ['exact', 'painter'] as const) {
      const s = new SceneState(parse(x3d(`<Viewpoint position="0 0 6"/><Switch whichChoice="0">${CHOICES}</Switch>`
        + '<Transform translation="0 0 -2"><Shape><Box size="4 4 0.1"/></Shape></Transform>')));
      const r = new Renderer(s, { visibility }), camera = cameraFor(s);
      const shapesDrawn = (): number[] => {
        r.render(camera, 100, 100);
        return [...new Set(Array.from(r.frame.shape.subarray(0, r.frame.count)))].sort();
      };
      expect(shapesDrawn(), visibility).toEqual([0, 3]);
      s.setField(s.scene.children[1]!, 'whichChoice', 1);
      expect(shapesDrawn(), visibility).toEqual([1, 3]);
      s.setField(s.scene.children[1]!, 'whichChoice', -1);
      expect(shapesDrawn(), visibility).toEqual([3]);
    }
  });
});

describe('LOD', () => {
  it('chooses the level from range: i between range[i − 1] and range[i], the last for too few levels, the first for none', () => {
    expect([0, 9.99, 10, 19.99, 20, 1e9].map((d) => lodLevel([10, 20], 3, d))).toEqual([0, 0, 1, 1, 2, 2]);
    // two levels for two ranges: the last repeats beyond them
    expect([5, 15, 25].map((d) => lodLevel([10, 20], 2, d))).toEqual([0, 1, 1]);
    // more levels than ranges and one: the extra ones are never drawn
    expect([5, 15].map((d) => lodLevel([10], 4, d))).toEqual([0, 1]);
    expect(lodLevel([], 3, 100)).toBe(0);
  });

  it('draws only the level for the viewer\'s distance from center, in the LOD\'s own coordinates, and switches at the range', () => {
    // the LOD's coordinates are scaled ×2 and moved 10 along x: center (1 0 0) is at world (12 0 0)
    const text = x3d('<Viewpoint position="12 0 30"/><Transform translation="10 0 0" scale="2 2 2">'
      + `<LOD center="1 0 0" range="4 8">${CHOICES}</LOD></Transform>`);
    for (const [_name, parse] of BOTH) {
      const s = new SceneState(parse(text));
      const r = new Renderer(s), camera = cameraFor(s);
      const at = (worldZ: number): string[] => {
        camera.position[2] = worldZ;
        r.render(camera, 100, 100);
        return drawn(s);
      };
      // local distance = world distance / 2: ranges 4 and 8 are 8 and 16 world units from (12 0 0)
      expect(at(7.9)).toEqual(['Box']);
      expect(at(8.01)).toEqual(['Sphere']);
      expect(at(15.99)).toEqual(['Sphere']);
      expect(at(16.01)).toEqual(['Cone']);
      expect(at(3)).toEqual(['Box']);
      // and a frame is drawn of the chosen level only
      expect(new Set(Array.from(r.frame.shape.subarray(0, r.frame.count)))).toEqual(new Set([0]));
    }
  });

  it('reads an X3D 3.0 LOD whose children are named level', () => {
    const s = new SceneState(BOTH[0]![1](x3d('<LOD range="5"><Shape containerField="level"><Box/></Shape><Shape containerField="level"><Sphere/></Shape></LOD>')));
    expect(s.shapes.map((i) => i.geometry.nodeType)).toEqual(['Box', 'Sphere']);
    expect(drawn(s)).toEqual(['Box']);
    s.chooseLevels(0, 0, 50);
    expect(drawn(s)).toEqual(['Sphere']);
  });
});

describe('NavigationInfo visibilityLimit', () => {
  it('is the far plane: a shape wholly beyond it is culled, and a face across it is cut where it crosses', () => {
    // eye 1 above a floor running from 2 to 100 ahead; a box 50 ahead
    const s = new SceneState(BOTH[0]![1](x3d('<NavigationInfo visibilityLimit="20"/><Viewpoint position="0 1 0"/>'
      + '<Shape><IndexedFaceSet solid="false" coordIndex="0 1 2 3"><Coordinate point="-5 0 -2 5 0 -2 5 0 -100 -5 0 -100"/></IndexedFaceSet></Shape>'
      + '<Transform translation="0 1 -50"><Shape><Box/></Shape></Transform>')));
    const r = new Renderer(s);
    r.render(cameraFor(s), 200, 200);
    const f = r.frame, v = r.currentView;
    expect(f.stats.shapesCulled).toBe(1);
    expect(new Set(Array.from(f.shape.subarray(0, f.count)))).toEqual(new Set([0]));
    // the floor's far edge is now at depth 20: 1 / 20 of the focal length below the centre
    let top = Infinity;
    for (let k = f.start[0]!; k < f.start[f.count]!; k++) top = Math.min(top, f.xy[k * 2 + 1]!);
    expect(top).toBeCloseTo(100 + v.focal / 20, 6);
    // without the limit the floor runs on to depth 100
    s.setField(s.navigationInfo!, 'visibilityLimit', 0);
    r.render(cameraFor(s), 200, 200);
    const g = r.frame;
    expect(g.stats.shapesCulled).toBe(0);
    let far = Infinity;
    for (let p = 0; p < g.count; p++) {
      if (g.shape[p] !== 0) continue; // the floor's polygons only: the box is drawn now too
      for (let k = g.start[p]!; k < g.start[p + 1]!; k++) far = Math.min(far, g.xy[k * 2 + 1]!);
    }
    expect(far).toBeCloseTo(100 + v.focal / 100, 6);
  });
});

describe('bounding boxes the file gives (bboxCenter, bboxSize)', () => {
  const culled = (body: string): { culled: number; drawn: number } => {
    const state = new SceneState(BOTH[1]![1](x3d(`<Viewpoint position="0 0 10"/>${body}`)));
    const r = new Renderer(state);
    r.render(cameraFor(state), 64, 48);
    return { culled: r.frame.stats.shapesCulled, drawn: r.frame.stats.drawn };
  };

  it('culls what a group holds when its box is out of view, in the group\'s own coordinates, from Transform to Inline', () => {
    // the boxes are the author's word for where the children are: one far to the side culls them though they are in view
    expect(culled('<Group bboxCenter="100 0 0" bboxSize="1 1 1"><Shape><Box/></Shape></Group>')).toEqual({ culled: 1, drawn: 0 });
    expect(culled('<Group bboxCenter="0 0 0" bboxSize="2 2 2"><Shape><Box/></Shape></Group>').culled).toBe(0);
    // a Transform's box is in its children's coordinates: the translation carries it out of view
    expect(culled('<Transform translation="100 0 0" bboxSize="2 2 2"><Transform translation="-100 0 0"><Shape><Box/></Shape></Transform></Transform>').culled).toBe(1);
    expect(culled('<Transform translation="100 0 0" bboxCenter="-100 0 0" bboxSize="2 2 2"><Transform translation="-100 0 0"><Shape><Box/></Shape></Transform></Transform>').culled).toBe(0);
    // the default −1 −1 −1 gives no box; the innermost box decides
    expect(culled('<Group><Shape><Box/></Shape></Group>').culled).toBe(0);
    expect(culled('<Group bboxSize="1000 1000 1000"><Switch whichChoice="0" bboxCenter="0 100 0" bboxSize="1 1 1"><Shape><Box/></Shape></Switch></Group>').culled).toBe(1);
  });
});
