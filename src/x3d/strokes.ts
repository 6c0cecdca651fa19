/**
 * Line and point geometry resolved to what the line stage draws: polylines
 * of corners, each corner its own point and colour, in object space. The
 * rules are ISO/IEC 19775-1 11.4.4 (IndexedLineSet), 11.4.6 (LineSet) and
 * 11.4.7 (PointSet):
 *
 * - IndexedLineSet: coordIndex lists polylines split at −1. With
 *   colorPerVertex, colorIndex (or, when it is empty, coordIndex) picks a
 *   colour per corner; without it, colorIndex (or the order of the colours)
 *   gives one colour per polyline.
 * - LineSet: vertexCount[i] consecutive points make polyline i (each count
 *   at least 2); the colours go to the points in order.
 * - PointSet: one dot per point, the colours in order.
 *
 * A bad entry spoils only what uses it: a polyline with an index out of
 * range is left out, a corner whose colour index is out of range takes
 * the shape's own colour. The parser's check (checkStrokes) reports both.
 */

import type { NodeIssue } from './indices.js';
import type { StrokeGeometryNode, X3DNode } from './graph.js';

export interface ResolvedStrokes {
  /** Dots (PointSet), not polylines. */
  readonly dots: boolean;
  /** x y z per corner. */
  readonly points: Float64Array;
  /** r g b a per corner, or null: every corner has the shape's own colour. A corner whose colour is missing has alpha −1. */
  readonly colors: Float32Array | null;
  /** Polyline k is corners [starts[k], starts[k + 1]); for dots, one corner each. */
  readonly starts: Uint32Array;
  /** Line segments (or dots) in all. */
  readonly segments: number;
}

const STROKE_TYPES = new Set(['IndexedLineSet', 'LineSet', 'PointSet']);

export function isStrokeGeometry(n: X3DNode): n is StrokeGeometryNode {
  return STROKE_TYPES.has(n.nodeType);
}

/** The segments (or dots) a node declares, before any check: what it costs to draw. */
export function declaredSegments(n: StrokeGeometryNode): number {
  if (n.nodeType === 'PointSet') return Math.floor((n.coord?.point.length ?? 0) / 3);
  if (n.nodeType === 'LineSet') return Math.floor((n.coord?.point.length ?? 0) / 3);
  // an entry after another that is not −1 ends a segment
  let count = 0;
  const idx = n.coordIndex;
  for (let k = 1; k < idx.length; k++) if (idx[k] !== -1 && idx[k - 1] !== -1) count++;
  return count;
}

/** The parser's check: what resolving the node would leave out, as warnings. */
export function checkStrokes(n: X3DNode): NodeIssue[] {
  if (!isStrokeGeometry(n)) return [];
  const issues: NodeIssue[] = [];
  resolveStrokes(n, issues);
  return issues;
}

/** Corners and polylines of a line or point node, with what was left out reported in `issues`. */
export function resolveStrokes(n: StrokeGeometryNode, issues?: NodeIssue[]): ResolvedStrokes {
  const pts = n.coord?.point ?? [];
  const count = Math.floor(pts.length / 3);
  const list = n.color?.color ?? null;
  const stride = n.color?.nodeType === 'ColorRGBA' ? 4 : 3;
  const colours = list ? Math.floor(list.length / stride) : 0;
  const say = (field: string, message: string, c?: number): void => {
    issues?.push({ code: 'bad-index', field, message: `<${n.nodeType}>${n.DEF ? ` DEF '${n.DEF}'` : ''}: ${message}`, ...(c ? { count: c } : {}) });
  };
  if (n.nodeType === 'PointSet') {
    const out = corners(count, list !== null);
    for (let i = 0; i < count; i++) {
      copyPoint(out.points, i, pts, i);
      if (out.colors) copyColour(out.colors, i, list!, stride, i < colours ? i : -1);
      out.starts[i + 1] = i + 1;
    }
    if (list && colours < count) say('color', `${count} points but ${colours} colours; the points past them take the shape's colour`);
    return { dots: true, points: out.points, colors: out.colors, starts: out.starts, segments: count };
  }
  if (n.nodeType === 'LineSet') {
    // polylines of vertexCount points each, taken in order
    const lines: number[] = [];
    let used = 0, short = 0, over = false;
    for (const v of n.vertexCount) {
      if (v < 2) { short++; used += Math.max(0, v); continue; }
      if (used + v > count) { over = true; break; }
      lines.push(used, v);
      used += v;
    }
    if (short > 0) say('vertexCount', `${short} vertexCount value${short === 1 ? ' is' : 's are'} below 2; ${short === 1 ? 'that polyline is' : 'those polylines are'} not drawn`, short);
    if (over) say('vertexCount', `vertexCount asks for more than the ${count} points of its coord; the polylines past them are not drawn`);
    if (list && colours < count) say('color', `${count} points but ${colours} colours; the points past them take the shape's colour`);
    let total = 0;
    for (let k = 1; k < lines.length; k += 2) total += lines[k]!;
    const out = corners(total, list !== null);
    let c = 0, l = 0;
    for (let k = 0; k < lines.length; k += 2) {
      const first = lines[k]!, len = lines[k + 1]!;
      for (let i = 0; i < len; i++, c++) {
        copyPoint(out.points, c, pts, first + i);
        if (out.colors) copyColour(out.colors, c, list!, stride, first + i < colours ? first + i : -1);
      }
      out.starts[++l] = c;
    }
    return { dots: false, points: out.points, colors: out.colors, starts: out.starts.subarray(0, l + 1), segments: total - l };
  }
  // IndexedLineSet
  const idx = n.coordIndex, cidx = n.colorIndex, perVertex = n.colorPerVertex;
  const runs: number[] = []; // start, length in coordIndex, per polyline kept
  let bad = 0, single = 0, polyline = 0;
  const perLine: number[] = []; // the polyline's number among all of them (for colours per polyline)
  for (let k = 0; k <= idx.length;) {
    let e = k;
    while (e < idx.length && idx[e] !== -1) e++;
    if (e > k) {
      let ok = true;
      for (let i = k; i < e; i++) if (!(idx[i]! >= 0 && idx[i]! < count)) { ok = false; break; }
      if (!ok) bad++;
      else if (e - k < 2) single++;
      else { runs.push(k, e - k); perLine.push(polyline); }
      polyline++;
    }
    k = e + 1;
  }
  if (bad > 0) say('coordIndex', `${bad} polyline${bad === 1 ? '' : 's'} with an index outside its ${count} points ${bad === 1 ? 'is' : 'are'} not drawn`, bad);
  if (single > 0) say('coordIndex', `${single} polyline${single === 1 ? ' has' : 's have'} one point only and ${single === 1 ? 'draws' : 'draw'} nothing`, single);
  let total = 0;
  for (let k = 1; k < runs.length; k += 2) total += runs[k]!;
  const out = corners(total, list !== null);
  let c = 0, missing = 0;
  for (let r = 0; r < runs.length; r += 2) {
    const first = runs[r]!, len = runs[r + 1]!;
    const line = perLine[r / 2]!;
    const lineColour = perVertex ? -1 : cidx.length > 0 ? (cidx[line] ?? -1) : line;
    for (let i = 0; i < len; i++, c++) {
      copyPoint(out.points, c, pts, idx[first + i]!);
      if (!out.colors) continue;
      let ci = lineColour;
      if (perVertex) ci = cidx.length > 0 ? (cidx[first + i] ?? -1) : idx[first + i]!;
      if (!(ci >= 0 && ci < colours)) { ci = -1; missing++; }
      copyColour(out.colors, c, list!, stride, ci);
    }
    out.starts[r / 2 + 1] = c;
  }
  if (missing > 0) {
    say(cidx.length > 0 ? 'colorIndex' : 'color', `${missing} corner${missing === 1 ? '' : 's'} with no colour among its ${colours} take the shape's colour`, missing);
  }
  const lines = runs.length / 2;
  return { dots: false, points: out.points, colors: out.colors, starts: out.starts.subarray(0, lines + 1), segments: total - lines };
}

function corners(n: number, coloured: boolean): { points: Float64Array; colors: Float32Array | null; starts: Uint32Array } {
  return { points: new Float64Array(n * 3), colors: coloured ? new Float32Array(n * 4) : null, starts: new Uint32Array(n + 1) };
}

function copyPoint(out: Float64Array, c: number, pts: readonly number[], i: number): void {
  out[c * 3] = pts[i * 3]!;
  out[c * 3 + 1] = pts[i * 3 + 1]!;
  out[c * 3 + 2] = pts[i * 3 + 2]!;
}

function copyColour(out: Float32Array, c: number, list: readonly number[], stride: number, i: number): void {
  if (i < 0) { out[c * 4 + 3] = -1; return; }
  out[c * 4] = list[i * stride]!;
  out[c * 4 + 1] = list[i * stride + 1]!;
  out[c * 4 + 2] = list[i * stride + 2]!;
  out[c * 4 + 3] = stride === 4 ? list[i * stride + 3]! : 1;
}
