/**
 * Importing this module (or loading the script-tag bundle) registers the
 * `<x3d-svg>` element and upgrades every inline `<X3D>` block in the page,
 * now and as they are added, as X3DOM pages expect: each gets an
 * `<x3d-svg>` inside it, sized by the block's width and height attributes.
 * Where there is no DOM (Node, workers) it does nothing.
 */

import { createElementClass, type X3DSvgElement } from './element.js';
import { inlineX3DText } from './inline.js';

export type { X3DSvgElement, X3DSvgEventMap } from './element.js';
export type { ImageOptions } from '../ui/export.js';

declare global {
  interface HTMLElementTagNameMap {
    'x3d-svg': X3DSvgElement;
  }
}

export const ELEMENT_NAME = 'x3d-svg';

/** Registers the element (once) and starts upgrading inline X3D. */
export function defineX3DSvg(): void {
  if (typeof window === 'undefined' || typeof customElements === 'undefined' || typeof HTMLElement === 'undefined') return;
  if (!customElements.get(ELEMENT_NAME)) customElements.define(ELEMENT_NAME, createElementClass());
  const doc = window.document;
  const start = (): void => {
    upgradeInline(doc);
    if (typeof MutationObserver === 'function') {
      new MutationObserver((records) => {
        for (const r of records) for (const n of Array.from(r.addedNodes)) {
          // pictures being drawn add SVG nodes all the time: only HTML elements can hold an <X3D>
          if (n.nodeType === 1 && (n as Element).namespaceURI === HTML_NS) upgradeInline(n as Element);
        }
      }).observe(doc.documentElement, { childList: true, subtree: true });
    }
  };
  if (doc.readyState === 'loading') doc.addEventListener('DOMContentLoaded', start, { once: true });
  else start();
}

const HTML_NS = 'http://www.w3.org/1999/xhtml';
/** Marks an upgraded block, so a second copy of x3d-svg on the page (a script tag and a bundle) leaves it alone. */
const UPGRADED = 'data-x3d-svg';

/** Upgrades the inline `<X3D>` blocks in (or at) `root`. */
export function upgradeInline(root: Element | Document): void {
  const blocks = root instanceof Element && root.localName === 'x3d' ? [root] : Array.from(root.getElementsByTagName('x3d'));
  for (const x3d of blocks) {
    // blocks inside <x3d-svg> are its own source; XML-namespaced X3D is not HTML's to upgrade
    if (x3d.hasAttribute(UPGRADED) || x3d.closest(ELEMENT_NAME) || x3d.namespaceURI !== HTML_NS) continue;
    x3d.setAttribute(UPGRADED, '');
    const el = x3d.ownerDocument.createElement(ELEMENT_NAME) as HTMLElement & { source: string | null };
    for (const a of ['width', 'height', 'toolbar', 'shading', 'visibility', 'tessellation', 'background', 'navigation', 'viewpoint']) {
      const v = x3d.getAttribute(a);
      if (v !== null) el.setAttribute(a, v);
    }
    const label = x3d.getAttribute('aria-label');
    if (label !== null) el.setAttribute('aria-label', label);
    el.source = inlineX3DText(x3d);
    x3d.insertBefore(el, x3d.firstChild);
    (x3d as HTMLElement).style.display ||= 'inline-block';
  }
}

defineX3DSvg();

/** The element's class (undefined where there is no DOM): `el instanceof X3DSvg`. */
export const X3DSvg = typeof customElements === 'undefined' ? undefined
  : customElements.get(ELEMENT_NAME) as (new () => X3DSvgElement) | undefined;
