/**
 * The regions and pen-and-ink styles' code for drawing synchronously
 * (renderToString, drawStyle): as an ES module it is simply imported. The
 * script-tag bundle swaps this file for iife/link.ts, since that code is a
 * script of its own there.
 */

import type { LayeredStyles } from './draw.js';
import * as styles from './styles.js';

export const drawStyle = styles.drawStyle;

/** The styles' code: here, always. */
export const linkedStyles = (): LayeredStyles => styles;
