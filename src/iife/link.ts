/**
 * style/link.ts for the script-tag bundle: the regions and pen-and-ink
 * styles live in dist/x3d-svg.styles.js, which the Viewer loads by itself;
 * renderToString and drawStyle, being synchronous, need it loaded first
 * (`await X3DSVG.loadStyles()`).
 */

import { OptionError } from '../options.js';
import type { LayeredStyles } from '../style/draw.js';

/** The styles' code, once x3d-svg.styles.js has defined it. */
export function linkedStyles(): LayeredStyles {
  const styles = (globalThis as { X3DSVGStyles?: LayeredStyles }).X3DSVGStyles;
  if (!styles) {
    throw new OptionError('the regions and pen-and-ink styles are in x3d-svg.styles.js: '
      + 'await X3DSVG.loadStyles() before renderToString with a style');
  }
  return styles;
}

export const drawStyle: LayeredStyles['drawStyle'] = (...args) => linkedStyles().drawStyle(...args);
