// Renders every scene in scenes/ and the NIST conformance scenes with two
// builds of x3d-svg and says which pictures differ, byte for byte: for a
// change that must not change the pictures (a refactoring), or to list
// what one did change.
//
//   git worktree add /tmp/before <commit> && (cd /tmp/before && npm ci && npx tsc -p tsconfig.build.json)
//   node scripts/compare-pictures.mjs /tmp/before/dist [dist] [--width 320 --height 240]
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const flag = (name, fallback) => (args.includes(name) ? Number(args[args.indexOf(name) + 1]) : fallback);
const dists = args.filter((a, i) => !a.startsWith('--') && !(i > 0 && args[i - 1].startsWith('--')));
if (dists.length < 1) {
  console.error('usage: node scripts/compare-pictures.mjs BEFORE_DIST [AFTER_DIST] [--width W --height H]');
  process.exit(2);
}
const [before, after] = await Promise.all([dists[0], dists[1] ?? 'dist'].map((d) => import(pathToFileURL(join(resolve(d), 'index.js')).href)));
const width = flag('--width', 320), height = flag('--height', 240);
const files = readdirSync('scenes').filter((f) => f.endsWith('.x3d')).map((f) => join('scenes', f));
const conformance = process.env.X3D_CONFORMANCE ?? '../shared/conformance';
const walk = (d) => {
  for (const f of readdirSync(d)) {
    const p = join(d, f);
    if (statSync(p).isDirectory()) walk(p);
    else if (p.endsWith('.x3d')) files.push(p);
  }
};
try { walk(conformance); } catch { console.error(`(no conformance scenes at ${conformance})`); }
const draw = (x3dsvg, text) => {
  try {
    return x3dsvg.renderToString(text, { parser: 'xml', width, height });
  } catch (e) {
    return `error: ${e.message}`;
  }
};
let same = 0;
const differ = [];
for (const f of files) {
  const text = readFileSync(f, 'utf8');
  const a = draw(before, text), b = draw(after, text);
  if (a === b) same++;
  else differ.push(`${f}: ${a.length} → ${b.length} characters${b.startsWith('error') ? ` (${b})` : ''}`);
}
console.log(`${files.length} scenes at ${width} × ${height}: ${same} pictures the same, ${differ.length} different`);
for (const d of differ) console.log(`  ${d}`);
