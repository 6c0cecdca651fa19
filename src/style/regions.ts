/**
 * The regions style: the planar map of the frame (regions/map.ts) — the
 * visible part of every face exactly once, flat — as path layers, one path
 * per fill, with FillProperties hatching over the fills and see-through
 * shapes over what lies behind them.
 */

import { union, type Paths64 } from '../regions/clip.js';
import type { Region, RegionMap } from '../regions/map.js';
import { patternStyle } from '../scene/appearance.js';
import type { SceneState } from '../scene/state.js';
import { packRgb } from '../shade/gouraud.js';
import { hexColor, opacityText } from '../svg/format.js';
import { patternId, ringsPath, type PathLayer, type Pattern } from '../svg/layers.js';

/**
 * One path per fill colour (and opacity): the union of that fill's
 * regions. Shapes with FillProperties hatched get their hatch pattern over
 * their regions, one path per pattern. See-through shapes (transparent, or
 * unfilled and hatched) come last, over the regions behind them, a path per
 * shape and fill so their order holds.
 */
export function regionLayers(map: RegionMap, digits: number, scene: SceneState, skyAlpha = 1): { layers: PathLayer[]; patterns: Pattern[] } {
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
      if (f.filled) add(`${own}${rg.color}/${rg.alpha}`, hexColor(rg.color), rg.alpha, rg.rings);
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
  const layers = [...layersOf(map.regions, false), ...layersOf(map.overlays, true)];
  return { layers, patterns: [...patterns.values()] };
}

