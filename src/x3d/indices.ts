/**
 * Index lists of the mesh geometry nodes, resolved into plain faces.
 *
 * IndexedFaceSet (ISO/IEC 19775-1 13.3.6), IndexedTriangleSet and
 * TriangleSet (11.4) and ElevationGrid (13.3.4) each describe polygons in
 * their own way; `resolveFaces` turns any of them into one form — faces as
 * runs of corners, each corner naming a point, a colour and a normal — and
 * drops what cannot be drawn. The parser runs the same code to warn about
 * it (`checkMeshGeometry`), so what is reported is exactly what is skipped.
 *
 * Index semantics (13.3.6, 11.2.3):
 * - coordIndex: faces end at −1; a last face without −1 is still a face.
 * - colorPerVertex TRUE: colorIndex, when not empty, runs parallel to
 *   coordIndex (same −1 positions); when empty, coordIndex picks the colours.
 *   colorPerVertex FALSE: colorIndex, when not empty, holds one index per
 *   face; when empty, the faces take the colours in order.
 * - normalIndex / normalPerVertex: the same rules for normals.
 *
 * Fallbacks, each reported once per node with a count:
 * - a face with a coordinate index outside the Coordinate list is skipped;
 * - a face with fewer than three distinct corners, or no area, is skipped
 *   (repeated consecutive corners are merged first, silently);
 * - when any colour (normal) index a kept face needs is missing or outside
 *   the Color (Normal) list, the node's colours (normals) are all ignored:
 *   the material colours the node, and normals are generated;
 * - ElevationGrid heights short of xDimension × zDimension are taken as 0,
 *   extra ones are ignored;
 * - corners left over after the last whole triangle are ignored.
 */

import { extrusionFaceSet, extrusionPolygons } from './extrusion.js';
import type { MeshGeometryNode, TextureCoordinateNode, WarningCode, X3DNode } from './graph.js';

/** Something wrong with one node, found after it is read. */
export interface NodeIssue {
  readonly code: WarningCode;
  readonly field: string;
  readonly message: string;
  /** How many entries or faces the issue covers. */
  readonly count?: number;
}

/** Faces with every corner resolved to its point, colour and normal. */
export interface ResolvedFaces {
  /** x y z per point. */
  readonly positions: Float64Array;
  /** Face f has corners faceStart[f] … faceStart[f + 1] − 1. */
  readonly faceStart: Uint32Array;
  /** Point of each corner. */
  readonly coord: Uint32Array;
  /** r g b per colour (alpha dropped), or null when the node has no usable colours. */
  readonly colors: Float64Array | null;
  /** Colour of each corner (a face's colour repeated on its corners); null with `colors`. */
  readonly color: Uint32Array | null;
  /** x y z per given normal, or null when normals are to be generated. */
  readonly normals: Float64Array | null;
  /** Normal of each corner; null with `normals`. */
  readonly normal: Uint32Array | null;
  /**
   * s t per texture coordinate (a TextureCoordinate's points, or an
   * ElevationGrid's default grid), or null when the node has none it can
   * use: the mesh then takes the default mapping (13.3.6's bounding box).
   */
  readonly texCoords: Float64Array | null;
  /** Texture coordinate of each corner; null with `texCoords`. */
  readonly texCoord: Uint32Array | null;
}

/**
 * How much cutting faces into triangles one node may cost: the sum of its
 * cut faces' corners squared (earcut's worst case; about a second).
 */
export const CUT_BUDGET = 1e8;

const MESH_TYPES = new Set(['IndexedFaceSet', 'IndexedTriangleSet', 'TriangleSet', 'ElevationGrid', 'Extrusion']);

export function isMeshGeometry(n: X3DNode): n is MeshGeometryNode {
  return MESH_TYPES.has(n.nodeType);
}

/** How one node's faces pick their colours or normals. */
interface Attribute {
  readonly list: readonly number[];
  readonly stride: number;
  readonly perVertex: boolean;
  readonly index: readonly number[];
  readonly listField: string;
  readonly indexField: string;
  readonly what: string;
}

/**
 * Collects corners face by face into arrays sized from the node's own lists
 * (no array grows per corner), and what went wrong along the way. A
 * collector that only counts (`keep` false: the parser's check) stores
 * nothing.
 */
class Faces {
  readonly starts: Uint32Array;
  readonly coord: Uint32Array;
  readonly color: Uint32Array;
  readonly normal: Uint32Array;
  readonly tex: Uint32Array;
  faces = 0;
  corners = 0;
  badCoord = 0;
  /** Faces with an entry that is not a point index at all (negative, not whole, not a number), and the first such entry. */
  badEntry = 0;
  firstBadEntry = 0;
  degenerate = 0;
  badColor = 0;
  badNormal = 0;
  badTex = 0;
  private readonly ring: number[] = [];
  private readonly sources: number[] = [];

  constructor(
    readonly positions: Float64Array,
    readonly colorAttr: Attribute | null,
    readonly normalAttr: Attribute | null,
    maxCorners: number, maxFaces: number, readonly keep = true,
    readonly texAttr: Attribute | null = null,
    private readonly vertexTex: (k: number, p: number) => number = byPoint,
  ) {
    this.starts = new Uint32Array(keep ? maxFaces + 1 : 1);
    this.coord = new Uint32Array(keep ? maxCorners : 0);
    this.color = new Uint32Array(keep ? maxCorners : 0);
    this.normal = new Uint32Array(keep ? maxCorners : 0);
    this.tex = new Uint32Array(keep && texAttr ? maxCorners : 0);
  }

  /**
   * Adds face number `ordinal` whose corners are points `pts` taken from
   * entries `src` of the node's index list (for per-vertex colour/normal lookup).
   */
  add(ordinal: number, pts: readonly number[], src: readonly number[],
    vertexColor: (k: number, p: number) => number, vertexNormal: (k: number, p: number) => number): void {
    const nPts = this.positions.length / 3;
    for (const p of pts) {
      if (!(p >= 0 && Number.isInteger(p))) {
        if (this.badEntry++ === 0) this.firstBadEntry = p;
        return;
      }
    }
    for (const p of pts) {
      if (p >= nPts) {
        this.badCoord++;
        return;
      }
    }
    // Merge repeated consecutive corners (including last = first).
    const corners = this.ring, sources = this.sources;
    corners.length = 0;
    sources.length = 0;
    for (let i = 0; i < pts.length; i++) {
      const p = pts[i]!;
      if (corners.length > 0 && corners[corners.length - 1] === p) continue;
      corners.push(p);
      sources.push(src[i]!);
    }
    while (corners.length > 1 && corners[0] === corners[corners.length - 1]) {
      corners.pop();
      sources.pop();
    }
    if (corners.length < 3 || !hasArea(this.positions, corners)) {
      this.degenerate++;
      return;
    }
    const ca = this.colorAttr, na = this.normalAttr;
    // A per-face value is looked up (and counted) once per face.
    const faceColor = ca && !ca.perVertex ? pick(ca, ordinal, 0, 0, vertexColor) : 0;
    const faceNormal = na && !na.perVertex ? pick(na, ordinal, 0, 0, vertexNormal) : 0;
    if (faceColor < 0) this.badColor++;
    if (faceNormal < 0) this.badNormal++;
    for (let i = 0; i < corners.length; i++) {
      let c = faceColor, nn = faceNormal;
      if (ca?.perVertex && (c = pick(ca, ordinal, sources[i]!, corners[i]!, vertexColor)) < 0) this.badColor++;
      if (na?.perVertex && (nn = pick(na, ordinal, sources[i]!, corners[i]!, vertexNormal)) < 0) this.badNormal++;
      let tc = 0;
      if (this.texAttr && (tc = pick(this.texAttr, ordinal, sources[i]!, corners[i]!, this.vertexTex)) < 0) this.badTex++;
      if (this.keep) {
        const k = this.corners + i;
        this.coord[k] = corners[i]!;
        this.color[k] = c;
        this.normal[k] = nn;
        if (this.texAttr) this.tex[k] = tc;
      }
    }
    this.corners += corners.length;
    this.faces++;
    if (this.keep) this.starts[this.faces] = this.corners;
  }
}

/**
 * The list entry a corner uses: −1 when the index list is too short, the
 * entry negative, or the entry past the end of the list.
 */
function pick(a: Attribute, ordinal: number, k: number, p: number,
  byVertex: (k: number, p: number) => number): number {
  let i: number;
  if (a.perVertex) i = byVertex(k, p);
  else i = a.index.length > 0 ? (ordinal < a.index.length ? a.index[ordinal]! : -1) : ordinal;
  return i >= 0 && Number.isInteger(i) && i < a.list.length / a.stride ? i : -1;
}

/** True when the polygon's Newell vector (twice its area) is not negligible against its edges. */
function hasArea(pos: Float64Array, corners: readonly number[]): boolean {
  let nx = 0, ny = 0, nz = 0, edges = 0;
  const n = corners.length;
  for (let i = 0; i < n; i++) {
    const a = corners[i]! * 3, b = corners[(i + 1) % n]! * 3;
    const ax = pos[a]!, ay = pos[a + 1]!, az = pos[a + 2]!;
    const bx = pos[b]!, by = pos[b + 1]!, bz = pos[b + 2]!;
    nx += (ay - by) * (az + bz);
    ny += (az - bz) * (ax + bx);
    nz += (ax - bx) * (ay + by);
    edges += (bx - ax) ** 2 + (by - ay) ** 2 + (bz - az) ** 2;
  }
  return Math.hypot(nx, ny, nz) > 1e-12 * edges;
}

function attributeOf(
  list: readonly number[] | undefined, stride: number, perVertex: boolean, index: readonly number[],
  listField: string, indexField: string, what: string,
): Attribute | null {
  if (!list || list.length === 0) return null;
  return { list, stride, perVertex, index, listField, indexField, what };
}

function colorAttribute(n: MeshGeometryNode, index: readonly number[], indexField: string): Attribute | null {
  const c = n.color;
  if (!c) return null;
  return attributeOf(c.color, c.nodeType === 'ColorRGBA' ? 4 : 3, n.colorPerVertex, index, 'color', indexField, 'colour');
}

function normalAttribute(n: MeshGeometryNode, index: readonly number[], indexField: string): Attribute | null {
  return attributeOf(n.normal?.vector, 3, n.normalPerVertex, index, 'normal', indexField, 'normal');
}

/** Flattens a list of stride-sized tuples to x y z triples (RGBA → RGB). */
function triples(list: readonly number[], stride: number): Float64Array {
  const count = Math.floor(list.length / stride);
  const out = new Float64Array(count * 3);
  for (let i = 0; i < count; i++) {
    out[i * 3] = list[i * stride]!;
    out[i * 3 + 1] = list[i * stride + 1]!;
    out[i * 3 + 2] = list[i * stride + 2]!;
  }
  return out;
}

function issueFor(a: Attribute, bad: number, nodeType: string, issues: NodeIssue[]): void {
  // The explicit index list is to blame when there is one, else the value list.
  const byIndex = a.index.length > 0;
  const field = byIndex ? a.indexField : a.listField;
  const list = a.what === 'colour' ? 'Color' : a.what === 'normal' ? 'Normal' : 'TextureCoordinate';
  const size = a.list.length / a.stride;
  const what = a.perVertex ? (bad > 1 ? 'corners' : 'corner') : (bad > 1 ? 'faces' : 'face');
  const why = byIndex
    ? `have no entry in ${field}, or one outside the ${list} list (${size})`
    : `are past the end of the ${list} list (${size})`;
  issues.push({
    code: 'bad-index', field, count: bad,
    message: `<${nodeType}>: the ${a.what}s of ${bad} ${what} ${why}; the node's ${a.what}s are ignored`,
  });
}

function finish(n: MeshGeometryNode, f: Faces, issues: NodeIssue[] | undefined, coordField: string): ResolvedFaces {
  const colorAttr = f.colorAttr, normalAttr = f.normalAttr;
  if (issues) {
    const t = n.nodeType;
    if (f.badEntry > 0) {
      const v = f.firstBadEntry, shown = Number.isNaN(v) ? 'an entry that is not a number' : String(v);
      issues.push({
        code: 'bad-index', field: coordField, count: f.badEntry,
        message: `<${t}>: ${f.badEntry} face${f.badEntry > 1 ? 's use' : ' uses'} an entry of ${coordField} that is not a point index `
          + `(the first: ${shown}; ${coordField === 'coordIndex' ? 'only −1, which ends a face, may be negative' : 'indices are whole numbers from 0'}); `
          + `${f.badEntry > 1 ? 'they are' : 'it is'} skipped`,
      });
    }
    if (f.badCoord > 0) {
      issues.push({
        code: 'bad-index', field: coordField, count: f.badCoord,
        message: `<${t}>: ${f.badCoord} face${f.badCoord > 1 ? 's use' : ' uses'} a point index outside the `
          + `Coordinate list (${f.positions.length / 3} points); ${f.badCoord > 1 ? 'they are' : 'it is'} skipped`,
      });
    }
    if (f.degenerate > 0) {
      issues.push({
        code: 'degenerate-face', field: coordField, count: f.degenerate,
        message: `<${t}>: ${f.degenerate} face${f.degenerate > 1 ? 's have' : ' has'} fewer than three distinct `
          + `corners or no area; ${f.degenerate > 1 ? 'they are' : 'it is'} skipped`,
      });
    }
    if (colorAttr && f.badColor > 0) issueFor(colorAttr, f.badColor, t, issues);
    if (normalAttr && f.badNormal > 0) issueFor(normalAttr, f.badNormal, t, issues);
    if (f.texAttr && f.badTex > 0) issueFor(f.texAttr, f.badTex, t, issues);
  }
  const useTex = f.texAttr !== null && f.badTex === 0;
  const useColor = colorAttr !== null && f.badColor === 0;
  const useNormal = normalAttr !== null && f.badNormal === 0;
  if (!f.keep) return EMPTY;
  return {
    positions: f.positions,
    faceStart: f.starts.subarray(0, f.faces + 1),
    coord: f.coord.subarray(0, f.corners),
    colors: useColor ? triples(colorAttr.list, colorAttr.stride) : null,
    color: useColor ? f.color.subarray(0, f.corners) : null,
    normals: useNormal ? triples(normalAttr.list, 3) : null,
    normal: useNormal ? f.normal.subarray(0, f.corners) : null,
    texCoords: useTex ? Float64Array.from(f.texAttr.list.slice(0, f.texAttr.list.length - (f.texAttr.list.length % 2))) : null,
    texCoord: useTex ? f.tex.subarray(0, f.corners) : null,
  };
}

/** A node's TextureCoordinate as an attribute, always per vertex (13.3.6: texCoordIndex, else coordIndex). */
function texAttribute(n: MeshGeometryNode, index: readonly number[], indexField: string): Attribute | null {
  return attributeOf(n.texCoord?.point, 2, true, index, 'texCoord', indexField, 'texture coordinate');
}

/** A per-vertex lookup through an explicit index list parallel to the node's own (−1 when short). */
const through = (index: readonly number[]) => (k: number): number => (k < index.length ? index[k]! : -1);
const byPoint = (_k: number, p: number): number => p;

const EMPTY: ResolvedFaces = {
  positions: new Float64Array(0), faceStart: new Uint32Array(1), coord: new Uint32Array(0),
  colors: null, color: null, normals: null, normal: null, texCoords: null, texCoord: null,
};

function resolveIndexedFaceSet(n: Extract<MeshGeometryNode, { nodeType: 'IndexedFaceSet' }>,
  issues: NodeIssue[] | undefined, keep: boolean): ResolvedFaces {
  const positions = Float64Array.from(n.coord?.point ?? []);
  const colorAttr = colorAttribute(n, n.colorIndex, 'colorIndex');
  const normalAttr = normalAttribute(n, n.normalIndex, 'normalIndex');
  // every face has a corner, so neither corners nor faces outnumber the entries
  const ci = n.coordIndex;
  const texIndex = n.texCoordIndex.length > 0 ? n.texCoordIndex : [];
  const f = new Faces(positions, colorAttr, normalAttr, ci.length, ci.length, keep,
    texAttribute(n, texIndex, 'texCoordIndex'), texIndex.length > 0 ? through(texIndex) : byPoint);
  const vColor = n.colorIndex.length > 0 ? through(n.colorIndex) : byPoint;
  const vNormal = n.normalIndex.length > 0 ? through(n.normalIndex) : byPoint;
  let ordinal = 0;
  const pts: number[] = [];
  const src: number[] = [];
  for (let k = 0; k <= ci.length; k++) {
    const v = k < ci.length ? ci[k]! : -1;
    if (v !== -1) { // −1 ends a face; any other entry is a corner (one that is not a point index spoils its face)
      pts.push(v);
      src.push(k);
      continue;
    }
    if (pts.length === 0) continue; // −1 −1, or the optional final −1
    f.add(ordinal++, pts, src, vColor, vNormal);
    pts.length = 0;
    src.length = 0;
  }
  return finish(n, f, issues, 'coordIndex');
}

function resolveTriangles(n: Extract<MeshGeometryNode, { nodeType: 'IndexedTriangleSet' | 'TriangleSet' }>,
  issues: NodeIssue[] | undefined, keep: boolean): ResolvedFaces {
  const positions = Float64Array.from(n.coord?.point ?? []);
  const indexed = n.nodeType === 'IndexedTriangleSet';
  const corners = indexed ? n.index.length : positions.length / 3;
  const triangles = Math.floor(corners / 3);
  if (issues && corners % 3 !== 0) {
    const field = indexed ? 'index' : 'coord';
    const left = corners % 3;
    issues.push({
      code: 'bad-count', field, count: left,
      message: `<${n.nodeType}>: ${indexed ? 'index' : 'the Coordinate list'} has ${corners} `
        + `${indexed ? 'entries' : 'points'}, not a multiple of 3; the last ${left} ${left > 1 ? 'are' : 'is'} ignored`,
    });
  }
  // Colours and normals per vertex follow the point (11.4); there is no colorIndex.
  const f = new Faces(positions, colorAttribute(n, [], ''), normalAttribute(n, [], ''), triangles * 3, triangles, keep, texAttribute(n, [], ''));
  const pts = [0, 0, 0], src = [0, 0, 0];
  for (let t = 0; t < triangles; t++) {
    for (let c = 0; c < 3; c++) {
      const k = t * 3 + c;
      pts[c] = indexed ? n.index[k]! : k;
      src[c] = k;
    }
    f.add(t, pts, src, byPoint, byPoint);
  }
  return finish(n, f, issues, indexed ? 'index' : 'coord');
}

/**
 * ElevationGrid (13.3.4): point (i, j) = (xSpacing·i, height[i + j·xDimension],
 * zSpacing·j). Each grid cell is split along its (i, j)–(i+1, j+1) diagonal
 * into (i,j) (i,j+1) (i+1,j+1) and (i,j) (i+1,j+1) (i+1,j): counter-clockwise
 * seen from +y. Per-face colours and normals are per cell, shared by both
 * triangles.
 */
function resolveElevationGrid(n: Extract<MeshGeometryNode, { nodeType: 'ElevationGrid' }>,
  issues: NodeIssue[] | undefined, keep: boolean): ResolvedFaces {
  const xd = n.xDimension, zd = n.zDimension;
  const count = xd * zd;
  if (issues && n.height.length !== count) {
    issues.push({
      code: 'bad-count', field: 'height', count: n.height.length,
      message: `<ElevationGrid>: height has ${n.height.length} values, but xDimension × zDimension is ${count}; `
        + (n.height.length < count ? 'the missing heights are taken as 0' : 'the extra heights are ignored'),
    });
  }
  const cells = xd >= 2 && zd >= 2;
  const positions = new Float64Array(cells ? count * 3 : 0);
  if (cells) {
    for (let j = 0; j < zd; j++) {
      for (let i = 0; i < xd; i++) {
        const p = (i + j * xd) * 3;
        positions[p] = n.xSpacing * i;
        positions[p + 1] = n.height[i + j * xd] ?? 0;
        positions[p + 2] = n.zSpacing * j;
      }
    }
  }
  const cellCount = cells ? (xd - 1) * (zd - 1) : 0;
  // without a TextureCoordinate, the grid's own (13.3.4): s = i / (xDimension − 1), t = j / (zDimension − 1)
  const grid: TextureCoordinateNode | null = n.texCoord ?? (cells && keep ? gridTexCoords(xd, zd) : null);
  const f = new Faces(positions, colorAttribute(n, [], ''), normalAttribute(n, [], ''), cellCount * 6, cellCount * 2, keep,
    attributeOf(grid?.point, 2, true, [], 'texCoord', '', 'texture coordinate'));
  if (cells) {
    const tri = [0, 0, 0];
    for (let j = 0; j + 1 < zd; j++) {
      for (let i = 0; i + 1 < xd; i++) {
        const cell = i + j * (xd - 1);
        const v00 = i + j * xd, v10 = v00 + 1, v01 = v00 + xd, v11 = v01 + 1;
        tri[0] = v00; tri[1] = v01; tri[2] = v11;
        f.add(cell, tri, tri, byPoint, byPoint);
        tri[0] = v00; tri[1] = v11; tri[2] = v10;
        f.add(cell, tri, tri, byPoint, byPoint);
      }
    }
  }
  return finish(n, f, issues, 'height');
}

function gridTexCoords(xd: number, zd: number): TextureCoordinateNode {
  const point = new Array<number>(xd * zd * 2);
  for (let j = 0; j < zd; j++) {
    for (let i = 0; i < xd; i++) {
      point[(i + j * xd) * 2] = i / (xd - 1);
      point[(i + j * xd) * 2 + 1] = j / (zd - 1);
    }
  }
  return { nodeType: 'TextureCoordinate', point } as TextureCoordinateNode;
}

/**
 * Resolves a mesh geometry node's faces; when `issues` is given, what is
 * skipped or ignored is also reported there (once per kind, with a count).
 */
export function resolveFaces(n: MeshGeometryNode, issues?: NodeIssue[]): ResolvedFaces {
  return resolve(n, issues, true);
}

function resolve(n: MeshGeometryNode, issues: NodeIssue[] | undefined, keep: boolean): ResolvedFaces {
  switch (n.nodeType) {
    case 'IndexedFaceSet': return resolveIndexedFaceSet(n, issues, keep);
    case 'IndexedTriangleSet':
    case 'TriangleSet': return resolveTriangles(n, issues, keep);
    case 'ElevationGrid': return resolveElevationGrid(n, issues, keep);
    // its faces are made, not given: nothing to report of them (checkExtrusion says what is wrong with its fields)
    case 'Extrusion': return resolveIndexedFaceSet(extrusionFaceSet(n), undefined, keep);
  }
}

/**
 * The polygons a mesh geometry node declares, from its sizes alone: an
 * ElevationGrid's two triangles per cell, an IndexedFaceSet's faces (its
 * runs of coordIndex; a face that is not convex is cut into more), the
 * triangles of the triangle sets. Cheap, so limits are checked from it
 * before anything is built.
 */
export function declaredPolygons(n: MeshGeometryNode): number {
  switch (n.nodeType) {
    case 'ElevationGrid': {
      const xd = n.xDimension, zd = n.zDimension;
      return xd >= 2 && zd >= 2 ? 2 * (xd - 1) * (zd - 1) : 0;
    }
    case 'IndexedFaceSet': {
      const ci = n.coordIndex;
      let faces = 0, open = false;
      for (let k = 0; k < ci.length; k++) {
        if (ci[k] === -1) { if (open) faces++; open = false; } else open = true;
      }
      return faces + (open ? 1 : 0);
    }
    case 'IndexedTriangleSet': return Math.floor(n.index.length / 3);
    case 'TriangleSet': return Math.floor((n.coord?.point.length ?? 0) / 9);
    case 'Extrusion': return extrusionPolygons(n);
  }
}

/** The parser's check for a mesh geometry node (and its ColorRGBA). */
export function checkMeshGeometry(n: X3DNode): NodeIssue[] {
  if (!isMeshGeometry(n)) return [];
  if (n.nodeType === 'Extrusion') return checkExtrusion(n);
  const issues: NodeIssue[] = [];
  resolve(n, issues, false);
  if (n.nodeType === 'IndexedFaceSet') {
    // faces of more than three corners may need cutting; the sum of their squares bounds what that costs
    let cost = 0, largest = 0, run = 0;
    for (let k = 0; k <= n.coordIndex.length; k++) {
      if (k < n.coordIndex.length && n.coordIndex[k] !== -1) { run++; continue; }
      if (run > 3) cost += run * run;
      largest = Math.max(largest, run);
      run = 0;
    }
    if (cost > CUT_BUDGET) {
      issues.push({
        code: 'costly-faces', field: 'coordIndex',
        message: `<IndexedFaceSet>: its faces have too many corners to all be cut into triangles exactly (the largest has `
          + `${largest.toLocaleString('en-US')}); past a budget, a face that is not convex is drawn as a fan of triangles, which may overlap`,
      });
    }
  }
  if (n.color?.nodeType === 'ColorRGBA' && n.color.color.length > 0) {
    issues.push({
      code: 'unsupported-field', field: 'color',
      message: `<${n.nodeType}>: the alpha of its ColorRGBA colours is read but not drawn yet`,
    });
  }
  return issues;
}

/** An Extrusion's fields against each other (13.3.5): enough spine and cross-section points, one scale and orientation or one per spine point. */
function checkExtrusion(n: Extract<MeshGeometryNode, { nodeType: 'Extrusion' }>): NodeIssue[] {
  const issues: NodeIssue[] = [];
  const spine = Math.floor(n.spine.length / 3), cs = Math.floor(n.crossSection.length / 2);
  if (spine < 2 || cs < 2) {
    issues.push({
      code: 'bad-count', field: spine < 2 ? 'spine' : 'crossSection',
      message: `<Extrusion>: ${spine < 2 ? `a spine of ${spine} point${spine === 1 ? '' : 's'}` : `a crossSection of ${cs} point${cs === 1 ? '' : 's'}`} makes no faces (it needs two); it draws nothing`,
    });
    return issues;
  }
  for (const [field, size] of [['scale', 2], ['orientation', 4]] as const) {
    const count = Math.floor(n[field].length / size);
    if (count > 1 && count < spine) {
      issues.push({
        code: 'bad-count', field,
        message: `<Extrusion>: ${count} ${field} values for ${spine} spine points; the last is used for the points past it`,
      });
    }
  }
  return issues;
}
