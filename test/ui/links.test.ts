// @vitest-environment jsdom
// An interactive Viewer's Anchors as links the keyboard reaches: one
// focusable element with role "link" per Anchor in view, named by its
// description, framing its shapes; Enter follows it; out of view, out of
// the Tab order.
import { describe, expect, it, vi } from 'vitest';
import { Viewer } from '../../src/ui/viewer.js';

const scene = `<X3D version="4.0"><Scene>
  <Viewpoint DEF="Front" position="0 0 10"/><Viewpoint DEF="Side" description="Side" position="10 0 0" orientation="0 1 0 1.5708"/>
  <Transform translation="-2 0 0"><Anchor url='"https://example.com/page.html"' description="The page"><Shape><Box/></Shape></Anchor></Transform>
  <Transform translation="2 0 0"><Anchor url='"#Side"'><Shape><Sphere/></Shape></Anchor></Transform>
  <Transform translation="0 40 0"><Anchor url='"far.html"' description="Far away"><Shape><Box/></Shape></Anchor></Transform>
  <Anchor url='"javascript:alert(1)"' description="Never"><Shape><Cone/></Shape></Anchor>
</Scene></X3D>`;

describe('Anchor links in the live picture', () => {
  it('gives each Anchor in view a focusable, named link framing its shapes, and Enter follows it', () => {
    const host = document.createElement('div');
    document.body.appendChild(host);
    const v = new Viewer(host, { width: 200, height: 100, parser: 'xml', adaptive: false });
    v.load(scene, { file: 'https://example.com/w/world.x3d' });
    const links = [...v.svg.querySelectorAll('[role="link"]')];
    // the javascript: one is no link at all
    expect(links.map((l) => l.getAttribute('aria-label'))).toEqual(['The page', 'Viewpoint Side', 'Far away']);
    const focusable = links.filter((l) => l.getAttribute('tabindex') === '0');
    expect(focusable.map((l) => l.getAttribute('aria-label'))).toEqual(['The page', 'Viewpoint Side']);
    // the frame is round the box on the left half of the picture
    const box = links[0]!.querySelector('rect')!;
    const x = Number(box.getAttribute('x')), w = Number(box.getAttribute('width'));
    expect(x).toBeGreaterThan(0);
    expect(x + w).toBeLessThan(100);
    const open = vi.fn();
    vi.stubGlobal('open', open);
    Object.defineProperty(window, 'open', { value: open, configurable: true });
    links[0]!.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
    expect(open).toHaveBeenCalledWith('https://example.com/page.html', '_self', 'noopener');
    links[1]!.dispatchEvent(new KeyboardEvent('keydown', { key: ' ', bubbles: true }));
    expect(v.viewpoint).toBe(1);
    v.destroy();
    expect(host.querySelector('[role="link"]')).toBeNull();
    vi.unstubAllGlobals();
  });
});
