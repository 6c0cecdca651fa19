// The z-buffer reference for visibility (test and benchmark tooling, not
// shipped), and the same pixel grid filled from a frame in draw order.
//
// zbufferIds rasterizes every face of every shape from the tessellation the
// renderer chose (renderer.meshOf), through the renderer's projection (its
// View, tested on its own), with its own back-face test, its own clipping
// at the near plane and a depth test per pixel centre on 1/W, which is
// affine in screen space for a planar polygon: an exact answer to "which
// surface is nearest at this sample", with no ordering involved.
//
// frameIds fills the frame's polygons in the order a writer would draw them,
// later over earlier, at the same pixel centres, by SVG's nonzero rule. Both images hold shape
// id + 1 per pixel, 0 for nothing. Plain JavaScript so that tests and the
// benchmark scripts share it.

/** Fills the pixels whose centres lie in the triangle; calls put(i, l0, l1, l2). */
function triangle(width, height, x0, y0, x1, y1, x2, y2, put) {
  const area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
  if (!(Math.abs(area) > 0)) return;
  const minX = Math.max(0, Math.floor(Math.min(x0, x1, x2))), maxX = Math.min(width - 1, Math.ceil(Math.max(x0, x1, x2)));
  const minY = Math.max(0, Math.floor(Math.min(y0, y1, y2))), maxY = Math.min(height - 1, Math.ceil(Math.max(y0, y1, y2)));
  for (let y = minY; y <= maxY; y++) {
    const py = y + 0.5;
    for (let x = minX; x <= maxX; x++) {
      const px = x + 0.5;
      const l0 = ((x1 - px) * (y2 - py) - (y1 - py) * (x2 - px)) / area;
      const l1 = ((x2 - px) * (y0 - py) - (y2 - py) * (x0 - px)) / area;
      const l2 = 1 - l0 - l1;
      if (l0 < 0 || l1 < 0 || l2 < 0) continue;
      put(y * width + x, l0, l1, l2);
    }
  }
}

/** Object IDs of the nearest surface at each pixel centre. */
export function zbufferIds(state, renderer, view, { faces = false } = {}) {
  return zbuffer(state, renderer, view, faces, null).ids;
}

/**
 * As zbufferIds, and `alt`: per pixel, another object whose surface there is
 * as near as the nearest within a relative depth tolerance (0 where there is
 * none). Where two surfaces coincide — z-fighting in a z-buffer — either one
 * is a right answer.
 */
export function zbufferTies(state, renderer, view, tolerance = 1e-6) {
  const { ids, alt } = zbuffer(state, renderer, view, false, null, tolerance);
  return { ids, alt };
}

/**
 * Gouraud shading as a z-buffer draws it: each face a fan of triangles from
 * its first corner, the colours colorOf(shape, mesh, face, corner, back)
 * → [r, g, b] (0–1) interpolated linearly in screen space across each.
 * Returns face ids (as zbufferIds with faces) and r g b per pixel.
 */
export function zbufferGouraud(state, renderer, view, colorOf) {
  return zbuffer(state, renderer, view, true, colorOf);
}

function zbuffer(state, renderer, view, faces, colorOf, tolerance = -1) {
  const { width, height } = view;
  const ids = new Int32Array(width * height);
  // the nearest depth of any other object than the nearest, for ties
  const ties = tolerance >= 0 ? { depth: new Float64Array(width * height), ids: new Int32Array(width * height) } : null;
  const rgb = colorOf ? new Float32Array(width * height * 3) : null;
  const depth = new Float64Array(width * height); // 1/W, larger is nearer; 0 = nothing
  eachClippedFace(state, renderer, view, colorOf, (s, f, poly, cutColors) => {
    const sx = poly.map((p) => p[0] / p[2]), sy = poly.map((p) => p[1] / p[2]), iw = poly.map((p) => 1 / p[2]);
    for (let k = 1; k + 1 < poly.length; k++) {
      triangle(width, height, sx[0], sy[0], sx[k], sy[k], sx[k + 1], sy[k + 1], (i, l0, l1, l2) => {
        const d = l0 * iw[0] + l1 * iw[k] + l2 * iw[k + 1];
        const id = faces ? faceId(s.id, f) : s.id + 1;
        if (ties) {
          if (d > depth[i]) {
            if (ids[i] !== id && ids[i] !== 0) { ties.depth[i] = depth[i]; ties.ids[i] = ids[i]; }
          } else if (id !== ids[i] && d > ties.depth[i]) {
            ties.depth[i] = d;
            ties.ids[i] = id;
          }
        }
        if (d > depth[i]) {
          depth[i] = d;
          ids[i] = faces ? faceId(s.id, f) : s.id + 1;
          if (rgb) for (let ch = 0; ch < 3; ch++) rgb[i * 3 + ch] = l0 * cutColors[0][ch] + l1 * cutColors[k][ch] + l2 * cutColors[k + 1][ch];
        }
      });
    }
  });
  let alt = null;
  if (ties) {
    alt = new Int32Array(width * height);
    for (let i = 0; i < alt.length; i++) {
      if (ties.ids[i] !== 0 && depth[i] - ties.depth[i] <= tolerance * depth[i]) alt[i] = ties.ids[i];
    }
  }
  return { ids, rgb, alt };
}

/** One number per (shape, face), never 0. */
const faceId = (shape, face) => shape * 1048576 + face + 1;

/** The frame's polygons filled in draw order at the same pixel centres. */
export function frameIds(frame, { faces = false } = {}) {
  const { width, height } = frame;
  const ids = new Int32Array(width * height), outlines = new Map();
  for (let i = 0; i < frame.count; i++) {
    const p = frame.order[i], a = frame.start[p], b = frame.start[p + 1];
    const id = faces ? faceId(frame.shape[p], frame.face[p]) : frame.shape[p] + 1;
    // a masked layer's polygon shows within its outline only (pipeline/outlines.ts)
    const m = frame.mask ? frame.mask[p] : -1;
    if (m >= 0) {
      let inside = outlines.get(m);
      if (!inside) {
        const o = frame.outlines;
        inside = new Uint8Array(width * height);
        polygon(width, height, o.xy, o.start[m], o.start[m + 1], (j) => { inside[j] = 1; });
        outlines.set(m, inside);
      }
      polygon(width, height, frame.xy, a, b, (j) => { if (inside[j]) ids[j] = id; });
    } else polygon(width, height, frame.xy, a, b, (j) => { ids[j] = id; });
  }
  return ids;
}

/**
 * Fills the pixels whose centres the polygon of vertices a … b − 1 (x y
 * pairs in xy) covers by SVG's default nonzero rule — polygons with the
 * seam overlap's wedges are not always convex.
 */
function polygon(width, height, xy, a, b, put) {
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
  for (let k = a; k < b; k++) {
    minX = Math.min(minX, xy[k * 2]); maxX = Math.max(maxX, xy[k * 2]);
    minY = Math.min(minY, xy[k * 2 + 1]); maxY = Math.max(maxY, xy[k * 2 + 1]);
  }
  const x0 = Math.max(0, Math.floor(minX)), x1 = Math.min(width - 1, Math.ceil(maxX));
  const y0 = Math.max(0, Math.floor(minY)), y1 = Math.min(height - 1, Math.ceil(maxY));
  for (let y = y0; y <= y1; y++) {
    const py = y + 0.5;
    for (let x = x0; x <= x1; x++) {
      const px = x + 0.5;
      let winding = 0;
      for (let k = a; k < b; k++) {
        const j = k + 1 < b ? k + 1 : a;
        const ax = xy[k * 2], ay = xy[k * 2 + 1], bx = xy[j * 2], by = xy[j * 2 + 1];
        const side = (bx - ax) * (py - ay) - (px - ax) * (by - ay);
        if (ay <= py) { if (by > py && side > 0) winding++; } else if (by <= py && side < 0) winding--;
      }
      if (winding !== 0) put(y * width + x);
    }
  }
}

/**
 * Pixels where the two images show different objects, over pixels either
 * covers (with `alt` from zbufferTies, showing the tied object is right too); `interior` counts those of them with no other object (nor
 * background) in the reference's 3 × 3 neighbourhood — differences that are
 * not at an edge.
 * @param {Int32Array | null} [alt]
 */
export function idDifference(reference, drawn, width, height, alt = null) {
  let covered = 0, wrong = 0, interior = 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x, r = reference[i];
      if (r === 0 && drawn[i] === 0) continue;
      covered++;
      if (r === drawn[i] || (alt && alt[i] !== 0 && alt[i] === drawn[i])) continue;
      wrong++;
      let edge = false;
      for (let dy = -1; dy <= 1 && !edge; dy++) {
        for (let dx = -1; dx <= 1 && !edge; dx++) {
          const u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= width || v >= height) { edge = true; continue; }
          if (reference[v * width + u] !== r) edge = true;
        }
      }
      if (!edge) interior++;
    }
  }
  return { covered, wrong, interior };
}

/**
 * The faces a z-buffer would draw (as zbufferIds: the renderer's meshes,
 * its own back-face test and near-plane cut), as screen triangles with 1/W
 * at each corner: x0 y0 iw0 x1 y1 iw1 x2 y2 iw2 each.
 */
export function screenTriangles(state, renderer, view) {
  const out = [];
  eachClippedFace(state, renderer, view, null, (s, f, poly) => {
    for (let k = 1; k + 1 < poly.length; k++) out.push([poly[0], poly[k], poly[k + 1]].flatMap((q) => [q[0] / q[2], q[1] / q[2], 1 / q[2]]));
  });
  return out;
}

/**
 * Each face a z-buffer draws: the renderer's meshes through its projection
 * to X Y W, back faces of solid shapes left out, cut at the near plane;
 * calls each(shape, face, poly, colors, facing) with the cut polygon (and
 * its corners' colorOf colours, when given).
 */
function eachClippedFace(state, renderer, view, colorOf, each) {
  const m = view.viewProjection;
  for (const s of state.shapes) {
    const mesh = renderer.meshOf(s.id);
    if (!s.drawable || !mesh) continue;
    const o = s.object, inv = s.inverse, e = view.eye;
    // the eye in object space, for the back-face test on the mesh's own planes
    const ex = inv[0] * e[0] + inv[4] * e[1] + inv[8] * e[2] + inv[12];
    const ey = inv[1] * e[0] + inv[5] * e[1] + inv[9] * e[2] + inv[13];
    const ez = inv[2] * e[0] + inv[6] * e[1] + inv[10] * e[2] + inv[14];
    for (let f = 0; f < mesh.faceCount; f++) {
      const pl = mesh.facePlanes;
      const facing = pl[f * 4] * ex + pl[f * 4 + 1] * ey + pl[f * 4 + 2] * ez - pl[f * 4 + 3] > 0;
      if (!facing && s.geometry.solid) continue;
      const poly = [], colors = [];
      for (let k = mesh.faceStart[f]; k < mesh.faceStart[f + 1]; k++) {
        if (colorOf) colors.push(colorOf(s, mesh, f, k - mesh.faceStart[f], !facing));
        const v = mesh.indices[k] * 3;
        const x = mesh.positions[v], y = mesh.positions[v + 1], z = mesh.positions[v + 2];
        const wx = o[0] * x + o[4] * y + o[8] * z + o[12];
        const wy = o[1] * x + o[5] * y + o[9] * z + o[13];
        const wz = o[2] * x + o[6] * y + o[10] * z + o[14];
        poly.push([m[0] * wx + m[4] * wy + m[8] * wz + m[12], m[1] * wx + m[5] * wy + m[9] * wz + m[13], m[3] * wx + m[7] * wy + m[11] * wz + m[15]]);
      }
      // W ≥ near, the only plane that matters for depth; the pixel grid does the rest
      const cut = [], cutColors = [];
      for (let i = 0; i < poly.length; i++) {
        const j = (i + poly.length - 1) % poly.length, p = poly[j], c = poly[i];
        const dp = p[2] - view.near, dc = c[2] - view.near;
        if ((dp >= 0) !== (dc >= 0)) {
          const t = dp / (dp - dc);
          cut.push([p[0] + t * (c[0] - p[0]), p[1] + t * (c[1] - p[1]), p[2] + t * (c[2] - p[2])]);
          if (colorOf) cutColors.push(colors[j].map((v, ch) => v + t * (colors[i][ch] - v)));
        }
        if (dc >= 0) { cut.push(c); if (colorOf) cutColors.push(colors[i]); }
      }
      if (cut.length >= 3) each(s, f, cut, cutColors);
    }
  }
}

/**
 * 1/W of the nearest face at screen point (x, y), by testing every triangle
 * (0: none), and whether the point lies within `edge` px of a triangle's
 * side (where a sample is ambiguous).
 */
export function nearestAt(triangles, x, y, edge = 1e-3) {
  let best = 0, nearEdge = false;
  for (const t of triangles) {
    const [x0, y0, w0, x1, y1, w1, x2, y2, w2] = t;
    const area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    if (!(Math.abs(area) > 0)) continue;
    const l0 = ((x1 - x) * (y2 - y) - (y1 - y) * (x2 - x)) / area;
    const l1 = ((x2 - x) * (y0 - y) - (y2 - y) * (x0 - x)) / area;
    const l2 = 1 - l0 - l1;
    // distance to each side in px: barycentric × twice the area over the side's length
    const d = [l0 * Math.abs(area) / Math.hypot(x2 - x1, y2 - y1), l1 * Math.abs(area) / Math.hypot(x0 - x2, y0 - y2), l2 * Math.abs(area) / Math.hypot(x1 - x0, y1 - y0)];
    if (d.some((v) => Math.abs(v) < edge)) nearEdge = true;
    if (l0 < 0 || l1 < 0 || l2 < 0) continue;
    best = Math.max(best, l0 * w0 + l1 * w1 + l2 * w2);
  }
  return { iw: best, nearEdge };
}
