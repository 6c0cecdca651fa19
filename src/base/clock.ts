/** Milliseconds from a fixed origin, for timing stages: performance.now() where there is one. */
export const now = (): number => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/** An animation frame where there is one (a page), else a 16 ms timer (Node, tests). */
export const requestFrame = (cb: () => void): number =>
  typeof requestAnimationFrame === 'function' ? requestAnimationFrame(cb) : (setTimeout(cb, 16) as unknown as number);

export const cancelFrame = (id: number): void => {
  if (typeof cancelAnimationFrame === 'function') cancelAnimationFrame(id);
  else clearTimeout(id);
};
