// @vitest-environment jsdom
// The Viewer reads the files a scene's Inlines name with the page's fetch,
// relative to the scene's file, and draws the scene again as each arrives;
// what a newer load() replaced is dropped.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { Viewer } from '../../src/ui/viewer.js';
import { livePolygons } from '../helpers/svg.js';

const doc = (body: string): string => `<X3D version="4.0"><Scene>${body}</Scene></X3D>`;

function viewer(onChange?: (what: string) => void): Viewer {
  const host = document.createElement('div');
  document.body.appendChild(host);
  return new Viewer(host, { width: 200, height: 150, parser: 'xml', ...(onChange ? { onChange } : {}) });
}

afterEach(() => vi.unstubAllGlobals());

describe('Viewer and Inline', () => {
  it('fetches each inlined file once, relative to the scene, and draws it when it arrives', async () => {
    const asked: string[] = [];
    const texts: Record<string, string> = {
      'https://example.com/w/parts/box.x3d': doc('<Shape><Appearance><Material diffuseColor="1 0 0"/></Appearance><Box/></Shape>'),
    };
    vi.stubGlobal('fetch', async (url: URL) => {
      asked.push(String(url));
      const text = texts[String(url)];
      return text ? new Response(text, { status: 200 }) : new Response('', { status: 404, statusText: 'Not Found' });
    });
    const changes: string[] = [];
    const v = viewer((w) => changes.push(w));
    const scene = v.load(doc('<Inline url=\'"parts/box.x3d"\'/><Transform translation="3 0 0"><Inline url=\'"parts/box.x3d"\'/></Transform><Inline url=\'"gone.x3d"\'/>'),
      { file: 'https://example.com/w/main.x3d' });
    expect(livePolygons(v.svg)).toHaveLength(0);
    await vi.waitFor(() => expect(livePolygons(v.svg).length).toBe(3));
    expect(changes).toContain('inline');
    expect(asked.sort()).toEqual(['https://example.com/w/gone.x3d', 'https://example.com/w/parts/box.x3d']);
    // (the front of each box, and the side of the one off to the right)
    await vi.waitFor(() => expect(scene.warnings.map((w) => w.code)).toContain('inline-failed'));
    expect(scene.warnings.find((w) => w.code === 'inline-failed')!.message).toContain('404 Not Found');
  });

  it('drops what arrives for a scene that a newer load() replaced', async () => {
    let release: () => void = () => {};
    const gate = new Promise<void>((done) => { release = done; });
    vi.stubGlobal('fetch', async () => { await gate; return new Response(doc('<Shape><Box/></Shape>'), { status: 200 }); });
    const v = viewer();
    v.load(doc('<Inline url=\'"late.x3d"\'/>'), { file: 'https://example.com/main.x3d' });
    v.load(doc('<Shape><Sphere/></Shape>'), { file: 'https://example.com/other.x3d' });
    const before = livePolygons(v.svg).map((p) => p.points).join();
    release();
    await new Promise((done) => setTimeout(done, 20));
    expect(livePolygons(v.svg).map((p) => p.points).join()).toBe(before);
  });
});
