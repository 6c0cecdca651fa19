/**
 * Gates: the grouping nodes on a path that decide, frame by frame, whether
 * what lies below them is drawn — X3D 4.0's visible on any grouping node,
 * a Switch's whichChoice, an LOD's level (ISO/IEC 19775-1, 10.4.3, 23.4.3).
 * The scene flattens every choice; a shape or light carries its path's
 * gates and is drawn only while all of them are open.
 */

import type { AnchorNode, GroupingNode, InlineNode, LODNode, SwitchNode } from '../x3d/graph.js';

/**
 * A grouping node on the path to a shape or light that can hide it: it is
 * hidden when the node is not `visible` (X3D 4.0) or, for a Switch, when the
 * node's whichChoice is not `choice` (the index of the child the path goes
 * through). Every choice of a Switch is flattened, so a change of
 * whichChoice or visible is a change of which instances are drawn, not a
 * new scene.
 */
export interface Gate {
  readonly node: GroupingNode | InlineNode;
  /** For a Switch or an LOD: the child the path goes through; −1 otherwise. */
  readonly choice: number;
  /** For an LOD: its instance on this path, whose level the viewer's distance sets. */
  readonly lod: LodInstance | null;
}

/** One path to an LOD node (each USE of it chooses its level for itself). */
export interface LodInstance {
  readonly node: LODNode;
  /** The Transform instance it sits in, or −1. */
  readonly parent: number;
  /** The child drawn: chosen from the viewer's distance (chooseLevels), 0 until then. */
  level: number;
}

/** Every gate open: the node visible, and a Switch's or LOD's chosen child the one the path takes. */
export function open(gates: readonly Gate[]): boolean {
  for (const g of gates) {
    if (!g.node.visible) return false;
    if (g.lod) {
      if (g.lod.level !== g.choice) return false;
    } else if (g.choice >= 0 && (g.node as SwitchNode).whichChoice !== g.choice) return false;
  }
  return true;
}

/**
 * The child of an LOD with `children` children drawn at distance d:
 * i where range[i − 1] ≤ d < range[i], the last child for every level past
 * the children there are (too few levels repeat the last), the first when
 * range is empty (the browser's choice, 23.4.3).
 */
export function lodLevel(range: readonly number[], children: number, d: number): number {
  let i = 0;
  while (i < range.length && d >= range[i]!) i++;
  return Math.min(i, Math.max(children - 1, 0));
}

export const NO_GATES: readonly Gate[] = [];

export function innermostAnchor(gates: readonly Gate[]): AnchorNode | null {
  for (let i = gates.length - 1; i >= 0; i--) {
    const n = gates[i]!.node;
    if (n.nodeType === 'Anchor') return n;
  }
  return null;
}
