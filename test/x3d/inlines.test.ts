// Inline (ISO/IEC 19775-1, 9.4.2) and IMPORT/EXPORT (4.4.6): urls tried in
// order relative to the file naming them, each file read once, load, a
// cycle, the limits over the whole tree, warnings naming the inlined file,
// DEF names per file.
import { describe, expect, it } from 'vitest';
import { LimitError } from '../../src/limits.js';
import { cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import type { InlineNode, X3DScene } from '../../src/x3d/graph.js';
import { InlineCycleError, loadInlines, loadInlinesSync } from '../../src/x3d/inlines.js';
import { parseXml } from '../helpers/parse.js';

const doc = (body: string): string => `<X3D version="4.0"><Scene>${body}</Scene></X3D>`;
const BASE = 'https://example.com/world/';

/** A reader over files by absolute url, counting reads. */
function files(map: Record<string, string>): { read: (url: string) => string; reads: string[] } {
  const reads: string[] = [];
  return {
    reads,
    read: (url) => {
      reads.push(url);
      const text = map[url];
      if (text === undefined) throw new Error('not found');
      return text;
    },
  };
}

const load = (main: string, map: Record<string, string>, options = {}): { scene: X3DScene; reads: string[] } => {
  const f = files(map);
  const scene = parseXml(main, { file: `${BASE}main.x3d` });
  loadInlinesSync(scene, f.read, { parser: 'xml', ...options });
  return { scene, reads: f.reads };
};

describe('Inline', () => {
  it('tries its urls in order, relative to the file that names it, and draws the first that reads', () => {
    const { scene, reads } = load(doc('<Inline url=\'"parts/missing.x3d" "parts/a.x3d"\'/>'), {
      [`${BASE}parts/a.x3d`]: doc('<Shape><Box/></Shape><Inline url=\'"b.x3d"\'/>'),
      [`${BASE}parts/b.x3d`]: doc('<Shape><Sphere/></Shape>'),
    });
    expect(reads).toEqual([`${BASE}parts/missing.x3d`, `${BASE}parts/a.x3d`, `${BASE}parts/b.x3d`]);
    const inline = scene.children[0] as InlineNode;
    expect(inline.source).toBe(`${BASE}parts/a.x3d`);
    expect(new SceneState(scene).shapes.map((s) => s.geometry.nodeType)).toEqual(['Box', 'Sphere']);
    expect(scene.warnings).toEqual([]);
  });

  it('reads each file once however many Inlines name it, and none of a load="false" one', () => {
    const { scene, reads } = load(doc(`<Transform translation="-2 0 0"><Inline DEF="P" url='"p.x3d"'/></Transform>
      <Transform translation="2 0 0"><Inline USE="P"/></Transform><Inline url='"p.x3d"'/><Inline load="false" url='"q.x3d"'/>`), {
      [`${BASE}p.x3d`]: doc('<Shape><Box/></Shape>'),
    });
    expect(reads).toEqual([`${BASE}p.x3d`]);
    const state = new SceneState(scene);
    expect(state.shapes).toHaveLength(3);
    expect(state.shapes.map((s) => s.bounds[0])).toEqual([-2, 2, 0]);
  });

  it('warns at the Inline when no url reads, naming each and why, and names the inlined file in its own warnings', () => {
    const { scene } = load(doc('<Inline url=\'"a.x3d"\'/>\n<Inline url=\'"gone.x3d" "bad.x3d"\'/>'), {
      [`${BASE}a.x3d`]: doc('\n<Bogus/>'),
      [`${BASE}bad.x3d`]: '<X3D><Scene>',
    });
    const [bogus, failed] = scene.warnings;
    expect(bogus).toMatchObject({ code: 'unknown-node', file: `${BASE}a.x3d`, line: 2 });
    expect(failed).toMatchObject({ code: 'inline-failed', line: 2, node: 'Inline' });
    expect(failed!.file).toBeUndefined(); // it is in the scene's own file
    expect(failed!.message).toContain(`'${BASE}gone.x3d' (not found)`);
    expect(failed!.message).toMatch(/'https:\/\/example.com\/world\/bad.x3d' \(.*bad.x3d:1:\d+: /);
  });

  it('refuses a file that inlines itself, naming the chain', () => {
    const main = doc('<Inline url=\'"a.x3d"\'/>');
    expect(() => load(main, {
      [`${BASE}a.x3d`]: doc('<Inline url=\'"sub/b.x3d"\'/>'),
      [`${BASE}sub/b.x3d`]: doc('<Shape><Box/></Shape><Inline url=\'"../main.x3d"\'/>'),
    })).toThrow(InlineCycleError);
    try {
      load(main, { [`${BASE}a.x3d`]: doc('<Inline url=\'"a.x3d"\'/>') });
    } catch (e) {
      expect((e as Error).message).toContain(`${BASE}main.x3d → ${BASE}a.x3d → ${BASE}a.x3d (a cycle)`);
    }
  });

  it('finds a cycle that closes through a file read already, when the scene is flattened', () => {
    // main inlines b and c; b inlines c; c inlines b: c's Inline of b shares the b read already
    const { scene } = load(doc('<Inline url=\'"b.x3d"\'/><Inline url=\'"c.x3d"\'/>'), {
      [`${BASE}b.x3d`]: doc('<Inline url=\'"c.x3d"\'/>'),
      [`${BASE}c.x3d`]: doc('<Inline url=\'"b.x3d"\'/>'),
    });
    expect(() => new SceneState(scene)).toThrow(InlineCycleError);
    expect(() => new SceneState(scene)).toThrow(/main\.x3d → .*b\.x3d → .*c\.x3d → .*b\.x3d \(a cycle\)/);
  });

  it('tries a url that cannot be read or parsed once, however many Inlines name it', () => {
    const many = Array.from({ length: 1500 }, () => '<Inline url=\'"bad.x3d" "gone.x3d"\'/>').join('');
    const { scene, reads } = load(doc(many), { [`${BASE}bad.x3d`]: '<X3D><Scene>' });
    expect(reads).toEqual([`${BASE}bad.x3d`, `${BASE}gone.x3d`]);
    expect(scene.warnings.filter((w) => w.code === 'inline-failed')).toHaveLength(1500);
  });

  it('parses a url that does not parse once in the page\'s loader too, however many Inlines ask for it at once', async () => {
    const scene = parseXml(doc(Array.from({ length: 1500 }, () => '<Inline url=\'"bad.x3d"\'/>').join('')), { file: `${BASE}main.x3d` });
    let reads = 0;
    await loadInlines(scene, async () => { reads++; return '<X3D><Scene>'; }, { parser: 'xml' });
    expect(reads).toBe(1);
    expect(scene.warnings.filter((w) => w.code === 'inline-failed')).toHaveLength(1500);
  });

  it('binds the scene\'s own Background, Fog, NavigationInfo and Viewpoint first, never an inlined file\'s', () => {
    const part = doc('<Background skyColor="1 0 0"/><Fog visibilityRange="5"/><NavigationInfo type=\'"WALK"\'/><Viewpoint description="Inlined"/><WorldInfo title="Part"/>');
    const mixed = new SceneState(load(doc('<Inline url=\'"p.x3d"\'/><Background skyColor="0 0 1"/><Viewpoint description="Own"/>'), { [`${BASE}p.x3d`]: part }).scene);
    expect(mixed.background!.node.skyColor).toEqual([0, 0, 1]);
    expect(mixed.fog).toBeNull();
    expect(mixed.navigationInfo).toBeNull();
    expect(mixed.title).toBe('');
    // listed, the scene's own first
    expect(mixed.viewpoints.map((v) => v.node.description)).toEqual(['Own', 'Inlined']);
    expect(cameraFor(mixed).position[2]).toBe(10); // the scene's own, at the default position
    // a scene with none of its own: the spec's default camera, not the inlined Viewpoint
    const only = new SceneState(load(doc('<Inline url=\'"p.x3d"\'/>'), { [`${BASE}p.x3d`]: doc('<Viewpoint position="0 0 99"/>') }).scene);
    expect(cameraFor(only).position[2]).toBe(10);
  });

  it('counts elements, shapes and nesting over the whole tree of files', () => {
    const many = doc('<Group/>'.repeat(40));
    expect(() => load(doc('<Inline url=\'"a.x3d"\'/><Inline url=\'"b.x3d"\'/>'), { [`${BASE}a.x3d`]: many, [`${BASE}b.x3d`]: many },
      { maxElements: 60 })).toThrow(LimitError);
    // each file alone is within the limit
    expect(() => load(doc('<Inline url=\'"a.x3d"\'/>'), { [`${BASE}a.x3d`]: many }, { maxElements: 60 })).not.toThrow();
    // files: each url read or tried once counts against maxFiles, those that fail too
    const six = doc(Array.from({ length: 6 }, (_, i) => `<Inline url='"gone-${i}.x3d"'/>`).join(''));
    expect(() => load(six, {}, { maxFiles: 5 })).toThrow(expect.objectContaining({ limit: 'maxFiles' }));
    expect(() => load(six, {}, { maxFiles: 6 })).not.toThrow();
    const shapes = load(doc('<Inline url=\'"a.x3d"\'/><Inline url=\'"a.x3d"\'/>'), { [`${BASE}a.x3d`]: doc('<Shape><Box/></Shape>'.repeat(3)) });
    expect(() => new SceneState(shapes.scene, { maxShapes: 5 })).toThrow(/more than 5 shapes/);
  });

  it('keeps DEF names per file and carries one across by EXPORT and IMPORT', () => {
    const { scene } = load(doc(`<Shape DEF="S"><Box/></Shape><Inline DEF="I" url='"a.x3d"'/>
      <IMPORT inlineDEF="I" importedDEF="BALL" AS="Ball"/><IMPORT inlineDEF="I" importedDEF="NONE"/><IMPORT inlineDEF="S" importedDEF="X"/>`), {
      // its own S: no clash with the scene's
      [`${BASE}a.x3d`]: doc('<Shape DEF="S"><Sphere/></Shape><Shape DEF="B"><Cone/></Shape><EXPORT localDEF="B" AS="BALL"/><EXPORT localDEF="Q"/>'),
    });
    expect(scene.imports!.map((i) => [i.as, i.node?.nodeType ?? null])).toEqual([['Ball', 'Shape'], ['NONE', null]]);
    expect(scene.warnings.map((w) => [w.code, w.node, w.file ?? ''])).toEqual([
      ['unknown-import', 'IMPORT', ''], // inlineDEF S is not an Inline
      ['unknown-import', 'EXPORT', `${BASE}a.x3d`], // Q is no DEF of a.x3d
      ['unknown-import', 'IMPORT', ''], // a.x3d exports no NONE
    ]);
  });

  it('hides an Inline\'s scene with visible="false", and loads as files arrive with a reader that answers later', async () => {
    const hidden = load(doc('<Inline visible="false" url=\'"a.x3d"\'/>'), { [`${BASE}a.x3d`]: doc('<Shape><Box/></Shape>') });
    expect(new SceneState(hidden.scene).shapes.filter((s) => s.drawable)).toHaveLength(0);
    const scene = parseXml(doc('<Inline url=\'"a.x3d"\'/><Inline url=\'"slow.x3d"\'/>'), { file: `${BASE}main.x3d` });
    const parts: number[] = [];
    const texts: Record<string, string> = {
      [`${BASE}a.x3d`]: doc('<Shape><Box/></Shape><Inline url=\'"c.x3d"\'/>'), [`${BASE}c.x3d`]: doc('<Shape><Cone/></Shape>'),
      [`${BASE}slow.x3d`]: doc('<Shape><Sphere/></Shape>'),
    };
    await loadInlines(scene, (url) => new Promise((done, fail) => {
      setTimeout(() => (texts[url] ? done(texts[url]!) : fail(new Error('404'))), url.includes('slow') ? 30 : 1);
    }), { parser: 'xml', onPart: (s) => parts.push(new SceneState(s).shapes.length) });
    // the quick file and the one it inlines first, the slow one last: each part drawn once
    expect(parts).toEqual([1, 2, 3]);
  });
});

describe('links in inlined files', () => {
  it('says an inlined Anchor\'s relative url again relative to the scene\'s own file', async () => {
    const { rebase } = await import('../../src/x3d/inlines.js');
    expect(rebase('next.html', `${BASE}parts/deep/a.x3d`, `${BASE}main.x3d`)).toBe('parts/deep/next.html');
    expect(rebase('../up.html?q=1#top', `${BASE}parts/a.x3d`, `${BASE}main.x3d`)).toBe('up.html?q=1#top');
    expect(rebase('x.html', 'https://other.example/a.x3d', `${BASE}main.x3d`)).toBe('https://other.example/x.html');
    expect(rebase('x.html', `${BASE}a.x3d`, `${BASE}sub/main.x3d`)).toBe('../x.html');
    // fragments (Viewpoints) and absolute urls stay
    expect(rebase('#Far', `${BASE}parts/a.x3d`, `${BASE}main.x3d`)).toBe('#Far');
    expect(rebase('https://x.org/', `${BASE}parts/a.x3d`, `${BASE}main.x3d`)).toBe('https://x.org/');
    const { scene } = load(doc('<Inline url=\'"parts/a.x3d"\'/>'), {
      [`${BASE}parts/a.x3d`]: doc('<Anchor url=\'"page.html" "#Far"\'><Shape><Box/></Shape></Anchor>'),
    });
    const anchor = (scene.children[0] as InlineNode).scene!.children[0] as unknown as { url: string[] };
    expect(anchor.url).toEqual(['parts/page.html', '#Far']);
    // loading the same scene again (a page showing it anew) says them again only once
    loadInlinesSync(scene, () => { throw new Error('not read again'); }, { parser: 'xml' });
    expect(anchor.url).toEqual(['parts/page.html', '#Far']);
    expect(scene.warnings.filter((w) => w.code === 'inline-failed')).toEqual([]);
  });
});
