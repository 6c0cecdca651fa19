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

const NAMES = new Map<string, string>();
for (const name of [...NODE_SPECS.keys(), ...OTHER_X3D_NODES, ...STATEMENTS, 'X3D', 'Scene', 'head', 'meta', 'component', 'unit']) {
  NAMES.set(name.toLowerCase(), name);
}
const ATTRIBUTES = new Map([['def', 'DEF'], ['use', 'USE'], ['containerfield', 'containerField']]);

/** Node types that take no child nodes (besides metadata, which pages do not write inline). */
const LEAVES = new Set([...NODE_SPECS.values()]
  .filter((s) => !s.fields.some((f) => f.accepts !== undefined && f.accepts !== 'metadata'))
  .map((s) => s.name));

const escape = (v: string): string =>
  v.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;').replace(/\n/g, '&#10;');

/** The X3D document an inline `<X3D>` element holds, as XML text. */
export function inlineX3DText(x3d: Element): string {
  const out: string[] = [];
  write(x3d, out, '');
  return out.join('');
}

function write(el: Element, out: string[], indent: string): void {
  const name = NAMES.get(el.localName.toLowerCase()) ?? el.localName;
  out.push(indent, '<', name);
  for (const a of Array.from(el.attributes)) {
    const attr = ATTRIBUTES.get(a.name) ?? fieldNameIgnoringCase(name, a.name) ?? (name === 'X3D' && a.name === 'profile' ? 'profile' : a.name);
    if (name === 'X3D' && (attr === 'width' || attr === 'height' || attr === 'style' || attr === 'class' || attr === 'id')) continue;
    out.push(' ', attr, '="', escape(a.value), '"');
  }
  const children = Array.from(el.children).filter((c) => c.localName !== 'x3d-svg');
  // a USE node is a reference: whatever the parser put inside it came after it
  const leaf = LEAVES.has(name) || el.hasAttribute('use');
  const inner = leaf ? [] : children;
  if (inner.length === 0) out.push('/>\n');
  else {
    out.push('>\n');
    for (const c of inner) write(c, out, indent + '  ');
    out.push(indent, '</', name, '>\n');
  }
  // the children the HTML parser put inside a leaf follow it instead
  if (leaf) for (const c of children) write(c, out, indent);
}
