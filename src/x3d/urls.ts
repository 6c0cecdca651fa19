/**
 * Which URLs x3d-svg ever writes into a picture or follows: http and https,
 * URLs relative to the page or file, and `#name` fragments. The parser
 * warns of any other (scene/links.ts makes the links).
 */

/** A URL scheme, as RFC 3986 spells one. */
const SCHEME = /^([a-zA-Z][a-zA-Z0-9+.-]*):/;

/** 'fragment', 'url' (http, https or relative) or null for one that is never followed. */
export function urlKind(url: string): 'fragment' | 'url' | null {
  const u = url.trim();
  // eslint-disable-next-line no-control-regex
  if (u === '' || /[\u0000-\u001f\u007f]/.test(u)) return null;
  if (u.startsWith('#')) return u.length > 1 ? 'fragment' : null;
  const scheme = SCHEME.exec(u)?.[1]?.toLowerCase();
  if (scheme === undefined) return 'url'; // relative, or //host/… (the page's own scheme)
  return scheme === 'http' || scheme === 'https' ? 'url' : null;
}

/**
 * Whether an ImageTexture url is one x3d-svg reads: http(s), relative, or a
 * data: URL of an image (png, jpeg, gif, svg+xml, webp), which the picture
 * can carry as it is.
 */
export function imageUrlKind(url: string): 'url' | 'data' | null {
  const u = url.trim();
  if (/^data:image\/(png|jpeg|jpg|gif|svg\+xml|webp)[;,]/i.test(u)) return 'data';
  const k = urlKind(u);
  return k === 'url' ? 'url' : null;
}
