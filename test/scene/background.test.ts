// The bound Background as the picture's background (ISO/IEC 19775-1, 24.2.1,
// 24.4.1): the first one, its first sky colour, its transparency; the
// background option above it.
import { describe, expect, it } from 'vitest';
import { renderSvg } from '../../src/render-to-string.js';
import { parseXml, x3d } from '../helpers/parse.js';

const rect = (svg: string): string | null => /<rect width="[^"]*" height="[^"]*" fill="([^"]*)"\/>/.exec(svg)?.[1] ?? null;
const draw = (body: string, options = {}): string => renderSvg(x3d(`${body}<Shape><Box/></Shape>`), { width: 64, height: 64, parser: 'xml', ...options }).svg;

describe('Background', () => {
  it('fills the picture with the first Background\'s sky colour', () => {
    expect(rect(draw('<Background skyColor="0.2 0.4 1"/><Background skyColor="1 0 0"/>'))).toBe('#3366ff');
    // no Background: X3D's default black
    expect(rect(draw(''))).toBe('#000000');
    // the regions and pen-and-ink styles take it too, instead of their white paper
    expect(rect(draw('<Background skyColor="0.2 0.4 1"/>', { style: 'regions' }))).toBe('#3366ff');
  });

  it('draws its transparency, and a wholly transparent one is no background at all', () => {
    expect(rect(draw('<Background skyColor="1 0.5 0" transparency="0.25"/>'))).toBe('rgba(255, 128, 0, 0.75)');
    expect(rect(draw('<Background skyColor="1 0.5 0" transparency="1"/>'))).toBeNull();
  });

  it('gives way to the background option', () => {
    expect(rect(draw('<Background skyColor="0.2 0.4 1"/>', { background: '#ffffff' }))).toBe('#ffffff');
    expect(rect(draw('<Background skyColor="0.2 0.4 1"/>', { background: null }))).toBeNull();
  });

  it('draws its bands over its first sky colour, and its panorama over them, each image the right way up from inside', () => {
    const scene = parseXml(x3d(`<Viewpoint position="0 0 0" fieldOfView="1.5"/><Background skyColor="0 0 1 1 1 1" skyAngle="1.2" groundColor="0 1 0"
      frontUrl='"front.png"' topUrl='"top.png"'/>`));
    expect(scene.warnings).toEqual([]);
    const out = renderSvg(scene, { width: 64, height: 64 });
    expect(rect(out.svg)).toBe('#0000ff');
    expect(out.svg).toContain('fill="#00ff00"');
    // the front image fills the view (90° of it at 86°), as one piece seen head on, after the bands
    expect(out.svg.match(/<image id="[^"]+" href="front\.png"/g)).toHaveLength(1);
    expect(out.svg).not.toContain('top.png"');
    const piece = /<pattern id="[^"]+" [^>]*patternTransform="matrix\(([^)]+)\)"/.exec(out.svg)!;
    const [a, b, c, d, e, f] = piece[1]!.split(' ').map(Number);
    // s runs to the right and t up: (0, 0) at the lower left, beyond the picture's corner (the cube's face is wider than the view)
    expect(a).toBeGreaterThan(0); expect(d).toBeLessThan(0); expect(Math.abs(b!) + Math.abs(c!)).toBeLessThan(1e-6);
    expect(e).toBeLessThan(0); expect(f).toBeGreaterThan(64);
    const body = out.svg.slice(out.svg.indexOf('</defs>'));
    expect(body.indexOf('fill="#00ff00"')).toBeLessThan(body.indexOf('fill="url(#'));
  });

  it('turns its panorama with the Transforms around it, not with the viewer', () => {
    const at = (extra: string): string => renderSvg(parseXml(x3d(`<Viewpoint position="5 3 2" fieldOfView="1.5" orientation="0 1 0 1.5708"/>
      <Transform rotation="0 1 0 ${extra}"><Background frontUrl='"front.png"' leftUrl='"left.png"'/></Transform>`)), { width: 64, height: 64 }).svg;
    // looking along −X: the left image ahead; the Background turned a quarter about +Y brings the front image there
    expect(at('0')).toContain('href="left.png"');
    expect(at('0')).not.toContain('href="front.png"');
    expect(at('1.5708')).toContain('href="front.png"');
  });
});
