/**
 * tessellate/simplifier.ts for the script-tag bundles: meshoptimizer's
 * simplifier is dist/x3d-svg.simplify.js (built from iife/simplify.ts),
 * loaded from beside the bundle the first time a coarser mesh is asked for
 * (tessellate/simplifier.ts says when).
 */

import type { Simplifier } from '../tessellate/simplifier.js';
import { loader } from './lazy.js';

const load = loader<{ MeshoptSimplifier: Simplifier }>('x3d-svg.simplify.js', 'X3DSVGSimplify', 'the meshes simplified while the camera moves');

export async function loadSimplifier(): Promise<Simplifier> {
  const s = (await load()).MeshoptSimplifier;
  if (!s.supported) throw new Error('this browser has no WebAssembly, which the mesh simplifier needs');
  await s.ready;
  return s;
}
