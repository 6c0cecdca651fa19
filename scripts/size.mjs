// What x3d-svg costs a page, in bytes raw and gzipped (zlib level 9): the
// script-tag bundle as built, and browser bundles of typical imports of the
// ES module, tree-shaken and minified the way an app's build makes them.
//
//   npm run build && npm run size            print the table
//   npm run size -- --write                  also put it into README.md (<!-- size:start --> … <!-- size:end -->)
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { writeSection } from '../bench/report.mjs';
import { bundleForBrowser } from './browser-bundle.mjs';

const repo = resolve(import.meta.dirname, '..');
if (!existsSync(join(repo, 'dist/index.js')) || !existsSync(join(repo, 'dist/x3d-svg.iife.js'))) {
  console.error('dist/ is missing or incomplete: run `npm run build` first');
  process.exit(2);
}

const sizes = (texts) => texts.reduce(
  (s, t) => ({ raw: s.raw + Buffer.byteLength(t), gzip: s.gzip + gzipSync(t, { level: 9 }).length }),
  { raw: 0, gzip: 0 },
);
const n = (x) => x.toLocaleString('en-US');
const rows = []; // [what, raw, gzip]
const notes = [];

// The script-tag bundle, and any chunk it loads later beside it.
const iife = readFileSync(join(repo, 'dist/x3d-svg.iife.js'), 'utf8');
let s = sizes([iife]);
rows.push(['`<script src=".../x3d-svg/dist/x3d-svg.iife.js">` (export `x3d-svg/iife`)', s.raw, s.gzip]);
const chunks = readdirSync(join(repo, 'dist'))
  .filter((f) => /^x3d-svg\..+\.js$/.test(f) && f !== 'x3d-svg.iife.js')
  .sort();
for (const f of chunks) {
  s = sizes([readFileSync(join(repo, 'dist', f), 'utf8')]);
  rows.push([`… loaded by it only when needed: \`dist/${f}\``, s.raw, s.gzip]);
}

// A throwaway project in which `x3d-svg` is a link to this checkout, as if installed.
const root = mkdtempSync(join(tmpdir(), 'x3d-svg-size-'));
try {
  writeFileSync(join(root, 'package.json'), '{ "name": "size-probe", "private": true, "type": "module" }\n');
  mkdirSync(join(root, 'node_modules'));
  symlinkSync(repo, join(root, 'node_modules/x3d-svg'), 'dir');

  const imports = [
    ['ES module, everything (`export * from \'x3d-svg\'`)', "export * from 'x3d-svg';\n"],
    ['`import { renderToString } from \'x3d-svg\'`', "export { renderToString } from 'x3d-svg';\n"],
    ['`import { Viewer } from \'x3d-svg\'`', "export { Viewer } from 'x3d-svg';\n"],
  ];
  if (existsSync(join(repo, 'dist/element/define.js'))) imports.push(['`import \'x3d-svg/element\'`', "import 'x3d-svg/element';\n"]);
  else notes.push('`import \'x3d-svg/element\'`: not measured, dist/element/define.js is not built yet.');

  for (const [what, source] of imports) {
    const out = await bundleForBrowser(root, source);
    s = sizes(out.filter((c) => !c.lazy).map((c) => c.code));
    rows.push([what, s.raw, s.gzip]);
    const lazy = out.filter((c) => c.lazy);
    if (lazy.length) {
      s = sizes(lazy.map((c) => c.code));
      rows.push([`… and loaded later, when used (${lazy.length} chunk${lazy.length > 1 ? 's' : ''})`, s.raw, s.gzip]);
    }
  }
} finally {
  rmSync(root, { recursive: true, force: true });
}

const table = [
  '| what a page loads | bytes | gzipped |',
  '|---|---:|---:|',
  ...rows.map(([what, raw, gzip]) => `| ${what} | ${n(raw)} | ${n(gzip)} |`),
  ...(notes.length ? ['', ...notes] : []),
].join('\n');
console.log(table);
if (process.argv.includes('--write')) {
  writeSection(join(repo, 'README.md'), 'size', table);
  console.log('\nupdated the size table in README.md');
}
