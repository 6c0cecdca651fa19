/**
 * The command's output formats: the SVG as it is, or turned into a PNG
 * (resvg) or a PDF (pdfkit + svg-to-pdfkit). Both converters are optional
 * dependencies, imported only when a PNG or a PDF is asked for, so the SVG
 * path never loads them and works without them.
 *
 * The PDF library was chosen by measurement (bench/pdf.mjs: each
 * candidate's PDF rasterized by poppler and compared with resvg's PNG of
 * the same SVG). pdfkit + svg-to-pdfkit turns the renderer's
 * userSpaceOnUse <linearGradient>s into axial shadings, its hatching
 * <pattern>s into tiling patterns and each path into one fill, and came as
 * close as jsPDF + svg2pdf.js or closer on every SVG tried (mean error per
 * pixel 0.20 against 0.21 on the shaded seed scene, 4.30 against 4.59 on
 * hatching, 0.64 against 0.76 on regions; a tie on pen-and-ink strokes),
 * with no DOM: svg2pdf.js needs one (jsdom, megabytes to load in every
 * thread) and failed there on Text's labels.
 */

import { createHash } from 'node:crypto';

export type Format = 'svg' | 'png' | 'pdf';
export const FORMATS: readonly Format[] = ['svg', 'png', 'pdf'];

/** The format a file name's extension names (.svg, .png, .pdf, any case), or null. */
export function formatOfPath(path: string): Format | null {
  const m = /\.(svg|png|pdf)$/i.exec(path);
  return m ? (m[1]!.toLowerCase() as Format) : null;
}

/** A converter the format needs is not installed (or cannot load). */
export class MissingDependency extends Error {}

/** Turns a picture's SVG into the bytes of its format (the SVG text itself for svg). */
export type Encoder = (svg: string) => Promise<string | Uint8Array>;

/** What the PNG and PDF converters take from the command line. */
export interface EncodeSettings {
  format: Format;
  /** PNG: device pixels per SVG pixel. */
  scale?: number;
  /** PDF: the creation date written into the file, ms since 1970 (default: now). */
  date?: number;
}

/** The encoder of a format, its library loaded; a MissingDependency when the library is not there. */
export async function encoderFor(settings: EncodeSettings): Promise<Encoder> {
  if (settings.format === 'png') {
    const png = await pngEncoder(settings.scale ?? 1);
    return async (svg) => png(svg);
  }
  if (settings.format === 'pdf') return pdfEncoder(settings.date);
  return async (svg) => svg;
}

/** Imports an optional dependency; `what` names the output that needs it. */
async function optional(name: string, what: string): Promise<Record<string, unknown>> {
  try {
    // a specifier in a variable: the type checker and bundlers leave it alone
    const spec = name;
    return (await import(spec)) as Record<string, unknown>;
  } catch (e) {
    // not there at all, or there and broken (a native part missing for this platform, say)
    const why = notFound(e) ? '' : ` (it did not load: ${String((e as Error)?.message ?? e).split('\n')[0]})`;
    throw new MissingDependency(`${what} output needs the optional dependency ${name}: npm install ${name}${why}`);
  }
}

/** The error, or one it wraps, says a module was not found. */
function notFound(e: unknown): boolean {
  for (let c = e, depth = 0; c && depth < 5; c = (c as Error).cause, depth++) {
    const code = (c as NodeJS.ErrnoException).code;
    if (code === 'ERR_MODULE_NOT_FOUND' || code === 'MODULE_NOT_FOUND') return true;
  }
  return false;
}

interface ResvgModule {
  Resvg: new (svg: string, options: object) => { render(): { asPng(): Uint8Array } };
}

/** SVG → PNG at `scale` device pixels per SVG pixel. */
export async function pngEncoder(scale: number): Promise<(svg: string) => Uint8Array> {
  const { Resvg } = await optional('@resvg/resvg-js', 'PNG') as unknown as ResvgModule;
  // The renderer draws Text as paths; its <text> labels are transparent,
  // for searching only, so no system font is needed (loading them is slow).
  const options = { fitTo: { mode: 'zoom', value: scale }, font: { loadSystemFonts: false }, logLevel: 'off' };
  // resvg composites mix-blend-mode but not plus-lighter (CSS Compositing level 2), which it would
  // paint as normal: the emissive and specular terms over a textured face (faces/texture.ts) are
  // added by `screen` instead, a + b − ab, off from the sum by the product of the two
  return (svg) => new Uint8Array(new Resvg(svg.replaceAll('mix-blend-mode:plus-lighter', 'mix-blend-mode:screen'), options).render().asPng());
}

/**
 * The date a run's PDFs carry: SOURCE_DATE_EPOCH (seconds), the convention
 * of reproducible builds, when it is set; else now.
 */
export function creationDate(env: NodeJS.ProcessEnv = process.env): number {
  const epoch = env.SOURCE_DATE_EPOCH;
  return epoch !== undefined && /^\d+$/.test(epoch) ? Number(epoch) * 1000 : Date.now();
}

interface PdfDocument {
  on(event: 'data', f: (chunk: Uint8Array) => void): void;
  on(event: 'end', f: () => void): void;
  on(event: 'error', f: (e: Error) => void): void;
  end(): void;
  info: Record<string, unknown>;
  _id: unknown;
}
type PdfDocumentClass = new (options: object) => PdfDocument;
type SvgToPdf = (doc: PdfDocument, svg: string, x: number, y: number, options: object) => void;

/** A CSS pixel is 3/4 of a PDF point (96 px to the inch). */
const POINTS_PER_PX = 0.75;

/** The width and height the renderer wrote on the <svg> element, in px. */
function sizeOf(svg: string): [number, number] {
  const head = /<svg\b[^>]*>/.exec(svg)?.[0] ?? '';
  const w = Number(/\swidth="([\d.]+)"/.exec(head)?.[1]), h = Number(/\sheight="([\d.]+)"/.exec(head)?.[1]);
  return [w > 0 ? w : 512, h > 0 ? h : 512];
}

const ENTITIES: Record<string, string> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };

/** The SVG's <title>, unescaped, or ''. */
function titleOf(svg: string): string {
  const t = /<title>([^<]*)<\/title>/.exec(svg)?.[1] ?? '';
  return t.replace(/&(amp|lt|gt|quot|apos);/g, (_, e: string) => ENTITIES[e]!);
}

/**
 * SVG → a one-page PDF of the picture's size (96 px to the inch), vector
 * throughout. Its date is `date` and its ID a hash of the SVG, so the same
 * picture gives the same bytes from any thread of a run (and from any run,
 * with SOURCE_DATE_EPOCH: see creationDate).
 */
export async function pdfEncoder(date = Date.now()): Promise<(svg: string) => Promise<Uint8Array>> {
  const PDFDocument = (await optional('pdfkit', 'PDF')).default as PdfDocumentClass;
  const toPdf = (await optional('svg-to-pdfkit', 'PDF')).default as SvgToPdf;
  return (svg) => new Promise<Uint8Array>((resolve, reject) => {
    const [w, h] = sizeOf(svg).map((v) => v * POINTS_PER_PX) as [number, number];
    const title = titleOf(svg);
    const doc = new PDFDocument({
      size: [w, h], margin: 0, compress: true,
      info: { Creator: 'x3d-svg', ...(title ? { Title: title } : {}), CreationDate: new Date(date) },
    });
    // by default the ID hashes the date and title only: pictures of one run would share it
    doc._id = createHash('md5').update(svg).digest();
    const chunks: Uint8Array[] = [];
    doc.on('data', (c) => chunks.push(c));
    doc.on('error', reject);
    doc.on('end', () => resolve(new Uint8Array(Buffer.concat(chunks))));
    try {
      toPdf(doc, svg, 0, 0, { width: w, height: h, preserveAspectRatio: 'none', warningCallback: () => {} });
      doc.end();
    } catch (e) {
      reject(e);
    }
  });
}
