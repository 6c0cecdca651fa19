/**
 * The lights of the scene as instances, and which of them light a shape
 * (ISO/IEC 19775-1 17.2.1): a light that is not `global` lights its
 * siblings and their descendants, a global one every shape; a PointLight
 * or SpotLight reaches no farther than its radius (17.2.2.4).
 */

import type { LightNode } from '../x3d/graph.js';
import type { Gate } from './gates.js';

export interface LightInstance {
  readonly node: LightNode;
  /** The Transform instance it sits in, or −1. */
  readonly parent: number;
  /** Unit direction the light travels, world space (DirectionalLight, SpotLight; 0 0 0 for a PointLight). */
  readonly direction: Float64Array;
  /** World location (PointLight, SpotLight; 0 0 0 for a DirectionalLight). */
  readonly location: Float64Array;
  /**
   * World radius of influence: `radius` times the largest stretch of the
   * light's world matrix, so that under a non-uniform scale the sphere
   * still holds everything the scaled (ellipsoidal) region holds. Distances
   * for attenuation are then world distances too. Infinite for a
   * DirectionalLight.
   */
  radius: number;
  /** The grouping nodes on its path that may switch it off (see Gate), and whether they let it shine now. */
  readonly gates: readonly Gate[];
  open: boolean;
}

/**
 * Most lights one shape is lit by, in the order relist() takes them: the
 * spec asks a browser for at least eight (ISO/IEC 19775-1 17.2.1), and a
 * list per shape as long as the scene's lights would cost shapes × lights.
 */
export const MAX_SHAPE_LIGHTS = 64;

/**
 * Rebuilds a shape's light list: first the lights in its scope that are
 * not global, then every global light, each in declaration order, and of
 * the PointLights and SpotLights only those whose sphere of influence
 * meets the shape's bounding sphere (x y z r).
 */
export function relist(list: number[], lights: readonly LightInstance[], scope: readonly number[], bounds: Float64Array): void {
  list.length = 0;
  for (const j of scope) {
    if (list.length >= MAX_SHAPE_LIGHTS) return;
    if (!lights[j]!.node.global && reaches(lights[j]!, bounds)) list.push(j);
  }
  for (let j = 0; j < lights.length && list.length < MAX_SHAPE_LIGHTS; j++) {
    if (lights[j]!.node.global && reaches(lights[j]!, bounds)) list.push(j);
  }
}

/** False when the sphere x y z r lies wholly outside the light's sphere of influence. */
function reaches(l: LightInstance, sphere: Float64Array): boolean {
  if (l.node.nodeType === 'DirectionalLight') return true;
  const dx = sphere[0]! - l.location[0]!, dy = sphere[1]! - l.location[1]!, dz = sphere[2]! - l.location[2]!;
  const r = l.radius + sphere[3]!;
  return dx * dx + dy * dy + dz * dz <= r * r;
}
