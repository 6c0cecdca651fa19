/**
 * Stand-in for the fast-xml-parser front end in the browser bundle, which
 * parses with the platform's DOMParser and so does not carry a second XML
 * parser. Reached only when a page has no DOMParser at all.
 */

import type { XmlElement } from './xml.js';

export function parseXmlWithoutDom(_text: string, _file: string | undefined, _maxDepth: number): XmlElement {
  throw new Error('this build of x3d-svg parses X3D with DOMParser, which this environment lacks; use the npm package in Node');
}
