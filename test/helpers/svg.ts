/** The polygons of an SVG string, in document (draw) order. */
export interface DrawnPolygon {
  points: [number, number][];
  fill: string;
  opacity: number;
}

export function polygonsOf(svg: string): DrawnPolygon[] {
  const out: DrawnPolygon[] = [];
  // the outlines masked layers are drawn within (pipeline/outlines.ts), from <defs>
  const masks = new Map<string, [number, number][]>();
  for (const [, id, d] of svg.matchAll(/<mask id="([^"]+)"><path d="([^"]+)" fill="#fff"\/><\/mask>/g)) masks.set(id!, outlinePoints(d!));
  const body = svg.replace(/<defs>[\s\S]*?<\/defs>/, '');
  // a polygon's opacity is its own times that of the groups it is in (a see-through layer's)
  // (a <path> of several polygons of one fill, "M…Z" each, is each of them); in a masked group, the part within the outline
  const re = /<(polygon points|path d)="([^"]*)" fill="([^"]*)"(?: fill-opacity="([^"]*)")?\/>|<g(?: opacity="([^"]*)")?(?: mask="url\(#([^)]+)\)")?>|<\/g>/g;
  const groups: { opacity: number; outline: [number, number][] | null }[] = [{ opacity: 1, outline: null }];
  let m: RegExpExecArray | null;
  while ((m = re.exec(body)) !== null) {
    const top = groups[groups.length - 1]!;
    if (m[0] === '</g>') { groups.pop(); continue; }
    if (m[0].startsWith('<g')) {
      groups.push({ opacity: top.opacity * (m[5] === undefined ? 1 : Number(m[5])), outline: m[6] === undefined ? top.outline : masks.get(m[6])! });
      continue;
    }
    const rings = m[1] === 'path d' ? m[2]!.split('Z').filter((r) => r.startsWith('M')).map((r) => r.slice(1)) : [m[2]!];
    for (const ring of rings) {
      const points = ring.split(' ').map((p) => p.split(',').map(Number) as [number, number]);
      const seen = top.outline ? clipConvex(points, top.outline) : points;
      if (seen.length < 3) continue;
      out.push({ points: seen, fill: m[3]!, opacity: (m[4] === undefined ? 1 : Number(m[4])) * top.opacity });
    }
  }
  return out;
}

/** The corners of an outline's path data ("Mx y x y …Z"). */
export function outlinePoints(d: string): [number, number][] {
  const v = d.replace(/[MZ]/g, ' ').trim().split(/\s+/).map(Number), out: [number, number][] = [];
  for (let i = 0; i + 1 < v.length; i += 2) out.push([v[i]!, v[i + 1]!]);
  return out;
}

/**
 * The part of polygon `poly` inside the convex polygon `clip`
 * (Sutherland–Hodgman), corners rounded to 10⁻⁶ px so that a corner on a
 * clip edge reads as the number written.
 */
export function clipConvex(poly: [number, number][], clip: [number, number][]): [number, number][] {
  let area = 0;
  for (let i = 0; i < clip.length; i++) {
    const [x0, y0] = clip[i]!, [x1, y1] = clip[(i + 1) % clip.length]!;
    area += x0 * y1 - x1 * y0;
  }
  const sign = area >= 0 ? 1 : -1;
  let out = poly;
  for (let i = 0; i < clip.length && out.length > 0; i++) {
    const [ax, ay] = clip[i]!, [bx, by] = clip[(i + 1) % clip.length]!;
    const side = ([x, y]: [number, number]): number => sign * ((bx - ax) * (y - ay) - (by - ay) * (x - ax));
    const next: [number, number][] = [];
    for (let k = 0; k < out.length; k++) {
      const p = out[k]!, q = out[(k + 1) % out.length]!, sp = side(p), sq = side(q);
      if (sp >= 0) next.push(p);
      if ((sp >= 0) !== (sq >= 0)) {
        const t = sp / (sp - sq);
        next.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
      }
    }
    out = next;
  }
  const r = (v: number): number => Math.round(v * 1e6) / 1e6;
  return out.map(([x, y]) => [r(x), r(y)]);
}

/** Every number in the SVG string's polygon coordinates (NaN for anything that is not a plain number). */
export function numbersOf(svg: string): number[] {
  const out: number[] = [];
  for (const m of svg.matchAll(/points="([^"]*)"/g)) {
    for (const t of m[1]!.split(/[ ,]/)) out.push(/^-?\d+(\.\d+)?$/.test(t) ? Number(t) : NaN);
  }
  return out;
}

export function rgb(fill: string): [number, number, number] {
  const v = parseInt(fill.slice(1), 16);
  return [(v >> 16) & 255, (v >> 8) & 255, v & 255];
}

/**
 * The polygons a live picture paints, in paint order: each visible element
 * of the picture's group is a batch (pipeline/batch.ts), a <polygon> or a
 * <path> with a subpath per polygon, its corners written as the string
 * writer writes `points`.
 */
export function livePolygons(root: ParentNode): { points: string; fill: string; opacity: string; outline: string }[] {
  const out: { points: string; fill: string; opacity: string; outline: string }[] = [];
  for (const el of liveElements(root)) {
    // in a see-through layer's group the group has the opacity; in a masked layer's, the mask its outline
    const layer = el.parentElement?.getAttribute('opacity');
    const fill = el.getAttribute('fill') ?? '', opacity = el.getAttribute('fill-opacity') ?? (layer && el.parentElement!.parentElement?.localName === 'g' ? layer : '');
    const mask = /^url\(#(.+)\)$/.exec(el.parentElement?.getAttribute('mask') ?? '')?.[1];
    const outline = mask ? (root.querySelector(`mask[id="${mask}"] > path`)?.getAttribute('d') ?? '?') : '';
    // in a masked group, the part within the outline, as polygonsOf reads it
    const seen = (points: string): string => outline ? clipConvex(points.split(' ').map((p) => p.split(',').map(Number) as [number, number]),
      outlinePoints(outline)).map((q) => q.join(',')).join(' ') : points;
    if (el.localName === 'polygon') {
      out.push({ points: seen(el.getAttribute('points') ?? ''), fill, opacity, outline });
      continue;
    }
    for (const sub of (el.getAttribute('d') ?? '').split('Z')) {
      if (sub !== '') out.push({ points: seen(sub.replace(/^M/, '')), fill, opacity, outline });
    }
  }
  return out;
}

/** The elements of a picture's polygons: in its group, or in a layer's (see-through or masked) inside it. */
const POLYGON_ELEMENTS = ['svg > g > path', 'svg > g > polygon', 'svg > g > g[opacity] > path', 'svg > g > g[opacity] > polygon',
  'svg > g > g[mask] > path', 'svg > g > g[mask] > polygon'].join(', ');

/** The visible elements of a live picture: one per batch (those of a see-through or masked layer in its group). */
export function liveElements(root: ParentNode): Element[] {
  return [...root.querySelectorAll(POLYGON_ELEMENTS)].filter((el) => el.getAttribute('display') !== 'none');
}

/** Every element of a live picture's pool, shown or hidden, in paint order (a layer's inside its group). */
export function poolElements(root: ParentNode): Element[] {
  return [...root.querySelectorAll(POLYGON_ELEMENTS)];
}
