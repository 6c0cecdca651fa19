import type { Frame } from '../../src/pipeline/frame.js';
export function floorMiss(frame: Frame, w: number, h: number, o: { eye: number[]; tilt: number; fov: number; repeat: number; dx?: number; dy?: number }): { worst: number; samples: number; pieces: number };
