/**
 * Polygon: a thin view of one face of a Mesh — its vertices, its plane and
 * its surface normal — read straight from the mesh's typed arrays.
 */

import type { Mesh } from './mesh.js';
import { Point3D } from './point.js';

export class Polygon {
  constructor(readonly mesh: Mesh, readonly face: number) {}

  get vertexCount(): number {
    return this.mesh.faceStart[this.face + 1]! - this.mesh.faceStart[this.face]!;
  }

  /** Index into the mesh's vertex arrays of corner i. */
  vertexIndex(i: number): number {
    return this.mesh.indices[this.mesh.faceStart[this.face]! + i]!;
  }

  /** Corner i's position (a live view of the mesh's storage). */
  vertex(i: number): Point3D {
    return new Point3D(this.mesh.positions, this.vertexIndex(i));
  }

  vertices(): Point3D[] {
    const out: Point3D[] = [];
    for (let i = 0; i < this.vertexCount; i++) out.push(this.vertex(i));
    return out;
  }

  /** Unit outward normal of the face's plane. */
  get planeNormal(): [number, number, number] {
    const p = this.mesh.facePlanes, k = this.face * 4;
    return [p[k]!, p[k + 1]!, p[k + 2]!];
  }

  /** Plane offset d with n·p = d on the face. */
  get planeOffset(): number {
    return this.mesh.facePlanes[this.face * 4 + 3]!;
  }

  /** The surface's analytic normal at the face centre (used for flat shading). */
  get normal(): Point3D {
    return new Point3D(this.mesh.faceNormals, this.face);
  }

  get center(): Point3D {
    return new Point3D(this.mesh.faceCenters, this.face);
  }

  /** True when a viewer at `eye` (same space as the mesh) sees the front of the face. */
  facesPoint(eye: readonly [number, number, number]): boolean {
    const [nx, ny, nz] = this.planeNormal;
    return nx * eye[0] + ny * eye[1] + nz * eye[2] - this.planeOffset > 0;
  }
}
