/**
 * Unit meshes of the X3D primitives (ISO/IEC 19775-1 clause 13.3): a Box of
 * size 2, a Sphere of radius 1, a Cone and a Cylinder of radius 1 and
 * height 2, all centred on the origin with the axis along +Y. A shape's own
 * size is folded into its object matrix (the normal matrix keeps analytic
 * normals right under the resulting non-uniform scale), so one unit mesh
 * per detail level serves every primitive in every scene: built once,
 * cached, shared.
 */

import { MeshBuilder, type Mesh } from '../geometry/mesh.js';
import type { PrimitiveNode } from '../x3d/graph.js';

export interface Detail {
  /** Facets around the axis. */
  readonly segments: number;
  /** Sphere bands from pole to pole. */
  readonly rings: number;
  /** Caps as fans of triangles (as the 'seed' counts have them) instead of one polygon. */
  readonly fan: boolean;
}

/** Which parts of a cone or cylinder exist (X3D side / top / bottom). */
export interface Parts {
  readonly side: boolean;
  readonly top: boolean;
  readonly bottom: boolean;
}

const cache = new Map<string, Mesh>();

function cached(key: string, make: () => Mesh): Mesh {
  let m = cache.get(key);
  if (!m) {
    m = make();
    cache.set(key, m);
  }
  return m;
}

/**
 * The unit box; with `cells` > 1 each face is a cells × cells grid of quads
 * sharing their vertices, so vertex lighting can follow a point or spot
 * light's pool across a face (one quad per face cannot show it).
 */
export function unitBox(cells = 1): Mesh {
  const n = Math.max(1, Math.floor(cells));
  return cached(`box:${n}`, () => {
    const b = new MeshBuilder();
    // Each face: outward normal, then its corners counter-clockwise from outside.
    const faces: [number, number, number, number[][]][] = [
      [0, 0, 1, [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]]],
      [0, 0, -1, [[1, -1, -1], [-1, -1, -1], [-1, 1, -1], [1, 1, -1]]],
      [1, 0, 0, [[1, -1, 1], [1, -1, -1], [1, 1, -1], [1, 1, 1]]],
      [-1, 0, 0, [[-1, -1, -1], [-1, -1, 1], [-1, 1, 1], [-1, 1, -1]]],
      [0, 1, 0, [[-1, 1, 1], [1, 1, 1], [1, 1, -1], [-1, 1, -1]]],
      [0, -1, 0, [[-1, -1, -1], [1, -1, -1], [1, -1, 1], [-1, -1, 1]]],
    ];
    for (const [nx, ny, nz, corners] of faces) {
      const [p0, p1, , p3] = corners as [number[], number[], number[], number[]];
      // the grid point at (i, j): p0 + (i/n)(p1 − p0) + (j/n)(p3 − p0)
      const at = (i: number, j: number): number => b.vertex(
        p0[0]! + ((p1[0]! - p0[0]!) * i) / n + ((p3[0]! - p0[0]!) * j) / n,
        p0[1]! + ((p1[1]! - p0[1]!) * i) / n + ((p3[1]! - p0[1]!) * j) / n,
        p0[2]! + ((p1[2]! - p0[2]!) * i) / n + ((p3[2]! - p0[2]!) * j) / n, nx, ny, nz);
      const grid: number[][] = [];
      for (let j = 0; j <= n; j++) { const row: number[] = []; for (let i = 0; i <= n; i++) row.push(at(i, j)); grid.push(row); }
      // each face's corners are listed from the one at the image's lower left seen from outside (13.3.1)
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          b.texturedFace([grid[j]![i]!, grid[j]![i + 1]!, grid[j + 1]![i + 1]!, grid[j + 1]![i]!],
            [i / n, j / n, (i + 1) / n, j / n, (i + 1) / n, (j + 1) / n, i / n, (j + 1) / n], nx, ny, nz);
        }
      }
    }
    return b.build({ convex: true });
  });
}

/** Point on the unit circle at angle t, in the XZ plane: (sin t, cos t). */
const cx = (t: number): number => Math.sin(t);
const cz = (t: number): number => Math.cos(t);

/**
 * The texture's s at the i-th of n points round the axis (angle 2πi/n from
 * +Z): 13.3.2, 13.3.3 and 13.3.7 start the image at the back (−Z) and wrap
 * it counter-clockwise seen from above, so the front (+Z) is s = ½.
 */
const around = (i: number, n: number): number => (((i * 2 + n) % (2 * n)) / (2 * n));
/** The next point's s: past 1 at the seam, so a face there does not run back across the image. */
const next = (i: number, n: number): number => around(i, n) + 1 / n;

export function unitSphere(d: Detail): Mesh {
  const n = Math.max(3, d.segments), rings = Math.max(2, d.rings);
  return cached(`sphere:${n}:${rings}`, () => {
    const b = new MeshBuilder();
    const top = b.vertex(0, 1, 0, 0, 1, 0);
    const grid: number[][] = [];
    for (let j = 1; j < rings; j++) {
      const phi = Math.PI / 2 - (j * Math.PI) / rings;
      const row: number[] = [];
      for (let i = 0; i < n; i++) {
        const t = (2 * Math.PI * i) / n;
        const x = Math.cos(phi) * cx(t), y = Math.sin(phi), z = Math.cos(phi) * cz(t);
        row.push(b.vertex(x, y, z, x, y, z));
      }
      grid.push(row);
    }
    const bottom = b.vertex(0, -1, 0, 0, -1, 0);
    const centre = (j: number, i: number): [number, number, number] => {
      // analytic normal at the face's parametric centre
      const phi = Math.PI / 2 - ((j + 0.5) * Math.PI) / rings;
      const t = (2 * Math.PI * (i + 0.5)) / n;
      return [Math.cos(phi) * cx(t), Math.sin(phi), Math.cos(phi) * cz(t)];
    };
    // t runs from 0 at the south pole to 1 at the north (13.3.7)
    for (let i = 0; i < n; i++) {
      const i1 = (i + 1) % n, s0 = around(i, n), s1 = next(i, n), mid = (s0 + s1) / 2;
      b.texturedFace([top, grid[0]![i]!, grid[0]![i1]!], [mid, 1, s0, 1 - 1 / rings, s1, 1 - 1 / rings], ...centre(0, i));
      for (let j = 0; j + 1 < grid.length; j++) {
        const lo = 1 - (j + 2) / rings, hi = 1 - (j + 1) / rings;
        // (a band's quad is a trapezoid: its coordinates are affine to within the facet's curvature)
        b.texturedFace([grid[j + 1]![i]!, grid[j + 1]![i1]!, grid[j]![i1]!, grid[j]![i]!], [s0, lo, s1, lo, s1, hi, s0, hi], ...centre(j + 1, i), false);
      }
      b.texturedFace([grid[grid.length - 1]![i]!, bottom, grid[grid.length - 1]![i1]!], [s0, 1 / rings, mid, 0, s1, 1 / rings], ...centre(rings - 1, i));
    }
    return b.build({ convex: true });
  });
}

/** A cap at height y facing up (+1) or down (−1): one polygon, or a fan of triangles. */
function cap(b: MeshBuilder, n: number, y: number, facing: 1 | -1, fan: boolean): void {
  const ring: number[] = [], st: number[] = [];
  for (let k = 0; k < n; k++) {
    // counter-clockwise seen from outside: increasing angle on top, decreasing below
    const i = facing > 0 ? k : (n - k) % n;
    const t = (2 * Math.PI * i) / n;
    ring.push(b.vertex(cx(t), y, cz(t), 0, facing, 0));
    // the image's disc (13.3.3): seen from above with −Z up on the top, from below with +Z up on the bottom
    st.push(0.5 + cx(t) / 2, 0.5 - (facing * cz(t)) / 2);
  }
  if (!fan) {
    b.texturedFace(ring, st, 0, facing, 0);
    return;
  }
  const c = b.vertex(0, y, 0, 0, facing, 0);
  for (let k = 0; k < n; k++) {
    const k1 = (k + 1) % n;
    b.texturedFace([c, ring[k]!, ring[k1]!], [0.5, 0.5, st[k * 2]!, st[k * 2 + 1]!, st[k1 * 2]!, st[k1 * 2 + 1]!], 0, facing, 0);
  }
}

export function unitCylinder(d: Detail, parts: Parts): Mesh {
  const n = Math.max(3, d.segments);
  const key = `cylinder:${n}:${d.fan ? 1 : 0}:${+parts.side}${+parts.top}${+parts.bottom}`;
  return cached(key, () => {
    const b = new MeshBuilder();
    if (parts.side) {
      const lo: number[] = [], hi: number[] = [];
      for (let i = 0; i < n; i++) {
        const t = (2 * Math.PI * i) / n;
        lo.push(b.vertex(cx(t), -1, cz(t), cx(t), 0, cz(t)));
        hi.push(b.vertex(cx(t), 1, cz(t), cx(t), 0, cz(t)));
      }
      for (let i = 0; i < n; i++) {
        const i1 = (i + 1) % n, t = (2 * Math.PI * (i + 0.5)) / n, s0 = around(i, n), s1 = next(i, n);
        b.texturedFace([lo[i]!, lo[i1]!, hi[i1]!, hi[i]!], [s0, 0, s1, 0, s1, 1, s0, 1], cx(t), 0, cz(t));
      }
    }
    if (parts.top) cap(b, n, 1, 1, d.fan);
    if (parts.bottom) cap(b, n, -1, -1, d.fan);
    return b.build({ convex: true });
  });
}

export function unitCone(d: Detail, parts: Pick<Parts, 'side' | 'bottom'>): Mesh {
  const n = Math.max(3, d.segments);
  return cached(`cone:${n}:${d.fan ? 1 : 0}:${+parts.side}${+parts.bottom}`, () => {
    const b = new MeshBuilder();
    if (parts.side) {
      // Unit cone: radius 1 at y = −1, apex at y = +1; the side normal at
      // angle t is (2 sin t, 1, 2 cos t) before normalizing (height 2, radius 1).
      const base: number[] = [];
      for (let i = 0; i < n; i++) {
        const t = (2 * Math.PI * i) / n;
        base.push(b.vertex(cx(t), -1, cz(t), 2 * cx(t), 1, 2 * cz(t)));
      }
      for (let i = 0; i < n; i++) {
        const t = (2 * Math.PI * (i + 0.5)) / n;
        // the apex has no normal of its own: each facet's apex takes its mid-angle normal
        const apex = b.vertex(0, 1, 0, 2 * cx(t), 1, 2 * cz(t));
        const s0 = around(i, n), s1 = next(i, n);
        b.texturedFace([apex, base[i]!, base[(i + 1) % n]!], [(s0 + s1) / 2, 1, s0, 0, s1, 0], 2 * cx(t), 1, 2 * cz(t));
      }
    }
    if (parts.bottom) cap(b, n, -1, -1, d.fan);
    return b.build({ convex: true });
  });
}

/**
 * The unit mesh of a primitive node at a level of detail (a Box: `cells`
 * a side); unitScale carries it to the node's size.
 */
export function unitMesh(g: PrimitiveNode, detail: Detail, cells = 1): Mesh {
  switch (g.nodeType) {
    case 'Box': return unitBox(cells);
    case 'Sphere': return unitSphere(detail);
    case 'Cylinder': return unitCylinder(detail, g);
    case 'Cone': return unitCone(detail, { side: g.side, bottom: g.bottom });
  }
}

/** The scale (x, y, z) from a primitive's unit mesh to the node's size, into out. */
export function unitScale(out: Float64Array, g: PrimitiveNode): Float64Array {
  switch (g.nodeType) {
    case 'Box': out[0] = g.size[0] / 2; out[1] = g.size[1] / 2; out[2] = g.size[2] / 2; break;
    case 'Sphere': out[0] = out[1] = out[2] = g.radius; break;
    case 'Cylinder': out[0] = out[2] = g.radius; out[1] = g.height / 2; break;
    case 'Cone': out[0] = out[2] = g.bottomRadius; out[1] = g.height / 2; break;
  }
  return out;
}
