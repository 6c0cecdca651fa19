/**
 * The local matrix of an X3D Transform (ISO/IEC 19775-1 10.4.4):
 *   P′ = T · C · R · SR · S · SR⁻¹ · C⁻¹ · P
 * translation, center, rotation, scaleOrientation, scale — applied right to
 * left, so a point is first moved to the centre, scaled along the scale
 * orientation, rotated, and moved back and translated.
 */

import * as mat4 from '../math/mat4.js';
import type { TransformNode } from '../x3d/graph.js';

const _a = mat4.create();
const _b = mat4.create();

export function transformMatrix(out: mat4.Mat4, t: TransformNode): mat4.Mat4 {
  const [tx, ty, tz] = t.translation;
  const [cx, cy, cz] = t.center;
  const [rx, ry, rz, ra] = t.rotation;
  const [sx, sy, sz] = t.scale;
  const [ox, oy, oz, oa] = t.scaleOrientation;
  mat4.fromTranslation(out, tx + cx, ty + cy, tz + cz); // T · C
  mat4.multiply(out, out, mat4.fromRotation(_a, rx, ry, rz, ra)); // · R
  mat4.fromRotation(_b, ox, oy, oz, oa);
  mat4.multiply(out, out, _b); // · SR
  mat4.multiply(out, out, mat4.fromScaling(_a, sx, sy, sz)); // · S
  mat4.fromRotation(_b, ox, oy, oz, -oa);
  mat4.multiply(out, out, _b); // · SR⁻¹
  mat4.multiply(out, out, mat4.fromTranslation(_a, -cx, -cy, -cz)); // · C⁻¹
  return out;
}

/** A Transform's local matrix, computed once and again only after the Transform changed. */
export interface LocalMatrix { matrix: mat4.Mat4; stale: boolean }

/** A Transform's local matrix, from the cache while the Transform is unchanged. */
export function localMatrix(t: TransformNode, cache: Map<TransformNode, LocalMatrix>): mat4.Mat4 {
  let local = cache.get(t);
  if (!local) {
    local = { matrix: transformMatrix(mat4.create(), t), stale: false };
    cache.set(t, local);
  } else if (local.stale) {
    transformMatrix(local.matrix, t);
    local.stale = false;
  }
  return local.matrix;
}

/** Whether two matrices are the same to the last bit. */
export function sameMatrix(a: mat4.ReadonlyMat4, b: mat4.ReadonlyMat4): boolean {
  for (let i = 0; i < 16; i++) if (a[i] !== b[i]) return false;
  return true;
}
