/**
 * XML front end for places without a DOM (Node, workers): fast-xml-parser.
 * Its validator gives the line and column of malformed input; its
 * order-preserving output is folded into the shared `XmlElement` tree.
 */

import { XMLParser, XMLValidator } from 'fast-xml-parser';
import { X3DParseError, normalizeAttribute, type XmlElement } from './xml.js';

const parser = new XMLParser({
  preserveOrder: true,
  ignoreAttributes: false,
  attributeNamePrefix: '',
  allowBooleanAttributes: true,
  parseAttributeValue: false,
  parseTagValue: false,
  processEntities: false, // decoded by normalizeAttribute, like a DOM would
  ignoreDeclaration: true,
  ignorePiTags: true,
  trimValues: true,
});

type Ordered = Record<string, unknown>;

function convert(item: Ordered, depth: number, maxDepth: number): XmlElement | null {
  let name: string | undefined;
  for (const key of Object.keys(item)) if (key !== ':@' && key !== '#text' && key !== '#comment') name = key;
  if (name === undefined || name.startsWith('?') || name.startsWith('!')) return null;
  if (depth > maxDepth) throw new X3DParseError(`elements nested deeper than ${maxDepth}`, 0, 0);
  const attrs = (item[':@'] ?? {}) as Record<string, unknown>;
  const attributes: [string, string][] = [];
  for (const key of Object.keys(attrs)) {
    const v = attrs[key];
    attributes.push([key, normalizeAttribute(typeof v === 'string' ? v : '')]);
  }
  const children: XmlElement[] = [];
  const kids = item[name];
  if (Array.isArray(kids)) {
    for (const kid of kids as Ordered[]) {
      const el = convert(kid, depth + 1, maxDepth);
      if (el) children.push(el);
    }
  }
  return { name, attributes, children, line: 0, column: 0 };
}

export function parseXmlWithoutDom(text: string, file: string | undefined, maxDepth: number): XmlElement {
  const check = XMLValidator.validate(text, { allowBooleanAttributes: true });
  if (check !== true) {
    const { msg, line, col } = check.err;
    throw new X3DParseError(`malformed XML: ${msg}`, line, col, file);
  }
  const doc = parser.parse(text) as Ordered[];
  let root: XmlElement | null = null;
  for (const item of doc) {
    root = convert(item, 0, maxDepth);
    if (root) break;
  }
  if (!root) throw new X3DParseError('no root element', 1, 1, file);
  return root;
}
