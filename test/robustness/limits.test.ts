// @vitest-environment jsdom
// Hostile input, round two: each class of attack from several sides — at,
// just under and far over each limit, through both XML front ends, the
// string renderer, the Viewer and the command line. Small limits keep the
// big cases quick; the default limits are exercised where the file is
// small and the size it declares is not (the benchmark, npm run
// bench:hostile, times every case at the defaults and measures its memory).
import { spawn, spawnSync } from 'node:child_process';
import { createReadStream, createWriteStream, existsSync, linkSync, mkdtempSync, readFileSync, readdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.js';
import { LimitError } from '../../src/limits.js';
import { DEFAULT_LIMITS } from '../../src/options.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg, renderToString } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { facetNormals, vertexNormals } from '../../src/geometry/normals.js';
import { meshOfGeometry } from '../../src/tessellate/faceset.js';
import { resolveFaces } from '../../src/x3d/indices.js';
import { Viewer } from '../../src/ui/viewer.js';
import { decodeX3D } from '../../src/x3d/decode.js';
import type { IndexedFaceSetNode, ShapeNode } from '../../src/x3d/graph.js';
import { X3DParseError, parseX3D, type ParseOptions } from '../../src/x3d/parse.js';
import { parseDom } from '../helpers/parse.js';
import { fan, grid, lumpyMesh, manyAttributes, powersGrid, siblings, starFace, tens, useChain, useTree } from './bombs.mjs';

/** The message both front ends give (they must agree), or null. */
function refusal(text: string, options: ParseOptions = {}): string | null {
  const messages = [() => parseX3D(text, { parser: 'xml', file: 'f.x3d', ...options }), () => parseDom(text, { file: 'f.x3d', ...options })]
    .map((parse) => {
      try {
        parse();
        return null;
      } catch (e) {
        if (!(e instanceof X3DParseError || e instanceof LimitError)) throw e;
        return e.message;
      }
    });
  expect(messages[1]).toBe(messages[0]);
  return messages[0]!;
}

const scene = (body: string): string => `<X3D><Scene>${body}</Scene></X3D>`;

describe('class 1: sizes a file declares are checked before the work they bound', () => {
  it('an ElevationGrid declares its polygons: refused from its dimensions, at the element, naming the option', () => {
    // 11 × 11 points: 2 × 10 × 10 = 200 triangles
    expect(refusal(grid(11, 11), { maxPolygons: 200 })).toBeNull();
    expect(refusal(grid(11, 11), { maxPolygons: 199 })).toMatch(
      /^f\.x3d:1:\d+: <ElevationGrid> declares 200 polygons \(xDimension 11 × zDimension 11\), more than the limit of 199 \(maxPolygons\)$/);
    // at the default limits, sizes far past any allocation
    expect(refusal(grid(3000, 3000))).toMatch(/<ElevationGrid> declares 17,988,002 polygons .* more than the limit of 1,000,000 \(maxPolygons\)$/);
    expect(refusal(grid(1e9, 1e9))).toMatch(/declares 1,999,999,996,000,000,000 polygons/);
    expect(refusal(grid(2, 1e9))).toMatch(/declares 1,999,999,998 polygons \(xDimension 2 × zDimension 1,000,000,000\)/);
  });

  it('a grid a thousand million points long but one wide has no faces: nothing to allocate, nothing drawn', () => {
    const s = parseX3D(grid(1e9, 1), { parser: 'xml' });
    expect(s.warnings.map((w) => w.code)).toEqual(['bad-count']);
    expect(renderSvg(s).stats.polygonsIn).toBe(0);
  });

  it('mesh nodes declare their faces, and the triangle sets their triangles', () => {
    const quads = Array.from({ length: 50 }, () => '0 1 2 3 -1').join(' ');
    const ifs = scene(`<Shape><IndexedFaceSet coordIndex="${quads}"><Coordinate point="0 0 0 1 0 0 1 1 0 0 1 0"/></IndexedFaceSet></Shape>`);
    expect(refusal(ifs, { maxPolygons: 50 })).toBeNull();
    expect(refusal(ifs, { maxPolygons: 49 })).toMatch(/<IndexedFaceSet> declares 50 polygons, more than the limit of 49 \(maxPolygons\)$/);
    const its = scene(`<Shape><IndexedTriangleSet index="${'0 1 2 '.repeat(30)}"><Coordinate point="0 0 0 1 0 0 0 1 0"/></IndexedTriangleSet></Shape>`);
    expect(refusal(its, { maxPolygons: 29 })).toMatch(/<IndexedTriangleSet> declares 30 polygons/);
    const ts = scene(`<Shape><TriangleSet><Coordinate point="${'0 0 0 1 0 0 0 1 0 '.repeat(30)}"/></TriangleSet></Shape>`);
    expect(refusal(ts, { maxPolygons: 29 })).toMatch(/<TriangleSet> declares 30 polygons/);
  });

  it('values are counted in the text, so a long field is refused before either front end copies it', () => {
    const text = scene(`<Shape><IndexedFaceSet coordIndex="0 1 2"><Coordinate point="${'0.5 '.repeat(3000)}"/></IndexedFaceSet></Shape>`);
    expect(refusal(text, { maxValues: 3000 })).toBeNull();
    expect(refusal(text, { maxValues: 2999 })).toMatch(/^f\.x3d:1:\d+: attribute 'point' of <Coordinate> holds 3,000 values, more than the limit of 2,999 \(maxValues\)$/);
  });

  it('bytes and characters past maxBytes, with a LimitError naming it, whatever the text holds', () => {
    const text = scene('<Shape><Box/></Shape>');
    expect(refusal(text, { maxBytes: text.length })).toBeNull();
    expect(refusal(text, { maxBytes: text.length - 1 })).toBe(
      `the document is ${text.length} characters long, more than the limit of ${text.length - 1} (maxBytes)`);
    const bytes = new TextEncoder().encode(text);
    expect(decodeX3D(bytes, 'f.x3d', undefined, { maxBytes: bytes.length })).toBe(text);
    expect(() => decodeX3D(bytes, 'f.x3d', undefined, { maxBytes: 10 })).toThrow(new LimitError('the file is more than 10 bytes long (the limit maxBytes)', 'maxBytes', 10));
    expect(DEFAULT_LIMITS.maxBytes).toBe(128 * 1024 * 1024);
  });

  it('a face of many reflex corners: cut exactly within the budget, as a fan past it, with a warning', () => {
    // earcut's time grows with the square of such a face: 5,000 corners fit the budget of 10^8, 20,000 do not
    const facing = (mesh: ReturnType<typeof meshOfGeometry>): number => {
      let backwards = 0;
      for (let f = 0; f < mesh.faceCount; f++) if (mesh.facePlanes[f * 4 + 2]! < 0) backwards++;
      return backwards;
    };
    const small = parseX3D(starFace(5000), { parser: 'xml' });
    expect(small.warnings).toEqual([]);
    const exact = meshOfGeometry((small.children[0] as ShapeNode).geometry as IndexedFaceSetNode);
    expect(exact.faceCount).toBe(4998);
    expect(facing(exact)).toBe(0);
    const large = parseX3D(starFace(20000), { parser: 'xml' });
    expect(large.warnings.map((w) => w.code)).toEqual(['costly-faces']);
    expect(large.warnings[0]!.message).toMatch(/the largest has 20,000\); past a budget, a face that is not convex is drawn as a fan/);
    const fanned = meshOfGeometry((large.children[0] as ShapeNode).geometry as IndexedFaceSetNode);
    expect(fanned.faceCount).toBe(19998);
    expect(facing(fanned)).toBeGreaterThan(0); // a fan of a star folds over itself
  });

  it('a convex face of a thousand corners is fanned, so no polygon has more than 256', () => {
    const ring = Array.from({ length: 1000 }, (_, i) => `${Math.cos((2 * Math.PI * i) / 1000)} ${Math.sin((2 * Math.PI * i) / 1000)} 0`);
    const s = parseX3D(scene(`<Shape><IndexedFaceSet coordIndex="${ring.map((_, i) => i).join(' ')}"><Coordinate point="${ring.join(' ')}"/></IndexedFaceSet></Shape>`));
    const mesh = meshOfGeometry((s.children[0] as ShapeNode).geometry as IndexedFaceSetNode);
    expect(mesh.maxFaceVertices).toBe(3);
    expect(mesh.faceCount).toBe(998);
    const small = parseX3D(scene(`<Shape><IndexedFaceSet coordIndex="${ring.slice(0, 200).map((_, i) => i).join(' ')}"><Coordinate point="${ring.slice(0, 200).join(' ')}"/></IndexedFaceSet></Shape>`));
    expect(meshOfGeometry((small.children[0] as ShapeNode).geometry as IndexedFaceSetNode).maxFaceVertices).toBe(200);
  });

  it('a fan round one point: the crease test compares its corners within a budget, past it the faces keep their own normals', () => {
    // corners at the fan's centre, and whether each took its own face's normal
    const atCentre = (faces: number): { corners: number; own: number } => {
      const node = ((parseX3D(fan(faces)).children[0] as ShapeNode).geometry as IndexedFaceSetNode);
      const r = resolveFaces(node);
      const normals = vertexNormals(r.positions, r.faceStart, r.coord, node.creaseAngle, 'max');
      const facets = new Float64Array((r.faceStart.length - 1) * 3);
      facetNormals(r.positions, r.faceStart, r.coord, facets);
      let corners = 0, own = 0;
      for (let f = 0; f + 1 < r.faceStart.length; f++) {
        for (let k = r.faceStart[f]!; k < r.faceStart[f + 1]!; k++) {
          if (r.coord[k] !== 0) continue;
          corners++;
          if ([0, 1, 2].every((i) => normals[k * 3 + i] === facets[f * 3 + i])) own++;
        }
      }
      return { corners, own };
    };
    // within the budget (2,000² pairs) neighbouring facets within the crease angle blend
    expect(atCentre(2000)).toEqual({ corners: 2000, own: 0 });
    // past it (20,000² pairs) every corner there keeps its face's normal
    expect(atCentre(20000)).toEqual({ corners: 20000, own: 20000 });
  });
});

describe('class 2: DEF/USE shares, and what it multiplies is counted before it is built', () => {
  it('instances share their Shape\'s resolved material and their mesh\'s points; only matrices are their own', () => {
    const s = new SceneState(parseX3D(useTree(lumpyMesh(8, 6), 2, 3)));
    expect(s.shapes).toHaveLength(1 + 3 + 9);
    const [a, b] = [s.shapes[0]!, s.shapes[5]!];
    expect(a.material).toBe(b.material);
    expect(a.hull).toBe(b.hull);
    expect(a.object).not.toBe(b.object);
    expect([...a.bounds]).not.toEqual([...b.bounds]);
  });

  it('a mesh times its instances past maxPolygons is refused as the scene is flattened, naming the mesh', () => {
    // 2 × 8 × 5 = 80 triangles, 1 + 3 + 9 instances
    const text = useTree(lumpyMesh(8, 6), 2, 3);
    expect(() => new SceneState(parseX3D(text), { maxPolygons: 13 * 80 })).not.toThrow();
    expect(() => new SceneState(parseX3D(text), { maxPolygons: 13 * 80 - 1 })).toThrow(new LimitError(
      "the scene's meshes declare more than 1,039 polygons (copies of DEF 'g0' inside DEF 'g2'), 13 of them instances of the <IndexedFaceSet> at line 1 (80 polygons each); the limit is maxPolygons",
      'maxPolygons', 1039));
    // and at the default limit, a 54 kB file that would be 2.2 million polygons
    expect(() => renderToString(useTree(lumpyMesh(32, 32), 3, 10))).toThrow(/the scene's meshes declare more than 1,000,000 polygons/);
  });

  it('a mesh USEd many times is split once: its instances share one BSP in its own coordinates', () => {
    const star = /<Shape>[\s\S]*<\/Shape>/.exec(readFileSync('scenes/concave-face.x3d', 'utf8'))![0]; // a prism that is not convex
    const row = (n: number): string => scene(`<Viewpoint position="${1.5 * n} 0 ${2.5 * n}"/><Transform DEF="m" rotation="0 1 0 0.5">${star}</Transform>`
      + Array.from({ length: n - 1 }, (_, i) => `<Transform translation="${3 * (i + 1)} 0 0"><Transform USE="m"/></Transform>`).join(''));
    const draw = (text: string) => {
      const state = new SceneState(parseX3D(text));
      const r = new Renderer(state);
      r.render(cameraFor(state), 400, 200);
      return r.frame.stats;
    };
    const many = draw(row(20));
    expect(many.clusters).toBe(20); // every instance is a cluster: the mesh is not convex
    expect(many.rebuilds).toBe(2); // the tree of free cuts, and one BSP
    expect(many.clustersSorted).toBe(0);
    // every instance drawn whole: its faces seen from the front, none lost
    expect(many.drawn).toBeGreaterThanOrEqual(20 * 10);
  });

  it('nesting through DEF/USE deeper than maxDepth is an error, not a stack overflow', () => {
    expect(() => renderToString(useChain(600))).toThrow(/^the scene nests deeper than 512 levels through DEF\/USE \(copies of DEF 'c0' inside DEF 'c512'\); the limit is maxDepth$/);
    expect(renderToString(useChain(100))).toContain('<polygon');
    expect(() => renderToString(useChain(100), { maxDepth: 50 })).toThrow(/the scene nests deeper than 50 levels/);
  });

  it('the visibility build has one budget for the whole scene: past it the scene is drawn in painter\'s order, and drawn', async () => {
    const { ExactVisibility } = await import('../../src/visibility/exact.js');
    // six spheres in a row, each cutting into the next: one cluster, well within its own BSP budget
    const text = scene(Array.from({ length: 6 }, (_, i) => `<Transform translation="${i * 1.5} 0 0"><Shape><Sphere/></Shape></Transform>`).join(''));
    const state = new SceneState(parseX3D(text));
    const camera = cameraFor(state);
    const roomy = new Renderer(state);
    roomy.render(camera, 200, 150);
    expect(roomy.frame.stats.clustersSorted).toBe(0);
    const tight = new Renderer(state);
    (tight as unknown as { exact: unknown }).exact = new ExactVisibility(1000);
    tight.render(camera, 200, 150);
    expect(tight.frame.stats).toMatchObject({ clusters: 1, clustersSorted: 1 });
    expect(tight.frame.stats.drawn).toBeGreaterThan(0);
  });
});

describe('found by review: more that a small file could multiply', () => {
  it('lights multiplied by USE are counted (maxLights), and a shape is lit by at most 64', () => {
    // 10⁵ lights and 10⁴ shapes in 2.8 kB: every light was looked at, and listed, for every shape
    const text = scene(tens('L', '<DirectionalLight global="true"/>', 4) + tens('S', '<Shape><Box/></Shape>', 3));
    expect(() => new SceneState(parseX3D(text))).toThrow(new LimitError(
      'the scene expands to more than 1,024 lights through DEF/USE; the limit is maxLights', 'maxLights', 1024));
    const some = new SceneState(parseX3D(scene(tens('L', '<DirectionalLight global="true"/>', 1) + '<Shape><Box/></Shape>')));
    expect(some.lights).toHaveLength(110);
    expect(some.shapes[0]!.lights).toHaveLength(64);
    expect(() => new SceneState(parseX3D(scene(tens('L', '<PointLight/>', 1))), { maxLights: 100 })).toThrow(/more than 100 lights/);
  });

  it('a long run of digits in a number is read in time linear in it', () => {
    const token = `${'1'.repeat(30000)}x`;
    const r = parseX3D(scene(`<Shape><IndexedFaceSet coordIndex="${Array(33).fill(token).join(' ')}"><Coordinate point="0 0 0 1 0 0 0 1 0"/></IndexedFaceSet></Shape>`
      + `<Shape><Sphere radius="${'9'.repeat(30000)}."/></Shape>`), { parser: 'xml' });
    expect(r.warnings.map((w) => w.code)).toEqual(['bad-value', 'bad-index', 'bad-value']);
  });

  it('a number past a 32-bit float in a single-precision field is refused, so nothing downstream overflows', () => {
    const s = parseX3D(scene('<Viewpoint position="1e308 1e308 1e308"/><Shape><Sphere radius="1e39"/></Shape>'));
    expect(s.warnings.map((w) => w.message)).toEqual([
      "field 'position' of <Viewpoint>: 1e+308 is beyond what a 32-bit float holds (±3.4e38) (SFVec3f); the default \"0 0 10\" is used",
      "field 'radius' of <Sphere>: 1e+39 is beyond what a 32-bit float holds (±3.4e38) (SFFloat); the default 1 is used",
    ]);
    expect(renderToString(scene('<Viewpoint position="3e38 3e38 3e38"/><Shape><Sphere radius="1e38"/></Shape>'))).not.toMatch(/NaN|Infinity/);
  });

  it('deep nesting of long names costs fast-xml-parser no path string per element', () => {
    const n = 'A'.repeat(1000);
    const s = parseX3D(`<X3D><Scene>${`<${n}>`.repeat(500)}${'<G/>'.repeat(20000)}${`</${n}>`.repeat(500)}</Scene></X3D>`, { parser: 'xml' });
    expect(s.warnings[0]).toMatchObject({ code: 'unknown-node', count: 500 });
  });

  it('coordinates with few significant bits (powers of two) do not all land in one slot of the mesh\'s tables', () => {
    // 64 × 64 points at multiples of 2^30, a few significant bits each: before the hashes were mixed, they shared a handful of slots
    const node = (parseX3D(powersGrid(64)).children[1] as ShapeNode).geometry as IndexedFaceSetNode;
    const mesh = meshOfGeometry(node);
    // the tables found what they should: each point one place, and every inner edge its two faces
    expect(new Set(mesh.places).size).toBe(64 * 64);
    const inner = 63 * 62 * 2 + 63 * 63; // horizontal and vertical inner edges, and each cell's diagonal
    expect(mesh.neighbors.filter((g) => g >= 0).length).toBe(2 * inner);
  });

  it('the front ends agree where they used to differ', () => {
    for (const [text, message] of [
      ['<X3D><Scene></ Scene></X3D>', /^f\.x3d:1:13: malformed XML: an end tag holds its element's name and nothing else/],
      ['<X3D><Scene></Scene\u00a0></X3D>', /^f\.x3d:1:13: malformed XML: an end tag holds its element's name and nothing else/],
      ['<X3D><Scene/></X3D>\u00a0', /^f\.x3d:1:20: malformed XML: text after the root element$/],
      ['\u2028<X3D/>', /^f\.x3d:1:1: malformed XML: text before the root element$/],
      ['\ufeff\ufeff<X3D/>', /^f\.x3d:1:1: malformed XML: text before the root element$/],
      ['<X3D xmlns:a="u" xmlns:b="u" a:x="1" b:x="2"/>', /attributes 'a:x' and 'b:x' are the same attribute/],
      ['<X3D xmlns:a="http://www.w3.org/2000/xmlns/"/>', /are reserved/],
      ['<X3D xmlns:a="http://www.w3.org/XML/1998/namespace"/>', /are reserved/],
      ['<X3D xmlns="http://www.w3.org/XML/1998/namespace"/>', /are reserved/],
      ['<X3D><xmlns:foo/></X3D>', /the prefix xmlns is for namespace declarations, not elements/],
      ['<?xml version="1.0" standalone="maybe"?><X3D/>', /the XML declaration is not/],
      ['<?xml version="1.0"encoding="UTF-8"?><X3D/>', /the XML declaration is not/],
      ['<?xml version="1.0" standalone="yes" encoding="UTF-8"?><X3D/>', /the XML declaration is not/],
      ['<X3D><WorldInfo title="\ud83d"/></X3D>', /character U\+D83D is not allowed in XML/],
      ['<X3D><Scene><toString/></Scene></X3D>', /'toString' cannot be an element name here/],
      ['<X3D><Scene><Group constructor="1"/></Scene></X3D>', /'constructor' cannot be an attribute name here/],
    ] as const) {
      expect(refusal(text), JSON.stringify(text)).toMatch(message);
    }
    // and what is well-formed still passes both
    expect(refusal('<?xml version="1.0" encoding="UTF-8" standalone="no"?>\n<X3D xmlns:a="urn:x" a:x="1"><Scene></Scene \n></X3D>\n')).toBeNull();
  });
});

describe('class 3: tags cost the same whatever else the file holds', () => {
  it('warnings are kept up to a thousand; the rest are counted in one more', () => {
    const s = parseX3D(siblings(1500, '<Group a="1"/>'), { parser: 'xml' });
    expect(s.warnings).toHaveLength(1001);
    expect(s.warnings[1000]).toMatchObject({ code: 'more-warnings', count: 500, message: '500 more warnings are not listed (the first 1,000 are)' });
  });

  it('attributes count against maxElements too, so one element of millions of attributes is refused', () => {
    expect(refusal(manyAttributes(40), { maxElements: 10 })).toBeNull();
    expect(refusal(manyAttributes(41), { maxElements: 10 })).toMatch(/the document has more than 40 attributes \(4 for each element the limit maxElements allows\)$/);
  });
});

describe('class 7: one bad index costs the faces it touches, not the mesh', () => {
  const quad = '<Coordinate point="0 0 0 1 0 0 1 1 0 0 1 0"/>';
  const faces = (coordIndex: string): { polygons: number; warnings: string[] } => {
    const s = parseX3D(scene(`<Shape><IndexedFaceSet solid="false" coordIndex="${coordIndex}">${quad}</IndexedFaceSet></Shape>`), { parser: 'xml' });
    const node = (s.children[0] as ShapeNode).geometry as IndexedFaceSetNode;
    return { polygons: meshOfGeometry(node).faceCount, warnings: s.warnings.map((w) => w.message) };
  };
  for (const [bad, warning] of [
    ['-2', '<IndexedFaceSet>: 1 face uses an entry of coordIndex that is not a point index (the first: -2; only −1, which ends a face, may be negative); it is skipped'],
    ['2147483648', '<IndexedFaceSet>: 1 face uses a point index outside the Coordinate list (4 points); it is skipped'],
    ['1e20', '<IndexedFaceSet>: 1 face uses a point index outside the Coordinate list (4 points); it is skipped'],
    ['1.5', '<IndexedFaceSet>: 1 face uses an entry of coordIndex that is not a point index (the first: 1.5; only −1, which ends a face, may be negative); it is skipped'],
  ] as const) {
    it(`${bad} in coordIndex skips its face and keeps the others`, () => {
      const r = faces(`0 1 2 -1 0 ${bad} 3 -1 0 2 3 -1`);
      expect(r.polygons).toBe(2);
      expect(r.warnings).toContain(warning);
    });
  }

  it('a token that is not a number is named, and costs only its face too', () => {
    const r = faces('0 1 2 -1 0 abc 3 -1 0 2 3');
    expect(r.polygons).toBe(2);
    expect(r.warnings).toEqual([
      'field \'coordIndex\' of <IndexedFaceSet>: "abc" is not an integer; what uses such an entry is skipped',
      '<IndexedFaceSet>: 1 face uses an entry of coordIndex that is not a point index (the first: an entry that is not a number; only −1, which ends a face, may be negative); it is skipped',
    ]);
    // both front ends alike
    expect(parseDom(scene(`<Shape><IndexedFaceSet coordIndex="0 1 2 -1 0 abc 3">${quad}</IndexedFaceSet></Shape>`)).warnings.map((w) => w.code)).toEqual(['bad-value', 'bad-index']);
  });

  it('IndexedTriangleSet: a bad entry skips its triangle', () => {
    const s = parseX3D(scene(`<Shape><IndexedTriangleSet index="0 1 2 0 -5 3 0 2 3">${quad}</IndexedTriangleSet></Shape>`));
    expect(s.warnings.map((w) => w.message)).toEqual([
      '<IndexedTriangleSet>: 1 face uses an entry of index that is not a point index (the first: -5; indices are whole numbers from 0); it is skipped',
    ]);
    expect(meshOfGeometry((s.children[0] as ShapeNode).geometry as IndexedFaceSetNode).faceCount).toBe(2);
  });
});

/** Prototype P0 is a Box; Pk's body holds `fan` instances of P(k−1): `levels` levels make fan^levels Boxes from a few hundred bytes. */
function protoBomb(levels: number, fan: number): string {
  let decls = '<ProtoDeclare name="P0"><ProtoBody><Shape><Box/></Shape></ProtoBody></ProtoDeclare>';
  for (let k = 1; k <= levels; k++) {
    decls += `<ProtoDeclare name="P${k}"><ProtoBody><Group>${`<ProtoInstance name="P${k - 1}"/>`.repeat(fan)}</Group></ProtoBody></ProtoDeclare>`;
  }
  return scene(`${decls}<ProtoInstance name="P${levels}"/>`);
}

describe('class 8: other formats are named', () => {
  for (const [text, message] of [
    ['#VRML V1.0 ascii\nSeparator {}', 'the file is in VRML 1.0 (#VRML V1.0), which is not X3D; x3d-svg reads VRML97 (V2.0) and X3D'],
    ['[ { "X3D": {} } ]', 'the file is JSON, not an X3D document (X3D JSON is an object: { "X3D": … })'],
    ['{ "asset": { "version": "2.0" } }', 'the document has no "X3D" object'],
  ] as const) {
    it(text.trim().slice(0, 16), () => expect(refusal(text)).toBe(`f.x3d:1:1: ${message}`));
  }

  it('the other text encodings of X3D are read, not refused', () => {
    for (const text of ['#X3D V3.3 utf8\nPROFILE Interchange\nShape { geometry Box {} }', '#VRML V2.0 utf8\nShape { geometry Box {} }',
      '\n { "X3D": { "@version": "3.3", "Scene": { "-children": [ { "Shape": { "-geometry": { "Box": {} } } } ] } } }']) {
      const s = parseX3D(text, { file: 'f' });
      expect(s.warnings, text).toEqual([]);
      expect((s.children[0] as ShapeNode).geometry?.nodeType, text).toBe('Box');
    }
  });

  it('compressed and binary files, from their bytes', () => {
    expect(() => decodeX3D(Uint8Array.of(0x1f, 0x8b, 8, 0, 0, 0), 'f.x3dz')).toThrow(
      'f.x3dz:1:1: the file is compressed with gzip (as .x3dz, .x3dvz and .wrz files are); decompress it first (inflateX3D, or gunzip)');
    expect(() => decodeX3D(Uint8Array.of(0x50, 0x4b, 3, 4), 'f.zip')).toThrow('f.zip:1:1: the file is a ZIP archive');
    expect(() => decodeX3D(Uint8Array.of(0xe0, 0, 0, 1, 0), 'f.x3db')).toThrow("f.x3db:1:1: the file is in X3D's compressed binary encoding (Fast Infoset, a .x3db file)");
  });
});

describe('the Viewer keeps its picture through every new kind of refusal', () => {
  for (const [what, text, options] of [
    ['a grid past maxPolygons', grid(3000, 3000), {}],
    ['a USE chain past maxDepth', useChain(600), {}],
    ['meshes × instances past maxPolygons', useTree(lumpyMesh(32, 32), 3, 10), {}],
    ['a document past maxBytes', scene(`<Shape><Box/></Shape>${' '.repeat(8000)}`), { maxBytes: 6000 }],
    ['a DOCTYPE with a declaration', `<!DOCTYPE X3D [<!-- ' --><!ENTITY t "INJECTED">]>${scene('<WorldInfo title="&amp;"/>')}`, {}],
    ['ClassicVRML that does not parse', '#X3D V3.3 utf8\nShape { geometry Box { size 1 2 } ', {}],
    ['a prototype that instantiates itself', scene('<ProtoDeclare name="B"><ProtoBody><Group><ProtoInstance name="B"/></Group></ProtoBody></ProtoDeclare><ProtoInstance name="B"/>'), {}],
    ['prototypes that multiply their nodes at every level', protoBomb(9, 10), {}],
  ] as const) {
    it(what, () => {
      const host = document.createElement('div');
      document.body.append(host);
      const v = new Viewer(host, { width: 120, height: 90, ...options });
      v.load(readFileSync('scenes/seed.x3d', 'utf8').replace(/^<\?xml[^>]*>\s*/, ''));
      const before = v.svg.innerHTML;
      expect(() => v.load(text)).toThrow(/limit|not supported|reads only|expected|not closed/);
      expect(v.svg.innerHTML).toBe(before);
      v.orbit(0.1, 0);
      expect(v.render()).toBe(true);
    });
  }
});

describe('the command line', () => {
  const dir = mkdtempSync(join(tmpdir(), 'x3d-svg-limits-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const file = (name: string, text: string): string => {
    const p = join(dir, name);
    writeFileSync(p, text);
    return p;
  };
  const run = async (args: string[]) => {
    let out = '', err = '';
    const code = await main(args, { stdout: (t) => { out += t; }, stderr: (t) => { err += t; } });
    return { code, out, err };
  };
  const bin = (args: string[], env: Record<string, string> = {}) =>
    spawn(process.execPath, ['bin/x3d-svg.js', ...args], { env: { ...process.env, ...env }, stdio: ['pipe', 'pipe', 'pipe'] });
  const ended = (child: ReturnType<typeof bin>): Promise<{ code: number | null; signal: string | null; err: string }> => new Promise((ok) => {
    let err = '';
    child.stderr!.on('data', (d) => { err += d; });
    child.on('close', (code, signal) => ok({ code, signal, err }));
  });

  it('every limit has a flag, and its message names the flag', async () => {
    const big = file('big.x3d', grid(100, 100));
    expect((await run([big, '--max-polygons', '100'])).err).toMatch(/declares 19,602 polygons .*\(maxPolygons\) \(--max-polygons raises it\)\n$/);
    expect((await run([big, '--max-bytes', '100'])).err).toBe(`${big}: the file is more than 100 bytes long (the limit maxBytes) (--max-bytes raises it)\n`);
    const deep = file('deep.x3d', scene('<Group>'.repeat(20) + '</Group>'.repeat(20)));
    expect((await run([deep, '--max-depth', '10'])).err).toMatch(/elements are nested deeper than 10 levels \(the limit maxDepth\) \(--max-depth raises it\)\n$/);
    expect((await run([deep, '--max-elements', '5'])).err).toMatch(/more than 5 elements \(the limit maxElements\) \(--max-elements raises it\)\n$/);
    const pts = file('pts.x3d', scene(`<Shape><IndexedFaceSet coordIndex="0 1 2"><Coordinate point="${'1 '.repeat(30)}"/></IndexedFaceSet></Shape>`));
    expect((await run([pts, '--max-values', '29'])).err).toMatch(/holds 30 values, more than the limit of 29 \(maxValues\) \(--max-values raises it\)\n$/);
    expect((await run([deep, '--max-values', '0'])).code).toBe(2);
  });

  it('numbers in flags are decimal: hex, blanks and units are usage errors', async () => {
    for (const v of ['0x10', ' 16', '16px', '1_6', 'Infinity', '']) {
      const r = await run(['scenes/seed.x3d', '--width', v]);
      expect(r.code, v).toBe(2);
      expect(r.err).toBe(`x3d-svg: --width expects a number, got '${v}'\n`);
    }
    expect((await run(['scenes/timing-cone.x3d', '--width', '1.6e2'])).out).toContain('viewBox="0 0 160 512"');
    expect((await run(['scenes/seed.x3d', '--max-shapes', '0x10'])).code).toBe(2);
    expect((await run(['scenes/seed.x3d', '-d', dir, '-j', '0x2'])).code).toBe(2);
  });

  it('refuses to write over its input, however the name is spelled', async () => {
    const input = file('same.x3d', readFileSync('scenes/seed.x3d', 'utf8'));
    const original = readFileSync(input, 'utf8');
    symlinkSync(input, join(dir, 'link.x3d'));
    linkSync(input, join(dir, 'hard.x3d'));
    for (const out of [input, join(dir, '.', 'same.x3d'), join(dir, 'link.x3d'), join(dir, 'hard.x3d')]) {
      const r = await run([input, '-o', out]);
      expect(r.code, out).toBe(2);
      expect(r.err).toBe(`x3d-svg: ${out} is the input file itself: give another output name\n`);
    }
    expect(readFileSync(input, 'utf8')).toBe(original);
    // a batch whose picture would land on an input
    const svgNamed = file('pic.svg', readFileSync('scenes/seed.x3d', 'utf8'));
    const r = await run([svgNamed, '-d', dir]);
    expect(r.code).toBe(2);
    expect(r.err).toBe(`x3d-svg: ${join(dir, 'pic.svg')} would be written over the input file ${svgNamed}\n`);
    expect(readFileSync(svgNamed, 'utf8')).toBe(original);
  });

  it('a device or a pipe that never ends stops at maxBytes', async () => {
    const zero = await run(['/dev/zero', '--max-bytes', '1000000']);
    expect(zero.code).toBe(1);
    expect(zero.err).toBe('/dev/zero: the file is more than 1,000,000 bytes long (the limit maxBytes) (--max-bytes raises it)\n');
    // an endless pipe (a FIFO another process keeps writing to)
    const fifo = join(dir, 'endless');
    spawnSync('mkfifo', [fifo]);
    const child = bin([fifo, '--max-bytes', '100000']);
    const writer = createWriteStream(fifo);
    const chunk = Buffer.alloc(65536, 0x20);
    writer.on('error', () => {});
    const feed = (): void => { if (!writer.destroyed) writer.write(chunk, () => setImmediate(feed)); };
    feed();
    const r = await ended(child);
    writer.destroy();
    expect(r.code).toBe(1);
    expect(r.err).toBe(`${fifo}: the file is more than 100,000 bytes long (the limit maxBytes) (--max-bytes raises it)\n`);
  });

  it('a directory that cannot be made is an error at once, not a loop', async () => {
    const r = await run(['scenes/seed.x3d', '-d', '/proc/x3d-svg-test/out']);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/^\/proc\/x3d-svg-test\/out: cannot make the directory: /);
    const blocker = file('blocker', 'a file, not a directory');
    expect((await run(['scenes/seed.x3d', '-d', join(blocker, 'out')])).err).toMatch(/cannot make the directory: .*\(ENOTDIR\)\n$/);
  });

  for (const signal of ['SIGTERM', 'SIGINT'] as const) {
    it(`${signal} while the picture is written leaves nothing behind`, async () => {
      const out = join(dir, `${signal}.svg`);
      writeFileSync(out, 'the last good picture');
      const child = bin(['scenes/golf.x3d', '-o', out], { X3DSVG_TEST_STALL: '1' });
      let err = '';
      await new Promise<void>((ok) => child.stderr!.on('data', (d) => { err += d; if (err.includes('stalled')) ok(); }));
      // the temporary file is there, half written
      expect(readdirSync(dir).filter((f) => f.startsWith(`.${signal}.svg.`))).toHaveLength(1);
      child.kill(signal);
      const r = await ended(child);
      expect(r.code).toBe(signal === 'SIGTERM' ? 143 : 130);
      expect(r.err).toBe(`x3d-svg: interrupted by ${signal}; ${out} was not written\n`);
      expect(readdirSync(dir).filter((f) => f.startsWith(`.${signal}.svg.`))).toEqual([]);
      expect(readFileSync(out, 'utf8')).toBe('the last good picture');
    });
  }

  it('a reader that closes the pipe early ends the command quietly', async () => {
    const child = bin(['scenes/golf.x3d', '--width', '2000', '--height', '2000']);
    child.stdout!.once('data', () => child.stdout!.destroy());
    const r = await ended(child);
    expect(r.err).toBe('');
    expect(r.code).toBe(141);
  });

  it('with -j 2, a file that takes forever holds up only the worker drawing it', async () => {
    const out = join(dir, 'slow-run'), release = join(dir, 'release');
    const inputs = ['slow', 'a', 'b', 'c', 'd'].map((n) => file(`${n}.x3d`, readFileSync('scenes/seed.x3d', 'utf8')));
    const child = bin([...inputs, '-d', out, '-j', '2'], { X3DSVG_WORKER_FAULT: 'stall:slow.x3d', X3DSVG_WORKER_RELEASE: release });
    const done = ended(child);
    // the other four are written while the slow one is still being drawn
    for (let i = 0; i < 600 && !['a', 'b', 'c', 'd'].every((n) => existsSync(join(out, `${n}.svg`))); i++) await new Promise((ok) => setTimeout(ok, 50));
    expect(['a', 'b', 'c', 'd'].map((n) => existsSync(join(out, `${n}.svg`)))).toEqual([true, true, true, true]);
    expect(existsSync(join(out, 'slow.svg'))).toBe(false);
    writeFileSync(release, '');
    expect((await done).code).toBe(0);
    expect(existsSync(join(out, 'slow.svg'))).toBe(true);
  });

  it('writes to a device or a FIFO as it is, never renaming a file over it', async () => {
    expect((await run(['scenes/timing-cone.x3d', '-o', '/dev/null'])).code).toBe(0);
    const fifo = join(dir, 'picture.fifo');
    spawnSync('mkfifo', [fifo]);
    const child = bin(['scenes/timing-cone.x3d', '-o', fifo]);
    const read = new Promise<string>((ok) => {
      let text = '';
      const r = createReadStream(fifo, 'utf8');
      r.on('data', (d) => { text += d; });
      r.on('end', () => ok(text));
    });
    const [r, text] = await Promise.all([ended(child), read]);
    expect(r.code).toBe(0);
    expect(text).toMatch(/^<svg[\s\S]*<\/svg>\n?$/);
    expect(spawnSync('test', ['-p', fifo]).status).toBe(0); // still a FIFO
  });

  it('a file in UTF-32 is named as one', async () => {
    const f = join(dir, 'u32.x3d');
    writeFileSync(f, Buffer.from([0xff, 0xfe, 0, 0, 0x3c, 0, 0, 0]));
    expect((await run([f])).err).toBe(`${f}:1:1: the file is in UTF-32 (its byte order mark says so), which x3d-svg does not read (UTF-8, UTF-16 and ISO-8859-1 are read)\n`);
  });

  it('runs a limit error through bin/ with exit 1 and no output file', () => {
    const out = join(dir, 'never.svg');
    const r = spawnSync(process.execPath, ['bin/x3d-svg.js', file('g.x3d', grid(3000, 3000)), '-o', out], { encoding: 'utf8' });
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/declares 17,988,002 polygons/);
    expect(existsSync(out)).toBe(false);
  });
});
