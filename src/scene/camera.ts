/**
 * The camera: a rigid pose (world position + orientation quaternion), a
 * vertical-or-horizontal field of view that X3D applies to the smaller side
 * of the viewport (23.4.6), and the near distance avatarSize[0]/2 (23.4.4).
 * X3D cameras look down their local −Z with +Y up.
 */

import * as mat4 from '../math/mat4.js';
import * as quat from '../math/quat.js';
import type { NavigationInfoNode } from '../x3d/graph.js';
import type { ViewpointInstance } from './state.js';

const _v = new Float64Array(6);

export class Camera {
  readonly position = new Float64Array([0, 0, 10]);
  readonly orientation = quat.create();
  readonly centerOfRotation = new Float64Array(3);
  /**
   * Which way is up for walking and flying: the +Y axis of the bound
   * Viewpoint's parent coordinate system (23.4.4), unit length, world space.
   */
  readonly worldUp = new Float64Array([0, 1, 0]);
  fieldOfView = 0.785398;
  near = 0.125;

  /** The spec default camera, or the given Viewpoint's, in world space. */
  static from(viewpoint: ViewpointInstance | null, navigation: NavigationInfoNode | null): Camera {
    const c = new Camera();
    c.setViewpoint(viewpoint);
    const avatar = navigation?.avatarSize[0];
    if (avatar !== undefined && avatar > 0) c.near = avatar / 2;
    return c;
  }

  /** Takes a Viewpoint's pose, mapped through its parent transforms. */
  setViewpoint(viewpoint: ViewpointInstance | null): this {
    if (!viewpoint) {
      this.position.set([0, 0, 10]);
      quat.fromAxisAngle(this.orientation, 0, 0, 1, 0);
      this.centerOfRotation.fill(0);
      this.worldUp.set([0, 1, 0]);
      this.fieldOfView = 0.785398;
      return this;
    }
    const { node, world } = viewpoint;
    const [px, py, pz] = node.position;
    mat4.transformPointInto(this.position, 0, world, px, py, pz);
    const [cx, cy, cz] = node.centerOfRotation;
    mat4.transformPointInto(this.centerOfRotation, 0, world, cx, cy, cz);
    // Map the view's forward and up through the parent transforms, then
    // rebuild a rigid rotation: scale in a Viewpoint's parents must not skew the camera.
    const [ax, ay, az, angle] = node.orientation;
    quat.fromAxisAngle(this.orientation, ax, ay, az, angle);
    quat.rotateInto(_v, 0, this.orientation, 0, 0, -1);
    quat.rotateInto(_v, 3, this.orientation, 0, 1, 0);
    mat4.transformDirectionInto(_v, 0, world, _v[0]!, _v[1]!, _v[2]!);
    mat4.transformDirectionInto(_v, 3, world, _v[3]!, _v[4]!, _v[5]!);
    quat.lookRotation(this.orientation, _v[0]!, _v[1]!, _v[2]!, _v[3]!, _v[4]!, _v[5]!);
    mat4.transformDirectionInto(_v, 0, world, 0, 1, 0);
    const len = Math.hypot(_v[0]!, _v[1]!, _v[2]!);
    if (len > 0) this.worldUp.set([_v[0]! / len, _v[1]! / len, _v[2]! / len]);
    else this.worldUp.set([0, 1, 0]);
    this.fieldOfView = node.fieldOfView;
    return this;
  }

  copyFrom(c: Camera): this {
    this.position.set(c.position);
    this.orientation.set(c.orientation);
    this.centerOfRotation.set(c.centerOfRotation);
    this.worldUp.set(c.worldUp);
    this.fieldOfView = c.fieldOfView;
    this.near = c.near;
    return this;
  }

  clone(): Camera {
    return new Camera().copyFrom(this);
  }

  /** World → view matrix: the inverse of the camera's pose. */
  viewMatrix(out: mat4.Mat4): mat4.Mat4 {
    // inverse of T·R is Rᵀ·T⁻¹
    quat.toMat4(out, this.orientation);
    let t = out[1]!; out[1] = out[4]!; out[4] = t;
    t = out[2]!; out[2] = out[8]!; out[8] = t;
    t = out[6]!; out[6] = out[9]!; out[9] = t;
    const x = this.position[0]!, y = this.position[1]!, z = this.position[2]!;
    out[12] = -(out[0]! * x + out[4]! * y + out[8]! * z);
    out[13] = -(out[1]! * x + out[5]! * y + out[9]! * z);
    out[14] = -(out[2]! * x + out[6]! * y + out[10]! * z);
    return out;
  }

  /** Unit direction the camera looks along, world space, into out[o..o+2]. */
  forward(out: Float64Array, o = 0): Float64Array {
    quat.rotateInto(out, o, this.orientation, 0, 0, -1);
    return out;
  }

  /** Unit up direction, world space. */
  up(out: Float64Array, o = 0): Float64Array {
    quat.rotateInto(out, o, this.orientation, 0, 1, 0);
    return out;
  }

  /** Writes the camera state as 12 numbers (for cheap change detection). */
  snapshot(out: Float64Array): Float64Array {
    out.set(this.position, 0);
    out.set(this.orientation, 3);
    out.set(this.centerOfRotation, 7);
    out[10] = this.fieldOfView;
    out[11] = this.near;
    return out;
  }
}
