/**
 * The convex hull of points in the plane (Andrew's monotone chain: A. M.
 * Andrew, "Another efficient algorithm for convex hulls in two
 * dimensions", 1979): the points sorted by x then y, a lower and an upper
 * chain, a corner that does not turn left dropped. Allocates nothing.
 */

/**
 * The hull of the n points in pts (x y pairs; sorted in place) into out
 * from pair o on, counter-clockwise with y up (positive signed area), no
 * corner repeated or collinear; returns its corners (fewer than 3: the
 * points have no area). out needs room for n + 1 pairs from o.
 */
export function convexHull(pts: Float64Array, n: number, out: Float64Array, o: number): number {
  sortPairs(pts, n);
  let h = 0;
  for (let pass = 0; pass < 2; pass++) {
    const floor = h;
    for (let s = 0; s < n; s++) {
      const i = pass === 0 ? s : n - 1 - s, x = pts[i * 2]!, y = pts[i * 2 + 1]!;
      while (h >= floor + 2) {
        const ax = out[(o + h - 2) * 2]!, ay = out[(o + h - 2) * 2 + 1]!, bx = out[(o + h - 1) * 2]!, by = out[(o + h - 1) * 2 + 1]!;
        if ((bx - ax) * (y - ay) - (by - ay) * (x - ax) > 0) break;
        h--;
      }
      out[(o + h) * 2] = x;
      out[(o + h) * 2 + 1] = y;
      h++;
    }
    // the chain's last point is the next chain's first
    if (h > floor) h--;
  }
  return h;
}

/** Sorts n x y pairs by x, then y, in place: insertion sort for a few (a face's corners), heap sort for more. */
function sortPairs(a: Float64Array, n: number): void {
  if (n <= 16) {
    for (let i = 1; i < n; i++) {
      const x = a[i * 2]!, y = a[i * 2 + 1]!;
      let j = i - 1;
      while (j >= 0 && (a[j * 2]! > x || (a[j * 2] === x && a[j * 2 + 1]! > y))) { a[(j + 1) * 2] = a[j * 2]!; a[(j + 1) * 2 + 1] = a[j * 2 + 1]!; j--; }
      a[(j + 1) * 2] = x;
      a[(j + 1) * 2 + 1] = y;
    }
    return;
  }
  for (let i = (n >> 1) - 1; i >= 0; i--) sift(a, i, n);
  for (let end = n - 1; end > 0; end--) { swap(a, 0, end); sift(a, 0, end); }
}

function less(a: Float64Array, i: number, j: number): boolean {
  return a[i * 2]! < a[j * 2]! || (a[i * 2] === a[j * 2] && a[i * 2 + 1]! < a[j * 2 + 1]!);
}

function swap(a: Float64Array, i: number, j: number): void {
  const x = a[i * 2]!, y = a[i * 2 + 1]!;
  a[i * 2] = a[j * 2]!; a[i * 2 + 1] = a[j * 2 + 1]!;
  a[j * 2] = x; a[j * 2 + 1] = y;
}

function sift(a: Float64Array, i: number, end: number): void {
  for (;;) {
    let c = 2 * i + 1;
    if (c >= end) return;
    if (c + 1 < end && less(a, c, c + 1)) c++;
    if (!less(a, i, c)) return;
    swap(a, i, c);
    i = c;
  }
}
