/**
 * The script-tag bundle (dist/x3d-svg.iife.js): the whole API as the global
 * `X3DSVG`, and the `<x3d-svg>` element and inline `<X3D>` upgrade ready
 * for use.
 */

export * from '../index.js';
export { defineX3DSvg, upgradeInline } from '../element/define.js';
/** Loads dist/x3d-svg.styles.js (the regions and pen-and-ink styles) from beside this bundle; renderToString needs it first. */
export { loadStyles } from '../ui/lazy.js';
