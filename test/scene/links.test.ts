// Anchor links (ISO/IEC 19775-1, 9.4.1): which urls are ever followed, and
// how a standalone picture makes its anchored shapes links.
import { describe, expect, it } from 'vitest';
import { renderSvg } from '../../src/render-to-string.js';
import { anchorLink } from '../../src/scene/links.js';
import type { AnchorNode } from '../../src/x3d/graph.js';
import { urlKind } from '../../src/x3d/urls.js';
import { polygonsOf } from '../helpers/svg.js';
import { parseXml, x3d } from '../helpers/parse.js';

describe('Anchor links', () => {
  it('follows only http(s), relative and #Viewpoint urls', () => {
    expect(['https://example.org/a', 'HTTP://x', 'page.x3d', '../up/b.html?q=1#s', '//cdn.example/x', '#Top']
      .map(urlKind)).toEqual(['url', 'url', 'url', 'url', 'url', 'fragment']);
    expect(['javascript:alert(1)', ' JavaScript:alert(1)', 'data:text/html,<b>', 'file:///etc/passwd', 'vbscript:x', '#', '', 'a\u0000b']
      .map(urlKind)).toEqual([null, null, null, null, null, null, null, null]);
  });

  it('takes the first url that may be followed, its target from parameter, its title from description', () => {
    const a = parseXml(x3d(`<Anchor url='"javascript:alert(1)" "next.html" "https://example.org/"' parameter='"target=_blank"'
      description="The next page"><Shape><Box/></Shape></Anchor>`));
    expect(anchorLink(a.children[0] as AnchorNode)).toEqual({ kind: 'url', href: 'next.html', target: '_blank', title: 'The next page' });
    // the unsafe one is named, and never written
    expect(a.warnings.map((w) => w.code)).toEqual(['unsafe-url']);
    expect(a.warnings[0]!.message).toMatch(/'javascript:alert\(1\)' is not an http\(s\), relative or #Viewpoint URL/);
    const v = parseXml(x3d('<Anchor url=\'"#Far%20view"\'><Shape><Box/></Shape></Anchor>')).children[0] as AnchorNode;
    expect(anchorLink(v)).toEqual({ kind: 'viewpoint', name: 'Far view', title: '' });
  });

  it('wraps an anchored shape\'s polygons in <a> in the standalone SVG, and nothing else', () => {
    const svg = renderSvg(x3d(`<Viewpoint position="0 0 8"/>
      <Anchor url='"https://example.org/?a=1&amp;b=2"' description='Example &lt;site&gt;' parameter='"target=_top"'>
        <Transform translation="-2 0 0"><Shape><Box/></Shape></Transform></Anchor>
      <Transform translation="2 0 0"><Shape><Sphere/></Shape></Transform>
      <Anchor url='"#Home"'><Transform translation="0 2 0"><Shape><Cone/></Shape></Transform></Anchor>
      <Anchor url='"javascript:void(0)"'><Transform translation="0 -2 0"><Shape><Cylinder/></Shape></Transform></Anchor>`), { width: 200, height: 200, parser: 'xml' }).svg;
    const links = [...svg.matchAll(/<a href="([^"]*)"( target="[^"]*")?>(<title>[^<]*<\/title>)?/g)].map((m) => m.slice(1));
    expect(links).toEqual([['https://example.org/?a=1&amp;b=2', ' target="_top"', '<title>Example &lt;site&gt;</title>']]);
    // the box's two faces seen (front and right) are inside the one <a>; the sphere, cone and cylinder are outside it
    const inside = svg.slice(svg.indexOf('<a '), svg.indexOf('</a>'));
    expect(polygonsOf(inside)).toHaveLength(2);
    expect(polygonsOf(svg).length).toBeGreaterThan(30);
    expect(svg).not.toMatch(/javascript|#Home/);
  });

  it('keeps the links in the regions and pen-and-ink styles: an <a> over what the linked shapes show', () => {
    const text = x3d(`<Viewpoint position="0 0 8"/>
      <Anchor url='"page.html"' description="A page"><Transform translation="-2 0 0"><Shape><Box/></Shape></Transform></Anchor>
      <Transform translation="2 0 0"><Shape><Sphere/></Shape></Transform>
      <Anchor url='"#Home"'><Transform translation="0 2 0"><Shape><Cone/></Shape></Transform></Anchor>`);
    for (const style of ['regions', 'pen-and-ink'] as const) {
      const svg = renderSvg(text, { width: 200, height: 200, parser: 'xml', style }).svg;
      const links = [...svg.matchAll(/<a href="([^"]*)"><title>([^<]*)<\/title><path d="([^"]*)" fill="transparent"\/><\/a>/g)];
      expect(links.map((m) => [m[1], m[2]]), style).toEqual([['page.html', 'A page']]);
      // the area is the box's, on the left half of the picture
      const xs = [...links[0]![3]!.matchAll(/[ML]([\d.]+) /g)].map((m) => Number(m[1]));
      expect(Math.max(...xs), style).toBeLessThan(100);
      expect(Math.min(...xs), style).toBeGreaterThanOrEqual(0);
    }
  });
});
