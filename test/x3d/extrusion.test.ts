// Extrusion (ISO/IEC 19775-1, 13.3.5) against hand-computed cases: the
// spine-aligned cross-section plane on straight, collinear, closed and
// coincident spines, scale and orientation, caps (concave ones cut by
// earcut), ccw, and the checks and limits of its fields.
import { describe, expect, it } from 'vitest';
import type { Mesh } from '../../src/geometry/mesh.js';
import { SceneState } from '../../src/scene/state.js';
import { meshOfGeometry } from '../../src/tessellate/faceset.js';
import { extrusionFaceSet, spineFrames } from '../../src/x3d/extrusion.js';
import type { ExtrusionNode, ShapeNode } from '../../src/x3d/graph.js';
import { X3DParseError } from '../../src/x3d/parse.js';
import { parseXml, x3d } from '../helpers/parse.js';

const node = (attrs: string): ExtrusionNode => (parseXml(x3d(`<Shape><Extrusion ${attrs}/></Shape>`)).children[0] as ShapeNode).geometry as ExtrusionNode;
const mesh = (attrs: string): Mesh => meshOfGeometry(node(attrs));
const round = (v: ArrayLike<number>): number[] => Array.from(v, (x) => Math.round(x * 1e9) / 1e9 + 0);
/** X, Y and Z of the SCP at spine point i. */
const frame = (spine: string, i: number): number[][] => {
  const f = spineFrames(spine.split(/[\s,]+/).map(Number));
  return [0, 1, 2].map((a) => round(f.subarray(i * 9 + a * 3, i * 9 + a * 3 + 3)));
};

describe('Extrusion', () => {
  it('by default is the sides and caps of a 2 × 1 × 2 box, each face facing out', () => {
    const m = mesh('');
    expect(m.faceCount).toBe(6);
    const normals = Array.from({ length: 6 }, (_, f) => round(m.facePlanes.subarray(f * 4, f * 4 + 3)).join(' ')).sort();
    expect(normals).toEqual(['-1 0 0', '0 -1 0', '0 0 -1', '0 0 1', '0 1 0', '1 0 0']);
    // every point at x, z = ±1 and y = 0 or 1
    for (let v = 0; v < m.positions.length / 3; v++) {
      expect(Math.abs(m.positions[v * 3]!)).toBeCloseTo(1, 12);
      expect([0, 1]).toContain(m.positions[v * 3 + 1]);
    }
    // ccw false turns every face inside out
    const inside = mesh('ccw="false"');
    expect(round(inside.facePlanes.subarray(0, 3))).toEqual(round(m.facePlanes.subarray(0, 3)).map((x) => -x + 0));
  });

  it('places the SCP on a collinear spine by turning (0 1 0) onto it, and on a closed spine across its join', () => {
    // along +X: Y = (1 0 0); the turn about −Z leaves Z = (0 0 1); X = Y × Z = (0 −1 0)
    expect(frame('0 0 0, 1 0 0, 2 0 0', 1)).toEqual([[0, -1, 0], [1, 0, 0], [0, 0, 1]]);
    // a square loop in the XZ plane: at the join Y = spine[1] − spine[n−2], Z = (s1 − s0) × (s[n−2] − s0)
    const h = Math.SQRT1_2;
    const loop = '0 0 0, 1 0 0, 1 0 1, 0 0 1, 0 0 0';
    expect(frame(loop, 0)).toEqual([round([-h, 0, -h]), round([h, 0, -h]), [0, -1, 0]]);
    expect(frame(loop, 4)).toEqual(frame(loop, 0));
    // inside: Y = s[i+1] − s[i−1], Z = (s[i+1] − s[i]) × (s[i−1] − s[i]), agreeing with the Z before
    expect(frame(loop, 1)).toEqual([round([h, 0, -h]), round([h, 0, h]), [0, -1, 0]]);
    expect(frame(loop, 2)[2]).toEqual([0, -1, 0]);
  });

  it('keeps the SCP across coincident spine points and takes the first defined Z for the points before it', () => {
    // a coincident first pair: both take the Y of the first segment there is
    expect(frame('0 0 0, 0 0 0, 0 1 0', 0)[1]).toEqual([0, 1, 0]);
    expect(frame('0 0 0, 0 0 0, 0 1 0', 1)[1]).toEqual([0, 1, 0]);
    // straight, then a bend: the straight part takes the bend's Z
    const bent = '0 0 0, 0 1 0, 0 2 0, 1 3 0';
    expect(frame(bent, 0)[2]).toEqual(frame(bent, 2)[2]);
    expect(frame(bent, 1)[2]).toEqual(frame(bent, 2)[2]);
    // the Z of a bend the other way is turned to agree with the one before
    const zigzag = frame('0 0 0, 1 1 0, 0 2 0, 1 3 0', 1)[2]![2]!;
    expect(frame('0 0 0, 1 1 0, 0 2 0, 1 3 0', 2)[2]![2]).toBe(zigzag);
  });

  it('scales and turns the cross-section in the SCP, one value for every point or one per point', () => {
    // scale 2 × 0.5 at the second point; a quarter turn about the spine at the first
    const m = mesh('beginCap="false" endCap="false" scale="1 1, 2 0.5" orientation="0 1 0 1.5707963267948966, 0 1 0 0"');
    const ring = (y: number): number[][] => {
      const out: number[][] = [];
      for (let v = 0; v < m.positions.length / 3; v++) if (m.positions[v * 3 + 1] === y) out.push(round([m.positions[v * 3]!, m.positions[v * 3 + 2]!]));
      // each point once (a face's corners may be their own vertices)
      return [...new Set(out.map((p) => p.join(' ')))].map((p) => p.split(' ').map(Number)).sort((a, b) => a[0]! - b[0]! || a[1]! - b[1]!);
    };
    // turning a square a quarter turn gives the same square; the scale stretches x and squeezes z
    expect(ring(0)).toEqual([[-1, -1], [-1, 1], [1, -1], [1, 1]]);
    expect(ring(1)).toEqual([[-2, -0.5], [-2, 0.5], [2, -0.5], [2, 0.5]]);
    // a turn of an asymmetric cross-section: (1, 0) → (0, −1) by a quarter turn about +Y
    const turned = mesh('crossSection="1 0, 0 1, -1 0" beginCap="false" endCap="false" orientation="0 1 0 1.5707963267948966"');
    expect(round(turned.positions.subarray(0, 3))).toEqual([0, 0, -1]);
  });

  it('caps a concave cross-section exactly when convex is false, and shares the points round a closed one', () => {
    const star = '0 1, 0.22 0.3, 0.95 0.31, 0.36 -0.12, 0.59 -0.81, 0 -0.38, -0.59 -0.81, -0.36 -0.12, -0.95 0.31, -0.22 0.3, 0 1';
    const m = mesh(`convex="false" crossSection="${star}"`);
    // ten sides, and each cap cut into eight triangles
    expect(m.faceCount).toBe(10 + 2 * 8);
    // a closed cross-section has its points once per ring: ten, twice
    expect(extrusionFaceSet(node(`convex="false" crossSection="${star}"`)).coord!.point.length / 3).toBe(20);
    // the caps' triangles add up to the star's area (shoelace), top and bottom
    const pts = star.split(',').map((p) => p.trim().split(/\s+/).map(Number));
    let area = 0;
    for (let i = 0; i + 1 < pts.length; i++) area += pts[i]![0]! * pts[i + 1]![1]! - pts[i + 1]![0]! * pts[i]![1]!;
    let capArea = 0;
    for (let f = 0; f < m.faceCount; f++) {
      if (Math.abs(m.facePlanes[f * 4 + 1]!) < 0.99) continue;
      const c = Array.from(m.indices.subarray(m.faceStart[f]!, m.faceStart[f + 1]!));
      const [a, b, d] = c.map((v) => [m.positions[v * 3]!, m.positions[v * 3 + 2]!]);
      capArea += Math.abs((b![0]! - a![0]!) * (d![1]! - a![1]!) - (d![0]! - a![0]!) * (b![1]! - a![1]!)) / 2;
    }
    expect(capArea).toBeCloseTo(Math.abs(area), 9);
  });

  it('turns concave caps outwards as convex ones are: the bottom down, the top up', () => {
    const ell = 'crossSection="1 1, 1 -1, -1 -1, -1 0, 0 0, 0 1, 1 1"';
    for (const convex of ['true', 'false']) {
      const m = mesh(`${ell} convex="${convex}"`);
      const caps = Array.from({ length: m.faceCount }, (_, f) => round(m.facePlanes.subarray(f * 4, f * 4 + 4)))
        .filter((p) => Math.abs(p[1]!) === 1);
      // every cap face: y = 0 facing down (plane −y, d 0), or y = 1 facing up (+y, d 1)
      expect(caps.length, convex).toBeGreaterThanOrEqual(2);
      for (const [, ny, , d] of caps) expect(ny === -1 ? d : ny === 1 ? d : NaN, convex).toBe(ny === -1 ? 0 : 1);
    }
  });

  it('says what in its fields is wrong, counts its faces against maxPolygons, and is a mesh the scene draws', () => {
    const one = parseXml(x3d('<Shape><Extrusion spine="0 0 0"/></Shape><Shape><Extrusion spine="0 0 0, 0 1 0, 0 2 0" scale="1 1, 2 2"/></Shape>'));
    expect(one.warnings.map((w) => [w.code, w.field])).toEqual([['bad-count', 'spine'], ['bad-count', 'scale']]);
    const spine = Array.from({ length: 1001 }, (_, i) => `0 ${i} 0`).join(', ');
    const section = Array.from({ length: 1001 }, (_, i) => `${Math.cos(i / 100)} ${Math.sin(i / 100)}`).join(', ');
    expect(() => parseXml(x3d(`<Shape><Extrusion spine="${spine}" crossSection="${section}"/></Shape>`), { maxPolygons: 1_000_000 }))
      .toThrow(X3DParseError);
    const state = new SceneState(parseXml(x3d('<Transform translation="5 0 0"><Shape><Extrusion/></Shape></Transform>')));
    expect(state.shapes[0]!.kind).toBe('mesh');
    expect(round(state.shapes[0]!.bounds.subarray(0, 3))).toEqual([5, 0.5, 0]);
  });
});
