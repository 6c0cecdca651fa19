/**
 * Flat polygon-mesh storage: every per-frame loop reads these typed arrays
 * and nothing else. Vertices are shared between faces where position,
 * normal and colour agree (a sphere's grid), and duplicated where the
 * surface creases (a box's corners) or the colour changes. Each face also keeps its plane — for back-face culling —
 * and the surface's own normal at its centre, for flat shading with the
 * primitive's analytic normal instead of the facet's (a mesh read from a
 * file has no analytic surface: there it is the facet's normal).
 */

export interface Mesh {
  readonly vertexCount: number;
  readonly faceCount: number;
  /** x y z per vertex. */
  readonly positions: Float64Array;
  /** Unit normal per vertex (analytic for primitives; given or generated for mesh geometry). */
  readonly normals: Float64Array;
  /** r g b per vertex in [0, 1], or null when the colour comes from the material. */
  readonly colors: Float64Array | null;
  /** Face f uses indices[faceStart[f] .. faceStart[f+1]), counter-clockwise seen from outside. */
  readonly faceStart: Uint32Array;
  readonly indices: Uint32Array;
  /** nx ny nz d per face, unit outward normal with n·p = d on the face. */
  readonly facePlanes: Float64Array;
  /** Unit analytic surface normal at each face's centre. */
  readonly faceNormals: Float64Array;
  /** Centroid of each face's vertices. */
  readonly faceCenters: Float64Array;
  /** Bounding sphere: x y z r. */
  readonly bounds: Float64Array;
  /** Most vertices on any face (sizes the clipper's scratch space). */
  readonly maxFaceVertices: number;
  /**
   * Per face corner (parallel to `indices`): the face across the edge from
   * that corner to the next, or −1 on a boundary. Faces meet where their
   * edges join the same two positions, so a box's faces are neighbours
   * though they share no vertex.
   */
  readonly neighbors: Int32Array;
  /**
   * Per face corner: 1 when the neighbour across the edge uses the very
   * same two vertices (so normals and colours, and a Gouraud colour field,
   * run on across it), 0 at a crease or a boundary.
   */
  readonly sharedEdges: Uint8Array;
  /** Per vertex: a number shared by all vertices at the same position (a box's corner is one place). */
  readonly places: Uint32Array;
  /**
   * Texture frames, 9 numbers per face, or null for a mesh made without
   * texture coordinates: the face's point at texture coordinates (s, t) is
   * O + s·S + t·T, stored as O, S, T (object space). Texture coordinates
   * are affine over a face, so this holds on the whole face and its pieces
   * (clipped, cut by a BSP, subdivided). NaN for a face whose coordinates
   * span no area.
   */
  readonly texFrames: Float64Array | null;
  /**
   * Every vertex lies on or behind every face plane (within a tolerance
   * relative to the mesh size). An open surface can pass this test too.
   */
  readonly convex: boolean;
}

const CONVEX_TOLERANCE = 1e-4;
/** Above this many face × vertex tests, `convex` is reported false without testing. */
const CONVEX_TEST_LIMIT = 4_000_000;

/** Accumulates vertices and faces, then freezes them into a Mesh. */
export class MeshBuilder {
  private readonly pos: number[] = [];
  private readonly nrm: number[] = [];
  private readonly idx: number[] = [];
  private readonly starts: number[] = [0];
  private readonly centreNormals: number[] = [];
  private readonly col: number[] = [];
  /** 9 per face once a face has texture coordinates (see Mesh.texFrames). */
  private frames: number[] | null = null;
  private source: Mesh | null = null;
  private sourceFace = -1;

  vertex(x: number, y: number, z: number, nx: number, ny: number, nz: number): number {
    this.pos.push(x, y, z);
    const len = Math.hypot(nx, ny, nz) || 1;
    this.nrm.push(nx / len, ny / len, nz / len);
    return this.pos.length / 3 - 1;
  }

  /** Adds a vertex with a colour; a mesh has colours on all its vertices or on none. */
  coloredVertex(x: number, y: number, z: number, nx: number, ny: number, nz: number,
    r: number, g: number, b: number): number {
    this.col.push(r, g, b);
    return this.vertex(x, y, z, nx, ny, nz);
  }

  /**
   * Adds a face; `normal` is the surface normal at its centre (analytic).
   * Without one, the face's own plane normal is used.
   */
  face(vertices: readonly number[], nx = NaN, ny = NaN, nz = NaN): void {
    for (const v of vertices) this.idx.push(v);
    this.starts.push(this.idx.length);
    const len = Math.hypot(nx, ny, nz) || 1;
    this.centreNormals.push(nx / len, ny / len, nz / len);
    const src = this.source?.texFrames;
    if (src && !this.frames) this.frames = new Array<number>((this.starts.length - 2) * 9).fill(NaN);
    if (this.frames) for (let k = 0; k < 9; k++) this.frames.push(src ? src[this.sourceFace * 9 + k]! : NaN);
  }

  /** The faces added from now on are pieces of face f of `mesh` (null: of none), and take its texture frame. */
  piecesOf(mesh: Mesh | null, f = -1): void {
    this.source = mesh;
    this.sourceFace = f;
  }

  /**
   * Adds a face with texture coordinates: s t per corner in `st`. A face
   * whose coordinates are not one affine map of its corners (a quad given
   * any four pairs) is added as the fan of triangles 18.2.3 interpolates
   * over, unless `exact` is false.
   */
  texturedFace(vertices: readonly number[], st: ArrayLike<number>, nx = NaN, ny = NaN, nz = NaN, exact = true): void {
    const n = vertices.length;
    if (!this.frames) this.frames = new Array<number>((this.starts.length - 1) * 9).fill(NaN);
    // (`exact` false: a primitive's quad, whose coordinates are within a facet's curvature of affine,
    // stays one face with the frame that fits its corners best)
    const f = exact ? frameOf(this.pos, vertices, st, scratchFrame) : fitFrame(this.pos, vertices, st, scratchFrame);
    if (exact && n > 3 && !(f && affineOver(this.pos, vertices, st, scratchFrame))) {
      for (let k = 1; k + 1 < n; k++) {
        fanCorners[0] = vertices[0]!; fanCorners[1] = vertices[k]!; fanCorners[2] = vertices[k + 1]!;
        fanSt[0] = st[0]!; fanSt[1] = st[1]!; fanSt[2] = st[k * 2]!; fanSt[3] = st[k * 2 + 1]!; fanSt[4] = st[k * 2 + 2]!; fanSt[5] = st[k * 2 + 3]!;
        this.texturedFace(fanCorners, fanSt, nx, ny, nz);
      }
      return;
    }
    this.face(vertices, nx, ny, nz);
    const o = this.frames.length - 9;
    for (let k = 0; k < 9; k++) this.frames[o + k] = f ? scratchFrame[k]! : NaN;
  }

  /**
   * Freezes the mesh. `convex` states what is known (the primitives are
   * convex); left out, it is measured.
   */
  build(options: { convex?: boolean } = {}): Mesh {
    if (this.col.length !== 0 && this.col.length !== this.pos.length) {
      throw new Error('MeshBuilder: colours on some vertices but not on all');
    }
    const positions = Float64Array.from(this.pos);
    const normals = Float64Array.from(this.nrm);
    const faceStart = Uint32Array.from(this.starts);
    const indices = Uint32Array.from(this.idx);
    const faceCount = faceStart.length - 1;
    const facePlanes = new Float64Array(faceCount * 4);
    const faceCenters = new Float64Array(faceCount * 3);
    let maxFaceVertices = 0;
    for (let f = 0; f < faceCount; f++) {
      const s = faceStart[f]!, e = faceStart[f + 1]!;
      maxFaceVertices = Math.max(maxFaceVertices, e - s);
      // Newell's method: a robust normal for any planar polygon
      let nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0;
      for (let k = s; k < e; k++) {
        const a = indices[k]! * 3;
        const b = indices[k + 1 < e ? k + 1 : s]! * 3;
        const ax = positions[a]!, ay = positions[a + 1]!, az = positions[a + 2]!;
        const bx = positions[b]!, by = positions[b + 1]!, bz = positions[b + 2]!;
        nx += (ay - by) * (az + bz);
        ny += (az - bz) * (ax + bx);
        nz += (ax - bx) * (ay + by);
        cx += ax; cy += ay; cz += az;
      }
      const len = Math.hypot(nx, ny, nz) || 1;
      const n = e - s;
      nx /= len; ny /= len; nz /= len;
      cx /= n; cy /= n; cz /= n;
      facePlanes[f * 4] = nx;
      facePlanes[f * 4 + 1] = ny;
      facePlanes[f * 4 + 2] = nz;
      facePlanes[f * 4 + 3] = nx * cx + ny * cy + nz * cz;
      if (Number.isNaN(this.centreNormals[f * 3]!)) {
        this.centreNormals[f * 3] = nx;
        this.centreNormals[f * 3 + 1] = ny;
        this.centreNormals[f * 3 + 2] = nz;
      }
      faceCenters[f * 3] = cx;
      faceCenters[f * 3 + 1] = cy;
      faceCenters[f * 3 + 2] = cz;
    }
    // Bounding sphere about the box centre: tight enough for primitives.
    let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
    for (let i = 0; i < positions.length; i += 3) {
      minX = Math.min(minX, positions[i]!); maxX = Math.max(maxX, positions[i]!);
      minY = Math.min(minY, positions[i + 1]!); maxY = Math.max(maxY, positions[i + 1]!);
      minZ = Math.min(minZ, positions[i + 2]!); maxZ = Math.max(maxZ, positions[i + 2]!);
    }
    const bounds = new Float64Array(4);
    if (positions.length > 0) {
      bounds[0] = (minX + maxX) / 2; bounds[1] = (minY + maxY) / 2; bounds[2] = (minZ + maxZ) / 2;
      let r2 = 0;
      for (let i = 0; i < positions.length; i += 3) {
        const dx = positions[i]! - bounds[0]!, dy = positions[i + 1]! - bounds[1]!, dz = positions[i + 2]! - bounds[2]!;
        r2 = Math.max(r2, dx * dx + dy * dy + dz * dz);
      }
      bounds[3] = Math.sqrt(r2);
    }
    const adjacency = neighborsOf(positions, faceStart, indices);
    const convex = options.convex ?? isConvex(positions, facePlanes, faceCount, bounds[3]!);
    return {
      neighbors: adjacency.neighbors,
      sharedEdges: adjacency.shared,
      places: adjacency.places,
      vertexCount: positions.length / 3,
      faceCount,
      positions,
      normals,
      colors: this.col.length > 0 ? Float64Array.from(this.col) : null,
      faceStart,
      indices,
      facePlanes,
      faceNormals: Float64Array.from(this.centreNormals),
      faceCenters,
      bounds,
      maxFaceVertices,
      convex,
      texFrames: this.frames ? Float64Array.from(this.frames) : null,
    };
  }
}

const scratchFrame = new Float64Array(9);
const fanCorners = [0, 0, 0];
const fanSt = [0, 0, 0, 0, 0, 0];

/**
 * The texture frame (O, S, T: see Mesh.texFrames) of a face from its
 * corners' positions and coordinates, into out: from the fan triangle
 * whose coordinates span the largest area. False when none spans any.
 */
function frameOf(pos: readonly number[], v: readonly number[], st: ArrayLike<number>, out: Float64Array): boolean {
  let best = 0, k = -1;
  for (let j = 1; j + 1 < v.length; j++) {
    const d = Math.abs((st[j * 2]! - st[0]!) * (st[j * 2 + 3]! - st[1]!) - (st[j * 2 + 2]! - st[0]!) * (st[j * 2 + 1]! - st[1]!));
    if (d > best) { best = d; k = j; }
  }
  if (k < 0 || !(best > 1e-14)) return false;
  const s1 = st[k * 2]! - st[0]!, t1 = st[k * 2 + 1]! - st[1]!, s2 = st[k * 2 + 2]! - st[0]!, t2 = st[k * 2 + 3]! - st[1]!;
  const det = s1 * t2 - s2 * t1;
  const a = v[0]! * 3, b = v[k]! * 3, c = v[k + 1]! * 3;
  for (let i = 0; i < 3; i++) {
    const d1 = pos[b + i]! - pos[a + i]!, d2 = pos[c + i]! - pos[a + i]!;
    // [d1 d2] = [S T]·[[s1 s2] [t1 t2]]: S and T from the inverse
    const S = (d1 * t2 - d2 * t1) / det, T = (d2 * s1 - d1 * s2) / det;
    out[3 + i] = S;
    out[6 + i] = T;
    out[i] = pos[a + i]! - st[0]! * S - st[1]! * T;
  }
  return true;
}

/** The frame that puts the corners' coordinates nearest their positions, in least squares (exact for a triangle), into out. */
function fitFrame(pos: readonly number[], v: readonly number[], st: ArrayLike<number>, out: Float64Array): boolean {
  const n = v.length;
  let ms = 0, mt = 0;
  for (let k = 0; k < n; k++) { ms += st[k * 2]!; mt += st[k * 2 + 1]!; }
  ms /= n; mt /= n;
  let ss = 0, sT = 0, tt = 0;
  for (let k = 0; k < n; k++) {
    const ds = st[k * 2]! - ms, dt = st[k * 2 + 1]! - mt;
    ss += ds * ds; sT += ds * dt; tt += dt * dt;
  }
  const det = ss * tt - sT * sT;
  if (!(Math.abs(det) > 1e-14 * (ss * tt + 1e-300))) return false;
  for (let i = 0; i < 3; i++) {
    let m = 0, ps = 0, pt = 0;
    for (let k = 0; k < n; k++) m += pos[v[k]! * 3 + i]!;
    m /= n;
    for (let k = 0; k < n; k++) {
      const p = pos[v[k]! * 3 + i]! - m;
      ps += p * (st[k * 2]! - ms); pt += p * (st[k * 2 + 1]! - mt);
    }
    out[3 + i] = (ps * tt - pt * sT) / det;
    out[6 + i] = (pt * ss - ps * sT) / det;
    out[i] = m - ms * out[3 + i]! - mt * out[6 + i]!;
  }
  return true;
}

/** Whether every corner of the face is where the frame puts its coordinates (to 1e-4 of the face's size). */
function affineOver(pos: readonly number[], v: readonly number[], st: ArrayLike<number>, fr: Float64Array): boolean {
  let size = 0;
  for (let k = 1; k < v.length; k++) {
    size = Math.max(size, Math.hypot(pos[v[k]! * 3]! - pos[v[0]! * 3]!, pos[v[k]! * 3 + 1]! - pos[v[0]! * 3 + 1]!, pos[v[k]! * 3 + 2]! - pos[v[0]! * 3 + 2]!));
  }
  for (let k = 0; k < v.length; k++) {
    const s = st[k * 2]!, t = st[k * 2 + 1]!;
    let d = 0;
    for (let i = 0; i < 3; i++) d += (fr[i]! + s * fr[3 + i]! + t * fr[6 + i]! - pos[v[k]! * 3 + i]!) ** 2;
    if (Math.sqrt(d) > 1e-4 * size) return false;
  }
  return true;
}

const bits = new Float64Array(1);
const words = new Uint32Array(bits.buffer);
/**
 * Mixes a 32-bit hash so that every bit of it reaches the low bits a table
 * keeps (MurmurHash3's finalizer): products alone leave numbers with few
 * significant bits — powers of two — all in one slot.
 */
export function mix32(h: number): number {
  h = Math.imul(h ^ (h >>> 16), 0x85ebca6b);
  h = Math.imul(h ^ (h >>> 13), 0xc2b2ae35);
  return h ^ (h >>> 16);
}

/**
 * Where the hashes of this process start: chosen at random, so no file can
 * be made of numbers that all land in one slot (what they hash to does not
 * change any result, only where a table keeps them).
 */
const SEED = (Math.random() * 0x100000000) | 0;

/** A hash of one number's bits (−0 as 0, so equal numbers hash alike), mixed. */
export function hashOf(x: number): number {
  bits[0] = x + 0;
  return mix32(words[0]! ^ mix32(words[1]! ^ SEED));
}

/** A power of two at least twice n: an open-addressing table's size, kept at most half full. */
export const tableSize = (n: number): number => 2 ** Math.ceil(Math.log2(Math.max(2, 2 * n)));

/**
 * The face across each edge and whether it shares the edge's vertices
 * (Mesh.neighbors, Mesh.sharedEdges); an edge of more than two faces pairs
 * the first two. Positions and edges are found in open-addressing hash
 * tables over typed arrays: linear in the corners, with no object or
 * string per vertex.
 */
export function neighborsOf(
  positions: Float64Array, faceStart: Uint32Array, indices: Uint32Array,
): { neighbors: Int32Array; shared: Uint8Array; places: Uint32Array } {
  // one number per distinct position, so edges are keyed by where they run, not by vertex
  const vertices = positions.length / 3;
  const place = new Uint32Array(vertices);
  const firstAt = new Int32Array(tableSize(vertices)).fill(-1), mask = firstAt.length - 1;
  let places = 0;
  for (let v = 0; v < vertices; v++) {
    const x = positions[v * 3]!, y = positions[v * 3 + 1]!, z = positions[v * 3 + 2]!;
    let h = mix32(hashOf(x) ^ Math.imul(hashOf(y), 0x27d4eb2f) ^ Math.imul(hashOf(z), 0x165667b1)) & mask;
    for (;;) {
      const w = firstAt[h]!;
      if (w < 0) {
        firstAt[h] = v;
        place[v] = places++;
        break;
      }
      if (positions[w * 3] === x && positions[w * 3 + 1] === y && positions[w * 3 + 2] === z) {
        place[v] = place[w]!;
        break;
      }
      h = (h + 1) & mask;
    }
  }
  // edges by their two places: the corner that opened each, until a second face closes it
  const corners = indices.length;
  const edgeP = new Int32Array(tableSize(corners)).fill(-1), edgeQ = new Int32Array(edgeP.length);
  const edgeCorner = new Int32Array(edgeP.length), edgeMask = edgeP.length - 1;
  const out = new Int32Array(corners).fill(-1);
  const shared = new Uint8Array(corners);
  const faceOf = new Uint32Array(corners);
  const faces = faceStart.length - 1;
  for (let f = 0; f < faces; f++) {
    const a = faceStart[f]!, b = faceStart[f + 1]!;
    for (let k = a; k < b; k++) {
      faceOf[k] = f;
      const next = k + 1 < b ? k + 1 : a;
      let p = place[indices[k]!]!, q = place[indices[next]!]!;
      if (p === q) continue;
      if (p > q) { const t = p; p = q; q = t; }
      let h = mix32(Math.imul(p ^ SEED, 0x9e3779b1) ^ q) & edgeMask;
      while (edgeP[h]! >= 0 && (edgeP[h] !== p || edgeQ[h] !== q)) h = (h + 1) & edgeMask;
      if (edgeP[h]! < 0) {
        edgeP[h] = p;
        edgeQ[h] = q;
        edgeCorner[h] = k;
        continue;
      }
      const other = edgeCorner[h]!;
      if (other < 0) continue; // a third face on the edge
      out[k] = faceOf[other]!;
      out[other] = f;
      edgeCorner[h] = -1;
      // the other face runs the edge the other way: its corner is our next vertex
      const g = faceOf[other]!, after = other + 1 < faceStart[g + 1]! ? other + 1 : faceStart[g]!;
      if (indices[other] === indices[next] && indices[after] === indices[k]) shared[k] = shared[other] = 1;
    }
  }
  return { neighbors: out, shared, places: place };
}

/**
 * Every vertex on or behind every face plane, within CONVEX_TOLERANCE of
 * the bounding radius: coordinates rounded in a file leave a convex
 * surface dented by about that much, and a dent of 1e-4 of the radius is a
 * tenth of a pixel on an object 2000 pixels across.
 */
function isConvex(positions: Float64Array, planes: Float64Array, faceCount: number, radius: number): boolean {
  const vertexCount = positions.length / 3;
  if (faceCount * vertexCount > CONVEX_TEST_LIMIT) return false;
  const tol = CONVEX_TOLERANCE * (radius || 1);
  for (let f = 0; f < faceCount; f++) {
    const nx = planes[f * 4]!, ny = planes[f * 4 + 1]!, nz = planes[f * 4 + 2]!, d = planes[f * 4 + 3]!;
    if (nx === 0 && ny === 0 && nz === 0) continue;
    for (let i = 0; i < positions.length; i += 3) {
      if (nx * positions[i]! + ny * positions[i + 1]! + nz * positions[i + 2]! - d > tol) return false;
    }
  }
  return true;
}
