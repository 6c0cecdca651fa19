import { execFileSync, spawnSync } from 'node:child_process';
import { closeSync, existsSync, mkdtempSync, openSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { editDistance, main, nearestOption } from '../src/cli/main.js';
import { polygonsOf } from './helpers/svg.js';

async function run(args: string[], stdin?: string | Uint8Array): Promise<{ code: number; out: string; err: string }> {
  let out = '', err = '';
  const code = await main(args, {
    stdout: (t) => { out += t; }, stderr: (t) => { err += t; }, ...(stdin !== undefined ? { stdin: async () => stdin } : {}),
  });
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
    expect(flat).not.toMatch(/linearGradient|fill="url\(/);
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

  it('reads standard input for an input of -, named stdin in its messages', async () => {
    const scene = readFileSync('scenes/timing-cone.x3d', 'utf8');
    expect((await run(['-'], scene)).out).toBe((await run(['scenes/timing-cone.x3d'])).out);
    const out = join(dir, 'from-stdin.svg');
    const warned = await run(['-', '-o', out], '<X3D><Scene>\n<Shape>\n  <Box size="1 1 x"/></Shape>\n</Scene></X3D>');
    expect(warned.code).toBe(0);
    expect(warned.err).toBe('stdin:3:3: warning: field \'size\' of <Box>: "x" is not a finite number (SFVec3f); the default "2 2 2" is used\n');
    expect(polygonsOf(readFileSync(out, 'utf8')).length).toBeGreaterThan(0);
    const bad = await run(['-', '-o', join(dir, 'never-stdin.svg')], '<X3D>\n<Scene>\n<Shape>\n</Scene>\n</X3D>\n');
    expect(bad.code).toBe(1);
    expect(bad.err).toMatch(/^stdin:4:1: malformed XML: /);
    expect(existsSync(join(dir, 'never-stdin.svg'))).toBe(false);
    // its Inlines are relative to the working directory
    const inlined = await run(['-'], '<X3D><Scene><Inline url=\'"scenes/timing-cone.x3d"\'/></Scene></X3D>');
    expect(inlined.err).toBe('');
    expect(polygonsOf(inlined.out).length).toBeGreaterThan(0);
    expect((await run(['-', '--max-bytes', '10'], scene)).err).toBe('stdin: the file is more than 10 bytes long (the limit maxBytes) (--max-bytes raises it)\n');
    expect((await run(['-'], new Uint8Array([0x3c, 0x58, 0xe9]))).err).toMatch(/^stdin:1:3: byte 0xE9 is not UTF-8 text/);
  });

  it('reads standard input itself when run as a command', () => {
    const scene = readFileSync('scenes/timing-cone.x3d', 'utf8');
    const r = spawnSync(process.execPath, ['bin/x3d-svg.js', '-'], { input: scene, encoding: 'utf8' });
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(execFileSync(process.execPath, ['bin/x3d-svg.js', 'scenes/timing-cone.x3d'], { encoding: 'utf8' }));
    const big = spawnSync(process.execPath, ['bin/x3d-svg.js', '-', '--max-bytes', '100'], { input: scene, encoding: 'utf8' });
    expect(big.status).toBe(1);
    expect(big.stderr).toBe('stdin: the file is more than 100 bytes long (the limit maxBytes) (--max-bytes raises it)\n');
    // an endless input stops at the limit
    const zero = openSync('/dev/zero', 'r');
    try {
      const endless = spawnSync(process.execPath, ['bin/x3d-svg.js', '-', '--max-bytes', '1000000'], { stdio: [zero, 'pipe', 'pipe'], encoding: 'utf8', timeout: 20_000 });
      expect(endless.status).toBe(1);
      expect(endless.stderr).toBe('stdin: the file is more than 1,000,000 bytes long (the limit maxBytes) (--max-bytes raises it)\n');
    } finally {
      closeSync(zero);
    }
  });

  it('names the option an unknown one most likely meant, in one line, with exit code 2', async () => {
    const cases: [string[], string][] = [
      [['--widht', '300'], "x3d-svg: unknown option '--widht'; did you mean '--width'?\n"],
      [['--hieght=300'], "x3d-svg: unknown option '--hieght'; did you mean '--height'?\n"],
      [['--vis', 'painter'], "x3d-svg: unknown option '--vis'; did you mean '--visibility'?\n"],
      [['-width', '300'], "x3d-svg: unknown option '-width'; did you mean '--width'?\n"],
      [['--formt', 'png'], "x3d-svg: unknown option '--formt'; did you mean '--format'?\n"],
      [['--max-byte', '9'], "x3d-svg: unknown option '--max-byte'; did you mean '--max-bytes'?\n"],
      [['--frobnicate'], "x3d-svg: unknown option '--frobnicate'; 'x3d-svg --help' lists the options\n"],
      [['-x'], "x3d-svg: unknown option '-x'; 'x3d-svg --help' lists the options\n"],
      [['--width'], "x3d-svg: --width needs a value; 'x3d-svg --help' lists the options\n"],
      [['--quiet=yes'], 'x3d-svg: --quiet takes no value\n'],
    ];
    for (const [args, message] of cases) {
      const r = await run(['scenes/seed.x3d', ...args]);
      expect({ args, code: r.code, err: r.err, out: r.out }).toEqual({ args, code: 2, err: message, out: '' });
    }
  });

  it('suggests among every long option the help lists, and only close ones', () => {
    // the flags parseArgs is given, as api-page.test.ts reads them
    const code = readFileSync('src/cli/main.ts', 'utf8');
    const flags = [.../options:\s*\{([\s\S]*?)\n {6}\},/.exec(code)![1]!.matchAll(/^\s*'?([a-z-]+)'?: \{ type:/gm)].map((m) => m[1]!);
    expect(flags.length).toBeGreaterThan(30);
    for (const f of flags) expect(nearestOption(f), f).toBe(f);
    expect(nearestOption('backgroud')).toBe('background');
    expect(nearestOption('stat')).toBe('stats');
    expect(nearestOption('colour')).toBeNull();
    expect(nearestOption('xyz')).toBeNull();
    expect(editDistance('widht', 'width')).toBe(1);
    expect(editDistance('kitten', 'sitting')).toBe(3);
    expect(editDistance('', 'abc')).toBe(3);
  });
});

describe('x3d-svg command on every encoding', () => {
  const box = (color: string) => ({
    wrl: `#VRML V2.0 utf8\nShape { appearance Appearance { material Material { diffuseColor ${color} } } geometry Box {} }\n`,
    x3dv: `#X3D V3.3 utf8\nPROFILE Interchange\nShape { appearance Appearance { material Material { diffuseColor ${color} } } geometry Box {} }\n`,
    json: JSON.stringify({ X3D: { Scene: { '-children': [{ Shape: { '-appearance': { Appearance: { '-material': { Material: { '@diffuseColor': color.split(' ').map(Number) } } } }, '-geometry': { Box: {} } } }] } } }),
    x3d: `<X3D><Scene><Shape><Appearance><Material diffuseColor="${color}"/></Appearance><Box/></Shape></Scene></X3D>`,
  });

  it('a folder of .wrl, .x3dv, .json and gzip-compressed files, with -d: one picture each, the same picture', async () => {
    const sub = mkdtempSync(join(tmpdir(), 'x3d-svg-enc-'));
    const b = box('1 0 0');
    const inputs = [
      ['a.wrl', b.wrl], ['b.x3dv', b.x3dv], ['c.json', b.json], ['d.x3d', b.x3d],
      ['e.wrz', gzipSync(b.wrl)], ['f.x3dvz', gzipSync(b.x3dv)], ['g.x3dz', gzipSync(b.x3d)],
    ] as const;
    for (const [name, body] of inputs) writeFileSync(join(sub, name), body);
    const out = join(sub, 'out');
    const r = await run([...inputs.map(([n]) => join(sub, n)), '-d', out, '--quiet']);
    expect(r.code, r.err).toBe(0);
    const pictures = inputs.map(([n]) => readFileSync(join(out, `${n.replace(/\.[^.]+$/, '')}.svg`), 'utf8').replace(/<title>[^<]*<\/title>\n/, ''));
    expect(polygonsOf(pictures[0]!).length).toBeGreaterThan(0);
    for (const p of pictures) expect(p).toBe(pictures[3]);
  });

  it('a gzip file that inflates past --max-bytes stops there, and leaves no picture', async () => {
    const bomb = file('bomb.x3dz', '');
    writeFileSync(bomb, gzipSync(Buffer.alloc(4_000_000, 0x20)));
    const out = join(dir, 'bomb.svg');
    const r = await run([bomb, '-o', out, '--max-bytes', '1000000']);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/bomb\.x3dz: the file inflates to more than 1,000,000 bytes \(the limit maxBytes\)/);
    expect(existsSync(out)).toBe(false);
  });

  it('a ClassicVRML file that does not parse names its line and column', async () => {
    const bad = file('bad.x3dv', '#X3D V3.3 utf8\nShape {\n  geometry Box { size 1 2 }\n}\n');
    const r = await run([bad, '-o', join(dir, 'bad-classic.svg')]);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/bad\.x3dv:3:27: expected value 3 of 3 of field 'size' of 'Box' \(a number\), found '}'/);
  });
});
