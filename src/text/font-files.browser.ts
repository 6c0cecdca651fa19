/**
 * text/font-files.ts in a page (bundlers take this one through the
 * package's "browser" field; the demo site's build aliases it): glyph data
 * is fetched once per face from fonts/ beside the package's dist/ (or the
 * site's assets), when a scene first needs it; the Viewer draws the Text
 * once it arrives (fonts.ts tells it).
 */

import { faceFetcher } from './fonts.js';

/** This module's URL, read apart from new URL() so bundlers do not take the fonts for assets of their own to resolve. */
const HERE: string = import.meta.url;

/** Starts fetching face `name` if it is not read yet; returns whether it is there now. */
export const needFace = faceFetcher((name) => new URL(`../fonts/${name}.json`, HERE).href);
