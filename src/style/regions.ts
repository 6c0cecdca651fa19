/**
 * The regions style: the planar map of the frame (regions/map.ts) — the
 * visible part of every face exactly once, flat — as path layers, one path
 * per fill, with FillProperties hatching over the fills and see-through
 * shapes over what lies behind them; a textured face's region in its
 * image, under its light.
 */

import { intersect, union, type Path64, type Paths64 } from '../regions/clip.js';
import { SCALE, type Region, type RegionMap } from '../regions/map.js';
import { BLEND_MULTIPLY, type Frame } from '../pipeline/frame.js';
import { affineText, imageDefText, imageId, pieceWindow, tileId, tilePatternText, windowImageText } from '../svg/textures.js';
import { patternStyle } from '../scene/appearance.js';
import type { SceneState } from '../scene/state.js';
import { packRgb } from '../shade/gouraud.js';
import { hexColor, opacityText } from '../svg/format.js';
import { patternId, ringsPath, type PathLayer, type Pattern } from '../svg/layers.js';

/**
 * A textured face's region keeps its image: each of the face's pieces
 * (faces/texture.ts) cut to the region, filled with the piece's window of
 * the image, and the face's light over them as one path that multiplies.
 * Returns the layers and the <defs> markup they refer to, its ids made
 * from the pieces themselves (the same picture, the same text).
 */
function texturedLayers(regions: readonly Region[], frame: Frame, digits: number): { layers: PathLayer[]; defs: string; drawn: Set<Region> } {
  const pieces = new Map<string, number[]>(), lights = new Map<string, number>();
  for (let i = 0; i < frame.count; i++) {
    const p = frame.order[i]!, key = `${frame.shape[p]}:${frame.face[p]}`;
    if (frame.paint[p] === 3) {
      let list = pieces.get(key);
      if (!list) pieces.set(key, (list = []));
      list.push(p);
    } else if (frame.blend[p] === BLEND_MULTIPLY && frame.paint[p] === 0) lights.set(key, frame.color[p]!);
  }
  const layers: PathLayer[] = [], defs: string[] = [], images = new Set<number>(), tiles = new Set<number>(), drawn = new Set<Region>();
  if (pieces.size === 0) return { layers, defs: '', drawn };
  // ids from a hash of the pieces' maps: two pictures on one page do not take each other's
  let h = 0x811c9dc5;
  for (const list of pieces.values()) for (const p of list) for (let k = 0; k < 6; k++) { h ^= Math.round(frame.affine[p * 6 + k]! * 1000) | 0; h = Math.imul(h, 0x01000193); }
  const prefix = `x3dsvg-r${(h >>> 0).toString(36)}-`;
  let n = 0;
  for (const rg of regions) {
    const list = pieces.get(`${rg.shape}:${rg.face}`);
    if (!list) continue;
    for (const p of list) {
      const v = frame.texture[p]!, t = frame.textures[v >> 1];
      if (!t?.href) continue;
      const path: Path64 = [];
      for (let k = frame.start[p]!; k < frame.start[p + 1]!; k++) path.push({ x: Math.round(frame.xy[k * 2]! * SCALE), y: Math.round(frame.xy[k * 2 + 1]! * SCALE) });
      const cut = intersect([path], rg.rings);
      if (cut.length === 0) continue;
      // the piece's window of the image, or (past two periods of it, or a clamped edge) the image's tile
      const w = pieceWindow(frame, p, digits), id = `${prefix}p${n++}`, map = affineText(frame, p, digits);
      if (w) {
        if (!images.has(w.image)) { images.add(w.image); defs.push(imageDefText(imageId(prefix, w.image), t)); }
        defs.push(`<pattern id="${id}" patternUnits="userSpaceOnUse" x="${w.x}" y="${w.y}" width="${w.width}" height="${w.height}" patternTransform="${map}">${
          w.images.map((m) => windowImageText(prefix, w, m)).join('')}</pattern>`);
      } else {
        if (!tiles.has(v)) { tiles.add(v); defs.push(tilePatternText(tileId(prefix, v), t, (v & 1) === 1)); }
        defs.push(`<pattern id="${id}" href="#${tileId(prefix, v)}" patternTransform="${map}"/>`);
      }
      layers.push({ d: ringsPath(cut, digits), fill: `url(#${id})` });
      drawn.add(rg);
    }
    const light = lights.get(`${rg.shape}:${rg.face}`);
    if (light !== undefined && drawn.has(rg)) layers.push({ d: ringsPath(rg.rings, digits), fill: hexColor(light), style: 'mix-blend-mode:multiply' });
  }
  return { layers, defs: defs.join(''), drawn };
}

/**
 * One path per fill colour (and opacity): the union of that fill's
 * regions (a textured face's: see texturedLayers). Shapes with FillProperties hatched get their hatch pattern over
 * their regions, one path per pattern. See-through shapes (transparent, or
 * unfilled and hatched) come last, over the regions behind them, a path per
 * shape and fill so their order holds.
 */
export function regionLayers(map: RegionMap, digits: number, scene: SceneState, skyAlpha = 1, frame: Frame | null = null): { layers: PathLayer[]; patterns: Pattern[]; defs: string } {
  // the faces drawn in their image (and their light): left out of the flat fills, drawn after them
  const textured = frame ? texturedLayers(map.regions, frame, digits) : { layers: [], defs: '', drawn: new Set<Region>() };
  const imaged = textured.drawn;
  const patterns = new Map<string, Pattern>();
  const layersOf = (list: readonly Region[], byShape: boolean): PathLayer[] => {
    const groups = new Map<string, { fill: string; alpha: number; rings: Paths64 }>();
    const add = (key: string, fill: string, alpha: number, rings: Paths64): void => {
      let g = groups.get(key);
      if (!g) groups.set(key, g = { fill, alpha, rings: [] });
      for (const r of rings) g.rings.push(r);
    };
    const hatches: [string, string, number, Paths64][] = [];
    for (const rg of list) {
      const f = rg.shape >= 0 ? scene.shapes[rg.shape]!.fill : null, own = byShape ? `${rg.shape}:` : '';
      if (!f) {
        // the sky and ground, each region once: a see-through Background's opacity on each
        const a = rg.alpha * skyAlpha;
        add(`sky:${rg.color}/${a}`, hexColor(rg.color), a, rg.rings);
        continue;
      }
      if (f.filled && !imaged.has(rg)) add(`${own}${rg.color}/${rg.alpha}`, hexColor(rg.color), rg.alpha, rg.rings);
      if (f.hatched) {
        const rgb = packRgb(f.hatchColor, 0);
        const style = patternStyle(f), id = patternId(style, rgb);
        if (!patterns.has(id)) patterns.set(id, { id, style, color: rgb });
        hatches.push([own, id, rg.alpha, rg.rings]);
      }
    }
    // the hatching over the fills, as the shaded style draws it over each polygon
    for (const [own, id, alpha, rings] of hatches) add(`${own}#${id}/${alpha}`, `url(#${id})`, alpha, rings);
    const out: PathLayer[] = [];
    for (const g of groups.values()) {
      const merged = g.rings.length > 1 ? union(g.rings) : g.rings;
      const op = opacityText(g.alpha);
      out.push({ d: ringsPath(merged, digits), fill: g.fill, ...(op ? { fillOpacity: op } : {}) });
    }
    return out;
  };
  // the partition, then what lies over it: each see-through shape by itself, back to front
  const layers = [...layersOf(map.regions, false), ...textured.layers, ...layersOf(map.overlays, true)];
  return { layers, patterns: [...patterns.values()], defs: textured.defs };
}

