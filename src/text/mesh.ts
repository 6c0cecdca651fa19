/**
 * A Text node as a mesh: each glyph's outline flattened (its quadratic
 * curves cut into chords within a tolerance), its contours sorted into
 * outlines and the holes inside them, and each cut into triangles by earcut
 * with its holes. The faces lie in the node's XY plane facing +Z; a Text
 * is not solid by default, so its back shows the letters mirrored, as in
 * X3D browsers.
 *
 * Detail level L flattens to 2^−(L+3) of the em: the renderer picks the
 * level from the em's size on screen, so curves stay within the same
 * on-screen tolerance as the primitives' (0.5 px by default), finer when
 * the text is near, coarser when far.
 */

import earcut from 'earcut';
import { MeshBuilder, type Mesh } from '../geometry/mesh.js';
import type { TextNode } from '../x3d/graph.js';
import type { FaceData } from './fonts.js';
import { BOX_ADVANCE, layoutText, type Placed } from './layout.js';

/** Finest detail level: 2^−13 of the em. */
export const MAX_TEXT_LEVEL = 10;

/** The level whose chords stay within `tolerancePx` for an em of `emPx` pixels on screen. */
export function textLevel(emPx: number, tolerancePx: number): number {
  if (!(emPx > 0) || !(tolerancePx > 0)) return 0;
  return Math.max(0, Math.min(MAX_TEXT_LEVEL, Math.ceil(Math.log2(emPx / tolerancePx) - 3)));
}

/** The contours of one glyph outline, flattened: x y pairs per contour, in font units, y up. */
export function glyphContours(outline: string, yDown: boolean, tolerance: number): number[][] {
  const out: number[][] = [];
  let cur: number[] = [];
  let x = 0, y = 0;
  const sy = yDown ? -1 : 1;
  const re = /([MLQZ])([^MLQZ]*)/g;
  for (let m = re.exec(outline); m; m = re.exec(outline)) {
    const op = m[1]!, v = m[2]!.trim() ? m[2]!.trim().split(/\s+/).map(Number) : [];
    if (op === 'Z') { if (cur.length >= 6) out.push(cur); cur = []; continue; }
    if (op === 'M') {
      if (cur.length >= 6) out.push(cur);
      x += v[0]!; y += v[1]!;
      cur = [x, sy * y];
      continue;
    }
    if (op === 'L') {
      x += v[0]!; y += v[1]!;
      cur.push(x, sy * y);
      continue;
    }
    // Q: control point, then end point, each relative to the last
    const cx = x + v[0]!, cy = y + v[1]!, ex = cx + v[2]!, ey = cy + v[3]!;
    // a quadratic's chords of n equal steps miss it by |P0 − 2P1 + P2| / (4n²)
    const dev = Math.hypot(x - 2 * cx + ex, y - 2 * cy + ey);
    const n = Math.max(1, Math.min(64, Math.ceil(Math.sqrt(dev / (4 * tolerance)))));
    for (let i = 1; i <= n; i++) {
      const t = i / n, a = (1 - t) * (1 - t), b = 2 * t * (1 - t), c = t * t;
      cur.push(a * x + b * cx + c * ex, sy * (a * y + b * cy + c * ey));
    }
    x = ex; y = ey;
  }
  if (cur.length >= 6) out.push(cur);
  // a closing point equal to the first is dropped
  for (const c of out) if (c.length >= 8 && c[0] === c[c.length - 2] && c[1] === c[c.length - 1]) c.length -= 2;
  return out;
}

function area(c: number[]): number {
  let a = 0;
  for (let i = 0, n = c.length / 2; i < n; i++) {
    const j = (i + 1) % n;
    a += c[i * 2]! * c[j * 2 + 1]! - c[j * 2]! * c[i * 2 + 1]!;
  }
  return a / 2;
}

function inside(c: number[], x: number, y: number): boolean {
  let hit = false;
  for (let i = 0, n = c.length / 2, j = n - 1; i < n; j = i++) {
    const xi = c[i * 2]!, yi = c[i * 2 + 1]!, xj = c[j * 2]!, yj = c[j * 2 + 1]!;
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) hit = !hit;
  }
  return hit;
}

/**
 * The contours as polygons with holes: each contour turning the way the
 * largest one does is an outline; each of the others is a hole of the
 * smallest outline around it.
 */
export function withHoles(contours: number[][]): { outer: number[]; holes: number[][] }[] {
  if (contours.length === 0) return [];
  const areas = contours.map(area);
  let big = 0;
  for (let i = 1; i < contours.length; i++) if (Math.abs(areas[i]!) > Math.abs(areas[big]!)) big = i;
  const sign = Math.sign(areas[big]!) || 1;
  const shapes = contours.map((c, i) => ({ c, i })).filter(({ i }) => Math.sign(areas[i]!) === sign)
    .map(({ c, i }) => ({ outer: c, holes: [] as number[][], size: Math.abs(areas[i]!) }));
  contours.forEach((c, i) => {
    if (Math.sign(areas[i]!) === sign || areas[i] === 0) return;
    let best: (typeof shapes)[number] | null = null;
    for (const s of shapes) if (inside(s.outer, c[0]!, c[1]!) && (!best || s.size < best.size)) best = s;
    if (best) best.holes.push(c);
  });
  return shapes;
}

/** A missing glyph's box: a frame 0.5 × 0.7 em with a hole, in font units. */
function boxContours(unitsPerEm: number): number[][] {
  const u = unitsPerEm, x0 = 0.05 * u, x1 = (BOX_ADVANCE - 0.05) * u, y0 = 0, y1 = 0.7 * u, t = 0.06 * u;
  return [[x0, y0, x1, y0, x1, y1, x0, y1], [x0 + t, y0 + t, x0 + t, y1 - t, x1 - t, y1 - t, x1 - t, y0 + t]];
}

type Shapes = { outer: number[]; holes: number[][] }[];

/** Per face, each glyph's outlines with holes at each level (the key: code point × 16 + level), made once. */
const glyphCache = new WeakMap<FaceData, Map<number, Shapes>>();
/** Per Text node, its meshes by face and level, while the fields they were made from stay as they are. */
const meshCache = new WeakMap<TextNode, { key: string; meshes: Map<string, Mesh> }>();

/** What a Text's mesh is made from, as text: its fields and its FontStyle's. */
function inputsOf(n: TextNode): string {
  const f = n.fontStyle;
  return JSON.stringify([n.string, n.length, n.maxExtent, f && [f.family, f.style, f.size, f.spacing, f.justify, f.horizontal, f.leftToRight, f.topToBottom]]);
}

/** The Text's mesh at detail `level` (see textLevel), made once per node, face and level while its fields stay the same. */
export function textMesh(node: TextNode, face: FaceData, level: number): Mesh {
  const key = inputsOf(node);
  let entry = meshCache.get(node);
  if (!entry || entry.key !== key) meshCache.set(node, (entry = { key, meshes: new Map() }));
  const id = `${face.unitsPerEm}/${face.ascender}/${Object.keys(face.glyphs).length}/${level}`;
  const hit = entry.meshes.get(id);
  if (hit) return hit;
  const b = new MeshBuilder();
  const tolerance = face.unitsPerEm / 2 ** (level + 3);
  const layout = layoutText(node, face);
  let glyphs = glyphCache.get(face);
  if (!glyphs) glyphCache.set(face, (glyphs = new Map()));
  for (const g of layout.glyphs) {
    if (g.cp === 0x20) continue;
    let shapes = glyphs.get(g.cp * 16 + level);
    if (!shapes) {
      const data = face.glyphs[g.cp];
      shapes = withHoles(data ? glyphContours(data[1], face.yDown, tolerance) : boxContours(face.unitsPerEm));
      glyphs.set(g.cp * 16 + level, shapes);
    }
    for (const s of shapes) addShape(b, s, g);
  }
  // flat and nowhere over itself: no face hides another, whatever the order, as for a convex body
  const mesh = b.build({ convex: true });
  entry.meshes.set(id, mesh);
  return mesh;
}

/** One outline with its holes, placed, as triangles facing +Z. */
function addShape(b: MeshBuilder, s: { outer: number[]; holes: number[][] }, g: Placed): void {
  const flat = s.outer.slice(), holes: number[] = [];
  for (const h of s.holes) { holes.push(flat.length / 2); flat.push(...h); }
  const tris = earcut(flat, holes.length ? holes : undefined, 2);
  const base: number[] = [];
  for (let i = 0; i < flat.length; i += 2) base.push(b.vertex(g.x + flat[i]! * g.sx, g.y + flat[i + 1]! * g.sy, 0, 0, 0, 1));
  for (let t = 0; t < tris.length; t += 3) {
    const a = tris[t]!, c = tris[t + 1]!, d = tris[t + 2]!;
    const cross = (flat[c * 2]! - flat[a * 2]!) * (flat[d * 2 + 1]! - flat[a * 2 + 1]!) - (flat[c * 2 + 1]! - flat[a * 2 + 1]!) * (flat[d * 2]! - flat[a * 2]!);
    if (cross === 0) continue;
    // counter-clockwise seen from +Z, whichever way earcut turned it (a mirrored scale flips it too)
    const ccw = (cross > 0) === (g.sx * g.sy > 0);
    b.face(ccw ? [base[a]!, base[c]!, base[d]!] : [base[a]!, base[d]!, base[c]!], 0, 0, 1);
  }
}
