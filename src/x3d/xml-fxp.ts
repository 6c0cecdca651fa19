/**
 * XML front end for places without a DOM (Node, workers): fast-xml-parser.
 * Its order-preserving output is folded into the shared `XmlElement` tree.
 * The scan before it (./xml.ts) has checked that the text is well-formed,
 * so the library's own validator is not run: on a field of millions of
 * values it took seconds and gigabytes the parse itself does not.
 */

import { XMLParser } from 'fast-xml-parser';
import { X3DParseError, normalizeAttribute, type XmlElement } from './xml.js';

const OPTIONS = {
  preserveOrder: true,
  ignoreAttributes: false,
  attributeNamePrefix: '',
  allowBooleanAttributes: false, // <Box solid/> is not XML
  parseAttributeValue: false,
  parseTagValue: false,
  processEntities: false, // decoded by normalizeAttribute, like a DOM would
  ignoreDeclaration: true,
  ignorePiTags: true,
  trimValues: false, // an attribute keeps its spaces, as in a DOM
  jPath: false, // no path string rebuilt per tag (its length is depth × names: quadratic on deep, long-named nesting)
} as const;

const parsers = new Map<number, XMLParser>();

/** A parser whose nesting limit is the reader's own (the library's default is 100). */
function parserFor(maxDepth: number): XMLParser {
  let p = parsers.get(maxDepth);
  if (!p) {
    p = new XMLParser({ ...OPTIONS, maxNestedTags: maxDepth + 2 } as ConstructorParameters<typeof XMLParser>[0]);
    parsers.set(maxDepth, p);
  }
  return p;
}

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
  let doc: Ordered[];
  try {
    doc = parserFor(maxDepth).parse(text) as Ordered[];
  } catch (e) {
    throw new X3DParseError(`malformed XML: ${(e as Error).message}`, 1, 1, file);
  }
  let root: XmlElement | null = null;
  for (const item of doc) {
    root = convert(item, 0, maxDepth);
    if (root) break;
  }
  if (!root) throw new X3DParseError('no root element', 1, 1, file);
  return root;
}
