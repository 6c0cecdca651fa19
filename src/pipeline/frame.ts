/**
 * One frame's output: screen-space polygons in flat typed arrays, ready for
 * the visibility stage to order and a writer to turn into SVG. The arrays
 * grow by doubling and are then reused, so a steady stream of frames
 * allocates nothing.
 *
 * A hatched polygon (FillProperties) is its outline a second time, right
 * after the filled one, filled with a pattern of lines. The copy has the
 * same depth, so painter's order, a stable sort, keeps the two together.
 * The frame lists the patterns it uses, each (style, colour) once, for the
 * writers to define.
 */

import { grow } from '../base/buffers.js';
import { Labels } from './labels.js';
import { Outlines } from './outlines.js';
import { Strokes } from './strokes.js';

/**
 * How a polygon of a textured face paints over what is under it (Frame.blend):
 * an image piece is normal (its `blend` marks which run of textured faces it
 * may join: faces/texture.ts); the light over the pieces multiplies; the
 * emissive and specular terms add. The light and added polygons are put in
 * layers of their own (BLEND_LAYER on), which writers composite with the
 * layer's blend mode (layerBlend).
 */
export const BLEND_NORMAL = 0;
export const BLEND_MULTIPLY = 2;
export const BLEND_ADD = 3;
/** Layer numbers from here on are blend layers: even ones multiply, odd ones add. */
export const BLEND_LAYER = 1 << 29;

/** The blend mode a layer is composited with (BLEND_NORMAL for a see-through or masked layer). */
export function layerBlend(layer: number): number {
  return layer < BLEND_LAYER ? BLEND_NORMAL : (layer & 1) === 0 ? BLEND_MULTIPLY : BLEND_ADD;
}

/** A texture image the frame's pieces are filled with (scene/texture.ts's TextureImage). */
export interface FrameTexture {
  readonly id: number;
  /** What the picture references, or null: none (the pieces are not drawn). */
  readonly href: string | null;
  readonly repeatS: boolean;
  readonly repeatT: boolean;
  /** Magnified by its nearest pixel, not smoothed (a PixelTexture's few pixels, as X_ITE draws them). */
  readonly nearest?: boolean;
}

export interface FrameStats {
  /** Shapes in the scene, and those culled whole by the view frustum. */
  shapes: number;
  shapesCulled: number;
  /** Polygons of the shapes that reached the polygon stage (with exact visibility: after splitting, so splits are included). */
  polygonsIn: number;
  culledBackface: number;
  culledFrustum: number;
  /** Polygons of shapes hidden whole behind a nearer one (exact visibility). */
  culledOccluded: number;
  /** Polygons cut by the near plane or the guard band. */
  clipped: number;
  /** Gouraud shading: polygons filled with a gradient, and pieces added (quads drawn as triangles, cuts where one gradient is not close enough). */
  gradients: number;
  shadingPieces: number;
  /** Polygons drawn a second time, hatched over their fill (FillProperties). */
  hatches: number;
  /** Pieces of textured polygons filled with their image (pipeline: faces/texture.ts), and pieces added by cutting them for perspective. */
  texturePieces: number;
  textureCuts: number;
  /** Polygons of the bound Background's sky and ground (first in the draw order, shape −1). */
  backdrop: number;
  drawn: number;
  /** Exact visibility: clusters of intersecting shapes, fragments their BSPs added by splitting, structures rebuilt this frame. */
  clusters: number;
  splits: number;
  /** Clusters too costly to split (over the BSP's work budget), drawn sorted by distance instead. */
  clustersSorted: number;
  rebuilds: number;
  /** Shapes left out because a nearer opaque shape hides them. */
  occluded: number;
  /** Shapes in a Billboard drawn this frame, and those with no exact place among the rest (a cycle through one; visibility/moving.ts). */
  moving: number;
  movingConflicts: number;
  /** Line stage (lines/): segments and dots of the shapes in view, polygon–segment tests, segments drawn over the faces unhidden (past the test budget). */
  segments: number;
  dots: number;
  strokeTests: number;
  strokesUnhidden: number;
  /**
   * Draft frames: the largest error on screen, in pixels, of the meshes
   * chosen simplified for this view (those out of view too), as the
   * simplifier estimates it (0: none was; tessellate/simplify.ts).
   */
  simplifiedPx: number;
  /**
   * Shapes drawn from their unrefined meshes because what their lighting
   * refinement depends on changed since the frame before (shade/refined.ts),
   * or, in a live picture, because the refined mesh's visibility order is
   * being built in a task (Renderer.deferRefinements): the next render() of
   * the same view draws them refined.
   */
  refinementsHeld: number;
  /** Attributes the DOM writer changed (0 for string output). */
  attributesWritten: number;
  /** Elements the DOM writer drew the polygons with, one per batch (pipeline/batch.ts; 0 for string output, which writes one per polygon). */
  elements: number;
  /** Time spent from scene update to draw order, and writing the output, in ms. */
  computeMs: number;
  writeMs: number;
}

export function emptyStats(): FrameStats {
  return {
    shapes: 0, shapesCulled: 0, polygonsIn: 0, culledBackface: 0, culledFrustum: 0, culledOccluded: 0, clipped: 0, gradients: 0, shadingPieces: 0,
    hatches: 0, texturePieces: 0, textureCuts: 0, backdrop: 0, segments: 0, dots: 0, strokeTests: 0, strokesUnhidden: 0, drawn: 0, clusters: 0, splits: 0, clustersSorted: 0, rebuilds: 0, occluded: 0, moving: 0, movingConflicts: 0, simplifiedPx: 0, refinementsHeld: 0, attributesWritten: 0, elements: 0, computeMs: 0, writeMs: 0,
  };
}

export class Frame {
  width = 0;
  height = 0;
  /**
   * The seam overlap the faces were drawn with, in pixels (RenderOptions.seamOverlap;
   * 0 for none): how far a polygon may reach under a neighbour of its surface.
   */
  overlap = 0;
  /** Polygons written this frame. */
  count = 0;
  /** Screen vertices, x y pairs; polygon p owns [start[p], start[p+1]). */
  xy = new Float64Array(1024);
  start = new Uint32Array(257);
  /** 0xRRGGBB per polygon: its fill, or for a gradient its mean colour. */
  color = new Uint32Array(256);
  /** How the polygon is filled: 0 flat, 1 with a gradient (Gouraud shading), 2 with a hatch pattern, 3 with a texture image. */
  paint = new Uint8Array(256);
  /** How the polygon paints over what is under it: BLEND_NORMAL, BLEND_MULTIPLY or BLEND_ADD (see BLEND_LAYER). */
  blend = new Uint8Array(256);
  /** Per image-filled polygon: its image's tile, 2 × its index into `textures` plus 1 for the clamped tile (svg/textures.ts), and the affine map a b c d e f from texture coordinates to the screen (x = a s + c t + e, y = b s + d t + f). */
  texture = new Int32Array(256);
  affine = new Float64Array(6 * 256);
  /** Per image-filled polygon: the box of its texture coordinates, s0 t0 s1 t1 (writers draw only that much of the image: svg/textures.ts). */
  texBox = new Float64Array(4 * 256);
  /** The scene's texture images (set by the renderer each frame). */
  textures: readonly FrameTexture[] = [];
  /** Per pattern-filled polygon: its pattern, an index into patternStyle and patternColor. */
  pattern = new Uint32Array(256);
  /** The hatch patterns of this frame, each once: style 1–6 and line colour 0xRRGGBB. */
  patterns = 0;
  patternStyle = new Uint8Array(8);
  patternColor = new Uint32Array(8);
  /** Per gradient-filled polygon: the gradient vector x1 y1 x2 y2 in pixels, and its end colours. */
  gradient = new Float64Array(1024);
  stops = new Uint32Array(512);
  /**
   * Per gradient-filled polygon: −1 when its gradient is its own, else a key
   * it shares with the other polygons of one patch (shade/patches.ts), whose
   * gradients are the same: they may share a gradient and an element.
   */
  gradientKey = new Int32Array(256);
  private keys = 0;
  /** Fill opacity per polygon. */
  alpha = new Float32Array(256);
  /** View depth of the polygon's centre (larger is farther). */
  depth = new Float64Array(256);
  /** Shape instance and face the polygon came from. */
  shape = new Int32Array(256);
  face = new Int32Array(256);
  /** Draw order after the visibility stage: polygon indices, back to front. */
  order = new Uint32Array(256);
  /**
   * Per polygon: a group number, or −1. Polygons next to each other in the
   * draw order with the same group number do not overlap one another on
   * screen (the faces of a convex body that face one way), so they may be
   * painted in any order among themselves (pipeline/batch.ts).
   */
  group = new Int32Array(256);
  private currentGroup = -1;
  /**
   * Per polygon: a see-through layer number, or −1. Polygons next to each
   * other in the draw order with the same layer are one side of one
   * see-through convex body: writers composite them as one group with their
   * opacity, each painted opaque inside it, so where they overlap (the seam
   * overlap along shared edges) the surface is still blended once.
   */
  layer = new Int32Array(256);
  private currentLayer = -1;
  /**
   * Per polygon of a layer drawn masked: its layer's outline, an index into
   * `outlines` (−1: none). Such a layer's faces reach past its outline, and
   * writers draw the layer as one group masked by the outline (outlines.ts).
   * A layer is masked opaque or see-through.
   */
  mask = new Int32Array(256);
  private currentMask = -1;
  /** The outlines of this frame's masked layers. */
  readonly outlines = new Outlines();
  /**
   * Per polygon p of a group: the polygons of its group it must be painted
   * after, follows[followStart[p] .. followStart[p + 1]) — a neighbour that
   * reaches under it (the seam overlap). Batching keeps these orders and no
   * other within a group (one of the same fill may share its element).
   */
  followStart = new Uint32Array(257);
  follows = new Int32Array(256);
  private followCount = 0;
  private followsClosed = 0;
  /**
   * The opacity the sky and ground (the first stats.backdrop polygons, shape
   * −1) are composited with as one group: a see-through Background's. Its
   * polygons overlap (nested caps), so writers apply this to the group, not
   * to each.
   */
  backdropAlpha = 1;
  /** The lines and dots drawn over the polygons (the line stage's output). */
  strokes = new Strokes();
  /** The strings of the Text drawn this frame, as text for readers (labels.ts). */
  readonly labels = new Labels();
  readonly stats: FrameStats = emptyStats();
  private vertices = 0;

  begin(width: number, height: number): void {
    this.width = width;
    this.height = height;
    this.count = 0;
    this.vertices = 0;
    this.patterns = 0;
    this.keys = 0;
    this.currentGroup = -1;
    this.currentLayer = -1;
    this.currentMask = -1;
    this.outlines.begin();
    this.backdropAlpha = 1;
    this.start[0] = 0;
    this.followStart[0] = 0;
    this.followCount = this.followsClosed = 0;
    const s = this.stats;
    s.shapes = s.shapesCulled = s.polygonsIn = s.culledBackface = s.culledFrustum = s.culledOccluded = s.clipped = 0;
    s.gradients = s.shadingPieces = s.hatches = s.texturePieces = s.textureCuts = s.backdrop = 0;
    s.segments = s.dots = s.strokeTests = s.strokesUnhidden = 0;
    this.strokes.begin();
    this.labels.begin();
    s.drawn = s.attributesWritten = s.elements = 0;
    s.clusters = s.splits = s.clustersSorted = s.rebuilds = s.occluded = s.moving = s.movingConflicts = 0;
    s.computeMs = s.writeMs = 0;
  }

  /** Room for `n` more vertices in the polygon being written. */
  reserve(n: number): void {
    this.xy = grow(this.xy, (this.vertices + n) * 2);
  }

  vertex(x: number, y: number): void {
    const i = this.vertices++ * 2;
    this.xy[i] = x;
    this.xy[i + 1] = y;
  }

  /** Closes the polygon made of the vertices written since the last one. */
  polygon(color: number, alpha: number, depth: number, shape: number, face: number): void {
    const p = this.count;
    if (p + 1 >= this.color.length || p + 2 > this.start.length) {
      const n = p + 2;
      this.start = grow(this.start, n);
      this.color = grow(this.color, n);
      this.paint = grow(this.paint, n);
      this.blend = grow(this.blend, n);
      this.texture = grow(this.texture, n);
      this.affine = grow(this.affine, n * 6);
      this.texBox = grow(this.texBox, n * 4);
      this.pattern = grow(this.pattern, n);
      this.gradient = grow(this.gradient, n * 4);
      this.stops = grow(this.stops, n * 2);
      this.gradientKey = grow(this.gradientKey, n);
      this.alpha = grow(this.alpha, n);
      this.depth = grow(this.depth, n);
      this.shape = grow(this.shape, n);
      this.face = grow(this.face, n);
      this.order = grow(this.order, n);
      this.group = grow(this.group, n);
      this.layer = grow(this.layer, n);
      this.mask = grow(this.mask, n);
      this.followStart = grow(this.followStart, n);
    }
    this.color[p] = color;
    this.paint[p] = 0;
    this.blend[p] = 0;
    this.alpha[p] = alpha;
    this.depth[p] = depth;
    this.shape[p] = shape;
    this.face[p] = face;
    this.group[p] = this.currentGroup;
    this.layer[p] = alpha < 1 || this.currentMask >= 0 ? this.currentLayer : -1;
    this.mask[p] = this.currentMask;
    this.start[p + 1] = this.vertices;
    this.followsClosed = this.followCount;
    this.followStart[p + 1] = this.followCount;
    this.count = p + 1;
  }

  /** Vertices written since the last polygon closed (the one being written). */
  get pending(): number {
    return this.vertices - this.start[this.count]!;
  }

  /** Fills the polygon just closed with texture image k under the affine map (a b c d e f; see `affine`), its coordinates within s0 … s1, t0 … t1. */
  textureLast(k: number, a: number, b: number, c: number, d: number, e: number, f: number, s0: number, t0: number, s1: number, t1: number): void {
    const p = this.count - 1, o = p * 6, m = this.affine, box = this.texBox;
    box[p * 4] = s0; box[p * 4 + 1] = t0; box[p * 4 + 2] = s1; box[p * 4 + 3] = t1;
    this.paint[p] = 3;
    this.texture[p] = k;
    m[o] = a; m[o + 1] = b; m[o + 2] = c; m[o + 3] = d; m[o + 4] = e; m[o + 5] = f;
    this.stats.texturePieces++;
  }

  /** How the polygon just closed paints over what is under it (BLEND_…). */
  blendLast(mode: number): void {
    this.blend[this.count - 1] = mode;
  }

  /** Forgets the polygon just closed (its vertices and its orders). */
  dropLast(): void {
    this.count--;
    this.vertices = this.start[this.count]!;
    this.followCount = this.followsClosed = this.followStart[this.count]!;
  }

  /** Closes a copy of the polygon just closed, flat in colour c. */
  copyLast(c: number): void {
    const p = this.count - 1;
    const a = this.start[p]!, n = this.start[p + 1]! - a;
    this.reserve(n);
    this.xy.copyWithin(this.vertices * 2, a * 2, (a + n) * 2);
    this.vertices += n;
    this.polygon(c, this.alpha[p]!, this.depth[p]!, this.shape[p]!, this.face[p]!);
  }

  /** A key for a gradient polygons of this frame share (see gradientKey). */
  newGradientKey(): number {
    return this.keys++;
  }

  /** The next polygon closed is painted after polygon q (of its group): see `follows`. */
  mustFollow(q: number): void {
    this.follows = grow(this.follows, this.followCount + 1);
    this.follows[this.followCount++] = q;
  }

  /** Forgets the orders asked for since the last polygon closed (its face drew nothing). */
  dropFollows(): void {
    this.followCount = this.followsClosed;
  }

  /** Fills the polygon just closed with the gradient from (x1, y1) in colour c1 to (x2, y2) in c2, shared under `key` (−1: its own). */
  shadeLast(x1: number, y1: number, x2: number, y2: number, c1: number, c2: number, key = -1): void {
    const p = this.count - 1;
    this.paint[p] = 1;
    this.gradientKey[p] = key;
    this.gradient[p * 4] = x1;
    this.gradient[p * 4 + 1] = y1;
    this.gradient[p * 4 + 2] = x2;
    this.gradient[p * 4 + 3] = y2;
    this.stops[p * 2] = c1;
    this.stops[p * 2 + 1] = c2;
  }

  /**
   * The pattern of hatch style 1–6 in colour 0xRRGGBB, added to the frame's
   * list the first time it is asked for. The list holds a few entries and
   * is searched at a shape's first hatched polygon, not at every one.
   */
  patternOf(style: number, color: number): number {
    for (let k = 0; k < this.patterns; k++) {
      if (this.patternStyle[k] === style && this.patternColor[k] === color) return k;
    }
    const k = this.patterns++;
    this.patternStyle = grow(this.patternStyle, k + 1);
    this.patternColor = grow(this.patternColor, k + 1);
    this.patternStyle[k] = style;
    this.patternColor[k] = color;
    return k;
  }

  /** Fills the polygon just closed with pattern k instead of its colour (a polygon hatched but not filled). */
  patternLast(k: number): void {
    const p = this.count - 1;
    this.paint[p] = 2;
    this.pattern[p] = k;
    this.color[p] = this.patternColor[k]!;
  }

  /** Closes a copy of the polygon just closed, filled with pattern k: the hatching over its fill. */
  hatchLast(k: number): void {
    this.copyLast(this.patternColor[k]!);
    this.patternLast(k);
  }

  /**
   * The polygons closed from now until endGroup() form a group: faces of
   * one convex body that all face the eye, or all face away, drawn with
   * nothing reaching under a neighbour.
   */
  beginGroup(): void {
    this.currentGroup = this.count;
  }

  endGroup(): void {
    this.currentGroup = -1;
  }

  /**
   * The see-through polygons closed from now until the next call are layer
   * `id` (−1: none); see `layer`. `masked`: all of them are, see-through or
   * not, and the layer is drawn masked by the hull of the points given to
   * outlinePoint() meanwhile (see `mask`).
   */
  setLayer(id: number, masked = false): void {
    if (this.currentMask >= 0) this.outlines.close();
    this.currentLayer = id;
    this.currentMask = masked && id >= 0 ? this.outlines.openHull() : -1;
  }

  /** Whether the polygons being closed are a masked layer's, whose outline points outlinePoint() takes. */
  get masking(): boolean {
    return this.currentMask >= 0;
  }

  /** A point of the outline of the masked layer being drawn: a corner of one of its faces on the outline, before it moves. */
  outlinePoint(x: number, y: number): void {
    this.outlines.point(x, y);
  }

  /** Drops vertices written since the last polygon (a polygon clipped away). */
  discard(): void {
    this.vertices = this.start[this.count]!;
  }
}
