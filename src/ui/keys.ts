/**
 * The keys and gestures a viewer answers (ui/controls.ts, ui/travel.ts), in
 * one list: the picture's description for assistive technology and the
 * element's `?` panel are both made from it.
 */

/** [keys, what they do] in EXAMINE (the default mode). */
export const EXAMINE_KEYS: readonly (readonly [string, string])[] = [
  ['Drag', 'turn about the centre of rotation'],
  ['Shift+drag, right drag', 'slide sideways'],
  ['Wheel, pinch', 'zoom'],
  ['← → ↑ ↓', 'turn'],
  ['Shift+arrows', 'slide'],
  ['+ −', 'zoom'],
  ['Home', 'back to the Viewpoint'],
  ['Page Up, Page Down', 'previous, next Viewpoint'],
  ['A', 'show all'],
  ['?', 'show these keys'],
];

/** [keys, what they do] in WALK and FLY. */
export const TRAVEL_KEYS: readonly (readonly [string, string])[] = [
  ['Drag', 'walk ahead or back and turn (FLY: steer)'],
  ['Right drag', 'slide sideways, up and down'],
  ['↑ ↓', 'ahead, back'],
  ['← →', 'turn'],
  ['Wheel', 'ahead, back'],
];

/** The keys as one sentence, for the picture's description. */
export function keysSentence(): string {
  return 'Drag to turn, scroll or pinch to zoom; arrow keys turn, + and − zoom, Home resets, Page Up and Page Down change Viewpoint, A shows all.';
}
