/**
 * XML front end for browsers: the platform's DOMParser. Malformed input
 * comes back as a <parsererror> document whose text says where, in a
 * browser-specific wording; the three known wordings are read here.
 */

import { X3DParseError, type XmlElement } from './xml.js';

const POSITION = [
  /line (\d+) at column (\d+):?\s*([^\n]*)/i, // Chromium, WebKit (libxml2)
  /Line Number (\d+), Column (\d+):?\s*([^\n]*)/, // Firefox
  /^\s*(\d+):(\d+):\s*([^\n]*)/, // jsdom (saxes)
];

function parserErrorOf(doc: Document): Element | null {
  const root = doc.documentElement;
  if (!root) return null;
  if (root.localName === 'parsererror') return root;
  const found = root.getElementsByTagName('parsererror');
  return found.length > 0 ? found[0]! : null;
}

function convert(el: Element, depth: number, maxDepth: number, file: string | undefined): XmlElement {
  if (depth > maxDepth) throw new X3DParseError(`elements nested deeper than ${maxDepth}`, 0, 0, file);
  const attributes: [string, string][] = [];
  for (let i = 0; i < el.attributes.length; i++) {
    const a = el.attributes[i]!;
    attributes.push([a.name, a.value]);
  }
  const children: XmlElement[] = [];
  for (let c = el.firstElementChild; c; c = c.nextElementSibling) {
    children.push(convert(c, depth + 1, maxDepth, file));
  }
  return { name: el.nodeName, attributes, children, line: 0, column: 0 };
}

export function parseXmlWithDom(
  text: string, file: string | undefined, maxDepth: number, Parser: typeof DOMParser,
): XmlElement {
  const doc = new Parser().parseFromString(text, 'application/xml');
  const err = parserErrorOf(doc);
  if (err) {
    const message = (err.textContent ?? '').trim();
    for (const re of POSITION) {
      const m = re.exec(message);
      if (m) {
        const reason = m[3]!.trim().replace(/\.$/, '') || 'not well-formed';
        throw new X3DParseError(`malformed XML: ${reason}`, Number(m[1]), Number(m[2]), file);
      }
    }
    throw new X3DParseError(`malformed XML: ${message.split('\n')[0] || 'not well-formed'}`, 1, 1, file);
  }
  if (!doc.documentElement) throw new X3DParseError('no root element', 1, 1, file);
  return convert(doc.documentElement, 0, maxDepth, file);
}
