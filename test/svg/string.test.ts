// FillProperties in the SVG text: hatch patterns defined once per style and
// colour, each hatched polygon repeated right after itself in its pattern,
// a shape that is not filled drawn in its pattern alone, and one neither
// filled nor hatched not drawn at all.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { renderSvg, renderToString } from '../../src/render-to-string.js';
import { parseXml, x3d } from '../helpers/parse.js';
import { polygonsOf } from '../helpers/svg.js';

const shape = (geometry: string, fill = '', material = ''): string =>
  `<Shape><Appearance><Material ${material}/>${fill}</Appearance>${geometry}</Shape>`;
const render = (scene: string, options = {}): ReturnType<typeof renderSvg> => renderSvg(parseXml(x3d(scene)), options);

interface Pattern { units: string; width: string; height: string; transform: string; d: string; fill: string; stroke: string; strokeWidth: string }

/** The <pattern> elements of an SVG string, by id. */
function patternsOf(svg: string): Map<string, Pattern> {
  const out = new Map<string, Pattern>();
  for (const m of svg.matchAll(/<pattern ([^>]*)><path ([^>]*)\/><\/pattern>/g)) {
    const a = (attrs: string, name: string): string => new RegExp(`\\b${name}="([^"]*)"`).exec(attrs)?.[1] ?? '';
    out.set(a(m[1]!, 'id'), {
      units: a(m[1]!, 'patternUnits'), width: a(m[1]!, 'width'), height: a(m[1]!, 'height'), transform: a(m[1]!, 'patternTransform'),
      d: a(m[2]!, 'd'), fill: a(m[2]!, 'fill'), stroke: a(m[2]!, 'stroke'), strokeWidth: a(m[2]!, 'stroke-width'),
    });
  }
  return out;
}

const patternId = (fill: string): string | null => /^url\(#(.+h\d+)\)$/.exec(fill)?.[1] ?? null;

const TWO_SPHERES = '<Transform translation="-1.5 0 0">' + shape('<Sphere/>', '<FillProperties hatchStyle="5" hatchColor="1 0 0"/>') + '</Transform>'
  + '<Transform translation="1.5 0 0">' + shape('<Sphere/>', '<FillProperties hatchStyle="5" hatchColor="1 0 0"/>', 'diffuseColor="0 0 1"') + '</Transform>';

describe('hatching in the SVG text', () => {
  for (const visibility of ['exact', 'painter'] as const) {
    for (const shading of ['flat', 'gouraud'] as const) {
      it(`repeats each polygon of a hatched shape right after itself, in its pattern (${visibility}, ${shading})`, () => {
        // two spheres and a box in front of them, overlapping on screen
        const { svg, stats } = render(TWO_SPHERES + '<Transform translation="0 0 1.5" rotation="1 1 0 0.5">'
          + shape('<Box/>', '<FillProperties hatchStyle="3" hatchColor="0 0 0"/>') + '</Transform>', { visibility, shading });
        const polys = polygonsOf(svg);
        const hatched = polys.filter((p) => patternId(p.fill));
        expect(hatched.length).toBeGreaterThan(100);
        expect(stats.hatches).toBe(hatched.length);
        expect(stats.drawn).toBe(polys.length);
        // every polygon in is culled or drawn; pieces cut for shading and hatching repeats add to those drawn
        expect(stats.polygonsIn + stats.shadingPieces + stats.hatches)
          .toBe(stats.culledBackface + stats.culledFrustum + stats.culledOccluded + stats.drawn);
        polys.forEach((p, i) => {
          if (!patternId(p.fill)) return;
          // the same outline, just drawn filled
          expect(patternId(polys[i - 1]!.fill)).toBeNull();
          expect(p.points).toEqual(polys[i - 1]!.points);
        });
        // one pattern per style and colour used: the spheres share theirs
        const patterns = patternsOf(svg);
        expect(patterns.size).toBe(2);
        expect(new Set(hatched.map((p) => patternId(p.fill))).size).toBe(2);
        for (const p of hatched) expect(patterns.has(patternId(p.fill)!)).toBe(true);
        expect([...patterns.values()].map((p) => [p.stroke, p.transform]).sort()).toEqual([['#000000', 'rotate(-45)'], ['#ff0000', '']]);
        // every shape is hatched: each fill, flat or gradient, has its hatching after it
        expect(polys.length).toBe(2 * hatched.length);
        expect(polys.some((p) => /^#0000[0-9a-f]{2}$/.test(p.fill) || /^url\(#.+-\d+\)$/.test(p.fill))).toBe(true);
      });
    }
  }

  it('defines the six styles as lines 8 px apart and 1 px wide, fixed to the screen', () => {
    const { svg } = renderSvg(parseXml(readFileSync('scenes/hatching.x3d', 'utf8')), { width: 640, height: 480 });
    const patterns = [...patternsOf(svg).values()];
    expect(patterns).toHaveLength(6);
    for (const p of patterns) {
      expect([p.units, p.width, p.height, p.fill, p.strokeWidth]).toEqual(['userSpaceOnUse', '8', '8', 'none', '1']);
    }
    // top left to bottom right: horizontal, vertical, the two slopes, the two crosshatches
    expect(patterns.map((p) => [p.d, p.transform]).sort()).toEqual([
      ['M0 4.5H8', ''], ['M0 4.5H8', 'rotate(-45)'], ['M0 4.5H8', 'rotate(45)'],
      ['M0 4.5H8M4.5 0V8', ''], ['M0 4.5H8M4.5 0V8', 'rotate(45)'], ['M4.5 0V8', ''],
    ]);
  });

  it('draws style 7 as style 3, and a style it does not draw as style 1', () => {
    const svgOf = (style: number): string => render(shape('<Box/>', `<FillProperties hatchStyle="${style}"/>`)).svg;
    expect(svgOf(7)).toBe(svgOf(3));
    expect(svgOf(0)).toBe(svgOf(1));
    expect(svgOf(42)).toBe(svgOf(1));
    expect([...patternsOf(svgOf(1)).values()].map((p) => [p.d, p.transform, p.stroke])).toEqual([['M0 4.5H8', '', '#ffffff']]);
  });

  it('has no patterns and the same text as without the node when nothing is hatched', () => {
    const plain = render(TWO_SPHERES.replace(/<FillProperties [^>]*\/>/g, '')).svg;
    expect(plain).not.toMatch(/<pattern|h\d+\)/);
    expect(render(TWO_SPHERES.replace(/hatchStyle="5"/g, 'hatched="false"')).svg).toBe(plain);
    // a hatched shape outside the view defines nothing either
    const away = render('<Viewpoint position="0 0 10"/>' + '<Transform translation="0 40 0">'
      + shape('<Box/>', '<FillProperties/>') + '</Transform>' + shape('<Box/>'), { shading: 'flat' });
    expect(away.svg).not.toMatch(/<pattern/);
    expect(away.stats.hatches).toBe(0);
  });

  it('draws a shape that is not filled in its pattern alone, and what is behind it shows', () => {
    // eight small boxes behind a large one: filled, it hides them all
    let behind = '';
    for (let i = 0; i < 8; i++) behind += `<Transform translation="${(i % 4) - 1.5} ${i < 4 ? -0.6 : 0.6} -6">${shape('<Box size="0.5 0.5 0.5"/>', '', 'diffuseColor="0 1 0"')}</Transform>`;
    const front = (fill: string): ReturnType<typeof renderSvg> => render(behind + shape('<Box size="6 4 1"/>', fill, 'diffuseColor="1 0 0"'), { shading: 'flat' });
    const filled = front('');
    expect(filled.stats.occluded).toBe(8);
    expect(polygonsOf(filled.svg).map((p) => p.fill)).toEqual(['#ff0000']);

    const open = front('<FillProperties filled="false" hatchColor="1 1 0"/>');
    expect(open.stats.occluded).toBe(0);
    const fills = polygonsOf(open.svg).map((p) => p.fill);
    // the small boxes are drawn; the large one is only its hatching, with no fill of its own and no repeat
    expect(fills.filter((f) => f === '#00ff00').length).toBeGreaterThanOrEqual(8);
    expect(fills).not.toContain('#ff0000');
    expect(fills.filter((f) => patternId(f))).toHaveLength(1);
    expect(fills[fills.length - 1]).toMatch(/^url\(#.+h0\)$/);
    expect(open.stats.hatches).toBe(0);
    expect([...patternsOf(open.svg).values()][0]!.stroke).toBe('#ffff00');
  });

  it('draws nothing for a shape neither filled nor hatched, and lets it hide nothing', () => {
    const other = '<Transform translation="0 0 -3">' + shape('<Sphere/>', '', 'diffuseColor="0 1 0"') + '</Transform>';
    const hidden = shape('<Box size="4 4 1"/>', '<FillProperties filled="false" hatched="false"/>', 'diffuseColor="1 0 0"');
    for (const visibility of ['exact', 'painter'] as const) {
      for (const shading of ['flat', 'gouraud'] as const) {
        const alone = render(other, { visibility, shading });
        const withHidden = render(other + hidden, { visibility, shading });
        expect(withHidden.svg).toBe(alone.svg);
        expect(withHidden.stats.drawn).toBe(alone.stats.drawn);
        expect(withHidden.stats.polygonsIn).toBe(alone.stats.polygonsIn);
      }
    }
    // inside a cluster of intersecting shapes too
    const crossing = shape('<Sphere radius="1.2"/>', '<FillProperties filled="false" hatched="false"/>');
    const cluster = render(shape('<Box/>') + crossing, { shading: 'flat' });
    expect(cluster.stats.clusters).toBe(1);
    const s = cluster.stats;
    expect(s.polygonsIn).toBe(s.culledBackface + s.culledFrustum + s.culledOccluded + s.drawn);
    expect(polygonsOf(cluster.svg).map((p) => p.fill).every((f) => f === '#cccccc')).toBe(true);
  });

  it('gives pictures that differ only in their hatching different pattern ids', () => {
    const a = render(shape('<Box/>', '<FillProperties hatchColor="1 0 0"/>'), { shading: 'flat' }).svg;
    const b = render(shape('<Box/>', '<FillProperties hatchColor="0 0 1"/>'), { shading: 'flat' }).svg;
    const ids = (svg: string): string[] => [...patternsOf(svg).keys()];
    expect(ids(a)).toHaveLength(1);
    expect(ids(a)).not.toEqual(ids(b));
    expect(renderToString(parseXml(x3d(shape('<Box/>', '<FillProperties/>'))), { idPrefix: 'left-' })).toMatch(/<pattern id="left-h0"/);
  });
});
