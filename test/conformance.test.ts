// The NIST X3D conformance scenes (../shared/conformance): real X3D written
// outside this project. Every one must load, render to well-formed SVG, and
// name every node it could not draw — nothing dropped silently.
import { spawnSync } from 'node:child_process';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { XMLValidator } from 'fast-xml-parser';
import { describe, expect, it } from 'vitest';
import { renderToString } from '../src/render-to-string.js';
import { NODE_SPECS } from '../src/x3d/nodes.js';
import { scanStartTags } from '../src/x3d/xml.js';
import { CONFORMANCE_DIR, HAVE_CONFORMANCE } from './helpers/conformance.js';
import { parseXml } from './helpers/parse.js';

const ROOT = CONFORMANCE_DIR;
const STRUCTURE = new Set(['X3D', 'head', 'meta', 'component', 'unit', 'Scene', 'ROUTE']);
/** Prototype statements, which are expanded (x3d/protos.ts) rather than read as nodes. */
const PROTOTYPES = new Set(['ProtoDeclare', 'ProtoInterface', 'ProtoBody', 'ProtoInstance', 'ExternProtoDeclare', 'fieldValue', 'IS', 'connect']);

function walk(dir: string, out: string[] = []): string[] {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p, out);
    else if (name.endsWith('.x3d')) out.push(p);
  }
  return out;
}

const files = HAVE_CONFORMANCE ? walk(ROOT) : [];

describe.skipIf(!HAVE_CONFORMANCE)('NIST conformance scenes', () => {
  it('are all there', () => {
    expect(files).toHaveLength(220);
  });

  it('keep CONFORMANCE.md and the README summary current (npm run conformance)', () => {
    const r = spawnSync(process.execPath, ['scripts/conformance.mjs', '--check', ROOT], { encoding: 'utf8' });
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
  });

  it.each(files.map((f) => relative(ROOT, f)))('%s loads, renders and reports what it skips', (name) => {
    const text = readFileSync(join(ROOT, name), 'utf8');
    const scene = parseXml(text, { file: name });
    const svg = renderToString(scene, { width: 320, height: 240 });
    expect(XMLValidator.validate(svg)).toBe(true);
    expect(svg).not.toMatch(/NaN|Infinity|undefined/);
    const warned = new Set(scene.warnings.map((w) => w.node));
    const used = new Set(scanStartTags(text).names);
    for (const type of used) {
      if (STRUCTURE.has(type) || NODE_SPECS.has(type) || PROTOTYPES.has(type)) continue;
      expect(warned, `<${type}> in ${name} was skipped without a warning`).toContain(type);
    }
  });
});
