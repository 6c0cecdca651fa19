import { JSDOM } from 'jsdom';
import { parseX3D, type ParseOptions } from '../../src/x3d/parse.js';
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
