// Texture coordinates and the perspective pieces: the node table reads the
// texture nodes; meshes carry each face's texture frame (the default
// mappings of the primitives, an IndexedFaceSet's bounding box, given
// coordinates and texCoordIndex); and a textured face drawn under
// perspective is cut into pieces whose affine maps are within the
// tolerance of where the texture truly falls, checked against a ray cast
// through the camera onto the plane, independent of the renderer's maths.
import { describe, expect, it } from 'vitest';
import { MeshBuilder, type Mesh } from '../../src/geometry/mesh.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { meshOfGeometry } from '../../src/tessellate/faceset.js';
import { unitBox, unitCylinder, unitSphere } from '../../src/tessellate/unit-meshes.js';
import type { IndexedFaceSetNode } from '../../src/x3d/graph.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { x3d } from '../helpers/parse.js';
import { floorMiss } from '../helpers/textures.mjs';

/** Every corner of every face of the mesh lies where its frame puts (s, t), for the s t `st` gives the corner. */
function frameHolds(mesh: Mesh, st: (f: number, k: number) => [number, number] | null): number {
  let worst = 0;
  const fr = mesh.texFrames!;
  for (let f = 0; f < mesh.faceCount; f++) {
    for (let k = mesh.faceStart[f]!; k < mesh.faceStart[f + 1]!; k++) {
      const c = st(f, k);
      if (!c) continue;
      const v = mesh.indices[k]!;
      for (let a = 0; a < 3; a++) {
        const p = fr[f * 9 + a]! + c[0] * fr[f * 9 + 3 + a]! + c[1] * fr[f * 9 + 6 + a]!;
        worst = Math.max(worst, Math.abs(p - mesh.positions[v * 3 + a]!));
      }
    }
  }
  return worst;
}

/** The (s, t) a face's frame gives a point of the face (least squares on S and T). */
function stOf(mesh: Mesh, f: number, p: number[]): [number, number] {
  const fr = mesh.texFrames!, o = f * 9;
  const d = [0, 1, 2].map((a) => p[a]! - fr[o + a]!);
  const S = [fr[o + 3]!, fr[o + 4]!, fr[o + 5]!], T = [fr[o + 6]!, fr[o + 7]!, fr[o + 8]!];
  const dot = (a: number[], b: number[]): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
  const ss = dot(S, S), stt = dot(S, T), tt = dot(T, T), ds = dot(d, S), dt = dot(d, T), det = ss * tt - stt * stt;
  return [(ds * tt - dt * stt) / det, (dt * ss - ds * stt) / det];
}

describe('texture nodes', () => {
  it('reads ImageTexture, PixelTexture, TextureTransform and TextureCoordinate with their fields', () => {
    const s = parseX3D(x3d(`<Shape><Appearance><ImageTexture url='"a.png" "b.jpg"' repeatS="false"/>
      <TextureTransform center="0.5 0.5" rotation="0.3" scale="2 3" translation="0.1 0.2"/></Appearance>
      <IndexedFaceSet coordIndex="0 1 2" texCoordIndex="2 1 0"><Coordinate point="0 0 0 1 0 0 0 1 0"/><TextureCoordinate point="0 0 1 0 0 1"/></IndexedFaceSet></Shape>
      <Shape><Appearance><PixelTexture image="2 1 4 0xFF0000FF 0x00FF0080"/></Appearance><Box/></Shape>`));
    const [a, b] = s.children as any[];
    expect(a.appearance.texture).toMatchObject({ nodeType: 'ImageTexture', url: ['a.png', 'b.jpg'], repeatS: false, repeatT: true });
    expect(a.appearance.textureTransform).toMatchObject({ center: [0.5, 0.5], rotation: 0.3, scale: [2, 3], translation: [0.1, 0.2] });
    expect(a.geometry.texCoord.point).toEqual([0, 0, 1, 0, 0, 1]);
    expect(a.geometry.texCoordIndex).toEqual([2, 1, 0]);
    expect(b.appearance.texture.image).toEqual([2, 1, 4, 0xff0000ff, 0x00ff0080]);
    expect(s.warnings.filter((w) => /texture|texCoord/i.test(w.message))).toEqual([]);
  });

  it('names a PixelTexture whose pixel count does not match its size, and an ImageTexture url it will not read', () => {
    const s = parseX3D(x3d(`<Shape><Appearance><PixelTexture image="2 2 3 0xFF0000"/></Appearance><Box/></Shape>
      <Shape><Appearance><ImageTexture url='"javascript:alert(1)" "ok.png"'/></Appearance><Box/></Shape>`));
    const w = s.warnings.map((x) => `${x.code} ${x.line}: ${x.message}`);
    expect(w.some((m) => /^bad-value \d+: field 'image' of <PixelTexture>: it gives 1 pixel value\(s\) for 2 × 2 pixels/.test(m))).toBe(true);
    expect(w.some((m) => /^unsafe-url \d+: field 'url' of <ImageTexture>: 'javascript:alert\(1\)'/.test(m))).toBe(true);
  });
});

describe('texture frames of meshes', () => {
  it("maps the whole image onto each of a box's faces the right way up seen from outside", () => {
    const box = unitBox();
    expect(box.texFrames).not.toBeNull();
    // front (+Z): s along +x, t along +y from the lower left corner
    expect(Array.from(box.texFrames!.subarray(0, 9))).toEqual([-1, -1, 1, 2, 0, 0, 0, 2, 0]);
    // back (−Z) seen from behind: s runs along −x
    expect(Array.from(box.texFrames!.subarray(9, 18))).toEqual([1, -1, -1, -2, 0, 0, 0, 2, 0]);
    // top (+Y) seen from above with −Z up: t runs along −z
    const top = Array.from(box.texFrames!.subarray(36, 45));
    expect(top).toEqual([-1, 1, 1, 2, 0, 0, 0, 0, -2]);
  });

  it('starts a sphere and a cylinder at the back and wraps counter-clockwise seen from above, s = ½ at the front', () => {
    for (const mesh of [unitSphere({ segments: 16, rings: 8, fan: false }), unitCylinder({ segments: 16, rings: 1, fan: false }, { side: true, top: false, bottom: false })]) {
      // the front point (0, y, 1) and the point facing −X have s = ½ and ¼
      for (let f = 0; f < mesh.faceCount; f++) {
        const c = [mesh.faceCenters[f * 3]!, mesh.faceCenters[f * 3 + 1]!, mesh.faceCenters[f * 3 + 2]!];
        const [s] = stOf(mesh, f, c);
        const angle = Math.atan2(c[0]!, c[2]!); // from +Z towards +X
        const expected = ((angle / (2 * Math.PI) + 0.5) % 1 + 1) % 1;
        expect(Math.abs(s - expected) < 0.02 || Math.abs(s - expected - 1) < 0.02 || Math.abs(s - expected + 1) < 0.02).toBe(true);
      }
    }
  });

  it("keeps an IndexedFaceSet's given coordinates through texCoordIndex, and cuts a quad they do not map affinely", () => {
    const node = parseX3D(x3d(`<Shape><IndexedFaceSet coordIndex="0 1 2 3 -1" texCoordIndex="0 1 2 3 -1">
      <Coordinate point="0 0 0 1 0 0 1 1 0 0 1 0"/><TextureCoordinate point="0 0 1 0 0.5 1 0 1"/></IndexedFaceSet></Shape>`)).children[0] as any;
    const mesh = meshOfGeometry(node.geometry as IndexedFaceSetNode, undefined, true);
    // (0.5, 1) at the corner (1, 1) is no affine map of a square: two triangles, each exact
    expect(mesh.faceCount).toBe(2);
    const given = [[0, 0], [1, 0], [0.5, 1], [0, 1]] as const;
    const cornerSt = (_f: number, k: number): [number, number] => {
      const v = mesh.indices[k]!, x = mesh.positions[v * 3]!, y = mesh.positions[v * 3 + 1]!;
      return [...given[x === 0 ? (y === 0 ? 0 : 3) : y === 0 ? 1 : 2]!] as [number, number];
    };
    expect(frameHolds(mesh, cornerSt)).toBeLessThan(1e-12);
  });

  it("maps an IndexedFaceSet without coordinates by its bounding box: s over the longest side, t at the same scale", () => {
    const node = parseX3D(x3d(`<Shape><IndexedFaceSet coordIndex="0 1 2 3 -1"><Coordinate point="0 0 0 4 0 0 4 0 -2 0 0 -2"/></IndexedFaceSet></Shape>`)).children[0] as any;
    const mesh = meshOfGeometry(node.geometry as IndexedFaceSetNode, undefined, true);
    // x is longest (4): s = x / 4; z next (2): t = (z + 2) / 4
    expect(stOf(mesh, 0, [4, 0, 0])).toEqual([1, 0.5].map((v) => expect.closeTo(v, 12)));
    expect(stOf(mesh, 0, [0, 0, -2])).toEqual([0, 0].map((v) => expect.closeTo(v, 12)));
  });

  it('gives the pieces a refinement cuts a face into the face\'s own frame', () => {
    const b = new MeshBuilder();
    const v = [b.vertex(0, 0, 0, 0, 0, 1), b.vertex(2, 0, 0, 0, 0, 1), b.vertex(0, 2, 0, 0, 0, 1)];
    b.texturedFace(v, [0, 0, 1, 0, 0, 1]);
    const m = b.build();
    const c = new MeshBuilder();
    for (let k = 0; k < 3; k++) c.vertex(m.positions[k * 3]!, m.positions[k * 3 + 1]!, 0, 0, 0, 1);
    c.piecesOf(m, 0);
    c.face([0, 1, 2]);
    expect(Array.from(c.build().texFrames!)).toEqual(Array.from(m.texFrames!));
  });
});

/** A floor plane y = 0 of 100 × 100 m textured 20 times each way, seen from 1.5 m up, looking at the horizon. */
const FLOOR = x3d(`<Viewpoint position="0 1.5 6" orientation="1 0 0 -0.15" fieldOfView="0.9"/>
<Shape><Appearance><ImageTexture url='"checker.png"'/><TextureTransform scale="20 20"/></Appearance>
<IndexedFaceSet solid="false" coordIndex="0 1 2 3 -1"><Coordinate point="-50 0 50 50 0 50 50 0 -50 -50 0 -50"/>
<TextureCoordinate point="0 0 1 0 1 1 0 1"/></IndexedFaceSet></Shape>`);

describe('perspective pieces', () => {
  for (const tolerance of [0.5, 2]) {
    it(`keep every texel within ${tolerance} px of where the projection puts it, on a floor running to the horizon`, () => {
      const st = new SceneState(parseX3D(FLOOR));
      const r = new Renderer(st, { textureTolerance: tolerance });
      const W = 400, H = 300;
      r.render(cameraFor(st), W, H);
      const f = r.frame;
      // the camera as the file gives it: eye, orientation −0.15 about X, field of view 0.9; the image 20 times across
      const { worst, samples, pieces } = floorMiss(f, W, H, { eye: [0, 1.5, 6], tilt: -0.15, fov: 0.9, repeat: 20, dx: 13.3, dy: 1.7 });
      expect(samples).toBeGreaterThan(1000);
      expect(pieces).toBeGreaterThan(10);
      // where each piece shows, the bound holds (a hair for the estimate's samples)
      expect(worst).toBeLessThan(tolerance * 1.1);
      expect(f.stats.texturePieces).toBe(pieces);
    });
  }

  it('draws a face seen head on as one piece', () => {
    const st = new SceneState(parseX3D(x3d(`<Viewpoint position="0 0 5"/><Shape><Appearance><ImageTexture url='"a.png"'/></Appearance>
      <IndexedFaceSet coordIndex="0 1 2 3"><Coordinate point="-1 -1 0 1 -1 0 1 1 0 -1 1 0"/></IndexedFaceSet></Shape>`)));
    const r = new Renderer(st);
    r.render(cameraFor(st), 300, 300);
    expect(r.frame.stats.texturePieces).toBe(1);
    expect(r.frame.stats.textureCuts).toBe(0);
  });

  it('cuts more pieces for a tighter tolerance', () => {
    const counts = [0.25, 1, 4].map((tolerance) => {
      const st = new SceneState(parseX3D(FLOOR));
      const r = new Renderer(st, { textureTolerance: tolerance });
      r.render(cameraFor(st), 400, 300);
      return r.frame.stats.texturePieces;
    });
    expect(counts[0]).toBeGreaterThan(counts[1]!);
    expect(counts[1]).toBeGreaterThan(counts[2]!);
  });
});

describe('pieces on slivers', () => {
  it("cuts no polygon into more pieces than it has pixels: the NIST Extrusion's sliver faces, their texture stretched", async () => {
    const { readFileSync } = await import('node:fs');
    const st = new SceneState(parseX3D(readFileSync('../shared/conformance/Geometry/Extrusion/test_texture.x3d', 'utf8')));
    const r = new Renderer(st);
    r.render(cameraFor(st), 512, 512);
    const f = r.frame;
    expect(f.stats.texturePieces).toBeGreaterThan(0);
    // per face: its pieces against its drawn area
    const pieces = new Map<number, number>(), area = new Map<number, number>();
    for (let p = 0; p < f.count; p++) {
      if (f.paint[p] !== 3) continue;
      pieces.set(f.face[p]!, (pieces.get(f.face[p]!) ?? 0) + 1);
      let a = 0;
      for (let v = f.start[p]!, e = f.start[p + 1]!; v < e; v++) {
        const w = v + 1 < e ? v + 1 : f.start[p]!;
        a += f.xy[v * 2]! * f.xy[w * 2 + 1]! - f.xy[w * 2]! * f.xy[v * 2 + 1]!;
      }
      area.set(f.face[p]!, (area.get(f.face[p]!) ?? 0) + Math.abs(a) / 2);
    }
    for (const [face, n] of pieces) expect(n, `face ${face}`).toBeLessThanOrEqual(Math.max(1, Math.ceil(area.get(face)!)) * 2 + 2);
  });
});
