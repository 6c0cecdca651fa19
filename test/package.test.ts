// The npm package as users get it: `npm pack` of the built checkout (which
// `npm test` builds first), installed into a clean throwaway project, then
// imported in Node, run as a command, type-checked, and bundled for the
// browser the way an app's build would.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { bundleForBrowser } from '../scripts/browser-bundle.mjs';

const repo = resolve(import.meta.dirname, '..');
const pkg = JSON.parse(readFileSync(join(repo, 'package.json'), 'utf8')) as {
  name: string; exports: Record<string, string | Record<string, string>>;
  browser: Record<string, string>; bin: Record<string, string>; sideEffects: string[];
};

/** Every file under `dir`, as paths relative to the checkout. */
function walk(dir: string): string[] {
  return readdirSync(join(repo, dir), { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? walk(join(dir, e.name)) : [join(dir, e.name)]);
}

/**
 * What the tarball must hold, read off src/ rather than written out, so it
 * follows modules as they come and go: each module's ES code, declarations
 * and map; a browser stub's code and map only (its types are those of the
 * module it stands in for); the script-tag bundle with any chunks it loads.
 */
function expectedFiles(): string[] {
  const files = ['package.json', 'README.md', 'LICENSE', 'bin/x3d-svg.js'];
  for (const src of walk('src').filter((f) => f.endsWith('.ts'))) {
    const out = `dist/${relative('src', src).slice(0, -'.ts'.length)}`;
    files.push(`${out}.js`, `${out}.js.map`);
    if (!src.endsWith('.browser.ts')) files.push(`${out}.d.ts`);
  }
  for (const f of readdirSync(join(repo, 'dist'))) if (/^x3d-svg\..+\.js(\.map)?$/.test(f)) files.push(`dist/${f}`);
  // the glyph data Text is drawn with: three families in four styles
  for (const family of ['serif', 'sans', 'typewriter']) {
    for (const style of ['plain', 'bold', 'italic', 'bolditalic']) files.push(`dist/fonts/${family}-${style}.json`);
  }
  return files.sort();
}

const hasElement = walk('src').includes(join('src', 'element', 'define.ts'));

// Distinctive text of each part a tree-shaken bundle must be able to leave out.
const FXP = /InvalidTag|InvalidAttr/;        // fast-xml-parser's validator error codes
const VIEWER = 'pointerdown';                 // the Viewer's navigation
const DOM_WRITER = 'createElementNS';         // the live-SVG writer

let dir = '';
let packed: string[] = [];
// Under `npm test` the environment names this checkout as the project; the
// throwaway project is its own (registry and cache settings are kept).
const env = Object.fromEntries(Object.entries(process.env)
  .filter(([k]) => k !== 'npm_config_local_prefix' && !/^npm_(package|lifecycle)_/.test(k)));

/** Runs a command in the throwaway project; a failure carries what it printed. */
function run(cmd: string, args: string[], input?: string): string {
  try {
    return execFileSync(cmd, args, { cwd: dir, env, encoding: 'utf8', input, stdio: ['pipe', 'pipe', 'pipe'] });
  } catch (e) {
    const { stdout, stderr } = e as { stdout?: string; stderr?: string };
    throw new Error(`${cmd} ${args.join(' ')} failed:\n${stdout ?? ''}${stderr ?? ''}`);
  }
}

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'x3d-svg-pack-'));
  // --ignore-scripts: dist/ is already built, and rebuilding it here would
  // pull it from under tests running beside this one
  const [info] = JSON.parse(execFileSync('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', dir],
    { cwd: repo, encoding: 'utf8' })) as { filename: string; files: { path: string }[] }[];
  packed = info!.files.map((f) => f.path).sort();
  writeFileSync(join(dir, 'package.json'), '{ "name": "x3d-svg-user", "private": true, "type": "module" }\n');
  run('npm', ['install', `./${info!.filename}`, '--no-audit', '--no-fund', '--prefer-offline', '--ignore-scripts']);
}, 120_000);

afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('npm pack', () => {
  it('holds exactly the built modules, their types and maps, the bundle, the command, README and LICENSE', () => {
    for (const p of packed) expect(p).not.toMatch(/^(src|test|bench|scenes|scripts|demo|public|dist-site|node_modules)\/|\.svg$|\.html$/);
    expect(packed).toEqual(expectedFiles());
  });

  it('points every export, the command and the browser swap at packed files', () => {
    const targets = [
      ...Object.values(pkg.exports).flatMap((t) => (typeof t === 'string' ? [t] : Object.values(t))),
      ...Object.values(pkg.bin), ...Object.keys(pkg.browser), ...Object.values(pkg.browser),
    ].map((t) => t.replace(/^\.\//, ''));
    const element = ['dist/element/define.js', 'dist/element/define.d.ts'];
    for (const t of targets) if (hasElement || !element.includes(t)) expect(packed).toContain(t);
    expect(pkg.sideEffects).toEqual(['./dist/element/define.js', './dist/iife/iife.js', './dist/x3d-svg*.js']);
  });

  it('ships maps that carry their sources (src/ is not packed)', () => {
    const maps = packed.filter((p) => p.endsWith('.map'));
    expect(maps.length).toBeGreaterThan(40);
    for (const m of maps) {
      const map = JSON.parse(readFileSync(join(dir, 'node_modules', pkg.name, m), 'utf8')) as { sources: string[]; sourcesContent?: (string | null)[] };
      expect(map.sourcesContent?.length, m).toBe(map.sources.length);
      for (const text of map.sourcesContent!) expect(text, m).toBeTruthy();
    }
  });
});

describe('the installed package', () => {
  const seed = readFileSync(join(repo, 'scenes/seed.x3d'), 'utf8');

  it('imports in Node and renders, parsing with fast-xml-parser', () => {
    const code = `
      import { renderToString, parseX3D, X3DParseError } from 'x3d-svg';
      import { readFileSync } from 'node:fs';
      let error = '';
      try { parseX3D('<X3D>\\n<Scene>\\n</X3D>'); } catch (e) { error = e instanceof X3DParseError ? 'line ' + e.line : String(e); }
      const svg = renderToString(readFileSync(0, 'utf8'), { width: 320, height: 240 });
      console.log(JSON.stringify({ from: import.meta.resolve('x3d-svg'), error, svg }));`;
    const out = JSON.parse(run('node', ['--input-type=module', '-e', code], seed)) as { from: string; error: string; svg: string };
    expect(out.from).toBe(`file://${join(dir, 'node_modules/x3d-svg/dist/index.js')}`);
    expect(out.error).toBe('line 3');
    expect(out.svg).toMatch(/^<svg [^>]*width="320" height="240"/);
    expect(out.svg.match(/<polygon /g)?.length).toBeGreaterThan(50);
  });

  it('runs as the x3d-svg command', () => {
    writeFileSync(join(dir, 'seed.x3d'), seed);
    run(join(dir, 'node_modules/.bin/x3d-svg'), ['seed.x3d', '-o', 'seed.svg', '--width', '200', '--height', '100']);
    const svg = readFileSync(join(dir, 'seed.svg'), 'utf8');
    expect(svg).toMatch(/width="200" height="100"/);
    expect(svg.match(/<polygon /g)?.length).toBeGreaterThan(50);
  });

  it('has the script-tag bundle at x3d-svg/iife, parsing with DOMParser only', () => {
    const code = `
      import { readFileSync } from 'node:fs';
      import { fileURLToPath } from 'node:url';
      import vm from 'node:vm';
      const file = fileURLToPath(import.meta.resolve('x3d-svg/iife'));
      const page = {};
      vm.runInNewContext(readFileSync(file, 'utf8'), page);
      let error = '';
      try { page.X3DSVG.parseX3D('<X3D/>'); } catch (e) { error = e.message; }
      console.log(JSON.stringify({ file, api: Object.keys(page.X3DSVG), error }));`;
    const out = JSON.parse(run('node', ['--input-type=module', '-e', code])) as { file: string; api: string[]; error: string };
    expect(out.file).toBe(join(dir, 'node_modules/x3d-svg/dist/x3d-svg.iife.js'));
    expect(out.api).toEqual(expect.arrayContaining(['parseX3D', 'renderToString', 'Viewer']));
    expect(out.error).toMatch(/DOMParser/); // no DOMParser here, and no second XML parser inside
  });

  it('gives TypeScript its types under nodenext resolution', () => {
    writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify({
      compilerOptions: {
        module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', lib: ['es2022', 'dom'],
        strict: true, noEmit: true, skipLibCheck: false, types: [],
      },
      files: ['use.ts'],
    }));
    writeFileSync(join(dir, 'use.ts'), `${hasElement ? "import 'x3d-svg/element';\n" : ''}
      import { parseX3D, renderToString, Viewer, type StringOptions } from 'x3d-svg';
      const options: StringOptions = { width: 320 };
      const svg: string = renderToString(parseX3D('<X3D/>'), options);
      export const viewer: Viewer | string = svg;
      // @ts-expect-error a width is a number: this line fails only if the types are real
      renderToString('<X3D/>', { width: 'wide' });
    `);
    run(join(repo, 'node_modules/.bin/tsc'), ['-p', 'tsconfig.json']);
  });
});

describe('browser bundles of the installed package', () => {
  const bundle = async (source: string, name: string, ssr = false): Promise<string> =>
    (await bundleForBrowser(dir, source, { name, ssr })).map((c) => c.code).join('\n');
  // booleans, so that a failure names the part instead of printing the bundle
  const holds = (code: string) => ({
    'fast-xml-parser': FXP.test(code), Viewer: code.includes(VIEWER), 'DOM writer': code.includes(DOM_WRITER),
  });

  it('leave out fast-xml-parser, and keep it in a Node bundle', async () => {
    expect(holds(await bundle("export * from 'x3d-svg';\n", 'all'))).toEqual({ 'fast-xml-parser': false, Viewer: true, 'DOM writer': true });
    expect(holds(await bundle("export * from 'x3d-svg';\n", 'node', true))).toEqual({ 'fast-xml-parser': true, Viewer: true, 'DOM writer': true });
  });

  it('shake out the Viewer and the DOM writer when only renderToString is imported', async () => {
    const only = await bundle("export { renderToString } from 'x3d-svg';\n", 'rts');
    expect(only).toContain('<polygon');
    expect(holds(only)).toEqual({ 'fast-xml-parser': false, Viewer: false, 'DOM writer': false });
    expect(holds(await bundle("export { Viewer } from 'x3d-svg';\n", 'viewer'))).toEqual({ 'fast-xml-parser': false, Viewer: true, 'DOM writer': true });
  });
});
