// Comparing x3d-svg's picture with the analytic reference (raycast.mjs).
//
// Our SVG is rasterized by a real SVG rasterizer (resvg) at the reference's
// size, once as drawn and once as an object-ID picture (each shape one flat
// colour, anti-aliasing off). The metrics, visibility kept apart from shading:
//   wrongObject   fraction of covered pixels (by either picture) whose
//                 object differs, centre sample against ID picture;
//   wrongInterior the same over pixels away from any outline (the pixel and
//                 its four neighbours show one object in the reference): a
//                 visibility error, free of edge sampling;
//   meanColor / p99Color   absolute RGB difference, 0–255, over pixels that
//                 both pictures cover completely with one object (every
//                 reference sample on it, our picture opaque there);
//   silhouettePx  mean distance between the two outlines in pixels: the
//                 summed difference of coverage (the reference's supersampled
//                 coverage against our polygons' union, anti-aliased), divided by the
//                 length of the reference's outline (4-neighbour crossings
//                 × π/4, the mean of |cos| + |sin| over directions);
//   imageError    mean absolute RGB difference, 0–255, over every pixel
//                 either picture covers — one number for the whole error.
import { Resvg } from '@resvg/resvg-js';

export function rasterize(svg) {
  const r = new Resvg(svg, { background: 'rgba(0,0,0,0)', font: { loadSystemFonts: false } }).render();
  return { width: r.width, height: r.height, pixels: r.pixels };
}

/**
 * The frame as an object-ID SVG: polygon fill encodes shape id + 1, no
 * anti-aliasing; coordinates rounded to `precision` decimals like the output.
 */
export function idSvg(frame, precision = 1) {
  const k = 10 ** precision;
  const parts = [`<svg xmlns="http://www.w3.org/2000/svg" width="${frame.width}" height="${frame.height}" viewBox="0 0 ${frame.width} ${frame.height}">${outlineClips(frame, precision, true)}<g shape-rendering="crispEdges">`];
  let mask = -1;
  for (let i = 0; i < frame.count; i++) {
    const p = frame.order[i];
    mask = maskRun(parts, frame, p, mask);
    const code = frame.shape[p] + 1;
    let pts = '';
    for (let v = frame.start[p]; v < frame.start[p + 1]; v++) pts += `${Math.round(frame.xy[v * 2] * k) / k},${Math.round(frame.xy[v * 2 + 1] * k) / k} `;
    parts.push(`<polygon points="${pts}" fill="rgb(${code & 255},${(code >> 8) & 255},${(code >> 16) & 255})"/>`);
  }
  if (mask >= 0) parts.push('</g>');
  parts.push('</g></svg>');
  return parts.join('');
}

/** The frame's outline masks (pipeline/outlines.ts) as clip paths (`crisp`: not anti-aliased): what a masked layer covers is its polygons within its outline. */
function outlineClips(frame, precision, crisp) {
  const o = frame.outlines, k = 10 ** precision;
  if (!o || o.count === 0) return '';
  let defs = '<defs>';
  for (let m = 0; m < o.count; m++) {
    let d = '';
    for (let v = o.start[m]; v < o.start[m + 1]; v++) d += `${v === o.start[m] ? 'M' : 'L'}${Math.round(o.xy[v * 2] * k) / k} ${Math.round(o.xy[v * 2 + 1] * k) / k}`;
    defs += `<clipPath id="outline${m}"><path d="${d}Z"${crisp ? ' shape-rendering="crispEdges"' : ''}/></clipPath>`;
  }
  return `${defs}</defs>`;
}

/** Opens and closes the clipped groups of masked runs as the draw order goes from one to the next; returns polygon p's mask. */
function maskRun(parts, frame, p, open) {
  const m = frame.mask ? frame.mask[p] : -1;
  if (m === open) return open;
  if (open >= 0) parts.push('</g>');
  if (m >= 0) parts.push(`<g clip-path="url(#outline${m})">`);
  return m;
}

/**
 * The frame's coverage alone: every polygon as a sub-path of one path, so
 * the rasterizer anti-aliases only the outline of their union — no seams
 * between neighbouring polygons to count as uncovered.
 */
export function coverageSvg(frame, precision = 1) {
  const k = 10 ** precision;
  // one path of the unmasked polygons, and one per masked layer clipped by its outline
  const paths = new Map();
  for (let i = 0; i < frame.count; i++) {
    const p = frame.order[i], m = frame.mask ? frame.mask[p] : -1;
    let d = paths.get(m) ?? '';
    for (let v = frame.start[p]; v < frame.start[p + 1]; v++) {
      d += `${v === frame.start[p] ? 'M' : 'L'}${Math.round(frame.xy[v * 2] * k) / k} ${Math.round(frame.xy[v * 2 + 1] * k) / k}`;
    }
    paths.set(m, `${d}Z`);
  }
  const body = [...paths].map(([m, d]) => `<path d="${d}" fill="#fff" fill-rule="nonzero"${m >= 0 ? ` clip-path="url(#outline${m})"` : ''}/>`).join('');
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${frame.width}" height="${frame.height}">${outlineClips(frame, precision, false)}${body}</svg>`;
}

/**
 * `drawn`: our picture rasterized; `ids`: idSvg rasterized; `outline`
 * (optional): coverageSvg rasterized — without it, the drawn picture's alpha
 * stands for coverage (seams then count as outline error).
 */
export function compare(reference, drawn, ids, outline = drawn) {
  const { width, height } = reference;
  const n = width * height;
  let covered = 0, wrong = 0, coverageDiff = 0, crossings = 0, union = 0, unionError = 0, interior = 0, wrongInside = 0;
  const errors = [];
  const ourId = (i) => {
    if (ids.pixels[i * 4 + 3] < 128) return -1;
    return (ids.pixels[i * 4] | (ids.pixels[i * 4 + 1] << 8) | (ids.pixels[i * 4 + 2] << 16)) - 1;
  };
  const refIn = (x, y) => x >= 0 && y >= 0 && x < width && y < height && reference.id[y * width + x] >= 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      const a = reference.id[i], b = ourId(i);
      if (a >= 0 || b >= 0) {
        covered++;
        if (a !== b) wrong++;
      }
      if (x + 1 < width && (a >= 0) !== refIn(x + 1, y)) crossings++;
      if (y + 1 < height && (a >= 0) !== refIn(x, y + 1)) crossings++;
      if (x > 0 && y > 0 && x + 1 < width && y + 1 < height) {
        const same = reference.id[i - 1] === a && reference.id[i + 1] === a && reference.id[i - width] === a && reference.id[i + width] === a;
        if (same && (a >= 0 || b >= 0)) {
          interior++;
          if (a !== b) wrongInside++;
        }
      }
      const alpha = drawn.pixels[i * 4 + 3] / 255;
      coverageDiff += Math.abs(reference.coverage[i] - outline.pixels[i * 4 + 3] / 255);
      const ref = [reference.rgb[i * 3] * 255, reference.rgb[i * 3 + 1] * 255, reference.rgb[i * 3 + 2] * 255];
      // resvg's pixels are premultiplied: they are our picture over black, like the reference's background
      const ours = [drawn.pixels[i * 4], drawn.pixels[i * 4 + 1], drawn.pixels[i * 4 + 2]];
      const e = (Math.abs(ours[0] - ref[0]) + Math.abs(ours[1] - ref[1]) + Math.abs(ours[2] - ref[2])) / 3;
      if (reference.coverage[i] > 0 || alpha > 0) { union++; unionError += e; }
      if (reference.pure[i] && a >= 0 && alpha === 1 && a === b) errors.push(e);
    }
  }
  errors.sort((p, q) => p - q);
  const mean = errors.length ? errors.reduce((s, e) => s + e, 0) / errors.length : 0;
  return {
    pixels: n,
    wrongObject: covered ? wrong / covered : 0,
    wrongInterior: interior ? wrongInside / interior : 0,
    meanColor: mean,
    p99Color: errors.length ? errors[Math.min(errors.length - 1, Math.floor(errors.length * 0.99))] : 0,
    silhouettePx: crossings ? coverageDiff / (crossings * Math.PI / 4) : 0,
    imageError: union ? unionError / union : 0,
  };
}
