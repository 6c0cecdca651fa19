/**
 * The parts of the viewer a page may never use, loaded on first use. As an
 * ES module this is a dynamic import, which bundlers put in a chunk of its
 * own; the script-tag bundle swaps this file for lazy.iife.ts.
 */

export type TravelModule = typeof import('./travel.js');

export const loadTravel = (): Promise<TravelModule> => import('./travel.js');
