/**
 * The toolbar's Save SVG, Save PNG and Print: a download through an
 * `<a download>` and an object URL, and printing the picture alone, as
 * vectors, from a hidden frame holding only the SVG.
 */

import { MAX_RASTER_SIDE } from '../ui/export.js';
import { fileLabel } from './sources.js';

/** The name a saved picture gets: the scene file's, without its extension, else "scene". */
export function baseName(src: string | undefined): string {
  if (!src) return 'scene';
  let name = fileLabel(src);
  try {
    name = decodeURIComponent(name);
  } catch {
    // a stray % stays as it is
  }
  name = name.replace(/\.(x3d|x3dv|xml|wrl)(\.gz)?$/i, '').replace(/[\\/:*?"<>|\u0000-\u001f]+/g, '_').trim();
  return name === '' || /^\.+$/.test(name) ? 'scene' : name;
}

/** The scale of a saved PNG: the screen's density, at least 2, and no more than a canvas holds. */
export function pngScale(width: number, height: number, devicePixelRatio: number | undefined): number {
  const wanted = Math.max(2, Number.isFinite(devicePixelRatio) ? devicePixelRatio! : 1);
  return Math.min(wanted, MAX_RASTER_SIDE / Math.max(width, height, 1));
}

/** Downloads `blob` as `name`; the anchor goes in `parent` for the click, and the URL is let go soon after. */
export function download(parent: ParentNode & Node, blob: Blob, name: string): void {
  const doc = parent.ownerDocument ?? (parent as Document);
  const url = URL.createObjectURL(blob);
  const a = doc.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  parent.append(a);
  try {
    a.click();
  } finally {
    a.remove();
    // the browser reads the URL after the click returns
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }
}

/** What the print document says about its page: margins, and the picture scaled to fit one page. */
export const PRINT_STYLE = '@page { margin: 1cm } html, body { margin: 0; background: #fff } '
  + 'svg { display: block; width: 100%; height: auto; max-height: 100vh; page-break-inside: avoid; break-inside: avoid; '
  + 'print-color-adjust: exact; -webkit-print-color-adjust: exact }';

const escape = (s: string): string => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * Prints `svg` (a standalone SVG document) alone: a hidden frame in
 * `parent` holds it in a page of its own, and its window's print() is
 * called once it has loaded. The frame goes once printing is over (or
 * when the next print replaces it). `failed` hears what went wrong.
 */
export function printSVG(parent: ParentNode & Node, svg: string, title: string, failed: (e: unknown) => void): HTMLIFrameElement {
  const doc = parent.ownerDocument ?? (parent as Document);
  for (const old of Array.from(parent.querySelectorAll('iframe.print'))) old.remove();
  const frame = doc.createElement('iframe');
  frame.className = 'print';
  frame.title = `Print: ${title}`;
  frame.tabIndex = -1;
  frame.setAttribute('aria-hidden', 'true');
  frame.setAttribute('style', 'position: absolute; width: 0; height: 0; border: 0; visibility: hidden');
  const body = svg.replace(/^\s*<\?xml[^>]*\?>\s*/, '').replace(/^\s*<!DOCTYPE[^>]*>\s*/i, '');
  frame.srcdoc = `<!doctype html><html><head><meta charset="utf-8"><title>${escape(title)}</title><style>${PRINT_STYLE}</style></head><body>${body}</body></html>`;
  let printed = false;
  frame.addEventListener('load', () => {
    if (printed) return;
    printed = true;
    try {
      const win = frame.contentWindow;
      if (!win) throw new Error('the browser gave the print frame no window');
      win.addEventListener('afterprint', () => setTimeout(() => frame.remove(), 0), { once: true });
      win.print();
    } catch (e) {
      frame.remove();
      failed(e);
    }
  });
  parent.append(frame);
  return frame;
}
