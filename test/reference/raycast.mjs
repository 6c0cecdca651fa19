// The analytic reference renderer (test and benchmark tooling, not shipped).
//
// It ray-casts the *exact* primitives — true spheres, cylinders, cones and
// boxes, not their tessellations — through the same camera as x3d-svg and
// evaluates the X3D lighting equation (ISO/IEC 19775-1 17.2.2.4) at every
// sample with the exact surface normal, supersampled. It also writes an
// object-ID image (the shape seen at each pixel's centre).
//
// What it takes from x3d-svg's SceneState: each shape's placement (object
// matrix, its inverse and normal matrix), its resolved material and the
// lights in its scope with their world directions — all tested on their own
// against hand-computed values. What it does itself, separately from the
// renderer, so the two can disagree: the geometry (exact surfaces instead of
// tessellations), visibility (nearest hit beyond the near plane, back faces
// of solid shapes skipped), normals and the lighting equation. Transparency
// is not composited: a transparent shape is drawn as if opaque.
//
// Plain JavaScript so that both the TypeScript tests and the Node benchmark
// scripts can use it.

/** Intersections of a ray with a unit primitive: [t, nx, ny, nz] pairs in object space. */
function hits(kind, g, ox, oy, oz, dx, dy, dz, out) {
  out.length = 0;
  if (kind === 'sphere') {
    const a = dx * dx + dy * dy + dz * dz, b = ox * dx + oy * dy + oz * dz, c = ox * ox + oy * oy + oz * oz - 1;
    const disc = b * b - a * c;
    if (disc < 0) return out;
    const s = Math.sqrt(disc);
    for (const t of [(-b - s) / a, (-b + s) / a]) out.push([t, ox + t * dx, oy + t * dy, oz + t * dz]);
    return out;
  }
  if (kind === 'box') {
    let t0 = -Infinity, t1 = Infinity, n0 = -1, n1 = -1;
    const o = [ox, oy, oz], d = [dx, dy, dz];
    for (let k = 0; k < 3; k++) {
      if (Math.abs(d[k]) < 1e-300) {
        if (o[k] < -1 || o[k] > 1) return out;
        continue;
      }
      let a = (-1 - o[k]) / d[k], b = (1 - o[k]) / d[k];
      if (a > b) [a, b] = [b, a];
      if (a > t0) { t0 = a; n0 = k; }
      if (b < t1) { t1 = b; n1 = k; }
    }
    if (t0 > t1) return out;
    const normal = (t, k) => {
      const n = [0, 0, 0];
      n[k] = Math.sign(o[k] + t * d[k]) || 1;
      return n;
    };
    if (n0 >= 0) out.push([t0, ...normal(t0, n0)]);
    if (n1 >= 0) out.push([t1, ...normal(t1, n1)]);
    return out;
  }
  // cylinder and cone: radius r(y) about the y axis, y in [−1, 1], plus caps
  const cone = kind === 'cone';
  const side = g.side, top = !cone && g.top, bottom = g.bottom;
  if (side) {
    let a, b, c;
    if (!cone) {
      a = dx * dx + dz * dz; b = ox * dx + oz * dz; c = ox * ox + oz * oz - 1;
    } else {
      // x² + z² = ((1 − y)/2)²
      const ky = -0.5, k0 = 0.5; // r(y) = k0 + ky·y
      const ro = k0 + ky * oy, rd = ky * dy;
      a = dx * dx + dz * dz - rd * rd; b = ox * dx + oz * dz - ro * rd; c = ox * ox + oz * oz - ro * ro;
    }
    const disc = b * b - a * c;
    if (a !== 0 && disc >= 0) {
      const s = Math.sqrt(disc);
      for (const t of [(-b - s) / a, (-b + s) / a]) {
        const x = ox + t * dx, y = oy + t * dy, z = oz + t * dz;
        if (y < -1 || y > 1) continue;
        // the gradient of x² + z² − r(y)² is the outward normal
        out.push(cone ? [t, 2 * x, (1 - y) / 2, 2 * z] : [t, x, 0, z]);
      }
    }
  }
  for (const [on, y0, ny] of [[top, 1, 1], [bottom, -1, -1]]) {
    if (!on || dy === 0) continue;
    const t = (y0 - oy) / dy, x = ox + t * dx, z = oz + t * dz;
    if (x * x + z * z <= 1) out.push([t, 0, ny, 0]);
  }
  return out;
}

function mulPoint(m, x, y, z) {
  return [m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13], m[2] * x + m[6] * y + m[10] * z + m[14]];
}
function mulDir(m, x, y, z) {
  return [m[0] * x + m[4] * y + m[8] * z, m[1] * x + m[5] * y + m[9] * z, m[2] * x + m[6] * y + m[10] * z];
}
function unit(v) {
  const l = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / l, v[1] / l, v[2] / l];
}

/** The X3D lighting equation for directional lights, written out once more, independently. */
function light(material, lights, n, p, eye) {
  const out = [material.emissive[0], material.emissive[1], material.emissive[2]];
  if (!material.lit) return out;
  const v = unit([eye[0] - p[0], eye[1] - p[1], eye[2] - p[2]]);
  for (const l of lights) {
    if (!l.on) continue;
    const L = unit([-l.direction[0], -l.direction[1], -l.direction[2]]);
    const ndl = Math.max(0, n[0] * L[0] + n[1] * L[1] + n[2] * L[2]);
    const h = unit([L[0] + v[0], L[1] + v[1], L[2] + v[2]]);
    const ndh = Math.max(0, n[0] * h[0] + n[1] * h[1] + n[2] * h[2]);
    const spec = ndh ** (material.shininess * 128);
    for (let c = 0; c < 3; c++) {
      const ambient = l.ambientIntensity * material.diffuse[c] * material.ambientIntensity;
      const diffuse = l.intensity * material.diffuse[c] * ndl;
      const specular = l.intensity * material.specular[c] * spec;
      out[c] += l.color[c] * (ambient + diffuse + specular);
    }
  }
  return out.map((c) => Math.min(1, Math.max(0, c)));
}

/**
 * Renders `state` (a SceneState) as seen by `camera` (a Camera).
 * Returns rgb (0–1, averaged over samples × samples per pixel), id (shape
 * instance at the pixel centre, −1 for background) and coverage (fraction of
 * samples that hit anything).
 */
export function raycast(state, camera, width, height, { samples = 3 } = {}) {
  const f = Math.min(width, height) / 2 / Math.tan(camera.fieldOfView / 2);
  const view = new Float64Array(16);
  camera.viewMatrix(view);
  // camera axes in world space: the rows of the view matrix's rotation
  const right = [view[0], view[4], view[8]], up = [view[1], view[5], view[9]], back = [view[2], view[6], view[10]];
  const eye = [camera.position[0], camera.position[1], camera.position[2]];
  const headlight = state.navigationInfo?.headlight ?? true;
  const forward = [-back[0], -back[1], -back[2]];
  const shapes = state.shapes.filter((s) => s.drawable).map((s) => ({
    s,
    lights: [
      ...(headlight ? [{ on: true, direction: forward, color: [1, 1, 1], intensity: 1, ambientIntensity: 0 }] : []),
      ...s.lights.map((i) => {
        const l = state.lights[i];
        return { on: l.node.on, direction: [...l.direction], color: l.node.color, intensity: l.node.intensity, ambientIntensity: l.node.ambientIntensity };
      }),
    ],
  }));
  const rgb = new Float32Array(width * height * 3);
  const id = new Int32Array(width * height).fill(-1);
  const coverage = new Float32Array(width * height);
  // 1 where every sample of the pixel shows the same object (or all background)
  const pure = new Uint8Array(width * height);
  const list = [];
  const trace = (px, py) => {
    // view-space direction (x, y, −1): the ray parameter t is then the view depth
    const vx = (px - width / 2) / f, vy = -(py - height / 2) / f;
    const d = [right[0] * vx + up[0] * vy - back[0], right[1] * vx + up[1] * vy - back[1], right[2] * vx + up[2] * vy - back[2]];
    let best = Infinity, shade = null, who = -1;
    for (const { s, lights } of shapes) {
      const o = mulPoint(s.inverse, eye[0], eye[1], eye[2]);
      const od = mulDir(s.inverse, d[0], d[1], d[2]);
      for (const [t, nx, ny, nz] of hits(s.kind, s.geometry, o[0], o[1], o[2], od[0], od[1], od[2], list)) {
        if (!(t >= camera.near) || t >= best) continue; // in front of the near plane only
        let n = unit(mulDir(s.normal, nx, ny, nz));
        const facing = n[0] * d[0] + n[1] * d[1] + n[2] * d[2] < 0;
        if (!facing) {
          if (s.geometry.solid) continue; // back faces of solid geometry are not drawn
          n = [-n[0], -n[1], -n[2]];
        }
        best = t;
        who = s.id;
        shade = () => light(s.material, lights, n, [eye[0] + t * d[0], eye[1] + t * d[1], eye[2] + t * d[2]], eye);
      }
    }
    return { who, color: shade ? shade() : null };
  };
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      let r = 0, g = 0, b = 0, hit = 0, first = -2, same = true;
      for (let sy = 0; sy < samples; sy++) {
        for (let sx = 0; sx < samples; sx++) {
          const { who, color } = trace(x + (sx + 0.5) / samples, y + (sy + 0.5) / samples);
          if (first === -2) first = who; else if (who !== first) same = false;
          if (color) { r += color[0]; g += color[1]; b += color[2]; hit++; }
        }
      }
      pure[i] = same ? 1 : 0;
      const n = samples * samples;
      rgb[i * 3] = r / n; rgb[i * 3 + 1] = g / n; rgb[i * 3 + 2] = b / n;
      coverage[i] = hit / n;
      id[i] = trace(x + 0.5, y + 0.5).who;
    }
  }
  return { width, height, rgb, id, coverage, pure };
}
