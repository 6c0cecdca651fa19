// The scan and the fast-xml-parser front end against a real XML parser, on
// random documents made to trip scanners up (xml-arbitraries.ts): whatever
// the scan lets through, the DOM must read too, to the same elements and
// attributes, so the two front ends can never disagree about a file. Here
// the DOM is jsdom's (saxes); test/browser/hostile.test.ts runs the same
// documents through Chromium's own parser.
import fc from 'fast-check';
import { JSDOM } from 'jsdom';
import { describe, expect, it } from 'vitest';
import { parseXmlWithDom } from '../../src/x3d/xml-dom.js';
import { parseXmlWithoutDom } from '../../src/x3d/xml-fxp.js';
import { X3DParseError, blankMarkup, scanXml, type StartTags, type XmlElement } from '../../src/x3d/xml.js';
import { plain, xmlDocument } from './xml-arbitraries.js';

const { DOMParser } = new JSDOM('').window;
const LIMITS = { maxDepth: 512, maxElements: 1e6, maxValues: 1e6 };
/** `npm run test:properties` checks many more documents. */
const FULL = process.env['X3DSVG_PROPERTY_RUNS'] === 'full';

/** The scan's verdict: its tags when it lets the text through, else its message. */
function scan(text: string): StartTags | string {
  try {
    return scanXml(text, LIMITS, 'f.x3d');
  } catch (e) {
    if (e instanceof X3DParseError) return e.message;
    throw e;
  }
}

function dom(text: string): XmlElement | null {
  try {
    return parseXmlWithDom(text, 'f.x3d', 512, DOMParser as unknown as typeof globalThis.DOMParser);
  } catch (e) {
    if (e instanceof X3DParseError) return null;
    throw e;
  }
}

describe('the scan against a DOM parser (jsdom)', () => {
  it('what the scan lets through, the DOM reads to the same tree as fast-xml-parser; what the DOM refuses, the scan refuses', () => {
    let passed = 0, refusedBoth = 0, refusedByScanOnly = 0;
    fc.assert(fc.property(xmlDocument, (text) => {
      const verdict = scan(text), tree = dom(text);
      if (typeof verdict !== 'string') {
        expect(tree, `the DOM refused what the scan let through:\n${text}`).not.toBeNull();
        expect(plain(parseXmlWithoutDom(blankMarkup(text, verdict.blanks), 'f.x3d', 512))).toEqual(plain(tree!));
        passed++;
      } else if (tree === null) {
        refusedBoth++;
      } else {
        refusedByScanOnly++;
      }
    }), { numRuns: FULL ? 30_000 : 2000, seed: 20261221 });
    // the documents reach all three outcomes, so the property is not held vacuously
    expect(passed).toBeGreaterThan(50);
    expect(refusedBoth).toBeGreaterThan(50);
    expect(refusedByScanOnly).toBeGreaterThan(10);
  });
});
