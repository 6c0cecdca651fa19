import { JSDOM } from 'jsdom';
import { X3DParseError, parseX3D, type ParseOptions } from '../../src/x3d/parse.js';
import type { X3DScene } from '../../src/x3d/graph.js';

const { DOMParser } = new JSDOM('').window;

/** Parses with the DOM front end (jsdom's DOMParser). */
export function parseDom(text: string, options: ParseOptions = {}): X3DScene {
  return parseX3D(text, { ...options, parser: 'dom', DOMParser: DOMParser as unknown as typeof globalThis.DOMParser });
}

/** Parses with the fast-xml-parser front end. */
export function parseXml(text: string, options: ParseOptions = {}): X3DScene {
  return parseX3D(text, { ...options, parser: 'xml' });
}

/** Runs `fn` against both front ends. */
export const BOTH: [string, (text: string, options?: ParseOptions) => X3DScene][] = [
  ['DOMParser', parseDom],
  ['fast-xml-parser', parseXml],
];

/** Wraps scene content in a minimal X3D document. */
export function x3d(scene: string, head = ''): string {
  return `<?xml version="1.0" encoding="UTF-8"?>\n<X3D profile="Interchange" version="3.3">${head}<Scene>\n${scene}\n</Scene></X3D>\n`;
}

/** The X3DParseError parsing `text` throws (any other outcome fails the test). */
export function parseErrorOf(text: string, options: ParseOptions = {}): X3DParseError {
  try {
    parseX3D(text, options);
  } catch (e) {
    if (e instanceof X3DParseError) return e;
    throw e;
  }
  throw new Error('no error was thrown');
}

/** A scene's root nodes as plain data, without source positions (which differ between encodings by nature). */
export const graphOf = (s: X3DScene): unknown => JSON.parse(JSON.stringify(s.children, (k, v) => (k === 'line' || k === 'column' ? undefined : v)));
