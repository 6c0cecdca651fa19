/**
 * The small XML element tree that both XML front ends (the browser's
 * DOMParser and fast-xml-parser in Node) are reduced to, so the X3D reader
 * above them runs the same code on the same input either way.
 *
 * Neither front end reports where an element starts, so `StartTags` scans
 * the text once for start tags; the k-th element in document order is the
 * k-th start tag, which gives both front ends identical line and column
 * numbers for warnings.
 */

export interface XmlElement {
  readonly name: string;
  /** Attributes in document order, values already entity-decoded and normalized. */
  readonly attributes: ReadonlyArray<readonly [string, string]>;
  readonly children: XmlElement[];
  /** Position of the start tag, 1-based; 0 when unknown. */
  line: number;
  column: number;
}

export class X3DParseError extends Error {
  readonly line: number;
  readonly column: number;
  readonly file: string | undefined;
  /** The message without the file:line:column prefix. */
  readonly reason: string;
  constructor(reason: string, line: number, column: number, file?: string) {
    super(`${file ?? '<input>'}:${line}:${column}: ${reason}`);
    this.name = 'X3DParseError';
    this.reason = reason;
    this.line = line;
    this.column = column;
    this.file = file;
  }
}

/** Maps character offsets to 1-based line and column. */
export class LineIndex {
  private readonly starts: number[] = [0];
  constructor(text: string) {
    for (let i = 0; i < text.length; i++) if (text.charCodeAt(i) === 10) this.starts.push(i + 1);
  }
  line(offset: number): number {
    let lo = 0, hi = this.starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.starts[mid]! <= offset) lo = mid; else hi = mid - 1;
    }
    return lo + 1;
  }
  column(offset: number): number {
    return offset - this.starts[this.line(offset) - 1]! + 1;
  }
}

const isNameStart = (c: number): boolean =>
  (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95 || c === 58 || c > 127;

/** Offsets and names of all start tags, in document order. */
export function scanStartTags(text: string): { offsets: number[]; names: string[] } {
  const offsets: number[] = [];
  const names: string[] = [];
  const n = text.length;
  let i = text.indexOf('<');
  while (i >= 0 && i < n) {
    if (text.startsWith('<!--', i)) {
      const e = text.indexOf('-->', i + 4);
      i = e < 0 ? n : e + 3;
    } else if (text.startsWith('<![CDATA[', i)) {
      const e = text.indexOf(']]>', i + 9);
      i = e < 0 ? n : e + 3;
    } else if (text.startsWith('<?', i)) {
      const e = text.indexOf('?>', i + 2);
      i = e < 0 ? n : e + 2;
    } else if (text.startsWith('<!', i)) {
      // DOCTYPE and friends: skip quoted strings and an internal subset [ … ]
      let j = i + 2, depth = 0;
      while (j < n) {
        const c = text[j]!;
        if (c === '"' || c === "'") { const e = text.indexOf(c, j + 1); j = e < 0 ? n : e + 1; continue; }
        if (c === '[') depth++;
        else if (c === ']') depth--;
        else if (c === '>' && depth <= 0) break;
        j++;
      }
      i = j + 1;
    } else if (isNameStart(text.charCodeAt(i + 1))) {
      let j = i + 1;
      while (j < n && !/[\s/>]/.test(text[j]!)) j++;
      offsets.push(i);
      names.push(text.slice(i + 1, j));
      while (j < n && text[j] !== '>') {
        const c = text[j]!;
        if (c === '"' || c === "'") { const e = text.indexOf(c, j + 1); j = e < 0 ? n : e + 1; continue; }
        j++;
      }
      i = j + 1;
    } else {
      i++; // end tag or stray '<': the parser itself reports real errors
    }
    i = text.indexOf('<', i);
  }
  return { offsets, names };
}

/** Gives each element of the tree its start-tag position (pre-order walk). */
export function assignPositions(root: XmlElement, text: string): void {
  const { offsets, names } = scanStartTags(text);
  const lines = new LineIndex(text);
  let k = 0;
  const stack: XmlElement[] = [root];
  while (stack.length > 0) {
    const el = stack.pop()!;
    // Skip tags the parser did not turn into elements (rare: entity-made markup)
    while (k < names.length && names[k] !== el.name) k++;
    if (k < names.length) {
      el.line = lines.line(offsets[k]!);
      el.column = lines.column(offsets[k]!);
      k++;
    }
    for (let i = el.children.length - 1; i >= 0; i--) stack.push(el.children[i]!);
  }
}

const ENTITY = /&(#x[0-9a-fA-F]+|#[0-9]+|amp|lt|gt|quot|apos);/g;
const NAMED: Record<string, string> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };

/**
 * An attribute value as an XML processor reports it (XML 1.0 §3.3.3):
 * literal tabs and line ends become spaces, then character and the five
 * predefined entity references are replaced.
 */
export function normalizeAttribute(raw: string): string {
  const spaced = raw.replace(/\r\n|[\t\n\r]/g, ' ');
  if (spaced.indexOf('&') < 0) return spaced;
  return spaced.replace(ENTITY, (_, e: string) => {
    if (e[0] !== '#') return NAMED[e]!;
    const code = e[1] === 'x' ? parseInt(e.slice(2), 16) : parseInt(e.slice(1), 10);
    return code > 0 && code <= 0x10ffff ? String.fromCodePoint(code) : '\uFFFD';
  });
}
