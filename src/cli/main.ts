/**
 * The x3d-svg command: X3D file in, SVG file out.
 *
 *   x3d-svg input.x3d -o out.svg [--width W --height H --viewpoint N]
 *   x3d-svg scenes/*.x3d -d out/ [--turntable N] [-j N]
 *
 * Errors print as `file:line:column: message` and exit non-zero; the output
 * is written to a temporary file beside the target and renamed over it only
 * once complete, so a failed run never creates or truncates an output file.
 * With -d the command draws a batch — each file, or each of its turntable
 * views — on a pool of worker threads (pool.ts), and a bad file is
 * reported and skipped while the rest are drawn.
 */

import { readFileSync } from 'node:fs';
import { availableParallelism, constants } from 'node:os';
import { join, parse } from 'node:path';
import { parseArgs } from 'node:util';
import { Interrupted, fileIdentity, makeDirectory, readLimited, writeInterruptible } from './files.js';
import { fileProblem, parseWithInlines, problem, statsLines, warningLine, type FrameSettings, type FrameTask } from './frame.js';
import { runBatch } from './pool.js';
import { OptionError, limitOf, type NormalWeighting, type Style, type Shading, type TessellationOption, type Visibility } from '../options.js';
import { renderSvg, type StringOptions } from '../render-to-string.js';

import { decodeX3D } from '../x3d/decode.js';

const USAGE = `usage: x3d-svg INPUT.x3d [-o OUTPUT.svg] [options]
       x3d-svg INPUT.x3d... -d DIR [--turntable N] [-j N] [options]

Renders an X3D scene to a standalone SVG. Without -o, or with -o -, the SVG
goes to standard output. With -d, each input becomes DIR/NAME.svg (with
--turntable, DIR/NAME-00.svg, DIR/NAME-01.svg ...), drawn on several threads;
a file that fails is reported and the rest are still drawn (exit 1 at the end).

options:
  -o, --output FILE       where to write the SVG ('-' for standard output)
  -d, --output-dir DIR    write DIR/NAME.svg for each input (DIR is created)
      --turntable N       N views of each scene turning about the vertical,
                          view k at k*360/N degrees (needs -d)
  -j, --jobs N            worker threads that draw with -d (default: one per
                          core; 1: no workers, this thread draws)
      --width PX          picture width in pixels (default 512)
      --height PX         picture height in pixels (default 512)
  -v, --viewpoint N|TEXT  Viewpoint by number (0 = first) or description
  -t, --tessellation M    auto (default), seed, or a number of segments
      --tolerance PX      silhouette error allowed by auto tessellation (0.5)
      --visibility M      exact (default: right for intersecting shapes) or painter
      --shading M         gouraud (default: gradients) or flat
  -s, --style S           shaded (default), regions (each visible area once,
                          flat, one path per fill) or pen-and-ink
      --seed N            pen-and-ink: seed of the strokes' waviness (default 1)
      --seam-overlap PX   how far polygons reach under their neighbours (0.5; 0: off)
      --normals W         mesh vertex normals: max (default), angle, area or uniform
  -p, --precision D       decimals in coordinates (default 1)
      --background C      CSS colour behind the scene, or none (default: the
                          file's Background, else black; white for regions
                          and pen-and-ink)
      --max-polygons N    refuse a view of more polygons than this (default 1000000)
      --max-shapes N      refuse a scene that DEF/USE expands past N shapes (200000)
      --max-lights N      refuse a scene that DEF/USE expands past N lights (1024)
      --max-bytes N       refuse a file larger than N bytes (default 134217728)
      --max-values N      refuse a field of more than N values (default 16777216)
      --max-elements N    refuse a file of more than N elements (default 1000000)
      --max-depth N       refuse elements nested deeper than N (default 512)
      --max-files N       refuse a scene whose Inlines name more files (1000)
      --network           let Inlines read http and https files (default:
                          local files only)
  -q, --quiet             do not print warnings
      --stats             print polygon counts and timing to standard error
  -h, --help              show this help
      --version           show the version
`;

export interface CliIO {
  stdout: (text: string) => void;
  stderr: (text: string) => void;
  /** Standard error is a terminal, where a batch draws its progress bar (default process.stderr.isTTY; absent: no bar). */
  tty?: boolean;
  /** Its width in columns (default process.stderr.columns, else 80). */
  columns?: number;
}

const defaultIO: CliIO = {
  stdout: (t) => process.stdout.write(t),
  stderr: (t) => process.stderr.write(t),
  get tty() { return process.stderr.isTTY === true; },
  get columns() { return process.stderr.columns || 80; },
};

/**
 * A reader that stops reading (`x3d-svg scene.x3d | head -c 100`) ends the
 * command quietly, as Unix tools end on SIGPIPE (status 128 + 13), not with
 * a stack trace.
 */
function endQuietlyOnClosedPipes(): void {
  for (const stream of [process.stdout, process.stderr]) {
    stream.on('error', (e: NodeJS.ErrnoException) => {
      if (e.code === 'EPIPE') process.exit(128 + constants.signals.SIGPIPE);
      throw e;
    });
  }
}

class UsageError extends Error {}

/** A decimal number as a flag value: digits, a point, an exponent; not hex, not white space, not Infinity. */
const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

function number(name: string, v: string | undefined): number | undefined {
  if (v === undefined) return undefined;
  const n = Number(v);
  if (!DECIMAL.test(v) || !Number.isFinite(n)) throw new UsageError(`--${name} expects a number, got '${v}'`);
  return n;
}

function tessellation(v: string | undefined): TessellationOption | undefined {
  if (v === undefined || v === 'auto') return v === undefined ? undefined : 'auto';
  if (v === 'seed') return 'seed';
  const n = Number(v);
  if (!/^\d+$/.test(v) || n < 3 || n > 1024) {
    throw new UsageError(`--tessellation expects auto, seed or a whole number of segments 3–1024, got '${v}'`);
  }
  return { segments: n };
}

/** A whole-number flag value in [least, most]; `what` says what it counts. */
function whole(name: string, v: string | undefined, what: string, least: number, most: number): number | undefined {
  if (v === undefined) return undefined;
  const n = Number(v);
  if (!/^\d+$/.test(v) || n < least || n > most) {
    throw new UsageError(`--${name} expects a whole number of ${what} ${least}–${most}, got '${v}'`);
  }
  return n;
}

/** Most turntable views, and most threads: far past any use, short of an accident. */
const MAX_VIEWS = 100_000, MAX_JOBS = 1024;

/** A limit flag's value: a whole number from 1 (the library checks its own range again). */
const limit = (name: string, v: string | undefined): number | undefined => whole(name, v, 'items', 1, Number.MAX_SAFE_INTEGER);

/**
 * Runs the command; resolves to the exit code (0 ok, 1 bad input, 2 bad
 * usage, 128 + n when stopped by signal n).
 */
export async function main(argv: readonly string[], io: CliIO = defaultIO): Promise<number> {
  if (io === defaultIO) endQuietlyOnClosedPipes();
  let args;
  try {
    args = parseArgs({
      args: [...argv],
      allowPositionals: true,
      options: {
        output: { type: 'string', short: 'o' },
        'output-dir': { type: 'string', short: 'd' },
        turntable: { type: 'string' },
        jobs: { type: 'string', short: 'j' },
        width: { type: 'string' },
        height: { type: 'string' },
        viewpoint: { type: 'string', short: 'v' },
        tessellation: { type: 'string', short: 't' },
        tolerance: { type: 'string' },
        visibility: { type: 'string' },
        shading: { type: 'string' },
        style: { type: 'string', short: 's' },
        seed: { type: 'string' },
        'seam-overlap': { type: 'string' },
        normals: { type: 'string' },
        precision: { type: 'string', short: 'p' },
        background: { type: 'string' },
        'max-polygons': { type: 'string' },
        'max-shapes': { type: 'string' },
        'max-lights': { type: 'string' },
        'max-bytes': { type: 'string' },
        'max-values': { type: 'string' },
        'max-elements': { type: 'string' },
        'max-depth': { type: 'string' },
        'max-files': { type: 'string' },
        quiet: { type: 'boolean', short: 'q' },
        stats: { type: 'boolean' },
        network: { type: 'boolean' },
        help: { type: 'boolean', short: 'h' },
        version: { type: 'boolean' },
      },
    });
  } catch (e) {
    io.stderr(`x3d-svg: ${(e as Error).message}\n\n${USAGE}`);
    return 2;
  }
  const o = args.values;
  if (o.help) { io.stdout(USAGE); return 0; }
  if (o.version) { io.stdout(`x3d-svg ${VERSION}\n`); return 0; }
  const inputs = args.positionals, dir = o['output-dir'];
  if (dir === undefined) {
    if (o.turntable !== undefined) {
      return usage(io, o.output === undefined ? '--turntable needs -d DIR, the directory for its views'
        : '--turntable writes a file per view: give -d DIR, not -o');
    }
    if (o.jobs !== undefined) return usage(io, '-j sets the threads of a batch: it needs -d DIR');
    if (inputs.length > 1) {
      return usage(io, o.output === undefined ? 'several input files need -d DIR, the directory for their pictures'
        : '-o names one output file: several input files need -d DIR instead');
    }
    if (inputs.length !== 1) {
      io.stderr(`x3d-svg: expected one input file, got ${inputs.length}\n\n${USAGE}`);
      return 2;
    }
  } else {
    if (o.output !== undefined) return usage(io, 'give -o FILE or -d DIR, not both');
    if (inputs.length === 0) return usage(io, 'expected input files to draw into -d DIR, got none');
  }

  let options: StringOptions, jobs: number | undefined, views: number | undefined;
  try {
    const vp = o.viewpoint;
    const viewpoint = vp === undefined ? undefined : /^\d+$/.test(vp) ? Number(vp) : vp;
    options = {
      width: number('width', o.width),
      height: number('height', o.height),
      tessellation: tessellation(o.tessellation),
      tolerancePx: number('tolerance', o.tolerance),
      visibility: o.visibility as Visibility | undefined,
      shading: o.shading as Shading | undefined,
      style: o.style as Style | undefined,
      ...(o.seed !== undefined ? { pen: { seed: number('seed', o.seed)! } } : {}),
      seamOverlap: number('seam-overlap', o['seam-overlap']),
      normals: o.normals as NormalWeighting | undefined,
      precision: number('precision', o.precision),
      background: o.background,
      viewpoint,
      maxPolygons: limit('max-polygons', o['max-polygons']),
      maxShapes: limit('max-shapes', o['max-shapes']),
      maxLights: limit('max-lights', o['max-lights']),
      maxBytes: limit('max-bytes', o['max-bytes']),
      maxValues: limit('max-values', o['max-values']),
      maxElements: limit('max-elements', o['max-elements']),
      maxDepth: limit('max-depth', o['max-depth']),
      maxFiles: limit('max-files', o['max-files']),
    };
    jobs = whole('jobs', o.jobs, 'threads', 1, MAX_JOBS);
    views = whole('turntable', o.turntable, 'views', 1, MAX_VIEWS);
  } catch (e) {
    if (e instanceof UsageError) return usage(io, e.message);
    throw e;
  }
  if (dir !== undefined) {
    return batch(inputs, dir, { options, stats: o.stats === true, network: o.network === true }, { jobs, views, quiet: o.quiet === true }, io);
  }
  const input = inputs[0]!;
  const output = o.output === undefined || o.output === '-' ? null : o.output;
  const inputId = output === null ? null : fileIdentity(input);
  if (inputId !== null && inputId === fileIdentity(output!)) {
    return usage(io, `${output} is the input file itself: give another output name`);
  }

  let svg: string;
  try {
    let bytes: Uint8Array;
    try {
      bytes = readLimited(input, limitOf(options, 'maxBytes'));
    } catch (e) {
      if (!(e as NodeJS.ErrnoException).code) throw e;
      io.stderr(`${input}: cannot read: ${fileProblem(e)}\n`);
      return 1;
    }
    const text = decodeX3D(bytes, input, undefined, options);
    const scene = parseWithInlines(text, input, options, o.network === true);
    if (!o.quiet) {
      for (const w of scene.warnings) io.stderr(`${warningLine(input, w)}\n`);
    }
    const out = renderSvg(scene, options);
    svg = out.svg;
    if (o.stats) for (const line of statsLines(input, out)) io.stderr(`${line}\n`);
  } catch (e) {
    if (e instanceof UsageError || e instanceof OptionError) { io.stderr(`x3d-svg: ${e.message}\n`); return 2; }
    io.stderr(`${problem(input, e)}\n`);
    return 1;
  }

  if (output === null) {
    io.stdout(svg);
    return 0;
  }
  try {
    await writeInterruptible(output, svg, io.stderr);
  } catch (e) {
    if (e instanceof Interrupted) {
      io.stderr(`x3d-svg: interrupted by ${e.signal}; ${output} was not written\n`);
      return 128 + (constants.signals[e.signal] ?? 0);
    }
    io.stderr(`${output}: cannot write: ${fileProblem(e)}\n`);
    return 1;
  }
  return 0;
}

function usage(io: CliIO, message: string): number {
  io.stderr(`x3d-svg: ${message}\n`);
  return 2;
}

/**
 * A batch: the inputs' tasks and outputs planned and checked (options,
 * clashing names) before anything is read or written, then run.
 */
function batch(
  inputs: readonly string[], dir: string, settings: FrameSettings,
  flags: { jobs: number | undefined; views: number | undefined; quiet: boolean }, io: CliIO,
): number | Promise<number> {
  const identities = new Map<string, string>();
  for (const file of inputs) {
    const id = fileIdentity(file);
    if (id !== null) identities.set(id, file);
  }
  // An empty scene tries every option, so that a bad value is a usage error
  // here, not one failure per file. Only the Viewpoint depends on the file.
  try {
    renderSvg('<X3D><Scene/></X3D>', { ...settings.options, viewpoint: undefined, parser: 'xml' });
  } catch (e) {
    if (e instanceof OptionError) return usage(io, e.message);
    io.stderr(`x3d-svg: internal error: ${(e as Error)?.message ?? String(e)}\n`);
    return 1;
  }
  const views = flags.views ?? 0, digits = String(Math.max(views - 1, 0)).length;
  const tasks: FrameTask[] = [], outputs: string[] = [], from = new Map<string, string>();
  for (const file of inputs) {
    const name = parse(file).name;
    for (let view = 0; view < Math.max(views, 1); view++) {
      const out = join(dir, views > 0 ? `${name}-${String(view).padStart(digits, '0')}.svg` : `${name}.svg`);
      const other = from.get(out);
      if (other !== undefined) return usage(io, `${other} and ${file} would both be written to ${out}`);
      const id = fileIdentity(out), input = id === null ? undefined : identities.get(id);
      if (input !== undefined) return usage(io, `${out} would be written over the input file ${input}`);
      from.set(out, file);
      tasks.push({ id: tasks.length, file, view, views });
      outputs.push(out);
    }
  }
  try {
    makeDirectory(dir);
  } catch (e) {
    io.stderr(`${dir}: cannot make the directory: ${fileProblem(e)}\n`);
    return 1;
  }
  const jobs = Math.max(1, Math.min(flags.jobs ?? availableParallelism(), tasks.length));
  return runBatch({ tasks, outputs, files: inputs.length, jobs, settings, quiet: flags.quiet },
    { stderr: io.stderr, tty: io.tty === true, columns: io.columns ?? 80 });
}

const VERSION = ((): string => {
  try {
    return (JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8')) as { version: string }).version;
  } catch {
    return 'unknown';
  }
})();
