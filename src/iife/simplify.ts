/** dist/x3d-svg.simplify.js: meshoptimizer's simplifier as the global `X3DSVGSimplify` (iife/simplifier.ts loads it). */
export { MeshoptSimplifier } from 'meshoptimizer/simplifier';
