/**
 * What a SceneState holds per path through the scene graph (scene/state.ts
 * flattens the graph into them): shape, Viewpoint and bounding-box instances.
 */

import type * as mat4 from '../math/mat4.js';
import type { EventNode, AnchorNode, GeometryNode, ShapeNode, ViewpointNode } from '../x3d/graph.js';
import type { ResolvedFill, ResolvedLine, ResolvedMaterial } from './appearance.js';
import type { PrimitiveKind } from './bounds.js';
import type { Gate } from './gates.js';
import type { ResolvedTexture } from './texture.js';

export interface ShapeInstance {
  readonly id: number;
  readonly shape: ShapeNode;
  readonly geometry: GeometryNode;
  readonly kind: PrimitiveKind;
  /** The Transform instance the shape sits in (see SceneState.transformNodes), or −1 for none. */
  readonly parent: number;
  /** World matrix times the primitive's size: maps the unit mesh to world space. */
  readonly object: mat4.Mat4;
  readonly inverse: mat4.Mat4;
  readonly normal: mat4.Mat4;
  /** False for zero scale or zero size: not displayed (10.4.4). */
  drawable: boolean;
  /** World bounding sphere x y z r. */
  readonly bounds: Float64Array;
  /** Largest world radius of the round cross-section (for tessellation detail); 0 for a box. */
  roundRadius: number;
  readonly material: ResolvedMaterial;
  readonly fill: ResolvedFill;
  readonly line: ResolvedLine;
  /** Its texture (scene/texture.ts): image null when untextured. */
  readonly texture: ResolvedTexture;
  /** Indices into SceneState.lights that light this shape. */
  lights: number[];
  /**
   * Mesh geometry: its points in object space (x y z each), whose convex
   * hull holds the mesh — what visibility/support.ts needs of it — and their
   * bounding sphere x y z r; null for a primitive.
   */
  hull: Float64Array | null;
  readonly hullBounds: Float64Array;
  /** Bumped whenever the geometry node's fields may have changed (renderers rebuild their mesh). */
  geometryVersion: number;
  /** Bumped when the shape moved, changed size or geometry, or stopped (or started) being drawn. */
  placementVersion: number;
  /** The grouping nodes on its path that may hide it (see Gate). */
  readonly gates: readonly Gate[];
  /**
   * Under a Billboard: it turns with the viewer, so visibility places it
   * anew each frame instead of building it into the static order.
   */
  readonly moving: boolean;
  /**
   * The innermost grouping node on its path that gives a bounding box
   * (bboxSize not −1 −1 −1), as an index into SceneState.boxes, or −1:
   * what that box leaves out of view, this shape is out of view too.
   */
  readonly box: number;
  /** The innermost Anchor on its path: the shape is a link (scene/links.ts), or null. */
  readonly anchor: AnchorNode | null;
  /** The pointing sensors that sense it: those of the innermost group on its path that has any (20.2.1). */
  readonly sensors: readonly EventNode[];
}

export interface ViewpointInstance {
  readonly node: ViewpointNode;
  /** The Transform instance it sits in, or −1. */
  readonly parent: number;
  /** The Viewpoint's parent coordinate system. */
  readonly world: mat4.Mat4;
  /** In an inlined file: listed after the scene's own, and never bound first. */
  readonly inlined: boolean;
}

/** A grouping node's bounding box, given in the file (10.2.2), for culling what it holds. */
export interface BoxInstance {
  readonly node: { readonly bboxCenter: readonly number[]; readonly bboxSize: readonly number[] };
  /** The Transform instance whose coordinates the box is in, or −1. */
  readonly parent: number;
  /** World bounding sphere of the box: x y z r. */
  readonly sphere: Float64Array;
}
