// Writes the picture hashes of one build (test/helpers/pictures.mjs) into
// test/fixtures/pictures.json, which test/pictures.test.ts holds the sources
// against. Run it from the build the pictures should stay as, e.g. before a
// refactoring; after a change that means to alter pictures, run it on the
// new build and say in the commit which pictures changed and why.
//
//   node scripts/picture-hashes.mjs [DIST]      (default: dist)
import { writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { JSDOM } from 'jsdom';
import { pictureFiles, pictureHashes } from '../test/helpers/pictures.mjs';

const dist = resolve(process.argv[2] ?? 'dist');
const x3dsvg = await import(pathToFileURL(join(dist, 'index.js')).href);
const { window } = new JSDOM('<!doctype html><body></body>');
const files = pictureFiles();
const hashes = await pictureHashes(x3dsvg, files, window.document);
writeFileSync('test/fixtures/pictures.json', `${JSON.stringify(hashes, null, 1)}\n`);
console.log(`${Object.keys(hashes).length} pictures of ${files.length} scenes from ${dist}`);
