/**
 * Every option of x3d-svg in one place: its type, its default and its
 * check. Parsing, the renderer, the string and DOM writers, the Viewer,
 * the worker and the command all resolve what they are given here, so a
 * bad value is the same OptionError (a RangeError naming the option)
 * wherever it is given, and a default is written once.
 *
 * This module imports nothing of the project: everything else may use it.
 */

/** A bad option value (size, precision, colour, Viewpoint, tessellation …). */
export class OptionError extends RangeError {
  override name = 'OptionError';
}

// ── Limits ────────────────────────────────────────────────────────────────
// What one file may make the renderer do (limits.ts says how each is kept).

export interface Limits {
  /** Bytes of one file (characters of a document given as text; default 128 MiB), checked while it is read. */
  maxBytes?: number;
  /** Deepest element nesting (default 512). */
  maxDepth?: number;
  /** Elements in one document (default 1,000,000). */
  maxElements?: number;
  /** Numbers (or strings) in one field (default 16,777,216). */
  maxValues?: number;
  /** Shapes the scene expands to, each USE of a group counting again (default 200,000). */
  maxShapes?: number;
  /** Lights the scene expands to, each USE counting again (default 1,024): every light is looked at for every shape. */
  maxLights?: number;
  /** Polygons in one frame, before culling (default 1,000,000); what meshes declare is counted before they are built. */
  maxPolygons?: number;
  /** Files the Inlines of one scene may read, each url once, those that fail too (default 1,000). */
  maxFiles?: number;
}

export type LimitName = keyof Limits;

export const DEFAULT_LIMITS: Required<Limits> = {
  maxBytes: 128 * 1024 * 1024,
  maxDepth: 512,
  maxElements: 1_000_000,
  maxValues: 16_777_216,
  maxShapes: 200_000,
  maxLights: 1024,
  maxPolygons: 1_000_000,
  maxFiles: 1000,
};

/** A limit option: a positive integer, or the default. */
export function limitOf(options: Limits, name: LimitName): number {
  const v = options[name];
  if (v === undefined) return DEFAULT_LIMITS[name];
  if (!Number.isInteger(v) || v < 1) throw new OptionError(`${name} must be a positive integer (got ${String(v)})`);
  return v;
}

// ── Parsing ───────────────────────────────────────────────────────────────

export interface ParseOptions extends Pick<Limits, 'maxBytes' | 'maxDepth' | 'maxElements' | 'maxValues' | 'maxPolygons' | 'maxFiles'> {
  /** Source name for messages (file name or URL). */
  file?: string;
  /**
   * 'dom' uses DOMParser, 'xml' uses fast-xml-parser, 'auto' (default)
   * takes DOMParser where the platform has one.
   */
  parser?: 'auto' | 'dom' | 'xml';
  /** A DOMParser class to use instead of the global one (e.g. jsdom's). */
  DOMParser?: typeof DOMParser;
  /**
   * The document's encoding: 'xml' (.x3d), 'classic' (ClassicVRML .x3dv and
   * VRML97 .wrl), 'json' (.x3dj), or 'auto' (default): told from its first
   * characters.
   */
  encoding?: 'auto' | 'xml' | 'classic' | 'json';
  /**
   * Reads the file an EXTERNPROTO's url names (as written, without its
   * #name; relative to `from`, the file being parsed): its text, or null
   * when it cannot be read. Absent: EXTERNPROTO instances are left out
   * with a warning.
   */
  externProtos?: (url: string, from: string | undefined) => string | null;
}

// ── The renderer ──────────────────────────────────────────────────────────

export type Visibility = 'exact' | 'painter';
export type Shading = 'gouraud' | 'flat';

/** How tessellation is chosen (tessellate/detail.ts). */
export type TessellationOption =
  /** By on-screen size, to keep silhouettes within `tolerancePx` (default 0.5 px). */
  | 'auto'
  /**
   * The counts of the X3D-to-SVG translator this project grew from
   * (Sangtrakulcharoen, "3D Graphics without Plugins using SVG", San José
   * State University; its timing table): a cone 32 polygons, a sphere 64.
   */
  | 'seed'
  /** Fixed segments around the axis (spheres get segments/2 bands). */
  | { segments: number; rings?: number; fan?: boolean };

/** How a vertex's normal weighs the faces around it (geometry/normals.ts). */
export type NormalWeighting = 'uniform' | 'area' | 'angle' | 'max';
export const NORMAL_WEIGHTINGS: readonly NormalWeighting[] = ['uniform', 'area', 'angle', 'max'];

export interface RenderOptions {
  /** Tessellation: 'auto' (default) by size on screen, 'seed', or fixed segments. */
  tessellation?: TessellationOption;
  /** Largest silhouette error allowed by 'auto' tessellation, in pixels (default 0.5). */
  tolerancePx?: number;
  /** Most segments 'auto' may use around a primitive (default 256). */
  maxSegments?: number;
  /**
   * Hidden-surface method: 'exact' (right for intersecting objects; see
   * visibility/exact.ts) or 'painter' (sorts polygons by centre depth).
   */
  visibility?: Visibility;
  /**
   * 'gouraud' (default): the lighting equation at each vertex, interpolated
   * by gradients; 'flat': one colour per polygon. Where a polygon's colour
   * does not vary visibly, Gouraud shading fills it flat too.
   */
  shading?: Shading;
  /**
   * How far, in pixels, each polygon reaches under its neighbours on the
   * same surface, so anti-aliasing leaves no cracks between them
   * (default 0.5; 0 turns it off). Outlines do not move.
   */
  seamOverlap?: number;
  /**
   * Draw each convex shape up to MASK_MAX_PX across on screen as one group
   * masked by its outline (default true; with a seam overlap, not in draft
   * frames): its faces reach past the outline, which is then anti-aliased
   * once, as one path, instead of once per face, where the faces' partial
   * coverages of the rim pixels would add up (pipeline/outlines.ts).
   */
  outlineMasks?: boolean;
  /** Largest colour error a gradient may leave, in 0–255 steps (default 1.5). */
  shadingTolerance?: number;
  /**
   * How far, in pixels, a texture may fall from where perspective puts it
   * (default 0.5): each textured face is cut into pieces whose affine maps
   * are that close to the projective one (faces/texture.ts).
   */
  textureTolerance?: number;
  /**
   * How vertex normals are made for meshes that give none (IndexedFaceSet
   * and friends, within their creaseAngle): 'max' (default; Max 1999),
   * 'angle', 'area' or 'uniform' — see BENCHMARKS.md, "Vertex normals".
   */
  normals?: NormalWeighting;
  /** Most polygons one frame may hold before culling (default 1,000,000); more is a LimitError. */
  maxPolygons?: number;
  /**
   * Draw the bound Background's sky and ground bands (default true). The
   * string renderer and the Viewer turn it off when a `background` colour
   * is given: that colour replaces the file's Background.
   */
  backdrop?: boolean;
}

export const DEFAULT_RENDER: Readonly<Required<Omit<RenderOptions, 'maxPolygons'>>> = {
  tessellation: 'auto',
  tolerancePx: 0.5,
  maxSegments: 256,
  visibility: 'exact',
  shading: 'gouraud',
  seamOverlap: 0.5,
  outlineMasks: true,
  shadingTolerance: 1.5,
  textureTolerance: 0.5,
  normals: 'max',
  backdrop: true,
};

export type ResolvedRenderOptions = Required<RenderOptions>;

/** The renderer's options, checked, with their defaults. */
export function resolveRender(o: RenderOptions): ResolvedRenderOptions {
  const t = o.tessellation;
  if (t !== undefined && t !== 'auto' && t !== 'seed') {
    const ok = typeof t === 'object' && t !== null && Number.isInteger(t.segments) && t.segments >= 3 && t.segments <= 1024
      && (t.rings === undefined || (Number.isInteger(t.rings) && t.rings >= 2 && t.rings <= 1024));
    if (!ok) throw new OptionError(`tessellation must be 'auto', 'seed' or { segments: 3–1024, rings?: 2–1024 } (got ${JSON.stringify(t)})`);
  }
  if (o.tolerancePx !== undefined && !(typeof o.tolerancePx === 'number' && o.tolerancePx > 0 && o.tolerancePx < 1e6)) {
    throw new OptionError(`tolerancePx must be a positive number of pixels (got ${String(o.tolerancePx)})`);
  }
  if (o.maxSegments !== undefined && !(Number.isInteger(o.maxSegments) && o.maxSegments >= 8 && o.maxSegments <= 1024)) {
    throw new OptionError(`maxSegments must be a whole number 8–1024 (got ${String(o.maxSegments)})`);
  }
  if (o.visibility !== undefined && o.visibility !== 'exact' && o.visibility !== 'painter') {
    throw new OptionError(`visibility must be 'exact' or 'painter' (got ${JSON.stringify(o.visibility)})`);
  }
  if (o.shading !== undefined && o.shading !== 'gouraud' && o.shading !== 'flat') {
    throw new OptionError(`shading must be 'gouraud' or 'flat' (got ${JSON.stringify(o.shading)})`);
  }
  if (o.seamOverlap !== undefined && !(typeof o.seamOverlap === 'number' && o.seamOverlap >= 0 && o.seamOverlap <= 4)) {
    throw new OptionError(`seamOverlap must be a number of pixels 0–4 (got ${String(o.seamOverlap)})`);
  }
  if (o.outlineMasks !== undefined && typeof o.outlineMasks !== 'boolean') {
    throw new OptionError(`outlineMasks must be true or false (got ${JSON.stringify(o.outlineMasks)})`);
  }
  if (o.shadingTolerance !== undefined
    && !(typeof o.shadingTolerance === 'number' && o.shadingTolerance >= 0.25 && o.shadingTolerance <= 255)) {
    throw new OptionError(`shadingTolerance must be a number of colour steps 0.25–255 (got ${String(o.shadingTolerance)})`);
  }
  if (o.textureTolerance !== undefined && !(typeof o.textureTolerance === 'number' && o.textureTolerance >= 0.05 && o.textureTolerance <= 64)) {
    throw new OptionError(`textureTolerance must be a number of pixels 0.05–64 (got ${String(o.textureTolerance)})`);
  }
  if (o.normals !== undefined && !(NORMAL_WEIGHTINGS as readonly string[]).includes(o.normals)) {
    throw new OptionError(`normals must be one of ${NORMAL_WEIGHTINGS.map((w) => `'${w}'`).join(', ')} (got ${JSON.stringify(o.normals)})`);
  }
  if (o.backdrop !== undefined && typeof o.backdrop !== 'boolean') {
    throw new OptionError(`backdrop must be true or false (got ${JSON.stringify(o.backdrop)})`);
  }
  const d = DEFAULT_RENDER;
  return {
    tessellation: t ?? d.tessellation,
    tolerancePx: o.tolerancePx ?? d.tolerancePx,
    maxSegments: o.maxSegments ?? d.maxSegments,
    visibility: o.visibility ?? d.visibility,
    shading: o.shading ?? d.shading,
    seamOverlap: o.seamOverlap ?? d.seamOverlap,
    outlineMasks: o.outlineMasks ?? d.outlineMasks,
    shadingTolerance: o.shadingTolerance ?? d.shadingTolerance,
    textureTolerance: o.textureTolerance ?? d.textureTolerance,
    normals: o.normals ?? d.normals,
    backdrop: o.backdrop ?? d.backdrop,
    maxPolygons: limitOf(o, 'maxPolygons'),
  };
}

// ── Drawing styles ────────────────────────────────────────────────────────

/** Drawing styles (style/): shaded polygons, the flat planar map, pen and ink. */
export type Style = 'shaded' | 'regions' | 'pen-and-ink';
export const STYLES: readonly Style[] = ['shaded', 'regions', 'pen-and-ink'];

/** The renderer options a style needs: the regions and pen-and-ink styles map flat faces without seam overlap. */
export function renderOptionsFor<T extends RenderOptions>(style: Style | undefined, o: T): T {
  return style === undefined || style === 'shaded' ? o : { ...o, shading: 'flat', seamOverlap: 0 };
}

/** The pen of the pen-and-ink style (style/pen.ts). */
export interface PenOptions {
  /** Nib width at full pressure, px (default 0.9). */
  nib?: number;
  /** Waviness: how far a stroke strays from its path, px (default 0.35). */
  waviness?: number;
  /** Pressure variation of the width, 0–1 (default 0.35). */
  pressure?: number;
  /** Outline width, px (default 1.1). */
  outline?: number;
  /** Extra outline width on the side away from the light, as a fraction (default 1.2). */
  accent?: number;
  /** Seed of the strokes' waviness and pressure (default 1). */
  seed?: number;
  /** Ink colour 0xRRGGBB (default black). */
  ink?: number;
}

export const DEFAULT_PEN: Readonly<Required<PenOptions>> = { nib: 0.9, waviness: 0.35, pressure: 0.35, outline: 1.1, accent: 1.2, seed: 1, ink: 0 };

const PEN_RANGES: Record<keyof PenOptions, [number, number]> = {
  nib: [0.05, 20], waviness: [0, 20], pressure: [0, 1], outline: [0, 20], accent: [0, 10], seed: [-2147483648, 2147483647],
  ink: [0, 0xffffff],
};

/** The pen options, checked, with their defaults. */
export function resolvePen(p: PenOptions | undefined): Required<PenOptions> {
  if (p === undefined) return { ...DEFAULT_PEN };
  if (typeof p !== 'object' || p === null) throw new OptionError(`pen must be an object (got ${String(p)})`);
  for (const [k, v] of Object.entries(p)) {
    const r = PEN_RANGES[k as keyof PenOptions] as [number, number] | undefined;
    if (!r) throw new OptionError(`pen.${k} is not a pen option (${Object.keys(PEN_RANGES).join(', ')})`);
    if (typeof v !== 'number' || !(v >= r[0] && v <= r[1])) throw new OptionError(`pen.${k} must be a number ${r[0]}–${r[1]} (got ${String(v)})`);
  }
  return { ...DEFAULT_PEN, ...p };
}

// ── Pictures ──────────────────────────────────────────────────────────────

export interface OutputOptions extends RenderOptions, Limits {
  /** Picture size in pixels (default 512 × 512 for string output). */
  width?: number;
  height?: number;
  /** Decimals in SVG coordinates (0–6, default 1: 0.05 px at most). */
  precision?: number;
  /**
   * Fill behind the scene: a CSS colour (hex, rgb()/rgba(), or a name), or
   * null for a transparent picture. Default: the file's Background, else
   * black, X3D's default Background. Given, it overrides the file's.
   */
  background?: string | null;
  /** Viewpoint to render: index in document order, or its description or DEF. */
  viewpoint?: number | string;
  /**
   * 'shaded' (default): shaded polygons in visibility order; 'regions': the
   * visible part of every face exactly once, flat, one path per fill (for
   * print, plotters and editing); 'pen-and-ink': the scene drawn in ink
   * strokes and outlines. The last two default to a white background.
   */
  style?: Style;
  /** Pen-and-ink: nib, waviness, pressure, outline, accent, seed, ink. */
  pen?: PenOptions;
}

export interface StringOptions extends OutputOptions, Pick<ParseOptions, 'file' | 'parser' | 'DOMParser'> {
  /** Prefix of the SVG's gradient and pattern ids (default: made from the picture; see svg/string.ts). */
  idPrefix?: string;
  /**
   * Draw the scene as it is this many seconds after it loads (0–3600): its
   * TimeSensors and ROUTEs run from the load at a fixed step of 1/60 s, the
   * load at a fixed moment, so the picture is the same every time. Applies
   * when the scene is given as text or a parsed scene.
   */
  time?: number;
}

/** The output options every picture has, checked, with their defaults. */
export interface ResolvedOutput {
  width: number;
  height: number;
  precision: number;
  style: Style;
  pen: Required<PenOptions>;
  /** null: a transparent picture. */
  background: string | null;
}

export const DEFAULT_SIZE = 512;

/** `more` checks a caller's own options between the style and the pen (the Viewer's workers). */
export function resolveOutput(o: OutputOptions, more?: () => void): ResolvedOutput {
  const width = checkSize('width', o.width, DEFAULT_SIZE);
  const height = checkSize('height', o.height, DEFAULT_SIZE);
  const precision = checkPrecision(o.precision);
  const style = checkStyle(o.style);
  more?.();
  const pen = resolvePen(o.pen);
  const background = checkBackground(o.background, style === 'shaded' ? '#000000' : '#ffffff');
  return { width, height, precision, style, pen, background };
}

export function checkStyle(v: Style | undefined): Style {
  if (v === undefined) return 'shaded';
  if (!(STYLES as readonly unknown[]).includes(v)) {
    throw new OptionError(`style must be one of ${STYLES.map((x) => `'${x}'`).join(', ')} (got ${JSON.stringify(v)})`);
  }
  return v;
}

/** An SVG id prefix: a letter or _, then letters, digits, _ . - (so `url(#…)` needs no escaping). */
export function checkIdPrefix(v: string | undefined): string | undefined {
  if (v !== undefined && !(typeof v === 'string' && /^[A-Za-z_][\w.-]*$/.test(v))) {
    throw new OptionError(`idPrefix must start with a letter or _ and hold only letters, digits, _ . - (got ${JSON.stringify(v)})`);
  }
  return v;
}

export function checkSize(name: string, v: number | undefined, fallback: number): number {
  if (v === undefined) return fallback;
  if (typeof v !== 'number' || !Number.isFinite(v) || v <= 0 || v > 1e6) {
    throw new OptionError(`${name} must be a positive number of pixels (got ${String(v)})`);
  }
  return v;
}

export function checkPrecision(v: number | undefined): number {
  if (v === undefined) return 1;
  if (!Number.isInteger(v) || v < 0 || v > 6) throw new OptionError(`precision must be an integer 0–6 (got ${String(v)})`);
  return v;
}

const COLOR = /^(#[0-9a-fA-F]{3,8}|rgba?\(\s*[\d.%\s,/]+\)|[a-zA-Z]{3,24})$/;

export function checkBackground(v: string | null | undefined, fallback = '#000000'): string | null {
  if (v === undefined) return fallback;
  if (v === null || v === 'none' || v === 'transparent') return null;
  if (typeof v !== 'string' || !COLOR.test(v.trim())) {
    throw new OptionError(`background must be a CSS colour such as #ffffff, rgb(…) or a colour name (got ${String(v)})`);
  }
  return v.trim();
}

// ── The live picture ──────────────────────────────────────────────────────

export type NavigationMode = 'EXAMINE' | 'WALK' | 'FLY' | 'LOOKAT' | 'NONE';
export const NAVIGATION_MODES: readonly NavigationMode[] = ['EXAMINE', 'WALK', 'FLY', 'LOOKAT', 'NONE'];

export interface ViewerOptions extends OutputOptions, Pick<ParseOptions, 'parser' | 'DOMParser'> {
  /** Pointer, wheel and keyboard navigation (default true). */
  interactive?: boolean;
  /** Start in this navigation mode instead of the scene's NavigationInfo type. */
  navigation?: NavigationMode;
  /** Draw coarser frames while the camera moves to keep 30 frames per second (default true). */
  adaptive?: boolean;
  /**
   * Play the scene's animation (TimeSensors and ROUTEs) once it loads
   * (default true). A reader who prefers reduced motion gets it paused
   * until play() is called.
   */
  autoplay?: boolean;
  /**
   * Hears errors that happen between calls — in an animation frame or an
   * input event — instead of letting them reach the page (default: console.error).
   */
  onError?: (error: Error) => void;
  /** Hears that the bound Viewpoint or the navigation mode changed, or that an inlined file arrived, by whatever means (keys, menus, calls). */
  onChange?: (what: 'viewpoint' | 'mode' | 'inline') => void;
  /**
   * Read the files the scene's Inlines name with the page's fetch,
   * relative to the scene's file, drawing the scene again as each arrives
   * (default true; false leaves them out).
   */
  inlines?: boolean;
  /**
   * Compute frames in a Web Worker, the page only writing the DOM: true,
   * false (the default), or 'auto' — a worker when the scene's first frame
   * took AUTO_WORKER_MS or more to compute (style included).
   * Edits made with scene.setField after loading reach the page's copy only.
   */
  worker?: boolean | 'auto';
  /**
   * With a worker: how many (default 1, the pipeline). More than one draw
   * the shaded style as object groups — each a share of the shapes, merged
   * back to front by centre depth, so across groups as painter's order
   * does; the other styles need the whole scene and keep one.
   */
  workers?: number;
}

/**
 * 'auto' moves drawing to a worker when a frame's compute (and style)
 * takes at least this long, ms. A worker takes only the compute off the
 * page, and adds latency; below this the compute is too small a share of a
 * frame for that to pay (BENCHMARKS.md, "Parallel rendering in the
 * browser").
 */
export const AUTO_WORKER_MS = 25;

/** The Viewer's own options, checked, with their defaults. */
export interface ResolvedViewer extends ResolvedOutput {
  interactive: boolean;
  adaptive: boolean;
  worker: boolean | 'auto';
  workers: number;
}

/** The Viewer's options: the output options, then its own, checked in that order, with their defaults. */
export function resolveViewer(o: ViewerOptions): ResolvedViewer {
  const out = resolveOutput(o, () => {
    if (o.worker !== undefined && o.worker !== true && o.worker !== false && o.worker !== 'auto') {
      throw new OptionError(`worker must be true, false or 'auto' (got ${JSON.stringify(o.worker)})`);
    }
    if (o.workers !== undefined && !(Number.isInteger(o.workers) && o.workers >= 1 && o.workers <= 16)) {
      throw new OptionError(`workers must be a whole number 1–16 (got ${String(o.workers)})`);
    }
  });
  if (o.navigation !== undefined) checkMode(o.navigation);
  return {
    ...out, interactive: o.interactive !== false, adaptive: o.adaptive !== false, worker: o.worker ?? false, workers: o.workers ?? 1,
  };
}

export function checkMode(mode: NavigationMode): void {
  if (!NAVIGATION_MODES.includes(mode)) throw new OptionError(`navigation must be one of ${NAVIGATION_MODES.join(', ')} (got ${String(mode)})`);
}
