/**
 * Pictures to take away: the SVG document of a view, rasterized by the
 * browser into PNG, JPEG or WebP at a chosen scale (Viewer.toBlob and the
 * element's Save PNG).
 */

/** How a view is rasterized. */
export interface ImageOptions {
  /** Device pixels per picture pixel (default 1; 2 for a sharp picture on a high-density screen or in print). */
  scale?: number;
  /** For 'image/jpeg' and 'image/webp': quality from 0 to 1 (the browser's default otherwise). */
  quality?: number;
}

/** The largest side of a raster a browser's canvas reliably holds. */
export const MAX_RASTER_SIDE = 16384;

/** The SVG document as a Blob of `type`: 'image/svg+xml' as it is, any other type drawn on a canvas by the browser. */
export async function rasterize(svg: string, width: number, height: number, type: string, options: ImageOptions = {}): Promise<Blob> {
  if (type === 'image/svg+xml') return new Blob([svg], { type });
  const scale = options.scale ?? 1;
  if (!(typeof scale === 'number' && Number.isFinite(scale) && scale > 0)) throw new RangeError(`scale must be a number above 0 (got ${String(scale)})`);
  const w = Math.round(width * scale), h = Math.round(height * scale);
  if (w < 1 || h < 1 || w > MAX_RASTER_SIDE || h > MAX_RASTER_SIDE) {
    throw new RangeError(`a ${w} × ${h} raster is past what a canvas holds (1 to ${MAX_RASTER_SIDE} pixels a side): choose a smaller scale`);
  }
  if (typeof document === 'undefined' || typeof Image === 'undefined') throw new Error(`rasterizing to ${type} needs a browser; in Node use the command (x3d-svg scene.x3d -o out.png)`);
  const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  try {
    const image = new Image(w, h);
    image.src = url;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = w;
    canvas.height = h;
    const g = canvas.getContext('2d');
    if (!g) throw new Error('the browser gave no 2D canvas to rasterize on');
    g.drawImage(image, 0, 0, w, h);
    const blob = await new Promise<Blob | null>((ok) => canvas.toBlob(ok, type, options.quality));
    // a browser that cannot write the type falls back to PNG: say so rather than hand back another format
    if (!blob || blob.type !== type) throw new Error(`the browser cannot write ${type}${blob ? ` (it wrote ${blob.type})` : ''}`);
    return blob;
  } finally {
    URL.revokeObjectURL(url);
  }
}
