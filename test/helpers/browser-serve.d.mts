export function serve(root: string, pages?: Record<string, string>, later?: Record<string, () => Promise<string | AsyncIterable<string>>>): Promise<{ url: string; close: () => Promise<void> }>;
export const CHROMIUM: string;
export const FLAGS: string[];
export const UNTHROTTLED: string[];
export const SWIFTSHADER: string[];
export function xitePage(w: number, h: number, more?: string): string;
