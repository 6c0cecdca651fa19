// Without the optional converters the command says which package PNG or
// PDF output needs and how to install it, writes nothing, and still draws
// SVG. The packages are made unloadable here as a missing one is: an
// import that fails with ERR_MODULE_NOT_FOUND.
import { existsSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { main } from '../../src/cli/main.js';

const notFound = (name: string): never => {
  throw Object.assign(new Error(`Cannot find package '${name}'`), { code: 'ERR_MODULE_NOT_FOUND' });
};
vi.mock('@resvg/resvg-js', () => notFound('@resvg/resvg-js'));
vi.mock('svg-to-pdfkit', () => notFound('svg-to-pdfkit'));

async function run(args: string[]): Promise<{ code: number; out: string; err: string }> {
  let out = '', err = '';
  const code = await main(args, { stdout: (t) => { out += String(t); }, stderr: (t) => { err += t; } });
  return { code, out, err };
}

const dir = mkdtempSync(join(tmpdir(), 'x3d-svg-missing-'));

describe('x3d-svg without its optional converters', () => {
  it('says what PNG output needs and how to install it, before reading anything, and writes nothing', async () => {
    const out = join(dir, 'a.png');
    const r = await run(['scenes/seed.x3d', '-o', out]);
    expect(r.err).toBe('x3d-svg: PNG output needs the optional dependency @resvg/resvg-js: npm install @resvg/resvg-js\n');
    expect(r.err.split('\n')).toHaveLength(2);
    expect(r.code).toBe(1);
    expect(existsSync(out)).toBe(false);
    // said before standard input is read
    const stdin = vi.fn(() => '<X3D/>');
    let err = '';
    expect(await main(['-', '-f', 'png'], { stdout: () => {}, stderr: (t) => { err += t; }, stdin })).toBe(1);
    expect(err).toMatch(/needs the optional dependency @resvg\/resvg-js/);
    expect(stdin).not.toHaveBeenCalled();
  });

  it('says the same of PDF output, in a batch before the directory is made', async () => {
    const out = join(dir, 'batch');
    const r = await run(['scenes/seed.x3d', 'scenes/golf.x3d', '-d', out, '--format', 'pdf']);
    expect(r.err).toBe('x3d-svg: PDF output needs the optional dependency svg-to-pdfkit: npm install svg-to-pdfkit\n');
    expect(r.code).toBe(1);
    expect(existsSync(out)).toBe(false);
  });

  it('still draws SVG', async () => {
    const r = await run(['scenes/timing-cone.x3d']);
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/^<svg /);
  });
});

describe('x3d-svg installed without its optional converters', () => {
  it('says so from the built command when Node cannot find the package', async () => {
    const { spawnSync } = await import('node:child_process');
    const { writeFileSync } = await import('node:fs');
    const { pathToFileURL } = await import('node:url');
    // a resolve hook that finds no @resvg/resvg-js, as when optional packages were left out
    writeFileSync(join(dir, 'hooks.mjs'), `export async function resolve(specifier, context, next) {
  if (specifier === '@resvg/resvg-js') throw Object.assign(new Error('Cannot find package ' + specifier), { code: 'ERR_MODULE_NOT_FOUND' });
  return next(specifier, context);
}`);
    writeFileSync(join(dir, 'register.mjs'), `import { register } from 'node:module';\nregister(${JSON.stringify(pathToFileURL(join(dir, 'hooks.mjs')).href)});`);
    const out = join(dir, 'bin.png');
    const r = spawnSync(process.execPath, ['--import', pathToFileURL(join(dir, 'register.mjs')).href, 'bin/x3d-svg.js', 'scenes/seed.x3d', '-o', out], { encoding: 'utf8' });
    expect({ status: r.status, stderr: r.stderr, stdout: r.stdout }).toEqual({
      status: 1, stderr: 'x3d-svg: PNG output needs the optional dependency @resvg/resvg-js: npm install @resvg/resvg-js\n', stdout: '',
    });
    expect(existsSync(out)).toBe(false);
    const svg = spawnSync(process.execPath, ['--import', pathToFileURL(join(dir, 'register.mjs')).href, 'bin/x3d-svg.js', 'scenes/seed.x3d'], { encoding: 'utf8' });
    expect(svg.status).toBe(0);
    expect(svg.stdout).toMatch(/^<svg /);
  });
});
