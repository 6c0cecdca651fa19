/**
 * Line and column of an offset in a text (1-based; CR, LF and CR LF each end
 * a line), for the messages of the parsers that read text themselves. Line
 * starts are found once, as far as asked, so asking in order costs one pass.
 */
export class LineIndex {
  private readonly starts: number[] = [0];
  private scanned = 0;
  constructor(private readonly text: string) {}

  at(offset: number): [number, number] {
    const t = this.text, ls = this.starts;
    const upto = Math.min(offset, t.length);
    for (let i = this.scanned; i < upto; i++) {
      const c = t.charCodeAt(i);
      if (c === 10 || (c === 13 && t.charCodeAt(i + 1) !== 10)) ls.push(i + 1);
    }
    if (upto > this.scanned) this.scanned = upto;
    let lo = 0, hi = ls.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ls[mid]! <= offset) lo = mid; else hi = mid - 1;
    }
    return [lo + 1, offset - ls[lo]! + 1];
  }
}
