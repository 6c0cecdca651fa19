import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main } from '../src/cli/main.js';
import { polygonsOf } from './helpers/svg.js';

async function run(args: string[]): Promise<{ code: number; out: string; err: string }> {
  let out = '', err = '';
  const code = await main(args, { stdout: (t) => { out += t; }, stderr: (t) => { err += t; } });
  return { code, out, err };
}

const dir = mkdtempSync(join(tmpdir(), 'x3d-svg-cli-'));
const file = (name: string, text: string): string => {
  const p = join(dir, name);
  writeFileSync(p, text);
  return p;
};

describe('x3d-svg command', () => {
  it('renders a file to an SVG file', async () => {
    const out = join(dir, 'seed.svg');
    const r = (await run(['scenes/seed.x3d', '-o', out, '--width', '640', '--height', '480']));
    expect(r).toMatchObject({ code: 0, err: '' });
    const svg = readFileSync(out, 'utf8');
    expect(svg).toContain('viewBox="0 0 640 480"');
    expect(polygonsOf(svg).length).toBeGreaterThan(50);
  });

  it('writes to standard output without -o or with -o -', async () => {
    const a = (await run(['scenes/timing-cone.x3d']));
    const b = (await run(['scenes/timing-cone.x3d', '-o', '-']));
    expect(a.code).toBe(0);
    expect(a.out.startsWith('<svg')).toBe(true);
    expect(b.out).toBe(a.out);
  });

  it('reports malformed input as file:line:col, exits non-zero, and leaves the output file alone', async () => {
    const bad = file('bad.x3d', '<X3D>\n<Scene>\n<Shape>\n</Scene>\n</X3D>\n');
    const out = join(dir, 'kept.svg');
    writeFileSync(out, 'previous picture');
    const r = (await run([bad, '-o', out]));
    expect(r.code).toBe(1);
    expect(r.err).toMatch(new RegExp(`^${bad.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}:4:\\d+: malformed XML: `));
    expect(readFileSync(out, 'utf8')).toBe('previous picture');
    const fresh = join(dir, 'never.svg');
    expect((await run([bad, '-o', fresh])).code).toBe(1);
    expect(existsSync(fresh)).toBe(false);
  });

  it('prints warnings as file:line:col: warning: and still renders', async () => {
    const f = file('warn.x3d', '<X3D><Scene>\n<Shape><Sphere radius="abc"/></Shape>\n</Scene></X3D>');
    const r = (await run([f]));
    expect(r.code).toBe(0);
    expect(r.err).toBe(`${f}:2:8: warning: field 'radius' of <Sphere>: "abc" is not a finite number (SFFloat); the default 1 is used\n`);
    expect((await run([f, '-q'])).err).toBe('');
  });

  it('reads the local files Inlines name, relative to each file, never the network; a cycle is an error and writes nothing', async () => {
    const { mkdirSync } = await import('node:fs');
    mkdirSync(join(dir, 'parts'), { recursive: true });
    file('parts/a.x3d', '<X3D><Scene><Shape><Box/></Shape>\n<Inline url=\'"b.x3d"\'/></Scene></X3D>');
    file('parts/b.x3d', '<X3D><Scene>\n<Shape><Sphere/><Bogus/></Shape></Scene></X3D>');
    const top = file('inlines.x3d', '<X3D><Scene><Inline url=\'"parts/a.x3d"\'/>\n<Inline url=\'"https://example.com/x.x3d"\'/></Scene></X3D>');
    const out = join(dir, 'inlines.svg');
    const r = await run([top, '-o', out]);
    expect(r.code).toBe(0);
    expect(polygonsOf(readFileSync(out, 'utf8')).length).toBeGreaterThan(20); // the box and the sphere
    // warnings name the inlined file they are about, as a path
    expect(r.err).toMatch(/parts\/b\.x3d:2:\d+: warning: <Bogus>/);
    expect(r.err).toContain(`${top}:2:1: warning: <Inline> could not read 'https://example.com/x.x3d' (the command reads local files only; --network reads http and https files)`);
    file('parts/c.x3d', '<X3D><Scene><Inline url=\'"../cycle.x3d"\'/></Scene></X3D>');
    const cycle = file('cycle.x3d', '<X3D><Scene><Inline url=\'"parts/c.x3d"\'/></Scene></X3D>');
    const none = join(dir, 'cycle.svg');
    const c = await run([cycle, '-o', none]);
    expect(c.code).toBe(1);
    expect(c.err).toMatch(/cycle\.x3d → .*parts\/c\.x3d → .*cycle\.x3d \(a cycle\)/);
    expect(existsSync(none)).toBe(false);
  });

  it('reads http Inlines only with --network', async () => {
    const { spawn } = await import('node:child_process');
    // a server in a process of its own: the command's read of it is synchronous
    const server = spawn(process.execPath, ['-e', `require('node:http').createServer((q, r) => {
      if (q.url === '/part.x3d') r.end('<X3D><Scene><Shape><Box/></Shape></Scene></X3D>'); else { r.statusCode = 404; r.end(); }
    }).listen(0, '127.0.0.1', function () { console.log(this.address().port); });`]);
    try {
      const port = await new Promise<string>((done) => server.stdout.once('data', (d: Buffer) => done(d.toString().trim())));
      const top = file('net.x3d', `<X3D><Scene><Inline url='"http://127.0.0.1:${port}/gone.x3d" "http://127.0.0.1:${port}/part.x3d"'/></Scene></X3D>`);
      const without = await run([top]);
      expect(without.err).toContain('--network reads http and https files');
      expect(polygonsOf(without.out)).toHaveLength(0);
      const withNet = await run([top, '--network']);
      expect(withNet.code).toBe(0);
      expect(withNet.err).toBe('');
      expect(polygonsOf(withNet.out).length).toBeGreaterThan(0);
    } finally {
      server.kill();
    }
  });

  it('rejects bad usage with exit code 2', async () => {
    expect((await run([])).code).toBe(2);
    expect((await run(['a.x3d', 'b.x3d'])).code).toBe(2);
    expect((await run(['scenes/seed.x3d', '--width', 'wide'])).err).toBe("x3d-svg: --width expects a number, got 'wide'\n");
    expect((await run(['scenes/seed.x3d', '--viewpoint', '7'])).err).toBe('x3d-svg: the scene has 1 Viewpoint(s); there is no number 7\n');
    expect((await run(['scenes/seed.x3d', '--frobnicate'])).code).toBe(2);
    expect((await run(['scenes/seed.x3d', '--tessellation', '1025'])).err).toMatch(/^x3d-svg: --tessellation expects/);
    expect((await run(['scenes/seed.x3d', '--background', 'url(#x)'])).code).toBe(2);
    expect((await run(['-h'])).out).toMatch(/^usage: x3d-svg /);
  });

  it('reports a missing file and a file that is not UTF-8', async () => {
    expect((await run([join(dir, 'missing.x3d')])).err).toBe(`${join(dir, 'missing.x3d')}: cannot read: no such file or directory (ENOENT)\n`);
    expect((await run(['scenes/seed.x3d', '-o', join(dir, 'no-such-dir', 'out.svg')])).err).toMatch(/: cannot write: no such file or directory \(ENOENT\)\n$/);
    const latin = join(dir, 'latin1.x3d');
    writeFileSync(latin, Buffer.from([0x3c, 0x58, 0x33, 0x44, 0x3e, 0xe9, 0x3c, 0x2f, 0x58, 0x33, 0x44, 0x3e]));
    expect((await run([latin])).err).toBe(`${latin}:1:6: byte 0xE9 is not UTF-8 text (a file in another encoding must say so in <?xml … encoding="…"?>)\n`);
  });

  it('gives the seed translator\'s polygon counts with --tessellation seed', async () => {
    // flat: one SVG polygon per polygon drawn (Gouraud shading may cut some into pieces)
    const r = (await run(['scenes/timing-cone.x3d', '-t', 'seed', '--stats', '--shading', 'flat']));
    expect(r.err).toMatch(/^scenes\/timing-cone\.x3d: 32 polygons in, (\d+) back-facing, 0 outside the view \(0 of 1 shapes whole\), 0 hidden \(0 shapes\), 0 clipped, (\d+) drawn; 0 clusters/);
    const [, back, drawn] = /(\d+) back-facing.* (\d+) drawn/.exec(r.err)!;
    expect(Number(back) + Number(drawn)).toBe(32);
    expect(polygonsOf(r.out)).toHaveLength(Number(drawn));
    expect((await run(['scenes/seed.x3d', '-t', '2'])).code).toBe(2);
  });

  it('shades with gradients by default, flat on request, and refuses unknown shading', async () => {
    const gouraud = (await run(['scenes/seed.x3d'])).out, flat = (await run(['scenes/seed.x3d', '--shading', 'flat'])).out;
    expect(gouraud).toMatch(/<linearGradient id="x3d[0-9a-z]+-\d+" gradientUnits="userSpaceOnUse"/);
    expect(gouraud).toMatch(/fill="url\(#x3d[0-9a-z]+-\d+\)"/);
    expect(flat).not.toMatch(/linearGradient|url\(/);
    const bad = (await run(['scenes/seed.x3d', '--shading', 'phong']));
    expect(bad.code).toBe(2);
    expect(bad.err).toMatch(/shading must be 'gouraud' or 'flat' \(got "phong"\)/);
    expect((await run(['scenes/seed.x3d', '--normals', 'mean'])).code).toBe(2);
    expect((await run(['scenes/seed.x3d', '--seam-overlap', 'x'])).code).toBe(2);
  });

  it('draws the regions and pen-and-ink styles with --style, and refuses an unknown one', async () => {
    const regions = (await run(['scenes/golf.x3d', '-s', 'regions', '--stats']));
    expect(regions.code).toBe(0);
    expect(regions.out).not.toContain('<polygon');
    expect(regions.out).toMatch(/<path d="M[^"]+Z" fill="#[0-9a-f]{6}"\/>/);
    expect(regions.err).toMatch(/\d+ regions \(\d+ polygons clipped by nearer ones\), 0 strokes/);
    const ink = (await run(['scenes/golf.x3d', '--style', 'pen-and-ink', '--seed', '3']));
    expect(ink.code).toBe(0);
    expect(ink.out).toContain('stroke-linecap="round"');
    expect(ink.out).not.toBe((await run(['scenes/golf.x3d', '--style', 'pen-and-ink'])).out);
    const bad = (await run(['scenes/golf.x3d', '--style', 'sketch']));
    expect(bad.code).toBe(2);
    expect(bad.err).toMatch(/style must be one of 'shaded', 'regions', 'pen-and-ink' \(got "sketch"\)/);
    expect((await run(['scenes/golf.x3d', '--style', 'pen-and-ink', '--seed', 'x'])).code).toBe(2);
  });

  it('runs as an installed command (bin/x3d-svg.js on the built package)', async () => {
    const out = join(dir, 'bin.svg');
    execFileSync(process.execPath, ['bin/x3d-svg.js', 'scenes/seed.x3d', '-o', out]);
    expect(readFileSync(out, 'utf8')).toBe((await run(['scenes/seed.x3d'])).out);
    const bad = spawnSync(process.execPath, ['bin/x3d-svg.js', join(dir, 'bad.x3d')], { encoding: 'utf8' });
    expect(bad.status).toBe(1);
    expect(bad.stdout).toBe('');
  });
});
