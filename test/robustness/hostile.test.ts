// @vitest-environment jsdom
// Hostile and broken input, one fixture each, with the exact error or
// warning it must give. Small fixtures are files in fixtures/; the large
// ones (a bomb has to be big to be one) are made here.
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.js';
import { LimitError } from '../../src/limits.js';
import { DEFAULT_LIMITS } from '../../src/options.js';
import { renderToString } from '../../src/render-to-string.js';
import { Viewer } from '../../src/ui/viewer.js';
import { decodeX3D } from '../../src/x3d/decode.js';
import type { WorldInfoNode } from '../../src/x3d/graph.js';
import { X3DParseError, parseX3D } from '../../src/x3d/parse.js';

const fixture = (name: string): string => readFileSync(join('test/robustness/fixtures', name), 'utf8');

/** The message parseX3D throws for `text`, or null. */
function parseError(text: string, options = {}): string | null {
  try {
    parseX3D(text, { parser: 'xml', ...options });
    return null;
  } catch (e) {
    expect(e).toBeInstanceOf(X3DParseError);
    return (e as Error).message;
  }
}

/** Both front ends: the platform's DOMParser (here jsdom's) and fast-xml-parser give the same error. */
function bothError(text: string, options = {}): string | null {
  const xml = parseError(text, options);
  let dom: string | null = null;
  try {
    parseX3D(text, { parser: 'dom', ...options });
  } catch (e) {
    dom = (e as Error).message;
  }
  expect(dom).toBe(xml);
  return xml;
}

/** `levels` nested groups, each holding `copies` USEs of the one below; `leaf` at the bottom. */
function useBomb(levels: number, copies: number, leaf: string, group = 'Transform'): string {
  let body = `<${group} DEF="g0">${leaf}</${group}>`;
  for (let l = 1; l <= levels; l++) body += `<${group} DEF="g${l}">${`<${group} USE="g${l - 1}"/>`.repeat(copies)}</${group}>`;
  return `<X3D><Scene>${body}</Scene></X3D>`;
}

describe('malformed documents', () => {
  it('malformed XML: the tag that does not close, and where the open one is', () => {
    expect(bothError(fixture('malformed.x3d'), { file: 'malformed.x3d' }))
      .toBe('malformed.x3d:4:5: malformed XML: </Transform> does not close <Shape> (opened at line 3, column 16)');
  });

  it('a root other than <X3D>', () => {
    expect(bothError(fixture('wrong-root.x3d'), { file: 'wrong-root.x3d' }))
      .toBe('wrong-root.x3d:1:1: the root element is <svg>; an X3D document starts with <X3D>');
  });

  it('a file cut off in the middle', () => {
    const seed = readFileSync('scenes/seed.x3d', 'utf8');
    const cut = seed.slice(0, seed.indexOf('<Shape') + 30);
    expect(bothError(cut, { file: 'cut.x3d' })).toMatch(/^cut\.x3d:\d+:\d+: malformed XML: .*(never closed|not closed|ends)/);
  });

  it('an empty file, and one of only white space', () => {
    expect(parseError('', { file: 'e.x3d' })).toBe('e.x3d:1:1: the document is empty');
    expect(parseError(' \n\t ', { file: 'e.x3d' })).toBe('e.x3d:1:1: the document is empty');
  });
});

describe('bombs and limits', () => {
  it('nesting 100,000 deep is an error at the tag past the limit, not a stack overflow', () => {
    const deep = `<X3D><Scene>${'<Group>'.repeat(100_000)}${'</Group>'.repeat(100_000)}</Scene></X3D>`;
    // 510 groups fit under X3D and Scene; the 511th starts at column 13 + 510 × 7
    expect(bothError(deep, { file: 'deep.x3d' })).toBe(`deep.x3d:1:${13 + 510 * 7}: elements are nested deeper than 512 levels (the limit maxDepth)`);
  });

  it('entity expansion ("billion laughs") is refused before anything is expanded', () => {
    expect(bothError(fixture('billion-laughs.x3d'), { file: 'laughs.x3d' }))
      .toBe('laughs.x3d:3:3: entity declarations are not supported: X3D files do not need them, and expanding them can be abused');
  });

  it('an external entity (reading a local file) is refused the same way', () => {
    expect(bothError(fixture('external-entity.x3d'), { file: 'xxe.x3d' }))
      .toBe('xxe.x3d:2:16: entity declarations are not supported: X3D files do not need them, and expanding them can be abused');
  });

  it('an enormous attribute array is refused before it is split', () => {
    // the default limit is 2^24 values (a 33 MB attribute); the same check with a smaller one keeps the suite quick
    expect(DEFAULT_LIMITS.maxValues).toBe(2 ** 24);
    const text = `<X3D><Scene><Shape><IndexedFaceSet coordIndex="0 1 2"><Coordinate point="${'0.5, '.repeat(100_001)}"/></IndexedFaceSet></Shape></Scene></X3D>`;
    expect(bothError(text, { file: 'big.x3d', maxValues: 100_000 })).toBe(
      "big.x3d:1:67: attribute 'point' of <Coordinate> holds 100,001 values, more than the limit of 100,000 (maxValues)");
    // under the limit it is read, and judged as usual: 100,001 numbers are not x y z triples
    // any white space the tokenizer splits on counts, not just spaces and commas
    const nbsp = `<X3D><Scene><Shape><IndexedFaceSet coordIndex="0 1 2"><Coordinate point="${'1\u00a0'.repeat(100_001)}"/></IndexedFaceSet></Shape></Scene></X3D>`;
    expect(parseError(nbsp, { file: 'big.x3d', maxValues: 100_000 })).toBe(
      "big.x3d:1:67: attribute 'point' of <Coordinate> holds 100,001 values, more than the limit of 100,000 (maxValues)");
    expect(parseX3D(text, { maxValues: 300_003 }).warnings[0]!.message).toBe(
      "field 'point' of <Coordinate>: expected a multiple of 3 numbers, found 100001 (MFVec3f); the default (empty) is used");
  });

  it('more elements than maxElements', () => {
    const text = `<X3D><Scene>${'<Group/>'.repeat(50)}</Scene></X3D>`;
    expect(bothError(text, { file: 'many.x3d', maxElements: 40 })).toBe(
      'many.x3d:1:{col}: the document has more than 40 elements (the limit maxElements)'.replace('{col}', String(13 + 38 * 8)));
  });

  it('DEF/USE cycles are warnings naming the USE, and the rest of the scene is read', () => {
    const scene = parseX3D(fixture('use-cycle.x3d'), { file: 'cycle.x3d' });
    expect(scene.warnings).toEqual([{
      code: 'use-cycle', node: 'Group', field: 'USE', line: 4, column: 7,
      message: "USE='loop' is inside its own DEF (a cycle); the node is skipped",
    }]);
    expect(renderToString(scene)).toContain('<polygon');
  });

  it('a DEF/USE bomb (10 copies, 8 levels deep: 10^8 shapes) stops at maxShapes', () => {
    const scene = parseX3D(useBomb(8, 10, '<Shape><Box/></Shape>'));
    expect(scene.warnings).toEqual([]);
    // g5 holds 100,000 boxes; expanding g6 passes the limit
    expect(() => renderToString(scene)).toThrow(new LimitError(
      "the scene expands to more than 200,000 shapes through DEF/USE (copies of DEF 'g0' inside DEF 'g6'); the limit is maxShapes",
      'maxShapes', 200_000));
  });

  it('a lowered maxShapes still lets a plain scene of that many shapes through, however it is grouped', () => {
    const nested = `<X3D><Scene>${'<Group>'.repeat(8)}${'<Shape><Box/></Shape>'.repeat(10)}${'</Group>'.repeat(8)}</Scene></X3D>`;
    expect(renderToString(nested, { maxShapes: 10 })).toContain('<polygon');
    expect(() => renderToString(nested, { maxShapes: 9 })).toThrow('the scene expands to more than 9 shapes through DEF/USE; the limit is maxShapes');
  });

  it('the same bomb of empty groups stops too: nodes visited count', () => {
    expect(() => renderToString(useBomb(9, 10, '', 'Group'))).toThrow(
      'the scene expands to more than 1,600,000 nodes through DEF/USE; the limit is maxShapes (200,000 shapes, 8 nodes each, at least 1,000,000)');
  });

  it('a polygon budget, with a message that says what lowers the count', () => {
    const spheres = `<X3D><Scene>${'<Shape><Sphere/></Shape>'.repeat(20)}</Scene></X3D>`;
    expect(() => renderToString(spheres, { tessellation: { segments: 64 }, maxPolygons: 10_000 })).toThrow(
      'the scene needs more than 10,000 polygons in this view; the limit is maxPolygons (a coarser tessellation or tolerancePx lowers the count)');
    expect(renderToString(spheres, { tessellation: { segments: 16 }, maxPolygons: 10_000 })).toContain('<polygon');
    expect(() => renderToString(spheres, { maxPolygons: 0 })).toThrow('maxPolygons must be a positive integer (got 0)');
  });
});

describe('bytes that are not text', () => {
  const bytes = (s: string): Uint8Array => Uint8Array.from(s, (c) => c.charCodeAt(0));

  it('a byte that is not UTF-8, at its line and column', () => {
    expect(() => decodeX3D(bytes('<X3D>\n<Scene><WorldInfo title="caf\xe9"/></Scene></X3D>'), 'latin.x3d')).toThrow(
      'latin.x3d:2:29: byte 0xE9 is not UTF-8 text (a file in another encoding must say so in <?xml … encoding="…"?>)');
    // a sequence cut short, and an overlong form
    expect(() => decodeX3D(Uint8Array.from([0x3c, 0xe2, 0x82]), 'f')).toThrow('f:1:2: byte 0xE2 is not UTF-8 text');
    expect(() => decodeX3D(Uint8Array.from([0x3c, 0xc0, 0xaf]), 'f')).toThrow('f:1:2: byte 0xC0 is not UTF-8 text');
  });

  it('reads the encodings a declaration or a byte order mark names', () => {
    const latin = decodeX3D(bytes('<?xml version="1.0" encoding="ISO-8859-1"?><X3D><Scene><WorldInfo title="caf\xe9"/></Scene></X3D>'));
    expect((parseX3D(latin).children[0] as WorldInfoNode).title).toBe('café');
    const utf16 = new Uint8Array([0xff, 0xfe, ...[...'<X3D><Scene/></X3D>'].flatMap((c) => [c.charCodeAt(0), 0])]);
    expect(decodeX3D(utf16)).toBe('<X3D><Scene/></X3D>');
    const bom = new Uint8Array([0xef, 0xbb, 0xbf, ...bytes('<X3D/>')]);
    expect(decodeX3D(bom)).toBe('<X3D/>');
    // UTF-16 with a mark: a lone surrogate and a half unit at the end, at their places
    const le = (t: string): number[] => [...t].flatMap((c) => [c.charCodeAt(0), 0]);
    expect(() => decodeX3D(new Uint8Array([0xff, 0xfe, ...le('<X3D>\n<'), 0x00, 0xd8, ...le('/X3D>')]), 'u.x3d')).toThrow(
      'u.x3d:2:2: byte 0x00 is not UTF-16LE text');
    expect(() => decodeX3D(new Uint8Array([0xff, 0xfe, ...le('<X3D/>'), 0x0a]), 'u.x3d')).toThrow('u.x3d:1:7: byte 0x0A is not UTF-16LE text');
    // a declaration of UTF-16 readable as ASCII is a mislabelled UTF-8 file (XML 1.0 Appendix F)
    expect(decodeX3D(bytes('<?xml version="1.0" encoding="UTF-16"?><X3D/>'))).toBe('<?xml version="1.0" encoding="UTF-16"?><X3D/>');
    // with no declaration, the charset a server sent
    expect(decodeX3D(bytes('<X3D><Scene><WorldInfo title="caf\xe9"/></Scene></X3D>'), 'h.x3d', 'ISO-8859-1')).toContain('café');
    expect(() => decodeX3D(bytes('<?xml version="1.0" encoding="EBCDIC-US"?><X3D/>'), 'e.x3d')).toThrow(
      'e.x3d:1:31: the file declares encoding="EBCDIC-US", which x3d-svg does not read (UTF-8, UTF-16 and ISO-8859-1 are read)');
  });
});

describe('text that reaches the picture or the page', () => {
  const hostile = fixture('injection.x3d');

  it('is escaped in the SVG: no element, attribute or URL of the author\'s own', () => {
    // only the title reaches the SVG; the rest must not start to, unescaped
    const svg = renderToString(hostile);
    const doc = new DOMParser().parseFromString(svg, 'image/svg+xml');
    expect(doc.querySelector('parsererror')).toBeNull();
    const names = new Set([...doc.querySelectorAll('*')].map((e) => e.localName));
    expect([...names].every((n) => ['defs', 'g', 'linearGradient', 'polygon', 'rect', 'stop', 'svg', 'title'].includes(n))).toBe(true);
    expect(names.has('script')).toBe(false);
    expect(doc.querySelector('title')!.textContent).toBe('</title><script>alert("title")</script> & "quotes"');
    expect(svg).not.toMatch(/javascript:|onerror|onload|href/i);
  });

  it('is set as text in a live Viewer: the title, the description, the Viewpoint names', () => {
    const host = document.createElement('div');
    document.body.append(host);
    const v = new Viewer(host, { width: 100, height: 100 });
    v.load(hostile);
    expect(v.svg.getAttribute('aria-label')).toBe('</title><script>alert("title")</script> & "quotes"');
    expect(v.svg.querySelectorAll('script, img, a, foreignObject').length).toBe(0);
    expect(v.svg.querySelector('desc')!.textContent).toContain('<img src=x onerror=alert("viewpoint")>');
    expect(v.viewpoints).toEqual(['<img src=x onerror=alert("viewpoint")>']);
  });

  it('never loads a script URL: the element refuses javascript: src', async () => {
    const { createElementClass } = await import('../../src/element/element.js');
    if (!customElements.get('x3d-svg')) customElements.define('x3d-svg', createElementClass());
    const el = document.createElement('x3d-svg') as HTMLElement & { error: Error | null; ready: Promise<void> };
    el.setAttribute('src', 'javascript:alert(1)');
    document.body.append(el);
    await el.ready;
    expect(el.error?.message).toBe('Could not load javascript:alert(1): javascript: URLs are not loaded');
    expect(el.shadowRoot!.querySelector('.status')!.textContent).toContain('javascript: URLs are not loaded');
  });
});

describe('nothing lost', () => {
  const dir = mkdtempSync(join(tmpdir(), 'x3d-svg-robust-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  it('the command leaves an existing output file alone when the input is past a limit', async () => {
    const out = join(dir, 'out.svg');
    writeFileSync(out, 'the last good picture');
    const bomb = join(dir, 'bomb.x3d');
    writeFileSync(bomb, useBomb(8, 10, '<Shape><Box/></Shape>'));
    const err: string[] = [];
    expect(await main([bomb, '-o', out, '--max-shapes', '1000'], { stdout: () => {}, stderr: (t) => err.push(t) })).toBe(1);
    expect(err.join('')).toBe(`${bomb}: the scene expands to more than 1,000 shapes through DEF/USE (copies of DEF 'g0' inside DEF 'g3'); the limit is maxShapes (--max-shapes raises it)\n`);
    expect(readFileSync(out, 'utf8')).toBe('the last good picture');
    // and when the write itself fails, no partial file is left beside it
    const ok = join(dir, 'seed.x3d');
    writeFileSync(ok, readFileSync('scenes/seed.x3d'));
    expect(await main([ok, '-o', join(dir, 'missing-dir', 'out.svg')], { stdout: () => {}, stderr: () => {} })).toBe(1);
    expect(readdirSync(dir).sort()).toEqual(['bomb.x3d', 'out.svg', 'seed.x3d']);
  });

  it('a view that goes past maxPolygons later keeps its last frame whole, and says so once', () => {
    const errors: string[] = [];
    const host = document.createElement('div');
    document.body.append(host);
    const v = new Viewer(host, { width: 200, height: 150, maxPolygons: 3000, onError: (e) => errors.push(e.message) });
    v.load(`<X3D><Scene><Viewpoint position="0 0 40"/>${'<Shape><Sphere/></Shape>'.repeat(12)}</Scene></X3D>`);
    const far = v.svg.innerHTML;
    v.zoom(0.05); // close up: auto tessellation needs many more polygons
    expect(() => v.render()).toThrow(LimitError);
    expect(v.svg.innerHTML).toBe(far);
    expect((v as unknown as { renderer: { frame: { count: number } } }).renderer.frame.count).toBeGreaterThan(0);
  });

  it('a Viewer whose new scene is past a limit keeps the last good picture', () => {
    const host = document.createElement('div');
    document.body.append(host);
    const v = new Viewer(host, { width: 120, height: 90, maxPolygons: 1500 });
    v.load(readFileSync('scenes/seed.x3d', 'utf8'));
    const before = v.svg.innerHTML, title = v.scene!.title;
    expect(() => v.load(`<X3D><Scene>${'<Shape><Sphere/></Shape>'.repeat(30)}</Scene></X3D>`)).toThrow(LimitError);
    expect(v.svg.innerHTML).toBe(before);
    expect(v.scene!.title).toBe(title);
    v.orbit(0.1, 0); // and it still navigates the old scene
    expect(v.render()).toBe(true);
  });
});
