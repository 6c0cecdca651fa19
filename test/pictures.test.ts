// @vitest-environment jsdom
// The pictures stay as they were: every scene in scenes/ and a sample of the
// conformance scenes, in every style, as renderToString writes them and as a
// Viewer puts them into a page, byte for byte against the hashes in
// test/fixtures/pictures.json (written by scripts/picture-hashes.mjs from
// the build they were taken from). A change that means to alter a picture
// writes the file anew and says which pictures changed, and why.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import * as x3dsvg from '../src/index.js';
import { CONFORMANCE_DIR, HAVE_CONFORMANCE } from './helpers/conformance.js';
import { pictureFiles, pictureHashes } from './helpers/pictures.mjs';

const expected = JSON.parse(readFileSync('test/fixtures/pictures.json', 'utf8')) as Record<string, string>;

describe('pictures', () => {
  it('every scene and conformance sample draws as the fixture build drew it, in every style and writer', { timeout: 240_000 }, async () => {
    const files = pictureFiles(HAVE_CONFORMANCE ? CONFORMANCE_DIR : '');
    expect(files.length).toBeGreaterThan(HAVE_CONFORMANCE ? 70 : 20);
    const got = await pictureHashes(x3dsvg, files, document);
    const wanted = Object.keys(expected).filter((k) => HAVE_CONFORMANCE || k.startsWith('scenes/'));
    expect(Object.keys(got).sort()).toEqual(wanted.sort());
    const differ = wanted.filter((k) => got[k] !== expected[k]);
    expect(differ).toEqual([]);
  });
});
