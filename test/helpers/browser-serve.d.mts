export function serve(root: string, pages?: Record<string, string>): Promise<{ url: string; close: () => Promise<void> }>;
