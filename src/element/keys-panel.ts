/**
 * The `?` panel: the keys and gestures of the navigation mode in use
 * (ui/keys.ts), as a small non-modal dialog over the picture. Opening it
 * moves focus into it; Escape, `?` or its close button close it and give
 * focus back to where it was. Styled by whoever places it (the element's
 * shadow style, the demo's CSS), by its class names.
 */

import type { NavigationMode } from '../options.js';
import { keysFor } from '../ui/keys.js';

export interface KeysPanel {
  /** The dialog, to be placed over the picture (hidden while closed). */
  readonly element: HTMLDivElement;
  readonly open: boolean;
  /** Opens it with `mode`'s keys; focus goes back to `returnTo` when it closes. */
  show(mode: NavigationMode, returnTo: Element | null): void;
  hide(): void;
  /** New keys for `mode`, if open. */
  update(mode: NavigationMode): void;
}

/** A closed panel; `onToggle` hears each opening and closing (a button's aria-expanded follows it). */
export function keysPanel(doc: Document, id: string, onToggle: (open: boolean) => void = () => {}): KeysPanel {
  const panel = doc.createElement('div');
  panel.id = id;
  panel.className = 'keys';
  panel.setAttribute('role', 'dialog');
  panel.setAttribute('aria-label', 'Keys');
  panel.tabIndex = -1;
  panel.hidden = true;
  const head = doc.createElement('div');
  head.className = 'keys-head';
  const title = doc.createElement('span');
  const close = doc.createElement('button');
  close.type = 'button';
  close.className = 'keys-close';
  close.textContent = '×';
  close.title = 'Close (Esc)';
  close.setAttribute('aria-label', 'Close');
  head.append(title, close);
  const list = doc.createElement('dl');
  panel.append(head, list);

  let returnTo: Element | null = null;
  const fill = (mode: NavigationMode): void => {
    title.textContent = `Keys: ${mode.toLowerCase()}`;
    list.replaceChildren(...keysFor(mode).flatMap(([keys, what]) => {
      const dt = doc.createElement('dt'), dd = doc.createElement('dd');
      dt.textContent = keys;
      dd.textContent = what;
      return [dt, dd];
    }));
  };
  const api: KeysPanel = {
    element: panel,
    get open() { return !panel.hidden; },
    show(mode, back) {
      fill(mode);
      returnTo = back;
      panel.hidden = false;
      panel.focus();
      onToggle(true);
    },
    hide() {
      if (panel.hidden) return;
      // focus inside the panel goes back; focus the user has moved elsewhere stays there
      const root = panel.getRootNode() as Document | ShadowRoot;
      const inside = root.activeElement !== null && panel.contains(root.activeElement);
      panel.hidden = true;
      if (inside && returnTo && (returnTo as HTMLElement).isConnected) (returnTo as HTMLElement).focus();
      returnTo = null;
      onToggle(false);
    },
    update(mode) { if (!panel.hidden) fill(mode); },
  };
  close.addEventListener('click', () => api.hide());
  panel.addEventListener('keydown', (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (e.key === 'Escape' || e.key === '?') {
      e.preventDefault();
      e.stopPropagation();
      api.hide();
    }
  });
  return api;
}
