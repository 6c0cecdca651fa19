// How far a frame's textured pieces put a floor's texture from where the
// projection does: the floor y = 0 of 100 × 100 m (texture coordinates
// 0 … 1 across it, times `repeat`), seen from `eye` turned by `tilt` about
// X, with a vertical field of view `fov` over the picture's shorter side.
// At each sample pixel the last piece over it (what shows there) maps the
// texture point a ray through the pixel hits on the floor; the miss is in
// pixels. Independent of the renderer's own maths: shared by
// test/texture/mapping.test.ts and bench/textures.mjs.

/** The largest miss over samples every `dx` × `dy` px, and how many samples hit a piece. */
export function floorMiss(frame, w, h, { eye, tilt, fov, repeat, dx = 7.7, dy = 1.3 }) {
  const focal = Math.min(w, h) / 2 / Math.tan(fov / 2), pieces = [];
  for (let i = 0; i < frame.count; i++) if (frame.paint[frame.order[i]] === 3) pieces.push(frame.order[i]);
  const inside = (p, x, y) => {
    const o = frame.start[p], n = frame.start[p + 1] - o;
    let pos = 0, neg = 0;
    for (let k = 0; k < n; k++) {
      const ax = frame.xy[(o + k) * 2], ay = frame.xy[(o + k) * 2 + 1], bx = frame.xy[(o + (k + 1) % n) * 2], by = frame.xy[(o + (k + 1) % n) * 2 + 1];
      const c = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
      if (c > 0) pos++; else if (c < 0) neg++;
    }
    return pos === 0 || neg === 0;
  };
  let worst = 0, samples = 0;
  for (let y = 0.5; y < h; y += dy) {
    for (let x = 0.5; x < w; x += dx) {
      let top = -1;
      for (const p of pieces) if (inside(p, x, y)) top = p;
      if (top < 0) continue;
      // the ray through the pixel, in the camera's frame (x right, y up, −z ahead), turned by the tilt
      const rx = x - w / 2, ry = -(y - h / 2), rz = -focal;
      const wy = ry * Math.cos(tilt) - rz * Math.sin(tilt), wz = ry * Math.sin(tilt) + rz * Math.cos(tilt);
      if (!(wy < 0)) continue;
      const t = -eye[1] / wy, px = eye[0] + rx * t, pz = eye[2] + wz * t;
      // the texture point there: s = (x + 50)/100, t = (50 − z)/100, times the repeat
      const s = ((px + 50) / 100) * repeat, tt = ((50 - pz) / 100) * repeat, m = frame.affine.subarray(top * 6, top * 6 + 6);
      worst = Math.max(worst, Math.hypot(m[0] * s + m[2] * tt + m[4] - x, m[1] * s + m[3] * tt + m[5] - y));
      samples++;
    }
  }
  return { worst, samples, pieces: pieces.length };
}
