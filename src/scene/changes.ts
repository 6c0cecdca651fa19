/**
 * What SceneState.update() asks of a shape when fields have changed: whether
 * its appearance or its geometry's data nodes are among the changed nodes,
 * and its matrices and bounds placed again under its world matrix.
 */

import * as mat4 from '../math/mat4.js';
import type { ShapeNode, X3DNode } from '../x3d/graph.js';
import { isMeshGeometry } from '../x3d/indices.js';
import { isStrokeGeometry } from '../x3d/strokes.js';
import { UNIT_RADIUS, pointGeometry, sizeScale } from './bounds.js';
import { open } from './gates.js';
import type { ShapeInstance } from './instances.js';

const _s = mat4.create();

/** The shape's Appearance or a node in it changed. */
export function appearanceChanged(changed: ReadonlySet<X3DNode>, shape: ShapeNode): boolean {
  const a = shape.appearance;
  if (!a) return false;
  return changed.has(a) || (!!a.material && changed.has(a.material))
    || (!!a.fillProperties && changed.has(a.fillProperties)) || (!!a.lineProperties && changed.has(a.lineProperties))
    || (!!a.pointProperties && changed.has(a.pointProperties))
    || (!!a.texture && changed.has(a.texture)) || (!!a.textureTransform && changed.has(a.textureTransform));
}

/** A mesh geometry's Coordinate, Color or Normal node (a Text's FontStyle) changed. */
export function meshDataChanged(changed: ReadonlySet<X3DNode>, g: X3DNode): boolean {
  if (g.nodeType === 'Text') return !!g.fontStyle && changed.has(g.fontStyle);
  if (!isMeshGeometry(g) && !isStrokeGeometry(g)) return false;
  const coord = 'coord' in g ? g.coord : null;
  return (!!coord && changed.has(coord)) || (!!g.color && changed.has(g.color)) || ('normal' in g && !!g.normal && changed.has(g.normal));
}

/** A shape's object, inverse and normal matrices and world bounds under the world matrix of its parent, and whether it can be drawn. */
export function placeShape(s: ShapeInstance, world: mat4.Mat4): void {
  const scale = sizeScale(_s, s.geometry);
  s.drawable = false;
  if (!scale) return;
  mat4.multiply(s.object, world, scale);
  if (!mat4.invert(s.inverse, s.object) || !mat4.normalMatrix(s.normal, s.object)) return;
  const k = mat4.maxScale(s.object);
  if (!(k > 0) || !Number.isFinite(k)) return;
  if (pointGeometry(s.kind) && !(s.hullBounds[3]! >= 0)) return; // no points at all
  s.drawable = open(s.gates);
  if (pointGeometry(s.kind)) {
    const h = s.hullBounds;
    mat4.transformPointInto(s.bounds, 0, s.object, h[0]!, h[1]!, h[2]!);
    s.bounds[3] = h[3]! * k;
  } else {
    mat4.transformPointInto(s.bounds, 0, s.object, 0, 0, 0);
    s.bounds[3] = UNIT_RADIUS[s.kind] * k;
  }
  // the circle's radius on screen: a sphere's any axis, a cylinder's or cone's cross-section only
  s.roundRadius = s.kind === 'box' || pointGeometry(s.kind) ? 0 : s.kind === 'sphere' ? k : mat4.maxScaleXZ(s.object);
}
