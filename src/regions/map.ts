/**
 * The planar map: the picture divided into the visible parts of the
 * scene's faces, each screen point in exactly one region (Winkenbach and
 * Salesin 1994, §3: the visible surfaces projected and kept as a 2D
 * subdivision, so strokes can be clipped to what shows and outlines drawn
 * from adjacency).
 *
 * Built from a frame already in exact visibility order, walked front to
 * back: a polygon's visible part is the polygon less the nearer polygons
 * that overlap it, found through a grid of their bounding boxes. The front
 * faces of one convex mesh never overlap each other, so a convex shape's own
 * polygons are not subtracted from each other — most polygons of a scene of
 * primitives meet no clipping at all. The set operations run on integer
 * coordinates (Clipper2, 256 units per pixel), so they are exact up to the
 * rounding of new crossing points and never fail on touching or collinear
 * edges, where floating-point clippers are fragile.
 */

import { area, areaPaths, difference, intersect, union, type Path64, type Paths64 } from './clip.js';
import type { Frame } from '../pipeline/frame.js';

/** Fixed-point units per pixel. */
export const SCALE = 256;
const GRID_PX = 32;

export interface Region {
  /** Shape instance and mesh face the region shows. */
  readonly shape: number;
  readonly face: number;
  /** The face's flat fill 0xRRGGBB and opacity. */
  readonly color: number;
  readonly alpha: number;
  /** Darkness of the fill, 0 (white) to 1 (black): one minus its luma (ITU-R BT.709 weights on the sRGB values). */
  readonly tone: number;
  /** Boundary rings in fixed point (SCALE per pixel); outer rings have positive area, holes negative. */
  readonly rings: Paths64;
  /** Area in px². */
  readonly area: number;
  /** True when all of the face shows: nothing in front of any of it, and none of it beyond the picture's edges. */
  readonly whole: boolean;
  /** Bounding box in px: min x, min y, max x, max y. */
  readonly box: Float64Array;
  /** Position of the face's nearest piece in the frame's draw order (larger is nearer). */
  readonly rank: number;
  /**
   * A see-through surface (transparency, or FillProperties filled FALSE):
   * it hides nothing, so it is not part of the map's partition but lies
   * over it, its visible part being what no nearer opaque surface hides.
   */
  readonly overlay: boolean;
}

/** Boundary.other for a piece that lies on the picture's edge (not an edge of anything drawn). */
export const PICTURE_EDGE = -2;

/** Boundary pieces of the map: each a segment of one region's boundary with what lies across it. */
export interface Boundary {
  readonly count: number;
  /** x1 y1 x2 y2 in px per piece, the region on its left going from 1 to 2 (inside is to the left of a positive ring). */
  readonly segments: Float64Array;
  /** Per piece: the region it bounds, and the region across it (−1: nothing, the background; PICTURE_EDGE: the picture ends there). */
  readonly region: Int32Array;
  readonly other: Int32Array;
  /** Per piece: unit normal pointing out of `region`, x y. */
  readonly outward: Float64Array;
}

export interface MapOptions {
  /** Per shape id: true when the shape's drawn faces never overlap each other (a convex mesh drawn one-sided). */
  convex: (shape: number) => boolean;
  /** Per shape id: false to leave the shape out of the map altogether. */
  include?: (shape: number) => boolean;
  /**
   * Per shape id: true when the shape is filled, so the frame's hatch
   * copies of its polygons (FillProperties, paint 2) are left out — the map
   * is of surfaces. An unfilled shape's hatch polygons are its surface.
   */
  filled?: (shape: number) => boolean;
}

export class RegionMap {
  /** The partition: opaque regions, back to front, no two overlapping. */
  readonly regions: Region[] = [];
  /** See-through regions over the partition, back to front (they may overlap it and each other). */
  readonly overlays: Region[] = [];
  /** Sum of the regions' areas, and the area the frame's polygons cover (their union), px². */
  coveredArea = 0;
  /** Clipper operations the build needed (polygons that met a nearer overlapping one). */
  clipped = 0;
  private grid: number[][] = [];
  private cols = 0;
  private rows = 0;

  constructor(readonly width: number, readonly height: number) {}

  static build(frame: Frame, options: MapOptions): RegionMap {
    const map = new RegionMap(frame.width, frame.height);
    map.fill(frame, options);
    return map;
  }

  private fill(frame: Frame, options: MapOptions): void {
    const w = this.width, h = this.height;
    const cols = Math.max(1, Math.ceil(w / GRID_PX)), rows = Math.max(1, Math.ceil(h / GRID_PX));
    const cells: number[][] = Array.from({ length: cols * rows }, () => []);
    const paths: Path64[] = [];
    const boxes: number[] = [];
    const owner: number[] = [];
    const pieces = new Map<number, { shape: number; face: number; color: number; alpha: number; rank: number; parts: Paths64; whole: boolean; overlay: boolean }>();
    const rect = { left: 0, top: 0, right: w * SCALE, bottom: h * SCALE };
    const picture: Path64 = [{ x: 0, y: 0 }, { x: rect.right, y: 0 }, { x: rect.right, y: rect.bottom }, { x: 0, y: rect.bottom }];
    const { xy, start, order } = frame;
    const mark = new Int32Array(0 + frame.count);
    let stamp = 0;
    for (let k = frame.count - 1; k >= 0; k--) {
      const p = order[k]!, shape = frame.shape[p]!;
      if (options.include && !options.include(shape)) continue;
      const filled = options.filled?.(shape) ?? true;
      if (frame.paint[p] === 2 && filled) continue;
      // a textured face is its image's pieces, in its mean colour times the light (faces/texture.ts): the light and
      // added terms drawn over them in the shaded style are not regions of their own
      if (frame.blend[p] !== 0 && frame.paint[p] !== 3) continue;
      const opaque = filled && frame.alpha[p]! >= 1;
      let path: Path64 = [];
      let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
      for (let v = start[p]!; v < start[p + 1]!; v++) {
        const x = Math.round(xy[v * 2]! * SCALE), y = Math.round(xy[v * 2 + 1]! * SCALE);
        path.push({ x, y });
        if (x < minX) minX = x;
        if (x > maxX) maxX = x;
        if (y < minY) minY = y;
        if (y > maxY) maxY = y;
      }
      if (path.length < 3 || maxX <= 0 || maxY <= 0 || minX >= rect.right || minY >= rect.bottom) continue;
      let cutByEdge = false;
      if (minX < 0 || minY < 0 || maxX > rect.right || maxY > rect.bottom) {
        cutByEdge = true;
        // a general intersection: Clipper2's rectangle clipper can drop a corner of the picture
        const cut = intersect([path], [picture]);
        if (cut.length === 0) continue;
        path = cut.reduce((a, b) => (Math.abs(area(b)) > Math.abs(area(a)) ? b : a));
        minX = Math.max(minX, 0); minY = Math.max(minY, 0);
        maxX = Math.min(maxX, rect.right); maxY = Math.min(maxY, rect.bottom);
      }
      const signed = area(path);
      if (Math.abs(signed) < 1) continue;
      // outer rings positive, as the set operations write them
      if (signed < 0) path.reverse();
      // nearer polygons whose boxes overlap this one's
      const c0 = Math.max(0, Math.floor(minX / SCALE / GRID_PX)), c1 = Math.min(cols - 1, Math.floor(maxX / SCALE / GRID_PX));
      const r0 = Math.max(0, Math.floor(minY / SCALE / GRID_PX)), r1 = Math.min(rows - 1, Math.floor(maxY / SCALE / GRID_PX));
      const skipOwn = options.convex(shape);
      stamp++;
      let clips: Paths64 | null = null;
      for (let r = r0; r <= r1; r++) {
        for (let c = c0; c <= c1; c++) {
          for (const q of cells[r * cols + c]!) {
            if (mark[q] === stamp) continue;
            mark[q] = stamp;
            if (skipOwn && owner[q] === shape) continue;
            const b = q * 4;
            if (boxes[b]! >= maxX || boxes[b + 2]! <= minX || boxes[b + 1]! >= maxY || boxes[b + 3]! <= minY) continue;
            (clips ??= []).push(paths[q]!);
          }
        }
      }
      let visible: Paths64;
      if (clips) {
        this.clipped++;
        visible = difference([path], clips);
      } else {
        visible = [path];
      }
      if (opaque) {
        // this polygon now hides what is behind it
        const q = paths.length;
        paths.push(path);
        boxes.push(minX, minY, maxX, maxY);
        owner.push(shape);
        for (let r = r0; r <= r1; r++) for (let c = c0; c <= c1; c++) cells[r * cols + c]!.push(q);
      }

      const key = shape * 0x100000 + frame.face[p]!;
      let entry = pieces.get(key);
      if (!entry) {
        entry = { shape, face: frame.face[p]!, color: frame.color[p]!, alpha: frame.alpha[p]!, rank: k, parts: [], whole: true, overlay: !opaque };
        pieces.set(key, entry);
      }
      if (clips || cutByEdge) entry.whole = false;
      for (const v of visible) entry.parts.push(v);
    }
    for (const e of pieces.values()) {
      let rings = e.parts;
      if (rings.length > 1) rings = union(rings);
      const size = areaPaths(rings) / (SCALE * SCALE);
      if (!(size > 1e-6) || rings.length === 0) continue;
      const box = new Float64Array([Infinity, Infinity, -Infinity, -Infinity]);
      for (const ring of rings) {
        for (const pt of ring) {
          const x = pt.x / SCALE, y = pt.y / SCALE;
          if (x < box[0]!) box[0] = x;
          if (y < box[1]!) box[1] = y;
          if (x > box[2]!) box[2] = x;
          if (y > box[3]!) box[3] = y;
        }
      }
      const region: Region = {
        shape: e.shape, face: e.face, color: e.color, alpha: e.alpha, tone: toneOf(e.color), rings, area: size,
        whole: e.whole && e.parts.length === 1, box, rank: e.rank, overlay: e.overlay,
      };
      if (e.overlay) this.overlays.push(region);
      else {
        this.regions.push(region);
        this.coveredArea += size;
      }
    }
    // back to front, as the frame drew them
    this.regions.sort((a, b) => a.rank - b.rank);
    this.overlays.sort((a, b) => a.rank - b.rank);
    this.index(cols, rows);
  }

  /** Buckets the regions by box for locate(). */
  private index(cols: number, rows: number): void {
    this.cols = cols;
    this.rows = rows;
    this.grid = Array.from({ length: cols * rows }, () => []);
    this.regions.forEach((rg, i) => {
      const b = rg.box;
      const c0 = Math.max(0, Math.floor(b[0]! / GRID_PX)), c1 = Math.min(cols - 1, Math.floor(b[2]! / GRID_PX));
      const r0 = Math.max(0, Math.floor(b[1]! / GRID_PX)), r1 = Math.min(rows - 1, Math.floor(b[3]! / GRID_PX));
      for (let r = r0; r <= r1; r++) for (let c = c0; c <= c1; c++) this.grid[r * cols + c]!.push(i);
    });
  }

  /** The region holding the point (x, y) in px, or −1 for none. */
  locate(x: number, y: number): number {
    if (!(x >= 0 && y >= 0 && x < this.width && y < this.height)) return -1;
    const c = Math.min(this.cols - 1, Math.floor(x / GRID_PX)), r = Math.min(this.rows - 1, Math.floor(y / GRID_PX));
    const X = x * SCALE, Y = y * SCALE;
    for (const i of this.grid[r * this.cols + c]!) {
      const rg = this.regions[i]!, b = rg.box;
      if (x < b[0]! || x > b[2]! || y < b[1]! || y > b[3]!) continue;
      if (insideRings(rg.rings, X, Y)) return i;
    }
    return -1;
  }

  /**
   * The map's boundary, cut into pieces no longer than `pieceLength` px,
   * each with the region across it. Where two regions share an edge, the
   * set operations gave both the same two corners (in opposite directions),
   * so the edge is matched exactly; elsewhere — a region's edge running
   * along several of another's — the region across is found by looking a
   * little way (`probe` px) outside the piece's midpoint.
   */
  boundary(pieceLength = 6, probe = 0.6): Boundary {
    const seg: number[] = [], reg: number[] = [], oth: number[] = [], out: number[] = [];
    const W = this.width * SCALE, H = this.height * SCALE;
    const edges = new Map<string, number>();
    this.regions.forEach((rg, i) => {
      for (const ring of rg.rings) {
        for (let a = 0; a < ring.length; a++) {
          const p = ring[a]!, q = ring[(a + 1) % ring.length]!;
          edges.set(`${p.x},${p.y},${q.x},${q.y}`, i);
        }
      }
    });
    this.regions.forEach((rg, i) => {
      for (const ring of rg.rings) {
        for (let a = 0; a < ring.length; a++) {
          const p = ring[a]!, q = ring[(a + 1) % ring.length]!;
          const x1 = p.x / SCALE, y1 = p.y / SCALE, x2 = q.x / SCALE, y2 = q.y / SCALE;
          const len = Math.hypot(x2 - x1, y2 - y1);
          if (len < 1e-9) continue;
          // the region lies left of travel, on outer rings and holes alike: out is to the right
          const nx = (y2 - y1) / len, ny = -(x2 - x1) / len;
          const onEdge = (p.x === q.x && (p.x === 0 || p.x === W)) || (p.y === q.y && (p.y === 0 || p.y === H));
          const shared = onEdge ? PICTURE_EDGE : edges.get(`${q.x},${q.y},${p.x},${p.y}`);
          const n = Math.max(1, Math.ceil(len / pieceLength));
          for (let s = 0; s < n; s++) {
            const ax = x1 + (x2 - x1) * s / n, ay = y1 + (y2 - y1) * s / n;
            const bx = x1 + (x2 - x1) * (s + 1) / n, by = y1 + (y2 - y1) * (s + 1) / n;
            seg.push(ax, ay, bx, by);
            reg.push(i);
            oth.push(shared ?? this.locate((ax + bx) / 2 + nx * probe, (ay + by) / 2 + ny * probe));
            out.push(nx, ny);
          }
        }
      }
    });
    return {
      count: reg.length, segments: Float64Array.from(seg), region: Int32Array.from(reg), other: Int32Array.from(oth),
      outward: Float64Array.from(out),
    };
  }
}

/** Even-odd point test over a region's rings (its rings never cross). */
export function insideRings(rings: Paths64, x: number, y: number): boolean {
  let inside = false;
  for (const ring of rings) {
    for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
      const a = ring[i]!, b = ring[j]!;
      if ((a.y > y) !== (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
  }
  return inside;
}

/** Darkness of an sRGB colour, 0 white – 1 black. */
export function toneOf(rgb: number): number {
  const r = (rgb >>> 16) & 255, g = (rgb >>> 8) & 255, b = rgb & 255;
  return 1 - (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255;
}
