/**
 * X3D written inline in an HTML page, as X3DOM pages do, read back into
 * X3D XML text. The HTML parser lowercases every name (`<Transform
 * DEF="a" diffuseColor=…>` arrives as `<transform def="a" diffusecolor=…>`)
 * and ignores `/>` on elements it does not know, so `<Box/><Sphere/>` comes
 * out as a Sphere inside the Box. Both are undone here: names get their
 * X3D spelling back from the node table, and the children of a node that
 * cannot have any (a geometry primitive, a Material, a Viewpoint …) are
 * moved out to follow it, as the author meant.
 */

import { NODE_SPECS, OTHER_X3D_NODES, STATEMENTS, fieldNameIgnoringCase } from '../x3d/nodes.js';
import { X3D4_NODES } from '../x3d/x3d4-nodes.js';

const NAMES = new Map<string, string>();
for (const name of [...NODE_SPECS.keys(), ...OTHER_X3D_NODES, ...STATEMENTS, 'X3D', 'Scene', 'head', 'meta', 'component', 'unit']) {
  NAMES.set(name.toLowerCase(), name);
}
const ATTRIBUTES = new Map([['def', 'DEF'], ['use', 'USE'], ['containerfield', 'containerField']]);

/** Elements that hold whatever is written inside them: the document's own, and the statements that hold nodes. */
const HOLDERS = new Set(['X3D', 'Scene', 'head', 'ProtoDeclare', 'ProtoInterface', 'ProtoBody', 'ExternProtoDeclare', 'field', 'fieldValue']);

/** A node type's fields that hold nodes (metadata always among them), from X3D 4.0, else from the node table. */
function nodeFields(name: string): ReadonlySet<string> | null {
  const x3d4 = X3D4_NODES[name];
  if (x3d4) return new Set(['metadata', ...x3d4[1].split(' ').filter(Boolean)]);
  const spec = NODE_SPECS.get(name);
  if (spec) return new Set(spec.fields.filter((f) => f.accepts !== undefined).map((f) => f.name));
  return null;
}

const FIELDS = new Map<string, ReadonlySet<string> | null>();
const fieldsOf = (name: string): ReadonlySet<string> | null => {
  if (!FIELDS.has(name)) FIELDS.set(name, nodeFields(name));
  return FIELDS.get(name)!;
};

/** The field of its parent a node goes into: its containerField, or its type's default. */
const containerOf = (el: Element, name: string): string | null =>
  el.getAttribute('containerfield') ?? X3D4_NODES[name]?.[0] ?? NODE_SPECS.get(name)?.containerField ?? null;

/**
 * Whether `parent` (named `name`) holds `child` where the HTML parser put
 * it. A node that holds no nodes (most of them) holds nothing; one that
 * does holds a node only in one of its node fields; a USE node is a
 * reference and holds nothing. Unknown elements and the statements keep
 * what is in them.
 */
function holds(parent: Element, name: string, child: Element): boolean {
  if (HOLDERS.has(name)) return true;
  if (parent.hasAttribute('use')) return false;
  const fields = fieldsOf(name);
  if (fields === null) return !STATEMENTS.has(name); // ROUTE, IMPORT, EXPORT, IS, connect hold no nodes
  const childName = NAMES.get(child.localName.toLowerCase()) ?? child.localName;
  if (STATEMENTS.has(childName)) return fields.size > 1 || childName === 'IS'; // IS, field … inside the nodes that take them
  const container = containerOf(child, childName);
  return container !== null && fields.has(container);
}

const escape = (v: string): string =>
  v.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;').replace(/\n/g, '&#10;');

/** The X3D document an inline `<X3D>` element holds, as XML text. */
export function inlineX3DText(x3d: Element): string {
  const out: string[] = [];
  for (const stray of write(x3d, out, '')) write(stray, out, '');
  return out.join('');
}

/**
 * Writes `el` and what it holds; returns, in order, the elements the HTML
 * parser put inside it that it cannot hold: they follow it, as the author
 * meant, and its parent takes them or passes them on.
 */
function write(el: Element, out: string[], indent: string): Element[] {
  const name = NAMES.get(el.localName.toLowerCase()) ?? el.localName;
  out.push(indent, '<', name);
  for (const a of Array.from(el.attributes)) {
    const attr = ATTRIBUTES.get(a.name) ?? fieldNameIgnoringCase(name, a.name) ?? (name === 'X3D' && a.name === 'profile' ? 'profile' : a.name);
    if (name === 'X3D' && (attr === 'width' || attr === 'height' || attr === 'style' || attr === 'class' || attr === 'id')) continue;
    out.push(' ', attr, '="', escape(a.value), '"');
  }
  const queue = Array.from(el.children).filter((c) => c.localName !== 'x3d-svg');
  const inner: string[] = [], strays: Element[] = [];
  // what a child cannot hold comes right after it, before the child's own next siblings
  while (queue.length > 0) {
    const c = queue.shift()!;
    if (!holds(el, name, c)) {
      strays.push(c);
      continue;
    }
    queue.unshift(...write(c, inner, indent + '  '));
  }
  if (inner.length === 0) out.push('/>\n');
  else out.push('>\n', ...inner, indent, '</', name, '>\n');
  return strays;
}
