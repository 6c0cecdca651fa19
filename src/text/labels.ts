/**
 * The strings of the Text drawn in a frame, as text (pipeline/labels.ts):
 * per line, where its baseline starts on screen, the em there, its length
 * and angle, for every Text shape with a face in the frame. The renderer
 * keeps each Text's lines here as it makes its mesh.
 */

import { room } from '../base/buffers.js';
import * as mat4 from '../math/mat4.js';
import type { GeometryNode } from '../x3d/graph.js';
import type { Line } from './layout.js';

/** What labelling reads of a frame (pipeline/frame.ts's Frame, whose labels are pipeline/labels.ts's). */
interface Frame {
  readonly count: number;
  readonly shape: Int32Array;
  readonly labels: { add(x: number, y: number, size: number, length: number, angle: number, text: string): void };
}

/** What labelling reads of the view (pipeline/view.ts's View). */
interface View {
  readonly viewProjection: mat4.Mat4;
  readonly near: number;
  readonly focal: number;
}

/** What labelling reads of a shape instance (scene/state.ts's ShapeInstance has it). */
interface Shape {
  readonly id: number;
  readonly geometry: GeometryNode;
  /** Object → world. */
  readonly object: mat4.Mat4;
}

export class TextLabels {
  /** Per Text shape: its lines' baselines in its own coordinates (text/layout.ts). */
  private lines: (readonly Line[] | undefined)[] = [];
  /** Which shapes have a face in the frame; a projected point (x, y, W) twice. */
  private shown = new Uint8Array(0);
  private readonly at = new Float64Array(6);

  /** The lines of Text shape `id`, as its mesh was made. */
  keep(id: number, lines: readonly Line[]): void {
    this.lines[id] = lines;
  }

  /** Labels each line of each Text with a face in the frame into frame.labels. */
  label(frame: Frame, view: View, shapes: readonly Shape[]): void {
    if (!shapes.some((s) => s.geometry.nodeType === 'Text')) return;
    this.shown = room(this.shown, shapes.length);
    const shown = this.shown, at = this.at;
    shown.fill(0, 0, shapes.length);
    for (let p = 0; p < frame.count; p++) if (frame.shape[p]! >= 0) shown[frame.shape[p]!] = 1;
    for (const s of shapes) {
      const g = s.geometry;
      if (g.nodeType !== 'Text' || shown[s.id] !== 1) continue;
      const em = (g.fontStyle?.size ?? 1) * mat4.maxScale(s.object);
      for (const line of this.lines[s.id] ?? []) {
        if (!line.text.trim() || !this.project(s, view, line.x0, line.y0, 0) || !this.project(s, view, line.x1, line.y1, 3)) continue;
        const dx = at[3]! - at[0]!, dy = at[4]! - at[1]!;
        frame.labels.add(at[0]!, at[1]!, (view.focal * em) / at[2]!, Math.hypot(dx, dy), (Math.atan2(dy, dx) * 180) / Math.PI, line.text);
      }
    }
  }

  /** Point (x, y, 0) of shape s on screen into at[k…k+2] (x, y, W); false behind the near plane. */
  private project(s: Shape, view: View, x: number, y: number, k: number): boolean {
    const o = s.object, m = view.viewProjection, at = this.at;
    const wx = o[0]! * x + o[4]! * y + o[12]!, wy = o[1]! * x + o[5]! * y + o[13]!, wz = o[2]! * x + o[6]! * y + o[14]!;
    const W = m[3]! * wx + m[7]! * wy + m[11]! * wz + m[15]!;
    if (!(W >= view.near)) return false;
    at[k] = (m[0]! * wx + m[4]! * wy + m[8]! * wz + m[12]!) / W;
    at[k + 1] = (m[1]! * wx + m[5]! * wy + m[9]! * wz + m[13]!) / W;
    at[k + 2] = W;
    return true;
  }
}
