// Types of bombs.mjs, for the tests.
export function lumpyMesh(segments: number, rings: number, seed?: number, def?: string): string;
export function useTree(leaf: string, levels: number, copies: number | number[], group?: string): string;
export function grid(xd: number, zd: number, heights?: boolean, seed?: number): string;
export function pointList(values: number): string;
export function starFace(corners: number): string;
export function fan(faces: number): string;
export function siblings(n: number, tag?: string): string;
export function manyAttributes(n: number): string;
export function useChain(depth: number): string;
export function tens(prefix: string, leaf: string, levels: number): string;
export function powersGrid(n: number): string;
export function protoBomb(levels: number, fan: number, encoding?: 'classic' | 'xml'): string;
export interface Bomb {
  name: string;
  cls: number;
  limit: string | null;
  heavy?: boolean;
  /** The file's extension when it is not .x3d (a gzip file: x3dz). */
  ext?: string;
  make: () => string | Uint8Array;
}
export const BOMBS: Bomb[];
