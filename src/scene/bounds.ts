/** Bounding spheres of points and of spheres, for the scene's shapes and views.; a primitive's kind and size. */

import * as mat4 from '../math/mat4.js';
import { unitScale } from '../tessellate/unit-meshes.js';
import type { GeometryNode, MeshGeometryNode, PrimitiveNode, StrokeGeometryNode, TextNode } from '../x3d/graph.js';
import { faceName, faceOf } from '../text/fonts.js';
import { needFace } from '../text/font-files.js';
import { layoutText } from '../text/layout.js';
import { geometryPoints } from '../tessellate/faceset.js';
import { textHull } from '../x3d/text-check.js';


/**
 * A sphere around the given spheres (x y z r each): centred on their common
 * box, so not the smallest, but tight for a scene's worth; r = 0 when empty.
 */
export function sphereAround(spheres: readonly Float64Array[], out: Float64Array = new Float64Array(4)): Float64Array {
  let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (const s of spheres) {
    const r = s[3]!;
    minX = Math.min(minX, s[0]! - r); maxX = Math.max(maxX, s[0]! + r);
    minY = Math.min(minY, s[1]! - r); maxY = Math.max(maxY, s[1]! + r);
    minZ = Math.min(minZ, s[2]! - r); maxZ = Math.max(maxZ, s[2]! + r);
  }
  if (minX > maxX) { out.fill(0); return out; }
  out[0] = (minX + maxX) / 2; out[1] = (minY + maxY) / 2; out[2] = (minZ + maxZ) / 2;
  let r = 0;
  for (const s of spheres) r = Math.max(r, Math.hypot(s[0]! - out[0]!, s[1]! - out[1]!, s[2]! - out[2]!) + s[3]!);
  out[3] = r;
  return out;
}

/** Bounding sphere x y z r of points (x y z each) about their box centre; r = −1 when there are none. */
export function pointsBounds(p: Float64Array, out: Float64Array): void {
  let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let i = 0; i + 2 < p.length; i += 3) {
    const x = p[i]!, y = p[i + 1]!, z = p[i + 2]!;
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  if (minX > maxX) { out.fill(0); out[3] = -1; return; }
  out[0] = (minX + maxX) / 2; out[1] = (minY + maxY) / 2; out[2] = (minZ + maxZ) / 2;
  let r2 = 0;
  for (let i = 0; i + 2 < p.length; i += 3) {
    const dx = p[i]! - out[0]!, dy = p[i + 1]! - out[1]!, dz = p[i + 2]! - out[2]!;
    const d = dx * dx + dy * dy + dz * dz;
    if (d > r2) r2 = d;
  }
  out[3] = Math.sqrt(r2);
}

/**
 * 'mesh': IndexedFaceSet and the other mesh geometry, drawn as given (no
 * size scale, no detail levels); 'strokes': lines and points, drawn by the
 * line stage (lines/), never as faces.
 */
export type PrimitiveKind = 'box' | 'sphere' | 'cylinder' | 'cone' | 'mesh' | 'strokes';

/** The unit mesh's bounding radius per kind. */
export const UNIT_RADIUS: Record<PrimitiveKind, number> = {
  box: Math.sqrt(3), sphere: 1, cylinder: Math.SQRT2, cone: Math.SQRT2, mesh: 1, strokes: 1,
};

const _unit = new Float64Array(3);

export function kindOf(g: GeometryNode): PrimitiveKind {
  switch (g.nodeType) {
    case 'Box': return 'box';
    case 'Sphere': return 'sphere';
    case 'Cylinder': return 'cylinder';
    case 'Cone': return 'cone';
    case 'IndexedLineSet': case 'LineSet': case 'PointSet': return 'strokes';
    default: return 'mesh';
  }
}

/** Whether the geometry's back faces are culled (`solid`); lines and points have none. */
export function solidOf(g: GeometryNode): boolean {
  return 'solid' in g && g.solid;
}

/** Geometry given by its own points (meshes, lines, points): not scaled, bounded by its points. */
export function pointGeometry(kind: PrimitiveKind): boolean {
  return kind === 'mesh' || kind === 'strokes';
}

/** The unit mesh → primitive scale, or null when a size is not positive. */
export function sizeScale(out: mat4.Mat4, g: GeometryNode): mat4.Mat4 | null {
  // mesh geometry is not scaled
  const k = pointGeometry(kindOf(g)) ? _unit.fill(1) : unitScale(_unit, g as PrimitiveNode);
  const x = k[0]!, y = k[1]!, z = k[2]!;
  if (!(x > 0 && y > 0 && z > 0)) return null;
  return mat4.fromScaling(out, x, y, z);
}

/**
 * Points whose hull holds a Text's letters: the corners of its laid-out
 * extent once its face is read (in Node, at once), else a bound known
 * without it (x3d/text-check.ts).
 */
export function textPoints(g: TextNode): Float64Array {
  const name = faceName(g.fontStyle);
  const face = needFace(name) ? faceOf(name) : null;
  if (!face) return textHull(g);
  const [x0, y0, x1, y1] = layoutText(g, face).box;
  if (!(x1 > x0) || !(y1 > y0)) return new Float64Array(0);
  return new Float64Array([x0, y0, 0, x1, y0, 0, x1, y1, 0, x0, y1, 0]);
}

/** The object-space points geometry drawn from its own points is bounded by: a mesh's, a line set's, a Text's (textPoints). */
export function pointsOf(g: MeshGeometryNode | StrokeGeometryNode | TextNode): Float64Array {
  if (g.nodeType === 'Text') return textPoints(g);
  if (g.nodeType === 'IndexedLineSet' || g.nodeType === 'LineSet' || g.nodeType === 'PointSet') return new Float64Array(g.coord?.point ?? []);
  return geometryPoints(g);
}
