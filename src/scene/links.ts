/**
 * What an Anchor links to (ISO/IEC 19775-1, 9.4.1): the first of its urls
 * that may be followed. Only three kinds are ever written or followed:
 * http and https URLs, URLs relative to the page or file, and `#name`,
 * which binds the Viewpoint of that DEF or description (in a live picture;
 * a standalone SVG leaves such a link out). Any other scheme —
 * `javascript:`, `data:`, `file:` … — is never a link: the parser warns of
 * it (x3d/nodes.ts, checkAnchor).
 */

import type { AnchorNode } from '../x3d/graph.js';
import type { ShapeInstance } from './state.js';
import { urlKind } from '../x3d/urls.js';

export type AnchorLink =
  | { readonly kind: 'url'; readonly href: string; readonly target: string | null; readonly title: string }
  | { readonly kind: 'viewpoint'; readonly name: string; readonly title: string };

/** The link an Anchor makes, or null when none of its urls may be followed. */
export function anchorLink(a: AnchorNode): AnchorLink | null {
  const title = a.description;
  for (const raw of a.url) {
    const kind = urlKind(raw);
    if (kind === 'fragment') return { kind: 'viewpoint', name: decodeName(raw.trim().slice(1)), title };
    if (kind === 'url') return { kind: 'url', href: raw.trim(), target: targetOf(a.parameter), title };
  }
  return null;
}

/** `target=name` among the Anchor's parameters (9.4.1), if any. */
function targetOf(parameter: readonly string[]): string | null {
  for (const p of parameter) {
    const m = /^\s*target\s*=\s*(\S+)\s*$/.exec(p);
    if (m) return m[1]!;
  }
  return null;
}

function decodeName(s: string): string {
  try {
    return decodeURIComponent(s);
  } catch {
    return s;
  }
}

/**
 * Per shape instance, the link a standalone picture gives its polygons: the
 * url links of their Anchors (a #Viewpoint link means nothing outside a
 * live picture, so it is left out); null for a shape that is no link.
 */
export function urlLinks(shapes: readonly ShapeInstance[]): (Extract<AnchorLink, { kind: 'url' }> | null)[] | undefined {
  if (!shapes.some((s) => s.anchor)) return undefined;
  const made = new Map<AnchorNode, AnchorLink | null>();
  return shapes.map((s) => {
    if (!s.anchor) return null;
    let l = made.get(s.anchor);
    if (l === undefined) made.set(s.anchor, (l = anchorLink(s.anchor)));
    return l?.kind === 'url' ? l : null;
  });
}
