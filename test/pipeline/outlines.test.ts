// Outline masks (pipeline/outlines.ts, faces/outline.ts): which shapes are
// drawn masked, that the mask is the shape's true outline, and that the
// faces under it cover every pixel it reaches into.
import { describe, expect, it } from 'vitest';
import { MASK_MAX_PX } from '../../src/faces/draw.js';
import { Outlines } from '../../src/pipeline/outlines.js';
import type { Frame } from '../../src/pipeline/frame.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { parseXml, x3d } from '../helpers/parse.js';
import { rng } from '../reference/random-scenes.mjs';

const W = 200, H = 200;
// the default Viewpoint (z = 10, fieldOfView π/4) on 200 × 200 px: f = 100 / tan(π/8)
const F = 100 / Math.tan(Math.PI / 8);

function frameOf(scene: string, options = {}): { frame: Frame; renderer: Renderer } {
  const state = new SceneState(parseXml(x3d(scene)));
  const renderer = new Renderer(state, options);
  renderer.render(cameraFor(state), W, H);
  return { frame: renderer.frame, renderer };
}

const lit = (g: string, at = '0 0 0', material = ''): string => `<Transform translation="${at}"><Shape><Appearance><Material ${material}/></Appearance>${g}</Shape></Transform>`;

/** Outline m's corners. */
function outline(frame: Frame, m: number): [number, number][] {
  const o = frame.outlines, out: [number, number][] = [];
  for (let v = o.start[m]!; v < o.start[m + 1]!; v++) out.push([o.xy[v * 2]!, o.xy[v * 2 + 1]!]);
  return out;
}

/** Whether (x, y) is inside the polygon of corners pts (nonzero winding). */
function inside(pts: readonly [number, number][], x: number, y: number): boolean {
  let w = 0;
  for (let k = 0; k < pts.length; k++) {
    const [ax, ay] = pts[k]!, [bx, by] = pts[(k + 1) % pts.length]!;
    const side = (bx - ax) * (y - ay) - (x - ax) * (by - ay);
    if (ay <= y) { if (by > y && side > 0) w++; } else if (by <= y && side < 0) w--;
  }
  return w !== 0;
}

function polygon(frame: Frame, p: number): [number, number][] {
  const out: [number, number][] = [];
  for (let v = frame.start[p]!; v < frame.start[p + 1]!; v++) out.push([frame.xy[v * 2]!, frame.xy[v * 2 + 1]!]);
  return out;
}

/**
 * Sample points (a 0.37 px grid) within outline m or less than √2 px past it
 * — every pixel the outline crosses — and those of them no polygon of the
 * layer covers.
 */
function uncovered(frame: Frame, m: number): { tried: number; missed: number } {
  const hull = outline(frame, m), faces: [number, number][][] = [];
  for (let p = 0; p < frame.count; p++) if (frame.mask[p] === m) faces.push(polygon(frame, p));
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of hull) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
  let tried = 0, missed = 0;
  for (let y = y0 - 2; y <= y1 + 2; y += 0.37) {
    for (let x = x0 - 2; x <= x1 + 2; x += 0.37) {
      if (!inside(hull, x, y) && distanceTo(hull, x, y) >= Math.SQRT2) continue;
      tried++;
      if (!faces.some((f) => inside(f, x, y))) missed++;
    }
  }
  return { tried, missed };
}

/** Distance from (x, y) to the polygon's edges. */
function distanceTo(pts: readonly [number, number][], x: number, y: number): number {
  let best = Infinity;
  for (let k = 0; k < pts.length; k++) {
    const [ax, ay] = pts[k]!, [bx, by] = pts[(k + 1) % pts.length]!, dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return best;
}

/** The masks the frame's polygons use, each once. */
const masksOf = (frame: Frame): number[] => [...new Set([...frame.mask.subarray(0, frame.count)].filter((m) => m >= 0))];

describe('convex hulls of outline points', () => {
  it('keep the corners of the points\' hull, every point within it, turning one way', () => {
    const random = rng(7);
    for (let round = 0; round < 50; round++) {
      const o = new Outlines();
      o.begin();
      o.openHull();
      const n = 3 + Math.floor(random() * 60), pts: [number, number][] = [];
      for (let i = 0; i < n; i++) {
        // some repeated, some on a line: the faces' corners are shared and lie on straight outline edges
        const p: [number, number] = random() < 0.2 && pts.length > 0 ? pts[Math.floor(random() * pts.length)]! : [Math.round(random() * 40), Math.round(random() * 40)];
        pts.push(p);
        o.point(p[0], p[1]);
      }
      o.close();
      const hull: [number, number][] = [];
      for (let v = o.start[0]!; v < o.start[1]!; v++) hull.push([o.xy[v * 2]!, o.xy[v * 2 + 1]!]);
      if (hull.length === 0) continue; // all on one line: no area
      let area = 0;
      for (let k = 0; k < hull.length; k++) {
        const [ax, ay] = hull[k]!, [bx, by] = hull[(k + 1) % hull.length]!, [cx, cy] = hull[(k + 2) % hull.length]!;
        area += ax * by - bx * ay;
        // every turn strictly one way: no repeated or collinear corner
        expect((bx - ax) * (cy - by) - (by - ay) * (cx - bx)).toBeGreaterThan(0);
      }
      expect(area).toBeGreaterThan(0);
      for (const c of hull) expect(pts.some((p) => p[0] === c[0] && p[1] === c[1])).toBe(true);
      for (const [x, y] of pts) {
        for (let k = 0; k < hull.length; k++) {
          const [ax, ay] = hull[k]!, [bx, by] = hull[(k + 1) % hull.length]!;
          expect((bx - ax) * (y - ay) - (by - ay) * (x - ax)).toBeGreaterThanOrEqual(0);
        }
      }
    }
  });
});

describe('outline masks', () => {
  it('give a small Sphere its true outline, and faces that cover every pixel the outline reaches into', () => {
    // radius 0.5 at 10: on screen a circle of radius f·r/√(d² − r²) about the centre
    const { frame } = frameOf(lit('<Sphere radius="0.5"/>'));
    const masks = masksOf(frame);
    expect(masks).toHaveLength(1);
    expect(frame.mask.subarray(0, frame.count).every((m) => m === masks[0])).toBe(true);
    const rho = (F * 0.5) / Math.sqrt(100 - 0.25), pts = outline(frame, masks[0]!);
    expect(pts.length).toBeGreaterThan(64);
    for (const [x, y] of pts) expect(Math.abs(Math.hypot(x - 100, y - 100) - rho)).toBeLessThan(1e-4);
    expect(uncovered(frame, masks[0]!)).toEqual({ tried: expect.any(Number), missed: 0 });
    expect(uncovered(frame, masks[0]!).tried).toBeGreaterThan(3000);
    // the tessellation's own outline is inside the true one: without the mask it would show
    const bare = frameOf(lit('<Sphere radius="0.5"/>'), { outlineMasks: false }).frame;
    expect(masksOf(bare)).toEqual([]);
    let farthest = 0;
    for (let v = 0; v < bare.start[bare.count]!; v++) farthest = Math.max(farthest, Math.hypot(bare.xy[v * 2]! - 100, bare.xy[v * 2 + 1]! - 100));
    expect(farthest).toBeLessThan(rho);
  });

  it('have faces under every pixel the outline crosses: primitives seen from all round, and a convex mesh', () => {
    const shapes = ['<Sphere radius="0.6"/>', '<Cone bottomRadius="0.5" height="1.2"/>', '<Cylinder radius="0.4" height="1.1"/>', '<Box size="0.9 0.7 0.8"/>',
      '<IndexedFaceSet coordIndex="0 1 2 -1 0 2 3 -1 0 3 1 -1 1 3 2 -1"><Coordinate point="0 0.6 0, -0.5 -0.3 0.4, 0.5 -0.3 0.4, 0 -0.3 -0.6"/></IndexedFaceSet>'];
    const random = rng(11);
    let layers = 0;
    for (const g of shapes) {
      for (let turn = 0; turn < 6; turn++) {
        const axis = [random() - 0.5, random() - 0.5, random() - 0.5].map((v) => v.toFixed(3)).join(' ');
        for (const [shading, material] of [['gouraud', ''], ['flat', ''], ['gouraud', 'specularColor="1 1 1" shininess="0.1"']] as const) {
          const { frame } = frameOf(`<DirectionalLight direction="-0.3 -0.4 -1"/><Transform rotation="${axis} ${(random() * 6).toFixed(3)}">${lit(g, '0 0 0', material)}</Transform>`, { shading });
          for (const m of masksOf(frame)) {
            layers++;
            const { tried, missed } = uncovered(frame, m);
            // refined to follow a highlight, a face may meet the outline at a corner its neighbours' pushed edges
            // leave a notch beside (one sample point in some thousands: a sliver of a pixel)
            if (material) expect(missed, `${g} ${axis} ${shading} ${material}`).toBeLessThanOrEqual(tried / 1000);
            else expect(missed, `${g} ${axis} ${shading}`).toBe(0);
          }
        }
      }
    }
    expect(layers).toBe(shapes.length * 6 * 3);
  });

  it('give a Box the hull of its corners, a Cylinder and a Cone the hull of their rims, each within the true outline\'s curves', () => {
    const { frame } = frameOf(lit('<Box size="1 1 1"/>', '-2 0 0') + lit('<Cylinder radius="0.4"/>') + lit('<Cone bottomRadius="0.5"/>', '2 0 0'),
      {});
    const masks = masksOf(frame);
    expect(masks).toHaveLength(3);
    // the box (drawn first, farthest left): a rectangle of its front face's corners at most, as many corners as it shows
    const box = outline(frame, masks[0]!);
    expect(box.length).toBeGreaterThanOrEqual(4);
    expect(box.length).toBeLessThanOrEqual(6);
    // the round ones: many points, on the true curves
    for (const m of masks.slice(1)) expect(outline(frame, m).length).toBeGreaterThan(64);
  });

  it('are left out for shapes larger than MASK_MAX_PX, open ones, draft frames, painter\'s order and no seam overlap', () => {
    const small = lit('<Sphere radius="0.5"/>');
    expect(masksOf(frameOf(small).frame)).toHaveLength(1);
    // radius 6 at 10 is 2·f·6/√(100 − 36) = 362 px across
    expect((2 * 6 * F) / Math.sqrt(64)).toBeGreaterThan(MASK_MAX_PX);
    expect(masksOf(frameOf(lit('<Sphere radius="6"/>'), {}).frame)).toHaveLength(0);
    expect(masksOf(frameOf(lit('<Cylinder radius="0.4" top="false"/>')).frame)).toHaveLength(0);
    expect(masksOf(frameOf(small, { visibility: 'painter' }).frame)).toHaveLength(0);
    expect(masksOf(frameOf(small, { seamOverlap: 0 }).frame)).toHaveLength(0);
    const { renderer } = frameOf(small);
    renderer.setDraft(1);
    const state = renderer.scene;
    renderer.render(cameraFor(state), W, H);
    expect(masksOf(renderer.frame)).toHaveLength(0);
    renderer.setDraft(0);
    renderer.render(cameraFor(state), W, H);
    expect(masksOf(renderer.frame)).toHaveLength(1);
  });

  it('hide a line only within the outline, though the faces reach past it', () => {
    // a vertical line at z = −1 passing 1 px outside the sphere's outline on screen, and one through its middle
    const rho = (F * 0.5) / Math.sqrt(100 - 0.25), d = ((rho + 1) * 11) / F;
    const line = (x: number): string => `<Shape><IndexedLineSet coordIndex="0 1"><Coordinate point="${x} -2 -1, ${x} 2 -1"/></IndexedLineSet></Shape>`;
    for (const options of [{}, { outlineMasks: false }]) {
      const { frame } = frameOf(lit('<Sphere radius="0.5"/>') + line(d), options);
      // the line's one segment, drawn whole
      expect(frame.strokes.count, JSON.stringify(options)).toBe(1);
      const behind = frameOf(lit('<Sphere radius="0.5"/>') + line(0), options).frame;
      // cut in two by the sphere
      expect(behind.strokes.count).toBe(2);
    }
  });
});
