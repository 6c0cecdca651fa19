/**
 * The script-tag bundle (dist/x3d-svg.iife.js): the whole API as the global
 * `X3DSVG`, and the `<x3d-svg>` element and inline `<X3D>` upgrade ready
 * for use.
 */

export * from './index.js';
export { defineX3DSvg, upgradeInline } from './element/define.js';
