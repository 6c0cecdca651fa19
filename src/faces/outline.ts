/**
 * Which shapes are drawn masked by their outline (pipeline/outlines.ts),
 * and the outline of a round one as it truly is. The mask must cover
 * exactly what the shape's drawn side covers on screen, so only a closed
 * convex body qualifies: a tube without caps, or a mesh with a boundary,
 * shows its inside through the opening, and its outline is not convex.
 *
 * A Sphere, Cylinder or Cone is drawn from a tessellation whose outline
 * is polygonal, inside the true one by up to the tessellation's
 * tolerance; its mask is the true outline instead, from points on the
 * curves that bound it (RING a curve), and its faces reach past their
 * polygonal outline far enough to fill it. The outline of a body is the
 * convex hull of its projection, and projection keeps tangency, so in the
 * unit mesh's own space (the eye carried there, an ellipsoid a unit sphere):
 * - a sphere's outline is the projection of the circle where the rays from
 *   the eye touch it: centre e/|e|², radius √(1 − 1/|e|²), in the plane
 *   normal to e (the eye e outside the sphere);
 * - a cylinder is the convex hull of its two cap circles, and a cone of its
 *   base circle and its apex, so their outlines are the hulls of those
 *   curves' projections.
 */

import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { ShapeInstance } from '../scene/state.js';
import type { FacePass } from './context.js';

/** Points a circle of a round primitive's outline is sampled at: at 128 px radius, 0.04 px inside the circle at most. */
const RING = 128;

/** Whether shape s (its mesh) is a closed convex body: one side of it covers a convex region of the screen. */
export function closedConvex(s: ShapeInstance, mesh: Mesh): boolean {
  if (!mesh.convex) return false;
  const g = s.geometry;
  switch (g.nodeType) {
    case 'Box':
    case 'Sphere':
      return true;
    case 'Cylinder':
      return g.side && g.top && g.bottom;
    case 'Cone':
      return g.side && g.bottom;
    default: {
      const nb = mesh.neighbors, n = mesh.faceStart[mesh.faceCount]!;
      for (let k = 0; k < n; k++) if (nb[k]! < 0) return false;
      return true;
    }
  }
}

/**
 * Gives the frame's open outline the true outline of shape s if it is a
 * round primitive (t.matrix maps its unit mesh to the screen, t.eye holds
 * the eye in that space); false when it is not, or a point of it is not in
 * front of the near plane, so the faces' own outline corners make it.
 */
export function roundOutline(c: FacePass, s: ShapeInstance): boolean {
  const t = c.t, outlines = c.frame.outlines, type = s.geometry.nodeType;
  if (type !== 'Sphere' && type !== 'Cylinder' && type !== 'Cone') return false;
  outlines.fix();
  if (type === 'Sphere') {
    const ex = t.eye[0]!, ey = t.eye[1]!, ez = t.eye[2]!, d2 = ex * ex + ey * ey + ez * ez;
    if (!(d2 > 1)) return unfix(c);
    const k = 1 / d2, rho = Math.sqrt(1 - k), d = Math.sqrt(d2);
    // two unit vectors across e: u ⟂ e from the axis e is least along, v = ê × u
    const nx = ex / d, ny = ey / d, nz = ez / d;
    let ux: number, uy: number, uz: number;
    if (Math.abs(nx) <= Math.abs(ny) && Math.abs(nx) <= Math.abs(nz)) { ux = 0; uy = -nz; uz = ny; }
    else if (Math.abs(ny) <= Math.abs(nz)) { ux = nz; uy = 0; uz = -nx; }
    else { ux = -ny; uy = nx; uz = 0; }
    const ul = Math.hypot(ux, uy, uz);
    ux /= ul; uy /= ul; uz /= ul;
    const vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
    return ring(c, ex * k, ey * k, ez * k, rho, ux, uy, uz, vx, vy, vz);
  }
  // the unit cylinder's caps at y = ±1, the unit cone's base at y = −1 and apex at (0, 1, 0)
  if (!ring(c, 0, -1, 0, 1, 1, 0, 0, 0, 0, 1)) return false;
  if (type === 'Cylinder') return ring(c, 0, 1, 0, 1, 1, 0, 0, 0, 0, 1);
  return add(c, 0, 1, 0);
}

/** The points of the circle of centre (cx, cy, cz) and radius r spanned by unit vectors u and v, in the unit mesh's space. */
function ring(
  c: FacePass, cx: number, cy: number, cz: number, r: number, ux: number, uy: number, uz: number, vx: number, vy: number, vz: number,
): boolean {
  for (let i = 0; i < RING; i++) {
    const a = (2 * Math.PI * i) / RING, ca = r * Math.cos(a), sa = r * Math.sin(a);
    if (!add(c, cx + ca * ux + sa * vx, cy + ca * uy + sa * vy, cz + ca * uz + sa * vz)) return false;
  }
  return true;
}

function add(c: FacePass, x: number, y: number, z: number): boolean {
  const p = c.t.onScreen;
  if (!(mat4.projectInto(p, 0, c.t.matrix, x, y, z) >= c.view.near)) return unfix(c);
  c.frame.outlines.add(p[0]!, p[1]!);
  return true;
}

/** Back to the faces' own outline corners. */
function unfix(c: FacePass): false {
  c.frame.outlines.unfix();
  return false;
}
