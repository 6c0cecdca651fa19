/**
 * The shapes a scene's events may move: under a Transform or Switch a
 * ROUTE reaches, or of a geometry it changes. While the animation runs
 * they are placed into the static visibility order each frame, as a
 * Billboard's shapes are, so that order is not built again when they move;
 * the renderer may give them back to the static order when placing them
 * costs more (SceneState.startAnimation and settleAnimated).
 */

import type { ShapeInstance } from './instances.js';

export class AnimatedShapes {
  private readonly shapes: ShapeInstance[] = [];

  add(s: ShapeInstance): void {
    this.shapes.push(s);
  }

  /** Marks them moving (placed each frame) or not (not those in a Billboard, which always are); whether any changed. */
  place(moving: boolean): boolean {
    let any = false;
    for (const s of this.shapes) {
      if (s.moving === moving || s.gates.some((g) => g.node.nodeType === 'Billboard')) continue;
      (s as { moving: boolean }).moving = moving;
      any = true;
    }
    return any;
  }
}
