// Fog (ISO/IEC 19775-1, 24.4.1; the lighting equation of 17.2.2.4) against
// hand-computed colours.
import { describe, expect, it } from 'vitest';
import * as mat4 from '../../src/math/mat4.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { FogState } from '../../src/shade/fog.js';
import type { FogNode } from '../../src/x3d/graph.js';
import { parseXml, x3d } from '../helpers/parse.js';

const fog = (over: Partial<FogNode>): FogNode =>
  ({ nodeType: 'Fog', line: 0, column: 0, color: [1, 1, 1], fogType: 'LINEAR', visibilityRange: 10, ...over });

describe('fog', () => {
  it('LINEAR: f0 = (v − d) / v; EXPONENTIAL: f0 = exp(−d / (v − d)); none past v', () => {
    const f = new FogState();
    f.set(fog({}), mat4.create(), [0, 0, 0]);
    expect([0, 2.5, 5, 9.99, 10, 50].map((d) => f.factor(0, 0, -d))).toEqual([1, 0.75, 0.5, expect.closeTo(0.001, 6), 0, 0]);
    f.set(fog({ fogType: 'EXPONENTIAL' }), mat4.create(), [0, 0, 0]);
    expect(f.factor(0, 5, 0)).toBeCloseTo(Math.exp(-1), 12);
    expect(f.factor(0, 0, 0)).toBe(1);
    expect(f.factor(0, 0, 10)).toBe(0);
    // visibilityRange 0: no fog at all
    f.set(fog({ visibilityRange: 0 }), mat4.create(), [0, 0, 0]);
    expect(f.on).toBe(false);
  });

  it('measures the distance in the Fog\'s own coordinates: a Fog scaled by 2 reaches twice as far', () => {
    const s = new SceneState(parseXml(x3d('<Transform scale="2 2 2" translation="5 0 0"><Fog visibilityRange="10"/></Transform>')));
    const f = new FogState();
    f.set(s.fog!.node, s.worldOf(mat4.create(), s.fog!.parent), [0, 0, 0]);
    expect(f.factor(0, 0, -10)).toBeCloseTo(0.5, 12); // 10 world units are 5 of the Fog's
    expect(f.beyond(0, 0, -25, 4.9)).toBe(true); // nearest point 20.1 world units away: past 20
    expect(f.beyond(0, 0, -25, 5.1)).toBe(false);
  });

  it('blends the fog colour in as the equation says: flat at the face centre, and a shape wholly past the range is not drawn', () => {
    // an unlit red box (emissive 1 0 0) whose front face centre is 5 from the eye, in white fog of range 10: (1, 0.5, 0.5)
    const text = x3d('<Viewpoint position="0 0 6"/><Fog color="1 1 1" visibilityRange="10"/>'
      + '<Shape><Appearance><Material diffuseColor="0 0 0" emissiveColor="1 0 0"/></Appearance><Box/></Shape>'
      + '<Transform translation="0 0 -30"><Shape><Box size="20 20 1"/></Shape></Transform>');
    const { svg, stats } = renderSvg(text, { width: 100, height: 100, shading: 'flat', parser: 'xml' });
    expect(svg).toContain('fill="#ff8080"');
    expect(stats.shapesCulled).toBe(1); // the far box lies wholly in the fog
    // the same scene without the Fog: pure red
    expect(renderSvg(text.replace(/<Fog[^>]*\/>/, ''), { width: 100, height: 100, shading: 'flat', parser: 'xml' }).svg).toContain('fill="#ff0000"');
  });

  it('Gouraud shading fogs each vertex: a face running away from the eye turns to fog along it', () => {
    const s = new SceneState(parseXml(x3d('<Viewpoint position="0 1 4"/><Fog color="0 0 1" visibilityRange="12"/>'
      + '<Transform rotation="1 0 0 -1.5708"><Shape><Appearance><Material diffuseColor="0 0 0" emissiveColor="1 1 0"/></Appearance>'
      + '<Box size="2 20 0.01"/></Shape></Transform>')));
    const r = new Renderer(s);
    r.render(cameraFor(s), 100, 100);
    const f = r.frame;
    expect(f.stats.gradients).toBeGreaterThan(0);
    // the ends of the gradients: near ends yellow with a little blue, far ends mostly blue
    const stops: number[] = [];
    for (let p = 0; p < f.count; p++) if (f.paint[p] === 1) stops.push(f.stops[p * 2]!, f.stops[p * 2 + 1]!);
    const blue = stops.map((c) => c & 255), red = stops.map((c) => (c >> 16) & 255);
    expect(Math.max(...blue) - Math.min(...blue)).toBeGreaterThan(60);
    expect(Math.max(...red) - Math.min(...red)).toBeGreaterThan(60);
  });
});
