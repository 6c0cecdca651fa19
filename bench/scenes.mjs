// Scenes the benchmarks make on the fly.

/** n spheres of one colour on a square grid in front of the camera (at 16 × 8 polygons each, n = 78 is about 10k). */
export function spheres(n) {
  const side = Math.ceil(Math.sqrt(n));
  let body = '';
  for (let i = 0; i < n; i++) {
    const x = ((i % side) - (side - 1) / 2) * (8 / side), y = (Math.floor(i / side) - (side - 1) / 2) * (8 / side);
    body += `<Transform translation="${x.toFixed(3)} ${y.toFixed(3)} 0"><Shape><Appearance><Material diffuseColor="0.8 0.4 0.3"/></Appearance><Sphere radius="${(3 / side).toFixed(3)}"/></Shape></Transform>`;
  }
  return `<X3D><Scene><Viewpoint position="0 0 12"/>${body}</Scene></X3D>`;
}

/**
 * A lumpy closed mesh of about `triangles` triangles: a sphere whose radius
 * varies by a seeded noise of up to ±15 %, as one IndexedFaceSet (creaseAngle
 * 0: every face its own normal, as a scanned or modelled object has; `smooth`:
 * creaseAngle π, one normal per vertex).
 */
export function lumpy(triangles, smooth = false) {
  const m = Math.max(8, Math.round(Math.sqrt(triangles))), n = Math.max(4, Math.round(triangles / (2 * m)) + 1);
  let seed = 12345;
  const rand = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);
  const points = [];
  points.push('0 2 0');
  for (let i = 1; i < n; i++) {
    const phi = (Math.PI * i) / n;
    for (let j = 0; j < m; j++) {
      const th = (2 * Math.PI * j) / m, r = 2 * (0.85 + 0.3 * rand());
      points.push(`${(r * Math.sin(phi) * Math.cos(th)).toFixed(4)} ${(r * Math.cos(phi)).toFixed(4)} ${(r * Math.sin(phi) * Math.sin(th)).toFixed(4)}`);
    }
  }
  points.push('0 -2 0');
  const at = (i, j) => 1 + (i - 1) * m + (j % m), bottom = 1 + (n - 1) * m;
  const idx = [];
  for (let j = 0; j < m; j++) idx.push(`0 ${at(1, j + 1)} ${at(1, j)} -1`);
  for (let i = 1; i < n - 1; i++) {
    for (let j = 0; j < m; j++) {
      idx.push(`${at(i, j)} ${at(i, j + 1)} ${at(i + 1, j + 1)} -1`, `${at(i, j)} ${at(i + 1, j + 1)} ${at(i + 1, j)} -1`);
    }
  }
  for (let j = 0; j < m; j++) idx.push(`${bottom} ${at(n - 1, j)} ${at(n - 1, j + 1)} -1`);
  return `<X3D><Scene><Viewpoint position="0 0 7"/><Shape><Appearance><Material diffuseColor="0.7 0.6 0.4" specularColor="0.3 0.3 0.3"/></Appearance>`
    + `<IndexedFaceSet solid="true" creaseAngle="${smooth ? 3.14 : 0}" coordIndex="${idx.join(' ')}"><Coordinate point="${points.join(', ')}"/></IndexedFaceSet></Shape></Scene></X3D>`;
}

/**
 * A smooth blob of about `triangles` triangles: a sphere whose radius swells
 * and dents in a few broad lumps (up to ±15 %), as a scanned or modelled
 * object is smooth at the scale of its triangles; one IndexedFaceSet,
 * creaseAngle 0 (flat faces, each its own normal) or, `smooth`, π.
 */
export function blob(triangles, smooth = false) {
  const m = Math.max(8, Math.round(Math.sqrt(triangles))), n = Math.max(4, Math.round(triangles / (2 * m)) + 1);
  const radius = (phi, th) => 2 * (1 + 0.08 * Math.sin(3 * th) * Math.sin(2 * phi) + 0.05 * Math.cos(5 * phi + th) + 0.02 * Math.sin(7 * th - 3 * phi));
  const at3 = (phi, th) => { const r = radius(phi, th); return `${(r * Math.sin(phi) * Math.cos(th)).toFixed(4)} ${(r * Math.cos(phi)).toFixed(4)} ${(r * Math.sin(phi) * Math.sin(th)).toFixed(4)}`; };
  const points = [at3(0, 0)];
  for (let i = 1; i < n; i++) for (let j = 0; j < m; j++) points.push(at3((Math.PI * i) / n, (2 * Math.PI * j) / m));
  points.push(at3(Math.PI, 0));
  const at = (i, j) => 1 + (i - 1) * m + (j % m), bottom = 1 + (n - 1) * m;
  const idx = [];
  for (let j = 0; j < m; j++) idx.push(`0 ${at(1, j + 1)} ${at(1, j)} -1`);
  for (let i = 1; i < n - 1; i++) {
    for (let j = 0; j < m; j++) idx.push(`${at(i, j)} ${at(i, j + 1)} ${at(i + 1, j + 1)} -1`, `${at(i, j)} ${at(i + 1, j + 1)} ${at(i + 1, j)} -1`);
  }
  for (let j = 0; j < m; j++) idx.push(`${bottom} ${at(n - 1, j)} ${at(n - 1, j + 1)} -1`);
  return `<X3D><Scene><Viewpoint position="0 0 7"/><Shape><Appearance><Material diffuseColor="0.7 0.6 0.4" specularColor="0.3 0.3 0.3"/></Appearance>`
    + `<IndexedFaceSet solid="true" creaseAngle="${smooth ? 3.14 : 0}" coordIndex="${idx.join(' ')}"><Coordinate point="${points.join(', ')}"/></IndexedFaceSet></Shape></Scene></X3D>`;
}

/**
 * A CAD-like part of about `triangles` triangles: an L-shaped bracket of
 * three plates with a rib, each face cut into a grid of coplanar triangles
 * of one colour, as CAD exports write flat faces; one IndexedFaceSet,
 * creaseAngle 0.5 (its flat faces flat, its edges sharp).
 */
export function cad(triangles) {
  const plates = [[-2, -1.6, -1, 2, -1.2, 1], [-2, -1.2, -1, -1.6, 1.6, 1], [-1.6, -1.2, -0.15, 2, 0.2, 0.15], [1.2, -1.2, -1, 1.6, 0.8, 1]];
  // faces per plate 6, each cut k × k into two triangles per cell
  const k = Math.max(1, Math.round(Math.sqrt(triangles / (plates.length * 6 * 2))));
  const points = [], idx = [];
  for (const [x0, y0, z0, x1, y1, z1] of plates) {
    // each face as origin + a·U + b·V, wound outwards
    const faces = [
      [[x0, y0, z1], [x1 - x0, 0, 0], [0, y1 - y0, 0]], [[x1, y0, z0], [x0 - x1, 0, 0], [0, y1 - y0, 0]],
      [[x0, y0, z0], [0, 0, z1 - z0], [0, y1 - y0, 0]], [[x1, y0, z1], [0, 0, z0 - z1], [0, y1 - y0, 0]],
      [[x0, y1, z1], [x1 - x0, 0, 0], [0, 0, z0 - z1]], [[x0, y0, z0], [x1 - x0, 0, 0], [0, 0, z1 - z0]],
    ];
    for (const [o, u, v] of faces) {
      const first = points.length;
      for (let j = 0; j <= k; j++) for (let i = 0; i <= k; i++) points.push([0, 1, 2].map((c) => (o[c] + (u[c] * i) / k + (v[c] * j) / k).toFixed(4)).join(' '));
      for (let j = 0; j < k; j++) {
        for (let i = 0; i < k; i++) {
          const a = first + j * (k + 1) + i, b = a + 1, c = a + k + 2, d = a + k + 1;
          idx.push(`${a} ${b} ${c} -1`, `${a} ${c} ${d} -1`);
        }
      }
    }
  }
  return `<X3D><Scene><Viewpoint position="2.5 2 6.5" orientation="-0.6 0.75 0.1 0.55"/><Shape><Appearance><Material diffuseColor="0.55 0.6 0.7" specularColor="0.2 0.2 0.2"/></Appearance>`
    + `<IndexedFaceSet solid="true" creaseAngle="0.5" coordIndex="${idx.join(' ')}"><Coordinate point="${points.join(', ')}"/></IndexedFaceSet></Shape></Scene></X3D>`;
}

function random(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

/**
 * A bumpy sphere of cols × rows quads split into triangles, its points
 * pushed in and out by seeded noise: its points, triangles (coordIndex) and
 * unique edges (coordIndex of two-point polylines), for line benchmarks.
 */
export function bumpy(cols, rows) {
  const rnd = random(7), pts = [], tris = [], edges = new Set();
  for (let r = 0; r <= rows; r++) {
    for (let c = 0; c < cols; c++) {
      const th = (r / rows) * Math.PI, ph = (c / cols) * 2 * Math.PI;
      const k = 2 * (1 + 0.08 * Math.sin(5 * th) * Math.cos(7 * ph) + 0.02 * (rnd() - 0.5));
      pts.push(k * Math.sin(th) * Math.cos(ph), k * Math.cos(th), k * Math.sin(th) * Math.sin(ph));
    }
  }
  const id = (r, c) => r * cols + (c % cols);
  const edge = (a, b) => edges.add(a < b ? `${a} ${b}` : `${b} ${a}`);
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < cols; c++) {
      const a = id(r, c), b = id(r + 1, c), d = id(r + 1, c + 1), e = id(r, c + 1);
      tris.push(a, b, d, -1, a, d, e, -1);
      edge(a, b); edge(b, d); edge(d, a); edge(a, e); edge(d, e);
    }
  }
  return { pts: pts.map((v) => v.toFixed(5)).join(' '), tris: tris.join(' '), edges: [...edges].map((e) => `${e} -1`).join(' '), edgeCount: edges.size };
}

/** n random segments of up to 0.4 in a cube of side 6 about the origin: points and coordIndex. */
export function cloud(n) {
  const rnd = random(11), pts = [], idx = [];
  for (let i = 0; i < n; i++) {
    const x = (rnd() - 0.5) * 6, y = (rnd() - 0.5) * 6, z = (rnd() - 0.5) * 6;
    pts.push(x, y, z, x + (rnd() - 0.5) * 0.4, y + (rnd() - 0.5) * 0.4, z + (rnd() - 0.5) * 0.4);
    idx.push(2 * i, 2 * i + 1, -1);
  }
  return { pts: pts.map((v) => v.toFixed(4)).join(' '), idx: idx.join(' ') };
}
