// The command's PNG and PDF output: the format from --format or the
// output's extension, the bytes read back (a PNG's size and pixels, a
// PDF's page, shadings and fills), standard output, atomic writes, and
// the usage errors around them. Batches with workers run the built
// dist/cli/worker.js, as in cli-pool.test.ts.
import { existsSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { afterEach, describe, expect, it } from 'vitest';
import { main, type CliIO } from '../../src/cli/main.js';
import { formatOfPath } from '../../src/cli/formats.js';
import { operators, pdfText } from './pdf.js';

interface Run { code: number; out: string; bytes: Uint8Array; err: string }

async function run(args: string[], io: Partial<CliIO> = {}): Promise<Run> {
  let out = '', err = '';
  const chunks: Uint8Array[] = [];
  const code = await main(args, {
    stdout: (t) => { if (typeof t === 'string') out += t; else chunks.push(t); },
    stderr: (t) => { err += t; },
    ...io,
  });
  return { code, out, bytes: new Uint8Array(Buffer.concat(chunks)), err };
}

const dir = mkdtempSync(join(tmpdir(), 'x3d-svg-formats-'));
let n = 0;
const path = (name: string): string => join(dir, `${n++}-${name}`);
const file = (name: string, text: string): string => {
  const p = join(dir, name);
  writeFileSync(p, text);
  return p;
};

// a red unlit box in front of the camera on a blue-grey background
const red = file('red.x3d', `<X3D><Scene><Viewpoint position="0 0 6"/>
<Shape><Appearance><Material diffuseColor="0 0 0" emissiveColor="1 0 0"/></Appearance><Box size="2 2 2"/></Shape>
</Scene></X3D>`);
const bad = file('bad.x3d', '<X3D>\n<Scene>\n<Shape>\n</Scene>\n</X3D>\n');

const pixel = (png: PNG, x: number, y: number): number[] => {
  const i = (y * png.width + x) * 4;
  return [...png.data.subarray(i, i + 4)];
};

afterEach(() => { delete process.env.SOURCE_DATE_EPOCH; });

describe('x3d-svg PNG output', () => {
  it('writes a PNG for -o FILE.png: the picture\'s size, its background and the shape\'s colour where they are', async () => {
    const out = path('red.png');
    const r = await run([red, '-o', out, '--width', '320', '--height', '200', '--background', '#336699']);
    expect(r).toMatchObject({ code: 0, err: '', out: '' });
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([320, 200]);
    expect(pixel(png, 2, 2)).toEqual([0x33, 0x66, 0x99, 255]);
    const [R, G, B, A] = pixel(png, 160, 100);
    expect(R).toBeGreaterThan(250);
    expect(G! + B!).toBeLessThan(6);
    expect(A).toBe(255);
  });

  it('draws --scale device pixels per SVG pixel, and keeps a transparent background transparent', async () => {
    const out = path('scaled.PNG');
    expect((await run([red, '-o', out, '--width', '100', '--height', '60', '--scale', '2.5', '--background', 'none'])).code).toBe(0);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([250, 150]);
    expect(pixel(png, 0, 0)[3]).toBe(0);
    expect(pixel(png, 125, 75).slice(0, 3)).toEqual([255, 0, 0]);
  });

  it('writes the PNG\'s bytes to standard output with --format png, the same as to a file, but not to a terminal', async () => {
    const out = path('same.png');
    expect((await run([red, '-o', out])).code).toBe(0);
    const piped = await run([red, '--format', 'png']);
    expect(piped.code).toBe(0);
    expect(piped.out).toBe('');
    expect(Buffer.from(piped.bytes).equals(readFileSync(out))).toBe(true);
    expect((await run([red, '-f', 'png', '-o', '-'])).bytes).toEqual(piped.bytes);
    const tty = await run([red, '-f', 'png'], { stdoutTty: true });
    expect(tty.code).toBe(2);
    expect(tty.bytes).toHaveLength(0);
    expect(tty.err).toBe('x3d-svg: PNG bytes are not written to a terminal: give -o FILE, or send standard output to a file or a pipe\n');
    // the SVG may go to a terminal as it always has
    expect((await run([red], { stdoutTty: true })).out).toMatch(/^<svg /);
  });

  it('prints the size and time of the conversion with --stats', async () => {
    const r = await run([red, '-o', path('stats.png'), '--stats']);
    expect(r.err).toMatch(new RegExp(`^${red.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}: [\\d,]+ bytes of PNG; \\d+\\.\\d\\d ms to convert$`, 'm'));
  });
});

describe('x3d-svg PDF output', () => {
  it('writes one page of the picture\'s size, each gradient an axial shading, with the scene\'s title', async () => {
    const out = path('seed.pdf');
    expect((await run(['scenes/seed.x3d', '-o', out, '--width', '640', '--height', '480'])).code).toBe(0);
    const pdf = readFileSync(out);
    expect(pdf.subarray(0, 5).toString()).toBe('%PDF-');
    expect(pdf.subarray(-6).toString()).toBe('%%EOF\n');
    const { file: text, content } = pdfText(pdf);
    expect(text.match(/\/Type \/Page\b/g)).toHaveLength(1);
    expect(text).toMatch(/\/MediaBox \[0 0 480 360\]/); // 96 px to the inch
    const title = /\/Title (\d+) 0 R/.exec(text)![1];
    expect(text).toContain(`\n${title} 0 obj\n(Sphere, cone, box and cylinder)\nendobj`);
    const svg = (await run(['scenes/seed.x3d', '--width', '640', '--height', '480'])).out;
    // an axial shading for each element a gradient fills (a patch's gradient fills several)
    const ids = new Set([...svg.matchAll(/<linearGradient id="([^"]+)"/g)].map((m) => m[1]));
    const gradients = [...svg.matchAll(/fill="url\(#([^)]+)\)"/g)].filter((m) => ids.has(m[1])).length;
    expect(ids.size).toBeGreaterThan(100);
    expect(text.match(/\/ShadingType 2\b/g)).toHaveLength(gradients);
    // vector, not a picture of one
    expect(text).not.toMatch(/\/Subtype \/Image/);
    // a fill per element (a <path> of several polygons of one fill is one), and the background
    expect(operators(content, 'f')).toBe(svg.match(/<(polygon|path) /g)!.length + 1);
  });

  it('makes each visible area of the regions style one filled object', async () => {
    const svg = (await run(['scenes/golf.x3d', '-s', 'regions'])).out;
    const out = path('golf.pdf');
    expect((await run(['scenes/golf.x3d', '-s', 'regions', '-o', out])).code).toBe(0);
    const { content } = pdfText(readFileSync(out));
    const paths = svg.match(/<path /g)!.length, rects = svg.match(/<rect /g)!.length;
    expect(paths).toBeGreaterThan(10);
    // one fill per path (however many rings it has) and per background rectangle; nothing stroked or shaded
    expect(operators(content, 'f') + operators(content, 'f*')).toBe(paths + rects);
    expect(operators(content, 'm')).toBeGreaterThanOrEqual(paths);
    expect(operators(content, 'S') + operators(content, 'B') + operators(content, 'sh')).toBe(0);
  });

  it('turns hatching <pattern>s into tiling patterns', async () => {
    const out = path('hatching.pdf');
    expect((await run(['scenes/hatching.x3d', '-o', out])).code).toBe(0);
    const svg = (await run(['scenes/hatching.x3d'])).out;
    const { file: text } = pdfText(readFileSync(out));
    expect(svg.match(/<pattern /g)!.length).toBeGreaterThan(0);
    expect(text.match(/\/PatternType 1\b/g)!.length).toBeGreaterThanOrEqual(svg.match(/<pattern /g)!.length);
  });

  it('gives the same bytes for the same picture: a run\'s date (SOURCE_DATE_EPOCH when set) and a hash of the SVG as its ID', async () => {
    process.env.SOURCE_DATE_EPOCH = '1700000000';
    const a = (await run(['scenes/timing-cone.x3d', '-f', 'pdf'])).bytes;
    const b = (await run(['scenes/timing-cone.x3d', '-f', 'pdf'])).bytes;
    expect(a.length).toBeGreaterThan(1000);
    expect(Buffer.from(a).equals(Buffer.from(b))).toBe(true);
    const text = pdfText(a).file;
    const date = /\/CreationDate (\d+) 0 R/.exec(text)![1];
    expect(text).toContain(`\n${date} 0 obj\n(D:20231114221320Z)\nendobj`);
    const other = pdfText((await run(['scenes/timing-cone.x3d', '-f', 'pdf', '--width', '300'])).bytes).file;
    const id = (t: string): string => /\/ID \[<([0-9a-f]+)>/.exec(t)![1]!;
    expect(id(other)).not.toBe(id(text));
  });
});

describe('x3d-svg output formats', () => {
  it('takes the format from the output\'s extension, any case, else SVG', () => {
    expect(['a.svg', 'a.PNG', 'dir.pdf/a.Pdf', 'a.svgz', 'a', 'png'].map(formatOfPath)).toEqual(['svg', 'png', 'pdf', null, null, null]);
  });

  it('refuses a format that is not known, one that the file name contradicts, and --scale without PNG', async () => {
    const cases: [string[], string][] = [
      [[red, '-f', 'jpg'], "x3d-svg: --format expects svg, png or pdf, got 'jpg'\n"],
      [[red, '-o', join(dir, 'x.pdf'), '--format', 'png'], `x3d-svg: -o ${join(dir, 'x.pdf')} names a PDF file, but --format is png: give one or make them agree\n`],
      [[red, '-o', join(dir, 'x.svg'), '--scale', '2'], 'x3d-svg: --scale sets the pixels of a PNG; the output here is SVG (give --format png or -o FILE.png)\n'],
      [[red, '-f', 'pdf', '--scale', '2'], 'x3d-svg: --scale sets the pixels of a PNG; the output here is PDF (give --format png or -o FILE.png)\n'],
      [[red, '-f', 'png', '--scale', '0'], "x3d-svg: --scale expects a number of pixels above 0, got '0'\n"],
      [[red, '-f', 'png', '--scale', 'big'], "x3d-svg: --scale expects a number, got 'big'\n"],
      [[red, '-f', 'png', '--width', '5000', '--scale', '4'], 'x3d-svg: a PNG of 20000 × 2048 pixels cannot be made: each side must be 1–16384 pixels (--width, --height and --scale set them)\n'],
      [[red, '-d', join(dir, 'never'), '-f', 'png', '--scale', '0.0001'], 'x3d-svg: a PNG of 0 × 0 pixels cannot be made: each side must be 1–16384 pixels (--width, --height and --scale set them)\n'],
    ];
    for (const [args, message] of cases) {
      const r = await run(args);
      expect({ args, code: r.code, err: r.err }).toEqual({ args, code: 2, err: message });
    }
    expect(existsSync(join(dir, 'x.pdf')) || existsSync(join(dir, 'never'))).toBe(false);
    // an unknown extension is the user's own name for an SVG; -o x.txt -f png a PNG under that name
    const txt = path('picture.txt');
    expect((await run([red, '-o', txt])).code).toBe(0);
    expect(readFileSync(txt, 'utf8')).toMatch(/^<svg /);
    expect((await run([red, '-o', txt, '-f', 'png'])).code).toBe(0);
    expect(readFileSync(txt).subarray(1, 4).toString()).toBe('PNG');
  });

  it('writes atomically: a failed run leaves the last picture as it was, a good one no temporary file', async () => {
    const sub = path('atomic');
    const { mkdirSync } = await import('node:fs');
    mkdirSync(sub);
    for (const ext of ['png', 'pdf']) {
      const out = join(sub, `pic.${ext}`);
      writeFileSync(out, 'the last good picture');
      expect((await run([bad, '-o', out])).code).toBe(1);
      expect(readFileSync(out, 'utf8')).toBe('the last good picture');
      expect((await run([red, '-o', out])).code).toBe(0);
      expect(readFileSync(out).subarray(0, 4).toString('latin1')).toBe(ext === 'png' ? '\x89PNG' : '%PDF');
    }
    expect(readdirSync(sub).sort()).toEqual(['pic.pdf', 'pic.png']);
  });

  it('with -d, writes every picture in the --format given, from one thread or two the same bytes', async () => {
    process.env.SOURCE_DATE_EPOCH = '1700000000';
    const a = path('batch'), b = path('batch');
    const args = ['scenes/timing-cone.x3d', red, '--turntable', '3', '--width', '160', '--height', '120'];
    const one = await run([...args, '-d', a, '-f', 'pdf', '-j', '1']);
    const two = await run([...args, '-d', b, '-f', 'pdf', '-j', '2']);
    expect([one.code, two.code]).toEqual([0, 0]);
    const names = ['red-0.pdf', 'red-1.pdf', 'red-2.pdf', 'timing-cone-0.pdf', 'timing-cone-1.pdf', 'timing-cone-2.pdf'];
    expect(readdirSync(a).sort()).toEqual(names);
    expect(readdirSync(b).sort()).toEqual(names);
    for (const f of names) expect(readFileSync(join(b, f)).equals(readFileSync(join(a, f))), f).toBe(true);
    // view 0 is the single picture's PDF
    expect(readFileSync(join(a, 'red-0.pdf')).equals(Buffer.from((await run([red, '-f', 'pdf', '--width', '160', '--height', '120'])).bytes))).toBe(true);

    const png = path('batch');
    expect((await run([red, bad, '-d', png, '--format', 'png', '--scale', '2', '-j', '2'])).code).toBe(1);
    expect(readdirSync(png)).toEqual(['red.png']);
    const pic = PNG.sync.read(readFileSync(join(png, 'red.png')));
    expect([pic.width, pic.height]).toEqual([1024, 1024]);
  }, 60_000);
});
