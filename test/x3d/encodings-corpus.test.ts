// The Web3D example archives' scenes in several encodings of one scene
// (../shared/encodings, its INDEX.tsv): real files written outside this
// project. Every file is parsed; an X3D JSON file must give the very scene
// graph of its .x3d twin (they come from one commit of one converter), and a
// ClassicVRML or VRML97 file the same picture. Where the files themselves
// differ (a converter added a NavigationInfo, an editor dropped a Text's
// string), the difference is named here and checked to be there, and the
// rest is compared. The real-world VRML97 models render.
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseWithInlines } from '../../src/cli/frame.js';
import { renderToString } from '../../src/render-to-string.js';
import type { AnchorNode, ChildNode, ShapeNode, X3DNode, X3DScene } from '../../src/x3d/graph.js';
import { X3DParseError, parseX3D } from '../../src/x3d/parse.js';

const DIR = process.env.X3D_ENCODINGS ?? join(dirname(fileURLToPath(import.meta.url)), '../../../shared/encodings');
const HAVE = existsSync(DIR);
if (!HAVE && process.env.CI) throw new Error(`the encodings corpus is missing at ${DIR}`);

const read = (group: string, file: string): string => readFileSync(join(DIR, group, file), 'latin1');
const parse = (group: string, file: string): X3DScene => parseX3D(read(group, file), { file, parser: 'xml' });
/** The graph as data, without source positions (which differ between encodings by nature). */
const graph = (nodes: readonly X3DNode[]): unknown => JSON.parse(JSON.stringify(nodes, (k, v) => (k === 'line' || k === 'column' ? undefined : v)));
/** The picture, without its title (made from the file's name or WorldInfo). */
const picture = (group: string, file: string): string =>
  renderToString(read(group, file), { width: 160, height: 120, file, parser: 'xml', idPrefix: 'p' }).replace(/(<svg[^>]*>\n)<title>[^<]*<\/title>\n/, '$1');

const groups = HAVE ? readdirSync(DIR).filter((g) => !g.includes('.')).sort() : [];
const files = (group: string): string[] => readdirSync(join(DIR, group)).filter((f) => /\.(x3d|x3dv|wrl|json)$/.test(f)).sort();

/** Files of the corpus that are not valid as published (INDEX.tsv says so), and where they fail. */
const INVALID: Record<string, RegExp> = {
  // its '#/* … */#' comment block has lines without '#'
  'SAI_AddDynamicRoutes/AddDynamicRoutes.x3dv': /^AddDynamicRoutes\.x3dv:6:4: expected '\{' after the node type '\*'/,
};

/** X3D-Edit's ClassicVRML exports whose Text has a string where the .x3d's Text has none (the .x3d was edited after export). */
const TEXT_ADDED = ['BooleanSequencerPrototype', 'CoordinateInterpolator2dPrototype', 'EventUtilityPrototypes', 'IntegerSequencerPrototype',
  'LoadSensorPrototype', 'PositionInterpolator2dPrototype'].map((n) => `XEdit31_${n}/${n}.x3dv`);

function* walk(nodes: readonly unknown[]): Generator<X3DNode> {
  for (const n of nodes) {
    if (!n || typeof n !== 'object') continue;
    const node = n as X3DNode & Record<string, unknown>;
    if (typeof node.nodeType !== 'string') continue;
    yield node;
    for (const v of Object.values(node)) {
      if (Array.isArray(v)) yield* walk(v);
      else if (v && typeof v === 'object' && 'nodeType' in (v as object) && v !== node) yield* walk([v]);
    }
  }
}

describe.skipIf(!HAVE)('the encodings corpus (../shared/encodings)', () => {
  it('holds the files this test was written for', () => {
    expect(groups.length).toBeGreaterThanOrEqual(40);
    expect(groups.flatMap((g) => files(g)).length).toBeGreaterThanOrEqual(90);
  });

  for (const group of groups) {
    const twin = files(group).find((f) => f.endsWith('.x3d'));
    for (const file of files(group)) {
      const key = `${group}/${file}`;
      it(`${key} parses${INVALID[key] ? ' to the error its published text has' : ''}`, () => {
        if (INVALID[key]) {
          expect(() => parse(group, file)).toThrow(X3DParseError);
          expect(() => parse(group, file)).toThrow(INVALID[key]!);
          return;
        }
        const s = parse(group, file);
        expect(s.encoding).toBe(file.endsWith('.json') ? 'json' : file.endsWith('.x3d') ? 'xml' : 'classic');
        // every warning names where it is
        for (const w of s.warnings) expect(w.line, w.message).toBeGreaterThan(0);
      });
      if (!twin || file === twin || INVALID[key]) continue;
      if (file.endsWith('.json')) {
        it(`${key} gives the scene graph of ${twin}`, () => {
          expect(graph(parse(group, file).children)).toEqual(graph(parse(group, twin).children));
        });
      } else if (TEXT_ADDED.includes(key)) {
        it(`${key} gives ${twin}'s graph but for its Text string and the NavigationInfo its converter added`, () => {
          const a = parse(group, file), b = parse(group, twin);
          const texts = (s: X3DScene) => [...walk(s.children)].filter((n) => n.nodeType === 'Text') as unknown as { string: string[] }[];
          expect(texts(a).some((t) => t.string.length > 0)).toBe(true);
          expect(texts(b).every((t) => t.string.length === 0)).toBe(true);
          for (const t of [...texts(a), ...texts(b)]) t.string = [];
          const ownNav = (s: X3DScene): ChildNode[] => s.children.filter((n) => n.nodeType !== 'NavigationInfo');
          expect(a.children.filter((n) => n.nodeType === 'NavigationInfo')).toHaveLength(1);
          expect(graph(ownNav(a))).toEqual(graph(ownNav(b)));
        });
      } else if (key === 'Vrml97Spec_D08_Anchor/exampleD_8.wrl') {
        it(`${key} has ${twin}'s three Anchors, their urls and shapes (the .x3d adds materials and a Viewpoint)`, () => {
          const anchors = (s: X3DScene) => [...walk(s.children)].filter((n) => n.nodeType === 'Anchor') as AnchorNode[];
          const summary = (s: X3DScene) => anchors(s).map((a) => [a.url, a.children.map((c) => (c as ShapeNode).geometry?.nodeType)]);
          expect(summary(parse(group, file))).toEqual(summary(parse(group, twin)));
          expect(anchors(parse(group, file))).toHaveLength(3);
        });
      } else {
        it(`${key} draws the picture of ${twin}`, () => {
          const a = picture(group, file);
          expect(a).toBe(picture(group, twin));
        });
      }
    }
  }

  it('the real-world VRML97 CAD models render, parts and prototypes included', () => {
    const models = [
      ['RealWorld_OpenHRP3_PA10', 'pa10.main.wrl', 10],
      ['RealWorld_OpenHRP3_PA10_single', 'pa10_3.wrl', 0],
      ['RealWorld_OpenHRP3_RH2_joint1', 'joint1.wrl', 0],
      ['RealWorld_OpenHRP3_RH2_wheel', 'wheel.wrl', 0],
    ] as const;
    for (const [group, file, parts] of models) {
      const path = relative(process.cwd(), join(DIR, group, file));
      const scene = parseWithInlines(readFileSync(path, 'latin1'), path, {});
      const inlines = [...walk(scene.children)].filter((n) => n.nodeType === 'Inline') as unknown as { scene: X3DScene | null }[];
      expect(inlines.length, file).toBe(parts);
      expect(inlines.every((i) => i.scene !== null), file).toBe(true);
      // no part is left out for a reason of its own: only the fields not drawn yet are warned of, and the parts' missing headers
      expect(scene.warnings.filter((w) => w.code !== 'unsupported-field' && w.code !== 'no-header'), file).toEqual([]);
      const svg = renderToString(scene, { width: 200, height: 200 });
      expect((svg.match(/<(polygon|path) /g) ?? []).length, file).toBeGreaterThan(20);
    }
  });

  it('the PA10 parts, which have no header line, are read as VRML97 by their name, and only so', () => {
    const text = read('RealWorld_OpenHRP3_PA10', 'base.wrl');
    const s = parseX3D(text, { file: 'base.wrl' });
    expect(s.warnings[0]).toMatchObject({ code: 'no-header', line: 1, column: 1 });
    expect(() => parseX3D(text, { file: 'base.x3d' })).toThrow(/malformed XML/);
  });

  it('a Shift_JIS comment in a file that says utf8 is passed over; such a byte in a string is an error', async () => {
    const { decodeX3D } = await import('../../src/x3d/decode.js');
    const bytes = readFileSync(join(DIR, 'RealWorld_OpenHRP3_PA10', 'pa10.main.wrl'));
    expect(decodeX3D(bytes, 'pa10.main.wrl')).toMatch(/^#VRML V2.0 utf8/);
    const inString = Buffer.concat([Buffer.from('#VRML V2.0 utf8\nWorldInfo { title "'), Buffer.of(0x82, 0xa0), Buffer.from('" }\n')]);
    expect(() => decodeX3D(inString, 'w.wrl')).toThrow(/^w\.wrl:2:20: byte 0x82 is not UTF-8 text \(ClassicVRML and VRML97 files are UTF-8\)/);
  });
});
