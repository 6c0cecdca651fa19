import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg } from '../../src/render-to-string.js';
import type { RenderOptions } from '../../src/options.js';
import type { Strokes } from '../../src/pipeline/strokes.js';
import { SceneState } from '../../src/scene/state.js';
import { parseX3D } from '../../src/x3d/parse.js';
import type { StrokeGeometryNode } from '../../src/x3d/graph.js';
import { resolveStrokes } from '../../src/x3d/strokes.js';
import { OFFSET } from '../../src/lines/hide.js';
import type { NodeIssue } from '../../src/x3d/indices.js';
import { x3d } from '../helpers/parse.js';

const W = 400, H = 300;
/** Focal length in px for the default 0.785398 rad field of view on the shorter side. */
const F = H / 2 / Math.tan(0.785398 / 2);

function draw(scene: string, options: RenderOptions = {}, width = W, height = H) {
  const state = new SceneState(parseX3D(x3d(scene)));
  const renderer = new Renderer(state, options);
  renderer.render(cameraFor(state), width, height);
  return { state, renderer, frame: renderer.frame, strokes: renderer.frame.strokes };
}

/** The pieces of shape `id` as [x1, y1, x2, y2], sorted by x1. */
function pieces(s: Strokes, id: number): number[][] {
  const out: number[][] = [];
  for (let p = 0; p < s.count; p++) if (s.shape[p] === id) out.push(Array.from(s.xy.subarray(p * 4, p * 4 + 4)));
  return out.sort((a, b) => a[0]! - b[0]!);
}

/** Pieces joined where one ends where the next starts (colour bands), as [x start, x end] spans on screen. */
function spans(s: Strokes, id: number): number[][] {
  const out: number[][] = [];
  for (const [x1, , x2] of pieces(s, id)) {
    const last = out[out.length - 1];
    if (last && Math.abs(last[1]! - Math.min(x1!, x2!)) < 1e-9) last[1] = Math.max(x1!, x2!);
    else out.push([Math.min(x1!, x2!), Math.max(x1!, x2!)]);
  }
  return out;
}

/** Whether some polygon of the frame covers screen point (x, y) (vertical line: y varies), by the nonzero rule. */
function frameCovers(frame: { count: number; start: Uint32Array; xy: Float64Array }, y: number, x: number): boolean {
  for (let p = 0; p < frame.count; p++) {
    let winding = 0;
    for (let k = frame.start[p]!, b = frame.start[p + 1]!; k < b; k++) {
      const j = k + 1 < b ? k + 1 : frame.start[p]!;
      const ax = frame.xy[k * 2]!, ay = frame.xy[k * 2 + 1]!, bx = frame.xy[j * 2]!, by = frame.xy[j * 2 + 1]!;
      const side = (bx - ax) * (y - ay) - (x - ax) * (by - ay);
      if (ay <= y) { if (by > y && side > 0) winding++; } else if (by <= y && side < 0) winding--;
    }
    if (winding !== 0) return true;
  }
  return false;
}

const node = (scene: string): StrokeGeometryNode => {
  const parsed = parseX3D(x3d(`<Shape>${scene}</Shape>`));
  const shape = parsed.children[0] as { geometry: StrokeGeometryNode };
  return shape.geometry;
};

const QUAD = (z: number, extra = '') => `<Shape><Appearance><Material${extra}/></Appearance>
  <IndexedFaceSet solid="false" coordIndex="0 1 2 3 -1"><Coordinate point="-1 -1 ${z} 1 -1 ${z} 1 1 ${z} -1 1 ${z}"/></IndexedFaceSet></Shape>`;

describe('resolving line and point geometry (11.4.4, 11.4.6, 11.4.7)', () => {
  it('LineSet: vertexCount splits the points into polylines in order; a count below 2 is left out with a warning', () => {
    const issues: NodeIssue[] = [];
    const r = resolveStrokes(node(`<LineSet vertexCount="2 3 1 2"><Coordinate point="0 0 0 1 0 0 2 0 0 3 0 0 4 0 0 5 0 0 6 0 0 7 0 0 8 0 0"/></LineSet>`), issues);
    // polylines: points 0–1, 2–4, (5 skipped: count 1), 6–7
    expect(Array.from(r.starts)).toEqual([0, 2, 5, 7]);
    expect(Array.from(r.points.filter((_, i) => i % 3 === 0))).toEqual([0, 1, 2, 3, 4, 6, 7]);
    expect(r.segments).toBe(1 + 2 + 1);
    expect(issues.map((i) => i.field)).toEqual(['vertexCount']);
  });

  it('LineSet: counts asking for more points than there are stop there', () => {
    const issues: NodeIssue[] = [];
    const r = resolveStrokes(node(`<LineSet vertexCount="2 4"><Coordinate point="0 0 0 1 0 0 2 0 0 3 0 0"/></LineSet>`), issues);
    expect(Array.from(r.starts)).toEqual([0, 2]);
    expect(issues[0]!.message).toMatch(/more than the 4 points/);
  });

  it('IndexedLineSet: colours per vertex through colorIndex, through coordIndex when it is empty, and per polyline', () => {
    const coord = '<Coordinate point="0 0 0 1 0 0 2 0 0"/>';
    const colours = '<Color color="1 0 0 0 1 0 0 0 1"/>';
    const rgbOf = (r: ReturnType<typeof resolveStrokes>) => Array.from({ length: r.colors!.length / 4 }, (_, i) => Array.from(r.colors!.subarray(i * 4, i * 4 + 3)).join(''));
    const perVertex = resolveStrokes(node(`<IndexedLineSet coordIndex="0 1 2 -1" colorIndex="2 1 0 -1">${colours}${coord}</IndexedLineSet>`));
    expect(rgbOf(perVertex)).toEqual(['001', '010', '100']);
    const byCoord = resolveStrokes(node(`<IndexedLineSet coordIndex="2 1 -1">${colours}${coord}</IndexedLineSet>`));
    expect(rgbOf(byCoord)).toEqual(['001', '010']);
    const perLine = resolveStrokes(node(`<IndexedLineSet colorPerVertex="false" coordIndex="0 1 -1 1 2 -1">${colours}${coord}</IndexedLineSet>`));
    expect(rgbOf(perLine)).toEqual(['100', '100', '010', '010']);
    const perLineIndexed = resolveStrokes(node(`<IndexedLineSet colorPerVertex="false" colorIndex="2 0" coordIndex="0 1 -1 1 2 -1">${colours}${coord}</IndexedLineSet>`));
    expect(rgbOf(perLineIndexed)).toEqual(['001', '001', '100', '100']);
  });

  it('IndexedLineSet: a polyline with an index out of range is left out, a one-point polyline draws nothing; both are reported', () => {
    const issues: NodeIssue[] = [];
    const r = resolveStrokes(node(`<IndexedLineSet coordIndex="0 1 -1 0 9 -1 2 -1 1 2"><Coordinate point="0 0 0 1 0 0 2 0 0"/></IndexedLineSet>`), issues);
    expect(Array.from(r.starts)).toEqual([0, 2, 4]);
    expect(issues.map((i) => i.message).join('\n')).toMatch(/1 polyline with an index outside[\s\S]*1 polyline has one point/);
  });

  it('the parser reports the same problems, naming the node and field', () => {
    const scene = parseX3D(x3d('<Shape><LineSet vertexCount="1"><Coordinate point="0 0 0"/></LineSet></Shape>'));
    expect(scene.warnings.map((w) => w.message).join('\n')).toMatch(/<LineSet>.*vertexCount/);
  });
});

describe('the line stage', () => {
  it('a line piercing a face is cut where it pierces, and hidden where the face is in front of it', () => {
    // (−2, 0, −2) → (2, 0, 2) through the quad |x|, |y| ≤ 1 at z = 0, seen from (0, 0, 10):
    // behind the quad for x < 0, and covered by it on screen while f·x/(10 − x) > −f/10, i.e. x > −10/9
    const { strokes } = draw(`${QUAD(0)}<Shape><IndexedLineSet coordIndex="0 1"><Coordinate point="-2 0 -2 2 0 2"/></IndexedLineSet></Shape>`);
    const s = spans(strokes, 1);
    const screenX = (x: number, z: number) => W / 2 + (F * x) / (10 - z);
    expect(s).toHaveLength(2);
    expect(s[0]![0]).toBeCloseTo(screenX(-2, -2), 6);
    expect(s[0]![1]).toBeCloseTo(screenX(-10 / 9, -10 / 9), 6);
    // the pierce point, moved by the polygon offset: the face hides only where 10 < (1 − ε)(10 − x)
    const pierce = (-10 * OFFSET) / (1 - OFFSET);
    expect(s[1]![0]).toBeCloseTo(screenX(pierce, pierce), 6);
    expect(Math.abs(s[1]![0]! - W / 2)).toBeLessThan(0.1);
    expect(s[1]![1]).toBeCloseTo(screenX(2, 2), 6);
  });

  it('a line on a face is drawn over it (polygon offset); one a little behind is hidden; one within the offset is drawn', () => {
    const outline = (z: number) => `<Shape><IndexedLineSet coordIndex="0 1 2 3 0"><Coordinate point="-0.5 -0.5 ${z} 0.5 -0.5 ${z} 0.5 0.5 ${z} -0.5 0.5 ${z}"/></IndexedLineSet></Shape>`;
    const length = (s: Strokes) => pieces(s, 1).reduce((sum, [a, b, c, d]) => sum + Math.hypot(c! - a!, d! - b!), 0);
    const side = F * 1 / 10; // a side of 1 at depth 10
    expect(length(draw(`${QUAD(0)}${outline(0)}`).strokes)).toBeCloseTo(4 * side, 6);
    expect(length(draw(`${QUAD(0)}${outline(-0.01)}`).strokes)).toBe(0);
    // 1e-4 of the depth behind: inside the offset (2⁻¹² ≈ 2.4e-4), still drawn
    expect(length(draw(`${QUAD(0)}${outline(-1e-3)}`).strokes)).toBeCloseTo(4 * F * 1 / 10.001, 6);
  });

  it('faces drawn with the seam overlap (their outlines not convex) still hide all they cover', () => {
    // the vertical line at x = −3.5, z = −2.5 passes behind the box; Gouraud faces with seam wedges hide it as one
    const { strokes, frame } = draw(`<Viewpoint position="6.5 4 9" orientation="-0.52 0.84 0.17 0.7"/>
      <Transform translation="-1.2 0 0"><Shape><Appearance><Material/></Appearance><Box size="1.6 1.6 1.6"/></Shape></Transform>
      <Shape><IndexedLineSet coordIndex="0 1"><Coordinate point="-3.5 -1.6 -2.5 -3.5 2.5 -2.5"/></IndexedLineSet></Shape>`, {}, 640, 480);
    expect(frame.start[1]! - frame.start[0]!).toBeGreaterThan(4); // a face with wedges
    // one part below the box and one above: the box covers the line from where it enters its outline to where it leaves
    const p = pieces(strokes, 1);
    expect(p.length).toBeLessThanOrEqual(2);
    const covered = frameCovers(frame, (p[0]![1]! + p[0]![3]!) / 2, p[0]![0]!);
    expect(covered).toBe(false);
  });

  it('is clipped at the near plane, with every coordinate finite, and culled whole outside the view', () => {
    const through = draw('<Viewpoint position="0 0 0"/><Shape><IndexedLineSet coordIndex="0 1"><Coordinate point="0.5 0 5 0.5 0 -5"/></IndexedLineSet></Shape>');
    const p = pieces(through.strokes, 0);
    expect(p.length).toBeGreaterThan(0);
    for (const v of p.flat()) expect(Number.isFinite(v)).toBe(true);
    const away = draw('<Shape><IndexedLineSet coordIndex="0 1"><Coordinate point="0 0 20 1 0 20"/></IndexedLineSet></Shape>');
    expect(away.strokes.count).toBe(0);
    expect(away.frame.stats.shapesCulled).toBe(1);
  });

  it('unlit: the Color node, else the Material\'s emissiveColor, else white; transparency and ColorRGBA alpha as opacity', () => {
    const line = (app: string, colour = '') => draw(`<Shape>${app}<IndexedLineSet coordIndex="0 1">${colour}<Coordinate point="-1 0 0 1 0 0"/></IndexedLineSet></Shape>`).strokes;
    const only = (s: Strokes) => { expect(s.styles).toBe(1); return [s.styleColor[0], s.styleAlpha[0]]; };
    expect(only(line(''))).toEqual([0xffffff, 1]);
    expect(only(line('<Appearance><Material diffuseColor="1 0 0" emissiveColor="0 0 1" transparency="0.5"/></Appearance>'))).toEqual([0x0000ff, 0.5]);
    expect(only(line('<Appearance><Material/></Appearance>', '<ColorRGBA color="0 1 0 0.25 0 1 0 0.25"/>'))).toEqual([0x00ff00, 0.25]);
  });

  it('a colour per vertex varies along the segment, in pieces of one colour within the shading tolerance', () => {
    const { strokes } = draw('<Shape><IndexedLineSet coordIndex="0 1"><Color color="1 0 0 0 0 1"/><Coordinate point="-1 0 0 1 0 0"/></IndexedLineSet></Shape>', { shadingTolerance: 4 });
    // 255 steps of red to blue, 2 × 4 per piece: 32 pieces, one colour each
    expect(strokes.count).toBe(32);
    const reds = pieces(strokes, 0).map((_, i) => strokes.styleColor[strokes.style[strokes.order[i]!]!]! >> 16);
    expect(reds[0]).toBeGreaterThan(reds[31]!);
  });

  it('a see-through face dims what is behind it by its opacity', () => {
    const { strokes } = draw(`${QUAD(0, ' transparency="0.75"')}<Shape><IndexedLineSet coordIndex="0 1"><Coordinate point="-0.5 0 -1 0.5 0 -1"/></IndexedLineSet></Shape>`);
    expect(strokes.styles).toBe(1);
    expect(strokes.styleAlpha[0]).toBeCloseTo(0.75, 6);
  });

  it('LineProperties: width and linetype become stroke-width and a dash array; dots are squares of PointProperties\' size', () => {
    const { svg } = renderSvg(x3d(`<Shape><Appearance><LineProperties linetype="2" linewidthScaleFactor="3"/></Appearance>
      <IndexedLineSet coordIndex="0 1"><Coordinate point="-1 0 0 1 0 0"/></IndexedLineSet></Shape>
      <Shape><Appearance><PointProperties pointSizeScaleFactor="4" pointSizeMaxValue="4"/></Appearance><PointSet><Coordinate point="0 1 0"/></PointSet></Shape>`), { width: W, height: H });
    expect(svg).toMatch(/<path d="M[^"]*" fill="none" stroke="#ffffff" stroke-width="3" stroke-dasharray="18 12" stroke-linecap="butt"/);
    expect(svg).toMatch(/<path d="M198 [\d.]+h4v4h-4z" fill="#ffffff"\/>/);
  });

  it('a dot behind a face is hidden, and one in front is drawn', () => {
    const { strokes } = draw(`${QUAD(0)}<Shape><PointSet><Coordinate point="0 0 -1 0.5 0.5 1"/></PointSet></Shape>`);
    expect(strokes.count).toBe(1);
    expect(strokes.xy[0]).toBeCloseTo(W / 2 + (F * 0.5) / 9, 6);
  });

  it('one path per stroke style however many segments: a 2,000-segment wireframe is one path', () => {
    const pts: number[] = [], idx: number[] = [];
    for (let i = 0; i <= 2000; i++) { pts.push(-1 + i / 1000, Math.sin(i / 50) * 0.5, 0); idx.push(i); }
    const { svg } = renderSvg(x3d(`<Shape><IndexedLineSet coordIndex="${idx.join(' ')}"><Coordinate point="${pts.join(' ')}"/></IndexedLineSet></Shape>`), { width: W, height: H });
    const paths = svg.match(/<path /g) ?? [];
    expect(paths).toHaveLength(1);
    // one subpath: each piece goes on from the last
    expect(svg.match(/M/g)).toHaveLength(1);
  });
});
