import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../../src/render.js';
import { View } from '../../src/pipeline/view.js';
import { SceneState } from '../../src/scene/state.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { nearestAt, screenTriangles } from '../reference/zbuffer.mjs';
import { x3d } from '../helpers/parse.js';

const W = 96, H = 72;
const RUNS = process.env.X3DSVG_PROPERTY_RUNS === 'full' ? 1500 : 120;
const coord = fc.double({ min: -3, max: 3, noNaN: true });
const solid = fc.record({
  kind: fc.constantFrom('Box', 'Sphere', 'Cone', 'Cylinder'),
  at: fc.tuple(coord, coord, coord),
  axis: fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.1, max: 1, noNaN: true })),
  angle: fc.double({ min: -3, max: 3, noNaN: true }),
  size: fc.double({ min: 0.3, max: 2, noNaN: true }),
});
type Solid = { kind: string; at: number[]; axis: number[]; angle: number; size: number };
const segment = fc.tuple(coord, coord, coord, coord, coord, coord).filter((g) => Math.hypot(g[3] - g[0], g[4] - g[1], g[5] - g[2]) > 0.05);
const eye = fc.tuple(fc.double({ min: -8, max: 8, noNaN: true }), fc.double({ min: -8, max: 8, noNaN: true }), fc.double({ min: 6, max: 12, noNaN: true }));

function sceneOf(solids: Solid[], segments: number[][], e: number[]): string {
  const [ex, ey, ez] = e;
  // a Viewpoint looking at the origin: turned about y, then tilted about x
  const yaw = Math.atan2(ex!, ez!), pitch = -Math.atan2(ey!, Math.hypot(ex!, ez!));
  const q = (ax: number[], a: number) => [ax[0]! * Math.sin(a / 2), ax[1]! * Math.sin(a / 2), ax[2]! * Math.sin(a / 2), Math.cos(a / 2)];
  const [x1, y1, z1, w1] = q([0, 1, 0], yaw), [x2, y2, z2, w2] = q([1, 0, 0], pitch);
  const qx = w1! * x2! + x1! * w2! + y1! * z2! - z1! * y2!, qy = w1! * y2! - x1! * z2! + y1! * w2! + z1! * x2!;
  const qz = w1! * z2! + x1! * y2! - y1! * x2! + z1! * w2!, qw = w1! * w2! - x1! * x2! - y1! * y2! - z1! * z2!;
  const s = Math.hypot(qx, qy, qz) || 1, angle = 2 * Math.atan2(s, qw);
  const shapes = solids.map((b) => `<Transform translation="${b.at.join(' ')}" rotation="${b.axis.join(' ')} ${b.angle}" scale="${b.size} ${b.size} ${b.size}">`
    + `<Shape><Appearance><Material/></Appearance><${b.kind}/></Shape></Transform>`).join('');
  const lines = segments.map((g) => `<Shape><IndexedLineSet coordIndex="0 1"><Coordinate point="${g.join(' ')}"/></IndexedLineSet></Shape>`).join('');
  return x3d(`<Viewpoint position="${e.join(' ')}" orientation="${s > 0 ? `${qx / s} ${qy / s} ${qz / s}` : '0 0 1'} ${angle}"/>${shapes}${lines}`);
}

/**
 * Every sample along each segment is drawn exactly where no face is nearer
 * (the polygon offset aside): the reference casts each sample's ray against
 * every triangle of every face the renderer tessellated, with no grid, no
 * intervals and no order. Samples within 0.6 px of a triangle's side (the
 * seam overlap widens faces by 0.5 px), or
 * whose nearest face is within 10⁻³ of their depth, are ambiguous and not
 * counted.
 */
function check(solids: Solid[], segments: number[][], e: number[]): void {
  const state = new SceneState(parseX3D(sceneOf(solids, segments, e)));
  // with the seam overlap (0.5 px), as drawn by default: a face hides by its hull, up to 0.5 px past its edges
  const renderer = new Renderer(state, { tessellation: { segments: 10 } });
  const camera = cameraFor(state);
  renderer.render(camera, W, H);
  const view = new View();
  view.setup(camera, W, H);
  const tris = screenTriangles(state, renderer, view), strokes = renderer.frame.strokes, m = view.viewProjection;
  segments.forEach((g, k) => {
    const id = solids.length + k;
    const mine: number[][] = [];
    for (let p = 0; p < strokes.count; p++) if (strokes.shape[p] === id) mine.push(Array.from(strokes.xy.subarray(p * 4, p * 4 + 4)));
    const screen = (t: number) => {
      const P = [0, 1, 2].map((c) => g[c]! + t * (g[c + 3]! - g[c]!));
      const X = m[0]! * P[0]! + m[4]! * P[1]! + m[8]! * P[2]! + m[12]!, Y = m[1]! * P[0]! + m[5]! * P[1]! + m[9]! * P[2]! + m[13]!;
      const Wd = m[3]! * P[0]! + m[7]! * P[1]! + m[11]! * P[2]! + m[15]!;
      return [X / Wd, Y / Wd, Wd] as const;
    };
    for (let i = 0; i <= 48; i++) {
      const t = i / 48;
      const [sx, sy, Wd] = screen(t);
      if (!(Wd > view.near * 1.01)) continue;
      // seen (nearly) end on, hidden and visible points of the segment fall on one pixel: not counted
      const [ax, ay] = screen(t + 1e-3);
      if (Math.hypot(ax - sx, ay - sy) < 1e-4) continue;
      if (sx < 1 || sx > W - 1 || sy < 1 || sy > H - 1) continue;
      const near = nearestAt(tris, sx, sy, 0.6);
      const ratio = near.iw * Wd; // > 1: a face is nearer
      if (near.nearEdge || Math.abs(ratio - 1) < 1e-3) continue;
      const hidden = ratio > 1;
      const drawn = mine.some(([x1, y1, x2, y2]) => {
        const dx = x2! - x1!, dy = y2! - y1!, len2 = dx * dx + dy * dy;
        if (len2 < 1e-18) return Math.hypot(sx - x1!, sy - y1!) < 1e-6; // seen end on: a dot
        const u = ((sx - x1!) * dx + (sy - y1!) * dy) / len2;
        const dist = Math.abs((sx - x1!) * dy - (sy - y1!) * dx) / Math.sqrt(len2);
        return u >= -1e-6 && u <= 1 + 1e-6 && dist < 1e-6;
      });
      expect(drawn, `segment ${k} at t = ${t}: ${hidden ? 'hidden by a face' : 'in view'} but ${drawn ? 'drawn' : 'not drawn'}`).toBe(!hidden);
    }
  });
}

describe('line visibility against the ray-cast reference (fast-check)', () => {
  it('a segment is drawn exactly where no face is nearer', { timeout: 120_000 }, () => {
    fc.assert(fc.property(fc.array(solid, { minLength: 1, maxLength: 5 }), fc.array(segment, { minLength: 1, maxLength: 4 }), eye, check),
      { numRuns: RUNS, seed: 23, endOnFailure: true });
  });
});
