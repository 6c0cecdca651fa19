/**
 * The binding stacks of a scene's Background, Fog and NavigationInfo
 * (ISO/IEC 19775-1 7.2.2): a set_bind TRUE puts a node on top of its
 * type's stack, bound; FALSE takes it off, and what is under it is bound.
 * The first node of each type met in the scene's own file starts bound.
 */

import type { BackgroundNode, FogNode, NavigationInfoNode, X3DNode } from '../x3d/graph.js';

export type Bindable = BackgroundNode | FogNode | NavigationInfoNode;
/** A bindable node and the Transform instance it sits in. */
export interface BoundInstance<N extends Bindable = Bindable> {
  readonly node: N;
  readonly parent: number;
}

export class BindingStacks {
  private readonly known = new Map<X3DNode, BoundInstance>();
  private readonly stacks: Record<Bindable['nodeType'], X3DNode[]> = { Background: [], Fog: [], NavigationInfo: [] };

  /** A bindable node met in the scene. */
  add(node: Bindable, parent: number): void {
    if (!this.known.has(node)) this.known.set(node, { node, parent });
  }

  /**
   * set_bind for `node` (on: TRUE), `current` being its type's bound node
   * before any event: the node bound before and after, and the instance
   * now bound; null for a node the scene does not bind.
   */
  bind(node: X3DNode, on: boolean, current: (type: Bindable['nodeType']) => X3DNode | null):
    { was: X3DNode | null; now: X3DNode | null; bound: BoundInstance | null } | null {
    const entry = this.known.get(node);
    if (!entry) return null;
    const stack = this.stacks[entry.node.nodeType];
    const first = current(entry.node.nodeType);
    if (stack.length === 0 && first) stack.push(first);
    const was = stack[stack.length - 1] ?? null;
    const at = stack.indexOf(node);
    if (at >= 0) stack.splice(at, 1);
    if (on) stack.push(node);
    const now = stack[stack.length - 1] ?? null;
    return { was, now, bound: now ? this.known.get(now)! : null };
  }
}
