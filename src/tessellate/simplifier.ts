/**
 * The mesh simplifier (meshoptimizer's, WebAssembly), loaded the first time
 * a coarser mesh is asked for (tessellate/simplify.ts): after a viewer's
 * first picture of a scene with a large mesh, or by a draft frame. As an ES module this is a
 * dynamic import, which bundlers put in a chunk of its own; the
 * script-tag bundles swap this file for iife/simplifier.ts.
 */

import type { MeshoptSimplifier } from 'meshoptimizer/simplifier';

export type Simplifier = typeof MeshoptSimplifier;

export async function loadSimplifier(): Promise<Simplifier> {
  const { MeshoptSimplifier: s } = await import('meshoptimizer/simplifier');
  if (!s.supported) throw new Error('this browser has no WebAssembly, which the mesh simplifier needs');
  await s.ready;
  return s;
}
