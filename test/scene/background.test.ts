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

  it('names what it does not draw yet: images; its bands are drawn over its first sky colour', () => {
    const scene = parseXml(x3d('<Background skyColor="0 0 1 1 1 1" skyAngle="1.2" groundColor="0 1 0" frontUrl=\'"front.png"\'/>'));
    expect(scene.warnings.map((w) => [w.code, w.field])).toEqual([['unsupported-field', 'frontUrl']]);
    const out = renderSvg(scene, { width: 32, height: 32 });
    expect(rect(out.svg)).toBe('#0000ff');
    // the lower half green ground, the upper half in sky bands
    expect(out.stats.backdrop).toBeGreaterThan(2);
    expect(out.svg).toContain('fill="#00ff00"');
  });
});
