/**
 * The parts of the viewer a page may never use, loaded on first use. As an
 * ES module this is a dynamic import, which bundlers put in a chunk of its
 * own; the script-tag bundle swaps this file for iife/lazy.ts.
 */

import type { LayeredStyles } from '../style/draw.js';

export type TravelModule = typeof import('./travel.js');
export type StylesModule = LayeredStyles;

export const loadTravel = (): Promise<TravelModule> => import('./travel.js');
/** The regions and pen-and-ink styles, with the polygon clipper they need. */
export const loadStyles = (): Promise<StylesModule> => import('../style/styles.js');
