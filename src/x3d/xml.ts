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

const REFERENCE = /&(?:#([0-9]+)|#x([0-9a-fA-F]+)|amp|lt|gt|quot|apos);/y;
// Characters XML 1.0 (§2.2) does not allow anywhere, even as references.
const FORBIDDEN = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\uFFFE\uFFFF]/;
const allowedCode = (c: number): boolean =>
  c === 0x9 || c === 0xa || c === 0xd || (c >= 0x20 && c <= 0xd7ff) || (c >= 0xe000 && c <= 0xfffd) || (c >= 0x10000 && c <= 0x10ffff);

/**
 * One pass over the text before either XML front end sees it: records every
 * start tag (offset and name, in document order), and rejects — with line
 * and column — what the two front ends would otherwise treat differently or
 * what no X3D file needs: nesting deeper than `maxDepth` (an error, not a
 * stack overflow), end tags that do not match, anything after the root
 * element, unclosed comments, CDATA, tags and attribute values, repeated
 * attributes, a raw '<' or a stray '&' in a value, characters XML forbids,
 * prefixes with no namespace, and entity declarations (the DOM would expand
 * them, and expansion bombs are an old attack). Both front ends then report
 * every such error at the same place.
 */
export function scanXml(text: string, maxDepth: number, file?: string, maxElements = Infinity): { offsets: number[]; names: string[] } {
  const offsets: number[] = [];
  const names: string[] = [];
  const n = text.length;
  let lines: LineIndex | null = null;
  const fail = (at: number, reason: string): never => {
    lines ??= new LineIndex(text);
    throw new X3DParseError(reason, lines.line(at), lines.column(at), file);
  };
  const where = (at: number): string => {
    lines ??= new LineIndex(text);
    return `line ${lines.line(at)}, column ${lines.column(at)}`;
  };
  const checkChars = (from: number, to: number): void => {
    const m = FORBIDDEN.exec(text.slice(from, to));
    if (m) fail(from + m.index, `malformed XML: character U+${m[0].charCodeAt(0).toString(16).toUpperCase().padStart(4, '0')} is not allowed in XML`);
  };
  const checkReferences = (from: number, to: number): void => {
    for (let k = text.indexOf('&', from); k >= 0 && k < to; k = text.indexOf('&', k + 1)) {
      REFERENCE.lastIndex = k;
      const m = REFERENCE.exec(text);
      if (!m) {
        const named = /^&[A-Za-z_][\w.-]*;/.exec(text.slice(k, k + 64));
        fail(k, named ? `malformed XML: ${named[0]} is not a defined entity (only &amp; &lt; &gt; &quot; &apos; and &#…; are)`
          : "malformed XML: '&' must start a reference such as &amp;");
      } else if (m[1] !== undefined || m[2] !== undefined) {
        const code = m[1] !== undefined ? Number(m[1]) : parseInt(m[2]!, 16);
        if (!allowedCode(code)) fail(k, `malformed XML: ${m[0]} refers to a character XML does not allow`);
      }
    }
  };
  // Text between tags: references, characters, and no ']]>' outside CDATA.
  const checkText = (from: number, to: number): void => {
    checkReferences(from, to);
    checkChars(from, to);
    const cd = text.indexOf(']]>', from);
    if (cd >= 0 && cd < to) fail(cd, "malformed XML: ']]>' is not allowed in text");
    if (stack.length === 0 && /\S/.test(text.slice(from, to))) {
      fail(from + text.slice(from, to).search(/\S/), rootSeen ? 'malformed XML: text after the root element' : 'malformed XML: text before the root element');
    }
  };
  // open elements: names, where their start tags are, and the prefixes they declare
  const stack: string[] = [];
  const openAt: number[] = [];
  const bound: Set<string>[] = [];
  let rootSeen = false;
  let i = 0;
  for (;;) {
    const j = text.indexOf('<', i);
    checkText(i, j < 0 ? n : j);
    if (j < 0) break;
    if (text.startsWith('<!--', j)) {
      const e = text.indexOf('-->', j + 4);
      if (e < 0) fail(j, 'malformed XML: a comment is never closed (-->)');
      const dd = text.indexOf('--', j + 4);
      if (dd >= 0 && dd < e) fail(dd, "malformed XML: '--' is not allowed inside a comment");
      checkChars(j, e);
      i = e + 3;
    } else if (text.startsWith('<![CDATA[', j)) {
      const e = text.indexOf(']]>', j + 9);
      if (e < 0) fail(j, 'malformed XML: a CDATA section is never closed (]]>)');
      if (stack.length === 0) fail(j, 'malformed XML: a CDATA section outside the root element');
      checkChars(j, e);
      i = e + 3;
    } else if (text.startsWith('<?', j)) {
      const e = text.indexOf('?>', j + 2);
      if (e < 0) fail(j, 'malformed XML: a processing instruction is never closed (?>)');
      i = e + 2;
    } else if (text.startsWith('<!', j)) {
      // DOCTYPE: quoted strings and an internal subset [ … ] may hold '>'
      if (rootSeen || stack.length > 0) fail(j, 'malformed XML: a declaration inside or after the root element');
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
      const name = text.slice(j + 2, e).trim();
      const open = stack.pop();
      const at = openAt.pop();
      bound.pop();
      if (open === undefined) fail(j, `malformed XML: </${name}> closes nothing`);
      if (open !== name) fail(j, `malformed XML: </${name}> does not close <${open}> (opened at ${where(at!)})`);
      i = e + 1;
    } else if (isNameStart(text.charCodeAt(j + 1))) {
      if (rootSeen && stack.length === 0) fail(j, 'malformed XML: a second root element');
      let k = j + 1;
      while (k < n && !/[\s/>]/.test(text[k]!)) k++;
      const name = text.slice(j + 1, k);
      if (stack.length + 1 > maxDepth) fail(j, `elements are nested deeper than ${maxDepth} levels (the limit maxDepth)`);
      if (offsets.length >= maxElements) fail(j, `the document has more than ${maxElements.toLocaleString('en-US')} elements (the limit maxElements)`);
      offsets.push(j);
      names.push(name);
      const seen = new Set<string>();
      const prefixes = new Set<string>();
      const attrsAt: number[] = [];
      while (k < n && text[k] !== '>') {
        const c = text[k]!;
        if (c === '"' || c === "'") {
          const e = text.indexOf(c, k + 1);
          if (e < 0) fail(k, 'malformed XML: an attribute value is never closed');
          const lt = text.indexOf('<', k + 1);
          if (lt >= 0 && lt < e) fail(lt, "malformed XML: '<' is not allowed in an attribute value (write &lt;)");
          checkReferences(k + 1, e);
          checkChars(k + 1, e);
          k = e + 1;
          continue;
        }
        if (c === '<') fail(k, 'malformed XML: a start tag is never closed (>)');
        if (isNameStart(text.charCodeAt(k))) {
          let e = k;
          while (e < n && !/[\s=/>]/.test(text[e]!)) e++;
          const attr = text.slice(k, e);
          if (seen.has(attr)) fail(k, `malformed XML: attribute '${attr}' is repeated`);
          seen.add(attr);
          attrsAt.push(k);
          if (attr.startsWith('xmlns:')) prefixes.add(attr.slice(6));
          k = e;
          continue;
        }
        k++;
      }
      if (k >= n) fail(j, 'malformed XML: a start tag is never closed (>)');
      // prefixes must be declared here or on an ancestor (xml: is always bound)
      const known = (p: string): boolean => p === 'xml' || p === 'xmlns' || prefixes.has(p) || bound.some((b) => b.has(p));
      const colon = name.indexOf(':');
      if (colon > 0 && !known(name.slice(0, colon))) fail(j, `malformed XML: the prefix '${name.slice(0, colon)}' of <${name}> has no namespace`);
      let a2 = 0;
      for (const attr of seen) {
        const c2 = attr.indexOf(':');
        if (c2 > 0 && !known(attr.slice(0, c2))) fail(attrsAt[a2]!, `malformed XML: the prefix '${attr.slice(0, c2)}' of attribute '${attr}' has no namespace`);
        a2++;
      }
      rootSeen = true;
      if (text.charCodeAt(k - 1) !== 47) { // not '/>': the element stays open
        stack.push(name);
        openAt.push(j);
        bound.push(prefixes);
      }
      i = k + 1;
    } else {
      fail(j, "malformed XML: '<' must start a tag (write &lt;)");
    }
  }
  if (stack.length > 0) fail(openAt[openAt.length - 1]!, `malformed XML: <${stack[stack.length - 1]}> is never closed`);
  if (!rootSeen) fail(0, 'malformed XML: there is no root element');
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
