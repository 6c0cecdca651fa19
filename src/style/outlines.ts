/**
 * The pen-and-ink style's outlines: the lines where the planar map's
 * boundary is a silhouette or a crease, drawn by the nearer side, wider on
 * the side away from the key light (the illustrator's accent). Smooth
 * joins inside one surface, and surfaces the tones already tell apart,
 * get no line.
 */

import * as mat4 from '../math/mat4.js';
import type { Mesh } from '../geometry/mesh.js';
import { DEFAULT_PEN, type PenOptions } from '../options.js';
import { PICTURE_EDGE, type Boundary, type RegionMap } from '../regions/map.js';
import { CREASE_COS, TONE_DISTINCT, type Context, type Illustration } from './pen.js';

/** The faces' planes in view space (a b c d, n·p = d), per region, made when first needed. */
export function outlineMap(map: RegionMap, b: Boundary, ctx: Context, out: Illustration, o: PenOptions): void {
  const base = (o.outline ?? DEFAULT_PEN.outline) * (ctx.draft ? 1.4 : 1), accent = o.accent ?? DEFAULT_PEN.accent, ink = o.ink ?? DEFAULT_PEN.ink;
  const view = ctx.view, planes = new Float64Array(map.regions.length * 4).fill(NaN);
  const light = lightOnScreen(ctx);
  const plane = (r: number): number => {
    if (Number.isNaN(planes[r * 4]!)) {
      const rg = map.regions[r]!, s = ctx.scene.shapes[rg.shape]!, mesh = ctx.meshOf(rg.shape);
      const fp = mesh?.facePlanes;
      if (!fp) { planes[r * 4] = 0; planes[r * 4 + 1] = 0; planes[r * 4 + 2] = 1; planes[r * 4 + 3] = 0; return r * 4; }
      // a point and the normal of the face, to world then to view space
      const q = rg.face * 4, c = mesh.faceCenters, f3 = rg.face * 3;
      const m = mat4.multiply(mat4.create(), view.view, s.object);
      const nm = mat4.normalMatrix(mat4.create(), m) ?? m;
      const p = new Float64Array(3), nrm = new Float64Array(3);
      mat4.transformPointInto(p, 0, m, c[f3]!, c[f3 + 1]!, c[f3 + 2]!);
      mat4.transformDirectionInto(nrm, 0, nm, fp[q]!, fp[q + 1]!, fp[q + 2]!);
      const len = Math.hypot(nrm[0]!, nrm[1]!, nrm[2]!) || 1;
      planes[r * 4] = nrm[0]! / len; planes[r * 4 + 1] = nrm[1]! / len; planes[r * 4 + 2] = nrm[2]! / len;
      planes[r * 4 + 3] = (nrm[0]! * p[0]! + nrm[1]! * p[1]! + nrm[2]! * p[2]!) / len;
    }
    return r * 4;
  };
  // distance along the ray through screen point (x, y) to region r's plane
  const depth = (r: number, x: number, y: number): number => {
    const q = plane(r);
    const dx = (x - view.width / 2) / view.focal, dy = -(y - view.height / 2) / view.focal;
    const den = planes[q]! * dx + planes[q + 1]! * dy - planes[q + 2]!;
    return Math.abs(den) < 1e-12 ? Infinity : planes[q + 3]! / den;
  };
  const seg: number[] = [], wid: number[] = [], typ: number[] = [], inks: number[] = [];
  for (let i = 0; i < b.count; i++) {
    const A = b.region[i]!, B = b.other[i]!;
    if (B === PICTURE_EDGE) continue; // the picture ends there, not the surface
    const rA = map.regions[A]!;
    const x1 = b.segments[i * 4]!, y1 = b.segments[i * 4 + 1]!, x2 = b.segments[i * 4 + 2]!, y2 = b.segments[i * 4 + 3]!;
    if (B >= 0) {
      const rB = map.regions[B]!;
      const mx = (x1 + x2) / 2, my = (y1 + y2) / 2;
      const dA = depth(A, mx, my), dB = depth(B, mx, my);
      const tol = 2e-3 * Math.max(Math.abs(dA), Math.abs(dB), 1e-9);
      if (Math.abs(dA - dB) > tol) {
        // a silhouette: the nearer side draws it
        if (dA > dB) continue;
      } else {
        if (B < A) continue; // meeting surfaces: drawn once
        const qa = plane(A), qb = plane(B);
        const cos = planes[qa]! * planes[qb]! + planes[qa + 1]! * planes[qb + 1]! + planes[qa + 2]! * planes[qb + 2]!;
        if (rA.shape === rB.shape) {
          const mesh = ctx.meshOf(rA.shape);
          const adj = mesh ? adjacency(mesh, rA.face, rB.face) : -1;
          if (adj === 1 || (adj === -1 && cos >= CREASE_COS)) continue; // smooth: no line
        } else if (cos >= CREASE_COS && Math.abs(rA.tone - rB.tone) >= TONE_DISTINCT) {
          continue; // the tones already tell the surfaces apart
        }
      }
    }
    const st = ctx.styleOf(ctx.scene.shapes[rA.shape]!);
    const ox = b.outward[i * 2]!, oy = b.outward[i * 2 + 1]!;
    const shade = Math.max(0, -(ox * light[0]! + oy * light[1]!));
    seg.push(x1, y1, x2, y2);
    wid.push(base * st.lineScale * (1 + accent * shade));
    typ.push(st.linetype);
    inks.push(ink);
  }
  out.outlineCount = wid.length;
  out.outlines = Float64Array.from(seg);
  out.outlineWidth = Float32Array.from(wid);
  out.outlineType = Uint8Array.from(typ);
  out.outlineInk = Uint32Array.from(inks);
}

/** 1: faces share an edge and the surface runs on smoothly; 0: they share an edge at a crease; −1: not neighbours. */
function adjacency(mesh: Mesh, a: number, b: number): number {
  for (let c = mesh.faceStart[a]!; c < mesh.faceStart[a + 1]!; c++) {
    if (mesh.neighbors[c] === b) return mesh.sharedEdges[c]!;
  }
  return -1;
}

/**
 * The key light's direction on the screen (unit, pointing towards the
 * light): the first directional light of the scene, or, with only the
 * headlight (which lights every silhouette alike), the illustrator's
 * convention of light from the upper left.
 */
function lightOnScreen(ctx: Context): Float64Array {
  const out = new Float64Array([-Math.SQRT1_2, -Math.SQRT1_2]);
  for (const l of ctx.scene.lights) {
    if (l.node.nodeType !== 'DirectionalLight' || !l.node.on) continue;
    const d = l.direction, v = ctx.view.view;
    // towards the light, in view space; screen y points down
    const x = -(v[0]! * d[0]! + v[4]! * d[1]! + v[8]! * d[2]!), y = (v[1]! * d[0]! + v[5]! * d[1]! + v[9]! * d[2]!);
    const len = Math.hypot(x, y);
    if (len > 1e-6) { out[0] = x / len; out[1] = y / len; }
    break;
  }
  return out;
}
