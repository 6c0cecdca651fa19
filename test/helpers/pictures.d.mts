export const STYLES: string[];
export const VARIANTS: Record<string, Record<string, unknown>>;
export const WIDTH: number;
export const HEIGHT: number;
export function pictureFiles(conformance?: string): string[];
export function pictureHashes(x3dsvg: unknown, files: string[], document?: Document): Promise<Record<string, string>>;
