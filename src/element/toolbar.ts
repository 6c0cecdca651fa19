/**
 * The element's toolbar: the fixed views, Reset and Fit all; the Viewpoint
 * and navigation menus where there is a choice; Save SVG, Save PNG and
 * Print; Play or Pause for a scene that moves; and the `?` button for the keys, at the end of the last row. The
 * controls wrap one by one, a little space after each kind setting them
 * apart (at a row's end it is out of sight).
 */

import type { NavigationMode } from '../options.js';
import { VIEW_NAMES, type ViewName } from '../ui/navigate.js';
import type { Viewer } from '../ui/viewer.js';

/** What the toolbar asks of its element. */
export interface ToolbarHost {
  /** Runs `f`, showing what it throws in the element's status line. */
  guard(f: () => unknown): void;
  /** A failure to show there (a mode whose code did not load). */
  fail(e: unknown): void;
  save(type: 'svg' | 'png'): void;
  print(): void;
  toggleKeys(): void;
  /** The keys panel: its id and whether it is open. */
  readonly keysId: string;
  readonly keysOpen: boolean;
}

/** The controls that follow the viewer's state. */
export interface ToolbarControls {
  viewpoint: HTMLSelectElement | null;
  mode: HTMLSelectElement | null;
  keys: HTMLButtonElement;
  /** Play or Pause, for a scene with an animation (null otherwise). */
  play: HTMLButtonElement | null;
  /** Shows the viewer's playing state again (after play() or pause() from the page). */
  sync(): void;
}

/** Fills `bar` with the controls for `v`. */
export function fillToolbar(bar: HTMLElement, v: Viewer, name: string, host: ToolbarHost): ToolbarControls {
  const doc = bar.ownerDocument;
  bar.setAttribute('aria-label', `${name}: view and picture`);
  const button = (label: string, title: string, act: () => void): HTMLButtonElement => {
    const b = doc.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.title = title;
    b.addEventListener('click', () => host.guard(act));
    bar.append(b);
    return b;
  };

  for (const view of VIEW_NAMES) button(view[0]!.toUpperCase() + view.slice(1), `View from the ${view}`, () => v.view(view as ViewName));
  button('Reset', 'Back to the Viewpoint (Home)', () => v.view('reset'));
  button('Fit all', 'Show the whole scene (A)', () => v.fitAll()).className = 'end';

  const out: ToolbarControls = { viewpoint: null, mode: null, keys: null!, play: null, sync: () => undefined };
  const vps = v.viewpoints, modes = v.modes;
  if (vps.length > 1) {
    const select = out.viewpoint = doc.createElement('select');
    select.setAttribute('aria-label', 'Viewpoint');
    select.title = 'Viewpoint (Page Up, Page Down)';
    vps.forEach((d, i) => select.add(new Option(d, String(i), false, i === v.viewpoint)));
    select.addEventListener('change', () => host.guard(() => v.setViewpoint(Number(select.value))));
    select.className = modes.length > 1 ? '' : 'end';
    bar.append(select);
  }
  if (modes.length > 1) {
    const select = out.mode = doc.createElement('select');
    select.setAttribute('aria-label', 'Navigation');
    select.title = 'Navigation mode';
    for (const m of modes) select.add(new Option(m[0] + m.slice(1).toLowerCase(), m, false, m === v.mode));
    select.addEventListener('change', () => host.guard(() => {
      v.setMode(select.value as NavigationMode).catch((e: unknown) => host.fail(e));
    }));
    select.className = 'end';
    bar.append(select);
  }

  if (v.animated) {
    const play = out.play = button('', '', () => { if (v.paused) v.play(); else v.pause(); out.sync(); });
    play.className = 'end';
    out.sync = () => {
      play.textContent = v.paused ? 'Play' : 'Pause';
      play.title = v.paused ? 'Play the scene\'s animation' : 'Pause the scene\'s animation';
      play.setAttribute('aria-pressed', String(!v.paused));
    };
    out.sync();
  }
  button('Save SVG', 'Download the view as an SVG file', () => host.save('svg'));
  button('Save PNG', 'Download the view as a PNG image', () => host.save('png'));
  button('Print', 'Print the view alone, on one page', () => host.print());
  const keys = out.keys = button('?', 'Keys (?)', () => host.toggleKeys());
  keys.className = 'help';
  keys.setAttribute('aria-label', 'Keys');
  keys.setAttribute('aria-controls', host.keysId);
  keys.setAttribute('aria-expanded', String(host.keysOpen));
  return out;
}
