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

const REFERENCE = /&(?:#[0-9]+|#x[0-9a-fA-F]+|amp|lt|gt|quot|apos);/y;

/**
 * One pass over the text before either XML front end sees it: records every
 * start tag (offset and name, in document order), and rejects — with line
 * and column — what the two front ends would otherwise treat differently or
 * what no X3D file needs: nesting deeper than `maxDepth` (an error, not a
 * stack overflow), unclosed comments, CDATA, tags and attribute values, a
 * raw '<' or a stray '&' in a value, and entity declarations (the DOM would
 * expand them, and expansion bombs are an old attack).
 */
export function scanXml(text: string, maxDepth: number, file?: string): { offsets: number[]; names: string[] } {
  const offsets: number[] = [];
  const names: string[] = [];
  const n = text.length;
  let lines: LineIndex | null = null;
  const fail = (at: number, reason: string): never => {
    lines ??= new LineIndex(text);
    throw new X3DParseError(reason, lines.line(at), lines.column(at), file);
  };
  const checkReferences = (from: number, to: number): void => {
    for (let k = text.indexOf('&', from); k >= 0 && k < to; k = text.indexOf('&', k + 1)) {
      REFERENCE.lastIndex = k;
      if (!REFERENCE.test(text)) {
        const m = /^&[A-Za-z_][\w.-]*;/.exec(text.slice(k, k + 64));
        fail(k, m ? `malformed XML: ${m[0]} is not a defined entity (only &amp; &lt; &gt; &quot; &apos; and &#…; are)`
          : "malformed XML: '&' must start a reference such as &amp;");
      }
    }
  };
  let depth = 0;
  let i = 0;
  for (;;) {
    const j = text.indexOf('<', i);
    checkReferences(i, j < 0 ? n : j);
    if (j < 0) break;
    if (text.startsWith('<!--', j)) {
      const e = text.indexOf('-->', j + 4);
      if (e < 0) fail(j, 'malformed XML: a comment is never closed (-->)');
      i = e + 3;
    } else if (text.startsWith('<![CDATA[', j)) {
      const e = text.indexOf(']]>', j + 9);
      if (e < 0) fail(j, 'malformed XML: a CDATA section is never closed (]]>)');
      i = e + 3;
    } else if (text.startsWith('<?', j)) {
      const e = text.indexOf('?>', j + 2);
      if (e < 0) fail(j, 'malformed XML: a processing instruction is never closed (?>)');
      i = e + 2;
    } else if (text.startsWith('<!', j)) {
      // DOCTYPE: quoted strings and an internal subset [ … ] may hold '>'
      let k = j + 2, bracket = 0;
      while (k < n) {
        const c = text[k]!;
        if (c === '"' || c === "'") {
          const e = text.indexOf(c, k + 1);
          if (e < 0) fail(k, 'malformed XML: a quoted string in the DOCTYPE is never closed');
          k = e + 1;
          continue;
        }
        if (c === '<' && text.startsWith('<!ENTITY', k)) {
          fail(k, 'entity declarations are not supported: X3D files do not need them, and expanding them can be abused');
        }
        if (c === '[') bracket++;
        else if (c === ']') bracket--;
        else if (c === '>' && bracket <= 0) break;
        k++;
      }
      if (k >= n) fail(j, 'malformed XML: a declaration is never closed (>)');
      i = k + 1;
    } else if (text.charCodeAt(j + 1) === 47) { // '</'
      const e = text.indexOf('>', j + 2);
      if (e < 0) fail(j, 'malformed XML: an end tag is never closed (>)');
      depth--;
      i = e + 1;
    } else if (isNameStart(text.charCodeAt(j + 1))) {
      let k = j + 1;
      while (k < n && !/[\s/>]/.test(text[k]!)) k++;
      if (++depth > maxDepth) fail(j, `elements are nested deeper than ${maxDepth} levels`);
      offsets.push(j);
      names.push(text.slice(j + 1, k));
      while (k < n && text[k] !== '>') {
        const c = text[k]!;
        if (c === '"' || c === "'") {
          const e = text.indexOf(c, k + 1);
          if (e < 0) fail(k, 'malformed XML: an attribute value is never closed');
          const lt = text.indexOf('<', k + 1);
          if (lt >= 0 && lt < e) fail(lt, "malformed XML: '<' is not allowed in an attribute value (write &lt;)");
          checkReferences(k + 1, e);
          k = e + 1;
          continue;
        }
        if (c === '<') fail(k, 'malformed XML: a start tag is never closed (>)');
        k++;
      }
      if (k >= n) fail(j, 'malformed XML: a start tag is never closed (>)');
      if (text.charCodeAt(k - 1) === 47) depth--; // '/>' closes it at once
      i = k + 1;
    } else {
      i = j + 1; // a stray '<': the XML front end reports it
    }
  }
  return { offsets, names };
}

/** Offsets and names of all start tags, in document order. */
export function scanStartTags(text: string): { offsets: number[]; names: string[] } {
  return scanXml(text, Infinity);
}

/** Gives each element of the tree its start-tag position (pre-order walk). */
export function assignPositions(
  root: XmlElement, text: string, tags: { offsets: number[]; names: string[] } = scanStartTags(text),
): void {
  const { offsets, names } = tags;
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
