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

import { separatesValues } from './fields.js';

import type { LimitName } from '../options.js';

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
  /** The limit the text went past, when that is the error (maxDepth, maxElements, maxValues, maxPolygons). */
  readonly limit: LimitName | undefined;
  constructor(reason: string, line: number, column: number, file?: string, limit?: LimitName) {
    super(`${file ?? '<input>'}:${line}:${column}: ${reason}`);
    this.name = 'X3DParseError';
    this.reason = reason;
    this.line = line;
    this.column = column;
    this.file = file;
    this.limit = limit;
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

/** NameStartChar (XML 1.0 fifth edition, [4]); a surrogate stands for the characters past U+FFFF, which all are. */
const isNameStart = (c: number): boolean =>
  (c >= 97 && c <= 122) || (c >= 65 && c <= 90) || c === 95 || c === 58
  || (c >= 0xc0 && (c <= 0xd6 || (c >= 0xd8 && c <= 0xf6) || (c >= 0xf8 && c <= 0x2ff) || (c >= 0x370 && c <= 0x37d)
    || (c >= 0x37f && c <= 0x1fff) || c === 0x200c || c === 0x200d || (c >= 0x2070 && c <= 0x218f) || (c >= 0x2c00 && c <= 0x2fef)
    || (c >= 0x3001 && c <= 0xd7ff) || (c >= 0xd800 && c <= 0xdb7f) || (c >= 0xdc00 && c <= 0xdfff)
    || (c >= 0xf900 && c <= 0xfdcf) || (c >= 0xfdf0 && c <= 0xfffd)));
/** NameChar ([4a]). */
const isNameChar = (c: number): boolean =>
  isNameStart(c) || (c >= 48 && c <= 57) || c === 45 || c === 46 || c === 0xb7 || (c >= 0x300 && c <= 0x36f) || c === 0x203f || c === 0x2040;
/** XML white space (S, XML 1.0 §2.3). */
const isSpace = (c: number): boolean => c === 32 || c === 9 || c === 10 || c === 13;
/** Ends a tag or attribute name: white space, '/', '>' or '='. */
const endsName = (c: number): boolean => c <= 32 ? isSpace(c) : c === 47 || c === 62 || c === 61;
const REFERENCE = /&(?:#([0-9]+)|#x([0-9a-fA-F]+)|amp|lt|gt|quot|apos);/y;
// Characters XML 1.0 (§2.2) does not allow anywhere, even as references, and a surrogate of no pair.
const FORBIDDEN = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\uFFFE\uFFFF]|[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/g;
const allowedCode = (c: number): boolean =>
  c === 0x9 || c === 0xa || c === 0xd || (c >= 0x20 && c <= 0xd7ff) || (c >= 0xe000 && c <= 0xfffd) || (c >= 0x10000 && c <= 0x10ffff);

/** Limits the scan enforces (parse.ts passes the resolved ones). */
export interface ScanLimits {
  maxDepth: number;
  maxElements: number;
  /** Most values (runs between commas and white space) in one attribute. */
  maxValues: number;
}

/** What the scan found: every start tag's offset and name, in document order. */
export interface StartTags {
  offsets: number[];
  names: string[];
  /**
   * The DOCTYPE, comments, processing instructions and CDATA sections, as
   * [start, end) pairs: markup that holds no element or attribute, which
   * fast-xml-parser need not see (it misreads a quote in a processing
   * instruction, for one) — see blankMarkup.
   */
  blanks: number[];
}

/**
 * The text with the scan's blanks replaced by spaces (line ends kept):
 * what fast-xml-parser reads, the same elements and attributes at the same
 * places, and none of the markup it could misread.
 */
export function blankMarkup(text: string, blanks: readonly number[]): string {
  if (blanks.length === 0) return text;
  const parts: string[] = [];
  let at = 0;
  for (let i = 0; i < blanks.length; i += 2) {
    const a = blanks[i]!, b = blanks[i + 1]!;
    parts.push(text.slice(at, a), text.slice(a, b).replace(/[^\n]/g, ' '));
    at = b;
  }
  parts.push(text.slice(at));
  return parts.join('');
}

/** Characters the scan's searches passed over, for the test that the scan stays linear. */
export interface ScanWork {
  searched: number;
}

/** Where attribute names' hashes start: at random, so no file can be made of names that all share a slot. */
const HASH_SEED = (Math.random() * 0x100000000) | 0;

const ENTITY_REFUSED = 'entity declarations are not supported: X3D files do not need them, and expanding them can be abused';
const SUBSET_REFUSED = "a DOCTYPE with an internal subset is not supported (X3D files do not need one): only white space may stand between its brackets";
const DECLARATIONS: readonly (readonly [string, string])[] = [
  ['<!ENTITY', ENTITY_REFUSED],
  ['<!ATTLIST', 'attribute-list declarations (<!ATTLIST>) are not supported: X3D files do not need them, and their defaults would give elements attributes the file does not show'],
  ['<!ELEMENT', 'element declarations (<!ELEMENT>) are not supported: X3D files do not need them'],
  ['<!NOTATION', 'notation declarations (<!NOTATION>) are not supported: X3D files do not need them'],
];
/** XMLDecl (XML 1.0 [23]–[32], [80]): version, then an optional encoding and standalone, in that order. */
const XML_DECLARATION = /^<\?xml[ \t\r\n]+version[ \t\r\n]*=[ \t\r\n]*(["'])1\.[0-9]+\1(?:[ \t\r\n]+encoding[ \t\r\n]*=[ \t\r\n]*(["'])[A-Za-z][A-Za-z0-9._-]*\2)?(?:[ \t\r\n]+standalone[ \t\r\n]*=[ \t\r\n]*(["'])(?:yes|no)\3)?[ \t\r\n]*\?>$/;
/**
 * Names fast-xml-parser refuses or renames (they name properties of every
 * JavaScript object): refused here too, so both front ends read the same
 * tree. No X3D node or field is named so.
 */
const OBJECT_PROPERTIES = new Set(['__proto__', 'constructor', 'prototype', 'hasOwnProperty', 'toString', 'valueOf',
  '__defineGetter__', '__defineSetter__', '__lookupGetter__', '__lookupSetter__']);
/** PubidChar (XML 1.0 [13]), less the quote that closes the literal. */
const PUBID = /^[\x20\x0d\x0a a-zA-Z0-9\-'()+,./:=?;!*#@$_%]*$/;

/**
 * One pass over the text before either XML front end sees it: records every
 * start tag (offset and name, in document order), and rejects — with line
 * and column — what the two front ends would otherwise treat differently or
 * what no X3D file needs: nesting deeper than `maxDepth` (an error, not a
 * stack overflow), more than `maxElements` elements (or four times as many
 * attributes), an attribute of more than `maxValues` values (counted here,
 * before a front end copies it), end tags that do not match, anything after
 * the root element, unclosed comments, CDATA, tags and attribute values,
 * repeated attributes, a raw '<' or a stray '&' in a value, characters XML
 * forbids, names XML or its namespaces do not allow, and a DOCTYPE with
 * an internal subset. No X3D file needs one, and what it declares would
 * change what the file means — entities, which expand, and attribute
 * defaults — in the DOM and not in fast-xml-parser; parsers even disagree
 * about where a subset ends (jsdom's takes a quote in a processing
 * instruction there for the start of a string). So only white space may
 * stand between its brackets; the subset is still read by XML's grammar
 * for comments, processing instructions and declarations, to name the
 * first declaration it holds. Both front ends then report every such
 * error at the same place.
 *
 * Linear in the text: every search for the next '&', ']]>', '<' or
 * forbidden character remembers what it found, so no stretch of text is
 * searched twice (`work` counts what the searches pass over).
 */
export function scanXml(text: string, limits: ScanLimits, file?: string, work?: ScanWork): StartTags {
  const { maxDepth, maxElements, maxValues } = limits;
  const offsets: number[] = [];
  const names: string[] = [];
  const blanks: number[] = [];
  const n = text.length;
  const maxAttributes = 4 * maxElements;
  let attributes = 0;
  let lines: LineIndex | null = null;
  const fail = (at: number, reason: string, limit?: LimitName): never => {
    lines ??= new LineIndex(text);
    throw new X3DParseError(reason, lines.line(at), lines.column(at), file, limit);
  };
  const where = (at: number): string => {
    lines ??= new LineIndex(text);
    return `line ${lines.line(at)}, column ${lines.column(at)}`;
  };
  // The next place of each needle at or after the last search's start; the
  // scan only ever searches forward, so a place found stays right until passed.
  let ampAt = -1, cdataEndAt = -1, ltAt = -1, forbiddenAt = -1;
  const search = (needle: string, from: number): number => {
    const at = text.indexOf(needle, from);
    if (work) work.searched += (at < 0 ? n : at) - from;
    return at < 0 ? n : at;
  };
  const nextAmp = (from: number): number => (ampAt >= from ? ampAt : (ampAt = search('&', from)));
  const nextCdataEnd = (from: number): number => (cdataEndAt >= from ? cdataEndAt : (cdataEndAt = search(']]>', from)));
  const nextLt = (from: number): number => (ltAt >= from ? ltAt : (ltAt = search('<', from)));
  const nextForbidden = (from: number): number => {
    if (forbiddenAt >= from) return forbiddenAt;
    FORBIDDEN.lastIndex = from;
    const m = FORBIDDEN.exec(text);
    forbiddenAt = m ? m.index : n;
    if (work) work.searched += forbiddenAt - from;
    return forbiddenAt;
  };
  const checkChars = (from: number, to: number): void => {
    const at = nextForbidden(from);
    if (at < to) fail(at, `malformed XML: character U+${text.charCodeAt(at).toString(16).toUpperCase().padStart(4, '0')} is not allowed in XML`);
  };
  const checkReferences = (from: number, to: number): void => {
    for (let k = nextAmp(from); k < to; k = nextAmp(k + 1)) {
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
    const cd = nextCdataEnd(from);
    if (cd < to) fail(cd, "malformed XML: ']]>' is not allowed in text");
    if (stack.length === 0) {
      // outside the root only XML's white space may stand (not U+00A0, not a byte order mark)
      for (let k = from; k < to; k++) {
        if (!isSpace(text.charCodeAt(k))) fail(k, rootSeen ? 'malformed XML: text after the root element' : 'malformed XML: text before the root element');
      }
    }
  };
  const skipSpace = (k: number): number => {
    while (k < n && isSpace(text.charCodeAt(k))) k++;
    return k;
  };
  /** How many values the text from..to holds (only counted when it is long enough to hold too many). */
  const tooManyValues = (from: number, to: number): number => {
    if (to - from < 2 * maxValues - 1) return 0;
    let count = 0, inside = false;
    for (let i = from; i < to; i++) {
      const sep = separatesValues(text.charCodeAt(i));
      if (!sep && !inside) count++;
      inside = !sep;
    }
    return count > maxValues ? count : 0;
  };
  // A processing instruction <?target …?> from j to the '?>' at e: its target a name, and
  // 'xml' (any case) only as the declaration at the very start of the file.
  const checkPi = (j: number, e: number): void => {
    let k = j + 2;
    if (!isNameStart(text.charCodeAt(k))) fail(k, 'malformed XML: a processing instruction needs a target name');
    while (k < e && isNameChar(text.charCodeAt(k)) && text.charCodeAt(k) !== 58) k++;
    // Namespaces in XML (§6): no colon in a target
    if (k < e && !isSpace(text.charCodeAt(k))) fail(k, `malformed XML: '${text[k]}' is not allowed in a processing instruction's target`);
    if (text.slice(j + 2, k).toLowerCase() === 'xml') {
      if (j !== 0) fail(j, 'malformed XML: the XML declaration (<?xml …?>) must come first in the file');
      if (!XML_DECLARATION.test(text.slice(0, e + 2))) {
        fail(j, 'malformed XML: the XML declaration is not <?xml version="1.x" encoding="…" standalone="yes|no"?> (its version first, each part once, in that order)');
      }
    }
    checkChars(j, e);
  };
  // A qualified name (Namespaces in XML, [7]): at most one colon, with a name on either side.
  const checkQName = (name: string, at: number, what: string): void => {
    if (OBJECT_PROPERTIES.has(name)) fail(at, `'${name}' cannot be an ${what} name here: it names a property of every JavaScript object`);
    const c = name.indexOf(':');
    if (c >= 0 && (c === 0 || c === name.length - 1 || name.indexOf(':', c + 1) >= 0 || !isNameStart(name.charCodeAt(c + 1)))) {
      fail(at, `malformed XML: '${name}' is not a ${what} name a namespace can have (prefix:name)`);
    }
  };
  // A comment, and a processing instruction, starting at j; each returns the offset after it.
  const comment = (j: number): number => {
    const e = text.indexOf('-->', j + 4);
    if (e < 0) fail(j, 'malformed XML: a comment is never closed (-->)');
    const dd = text.indexOf('--', j + 4);
    if (dd < e) fail(dd, "malformed XML: '--' is not allowed inside a comment");
    checkChars(j, e);
    return e + 3;
  };
  const instruction = (j: number): number => {
    const e = text.indexOf('?>', j + 2);
    if (e < 0) fail(j, 'malformed XML: a processing instruction is never closed (?>)');
    checkPi(j, e);
    return e + 2;
  };
  // A quoted literal of the DOCTYPE starting at k; returns the offset after it.
  const literal = (k: number, pubid: boolean): number => {
    const q = text[k];
    if (q !== '"' && q !== "'") fail(k, 'malformed XML: the DOCTYPE expects a quoted literal here');
    const e = text.indexOf(q!, k + 1);
    if (e < 0) fail(k, 'malformed XML: a quoted string in the DOCTYPE is never closed');
    if (pubid && !PUBID.test(text.slice(k + 1, e))) fail(k, 'malformed XML: a public identifier holds a character it may not');
    // XML allows them in a system literal, but Chromium's parser does not, and no DTD's address needs them
    if (!pubid && /[<>&;]/.test(text.slice(k + 1, e))) fail(k, "malformed XML: a system literal holds one of < > & ;");
    checkChars(k + 1, e);
    return e + 1;
  };
  // The DOCTYPE (XML 1.0 [28]): its name, external identifier and internal
  // subset, which may hold comments, processing instructions and white space.
  let doctypeSeen = false;
  const doctype = (j: number): number => {
    if (!text.startsWith('<!DOCTYPE', j)) fail(j, "malformed XML: '<!' must start a comment, a CDATA section or the DOCTYPE");
    if (doctypeSeen) fail(j, 'malformed XML: a second DOCTYPE');
    doctypeSeen = true;
    let k = j + 9;
    if (!isSpace(text.charCodeAt(k))) fail(k, 'malformed XML: the DOCTYPE needs white space and the root element\'s name');
    k = skipSpace(k);
    if (!isNameStart(text.charCodeAt(k))) fail(k, 'malformed XML: the DOCTYPE needs the root element\'s name');
    while (k < n && isNameChar(text.charCodeAt(k))) k++;
    let s = skipSpace(k);
    if (s > k && (text.startsWith('SYSTEM', s) || text.startsWith('PUBLIC', s))) {
      const pub = text.startsWith('PUBLIC', s);
      k = s + 6;
      if (!isSpace(text.charCodeAt(k))) fail(k, 'malformed XML: white space must follow SYSTEM or PUBLIC');
      k = skipSpace(k);
      if (pub) {
        k = literal(k, true);
        if (!isSpace(text.charCodeAt(k))) fail(k, 'malformed XML: a PUBLIC identifier needs a system literal after white space');
        k = skipSpace(k);
      }
      k = literal(k, false);
      s = skipSpace(k);
    }
    k = s;
    if (text[k] === '[') {
      let held = -1; // the first comment or processing instruction in the subset
      for (k++; ;) {
        k = skipSpace(k);
        if (k >= n) fail(j, "malformed XML: the DOCTYPE's internal subset is never closed (])");
        if (text[k] === ']') {
          if (held >= 0) fail(held, SUBSET_REFUSED);
          k++;
          break;
        }
        if (held < 0 && (text.startsWith('<!--', k) || text.startsWith('<?', k))) held = k;
        if (text.startsWith('<!--', k)) { k = comment(k); continue; }
        if (text.startsWith('<?', k)) { k = instruction(k); continue; }
        for (const [start, why] of DECLARATIONS) if (text.startsWith(start, k)) fail(k, why);
        if (text[k] === '%') fail(k, 'parameter-entity references (%name;) are not supported: they would bring in declarations from elsewhere');
        fail(k, "malformed XML: the DOCTYPE's internal subset may hold only declarations, comments and processing instructions");
      }
      k = skipSpace(k);
    }
    if (text[k] !== '>') fail(k, k >= n ? 'malformed XML: a declaration is never closed (>)' : "malformed XML: the DOCTYPE should end here (>)");
    return k + 1;
  };
  // The current element's attribute names, by their place in the text, and an
  // open-addressing table of them for finding one repeated (a Set of strings
  // cost seconds on an element of millions of attributes).
  const attrStarts: number[] = [], attrEnds: number[] = [];
  let slots = new Int32Array(32), slotStamps = new Uint32Array(32), elementStamp = 0;
  const sameName = (a: number, b: number): boolean => {
    const la = attrEnds[a]! - attrStarts[a]!;
    if (la !== attrEnds[b]! - attrStarts[b]!) return false;
    for (let i = 0; i < la; i++) if (text.charCodeAt(attrStarts[a]! + i) !== text.charCodeAt(attrStarts[b]! + i)) return false;
    return true;
  };
  const hashes: number[] = [];
  const place = (a: number, hash: number): boolean => {
    const mask = slots.length - 1;
    // MurmurHash3's finalizer: every bit of the name's hash reaches the slot
    hash = Math.imul(hash ^ (hash >>> 16), 0x85ebca6b);
    hash = Math.imul(hash ^ (hash >>> 13), 0xc2b2ae35);
    let i = (hash ^ (hash >>> 16)) & mask;
    while (slotStamps[i] === elementStamp) {
      if (sameName(slots[i]!, a)) return false;
      i = (i + 1) & mask;
    }
    slotStamps[i] = elementStamp;
    slots[i] = a;
    return true;
  };
  /** Notes attribute name text[k, e) of the current element; false when it has been given already. */
  const addAttribute = (k: number, e: number, hash: number): boolean => {
    const a = attrStarts.length;
    attrStarts.push(k);
    attrEnds.push(e);
    hashes[a] = hash;
    if (2 * (a + 1) > slots.length) {
      slots = new Int32Array(slots.length * 2);
      slotStamps = new Uint32Array(slots.length);
      for (let b = 0; b < a; b++) place(b, hashes[b]!);
    }
    return place(a, hash);
  };
  // open elements: names, where their start tags are, and the namespaces they declare
  const stack: string[] = [];
  const openAt: number[] = [];
  const declared: [string, string][][] = [];
  // Namespaces in scope: each prefix's names, innermost last (xml is always bound, Namespaces in XML §3).
  const XML_NAMESPACE = 'http://www.w3.org/XML/1998/namespace', XMLNS_NAMESPACE = 'http://www.w3.org/2000/xmlns/';
  const scope = new Map<string, string[]>([['xml', [XML_NAMESPACE]]]);
  const namespaceOf = (prefix: string): string | undefined => {
    const names = scope.get(prefix);
    return names && names.length > 0 ? names[names.length - 1] : undefined;
  };
  const bind = (d: readonly [string, string][]): void => {
    for (const [prefix, uri] of d) {
      let names = scope.get(prefix);
      if (!names) scope.set(prefix, (names = []));
      names.push(uri);
    }
  };
  const unbind = (d: readonly [string, string][]): void => { for (const [prefix] of d) scope.get(prefix)!.pop(); };
  const expanded = new Map<string, string>();
  /** A declaration xmlns="…" or xmlns:p="…", checked by Namespaces in XML §3: what it binds. */
  const namespaceDeclaration = (attr: string, uri: string, at: number): [string, string] => {
    const prefix = attr === 'xmlns' ? '' : attr.slice(6), what = prefix === '' ? 'the default namespace' : `the prefix '${prefix}'`;
    if (prefix !== '' && uri === '') fail(at, `malformed XML: ${what} cannot be bound to an empty namespace name`);
    if (/[\s\u00a0]/.test(uri)) fail(at, `malformed XML: the namespace name of ${what} is a URI, which holds no white space`);
    if (prefix === 'xmlns' || uri === XMLNS_NAMESPACE || (prefix === 'xml') !== (uri === XML_NAMESPACE)) {
      fail(at, `malformed XML: ${what} and the namespace '${uri}' are reserved to each other or to XML itself`);
    }
    return [prefix, uri];
  };
  let rootSeen = false;
  let i = 0;
  for (;;) {
    const j = nextLt(i);
    checkText(i, j);
    if (j >= n) break;
    if (text.startsWith('<!--', j)) {
      i = comment(j);
      blanks.push(j, i);
    } else if (text.startsWith('<![CDATA[', j)) {
      const e = text.indexOf(']]>', j + 9);
      if (e < 0) fail(j, 'malformed XML: a CDATA section is never closed (]]>)');
      if (stack.length === 0) fail(j, 'malformed XML: a CDATA section outside the root element');
      checkChars(j, e);
      i = e + 3;
      blanks.push(j, i);
    } else if (text.startsWith('<?', j)) {
      i = instruction(j);
      blanks.push(j, i); // the XML declaration too: fast-xml-parser needs nothing from it
    } else if (text.startsWith('<!', j)) {
      if (rootSeen || stack.length > 0) fail(j, 'malformed XML: a declaration inside or after the root element');
      i = doctype(j);
      blanks.push(j, i);
    } else if (text.charCodeAt(j + 1) === 47) { // '</'
      // '</' Name S? '>' (XML 1.0 [42])
      let e = j + 2;
      while (e < n && isNameChar(text.charCodeAt(e))) e++;
      const name = text.slice(j + 2, e);
      e = skipSpace(e);
      if (e >= n) fail(j, 'malformed XML: an end tag is never closed (>)');
      if (text.charCodeAt(e) !== 62 || name === '') fail(j, `malformed XML: an end tag holds its element's name and nothing else (</${stack[stack.length - 1] ?? 'name'}>)`);
      const open = stack.pop();
      const at = openAt.pop();
      if (open === undefined) fail(j, `malformed XML: </${name}> closes nothing`);
      if (open !== name) fail(j, `malformed XML: </${name}> does not close <${open}> (opened at ${where(at!)})`);
      unbind(declared.pop()!);
      i = e + 1;
    } else if (isNameStart(text.charCodeAt(j + 1))) {
      if (rootSeen && stack.length === 0) fail(j, 'malformed XML: a second root element');
      let k = j + 1;
      while (k < n && !endsName(text.charCodeAt(k))) {
        if (!isNameChar(text.charCodeAt(k))) fail(k, `malformed XML: '${text[k]}' is not allowed in an element name`);
        k++;
      }
      const name = text.slice(j + 1, k);
      checkQName(name, j, 'element');
      if (stack.length + 1 > maxDepth) fail(j, `elements are nested deeper than ${maxDepth} levels (the limit maxDepth)`, 'maxDepth');
      if (offsets.length >= maxElements) fail(j, `the document has more than ${maxElements.toLocaleString('en-US')} elements (the limit maxElements)`, 'maxElements');
      offsets.push(j);
      names.push(name);
      const declares: [string, string][] = []; // the namespaces this tag declares: prefix ('' the default) and name
      attrStarts.length = attrEnds.length = 0;
      if (++elementStamp === 0xffffffff) { slotStamps.fill(0); elementStamp = 1; }
      for (;;) {
        const s = k;
        k = skipSpace(k);
        if (k >= n) fail(j, 'malformed XML: a start tag is never closed (>)');
        const c = text.charCodeAt(k);
        if (c === 62 || (c === 47 && text.charCodeAt(k + 1) === 62)) break; // '>' or '/>'
        if (c === 60) fail(j, 'malformed XML: a start tag is never closed (>)');
        if (!isNameStart(c)) fail(k, `malformed XML: '${text[k]}' is not allowed in a start tag`);
        if (s === k) fail(k, 'malformed XML: attributes must be separated by white space');
        let e = k, hash = HASH_SEED;
        while (e < n && !endsName(text.charCodeAt(e))) {
          const ch = text.charCodeAt(e);
          if (!isNameChar(ch)) fail(e, `malformed XML: '${text[e]}' is not allowed in an attribute name`);
          hash = Math.imul(hash ^ ch, 0x01000193);
          e++;
        }
        const attr = text.slice(k, e);
        checkQName(attr, k, 'attribute');
        if (++attributes > maxAttributes) {
          fail(k, `the document has more than ${maxAttributes.toLocaleString('en-US')} attributes (4 for each element the limit maxElements allows)`, 'maxElements');
        }
        if (!addAttribute(k, e, hash)) fail(k, `malformed XML: attribute '${attr}' is repeated`);
        const at = k;
        k = skipSpace(e);
        if (text[k] !== '=') fail(at, `malformed XML: attribute '${attr}' has no value (write ${attr}="…")`);
        k = skipSpace(k + 1);
        const q = text[k];
        if (q !== '"' && q !== "'") fail(k >= n ? j : k, k >= n ? 'malformed XML: a start tag is never closed (>)' : `malformed XML: the value of attribute '${attr}' must be quoted`);
        const end = text.indexOf(q!, k + 1);
        if (end < 0) fail(k, 'malformed XML: an attribute value is never closed');
        const lt = nextLt(k + 1);
        if (lt < end) fail(lt, "malformed XML: '<' is not allowed in an attribute value (write &lt;)");
        checkReferences(k + 1, end);
        checkChars(k + 1, end);
        if (attr === 'xmlns' || attr.startsWith('xmlns:')) declares.push(namespaceDeclaration(attr, text.slice(k + 1, end), at));
        const values = tooManyValues(k + 1, end);
        if (values > 0) {
          fail(at, `attribute '${attr}' of <${name}> holds ${values.toLocaleString('en-US')} values, more than the limit of `
            + `${maxValues.toLocaleString('en-US')} (maxValues)`, 'maxValues');
        }
        k = end + 1;
      }
      const selfClosing = text.charCodeAt(k) === 47;
      if (selfClosing) k++;
      // prefixes must be declared here or on an ancestor (xml: is always bound)
      bind(declares);
      const colon = name.indexOf(':');
      if (colon > 0) {
        const prefix = name.slice(0, colon);
        if (prefix === 'xmlns') fail(j, `malformed XML: <${name}>: the prefix xmlns is for namespace declarations, not elements`);
        if (namespaceOf(prefix) === undefined) fail(j, `malformed XML: the prefix '${prefix}' of <${name}> has no namespace`);
      }
      expanded.clear();
      for (let a = 0; a < attrStarts.length; a++) {
        const attr = text.slice(attrStarts[a]!, attrEnds[a]!), c2 = attr.indexOf(':');
        if (c2 <= 0 || attr.startsWith('xmlns:')) continue;
        const prefix = attr.slice(0, c2), uri = namespaceOf(prefix);
        if (uri === undefined) fail(attrStarts[a]!, `malformed XML: the prefix '${prefix}' of attribute '${attr}' has no namespace`);
        // Namespaces in XML (§6.3): no two attributes of a tag with the same namespace and local name
        const key = `${uri}\u0000${attr.slice(c2 + 1)}`, other = expanded.get(key);
        if (other !== undefined) fail(attrStarts[a]!, `malformed XML: attributes '${other}' and '${attr}' are the same attribute (their prefixes name one namespace)`);
        expanded.set(key, attr);
      }
      rootSeen = true;
      if (selfClosing) {
        unbind(declares);
      } else { // the element stays open
        stack.push(name);
        openAt.push(j);
        declared.push(declares);
      }
      i = k + 1;
    } else {
      fail(j, "malformed XML: '<' must start a tag (write &lt;)");
    }
  }
  if (stack.length > 0) fail(openAt[openAt.length - 1]!, `malformed XML: <${stack[stack.length - 1]}> is never closed`);
  if (!rootSeen) fail(0, 'malformed XML: there is no root element');
  return { offsets, names, blanks };
}

/** Offsets and names of all start tags, in document order. */
export function scanStartTags(text: string): StartTags {
  return scanXml(text, { maxDepth: Infinity, maxElements: Infinity, maxValues: Infinity });
}

/** Gives each element of the tree its start-tag position (pre-order walk). */
export function assignPositions(
  root: XmlElement, text: string, tags: StartTags = scanStartTags(text),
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
