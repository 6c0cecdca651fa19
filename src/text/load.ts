/**
 * loadFonts: the faces a scene's Text nodes use, read before drawing. The
 * Viewer and the <x3d-svg> element need none of this (they draw again as
 * each face arrives); a page that calls renderToString itself awaits it
 * first, since a string is drawn at once, with what has arrived. In Node
 * the faces are read from the package's files at once.
 */

import type { X3DNode, X3DScene } from '../x3d/graph.js';
import { faceName, faceOf, onFace, type FaceData } from './fonts.js';
import { needFace } from './font-files.js';

/** Every face the scene's Text nodes (inlined files' too) draw with. */
export function facesOf(scene: X3DScene): Set<string> {
  const out = new Set<string>(), seen = new Set<object>();
  const visit = (v: unknown): void => {
    if (!v || typeof v !== 'object' || seen.has(v)) return;
    seen.add(v);
    if (Array.isArray(v)) { for (const x of v) visit(x); return; }
    const n = v as X3DNode & Record<string, unknown>;
    if (n.nodeType === 'Text') out.add(faceName(n.fontStyle));
    for (const k of Object.keys(n)) if (k !== 'parent') visit(n[k]);
  };
  visit(scene.children);
  return out;
}

/** The data of the faces the scene's Text uses that are read already, by name (for a drawing worker, which reads none itself). */
export function readFaces(scene: X3DScene): Record<string, FaceData> {
  const out: Record<string, FaceData> = {};
  for (const name of facesOf(scene)) {
    const data = faceOf(name);
    if (data) out[name] = data;
  }
  return out;
}

/** Whether every face the scene's Text uses is read. */
export function facesReady(scene: X3DScene): boolean {
  for (const name of facesOf(scene)) if (!faceOf(name)) return false;
  return true;
}

/** Resolves when every face the scene's Text uses is read (or could not be: then that Text stays undrawn). */
export function loadFonts(scene: X3DScene, timeoutMs = 30_000): Promise<void> {
  const wanted = [...facesOf(scene)].filter((name) => !needFace(name));
  if (wanted.length === 0) return Promise.resolve();
  return new Promise((resolve) => {
    const done = (): void => { stop(); clearTimeout(timer); resolve(); };
    const stop = onFace(() => { if (wanted.every((name) => faceOf(name))) done(); });
    const timer = setTimeout(done, timeoutMs);
  });
}
