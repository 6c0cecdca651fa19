/** Milliseconds from a fixed origin, for timing stages: performance.now() where there is one. */
export const now = (): number => (typeof performance !== 'undefined' ? performance.now() : Date.now());
