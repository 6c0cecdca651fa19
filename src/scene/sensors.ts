/**
 * The sensors of a scene as its walk meets them: each with the Transform
 * instance whose coordinates it reports in (where it is first met) and its
 * path's grouping nodes, and the pointing sensors that sense the shapes
 * being walked — those of the innermost group that has any (ISO/IEC
 * 19775-1 20.2.1).
 */

import { POINTING_SENSORS, SENSORS } from '../x3d/event-nodes.js';
import type { ChildNode, EventNode } from '../x3d/graph.js';
import type { Gate } from './gates.js';

export class SensorScopes {
  /** Every sensor met, and where. */
  readonly all = new Map<EventNode, { readonly parent: number; readonly gates: readonly Gate[] }>();
  /** The pointing sensors that sense the shapes being walked. */
  current: readonly EventNode[] = [];

  /** The walk comes to a group's children (in parent's coordinates): returns the scope to go back to after them. */
  enter(nodes: readonly ChildNode[], parent: number, gates: readonly Gate[]): readonly EventNode[] {
    const outer = this.current;
    for (const n of nodes) {
      if (!SENSORS.has(n.nodeType)) continue;
      if (!this.all.has(n as EventNode)) this.all.set(n as EventNode, { parent, gates });
      if (!POINTING_SENSORS.has(n.nodeType)) continue;
      if (this.current === outer) this.current = [];
      (this.current as EventNode[]).push(n as EventNode);
    }
    return outer;
  }
}
