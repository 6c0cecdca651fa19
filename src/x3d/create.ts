/**
 * Building and changing nodes from code, with the same checks a file gets:
 * `createNode('Sphere', { radius: 2 })` fills the other fields with their
 * spec defaults; a value of the wrong type or outside its range throws.
 */

import { outOfRange, parseField, rangeText, tupleSize, type FieldValue } from './fields.js';
import type { X3DNode } from './graph.js';
import { NODE_SPECS, fieldSpec, internalFields } from './nodes.js';

/** Checks a value for a field and returns it in canonical form; throws TypeError when it does not fit. */
export function coerceField(nodeType: string, field: string, value: FieldValue): FieldValue {
  const fs = fieldSpec(nodeType, field);
  if (!fs || fs.type === 'SFNode' || fs.type === 'MFNode') {
    throw new TypeError(`<${nodeType}> has no value field '${field}'`);
  }
  let v: FieldValue;
  if (fs.type === 'MFString' && Array.isArray(value) && value.every((x) => typeof x === 'string')) {
    v = (value as string[]).slice();
  } else if (fs.type === 'SFString' && typeof value === 'string') {
    v = value;
  } else {
    // Everything else goes through the same parser as file input.
    const text = Array.isArray(value) ? value.join(' ') : String(value);
    const r = parseField(fs.type, text);
    if (!r.ok) throw new TypeError(`field '${field}' of <${nodeType}>: ${r.reason}`);
    v = r.value;
  }
  if (fs.range) {
    const bad = outOfRange(v, fs.range, tupleSize(fs.type));
    if (bad !== null) throw new TypeError(`field '${field}' of <${nodeType}>: ${bad} is outside ${rangeText(fs.range)}`);
  }
  return v;
}

/** A new node of a supported type; node fields (children, geometry, …) may be given as nodes. */
export function createNode<T extends X3DNode = X3DNode>(
  nodeType: T['nodeType'], fields: Record<string, unknown> = {},
): T {
  const spec = NODE_SPECS.get(nodeType);
  if (!spec) throw new TypeError(`<${nodeType}> is not a node x3d-svg supports`);
  const n: Record<string, unknown> = { nodeType };
  for (const fs of spec.fields) n[fs.name] = Array.isArray(fs.value) ? fs.value.slice() : fs.value;
  n.line = 0;
  n.column = 0;
  internalFields(n);
  for (const [name, value] of Object.entries(fields)) {
    if (name === 'DEF') { n.DEF = String(value); continue; }
    const fs = fieldSpec(nodeType, name);
    if (fs && (fs.type === 'SFNode' || fs.type === 'MFNode')) {
      n[name] = fs.type === 'MFNode' ? [...(value as X3DNode[])] : value;
    } else {
      n[name] = coerceField(nodeType, name, value as FieldValue);
    }
  }
  return n as unknown as T;
}
