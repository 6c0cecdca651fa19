/**
 * Coarser meshes for the frames drawn while the camera moves (draft levels
 * 1–3, Renderer.setDraft). A mesh read from a file keeps all its faces at
 * any size on screen, so a 100,000-triangle model drags at a few frames a
 * second; while moving it is drawn instead from a simplified copy whose
 * error on screen stays within the draft's tolerance.
 *
 * The simplifier is meshoptimizer's edge-collapse simplifier (quadric error
 * metrics, Garland and Heckbert 1997), which keeps a subset of the
 * vertices and bounds the distance the surface moves: its error is given
 * and reported relative to the mesh's extent. Levels are powers of two of
 * that error, LEVEL_ERROR × 2^k; a frame picks the coarsest level whose
 * error, on screen at the shape's nearest distance, is within the allowed
 * pixels. Each level is made once per mesh, in a task of its own after the
 * frame that asked for it (the simplifier loads then too; a viewer asks for
 * its draft levels after its first picture, Renderer.prepareDrafts); until
 * it is there the nearest finer level made so far is drawn, or the full
 * mesh. The error is the simplifier's own estimate of how far the surface
 * moved (its quadric error), not a measured bound; test/tessellate/
 * simplify.test.ts measures it on a smooth mesh, within 1.5× of it.
 *
 * The simplifier works on positions: a mesh's vertices are split where its
 * normals crease (flat faces each have their own), which it would take for
 * seams it may not collapse across. So vertices are merged by place (and by
 * colour, where the mesh has colours: a colour boundary stays a seam) for
 * the simplifier, and split again by normal in the mesh it gives
 * (meshOfTriangles); the draft frames shade flat, from the faces' planes.
 */

import { MeshBuilder, type Mesh } from '../geometry/mesh.js';
import { loadSimplifier, type Simplifier } from './simplifier.js';

/** Meshes with fewer faces are drawn whole: their draft would save little. */
export const MIN_SIMPLIFIED_FACES = 512;
/** Level k's error, relative to the mesh's extent: LEVEL_ERROR × 2^k. */
const LEVEL_ERROR = 1 / 8192;
const LEVEL_COUNT = 14;
/** A level that keeps more than this share of the faces of the level finer than it is not worth a mesh of its own. */
const WORTH = 0.85;

/** What a level holds: not asked for yet, being made, made (its mesh, or the finer one it would not improve on). */
const NONE = 0, PENDING = 1, MADE = 2;

interface Levels {
  /** The simplifier's input: merged vertices' positions and the faces as triangles of them; each merged vertex's own vertices, members[memberStart[i] .. memberStart[i + 1]). */
  positions: Float32Array | null;
  triangles: Uint32Array | null;
  memberStart: Uint32Array | null;
  members: Uint32Array | null;
  /** The mesh's extent, as the simplifier measures it (its errors are relative to it). */
  scale: number;
  state: Uint8Array;
  meshes: (Mesh | null)[];
  /** Each level's error as the simplifier reported it, relative to `scale`. */
  errors: Float64Array;
}

/** The simplifier, once loaded (shared by every renderer of the page), and the wait for it. */
let simplifier: Simplifier | null = null;
let loading: Promise<Simplifier> | null = null;
/** After a failed load, meshes are drawn whole until this time (ms, Date.now()), and then it is tried again. */
let failedUntil = 0;
const RETRY_MS = 30_000;
const failed = (): boolean => failedUntil > 0 && Date.now() < failedUntil;
const arrivals = new Set<() => void>();

/** Calls `f` whenever a simplified level has been made (a moving view may draw it); returns the call that stops it. */
export function onSimplified(f: () => void): () => void {
  arrivals.add(f);
  return () => arrivals.delete(f);
}

/** The level a frame picks: the coarsest whose error is within `allowed`, relative to the mesh's extent (−1: none is). */
export function levelFor(allowed: number): number {
  if (!(allowed >= LEVEL_ERROR)) return -1;
  return Math.min(LEVEL_COUNT - 1, Math.floor(Math.log2(allowed / LEVEL_ERROR) + 1e-9));
}

export class DraftMeshes {
  private readonly cache = new WeakMap<Mesh, Levels>();
  private readonly queue: { base: Mesh; level: number }[] = [];
  private scheduled = false;
  /** The screen error, in pixels, of the last mesh meshFor() gave out simplified (0 when it gave the full mesh). */
  lastErrorPx = 0;

  /** `made`: called in the task that made a level, with the mesh it simplifies and the level's mesh (to prepare what drawing it needs there, not in a frame). */
  constructor(private readonly made: ((base: Mesh, mesh: Mesh) => void) | null = null) {}

  /**
   * The mesh to draw in place of `base` while moving: `pxPerUnit` is the
   * shape's scale on screen (pixels per unit of its object space, at its
   * nearest point), `allowedPx` the error the draft allows.
   */
  meshFor(base: Mesh, pxPerUnit: number, allowedPx: number): Mesh {
    this.lastErrorPx = 0;
    if (base.faceCount < MIN_SIMPLIFIED_FACES || failed() || !(pxPerUnit > 0) || !Number.isFinite(pxPerUnit)) return base;
    let e = this.cache.get(base);
    if (!e) this.cache.set(base, e = levelsOf(base));
    const want = levelFor(allowedPx / (pxPerUnit * e.scale));
    if (want < 0) return base;
    if (e.state[want] === NONE) this.request(base, e, want);
    for (let k = want; k >= 0; k--) {
      if (e.state[k] !== MADE) continue;
      const m = e.meshes[k];
      if (!m) continue; // it would not save enough over the finer one
      this.lastErrorPx = e.errors[k]! * e.scale * pxPerUnit;
      return m;
    }
    return base;
  }

  /**
   * Asks for the level meshFor() would want with these figures, to be made
   * between frames, without drawing anything: a viewer prepares the levels
   * of its draft frames before the first motion, so that one is quick too.
   */
  prefetch(base: Mesh, pxPerUnit: number, allowedPx: number): void {
    if (base.faceCount < MIN_SIMPLIFIED_FACES || failed() || !(pxPerUnit > 0) || !Number.isFinite(pxPerUnit)) return;
    let e = this.cache.get(base);
    if (!e) this.cache.set(base, e = levelsOf(base));
    const want = levelFor(allowedPx / (pxPerUnit * e.scale));
    if (want >= 0 && e.state[want] === NONE) this.request(base, e, want);
  }

  /**
   * Makes the levels asked for that are not made yet, now (tests, and a
   * caller that would rather wait than draw the full mesh meanwhile).
   */
  async settle(): Promise<void> {
    const s = await ensureSimplifier();
    if (!s) return;
    while (this.queue.length > 0) this.make(s, this.queue.pop()!);
  }

  /** Drops what is still to be made and makes nothing more (the renderer is let go). */
  stop(): void {
    this.stopped = true;
    this.queue.length = 0;
  }

  private stopped = false;

  private request(base: Mesh, e: Levels, level: number): void {
    if (this.stopped) return;
    e.state[level] = PENDING;
    this.queue.push({ base, level });
    if (this.scheduled) return;
    this.scheduled = true;
    // after the frame that asked: one level per task, so a drag goes on between them, the
    // newest first (a slow drag asks for coarser levels as it goes: the latest is the one it needs)
    const next = (): void => {
      const job = this.stopped ? undefined : this.queue.pop();
      if (!job) {
        this.scheduled = false;
        return;
      }
      if (simplifier) {
        try {
          this.make(simplifier, job);
        } catch (e) {
          // this level is not made (drawn from a finer one or whole); the others still are
          console.warn(`x3d-svg: a mesh could not be simplified (${String(e)}); it is drawn whole while the camera moves`);
        } finally {
          setTimeout(next, 0);
        }
        for (const f of arrivals) f();
      } else {
        this.queue.push(job);
        void ensureSimplifier().then((s) => {
          if (s && !this.stopped) {
            setTimeout(next, 0);
            return;
          }
          // not loaded: what was asked for is asked again after the wait (failedUntil)
          for (const j of this.queue.splice(0)) {
            const e = this.cache.get(j.base);
            if (e && e.state[j.level] === PENDING) e.state[j.level] = NONE;
          }
          this.scheduled = false;
        });
      }
    };
    setTimeout(next, 0);
  }

  private make(s: Simplifier, job: { base: Mesh; level: number }): void {
    const e = this.cache.get(job.base);
    if (!e || e.state[job.level] === MADE) return;
    if (!e.positions) prepare(job.base, e);
    const k = job.level;
    const [kept, error] = s.simplify(e.triangles!, e.positions!, 3, 0, LEVEL_ERROR * 2 ** k, ['Prune']);
    // what this level must improve on: the mesh drawn in its place until now, the nearest
    // finer level made with a mesh of its own, else the full mesh
    let finer = job.base.faceCount;
    for (let j = k - 1; j >= 0; j--) {
      const m = e.meshes[j];
      if (e.state[j] === MADE && m) {
        finer = m.faceCount;
        break;
      }
    }
    const faces = kept.length / 3;
    e.state[k] = MADE;
    e.errors[k] = error;
    const m = e.meshes[k] = faces > 0 && faces <= WORTH * finer ? meshOfTriangles(job.base, e, kept) : null;
    if (m && this.made) this.made(job.base, m);
  }
}

async function ensureSimplifier(): Promise<Simplifier | null> {
  if (simplifier) return simplifier;
  if (failed()) return null;
  loading ??= loadSimplifier();
  try {
    simplifier = await loading;
  } catch (e) {
    // drawn whole meanwhile: a draft frame is slower, never wrong
    if (!failed()) {
      failedUntil = Date.now() + RETRY_MS;
      console.warn(`x3d-svg: the mesh simplifier could not be loaded (${String(e)}); meshes are drawn whole while the camera moves`);
    }
    loading = null;
    return null;
  }
  return simplifier;
}

/** The levels' record for a mesh, with its extent (the longest side of its box, as the simplifier's getScale). */
function levelsOf(m: Mesh): Levels {
  const p = m.positions;
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = 0; i < p.length; i += 3) {
    const x = p[i]!, y = p[i + 1]!, z = p[i + 2]!;
    if (x < x0) x0 = x; if (x > x1) x1 = x;
    if (y < y0) y0 = y; if (y > y1) y1 = y;
    if (z < z0) z0 = z; if (z > z1) z1 = z;
  }
  return {
    positions: null, triangles: null, memberStart: null, members: null,
    scale: Math.max(x1 - x0, y1 - y0, z1 - z0, 0),
    state: new Uint8Array(LEVEL_COUNT), meshes: new Array<Mesh | null>(LEVEL_COUNT).fill(null), errors: new Float64Array(LEVEL_COUNT),
  };
}

/** The simplifier's input for `m`: its vertices merged by place (and colour), its faces fanned into triangles. */
function prepare(m: Mesh, e: Levels): void {
  const n = m.vertexCount, colors = m.colors;
  const merged = new Uint32Array(n);
  const first: number[] = [];
  if (!colors) {
    // places are numbered densely from 0 in the order vertices first reach them
    for (let v = 0; v < n; v++) {
      const place = m.places[v]!;
      if (place === first.length) first.push(v);
      merged[v] = place;
    }
  } else {
    const seen = new Map<string, number>();
    for (let v = 0; v < n; v++) {
      const key = `${m.places[v]} ${colors[v * 3]} ${colors[v * 3 + 1]} ${colors[v * 3 + 2]}`;
      let id = seen.get(key);
      if (id === undefined) {
        seen.set(key, id = first.length);
        first.push(v);
      }
      merged[v] = id;
    }
  }
  const positions = new Float32Array(first.length * 3);
  for (let i = 0; i < first.length; i++) {
    const v = first[i]! * 3;
    positions[i * 3] = m.positions[v]!;
    positions[i * 3 + 1] = m.positions[v + 1]!;
    positions[i * 3 + 2] = m.positions[v + 2]!;
  }
  let count = 0;
  for (let f = 0; f < m.faceCount; f++) count += Math.max(0, m.faceStart[f + 1]! - m.faceStart[f]! - 2);
  const triangles = new Uint32Array(count * 3);
  let t = 0;
  for (let f = 0; f < m.faceCount; f++) {
    const s = m.faceStart[f]!, end = m.faceStart[f + 1]!;
    for (let k = s + 1; k + 1 < end; k++) {
      triangles[t++] = merged[m.indices[s]!]!;
      triangles[t++] = merged[m.indices[k]!]!;
      triangles[t++] = merged[m.indices[k + 1]!]!;
    }
  }
  // each merged vertex's own vertices (counting sort by merged id)
  const memberStart = new Uint32Array(first.length + 1), members = new Uint32Array(n);
  for (let v = 0; v < n; v++) memberStart[merged[v]! + 1]!++;
  for (let i = 0; i < first.length; i++) memberStart[i + 1]! += memberStart[i]!;
  const fill = memberStart.slice(0, first.length);
  for (let v = 0; v < n; v++) members[fill[merged[v]!]!++] = v;
  e.positions = positions;
  e.triangles = triangles;
  e.memberStart = memberStart;
  e.members = members;
}

/**
 * A mesh of the triangles the simplifier kept. A merged vertex stands for
 * the base's vertices at its place (one per side of a crease, or per face
 * of a flat-faced mesh); each corner of a kept triangle is the one whose
 * normal is nearest the triangle's own, so faces on one side of a crease
 * share vertices and faces across it do not, as in the base: the crease
 * stays a crease (the drawing styles' outlines follow it), and the draft
 * mesh's normals are the base's.
 */
function meshOfTriangles(base: Mesh, e: Levels, kept: Uint32Array): Mesh {
  const b = new MeshBuilder(), made = new Int32Array(base.vertexCount).fill(-1);
  const p = base.positions, nrm = base.normals, col = base.colors, start = e.memberStart!, members = e.members!;
  const corner = [0, 0, 0];
  for (let t = 0; t < kept.length; t += 3) {
    // the triangle's normal (unnormalised: only its direction is compared)
    const a = members[start[kept[t]!]!]! * 3, bb = members[start[kept[t + 1]!]!]! * 3, c = members[start[kept[t + 2]!]!]! * 3;
    const ux = p[bb]! - p[a]!, uy = p[bb + 1]! - p[a + 1]!, uz = p[bb + 2]! - p[a + 2]!;
    const vx = p[c]! - p[a]!, vy = p[c + 1]! - p[a + 1]!, vz = p[c + 2]! - p[a + 2]!;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (let k = 0; k < 3; k++) {
      const id = kept[t + k]!;
      let best = members[start[id]!]!, score = -Infinity;
      for (let m = start[id]!; m < start[id + 1]!; m++) {
        const w = members[m]! * 3, d = nrm[w]! * nx + nrm[w + 1]! * ny + nrm[w + 2]! * nz;
        if (d > score) { score = d; best = members[m]!; }
      }
      if (made[best]! < 0) {
        const v = best * 3;
        made[best] = col
          ? b.coloredVertex(p[v]!, p[v + 1]!, p[v + 2]!, nrm[v]!, nrm[v + 1]!, nrm[v + 2]!, col[v]!, col[v + 1]!, col[v + 2]!)
          : b.vertex(p[v]!, p[v + 1]!, p[v + 2]!, nrm[v]!, nrm[v + 1]!, nrm[v + 2]!);
      }
      corner[k] = made[best]!;
    }
    b.face(corner);
  }
  return b.build();
}
