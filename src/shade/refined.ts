/**
 * Each shape's mesh refined for its lighting (tessellate/refine.ts), kept
 * until something the refinement depends on changes: the base mesh, the
 * shape's matrix, its material, the scene lights on it and its size on
 * screen in powers of two. For a shape without a highlight that is all,
 * so a refined mesh holds while the viewer moves round it. A highlight's
 * place depends on the eye, so a shape with one (of up to FOLLOW_FACES
 * faces) is refined for the lighting seen from the eye, headlight and
 * highlights too, again whenever the eye moves: a broad highlight that
 * saturates has an edge that vertex colours draw as a star or a blotch
 * unless vertices follow it. While the eye moves frame after frame the
 * base mesh is drawn (a Viewer's draft frames are not refined anyway), and
 * the view it comes to rest at is refined, once. Gouraud shading only:
 * flat faces have one colour each anyway.
 */

import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import type { View } from '../pipeline/view.js';
import { refineMesh } from '../tessellate/refine.js';
import { DIRECTIONAL, type LightSet } from './lighting.js';
import { LightingProbe, type ProbedShape } from './probe.js';

/** Pieces are split no shorter than this on screen, in pixels (at the shape's nearest point, in powers of two); for a highlight, no shorter than MIN_TURN_PX. */
const MIN_EDGE_PX = 2, MIN_TURN_PX = 16;
/** Colour error left where refinement stops, in 1/255. */
const TOLERANCE = 2;
/** Passes of subdivision at most (each halves the edges it splits). */
const LEVELS = 6;
/** A refined mesh has at most this many times the base mesh's faces, and at least this many faces allowed. */
const GROWTH = 8, LEAST_FACES = 4096;
/**
 * A shape with a highlight is refined for the eye when its mesh has at most
 * FOLLOW_FACES faces (its refinement is made again at every view), and
 * while the shapes so refined in one frame have had FOLLOW_BUDGET faces in
 * all: past that, the rest are refined as from nowhere in particular.
 */
export const FOLLOW_FACES = 16384, FOLLOW_BUDGET = 65536;

export interface RefinedShape extends ProbedShape {
  readonly id: number;
  readonly bounds: Float64Array;
}

interface Entry {
  base: Mesh;
  mesh: Mesh;
  key: Float64Array;
  /** What the key was at the last call, and its length, and that call's frame: a key that differs from the frame before's is still changing. */
  seen: Float64Array;
  seenLength: number;
  seenFrame: number;
}

export class Refinements {
  private readonly entries: (Entry | undefined)[] = [];
  private readonly probe = new LightingProbe();
  private key = new Float64Array(64);
  /** Faces refined for the eye this frame (see FOLLOW_BUDGET); frames begun. */
  private followed = 0;
  private frame = 0;
  /** Shapes drawn from their base mesh this frame because what their refinement depends on changed since the frame before. */
  held = 0;

  /**
   * A new frame, refined or not (a draft frame is not): its budget for
   * refining for the eye is whole again, and a shape last seen before the
   * frame before is not changing, whatever changed meanwhile.
   */
  beginFrame(): void {
    this.followed = 0;
    this.held = 0;
    this.deferred.length = 0;
    this.frame++;
  }

  /** Shapes (by id) whose refinement meshFor was asked to make later: drawn from their base mesh this frame, and held. */
  readonly deferred: number[] = [];

  /**
   * The mesh to draw shape s with this frame: `base`, refined when its
   * lighting needs it (and `base` itself when not). A shape that moves (in
   * a Billboard), or whose refinement's inputs changed since the frame
   * before (an animation, a light being moved), is drawn from `base` until
   * they hold still for a frame: nothing is refined frame after frame
   * (`held` counts them). The first frame after others that did not ask
   * (draft frames) is refined — now, or with `later` in the caller's task
   * after the frame (the shape is then in `deferred`, and held).
   */
  meshFor(
    s: RefinedShape & { readonly id: number; readonly moving: boolean }, base: Mesh, solid: boolean, curved: boolean, view: View, lights: LightSet,
    budget: number, headlight: boolean, later = false,
  ): Mesh {
    // `budget`: the most faces the refined mesh may have (what the frame's maxPolygons leaves); no room, no work
    if (base.faceCount === 0 || s.moving || budget <= base.faceCount) return base;
    // a highlight is followed on a mesh whose faces are large on screen: the mean face of a closed surface
    // holding the shape's bounding sphere, 2πr² over half the faces, against MIN_TURN_PX a side, twice over
    const r = (view.focal * s.bounds[3]!) / Math.max(view.near, Math.hypot(s.bounds[0]! - view.eye[0]!, s.bounds[1]! - view.eye[1]!, s.bounds[2]! - view.eye[2]!));
    const coarse = curved && (4 * Math.PI * r * r) / Math.max(1, base.faceCount) >= (2 * MIN_TURN_PX) ** 2;
    // most shapes need none: that is asked before anything else is worked out
    const probe = this.probe.set(s, lights, !solid);
    const follow = probe.highlights && base.faceCount <= FOLLOW_FACES && this.followed + base.faceCount <= FOLLOW_BUDGET;
    if (!follow && !probe.needed(coarse)) {
      this.entries[s.id] = undefined;
      return base;
    }
    // the key: what does not depend on the eye (n entries), then for a highlight followed the eye and the headlight
    const n = this.keyOf(s, view, lights, coarse), key = this.key;
    let all = n;
    if (follow) {
      for (let c = 0; c < 3; c++) key[all++] = view.eye[c]!;
      key[all++] = headlight ? 1 : 0;
    }
    const old = this.entries[s.id];
    if (old && old.base === base && same(old.key, key, all)) {
      old.seenFrame = this.frame;
      return old.mesh;
    }
    // still changing since the frame before (an animation, a light moved, the eye of a highlight followed while
    // the camera moves at full quality): remember where it is now, draw the base mesh; the renderer counts it
    // (held), and the frame after, if nothing changes meanwhile, is refined
    if (old && old.base === base && old.seenFrame === this.frame - 1 && !same(old.seen, key, all, old.seenLength)) {
      if (old.seen.length < all) old.seen = new Float64Array(all * 2);
      old.seen.set(key.subarray(0, all));
      old.seenLength = all;
      old.seenFrame = this.frame;
      this.held++;
      return base;
    }
    if (later) {
      this.deferred.push(s.id);
      this.held++;
      return base;
    }
    probe.prepare(2 ** key[0]!);
    if (follow) {
      probe.follow(view.eye, headlight);
      this.followed += base.faceCount;
    }
    const mesh = refineMesh(base, probe, {
      tolerance: TOLERANCE / 255, minEdge: MIN_EDGE_PX, maxTurn: coarse ? probe.maxTurn : Math.PI, minTurnEdge: MIN_TURN_PX, levels: LEVELS,
      maxFaces: Math.min(budget, Math.max(LEAST_FACES, base.faceCount * GROWTH)),
    });
    this.entries[s.id] = { base, mesh, key: key.slice(0, all), seen: key.slice(0, all), seenLength: all, seenFrame: this.frame };
    return mesh;
  }

  /** What the refinement of s depends on, into this.key; returns its length. */
  private keyOf(s: RefinedShape, view: View, lights: LightSet, coarse: boolean): number {
    const m = s.material, o = s.object;
    const need = 1 + 16 + 12 + s.lights.length * 20 + 4; // and the eye and headlight meshFor may add
    if (this.key.length < need) this.key = new Float64Array(need * 2);
    const k = this.key;
    let i = 0;
    // the shape's size on screen at its nearest point: pixels per object unit, rounded to a power of two
    const distance = Math.max(Math.hypot(s.bounds[0]! - view.eye[0]!, s.bounds[1]! - view.eye[1]!, s.bounds[2]! - view.eye[2]!) - s.bounds[3]!, view.near);
    k[i++] = Math.round(Math.log2(Math.max(1e-9, (view.focal * mat4.maxScale(o)) / distance)));
    for (let j = 0; j < 16; j++) k[i++] = o[j]!;
    for (let j = 0; j < 3; j++) { k[i++] = m.diffuse[j]!; k[i++] = m.specular[j]!; k[i++] = m.emissive[j]!; }
    k[i++] = m.shininess; k[i++] = m.ambientIntensity; k[i++] = coarse ? 1 : 0;
    for (const j of s.lights) {
      const l = j + 1;
      k[i++] = lights.type[l]!; k[i++] = lights.on[l]!; k[i++] = lights.intensity[l]!; k[i++] = lights.ambient[l]!;
      for (let c = 0; c < 3; c++) k[i++] = lights.color[l * 3 + c]!;
      if (lights.type[l] === DIRECTIONAL) {
        for (let c = 0; c < 3; c++) k[i++] = lights.toLight[l * 3 + c]!;
      } else {
        for (let c = 0; c < 3; c++) { k[i++] = lights.location[l * 3 + c]!; k[i++] = lights.direction[l * 3 + c]!; k[i++] = lights.attenuation[l * 3 + c]!; }
        k[i++] = lights.radius[l]!; k[i++] = lights.beamWidth[l]!; k[i++] = lights.cutOffAngle[l]!;
      }
    }
    return i;
  }
}

function same(a: Float64Array, b: Float64Array, n: number, length = a.length): boolean {
  if (length !== n) return false;
  for (let i = 0; i < n; i++) if (a[i] !== b[i]) return false;
  return true;
}
