/**
 * What the face stage works with: one FacePass per renderer, holding the
 * frame being filled and what it is drawn with (view, lights), the shading
 * settings, the shape being drawn, and the scratch buffers reused across
 * shapes and frames. The functions of the stage take the pass instead of a
 * row of positional parameters.
 */

import { room } from '../base/buffers.js';
import * as mat4 from '../math/mat4.js';
import { Clipper } from '../pipeline/clip.js';
import type { Frame } from '../pipeline/frame.js';
import { FACE_CLIP } from '../pipeline/record.js';
import type { View } from '../pipeline/view.js';
import { patternStyle } from '../scene/appearance.js';
import type { ShapeInstance } from '../scene/state.js';
import { packRgb } from '../shade/gouraud.js';
import { FogState } from '../shade/fog.js';
import type { LightSet } from '../shade/lighting.js';
import { Patches } from '../shade/patches.js';
import { Strips, type PieceSink } from '../shade/strips.js';
import { TextureFaces } from './texture.js';

/** Scratch space reused across shapes and frames. */
export class FaceScratch {
  /** Per vertex of the current shape: clip-space X Y W and outcode. */
  clip = new Float64Array(3 * 256);
  codes = new Uint16Array(256);
  /** Per face of the current shape: 1 front-facing, −1 back-facing; its thickness on screen in pixels; stamped when it has an outline edge. */
  side = new Int8Array(256);
  thickness = new Float64Array(256);
  rim = new Uint32Array(256);
  /**
   * Per position of the current shape: the stamp when it was found on an
   * outline, how many outline edges meet there, their screen directions,
   * and the sine of the outline's turn there (1 where it is not two edges).
   */
  pins = new Uint32Array(256);
  ends = new Uint8Array(256);
  directions = new Float64Array(4 * 256);
  bends = new Float64Array(256);
  /** Stamp of the outline positions in `pins` (one per shape drawn whole, one per cluster). */
  pinStamp = 0;
  /** Screen x y of the current shape's vertices (NaN behind the near plane), and the outline positions found. */
  screen = new Float64Array(512);
  pinned = new Int32Array(256);
  /** Per face of the cluster being drawn: the order position of its first fragment (ClusterBsp.faceBase). */
  firstDrawn = new Int32Array(256);
  /** The fragments drawFragments draws, in order, and for each 1 when it faces away from the eye. */
  fragmentIds = new Uint32Array(256);
  fragmentBack = new Uint8Array(256);
  /** Per face slot: the frame index of the face's first polygon, or −1 (drawn whole, this pass). */
  polyOf = new Int32Array(256);
  /** Per vertex of the current shape: colour seen from the front and from the back (r g b each), and when it was computed. */
  vrgb = new Float64Array(6 * 256);
  vstamp = new Uint32Array(2 * 256);
  stamp = 0;
  readonly rgb = new Float64Array(3);
  /** The gradient of the patch being drawn, copied for the sink. */
  readonly patchGradient = new Float64Array(10);
  readonly matrix = mat4.create();
  readonly eye = new Float64Array(3);
  readonly world = new Float64Array(6);
  /** A point on screen, for the seams' measures. */
  readonly onScreen = new Float64Array(2);
  readonly clipper = new Clipper(FACE_CLIP);
  /** The Gouraud pieces and their buffers (pieces[0]: the projected polygon being drawn). */
  readonly strips = new Strips();

  reserve(vertices: number, faceVertices: number): void {
    if (this.codes.length < vertices) {
      this.codes = room(this.codes, vertices);
      const n = this.codes.length;
      this.clip = new Float64Array(3 * n);
      this.vrgb = new Float64Array(6 * n);
      this.vstamp = new Uint32Array(2 * n);
      this.stamp = 1; // nothing is stamped 1 yet: every colour is computed afresh
    }
    this.clipper.reserve(faceVertices);
    // a clipped polygon has up to faceVertices + 5 vertices, and a strip or the rest one more
    this.strips.reserve(faceVertices + 6);
  }

  /** Room for the faces and vertices of a shape or a whole cluster in the per-face and per-position arrays. */
  reserveSurface(faces: number, vertices: number): void {
    // new arrays hold no stamp (0); the stamp goes on counting, for the arrays kept hold the ones it gave
    // (starting it again with one of them new would find old stamps in the other: a vertex pinned to the
    // outline of a shape drawn before)
    if (this.side.length < faces) {
      this.side = room(this.side, faces);
      this.thickness = room(this.thickness, faces);
      this.rim = room(this.rim, faces);
    }
    if (this.pins.length < vertices) {
      this.pins = room(this.pins, vertices);
      this.ends = room(this.ends, vertices);
      this.directions = room(this.directions, 4 * vertices);
      this.bends = room(this.bends, vertices);
    }
    if (++this.pinStamp >= 0xffffffff) {
      this.pins.fill(0);
      this.rim.fill(0);
      this.pinStamp = 1;
    }
  }

  /** Room for `faces` face slots in polyOf. */
  reserveFaces(faces: number): void {
    this.polyOf = room(this.polyOf, faces);
  }

  /** Starts a new vertex-colour cache generation (a new shape or camera). */
  nextStamp(): void {
    if (++this.stamp >= 0xffffffff) {
      this.vstamp.fill(0);
      this.stamp = 1;
    }
  }
}

/** Where the pieces of the face being emitted go (draw.ts), and the face they belong to. */
export interface FaceTarget extends PieceSink {
  /** The frame key of the gradient the pieces share (a patch's), or −1: each its own. */
  key: number;
  alpha: number;
  depth: number;
  shape: number;
  face: number;
}

/** One renderer's face stage: settings, the frame it fills, the shape being drawn, its scratch. */
export class FacePass {
  /**
   * Gouraud shading (else flat); edge overlap in pixels (0: none); whether
   * a shape's faces reach the picture in mesh order (exact visibility —
   * painter's order sorts them, so a crease, where only the face drawn
   * first may reach under the other, gets no overlap).
   */
  gouraud = true;
  overlap = 0.5;
  meshOrder = true;
  /**
   * Whether small convex shapes are drawn masked by their outlines
   * (RenderOptions.outlineMasks; off in draft frames); how far past their
   * polygonal outline their faces then reach, in pixels; whether a round
   * primitive's mask is its true outline (with 'auto' tessellation, whose
   * outline is within the tolerance of it: faces/outline.ts).
   */
  masks = true;
  rimReach = 2;
  trueOutlines = true;
  /** This frame's view and lights, and whether the headlight is on. */
  view!: View;
  lights!: LightSet;
  headlight = true;
  /** This frame's fog (off without a bound Fog). */
  fog = new FogState();
  readonly t = new FaceScratch();
  /** The texturing of the shape being drawn (faces/texture.ts), and the overlay colour of the face being drawn (0: none). */
  readonly tex = new TextureFaces();
  overlayColor = 0;

  /**
   * The shape being drawn: whether its polygons are filled, its hatch style
   * as drawn (0: not hatched) and colour 0xRRGGBB, and its pattern in the
   * frame's list, looked up at its first hatched polygon (−1 until then).
   */
  filled = true;
  hatchStyle = 0;
  hatchColor = 0;
  private hatch = -1;

  /** Set by draw.ts's facePass(). */
  sink!: FaceTarget;
  /** This frame's gradient patches (shade/patches.ts), and the patch of the face being drawn (−1: none). */
  readonly patches = new Patches();
  patch = -1;
  /** A new gradient key of the frame, for a patch. */
  readonly nextKey = (): number => this.frame.newGradientKey();

  constructor(readonly frame: Frame) {}

  /** Largest colour error a gradient may leave, 0–1 (the strips keep it). */
  get tolerance(): number {
    return this.t.strips.tolerance;
  }

  set tolerance(v: number) {
    this.t.strips.tolerance = v;
  }

  /** The frame's view, lights, headlight and fog. */
  begin(view: View, lights: LightSet, headlight: boolean, fog: FogState): void {
    this.view = view;
    this.lights = lights;
    this.headlight = headlight;
    this.fog = fog;
    this.patches.begin();
    this.tex.beginFrame();
  }

  /** The fill settings for shape s. */
  beginFill(s: ShapeInstance): void {
    const fill = s.fill;
    this.filled = fill.filled;
    this.hatchStyle = fill.hatched ? patternStyle(fill) : 0;
    this.hatchColor = packRgb(fill.hatchColor, 0);
    this.hatch = -1;
  }

  /** The current shape's hatch pattern in the frame's list. */
  pattern(): number {
    if (this.hatch < 0) this.hatch = this.frame.patternOf(this.hatchStyle, this.hatchColor);
    return this.hatch;
  }

  /** The polygon just closed again, in the current shape's hatch pattern, when it is hatched. */
  hatchOver(): void {
    if (this.hatchStyle === 0) return;
    this.frame.hatchLast(this.pattern());
    this.frame.stats.hatches++;
  }
}

/** A shape whose polygons are neither filled nor hatched shows nothing, and hides nothing. */
export const shows = (s: ShapeInstance): boolean => s.fill.filled || s.fill.hatched;
