// Refinement in the renderer: made once for what it depends on, kept while
// the viewer moves, not remade frame after frame while a light moves, and
// the same from either side of a two-sided surface.
import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { orbit } from '../../src/ui/navigate.js';
import type { PointLightNode } from '../../src/x3d/graph.js';
import { parseXml, x3d } from '../helpers/parse.js';

// a wide square of two triangles, two-sided, and a point light close over its middle: its pool has no vertex in it
const SQUARE = `<Shape><Appearance><Material diffuseColor="0.8 0.8 0.8"/></Appearance>
  <IndexedFaceSet solid="false" coordIndex="0 1 2 -1 0 2 3 -1"><Coordinate point="-4 0 -4, -4 0 4, 4 0 4, 4 0 -4"/></IndexedFaceSet></Shape>`;
const scene = (viewpoint: string): SceneState => new SceneState(parseXml(x3d(`<NavigationInfo headlight="false"/>${viewpoint}
  <PointLight DEF="L" location="0.3 0.6 -0.2" attenuation="0 0 1"/>${SQUARE}`)));
const ABOVE = '<Viewpoint position="0 9 0.01" orientation="1 0 0 -1.57"/>';
const BELOW = '<Viewpoint position="0 -9 0.01" orientation="1 0 0 1.57"/>';

describe('refined meshes in the renderer', () => {
  it('cuts up a face a near light\'s pool falls on, and keeps the cut mesh as the viewer turns', () => {
    const s = scene(ABOVE), r = new Renderer(s), camera = cameraFor(s);
    r.render(camera, 400, 400);
    const mesh = r.meshOf(0)!;
    expect(mesh.faceCount).toBeGreaterThan(50);
    orbit(camera, camera.centerOfRotation, 0.2, 0.1);
    r.render(camera, 400, 400);
    expect(r.meshOf(0)).toBe(mesh);
  });

  it('is the same seen from either side of a two-sided surface', () => {
    const a = scene(ABOVE), b = scene(BELOW), ra = new Renderer(a), rb = new Renderer(b);
    ra.render(cameraFor(a), 400, 400);
    rb.render(cameraFor(b), 400, 400);
    expect(rb.meshOf(0)!.faceCount).toBe(ra.meshOf(0)!.faceCount);
  });

  it('draws the plain mesh while the light moves, and cuts it again once the light holds still', () => {
    const s = scene(ABOVE), r = new Renderer(s), camera = cameraFor(s);
    r.render(camera, 400, 400);
    const light = s.lights[0]!.node as PointLightNode;
    const counts: number[] = [];
    for (let i = 1; i <= 4; i++) {
      s.setField(light, 'location', [0.3 + i * 0.2, 0.6, -0.2]);
      r.render(camera, 400, 400);
      counts.push(r.meshOf(0)!.faceCount);
    }
    expect(counts).toEqual([2, 2, 2, 2]);
    // still: the next frame is cut again, for where the light is now
    r.invalidate();
    r.render(camera, 400, 400);
    expect(r.meshOf(0)!.faceCount).toBeGreaterThan(50);
  });
});

describe('refinement and maxPolygons', () => {
  it('never takes a frame past maxPolygons: what the limit leaves is shared out, the rest drawn unrefined', () => {
    // 100 squares under a near point light: each would be cut up, the limit allows a few of them
    const square = '<IndexedFaceSet coordIndex="0 1 2 3 -1"><Coordinate point="-0.5 -0.5 0, 0.5 -0.5 0, 0.5 0.5 0, -0.5 0.5 0"/></IndexedFaceSet>';
    const boxes = Array.from({ length: 100 }, (_, i) => `<Transform translation="${(i % 10) * 1.2 - 5.4} ${Math.floor(i / 10) * 1.2 - 5.4} 0"><Shape><Appearance><Material/></Appearance>${square}</Shape></Transform>`).join('');
    const s = new SceneState(parseXml(x3d(`<NavigationInfo headlight="false"/><Viewpoint position="0 0 14"/><PointLight location="0 0 1.5" attenuation="0 0 1"/>${boxes}`)));
    const plain = new Renderer(s);
    plain.render(cameraFor(s), 400, 400);
    const cut = s.shapes.reduce((n, x) => n + plain.meshOf(x.id)!.faceCount, 0);
    expect(cut).toBeGreaterThan(150);
    // a limit that leaves room for half of what refinement adds
    const limit = 100 + Math.floor((cut - 100) / 2);
    const r = new Renderer(s, { maxPolygons: limit });
    r.render(cameraFor(s), 400, 400);
    const total = s.shapes.reduce((n, x) => n + r.meshOf(x.id)!.faceCount, 0);
    expect(total).toBeLessThanOrEqual(limit);
    expect(total).toBeGreaterThan(100); // some were cut up, within the limit
  });
});
