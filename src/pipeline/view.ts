/**
 * Per-frame view setup: the world → view matrix, and a projection that goes
 * straight to homogeneous *pixel* coordinates (X, Y, W) with
 *   screen x = X / W,  screen y = Y / W,  W = depth along the view axis.
 * The focal length in pixels is f = (min(width, height) / 2) / tan(fov / 2),
 * because X3D applies fieldOfView to the smaller side (23.4.6).
 *
 * Clipping happens in this homogeneous space, before the divide, against
 * the near plane W ≥ near and a guard band one viewport wide around the
 * picture: every coordinate written to SVG is then finite and bounded
 * (testing after the divide fails for W < 0, three.js #32111).
 */

import * as mat4 from '../math/mat4.js';
import type { Camera } from '../scene/camera.js';

export class View {
  width = 1;
  height = 1;
  /** Focal length in pixels. */
  focal = 1;
  near = 0.125;
  /** The far plane W ≤ far: NavigationInfo's visibilityLimit, Infinity for none (set by the Renderer). */
  far = Infinity;
  /** Guard band beyond each edge of the picture, in pixels. */
  guard = 1;
  readonly view = mat4.create();
  /** World → (X, Y, ·, W): rows 0, 1 and 3 are used. */
  readonly viewProjection = mat4.create();
  readonly eye = new Float64Array(3);
  readonly forward = new Float64Array(3);
  /**
   * World-space planes (a, b, c, d), unit normal pointing inside, for
   * culling bounding spheres: near, left, right, top, bottom.
   */
  readonly planes = new Float64Array(20);
  private readonly projection = mat4.create();

  /** The sphere (x y z r) lies wholly beyond the far plane: farther along the view than far. */
  sphereBeyond(b: Float64Array): boolean {
    if (this.far === Infinity) return false;
    const f = this.forward, e = this.eye;
    return (b[0]! - e[0]!) * f[0]! + (b[1]! - e[1]!) * f[1]! + (b[2]! - e[2]!) * f[2]! - b[3]! > this.far;
  }

  setup(camera: Camera, width: number, height: number): void {
    this.width = width;
    this.height = height;
    this.guard = Math.max(width, height);
    this.near = camera.near;
    this.focal = Math.min(width, height) / 2 / Math.tan(camera.fieldOfView / 2);
    camera.viewMatrix(this.view);
    this.eye.set(camera.position);
    camera.forward(this.forward);
    const p = this.projection.fill(0);
    // X = f·x − (w/2)·z, Y = −f·y − (h/2)·z, W = −z  (view space looks down −z)
    p[0] = this.focal;
    p[8] = -width / 2;
    p[5] = -this.focal;
    p[9] = -height / 2;
    p[11] = -1;
    mat4.multiply(this.viewProjection, p, this.view);
    this.buildPlanes();
  }

  private buildPlanes(): void {
    // Row r of the matrix read as plane coefficients: (m[r], m[4+r], m[8+r], m[12+r]).
    const m = this.viewProjection;
    const w = this.width, h = this.height;
    this.plane(0, m[3]!, m[7]!, m[11]!, m[15]! - this.near); // W ≥ near
    this.plane(1, m[0]!, m[4]!, m[8]!, m[12]!); // X ≥ 0
    this.plane(2, w * m[3]! - m[0]!, w * m[7]! - m[4]!, w * m[11]! - m[8]!, w * m[15]! - m[12]!); // X ≤ w·W
    this.plane(3, m[1]!, m[5]!, m[9]!, m[13]!); // Y ≥ 0
    this.plane(4, h * m[3]! - m[1]!, h * m[7]! - m[5]!, h * m[11]! - m[9]!, h * m[15]! - m[13]!); // Y ≤ h·W
  }

  private plane(k: number, a: number, b: number, c: number, d: number): void {
    const len = Math.hypot(a, b, c) || 1;
    this.planes[k * 4] = a / len;
    this.planes[k * 4 + 1] = b / len;
    this.planes[k * 4 + 2] = c / len;
    this.planes[k * 4 + 3] = d / len;
  }

  /** True when a world sphere lies wholly outside the view (culled). */
  sphereOutside(x: number, y: number, z: number, r: number): boolean {
    const p = this.planes;
    for (let k = 0; k < 20; k += 4) {
      if (p[k]! * x + p[k + 1]! * y + p[k + 2]! * z + p[k + 3]! < -r) return true;
    }
    return false;
  }
}
