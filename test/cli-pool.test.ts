// The command's batch runs: many files into -d DIR, --turntable views, and
// the threads that draw them (-j). A picture must not depend on which
// thread drew it, a bad file must cost its own pictures and nothing else,
// and no run — failed, crashed or interrupted — may leave a partial file.
// The workers run the built dist/cli/worker.js (`npm test` builds first).
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { spheres } from '../bench/scenes.mjs';
import { describe, expect, it } from 'vitest';
import { main, type CliIO } from '../src/cli/main.js';
import { turntableCamera } from '../src/cli/frame.js';
import { duration, shorten } from '../src/cli/pool.js';
import { cameraFor } from '../src/render.js';
import { renderSvgFrom, renderToString } from '../src/render-to-string.js';
import { SceneState } from '../src/scene/state.js';
import { parseX3D } from '../src/x3d/parse.js';

async function run(args: string[], io: Partial<CliIO> = {}): Promise<{ code: number; out: string; err: string }> {
  let out = '', err = '';
  const code = await main(args, { stdout: (t) => { out += t; }, stderr: (t) => { err += t; }, ...io });
  return { code, out, err };
}

/** A run with X3DSVG_WORKER_FAULT set, which the workers read when they start. */
async function withFault(fault: string, args: string[]): ReturnType<typeof run> {
  process.env.X3DSVG_WORKER_FAULT = fault;
  try {
    return await run(args);
  } finally {
    delete process.env.X3DSVG_WORKER_FAULT;
  }
}

const root = mkdtempSync(join(tmpdir(), 'x3d-svg-pool-'));
let dirs = 0;
const fresh = (): string => join(root, `run${dirs++}`);
const file = (name: string, text: string): string => {
  const p = join(root, name);
  writeFileSync(p, text);
  return p;
};
const seed = file('seed.x3d', readFileSync('scenes/seed.x3d', 'utf8'));
const golf = file('golf.x3d', readFileSync('scenes/golf.x3d', 'utf8'));
const bad = file('bad.x3d', '<X3D>\n<Scene>\n<Shape>\n</Scene>\n</X3D>\n');
const warn = file('warn.x3d', '<X3D><Scene>\n<Shape><Sphere radius="abc"/></Shape>\n</Scene></X3D>');
const missing = join(root, 'missing.x3d');

// 78 spheres make about 10,000 polygons, enough that a frame takes a while
const heavy = file('heavy.x3d', spheres(78));

const SUMMARY = /^(\d+) frames? from (\d+) files? in \d+\.\d\d s \(\d+\.\d frames\/s, (\d+) threads?(?:, (\d+) by workers)?\): (\d+) drawn(?:; (\d+) failed)?\n$/;
/** The summary line (the last line of standard error), taken apart. */
function summary(err: string): { frames: number; files: number; threads: number; drawn: number; failed: number; byWorkers?: number } {
  const last = err.slice(err.lastIndexOf('\n', err.length - 2) + 1);
  const m = SUMMARY.exec(last);
  if (!m) throw new Error(`no summary line at the end of:\n${err}`);
  return {
    frames: Number(m[1]), files: Number(m[2]), threads: Number(m[3]), drawn: Number(m[5]), failed: Number(m[6] ?? 0),
    ...(m[4] !== undefined ? { byWorkers: Number(m[4]) } : {}),
  };
}

const single = async (args: string[]): Promise<string> => {
  let out = '';
  const code = await main(args, { stdout: (t) => { out += t; }, stderr: () => {} });
  expect(code).toBe(0);
  return out;
};
const escape = (s: string): string => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
const pictures = (dir: string): Record<string, string> =>
  Object.fromEntries(readdirSync(dir).sort().map((f) => [f, readFileSync(join(dir, f), 'utf8')]));

describe('x3d-svg on many files (-d)', () => {
  it('writes each input as DIR/NAME.svg, reports a malformed and a missing file, and draws the rest', async () => {
    const out = fresh();
    const r = await run([seed, bad, missing, warn, golf, '-d', out, '-j', '2']);
    expect(r.code).toBe(1);
    expect(r.out).toBe('');
    const lines = r.err.split('\n');
    expect(lines).toContainEqual(expect.stringMatching(new RegExp(`^${escape(bad)}:4:\\d+: malformed XML: `)));
    expect(lines).toContain(`${missing}: cannot read: no such file or directory (ENOENT)`);
    expect(lines).toContain(`${warn}:2:8: warning: field 'radius' of <Sphere>: "abc" is not a finite number (SFFloat); the default 1 is used`);
    expect(summary(r.err)).toMatchObject({ frames: 5, files: 5, threads: 2, drawn: 3, failed: 2 });
    // nothing for the bad ones, no temporary files, and each picture the single-file command's
    expect(readdirSync(out).sort()).toEqual(['golf.svg', 'seed.svg', 'warn.svg']);
    for (const f of [seed, warn, golf]) {
      expect(readFileSync(join(out, f.slice(root.length + 1).replace('.x3d', '.svg')), 'utf8')).toBe(await single([f]));
    }
  });

  it('gives the same files from one thread and from two, and applies every flag to every file', async () => {
    const flags = ['--width', '320', '--height', '200', '--shading', 'flat', '-p', '2', '--background', 'none'];
    const a = fresh(), b = fresh();
    expect((await run([seed, golf, warn, ...flags, '-d', a, '-j', '1'])).code).toBe(0);
    expect((await run([seed, golf, warn, ...flags, '-d', b, '-j', '2'])).code).toBe(0);
    expect(pictures(b)).toEqual(pictures(a));
    expect(pictures(a)['golf.svg']).toBe(await single([golf, ...flags]));
    expect(pictures(a)['seed.svg']).toMatch(/^<svg [^>]*width="320" height="200"/);
  });

  it('keeps a failed file\'s previous picture, and reports a picture it cannot write without losing the others', async () => {
    const out = fresh();
    mkdirSync(join(out, 'golf.svg'), { recursive: true }); // a directory where the picture should go
    writeFileSync(join(out, 'bad.svg'), 'previous picture');
    const r = await run([seed, bad, golf, '-d', out, '-j', '2']);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(new RegExp(`^${escape(join(out, 'golf.svg'))}: cannot write: `, 'm'));
    expect(readFileSync(join(out, 'bad.svg'), 'utf8')).toBe('previous picture');
    expect(readFileSync(join(out, 'seed.svg'), 'utf8')).toBe(await single([seed]));
    expect(readdirSync(out).sort()).toEqual(['bad.svg', 'golf.svg', 'seed.svg']);
    expect(summary(r.err).failed).toBe(2);
  });

  it('reads standard input for an input of -, as DIR/stdin.svg, the same as the file it came from', async () => {
    const out = fresh();
    const text = readFileSync(seed, 'utf8');
    const r = await run(['-', golf, '--turntable', '2', '-d', out, '-j', '2'], { stdin: () => text });
    expect(r.code).toBe(0);
    expect(readdirSync(out).sort()).toEqual(['golf-0.svg', 'golf-1.svg', 'stdin-0.svg', 'stdin-1.svg']);
    const alone = fresh();
    expect((await run([seed, '--turntable', '2', '-d', alone, '-j', '1'])).code).toBe(0);
    expect(readFileSync(join(out, 'stdin-1.svg'), 'utf8')).toBe(readFileSync(join(alone, 'seed-1.svg'), 'utf8'));
    const bad = await run(['-', '-d', fresh()], { stdin: () => '<X3D>\n<Scene>\n<Shape>\n</Scene>\n</X3D>\n' });
    expect(bad.err).toMatch(/^stdin:4:1: malformed XML: /);
    expect((await run(['-', '-', '-d', fresh()], { stdin: () => text })).err).toBe("x3d-svg: standard input is read once: give '-' once\n");
  });

  it('reports a scene the renderer refuses (past --max-polygons) against its file, and draws the others', async () => {
    const out = fresh();
    const r = await run([heavy, seed, '--max-polygons', '5000', '-d', out, '-j', '2']);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(new RegExp(`^${escape(heavy)}: the scene needs more than 5,000 polygons in this view; the limit is maxPolygons`, 'm'));
    expect(readdirSync(out)).toEqual(['seed.svg']);
  });

  it('prints --stats per picture, and -q keeps the warnings back but not the errors', async () => {
    const r = await run([warn, bad, '-d', fresh(), '-q', '--stats']);
    expect(r.err).not.toMatch(/warning/);
    expect(r.err).toMatch(new RegExp(`^${escape(warn)}: \\d+ polygons in, `, 'm'));
    expect(r.err).toMatch(/malformed XML/);
  });
});

describe('x3d-svg --turntable', () => {
  it('writes N views as NAME-k.svg, the same from one thread and two, view 0 the file\'s own view', async () => {
    const a = fresh(), b = fresh();
    const one = await run([seed, '--turntable', '8', '-d', a, '-j', '1']);
    const two = await run([seed, '--turntable', '8', '-d', b, '-j', '2']);
    expect([one.code, two.code]).toEqual([0, 0]);
    expect(summary(one.err)).toEqual({ frames: 8, files: 1, threads: 1, drawn: 8, failed: 0 });
    expect(summary(two.err)).toMatchObject({ frames: 8, files: 1, threads: 2, failed: 0 });
    const views = pictures(a);
    expect(Object.keys(views)).toEqual(['seed-0.svg', 'seed-1.svg', 'seed-2.svg', 'seed-3.svg', 'seed-4.svg', 'seed-5.svg', 'seed-6.svg', 'seed-7.svg']);
    expect(pictures(b)).toEqual(views);
    expect(views['seed-0.svg']).toBe(await single([seed]));
    expect(new Set(Object.values(views)).size).toBe(8);
  });

  it('draws each view as renderSvgFrom does for that camera from a fresh parse, whichever thread drew the views before it', async () => {
    const out = fresh();
    const options = { width: 300, height: 240 };
    expect((await run([golf, '--turntable', '5', '--width', '300', '--height', '240', '-d', out, '-j', '2'])).code).toBe(0);
    const text = readFileSync(golf, 'utf8');
    for (let k = 0; k < 5; k++) {
      // a fresh parse and state for each view: nothing carried over from another frame
      const state = new SceneState(parseX3D(text, { file: golf, parser: 'xml' }));
      const expected = renderSvgFrom(state, turntableCamera(state, cameraFor(state), k, 5), options).svg;
      expect(readFileSync(join(out, `golf-${k}.svg`), 'utf8'), `view ${k}`).toBe(expected);
    }
    expect(readFileSync(join(out, 'golf-0.svg'), 'utf8')).toBe(renderToString(text, { ...options, parser: 'xml' }));
  });

  it('gives the same pen-and-ink views from one thread and two', async () => {
    const a = fresh(), b = fresh();
    const flags = ['--turntable', '4', '--style', 'pen-and-ink', '--seed', '5', '--width', '200', '--height', '150'];
    expect((await run([seed, ...flags, '-d', a, '-j', '1'])).code).toBe(0);
    expect((await run([seed, ...flags, '-d', b, '-j', '2'])).code).toBe(0);
    expect(pictures(b)).toEqual(pictures(a));
  });

  it('pads view numbers to the width of the last, and fails every view of a bad file with one message', async () => {
    const out = fresh();
    const r = await run([warn, bad, '--turntable', '12', '-d', out, '-j', '2']);
    expect(r.code).toBe(1);
    expect(readdirSync(out)).toEqual(Array.from({ length: 12 }, (_, k) => `warn-${String(k).padStart(2, '0')}.svg`));
    expect(r.err.match(/malformed XML/g)).toHaveLength(1);
    expect(r.err.match(/warning: /g)).toHaveLength(1);
    expect(summary(r.err)).toMatchObject({ frames: 24, files: 2, threads: 2, drawn: 12, failed: 12 });
  });

  it('turns about the vertical through the scene\'s centre: same height, same distance, the far side at half way', () => {
    const state = new SceneState(parseX3D(readFileSync(seed, 'utf8'), { parser: 'xml' }));
    const base = cameraFor(state), b = state.bounds();
    const at = (k: number, n: number) => turntableCamera(state, base, k, n);
    const flat = (c: { position: Float64Array }) => Math.hypot(c.position[0]! - b[0]!, c.position[2]! - b[2]!);
    /** How far the line of sight passes beside the centre's vertical, seen from above. */
    const miss = (c: typeof base) => {
      const f = c.forward(new Float64Array(3)), x = b[0]! - c.position[0]!, z = b[2]! - c.position[2]!;
      return (f[0]! * z - f[2]! * x) / Math.hypot(f[0]!, f[2]!);
    };
    expect(at(0, 8).position).toEqual(base.position);
    expect(at(0, 8).orientation).toEqual(base.orientation);
    for (let k = 1; k < 8; k++) {
      const c = at(k, 8);
      expect(c.position[1]).toBeCloseTo(base.position[1]!, 9);
      expect(flat(c)).toBeCloseTo(flat(base), 9);
      // the scene turns as a whole: the camera's aim relative to the centre stays
      expect(miss(c)).toBeCloseTo(miss(base), 9);
      expect(c.forward(new Float64Array(3))[1]).toBeCloseTo(base.forward(new Float64Array(3))[1]!, 9);
    }
    const half = at(4, 8);
    expect(half.position[0]! - b[0]!).toBeCloseTo(-(base.position[0]! - b[0]!), 9);
    expect(half.position[2]! - b[2]!).toBeCloseTo(-(base.position[2]! - b[2]!), 9);
    // a quarter turn moves the camera to the scene's left (as dragging the picture to the right does)
    expect(at(2, 8).position[0]! - b[0]!).toBeLessThan(0);
  });

  it('gives byte for byte the same views when a worker draws some of them', async () => {
    // frames heavy enough (10k polygons) that the worker is ready before this thread has drawn them all
    const a = fresh(), b = fresh();
    expect((await run([heavy, '--turntable', '6', '--width', '256', '--height', '256', '-d', a, '-j', '1'])).code).toBe(0);
    const two = await run([heavy, '--turntable', '6', '--width', '256', '--height', '256', '-d', b, '-j', '2']);
    expect(two.code).toBe(0);
    expect(summary(two.err).byWorkers).toBeGreaterThan(0);
    expect(pictures(b)).toEqual(pictures(a));
  }, 60_000);
});

describe('x3d-svg batch usage', () => {
  it('refuses bad usage with exit code 2 before reading or writing anything', async () => {
    const out = fresh();
    const cases: [string[], string][] = [
      [[seed, golf], 'x3d-svg: several input files need -d DIR, the directory for their pictures\n'],
      [[seed, golf, '-o', join(out, 'x.svg')], 'x3d-svg: -o names one output file: several input files need -d DIR instead\n'],
      [[seed, '--turntable', '8'], 'x3d-svg: --turntable needs -d DIR, the directory for its views\n'],
      [[seed, '--turntable', '8', '-o', join(out, 'x.svg')], 'x3d-svg: --turntable writes a file per view: give -d DIR, not -o\n'],
      [[seed, '-d', out, '-o', join(out, 'x.svg')], 'x3d-svg: give -o FILE or -d DIR, not both\n'],
      [['-d', out], 'x3d-svg: expected input files to draw into -d DIR, got none\n'],
      [[seed, '-d', out, '-j', '0'], "x3d-svg: --jobs expects a whole number of threads 1–1024, got '0'\n"],
      [[seed, '-d', out, '-j', 'many'], "x3d-svg: --jobs expects a whole number of threads 1–1024, got 'many'\n"],
      [[seed, '-j', '2'], 'x3d-svg: -j sets the threads of a batch: it needs -d DIR\n'],
      [[seed, '-d', out, '--turntable', '0'], "x3d-svg: --turntable expects a whole number of views 1–100000, got '0'\n"],
      [[seed, join('scenes', 'seed.x3d'), '-d', out], `x3d-svg: ${seed} and ${join('scenes', 'seed.x3d')} would both be written to ${join(out, 'seed.svg')}\n`],
      [[seed, '-d', out, '--style', 'sketch'], 'x3d-svg: style must be one of \'shaded\', \'regions\', \'pen-and-ink\' (got "sketch")\n'],
      [[seed, '-d', out, '--width', '0'], 'x3d-svg: width must be a positive number of pixels (got 0)\n'],
    ];
    for (const [args, message] of cases) {
      const r = await run(args);
      expect({ args, code: r.code, err: r.err }).toEqual({ args, code: 2, err: message });
    }
    expect(existsSync(out)).toBe(false);
  });

  it('counts a frame that failed as failed, not drawn, and leaves no directory behind when nothing was drawn', async () => {
    const out = fresh();
    const r = await run([seed, '-d', out, '-v', 'Nope']);
    expect(r.code).toBe(1);
    expect(r.err.split('\n')[0]).toBe(`${seed}: no Viewpoint has description or DEF 'Nope'`);
    expect(r.err).toMatch(/^1 frame from 1 file in \d+\.\d\d s \(0\.0 frames\/s, 1 thread\): 0 drawn; 1 failed\n$/m);
    expect(summary(r.err)).toMatchObject({ frames: 1, drawn: 0, failed: 1 });
    expect(existsSync(out)).toBe(false);
    // a directory that was there before stays, and so does what was in it
    mkdirSync(out);
    writeFileSync(join(out, 'keep.txt'), 'kept');
    const again = await run([seed, golf, '--turntable', '2', '-d', join(out, 'new', 'deeper'), '-v', 'Nope', '-j', '2']);
    expect(summary(again.err)).toMatchObject({ frames: 4, drawn: 0, failed: 4 });
    expect(readdirSync(out)).toEqual(['keep.txt']);
  });

  it('fails a file without the Viewpoint asked for, and draws the files that have it', async () => {
    const out = fresh();
    const r = await run([seed, golf, '-v', '1', '-d', out]);
    expect(r.code).toBe(1);
    expect(r.err).toContain(`${seed}: the scene has 1 Viewpoint(s); there is no number 1\n`);
    expect(readdirSync(out)).toEqual(['golf.svg']);
  });
});

describe('x3d-svg batch output', () => {
  it('ends with one summary line and no bar when standard error is not a terminal', async () => {
    const r = await run([seed, golf, '--turntable', '3', '-d', fresh(), '-j', '2']);
    expect(r.err).toMatch(SUMMARY);
    expect(r.err).not.toMatch(/\r|\[#|\x1b/);
    expect(r.err.split('\n')).toHaveLength(2);
  });

  it('draws a progress bar in place on a terminal, clears it for messages, and ends with the summary', async () => {
    const r = await run([seed, bad, '--turntable', '6', '-d', fresh(), '-j', '2'], { tty: true, columns: 100 });
    expect(r.err.startsWith('\r[....................] 0/12 frames\x1b[K')).toBe(true);
    expect(r.err).toMatch(/\r\[#{20}\] 12\/12 frames · 6 failed · \d+\.\d frames\/s\x1b\[K/);
    // a message wipes the bar first, so it never lands on the bar's line
    expect(r.err).toMatch(/\r\x1b\[K[^\r\n]*bad\.x3d:4:\d+: malformed XML/);
    const last = r.err.slice(r.err.lastIndexOf('\r') + 1);
    expect(last.replace('\x1b[K', '')).toMatch(SUMMARY);
  });
});

describe('x3d-svg progress bar', () => {
  /** The bar's drawings: each \r…\x1b[K on standard error, without those. */
  const bars = (err: string): string[] => [...err.matchAll(/\r([^\r\n\x1b]+)\x1b\[K/g)].map((m) => m[1]!);

  it('shows the file being drawn and the time left at the mean time per frame so far', async () => {
    // drawn after every frame, so what it shows does not hang on how fast the machine is
    const r = await run([seed, golf, '--turntable', '4', '-d', fresh(), '-j', '1'], { tty: true, columns: 200, redrawMs: 0 });
    expect(r.code).toBe(0);
    const lines = bars(r.err);
    const during = lines.filter((l) => / left · /.test(l));
    expect(during.length).toBeGreaterThan(0);
    for (const l of during) {
      const m = /^\[[#.]{20}\] (\d)\/8 frames · (\d+\.\d) frames\/s · (\d+) s left · (.+)$/.exec(l);
      expect(m, l).not.toBeNull();
      const [done, rate, left, name] = [Number(m![1]), Number(m![2]), Number(m![3]), m![4]!];
      expect([seed, golf]).toContain(name);
      // the frames to go at the mean time a frame has taken: (8 - done) / rate, give or take the rounding
      // (the rate is shown to 0.05 either way, the time rounded up to a second)
      expect(Math.abs(left - (8 - done) / rate)).toBeLessThanOrEqual(1 + ((8 - done) * 0.05) / (rate * (rate - 0.05)));
    }
    // the name is the frame's being drawn: the seed's four views first, then the golf ball's
    for (const l of during) expect(l.endsWith(Number(/\] (\d)\//.exec(l)![1]) < 4 ? seed : golf), l).toBe(true);
    // the last drawing, all done, has neither
    expect(lines.at(-1)).toMatch(/^\[#{20}\] 8\/8 frames · \d+\.\d frames\/s$/);
  });

  it('fits the terminal: the name shortened from the left or left out, then the speed, then the time left', async () => {
    for (const columns of [80, 50, 40, 20]) {
      const r = await run([seed, golf, bad, '--turntable', '3', '-d', fresh(), '-j', '1'], { tty: true, columns, redrawMs: 0 });
      const lines = bars(r.err);
      expect(lines.length).toBeGreaterThan(2);
      for (const l of lines) expect([...l].length, l).toBeLessThanOrEqual(columns - 1);
      const during = lines.slice(1, -1);
      if (columns === 80) expect(during.some((l) => / s left · …[^ ]*(seed|golf|bad)\.x3d$/.test(l)), during.join('\n')).toBe(true);
      if (columns === 50) {
        expect(during.every((l) => /^\[[#.]{20}\] \d\/9 frames( · \d failed)?( · \d+ s left)?$/.test(l)), during.join('\n')).toBe(true);
        expect(during.some((l) => / s left$/.test(l))).toBe(true);
      }
      if (columns === 40) expect(during.every((l) => /^\[[#.]{20}\] \d\/9 frames$/.test(l)), during.join('\n')).toBe(true);
      if (columns === 20) expect(lines.every((l) => /^\[[#.]{5,6}\] \d\/9 frames$/.test(l)), lines.join('\n')).toBe(true);
    }
  });

  it('says durations as a person would, and shortens names keeping their ends', () => {
    expect([0, 0.2, 59, 59.5, 60, 65, 3599, 3600, 7620].map(duration)).toEqual(['0 s', '1 s', '59 s', '1 min 00 s', '1 min 00 s', '1 min 05 s', '59 min 59 s', '1 h 00 min', '2 h 07 min']);
    expect(shorten('scenes/seed.x3d', 40)).toBe('scenes/seed.x3d');
    expect(shorten('scenes/seed.x3d', 10)).toBe('…/seed.x3d');
    expect([...shorten('scènes/séed.x3d', 8)]).toHaveLength(8);
  });
});

describe('x3d-svg worker threads', () => {
  // The heavy scene's 12 views keep this thread busy long enough that the
  // worker, once started, is sure to be handed some of them.
  for (const [fault, reason] of [['crash', 'the worker thread stopped: fault injected for heavy.x3d'], ['exit', 'the worker thread exited \\(code 3\\)']] as const) {
    it(`reports a frame whose worker ${fault === 'crash' ? 'throws' : 'exits'} against its file, replaces the worker and finishes the rest`, async () => {
      const out = fresh();
      const r = await withFault(`${fault}:heavy.x3d`, [heavy, seed, '--turntable', '12', '-d', out, '-j', '2']);
      expect(r.code).toBe(1);
      const crashes = [...r.err.matchAll(new RegExp(`^${escape(heavy)}: view (\\d+) of 12: internal error: ${reason}$`, 'gm'))].map((m) => Number(m[1]));
      expect(crashes.length).toBeGreaterThan(0);
      expect(summary(r.err)).toMatchObject({ frames: 24, files: 2, threads: 2, drawn: 24 - crashes.length, failed: crashes.length });
      const written = readdirSync(out);
      expect(written).toHaveLength(24 - crashes.length);
      for (const k of crashes) expect(written).not.toContain(`heavy-${String(k).padStart(2, '0')}.svg`);
      // every seed view, drawn by whichever thread, as one thread draws it
      const alone = fresh();
      expect((await run([seed, '--turntable', '12', '-d', alone, '-j', '1'])).code).toBe(0);
      for (const [name, svg] of Object.entries(pictures(alone))) expect(readFileSync(join(out, name), 'utf8')).toBe(svg);
    });
  }

  it('leaves only whole pictures when the run is interrupted', async () => {
    const out = fresh();
    const child = spawn(process.execPath, ['bin/x3d-svg.js', heavy, '--turntable', '200', '-d', out, '-j', '2'], { stdio: ['ignore', 'ignore', 'pipe'] });
    let err = '';
    child.stderr.on('data', (d: Buffer) => { err += d.toString(); });
    const done = new Promise<number | null>((resolve) => child.on('exit', (code) => resolve(code)));
    for (let i = 0; i < 600 && !(existsSync(out) && readdirSync(out).filter((f) => f.endsWith('.svg')).length >= 3); i++) {
      await new Promise((resolve) => setTimeout(resolve, 10));
    }
    child.kill('SIGINT');
    expect(await done).toBe(130);
    expect(err).toMatch(/^interrupted: \d+ of 200 frames from 1 file in /m);
    const files = readdirSync(out);
    expect(files.length).toBeGreaterThan(0);
    expect(files.length).toBeLessThan(200);
    for (const f of files) {
      expect(f).toMatch(/^heavy-\d{3}\.svg$/);
      expect(readFileSync(join(out, f), 'utf8').endsWith('</svg>\n')).toBe(true);
    }
  });
});
