// Cases the property tests found, kept by name so they stay fixed.
import type { SceneCase } from './arbitraries.js';

export interface Regression {
  name: string;
  scene: SceneCase;
  width?: number;
  height?: number;
  /** More to check of the SVG than finite numbers. */
  check?: (svg: string) => void;
}

export const REGRESSIONS: Regression[] = [];
