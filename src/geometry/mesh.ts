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
    };
  }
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
