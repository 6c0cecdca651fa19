/** The polygons of an SVG string, in document (draw) order. */
export interface DrawnPolygon {
  points: [number, number][];
  fill: string;
  opacity: number;
}

export function polygonsOf(svg: string): DrawnPolygon[] {
  const out: DrawnPolygon[] = [];
  // a polygon's opacity is its own times that of the groups it is in (a see-through layer's)
  // (a <path> of several polygons of one fill, "M…Z" each, is each of them)
  const re = /<(polygon points|path d)="([^"]*)" fill="([^"]*)"(?: fill-opacity="([^"]*)")?\/>|<g(?: opacity="([^"]*)")?>|<\/g>/g;
  const groups: number[] = [1];
  let m: RegExpExecArray | null;
  while ((m = re.exec(svg)) !== null) {
    if (m[0] === '</g>') { groups.pop(); continue; }
    if (m[0].startsWith('<g')) { groups.push(groups[groups.length - 1]! * (m[5] === undefined ? 1 : Number(m[5]))); continue; }
    const rings = m[1] === 'path d' ? m[2]!.split('Z').filter((r) => r.startsWith('M')).map((r) => r.slice(1)) : [m[2]!];
    for (const ring of rings) {
      out.push({
        points: ring.split(' ').map((p) => p.split(',').map(Number) as [number, number]),
        fill: m[3]!,
        opacity: (m[4] === undefined ? 1 : Number(m[4])) * groups[groups.length - 1]!,
      });
    }
  }
  return out;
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
export function livePolygons(root: ParentNode): { points: string; fill: string; opacity: string }[] {
  const out: { points: string; fill: string; opacity: string }[] = [];
  for (const el of liveElements(root)) {
    // in a see-through layer's group the group has the opacity
    const layer = el.parentElement?.getAttribute('opacity');
    const fill = el.getAttribute('fill') ?? '', opacity = el.getAttribute('fill-opacity') ?? (layer && el.parentElement!.parentElement?.localName === 'g' ? layer : '');
    if (el.localName === 'polygon') {
      out.push({ points: el.getAttribute('points') ?? '', fill, opacity });
      continue;
    }
    for (const sub of (el.getAttribute('d') ?? '').split('Z')) {
      if (sub !== '') out.push({ points: sub.replace(/^M/, ''), fill, opacity });
    }
  }
  return out;
}

/** The visible elements of a live picture: one per batch (those of a see-through layer in its group). */
export function liveElements(root: ParentNode): Element[] {
  return [...root.querySelectorAll('svg > g > path, svg > g > polygon, svg > g > g[opacity] > path, svg > g > g[opacity] > polygon')]
    .filter((el) => el.getAttribute('display') !== 'none');
}

/** Every element of a live picture's pool, shown or hidden, in paint order (a see-through layer's inside its group). */
export function poolElements(root: ParentNode): Element[] {
  return [...root.querySelectorAll('svg > g > path, svg > g > polygon, svg > g > g[opacity] > path, svg > g > g[opacity] > polygon')];
}
