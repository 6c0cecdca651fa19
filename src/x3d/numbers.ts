/**
 * A fast path for the long lists of numbers that make up most of a mesh
 * file (points, indices, colours) in the ClassicVRML and JSON parsers: the
 * list is checked where it lies in the text, with no token made per number,
 * and handed to the reader as the XML encoding's text would be (commas and
 * white space separate values there too). A list it cannot vouch for — a
 * comment, a hexadecimal number, any other character — is left to the
 * parser's own tokens, which then say what is wrong and where.
 */

export interface NumberRun {
  /** Offset of the first character past the run (the list's `]` when it is whole). */
  end: number;
  /** Numbers in the run. */
  count: number;
  /** Offset of the first malformed number or separator, or −1. */
  bad: number;
}

const isDigit = (c: number): boolean => c >= 48 && c <= 57;

/**
 * The numbers from offset i on: separated by white space and commas
 * (ClassicVRML, 19776-2 5.2), or, for `json`, by exactly one comma with
 * white space around (RFC 8259, whose numbers are stricter too: no leading
 * `+`, `.` or zeros).
 */
export function scanNumbers(t: string, i: number, json: boolean): NumberRun {
  const n = t.length;
  let count = 0, bad = -1, needComma = false;
  for (;;) {
    // separators
    let commas = 0;
    while (i < n) {
      const c = t.charCodeAt(i);
      if (c === 32 || c === 10 || c === 13 || c === 9) i++;
      else if (c === 44) { commas++; i++; } else break;
    }
    if (i >= n) break;
    const c = t.charCodeAt(i);
    if (!(isDigit(c) || c === 45 || c === 43 || c === 46)) {
      if (json && bad < 0 && (commas > (needComma ? 1 : 0) || (needComma && commas === 1 && c === 93))) bad = i;
      break;
    }
    if (json && bad < 0 && commas !== (needComma ? 1 : 0)) bad = i;
    // one number: [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
    const start = i;
    if (c === 45 || (c === 43 && !json)) i++;
    let intDigits = 0, fracDigits = 0;
    while (i < n && isDigit(t.charCodeAt(i))) { i++; intDigits++; }
    if (json && intDigits > 1 && t.charCodeAt(start + (c === 45 ? 1 : 0)) === 48) bad = bad < 0 ? start : bad;
    let dot = false;
    if (i < n && t.charCodeAt(i) === 46) {
      dot = true;
      i++;
      while (i < n && isDigit(t.charCodeAt(i))) { i++; fracDigits++; }
    }
    let ok = json ? intDigits > 0 && (!dot || fracDigits > 0) : intDigits + fracDigits > 0;
    if (i < n && (t.charCodeAt(i) === 101 || t.charCodeAt(i) === 69)) {
      i++;
      if (i < n && (t.charCodeAt(i) === 43 || t.charCodeAt(i) === 45)) i++;
      let e = 0;
      while (i < n && isDigit(t.charCodeAt(i))) { i++; e++; }
      if (e === 0) ok = false;
    }
    // a number ends at a separator or the list's end; anything else (0x1F, 1a) is not for this path
    const after = i < n ? t.charCodeAt(i) : 32;
    if (!(after === 32 || after === 10 || after === 13 || after === 9 || after === 44 || after === 93)) return { end: start, count, bad: bad < 0 ? -1 : bad };
    if (!ok && bad < 0) bad = start;
    count++;
    needComma = true;
  }
  return { end: i, count, bad };
}
