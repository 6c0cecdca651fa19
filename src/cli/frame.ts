/**
 * One frame of a batch run of the command (`x3d-svg a.x3d b.x3d -d out/`,
 * `--turntable N`): which file and which view, and the code that renders
 * it and turns it into the output format. The command's own thread (-j 1)
 * and every worker (worker.ts) call the same FrameRenderer, so a frame's
 * bytes cannot depend on where it was drawn. A thread keeps the scenes it
 * has read, so the views of one scene cost one parse per thread, not one
 * per view.
 */

import { execFileSync } from 'node:child_process';
import { pathToFileURL, fileURLToPath } from 'node:url';
import { join, relative, resolve, sep } from 'node:path';
import { statSync } from 'node:fs';
import { readLimited, textOfBytes } from './files.js';
import { placeImages } from './images.js';
import { encoderFor, type EncodeSettings, type Encoder, type Format } from './formats.js';
import { now } from '../base/clock.js';
import { LimitError, count } from '../limits.js';
import { OptionError, limitOf, resolveOutput, type Limits } from '../options.js';
import { cameraFor } from '../render.js';
import { renderSvg, renderSvgFrom, type StringOptions } from '../render-to-string.js';
import type { Camera } from '../scene/camera.js';
import { runTo, type Viewed } from '../animate/animation.js';
import { renderAnimatedSvg, type AnimatedSvgResult } from '../render-animated.js';
import { SceneState } from '../scene/state.js';
import { rotateAbout } from '../ui/navigate.js';
import type { X3DScene, X3DWarning } from '../x3d/graph.js';
import { loadInlinesSync } from '../x3d/inlines.js';
import { parseX3D, X3DParseError } from '../x3d/parse.js';

/** One output: a file's own view (views = 0), or view `view` of `views` around it. */
export interface FrameTask {
  id: number;
  file: string;
  view: number;
  views: number;
}

export interface FrameResult {
  id: number;
  /** The picture: SVG text (from a worker, as UTF-8), PNG or PDF bytes; null when the frame failed. */
  data: string | Uint8Array | null;
  /** The message to print for a failed frame (`file:line:column: …` or `file: …`). */
  error: string | null;
  /**
   * The error belongs to the file (unreadable, malformed, past maxShapes, no
   * such Viewpoint), so every view of it fails with the same message, which
   * is printed once; otherwise it belongs to this view alone.
   */
  fileError: boolean;
  /** The file's warnings, with its first view only (so printed once a file). */
  warnings: string[];
  /** --stats lines. */
  stats: string[];
}

/** What every frame of a run shares: the render options, the output format, whether to count. */
export interface FrameSettings {
  options: StringOptions;
  stats: boolean;
  /** --network: Inlines may name http and https files, read with fetch. */
  network?: boolean;
  /** The output format and its settings (default: SVG). */
  encode?: EncodeSettings;
  /** What standard input held, read once by the command: the input named '-'. */
  stdin?: Uint8Array;
  /** --embed-images (PNG and PDF output embed whatever this says), and the directory the outputs go to (cli/images.ts). */
  embedImages?: boolean;
  outputDir?: string;
  /** --animate and --fps: each file one animated SVG (render-animated.ts). */
  animate?: { duration: number; fps: number };
}

/** The Viewpoint's camera and the picture's size, for a run's ProximitySensors and VisibilitySensors (animate/animation.ts). */
export function viewOf(state: SceneState, options: StringOptions): Viewed {
  const out = resolveOutput(options);
  return { state, camera: cameraFor(state, options.viewpoint), width: out.width, height: out.height };
}

/** What an animated SVG leaves out or could not do, as warnings. */
export function animatedWarnings(r: AnimatedSvgResult): string[] {
  const out = [...r.warnings];
  if (r.substituted > 0) out.push(`${count(r.substituted)} polygons over the frames are drawn in their colour: an animated SVG has no texture images or hatching`);
  return out;
}

/** The input that names standard input, and the name messages give it. */
export const STDIN = '-';
export const STDIN_LABEL = 'stdin';

/** A file as messages name it: standard input as 'stdin'. */
export function fileLabel(file: string): string {
  return file === STDIN ? STDIN_LABEL : file;
}

const PROBLEMS: Record<string, string> = {
  ENOENT: 'no such file or directory',
  EACCES: 'permission denied',
  EISDIR: 'it is a directory',
  ENOTDIR: 'a part of the path is not a directory',
  ENOSPC: 'no space left on the device',
  EROFS: 'read-only file system',
  EEXIST: 'a file of that name is in the way',
};

/** A file system error in words, with its code. */
export function fileProblem(e: unknown): string {
  const code = (e as NodeJS.ErrnoException).code;
  return code ? `${PROBLEMS[code] ?? (e as Error).message} (${code})` : String((e as Error).message);
}

/** The --stats lines of one rendered frame (without their line ends), each starting with `label: `. */
export function statsLines(label: string, out: ReturnType<typeof renderSvg>): string[] {
  const s = out.stats;
  const lines = [`${label}: ${s.polygonsIn} polygons in, ${s.culledBackface} back-facing, ${s.culledFrustum} outside the view `
    + `(${s.shapesCulled} of ${s.shapes} shapes whole), ${s.culledOccluded} hidden (${s.occluded} shapes), ${s.clipped} clipped, `
    + `${s.drawn} drawn; ${s.clusters} clusters of intersecting shapes, whose splitting added ${s.splits} of the polygons in`
    + `${s.clustersSorted > 0 ? ` (${s.clustersSorted} too costly to split, sorted by distance instead)` : ''}; `
    + `${s.gradients} gradients (${s.shadingPieces} pieces added for shading)${s.hatches > 0 ? `, ${s.hatches} polygons hatched over their fill` : ''}; `
    + `${s.computeMs.toFixed(2)} ms compute, ${s.writeMs.toFixed(2)} ms SVG text`];
  const st = out.style;
  if (st) {
    lines.push(`${label}: ${st.regions} regions (${st.clipped} polygons clipped by nearer ones), ${st.strokes} strokes, `
      + `${st.outlines} outline pieces, ${st.solid} regions solid; ${st.mapMs.toFixed(2)} ms map, ${st.inkMs.toFixed(2)} ms ink`);
  }
  return lines;
}

/** The --stats line of a picture turned into PNG or PDF. */
export function encodeStatsLine(label: string, format: Format, data: string | Uint8Array, ms: number): string {
  return `${label}: ${data.length.toLocaleString('en-US')} bytes of ${format.toUpperCase()}; ${ms.toFixed(2)} ms to convert`;
}

/**
 * The camera of turntable view `view` of `views`: the Viewpoint's camera
 * carried round the vertical, view k at k·360°/N, as dragging the picture
 * sideways by that angle would (ui/navigate.ts `orbit`). The vertical is
 * the Viewpoint's worldUp; the turn is about its centre of rotation
 * (centerOfRotation in world space), or, when that is the world origin as
 * it is by default, about the centre of the scene's bounds: a file that
 * says nothing turns about its scene. View 0 is the Viewpoint's own view,
 * bit for bit.
 */
export function turntableCamera(state: SceneState, base: Camera, view: number, views: number): Camera {
  const camera = base.clone();
  if (view === 0) return camera;
  const c = camera.centerOfRotation;
  const centre = c[0] !== 0 || c[1] !== 0 || c[2] !== 0 ? c : state.bounds().subarray(0, 3);
  const up = camera.worldUp;
  rotateAbout(camera, centre, up[0]!, up[1]!, up[2]!, -((2 * Math.PI * view) / views));
  return camera;
}

/** The label a view's own messages carry: the file, and which view of how many. */
export function frameLabel(task: FrameTask): string {
  const file = fileLabel(task.file);
  return task.views > 0 ? `${file}: view ${task.view} of ${task.views}` : file;
}

type Loaded =
  | { state: SceneState; camera: Camera; warnings: string[]; error?: undefined }
  | { error: string; warnings: string[] };

/** How many read scenes a thread keeps: tasks come file by file, so the last two are plenty. */
const KEEP = 2;

/** Renders frames, keeping the last scenes read. */
export class FrameRenderer {
  private readonly scenes = new Map<string, Loaded>();
  private encoder: Promise<Encoder> | null = null;

  constructor(private readonly settings: FrameSettings) {}

  /** Loads the output format's converter (once); a MissingDependency when it is not installed. */
  ready(): Promise<Encoder> {
    return this.encoder ??= encoderFor(this.settings.encode ?? { format: 'svg' });
  }

  async render(task: FrameTask): Promise<FrameResult> {
    const encode = await this.ready();
    const result = this.draw(task);
    const format = this.settings.encode?.format ?? 'svg';
    if (result.data === null || format === 'svg') return result;
    try {
      const t = now();
      result.data = await encode(result.data as string);
      if (this.settings.stats) result.stats.push(encodeStatsLine(frameLabel(task), format, result.data, now() - t));
    } catch (e) {
      result.data = null;
      result.error = problem(frameLabel(task), e);
    }
    return result;
  }

  /** The frame's SVG. */
  private draw(task: FrameTask): FrameResult {
    const result: FrameResult = { id: task.id, data: null, error: null, fileError: false, warnings: [], stats: [] };
    const loaded = this.load(task.file);
    if (task.view === 0) result.warnings = loaded.warnings;
    if (loaded.error !== undefined) {
      result.error = loaded.error;
      result.fileError = true;
      return result;
    }
    const label = frameLabel(task);
    try {
      const { options } = this.settings;
      const animate = this.settings.animate;
      if (animate) {
        const t0 = now(), played = renderAnimatedSvg(loaded.state.scene, { ...options, ...animate });
        result.warnings.push(...animatedWarnings(played).map((w) => `${label}: ${w}`));
        result.data = played.svg;
        if (this.settings.stats) result.stats = [`${label}: ${played.frames} frames, ${count(played.svg.length)} characters, ${(now() - t0).toFixed(0)} ms`];
        return result;
      }
      const out = task.views > 0
        ? renderSvgFrom(loaded.state, turntableCamera(loaded.state, loaded.camera, task.view, task.views), options)
        : renderSvg(loaded.state, options);
      result.data = out.svg;
      if (this.settings.stats) result.stats = statsLines(label, out);
    } catch (e) {
      result.error = problem(label, e);
    }
    return result;
  }

  private load(file: string): Loaded {
    const kept = this.scenes.get(file);
    if (kept) return kept;
    const loaded = read(file, this.settings);
    this.scenes.set(file, loaded);
    if (this.scenes.size > KEEP) this.scenes.delete(this.scenes.keys().next().value!);
    return loaded;
  }
}

/** Reads, decodes and parses a file, and checks what holds for all its views (limits, the Viewpoint). */
function read(file: string, settings: FrameSettings): Loaded {
  const { options } = settings, label = fileLabel(file);
  let bytes: Uint8Array;
  try {
    bytes = file === STDIN ? settings.stdin ?? new Uint8Array(0) : readLimited(file, limitOf(options, 'maxBytes'));
  } catch (e) {
    if (!(e as NodeJS.ErrnoException).code) return { error: problem(label, e), warnings: [] };
    return { error: `${label}: cannot read: ${fileProblem(e)}`, warnings: [] };
  }
  let warnings: string[] = [];
  try {
    const scene = parseWithInlines(textOfBytes(bytes, label, options), label, options, settings.network === true);
    warnings = scene.warnings.map((w) => warningLine(label, w));
    const state = new SceneState(scene, options);
    const format = settings.encode?.format ?? 'svg';
    warnings.push(...sceneImages(state, label, settings.outputDir === undefined ? null : join(settings.outputDir, 'x'),
      settings.embedImages === true || format !== 'svg', settings.network === true, options).map((w) => `${label}: ${w}`));
    if (options.time !== undefined) warnings.push(...runTo(scene, state, options.time, viewOf(state, options)).warnings.map((w) => `${label}: ${w}`));
    return { state, camera: cameraFor(state, options.viewpoint), warnings };
  } catch (e) {
    return { error: problem(label, e), warnings };
  }
}

/**
 * Parses a file and reads the files its Inlines name (x3d/inlines.ts):
 * local files, relative to the file that names them (to the working
 * directory for standard input), each within maxBytes; http and https
 * files only with `network` (--network), any other kind never (a warning
 * at its Inline).
 */
export function parseWithInlines(text: string, file: string, options: StringOptions, network = false): X3DScene {
  const limits = limitsOf(options), maxBytes = limitOf(options, 'maxBytes');
  const name = (url: string): string => (url.startsWith('file:') ? relative(process.cwd(), fileURLToPath(url)) || url : url);
  const read = (url: string): string => {
    if (/^https?:/.test(url)) {
      if (!network) throw new Error('the command reads local files only; --network reads http and https files');
      return textOfBytes(fetchSync(url, maxBytes), url, options);
    }
    if (!url.startsWith('file:')) throw new Error(`${url.slice(0, url.indexOf(':') + 1)} urls are not read`);
    const path = fileURLToPath(url);
    let bytes: Uint8Array;
    try {
      // an Inline names a file: never a device, a pipe or a directory, which could block or consume input
      if (!statSync(path).isFile()) throw new Error('it is not a regular file');
      bytes = readLimited(path, maxBytes);
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code) throw new Error(`cannot read: ${fileProblem(e)}`);
      throw e;
    }
    return textOfBytes(bytes, name(url), options);
  };
  // an EXTERNPROTO's file, by the same rules as an Inline's, relative to the file that declares it
  const externProtos = (url: string, from: string | undefined): string | null => {
    try {
      return read(new URL(url, from === undefined || /^[a-z][\w+.-]*:/i.test(from) ? from ?? baseOf(file) : baseOf(from)).href);
    } catch {
      return null;
    }
  };
  const scene = parseX3D(text, { file, parser: 'xml', ...limits, externProtos });
  return loadInlinesSync(scene, read, { parser: 'xml', ...limits, externProtos, base: baseOf(file), name });
}

/** Places the scene's texture images for an output at `output` (null: standard output); cli/images.ts. */
export function sceneImages(state: SceneState, label: string, output: string | null, embed: boolean, network: boolean, options: StringOptions): string[] {
  const maxBytes = limitOf(options, 'maxBytes');
  return placeImages(state, { output, embed, base: baseOf(label), fetch: network ? (url) => fetchSync(url, maxBytes) : null, maxBytes });
}

/** The URL an input's relative Inline urls resolve against: its own, or the working directory's for standard input. */
function baseOf(label: string): string {
  return label === STDIN_LABEL ? pathToFileURL(process.cwd() + sep).href : pathToFileURL(resolve(label)).href;
}

/** The fetch a child process makes for fetchSync: the body to standard output, or why not to standard error. */
const FETCH = `const [url, max] = process.argv.slice(1);
try {
  const r = await fetch(url, { signal: AbortSignal.timeout(30000) });
  if (!r.ok) { process.stderr.write(\`the server answered \${r.status} \${r.statusText}\`.trim()); process.exit(2); }
  const b = new Uint8Array(await r.arrayBuffer());
  if (b.length > Number(max)) { process.stderr.write(\`it is larger than \${max} bytes (maxBytes)\`); process.exit(2); }
  process.stdout.write(b);
} catch (e) { process.stderr.write(\`the request failed (\${e.cause?.message ?? e.message})\`); process.exit(2); }`;

/**
 * An http(s) file's bytes, at most maxBytes, read by a child process so
 * that the reading stays synchronous here (the frame renderer is, in every
 * worker thread alike).
 */
function fetchSync(url: string, maxBytes: number): Uint8Array {
  try {
    return execFileSync(process.execPath, ['--input-type=module', '-e', FETCH, url, String(maxBytes)],
      { maxBuffer: maxBytes + 1, stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (e) {
    const why = (e as { stderr?: Buffer }).stderr?.toString().trim();
    throw new Error(why || (e as Error).message);
  }
}

/** A warning as the command prints it: file (the inlined one it is about, if it is), line, column. */
export function warningLine(file: string, w: X3DWarning): string {
  return `${w.file ?? file}:${w.line}:${w.column}: warning: ${w.message}`;
}

/** The limits among a run's options, to hand to the parser. */
export function limitsOf(o: Limits): Limits {
  const out: Limits = {};
  for (const k of ['maxBytes', 'maxDepth', 'maxElements', 'maxValues', 'maxShapes', 'maxLights', 'maxPolygons', 'maxFiles'] as const) {
    if (o[k] !== undefined) out[k] = o[k];
  }
  return out;
}

/** The command-line flag that raises each limit. */
const FLAGS: Record<string, string> = {
  maxBytes: '--max-bytes', maxDepth: '--max-depth', maxElements: '--max-elements', maxValues: '--max-values', maxFiles: '--max-files',
  maxShapes: '--max-shapes', maxLights: '--max-lights', maxPolygons: '--max-polygons',
};

/** A failure as the command words it, against `label`; a limit's message says which flag raises it. */
export function problem(label: string, e: unknown): string {
  const raise = (limit: string | undefined): string => (limit && FLAGS[limit] ? ` (${FLAGS[limit]} raises it)` : '');
  if (e instanceof X3DParseError) return e.message + raise(e.limit);
  if (e instanceof LimitError) return `${label}: ${e.message}${raise(e.limit)}`;
  // a Viewpoint missing from this file is a fault of the file here, not of the command line
  if (e instanceof OptionError) return `${label}: ${e.message}`;
  // anything else is a fault of ours, not of the input: say so plainly
  return `${label}: internal error: ${(e as Error)?.message ?? String(e)}`;
}
