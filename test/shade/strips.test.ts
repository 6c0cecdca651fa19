// A part of a face is shaded as the face drawn whole is there: the same
// strips, the same gradient in each, so a cut through the face (a BSP
// splitter, the picture's edge) cannot be seen.
import { describe, expect, it } from 'vitest';
import { PV, SX, SY, S_TAG } from '../../src/pipeline/record.js';
import { fitField } from '../../src/shade/gouraud.js';
import { Strips, type PieceSink } from '../../src/shade/strips.js';

interface Piece { xy: number[]; g: number[] | null; color: number }

/** The colour (r g b, 0–255) a piece paints at (x, y): its gradient's projection, or its flat colour. */
function colourAt(pieces: Piece[], x: number, y: number): number[] | null {
  for (const p of pieces) {
    if (!inside(p.xy, x, y)) continue;
    if (!p.g) return [(p.color >> 16) & 255, (p.color >> 8) & 255, p.color & 255];
    const [x1, y1, x2, y2] = p.g as [number, number, number, number];
    const dx = x2 - x1, dy = y2 - y1, t = Math.min(1, Math.max(0, ((x - x1) * dx + (y - y1) * dy) / (dx * dx + dy * dy)));
    return [0, 1, 2].map((c) => 255 * (p.g![4 + c]! * (1 - t) + p.g![7 + c]! * t));
  }
  return null;
}

function inside(xy: number[], x: number, y: number): boolean {
  let sign = 0;
  for (let k = 0; k < xy.length; k += 2) {
    const ax = xy[k]!, ay = xy[k + 1]!, bx = xy[(k + 2) % xy.length]!, by = xy[(k + 3) % xy.length]!;
    const c = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
    if (Math.abs(c) < 1e-9) continue;
    if (sign === 0) sign = Math.sign(c); else if (Math.sign(c) !== sign) return false;
  }
  return true;
}

/** Shades polygon `poly` (x y pairs) of the face `face` with the field fitted to the face's colours. */
function shadeIn(face: number[], rgb: number[], poly: number[], asPart: boolean): Piece[] {
  const s = new Strips();
  s.reserve(16);
  const m = face.length / 2;
  s.sourceXY.set(face);
  s.sourceRGB.set(rgb);
  s.sourceCount = m;
  fitField(s.field, s.sourceXY, s.sourceRGB, m);
  const buf = s.pieces[0]!;
  for (let k = 0; k < poly.length / 2; k++) {
    buf.fill(NaN, k * PV, (k + 1) * PV);
    buf[k * PV + SX] = poly[k * 2]!; buf[k * PV + SY] = poly[k * 2 + 1]!; buf[k * PV + S_TAG] = 0;
  }
  const out: Piece[] = [];
  const sink: PieceSink = {
    piece(b, n, color, g) {
      const xy: number[] = [];
      for (let k = 0; k < n; k++) xy.push(b[k * PV + SX]!, b[k * PV + SY]!);
      out.push({ xy, g: g ? [...g] : null, color });
    },
  };
  s.shade(poly.length / 2, sink, asPart ? s.refFace() : 0);
  return out;
}

describe('strips of a face and of its parts', () => {
  // a triangle whose colour field runs two ways at once (red along x, blue along y): one gradient cannot follow it, so it is cut into strips
  const face = [0, 0, 200, 0, 0, 200], rgb = [0, 0, 0, 1, 0, 0, 0, 0, 1];
  // the triangle cut in two by the line x + 2y = 150 (points on its edges)
  const left = [0, 0, 150, 0, 0, 75], right = [150, 0, 200, 0, 0, 200, 0, 75];
  const samples: [number, number][] = [];
  for (let y = 3; y < 200; y += 7) for (let x = 3; x < 200 - y; x += 7) samples.push([x, y]);

  it('paints every point of a part as the whole face paints it there', () => {
    const whole = shadeIn(face, rgb, face, false);
    expect(whole.length).toBeGreaterThan(2); // the field needs strips
    const parts = [...shadeIn(face, rgb, left, true), ...shadeIn(face, rgb, right, true)];
    let worst = 0, compared = 0;
    for (const [x, y] of samples) {
      const a = colourAt(whole, x, y), b = colourAt(parts, x, y);
      if (!a || !b) continue;
      compared++;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(a[c]! - b[c]!));
    }
    expect(compared).toBeGreaterThan(300);
    expect(worst).toBeLessThan(1e-6);
  });

  it('where each part shaded on its own meets the other one, colours jump across the cut', () => {
    // the same parts, each with strips and gradients of its own extent: the cut shows (what the face's strips avoid)
    const parts = [...shadeIn(face, rgb, left, false), ...shadeIn(face, rgb, right, false)];
    const whole = shadeIn(face, rgb, face, false);
    let worst = 0;
    for (const [x, y] of samples) {
      const a = colourAt(whole, x, y), b = colourAt(parts, x, y);
      if (a && b) for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(a[c]! - b[c]!));
    }
    expect(worst).toBeGreaterThan(0.2);
  });
});
