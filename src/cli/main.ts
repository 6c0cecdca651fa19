/**
 * The x3d-svg command: X3D file in, SVG (or PNG, or PDF) file out.
 *
 *   x3d-svg input.x3d -o out.svg [--width W --height H --viewpoint N]
 *   x3d-svg input.x3d -o out.png [--scale 2]      (or out.pdf, or --format)
 *   cat input.x3d | x3d-svg - > out.svg
 *   x3d-svg scenes/*.x3d -d out/ [--format png] [--turntable N] [-j N]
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
import { now } from '../base/clock.js';
import { Interrupted, fileIdentity, makeDirectory, readLimited, readStream, removeEmpty, textOfBytes, writeInterruptible } from './files.js';
import { FORMATS, MissingDependency, creationDate, encoderFor, formatOfPath, type EncodeSettings, type Encoder, type Format } from './formats.js';
import {
  STDIN, STDIN_LABEL, animatedWarnings, viewOf, encodeStatsLine, fileLabel, fileProblem, parseWithInlines, problem, sceneImages, statsLines, warningLine, type FrameSettings, type FrameTask,
} from './frame.js';
import { runBatch } from './pool.js';
import { DEFAULT_SIZE, OptionError, limitOf, type NormalWeighting, type Style, type Shading, type TessellationOption, type Visibility } from '../options.js';
import { renderSvg, type StringOptions } from '../render-to-string.js';
import { SceneState } from '../scene/state.js';
import { checkBytes } from '../x3d/decode.js';
import { MAX_RUN_SECONDS, runTo } from '../animate/animation.js';
import { MAX_FRAMES, renderAnimatedSvg } from '../render-animated.js';
import { count } from '../limits.js';

const USAGE = `usage: x3d-svg INPUT.x3d [-o OUTPUT.svg|.png|.pdf] [options]
       x3d-svg INPUT.x3d... -d DIR [--format F] [--turntable N] [-j N] [options]

Renders an X3D scene to a standalone SVG, or to a PNG or a PDF of it. An
INPUT of - reads the scene from standard input. Without -o, or with -o -,
the picture goes to standard output. With -d, each input becomes
DIR/NAME.svg (NAME.png, NAME.pdf with --format; with --turntable,
DIR/NAME-00.svg, DIR/NAME-01.svg ...), drawn on several threads; a file
that fails is reported and the rest are still drawn (exit 1 at the end).

options:
  -o, --output FILE       where to write the picture ('-' for standard output);
                          FILE.png and FILE.pdf choose the format
  -d, --output-dir DIR    write DIR/NAME.svg for each input (DIR is created)
  -f, --format F          svg (default), png or pdf; with -d, the extension
                          of every file
      --scale N           PNG pixels per SVG pixel (default 1; 2 for a
                          sharper picture of twice the width and height)
      --turntable N       N views of each scene turning about the vertical,
                          view k at k*360/N degrees (needs -d)
      --time T            the scene as it is T seconds after it loads (0-3600):
                          its TimeSensors and ROUTEs run at a fixed step
      --animate SECONDS   one SVG that plays the first SECONDS of the scene's
                          animation by itself, over and over (SMIL, no script)
      --fps F             frames a second of --animate (default 12, up to 60)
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
                          local files only); with --embed-images, images too
      --embed-images      put texture images into the SVG as data: URLs
                          (default: referenced by paths relative to the
                          output; a PNG or PDF always embeds them)
  -q, --quiet             do not print warnings
      --stats             print polygon counts and timing to standard error
  -h, --help              show this help
      --version           show the version

PNG output needs the optional package @resvg/resvg-js, PDF output pdfkit and
svg-to-pdfkit (installed with x3d-svg unless optional packages are left out).
A PDF is one page of the picture's size at 96 pixels to the inch, vector
throughout; its date is SOURCE_DATE_EPOCH when that is set.
`;

export interface CliIO {
  /** Standard output: the SVG text, or a PNG's or a PDF's bytes. */
  stdout: (data: string | Uint8Array) => void;
  stderr: (text: string) => void;
  /**
   * Standard input, read whole, for an input named '-' (default: process.stdin).
   * Given maxBytes, a reader may stop past it; more than that is refused either way.
   */
  stdin?: (maxBytes: number) => Promise<Uint8Array | string> | Uint8Array | string;
  /** Standard output is a terminal, where PNG and PDF bytes are not written (default process.stdout.isTTY). */
  stdoutTty?: boolean;
  /** Standard error is a terminal, where a batch draws its progress bar (default process.stderr.isTTY; absent: no bar). */
  tty?: boolean;
  /** Its width in columns (default process.stderr.columns, else 80). */
  columns?: number;
  /** How often the progress bar is drawn again at most, in ms (default 100; 0: after every frame). */
  redrawMs?: number;
}

const defaultIO: CliIO = {
  stdout: (t) => process.stdout.write(t),
  stderr: (t) => process.stderr.write(t),
  stdin: (maxBytes) => readStream(process.stdin, maxBytes),
  get stdoutTty() { return process.stdout.isTTY === true; },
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

/** --animate and --fps, checked against what they cannot go with. */
function animation(seconds: string | undefined, fps: string | undefined, o: Record<string, unknown>): { duration: number; fps: number } | undefined {
  if (seconds === undefined) {
    if (fps !== undefined) throw new UsageError('--fps sets the frames a second of --animate: give --animate SECONDS too');
    return undefined;
  }
  const duration = number('animate', seconds)!, rate = fps === undefined ? 12 : number('fps', fps)!;
  if (!(duration > 0 && duration <= MAX_RUN_SECONDS)) throw new UsageError(`--animate expects seconds above 0, up to ${MAX_RUN_SECONDS}, got '${seconds}'`);
  if (!(rate > 0 && rate <= 60)) throw new UsageError(`--fps expects frames a second above 0, up to 60, got '${fps}'`);
  if (Math.round(duration * rate) > MAX_FRAMES) throw new UsageError(`--animate ${seconds} at ${rate} frames a second is more than ${MAX_FRAMES} frames`);
  if (o.time !== undefined) throw new UsageError('--animate plays the scene from its load: give it or --time, not both');
  if (o.turntable !== undefined) throw new UsageError('--animate draws one view of each scene: give it or --turntable, not both');
  const format = typeof o.format === 'string' ? o.format : typeof o.output === 'string' ? o.output.split('.').pop()!.toLowerCase() : 'svg';
  if (format === 'png' || format === 'pdf') throw new UsageError(`--animate writes an animated SVG, not ${format.toUpperCase()}`);
  if (o.style !== undefined && o.style !== 'shaded') throw new UsageError('--animate draws the shaded style only');
  return { duration, fps: rate };
}

function seconds(v: string | undefined): number | undefined {
  const t = number('time', v);
  if (t !== undefined && !(t >= 0 && t <= MAX_RUN_SECONDS)) throw new UsageError(`--time expects seconds from 0 to ${MAX_RUN_SECONDS}, got '${v}'`);
  return t;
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

/** The widest and tallest PNG, in pixels: 16384² RGBA pixels take 1 GiB while they are drawn. */
const MAX_PNG_SIDE = 16384;

/** A limit flag's value: a whole number from 1 (the library checks its own range again). */
const limit = (name: string, v: string | undefined): number | undefined => whole(name, v, 'items', 1, Number.MAX_SAFE_INTEGER);

const HELP_HINT = "'x3d-svg --help' lists the options";

/**
 * Runs the command; resolves to the exit code (0 ok, 1 bad input or a
 * converter missing, 2 bad usage, 128 + n when stopped by signal n).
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
        format: { type: 'string', short: 'f' },
        scale: { type: 'string' },
        turntable: { type: 'string' },
        time: { type: 'string' },
        animate: { type: 'string' },
        fps: { type: 'string' },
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
        'embed-images': { type: 'boolean' },
        help: { type: 'boolean', short: 'h' },
        version: { type: 'boolean' },
      },
    });
  } catch (e) {
    return usage(io, argumentProblem(e, argv));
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
  if (inputs.filter((f) => f === STDIN).length > 1) return usage(io, "standard input is read once: give '-' once");

  let options: StringOptions, jobs: number | undefined, views: number | undefined, encode: EncodeSettings;
  let animate: { duration: number; fps: number } | undefined;
  try {
    animate = animation(o.animate, o.fps, o);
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
      time: seconds(o.time),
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
    encode = encodeSettings(o.format, o.scale, dir === undefined ? o.output : undefined, options);
  } catch (e) {
    if (e instanceof UsageError) return usage(io, e.message);
    throw e;
  }
  const output = dir !== undefined || o.output === undefined || o.output === '-' ? null : o.output;
  if (dir === undefined && output === null && encode.format !== 'svg' && io.stdoutTty === true) {
    return usage(io, `${encode.format.toUpperCase()} bytes are not written to a terminal: give -o FILE, or send standard output to a file or a pipe`);
  }
  // the converter first: a missing one is said before anything is read
  let encoder: Encoder;
  try {
    encoder = await encoderFor(encode);
  } catch (e) {
    if (e instanceof MissingDependency) { io.stderr(`x3d-svg: ${e.message}\n`); return 1; }
    throw e;
  }
  if (dir !== undefined) {
    const refused = checkOptions(io, options);
    if (refused !== null) return refused;
    const stdin = inputs.includes(STDIN) ? await readStdin(io, options) : undefined;
    if (stdin instanceof Error) { io.stderr(`${stdin.message}\n`); return 1; }
    const settings: FrameSettings = {
      options, stats: o.stats === true, network: o.network === true, encode, embedImages: o['embed-images'] === true, outputDir: dir, ...(stdin ? { stdin } : {}),
      ...(animate ? { animate } : {}),
    };
    return batch(inputs, dir, settings, { jobs, views, quiet: o.quiet === true }, io);
  }
  const input = inputs[0]!, label = fileLabel(input);
  const inputId = output === null || input === STDIN ? null : fileIdentity(input);
  if (inputId !== null && inputId === fileIdentity(output!)) {
    return usage(io, `${output} is the input file itself: give another output name`);
  }

  let data: string | Uint8Array;
  try {
    let bytes: Uint8Array;
    if (input === STDIN) {
      const read = await readStdin(io, options);
      if (read instanceof Error) { io.stderr(`${read.message}\n`); return 1; }
      bytes = read;
    } else {
      try {
        bytes = readLimited(input, limitOf(options, 'maxBytes'));
      } catch (e) {
        if (!(e as NodeJS.ErrnoException).code) throw e;
        io.stderr(`${input}: cannot read: ${fileProblem(e)}\n`);
        return 1;
      }
    }
    const text = textOfBytes(bytes, label, options);
    const scene = parseWithInlines(text, label, options, o.network === true);
    const state = new SceneState(scene, options);
    const placed = sceneImages(state, label, output, o['embed-images'] === true || encode.format !== 'svg', o.network === true, options);
    if (options.time !== undefined) placed.push(...runTo(scene, state, options.time, viewOf(state, options)).warnings);
    if (!o.quiet) {
      for (const w of scene.warnings) io.stderr(`${warningLine(label, w)}\n`);
      for (const w of placed) io.stderr(`${label}: ${w}\n`);
    }
    if (animate) {
      const t0 = now(), played = renderAnimatedSvg(scene, { ...options, ...animate });
      if (!o.quiet) for (const w of animatedWarnings(played)) io.stderr(`${label}: ${w}\n`);
      if (o.stats) io.stderr(`${label}: ${played.frames} frames, ${count(played.svg.length)} characters, ${(now() - t0).toFixed(0)} ms\n`);
      data = played.svg;
    } else {
      const out = renderSvg(state, options);
      if (o.stats) for (const line of statsLines(label, out)) io.stderr(`${line}\n`);
      const t = now();
      data = await encoder(out.svg);
      if (o.stats && encode.format !== 'svg') io.stderr(`${encodeStatsLine(label, encode.format, data, now() - t)}\n`);
    }
  } catch (e) {
    if (e instanceof UsageError || e instanceof OptionError) { io.stderr(`x3d-svg: ${e.message}\n`); return 2; }
    io.stderr(`${problem(label, e)}\n`);
    return 1;
  }

  if (output === null) {
    io.stdout(data);
    return 0;
  }
  try {
    await writeInterruptible(output, data, io.stderr);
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
 * The output format and its settings: --format, else the extension of -o
 * FILE (for a single picture), else SVG. --scale is for PNG only, and the
 * PNG must fit MAX_PNG_SIDE.
 */
function encodeSettings(flag: string | undefined, scaleFlag: string | undefined, output: string | undefined, options: StringOptions): EncodeSettings {
  if (flag !== undefined && !FORMATS.includes(flag as Format)) {
    throw new UsageError(`--format expects ${FORMATS.slice(0, -1).join(', ')} or ${FORMATS.at(-1)}, got '${flag}'`);
  }
  const named = output === undefined || output === '-' ? null : formatOfPath(output);
  if (flag !== undefined && named !== null && named !== flag) {
    throw new UsageError(`-o ${output} names a ${named.toUpperCase()} file, but --format is ${flag}: give one or make them agree`);
  }
  const format = (flag as Format | undefined) ?? named ?? 'svg';
  const scale = number('scale', scaleFlag);
  if (scale !== undefined) {
    if (format !== 'png') throw new UsageError(`--scale sets the pixels of a PNG; the output here is ${format.toUpperCase()} (give --format png or -o FILE.png)`);
    if (!(scale > 0)) throw new UsageError(`--scale expects a number of pixels above 0, got '${scaleFlag}'`);
  }
  // a size the renderer refuses is its own error, said later
  const size = (v: number | undefined): number | null => (v === undefined ? DEFAULT_SIZE : v > 0 && v <= 1e6 ? v : null);
  const width = size(options.width), height = size(options.height);
  if (format === 'png' && width !== null && height !== null) {
    // resvg rounds the scaled size to whole pixels
    const w = Math.round(width * (scale ?? 1)), h = Math.round(height * (scale ?? 1));
    if (w > MAX_PNG_SIDE || h > MAX_PNG_SIDE || w < 1 || h < 1) {
      throw new UsageError(`a PNG of ${w} × ${h} pixels cannot be made: each side must be 1–${MAX_PNG_SIDE} pixels (--width, --height and --scale set them)`);
    }
  }
  return { format, ...(scale !== undefined ? { scale } : {}), ...(format === 'pdf' ? { date: creationDate() } : {}) };
}

/** Standard input, read once within --max-bytes; a failure as the Error whose message is its line. */
async function readStdin(io: CliIO, options: StringOptions): Promise<Uint8Array | Error> {
  const maxBytes = limitOf(options, 'maxBytes');
  try {
    const got = await (io.stdin ?? defaultIO.stdin!)(maxBytes);
    const bytes = typeof got === 'string' ? new TextEncoder().encode(got) : got;
    checkBytes(bytes.length, maxBytes);
    return bytes;
  } catch (e) {
    if ((e as NodeJS.ErrnoException).code) return new Error(`${STDIN_LABEL}: cannot read: ${fileProblem(e)}`);
    return new Error(problem(STDIN_LABEL, e));
  }
}

/**
 * Tries every option on an empty scene, so that a bad value is one usage
 * error before a batch, not one failure per file (only the Viewpoint
 * depends on the file). Null when all is well, else the exit code.
 */
function checkOptions(io: CliIO, options: StringOptions): number | null {
  try {
    renderSvg('<X3D><Scene/></X3D>', { ...options, viewpoint: undefined, parser: 'xml' });
    return null;
  } catch (e) {
    if (e instanceof OptionError) return usage(io, e.message);
    io.stderr(`x3d-svg: internal error: ${(e as Error)?.message ?? String(e)}\n`);
    return 1;
  }
}

/**
 * A batch: the inputs' tasks and outputs planned and checked (clashing
 * names, outputs over inputs) before anything is written, then run. A
 * directory the batch made is taken away again if nothing was written
 * into it.
 */
async function batch(
  inputs: readonly string[], dir: string, settings: FrameSettings,
  flags: { jobs: number | undefined; views: number | undefined; quiet: boolean }, io: CliIO,
): Promise<number> {
  const identities = new Map<string, string>();
  for (const file of inputs) {
    const id = file === STDIN ? null : fileIdentity(file);
    if (id !== null) identities.set(id, file);
  }
  const ext = settings.encode?.format ?? 'svg';
  const views = flags.views ?? 0, digits = String(Math.max(views - 1, 0)).length;
  const tasks: FrameTask[] = [], outputs: string[] = [], from = new Map<string, string>();
  for (const file of inputs) {
    const name = file === STDIN ? STDIN_LABEL : parse(file).name;
    for (let view = 0; view < Math.max(views, 1); view++) {
      const out = join(dir, views > 0 ? `${name}-${String(view).padStart(digits, '0')}.${ext}` : `${name}.${ext}`);
      const other = from.get(out);
      if (other !== undefined) return usage(io, `${fileLabel(other)} and ${fileLabel(file)} would both be written to ${out}`);
      const id = fileIdentity(out), input = id === null ? undefined : identities.get(id);
      if (input !== undefined) return usage(io, `${out} would be written over the input file ${input}`);
      from.set(out, file);
      tasks.push({ id: tasks.length, file, view, views });
      outputs.push(out);
    }
  }
  let made: string[];
  try {
    made = makeDirectory(dir);
  } catch (e) {
    io.stderr(`${dir}: cannot make the directory: ${fileProblem(e)}\n`);
    return 1;
  }
  const jobs = Math.max(1, Math.min(flags.jobs ?? availableParallelism(), tasks.length));
  try {
    return await runBatch({ tasks, outputs, files: inputs.length, jobs, settings, quiet: flags.quiet },
      { stderr: io.stderr, tty: io.tty === true, columns: io.columns ?? 80, ...(io.redrawMs !== undefined ? { redrawMs: io.redrawMs } : {}) });
  } finally {
    removeEmpty(made);
  }
}

/**
 * A command line parseArgs refused, in one line: an unknown option with the
 * nearest long option when one is close (`--widht`: did you mean
 * '--width'?), else where the options are listed.
 */
function argumentProblem(e: unknown, argv: readonly string[]): string {
  const code = (e as NodeJS.ErrnoException).code, message = (e as Error).message ?? String(e);
  if (code === 'ERR_PARSE_ARGS_UNKNOWN_OPTION') {
    const flag = /'([^']+)'/.exec(message)?.[1] ?? message;
    // '-width' reads as -w -i -d ...: name the word that was typed
    const typed = flag.startsWith('--') ? flag : argv.find((a) => a.startsWith(flag) && !a.startsWith('--') && a.length > 2)?.split('=')[0] ?? flag;
    const near = nearestOption(typed.replace(/^-+/, ''));
    return `unknown option '${typed}'; ${near ? `did you mean '--${near}'?` : HELP_HINT}`;
  }
  if (code === 'ERR_PARSE_ARGS_INVALID_OPTION_VALUE') {
    const flag = /--[a-z-]+/.exec(message)?.[0];
    if (flag && /argument missing/.test(message)) return `${flag} needs a value; ${HELP_HINT}`;
    if (flag && /ambiguous/.test(message)) return `${flag} takes a value that starts with '-' only as ${flag}=VALUE`;
    if (flag && /does not take an argument/.test(message)) return `${flag} takes no value`;
  }
  return `${message.split('. ')[0]}; ${HELP_HINT}`;
}

/** The long options, as the help lists them. */
const LONG_OPTIONS = [...new Set([...USAGE.slice(USAGE.indexOf('\noptions:')).matchAll(/^ {2}(?:-\w, )? {0,4}--([a-z-]+)/gm)].map((m) => m[1]!))];

/** The long option a mistyped one most likely meant: one it begins (the shortest), or one a few edits away. */
export function nearestOption(word: string): string | null {
  const w = word.toLowerCase(), names = LONG_OPTIONS;
  if (w.length >= 3) {
    const starts = names.filter((n) => n.startsWith(w)).sort((a, b) => a.length - b.length);
    if (starts.length > 0) return starts[0]!;
  }
  const most = w.length <= 4 ? 1 : w.length <= 8 ? 2 : 3;
  let best: string | null = null, bestD = most + 1;
  for (const n of names) {
    const d = editDistance(w, n);
    if (d < bestD) { best = n; bestD = d; }
  }
  return best;
}

/** Edits (insert, delete, replace, swap two neighbours) from a to b. */
export function editDistance(a: string, b: string): number {
  const d: number[][] = Array.from({ length: a.length + 1 }, (_, i) => [i, ...new Array<number>(b.length).fill(0)]);
  for (let j = 1; j <= b.length; j++) d[0]![j] = j;
  for (let i = 1; i <= a.length; i++) {
    for (let j = 1; j <= b.length; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      let v = Math.min(d[i - 1]![j]! + 1, d[i]![j - 1]! + 1, d[i - 1]![j - 1]! + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) v = Math.min(v, d[i - 2]![j - 2]! + 1);
      d[i]![j] = v;
    }
  }
  return d[a.length]![b.length]!;
}

const VERSION = ((): string => {
  try {
    return (JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8')) as { version: string }).version;
  } catch {
    return 'unknown';
  }
})();
