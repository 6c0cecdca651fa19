/**
 * ROUTE statements (ISO/IEC 19775-1 4.4.8.2): each end found among the
 * file's DEF names and its field among the node's events, checked as a
 * file's fields are. An inputOutput field `f` is reached as `f` or
 * `set_f` and sends as `f` or `f_changed` (4.4.2.2); a ROUTE joins two
 * fields of one type only. A ROUTE that fails any of this is a
 * `bad-route` warning naming both ends, and is left out.
 */

import type { FieldType } from './fields.js';
import type { Route, X3DNode } from './graph.js';
import { EVENTS, INITIALIZE_ONLY } from './event-nodes.js';
import { fieldSpec } from './nodes.js';

/** A field a ROUTE may name, as the node knows it: its own name and type. */
export interface EventField {
  readonly field: string;
  readonly type: FieldType;
}

/**
 * The field `name` of a node of type `nodeType` as one end of a ROUTE
 * (`from`: it sends, `to`: it takes), or a reason it cannot be.
 */
export function eventField(nodeType: string, name: string, end: 'from' | 'to'): EventField | string {
  const events = EVENTS.get(nodeType) ?? [];
  const own = events.find((e) => e.name === name);
  if (own) {
    if ((own.direction === 'out') !== (end === 'from')) return `'${name}' of <${nodeType}> ${own.direction === 'out' ? 'only sends events' : 'only takes events'}`;
    return { field: own.name, type: own.type };
  }
  // an inputOutput field, under its own name or with set_ / _changed
  const bare = end === 'to' && name.startsWith('set_') ? name.slice(4) : end === 'from' && name.endsWith('_changed') ? name.slice(0, -8) : name;
  const spec = fieldSpec(nodeType, bare);
  if (!spec) return `<${nodeType}> has no field '${name}'`;
  if (spec.type === 'SFNode' || spec.type === 'MFNode') return `'${bare}' of <${nodeType}> holds nodes, which events do not change here`;
  if (INITIALIZE_ONLY.has(bare)) return `'${bare}' of <${nodeType}> is set only when the node is made (initializeOnly)`;
  return { field: bare, type: spec.type };
}

/** A ROUTE element's four names and where it stands. */
export interface RouteStatement {
  readonly fromNode: string;
  readonly fromField: string;
  readonly toNode: string;
  readonly toField: string;
  readonly line: number;
  readonly column: number;
}

/** The statements' routes among `defs`, and a message for each one left out (with the statement it is about). */
export function resolveRoutes(statements: readonly RouteStatement[], defs: ReadonlyMap<string, X3DNode>): { routes: Route[]; problems: [RouteStatement, string][] } {
  const routes: Route[] = [], problems: [RouteStatement, string][] = [];
  for (const s of statements) {
    const name = `ROUTE ${s.fromNode}.${s.fromField} TO ${s.toNode}.${s.toField}`;
    const from = defs.get(s.fromNode), to = defs.get(s.toNode);
    if (!from || !to) {
      problems.push([s, `${name}: no node is named '${!from ? s.fromNode : s.toNode}' (DEF); the route is ignored`]);
      continue;
    }
    const a = eventField(from.nodeType, s.fromField, 'from'), b = eventField(to.nodeType, s.toField, 'to');
    if (typeof a === 'string' || typeof b === 'string') {
      problems.push([s, `${name}: ${typeof a === 'string' ? a : b}; the route is ignored`]);
      continue;
    }
    if (a.type !== b.type) {
      problems.push([s, `${name}: ${s.fromNode}.${s.fromField} sends ${a.type}, ${s.toNode}.${s.toField} takes ${b.type}; the route is ignored`]);
      continue;
    }
    routes.push({ fromNode: from, fromField: a.field, toNode: to, toField: b.field, line: s.line, column: s.column });
  }
  return { routes, problems };
}
