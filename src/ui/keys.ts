/**
 * The keys and gestures a viewer answers (ui/controls.ts, ui/travel.ts), in
 * one list: the picture's description for assistive technology and the
 * element's `?` panel are both made from it.
 */

import type { NavigationMode } from '../options.js';

/** Keys every mode answers (the `?` list is the element's and the demo's, not a bare Viewer's). */
const EVERY_MODE: readonly (readonly [string, string])[] = [
  ['Home', 'back to the Viewpoint'],
  ['Page Up, Page Down', 'previous, next Viewpoint'],
  ['A', 'show all'],
  ['?', 'show or hide these keys'],
];

/** [keys, what they do] in EXAMINE (the default mode). */
export const EXAMINE_KEYS: readonly (readonly [string, string])[] = [
  ['Drag', 'turn about the centre of rotation'],
  ['Shift+drag, right drag', 'slide sideways'],
  ['Wheel, pinch', 'zoom'],
  ['← → ↑ ↓', 'turn'],
  ['Shift+arrows', 'slide'],
  ['+ −', 'zoom'],
  ...EVERY_MODE,
];

/** [keys, what they do] in WALK and FLY. */
export const TRAVEL_KEYS: readonly (readonly [string, string])[] = [
  ['Drag', 'walk ahead or back and turn (FLY: steer)'],
  ['Right drag', 'slide sideways, up and down'],
  ['↑ ↓', 'ahead, back'],
  ['← →', 'turn'],
  ['Wheel', 'ahead, back'],
];

const LOOKAT_KEYS: readonly (readonly [string, string])[] = [
  ['Click', 'turn to an object and move in'],
  ['Wheel', 'zoom'],
];

/** The keys and gestures that work in `mode`, for the `?` panel. */
export function keysFor(mode: NavigationMode): readonly (readonly [string, string])[] {
  switch (mode) {
    case 'WALK': case 'FLY': return [...TRAVEL_KEYS, ...EVERY_MODE];
    case 'LOOKAT': return [...LOOKAT_KEYS, ...EVERY_MODE];
    case 'NONE': return EVERY_MODE;
    default: return EXAMINE_KEYS;
  }
}

/** The keys as one sentence, for the picture's description; `help`: where `?` lists them too. */
export function keysSentence(help = false): string {
  return 'Drag to turn, scroll or pinch to zoom; arrow keys turn, + and − zoom, Home resets, Page Up and Page Down change Viewpoint, A shows all'
    + (help ? ', ? lists the keys.' : '.');
}

/**
 * The picture's description for assistive technology: the WorldInfo
 * title's info, the Viewpoints by name and, where the reader navigates,
 * the keys.
 */
export function sceneDescription(info: readonly string[], viewpoints: readonly string[], interactive: boolean): string {
  const parts: string[] = [];
  if (info.length) parts.push(info.join(' '));
  if (viewpoints.length) parts.push(`Viewpoints: ${viewpoints.join(', ')}.`);
  if (interactive) parts.push(keysSentence());
  return parts.join(' ');
}
