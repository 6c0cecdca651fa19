/**
 * The ClassicVRML encoding of X3D (ISO/IEC 19776-2) and VRML97 (ISO/IEC
 * 14772-1): text → the element tree the XML front ends give, so that one
 * reader (parse.ts) builds the scene graph whatever the encoding.
 *
 * A tokenizer (5.2 of 19776-2: `#` comments, commas as white space, strings
 * with \" and \\) and a recursive-descent parser of its grammar (Annex A):
 * header, PROFILE, COMPONENT, UNIT, META, nodes with DEF and USE, PROTO,
 * EXTERNPROTO, IS, ROUTE, IMPORT, EXPORT and Script's interface
 * declarations. Field values are read by the field's type (the node table,
 * or a prototype's interface) and written as the XML encoding writes them;
 * node-valued fields become child elements with their containerField.
 * A field the parser does not know the type of is read by the shape of its
 * value, so an unknown node is skipped whole and reported by the reader.
 *
 * VRML97 differs from X3D in a few names and defaults, which X3D's node
 * clauses note (ISO/IEC 19775-1): Collision's collide is X3D's
 * enabled, Switch's choice and LOD's level its children, and a NavigationInfo's type
 * defaults to "WALK" "ANY" (14772-1 6.29) where X3D's is "EXAMINE" "ANY".
 */

import { quoteString } from './fields.js';
import { fieldSpec } from './nodes.js';
import { scanNumbers } from './numbers.js';
import { LineIndex } from './positions.js';
import { X3DParseError, type XmlElement } from './xml.js';
import { count } from '../limits.js';

export interface VrmlLimits { maxDepth: number; maxElements: number; maxValues: number }

type El = { name: string; attributes: [string, string][]; children: XmlElement[]; line: number; column: number };

const ID = 1, NUM = 2, STR = 3, PUNCT = 4, EOF = 0;

/** Values per tuple of the numeric field types. */
const TUPLE: Record<string, number> = {
  SFInt32: 1, SFFloat: 1, SFDouble: 1, SFTime: 1, SFVec2f: 2, SFVec2d: 2, SFVec3f: 3, SFVec3d: 3, SFVec4f: 4, SFVec4d: 4,
  SFColor: 3, SFColorRGBA: 4, SFRotation: 4, SFMatrix3f: 9, SFMatrix3d: 9, SFMatrix4f: 16, SFMatrix4d: 16,
};
const ACCESS: Record<string, string> = {
  inputOnly: 'inputOnly', outputOnly: 'outputOnly', initializeOnly: 'initializeOnly', inputOutput: 'inputOutput',
  eventIn: 'inputOnly', eventOut: 'outputOnly', field: 'initializeOnly', exposedField: 'inputOutput',
};
const FIELD_TYPES = new Set([
  'SFBool', 'SFString', 'SFNode', 'SFImage', 'MFBool', 'MFString', 'MFNode', 'MFImage', ...Object.keys(TUPLE), ...Object.keys(TUPLE).map((t) => `M${t.slice(1)}`),
]);

/** A PROTO's or EXTERNPROTO's interface: field name → type. */
type Interface = Map<string, string>;

/** Parses ClassicVRML or VRML97 text into an <X3D> element tree; throws X3DParseError with line and column. */
export function parseVrml(text: string, file: string | undefined, limits: VrmlLimits, warnings: VrmlWarning[] = []): XmlElement {
  return new VrmlParser(text, file, limits, warnings).document();
}

/** What the parser notes without stopping: a file without its header line, read by its name. */
export interface VrmlWarning { message: string; line: number; column: number }

/** A file of these names may be read as VRML97 or ClassicVRML without its header line (a part a model Inlines often has none). */
const HEADERLESS = /\.(wrl|wrz|x3dv|x3dvz)(\.gz)?$/i;

/** True when a document without a header is ClassicVRML or VRML97 by its file name (and does not look like XML or JSON). */
export function vrmlByName(text: string, file: string | undefined): boolean {
  if (!file || !HEADERLESS.test(file.replace(/[?#].*$/, ''))) return false;
  const first = /\S/.exec(text.slice(0, 4096))?.[0];
  return first !== '<' && first !== '{';
}

class VrmlParser {
  private at = 0;
  /** The current token: kind, start and end offsets. */
  private kind = EOF;
  private start = 0;
  private end = 0;
  private readonly lines: LineIndex;
  private elements = 0;
  private depth = 0;
  private vrml97 = false;
  // block comments, opened by # and slash-star and closed by star-slash and #, exist from ClassicVRML 3.3 on (not in VRML97 or X3D 3.0–3.2)
  private blockComments = false;
  /** DEF name → node type, per prototype body (USE in ClassicVRML does not name its type). */
  private defs: Map<string, string>[] = [new Map()];
  private protos: Map<string, Interface>[] = [new Map()];

  constructor(private readonly text: string, private readonly file: string | undefined, private readonly limits: VrmlLimits,
    private readonly warnings: VrmlWarning[]) {
    this.lines = new LineIndex(text);
  }

  // ── Tokens ──────────────────────────────────────────────────────────────

  private position(offset: number): [number, number] {
    return this.lines.at(offset);
  }

  private fail(reason: string, offset = this.start, limit?: 'maxDepth' | 'maxElements' | 'maxValues'): never {
    const [line, column] = this.position(offset);
    throw new X3DParseError(reason, line, column, this.file, limit);
  }

  private next(): void {
    const t = this.text, n = t.length;
    let i = this.at;
    for (;;) {
      while (i < n) {
        const c = t.charCodeAt(i);
        if (c <= 32 || c === 44 || c === 0xfeff) i++; // white space, commas
        else break;
      }
      if (i < n && t.charCodeAt(i) === 35) {
        const end = this.commentEnd(i);
        if (end < 0) this.fail('a block comment (#/* …) is not closed (no */#)', i);
        i = end;
        continue;
      }
      break;
    }
    this.start = i;
    if (i >= n) { this.kind = EOF; this.end = this.at = n; return; }
    const c = t.charCodeAt(i);
    if (c === 123 || c === 125 || c === 91 || c === 93 || c === 46 && !isDigit(t.charCodeAt(i + 1))) {
      this.kind = PUNCT; this.end = this.at = i + 1; return;
    }
    if (c === 34) { // a string: up to the next unescaped quote
      let j = i + 1;
      while (j < n) {
        const d = t.charCodeAt(j);
        if (d === 92) j += 2;
        else if (d === 34) break;
        else j++;
      }
      if (j >= n) this.fail('a string is not closed (no ending ")');
      this.kind = STR; this.end = this.at = j + 1; return;
    }
    if (isDigit(c) || c === 43 || c === 45 || c === 46) {
      let j = i + 1;
      while (j < n && isNumberChar(t.charCodeAt(j))) j++;
      this.kind = NUM; this.end = this.at = j; return;
    }
    if (c === 39 || c === 92 || c < 32) this.fail(`unexpected character ${JSON.stringify(t[i])}`);
    let j = i + 1;
    while (j < n && isIdChar(t.charCodeAt(j))) j++;
    this.kind = ID; this.end = this.at = j;
  }

  // Where the comment at offset i (a '#') ends: at the end of its line, or for a block comment (# and
  // slash-star up to star-slash and #: ClassicVRML 3.3 and later, 19776-2 A.1.2) past its end; −1 when
  // a block comment is not closed.
  private commentEnd(i: number): number {
    const t = this.text, n = t.length;
    if (this.blockComments && t.charCodeAt(i + 1) === 47 && t.charCodeAt(i + 2) === 42) {
      const close = t.indexOf('*/#', i + 3);
      return close < 0 ? -1 : close + 3;
    }
    while (i < n && t.charCodeAt(i) !== 10 && t.charCodeAt(i) !== 13) i++;
    return i;
  }

  private ended(): boolean { return this.kind === EOF; }
  private get token(): string { return this.text.slice(this.start, this.end); }
  private is(kind: number, s?: string): boolean { return this.kind === kind && (s === undefined || this.token === s); }
  private describe(): string {
    return this.kind === EOF ? 'the end of the file' : `'${this.token.length > 40 ? `${this.token.slice(0, 40)}…` : this.token}'`;
  }
  private expect(s: string, what: string): void {
    if (!this.is(PUNCT, s)) this.fail(`expected '${s}' ${what}, found ${this.describe()}`);
    this.next();
  }
  private id(what: string): string {
    if (this.kind !== ID) this.fail(`expected ${what}, found ${this.describe()}`);
    const s = this.token;
    this.next();
    return s;
  }

  // ── Elements ────────────────────────────────────────────────────────────

  private element(name: string, offset: number): El {
    if (++this.elements > this.limits.maxElements) {
      this.fail(`the document has more than the limit of ${count(this.limits.maxElements)} nodes and statements (maxElements)`, offset, 'maxElements');
    }
    const [line, column] = this.position(offset);
    return { name, attributes: [], children: [], line, column };
  }

  // ── The document ────────────────────────────────────────────────────────

  document(): XmlElement {
    let header = /^#(X3D|VRML) V(\d+(?:\.\d+)?)[^\n\r]*/.exec(this.text.replace(/^\ufeff/, ''));
    if (!header) {
      if (!vrmlByName(this.text, this.file)) this.fail('a ClassicVRML file starts with "#X3D V3.3 utf8" (or "#VRML V2.0 utf8" for VRML97)', 0);
      const wrl = /\.wrl|\.wrz/i.test(this.file!);
      this.warnings.push({ line: 1, column: 1, message: `the file has no header line ("${wrl ? '#VRML V2.0 utf8' : '#X3D V3.3 utf8'}"); it is read as ${wrl ? 'VRML97' : 'ClassicVRML'} by its name` });
      header = wrl ? ['', 'VRML', '2.0'] as unknown as RegExpExecArray : ['', 'X3D', '3.3'] as unknown as RegExpExecArray;
    }
    this.vrml97 = header[1] === 'VRML';
    this.blockComments = !this.vrml97 && Number(header[2]) >= 3.3;
    if (this.vrml97 && !header[2]!.startsWith('2')) this.fail(`#VRML V${header[2]} is not VRML97 (V2.0); it is not read`, 0);
    const root = this.element('X3D', 0), head = this.element('head', 0), scene = this.element('Scene', 0);
    root.attributes.push(['version', this.vrml97 ? '2.0' : header[2]!]);
    this.next();
    if (this.is(ID, 'PROFILE')) {
      this.next();
      root.attributes.unshift(['profile', this.id('a profile name')]);
    }
    for (;;) {
      const offset = this.start;
      if (this.is(ID, 'COMPONENT')) {
        this.next();
        // COMPONENT name:level, the colon and level in the name's token or apart (name : level)
        const c = this.element('component', offset);
        let word = this.id('a component name'), level = '';
        if (word.includes(':')) [word, level] = [word.slice(0, word.indexOf(':')), word.slice(word.indexOf(':') + 1)];
        else if (this.is(ID) && this.token.startsWith(':')) { level = this.token.slice(1); this.next(); }
        if (level === '' && this.is(NUM)) level = this.number('the component level');
        c.attributes.push(['name', word], ['level', level]);
        head.children.push(c);
      } else if (this.is(ID, 'UNIT')) {
        this.next();
        const u = this.element('unit', offset);
        u.attributes.push(['category', this.id('a unit category')], ['name', this.id('a unit name')], ['conversionFactor', this.number('a conversion factor')]);
        head.children.push(u);
      } else if (this.is(ID, 'META')) {
        this.next();
        const m = this.element('meta', offset);
        m.attributes.push(['name', this.string('the META key')], ['content', this.string('the META value')]);
        head.children.push(m);
      } else break;
    }
    if (head.children.length > 0) root.children.push(head);
    root.children.push(scene);
    while (this.kind !== EOF) this.statement(scene.children);
    return root;
  }

  private string(what: string): string {
    if (this.kind !== STR) this.fail(`expected ${what} (a quoted string), found ${this.describe()}`);
    const s = unquoteString(this.token);
    this.next();
    return s;
  }

  private number(what: string): string {
    if (this.kind !== NUM) this.fail(`expected ${what} (a number), found ${this.describe()}`);
    const s = numberText(this.token);
    if (s === null) this.fail(`'${this.token}' is not a number`);
    this.next();
    return s;
  }

  /** A statement of a scene or prototype body: a node, PROTO, EXTERNPROTO, ROUTE, IMPORT or EXPORT. */
  private statement(into: XmlElement[]): void {
    const offset = this.start;
    if (this.is(ID, 'PROTO')) return void into.push(this.proto());
    if (this.is(ID, 'EXTERNPROTO')) return void into.push(this.externProto());
    if (this.is(ID, 'ROUTE')) return void into.push(this.route());
    if (this.is(ID, 'IMPORT')) {
      this.next();
      const e = this.element('IMPORT', offset), [inline, name] = this.dotted('an Inline\'s DEF name');
      e.attributes.push(['inlineDEF', inline], ['importedDEF', name]);
      if (this.is(ID, 'AS')) { this.next(); e.attributes.push(['AS', this.id('a name after AS')]); }
      return void into.push(e);
    }
    if (this.is(ID, 'EXPORT')) {
      this.next();
      const e = this.element('EXPORT', offset);
      e.attributes.push(['localDEF', this.id('a DEF name')]);
      if (this.is(ID, 'AS')) { this.next(); e.attributes.push(['AS', this.id('a name after AS')]); }
      return void into.push(e);
    }
    const node = this.node(null);
    if (node) into.push(node);
  }

  private dotted(what: string): [string, string] {
    const a = this.id(what);
    this.expect('.', `after '${a}'`);
    return [a, this.id('a field or exported name')];
  }

  private route(): El {
    const e = this.element('ROUTE', this.start);
    this.next();
    const [fromNode, fromField] = this.dotted('a node name after ROUTE');
    if (!this.is(ID, 'TO')) this.fail(`expected TO in the ROUTE, found ${this.describe()}`);
    this.next();
    const [toNode, toField] = this.dotted('a node name after TO');
    e.attributes.push(['fromNode', fromNode], ['fromField', fromField], ['toNode', toNode], ['toField', toField]);
    return e;
  }

  /** A node statement: DEF name Type { … }, USE name, or Type { … }; null for NULL. */
  private node(container: string | null): El | null {
    const offset = this.start;
    if (this.is(ID, 'NULL')) { this.next(); return null; }
    if (this.is(ID, 'USE')) {
      this.next();
      const name = this.id('a DEF name after USE');
      const type = this.lookupDef(name);
      const e = this.element(type ?? 'Group', offset);
      if (type !== undefined && this.protoOf(type)) { e.name = 'ProtoInstance'; e.attributes.push(['name', type]); }
      e.attributes.push(['USE', name]);
      if (container) e.attributes.push(['containerField', container]);
      return e;
    }
    let def: string | undefined;
    if (this.is(ID, 'DEF')) {
      this.next();
      def = this.id('a name after DEF');
    }
    if (this.kind !== ID) this.fail(`expected a node type${def ? ` after DEF ${def}` : ''}, found ${this.describe()}`);
    const type = this.token, typeAt = this.start;
    if (type === 'PROTO' || type === 'EXTERNPROTO' || type === 'ROUTE') this.fail(`${type} cannot stand here: a node is expected`);
    this.next();
    if (def !== undefined) this.defs[this.defs.length - 1]!.set(def, type);
    if (++this.depth > this.limits.maxDepth) this.fail(`nodes are nested deeper than the limit of ${count(this.limits.maxDepth)} (maxDepth)`, typeAt, 'maxDepth');
    const proto = this.protoOf(type);
    const e = this.element(proto ? 'ProtoInstance' : type, def !== undefined ? offset : typeAt);
    if (proto) e.attributes.push(['name', type]);
    if (def !== undefined) e.attributes.push(['DEF', def]);
    if (container) e.attributes.push(['containerField', container]);
    this.expect('{', `after the node type '${type}'`);
    const is: El[] = [];
    while (!this.is(PUNCT, '}')) {
      if (this.ended()) this.fail(`the node '${type}' is not closed (no '}')`, typeAt);
      if (this.is(ID, 'ROUTE')) { e.children.push(this.route()); continue; }
      if (this.is(ID, 'PROTO')) { e.children.push(this.proto()); continue; }
      if (this.is(ID, 'EXTERNPROTO')) { e.children.push(this.externProto()); continue; }
      const fieldAt = this.start;
      const word = this.id(`a field name of '${type}'`);
      if (ACCESS[word] !== undefined && this.kind === ID && FIELD_TYPES.has(this.token)) {
        // Script's (and shader nodes') own fields: accessType type name [value | IS name]
        e.children.push(this.declaration(word, fieldAt, true, is));
        continue;
      }
      if (this.is(ID, 'IS')) {
        this.next();
        is.push(this.connect(word, this.id('a prototype field name after IS'), fieldAt));
        continue;
      }
      this.field(e, type, proto, word, fieldAt);
    }
    this.next();
    this.depth--;
    if (is.length > 0) {
      const isEl = this.element('IS', offset);
      isEl.children.push(...is);
      e.children.push(isEl);
    }
    if (this.vrml97 && type === 'NavigationInfo' && !e.attributes.some(([k]) => k === 'type')) e.attributes.push(['type', '"WALK" "ANY"']);
    return e;
  }

  private connect(nodeField: string, protoField: string, offset: number): El {
    const c = this.element('connect', offset);
    c.attributes.push(['nodeField', nodeField], ['protoField', protoField]);
    return c;
  }

  private lookupDef(name: string): string | undefined {
    return this.defs[this.defs.length - 1]!.get(name);
  }

  private protoOf(type: string): Interface | undefined {
    for (let i = this.protos.length - 1; i >= 0; i--) {
      const p = this.protos[i]!.get(type);
      if (p) return p;
    }
    return undefined;
  }

  /** One field of a node: its value read by its type, as an attribute or as child elements. */
  private field(e: El, type: string, proto: Interface | undefined, name: string, offset: number): void {
    let fieldName = name;
    if (this.vrml97) {
      if (type === 'Collision' && name === 'collide') fieldName = 'enabled';
      else if (type === 'Switch' && name === 'choice') fieldName = 'children';
      else if (type === 'LOD' && name === 'level') fieldName = 'children';
    }
    const fieldType = proto ? proto.get(name) : fieldSpec(type, fieldName)?.type;
    if (proto) {
      const fv = this.element('fieldValue', offset);
      fv.attributes.push(['name', name]);
      this.value(fieldType, fv, 'value', null, `field '${name}' of '${type}'`);
      e.children.push(fv);
      return;
    }
    this.value(fieldType, e, fieldName, fieldName, `field '${name}' of '${type}'`);
  }

  /**
   * A field value of `type` (undefined: not known, read by its shape): text
   * stored as attribute `attr` of `e`, or nodes appended to e's children
   * with containerField `container` (none for a fieldValue).
   */
  private value(type: string | undefined, e: El, attr: string, container: string | null, what: string): void {
    if (type === 'SFNode' || type === 'MFNode' || (type === undefined && this.startsNode())) {
      if (this.is(PUNCT, '[')) {
        const open = this.start;
        this.next();
        while (!this.is(PUNCT, ']')) {
          if (this.ended()) this.fail(`the list of ${what} is not closed (no ']')`, open);
          const n = this.node(container);
          if (n) e.children.push(n);
        }
        this.next();
      } else {
        const n = this.node(container);
        if (n) e.children.push(n);
      }
      return;
    }
    if (type === undefined && this.is(PUNCT, '[')) {
      // a list of an unknown type: its nodes, or its values as text
      const open = this.start;
      this.next();
      const parts: string[] = [];
      while (!this.is(PUNCT, ']')) {
        if (this.ended()) this.fail(`the list of ${what} is not closed (no ']')`, open);
        if (this.startsNode()) {
          const n = this.node(container);
          if (n) e.children.push(n);
        } else parts.push(this.scalar(what));
        this.limitValues(parts.length, what);
      }
      this.next();
      if (parts.length > 0 || e.children.length === 0) e.attributes.push([attr, parts.join(' ')]);
      return;
    }
    if (type === undefined) {
      // one value of an unknown type: a string, a boolean, or a run of numbers
      if (this.kind === STR) return void e.attributes.push([attr, this.string(what)]);
      if (this.kind === NUM) {
        const parts: string[] = [];
        while (this.kind === NUM) { parts.push(this.scalar(what)); this.limitValues(parts.length, what); }
        return void e.attributes.push([attr, parts.join(' ')]);
      }
      return void e.attributes.push([attr, this.scalar(what)]);
    }
    const many = type.startsWith('MF');
    const single = `S${type.slice(1)}`;
    const items: string[] = [];
    const one = (): void => {
      if (single === 'SFString') items.push(many ? quoteString(this.string(`a string of ${what}`)) : this.string(`the string of ${what}`));
      else if (single === 'SFBool') items.push(this.bool(what));
      else if (single === 'SFImage') {
        const w = this.int(what), h = this.int(what), k = this.int(what);
        items.push(String(w), String(h), String(k));
        for (let p = 0; p < w * h; p++) { items.push(this.number(`a pixel of ${what}`)); this.limitValues(items.length, what); }
      } else {
        const size = TUPLE[single] ?? 1;
        for (let k = 0; k < size; k++) items.push(this.number(`${size > 1 ? `value ${k + 1} of ${size} of ` : ''}${what}`));
      }
    };
    if (many && this.is(PUNCT, '[') && single !== 'SFString' && single !== 'SFBool' && single !== 'SFImage') {
      // a list of numbers as it lies in the text, when it is plainly one (numbers.ts)
      const run = scanNumbers(this.text, this.end, false);
      if (this.text.charCodeAt(run.end) === 93 && run.bad < 0 && run.count % (TUPLE[single] ?? 1) === 0) {
        this.limitValues(run.count, what);
        e.attributes.push([attr, this.text.slice(this.end, run.end)]);
        this.at = run.end + 1;
        this.next();
        return;
      }
    }
    if (many && this.is(PUNCT, '[')) {
      const open = this.start;
      this.next();
      while (!this.is(PUNCT, ']')) {
        if (this.ended()) this.fail(`the list of ${what} is not closed (no ']')`, open);
        one();
        this.limitValues(items.length, what);
      }
      this.next();
    } else one();
    e.attributes.push([attr, items.join(' ')]);
  }

  private limitValues(n: number, what: string): void {
    if (n > this.limits.maxValues) {
      this.fail(`${what} holds more than the limit of ${count(this.limits.maxValues)} values (maxValues)`, this.start, 'maxValues');
    }
  }

  private startsNode(): boolean {
    if (this.kind !== ID) return false;
    const t = this.token;
    if (t === 'DEF' || t === 'USE' || t === 'NULL') return true;
    if (t === 'TRUE' || t === 'FALSE') return false;
    // an identifier followed by '{' is a node type
    let i = this.end;
    const s = this.text;
    for (;;) {
      while (i < s.length && (s.charCodeAt(i) <= 32 || s.charCodeAt(i) === 44)) i++;
      if (s.charCodeAt(i) === 35) { i = this.commentEnd(i); if (i < 0) return false; continue; }
      break;
    }
    return s.charCodeAt(i) === 123;
  }

  /** One value of an unknown type, as XML writes it. */
  private scalar(what: string): string {
    if (this.kind === STR) return quoteString(this.string(what));
    if (this.kind === NUM) return this.number(what);
    if (this.is(ID, 'TRUE') || this.is(ID, 'FALSE')) return this.bool(what);
    this.fail(`expected a value of ${what}, found ${this.describe()}`);
  }

  private bool(what: string): string {
    if (this.kind === ID) {
      const t = this.token;
      if (t === 'TRUE' || t === 'true') { this.next(); return 'true'; }
      if (t === 'FALSE' || t === 'false') { this.next(); return 'false'; }
    }
    this.fail(`expected TRUE or FALSE for ${what}, found ${this.describe()}`);
  }

  private int(what: string): number {
    const s = this.number(what), v = Number(s);
    if (!Number.isInteger(v) || v < 0 || v > 1e8) this.fail(`'${s}' is not an image size in ${what}`);
    return v;
  }

  // ── Prototypes ──────────────────────────────────────────────────────────

  /** An interface declaration: accessType type name [value] (a PROTO's or a Script's), or IS name for a Script's. */
  private declaration(access: string, offset: number, withValue: boolean, is: El[] | null): El {
    const type = this.id('a field type');
    if (!FIELD_TYPES.has(type)) this.fail(`'${type}' is not a field type`);
    const name = this.id('a field name');
    const f = this.element('field', offset);
    f.attributes.push(['name', name], ['type', type], ['accessType', ACCESS[access]!]);
    const takesValue = withValue && (ACCESS[access] === 'initializeOnly' || ACCESS[access] === 'inputOutput');
    if (is && this.is(ID, 'IS')) {
      this.next();
      is.push(this.connect(name, this.id('a prototype field name after IS'), offset));
    } else if (takesValue) {
      this.value(type, f, 'value', null, `field '${name}'`);
    }
    return f;
  }

  /** A prototype's interface, [ accessType type name value? … ]: its field elements into `into`, and name → type. */
  private interfaceOf(what: string, withValues: boolean, into: XmlElement[]): Interface {
    const fields: Interface = new Map();
    this.expect('[', `after ${what}`);
    while (!this.is(PUNCT, ']')) {
      const at = this.start;
      const access = this.id(`a field declaration of ${what}`);
      if (ACCESS[access] === undefined) this.fail(`expected an access type (inputOutput, initializeOnly, inputOnly, outputOnly) in ${what}, found '${access}'`, at);
      const f = this.declaration(access, at, withValues, null);
      fields.set(f.attributes[0]![1], f.attributes[1]![1]);
      into.push(f);
    }
    this.next();
    return fields;
  }

  private proto(): El {
    const offset = this.start;
    this.next();
    const name = this.id('a prototype name after PROTO');
    const decl = this.element('ProtoDeclare', offset), iface = this.element('ProtoInterface', offset), body = this.element('ProtoBody', offset);
    decl.attributes.push(['name', name]);
    const fields = this.interfaceOf(`PROTO ${name}`, true, iface.children);
    // the body has its own DEF names and prototypes; the prototype is known inside itself only after its body (no recursion)
    if (++this.depth > this.limits.maxDepth) this.fail(`prototypes are nested deeper than the limit of ${count(this.limits.maxDepth)} (maxDepth)`, offset, 'maxDepth');
    this.defs.push(new Map());
    this.protos.push(new Map());
    this.expect('{', `to open the body of PROTO ${name}`);
    while (!this.is(PUNCT, '}')) {
      if (this.ended()) this.fail(`the body of PROTO ${name} is not closed (no '}')`, offset);
      this.statement(body.children);
    }
    this.next();
    this.depth--;
    this.defs.pop();
    this.protos.pop();
    this.protos[this.protos.length - 1]!.set(name, fields);
    decl.children.push(iface, body);
    return decl;
  }

  private externProto(): El {
    const offset = this.start;
    this.next();
    const name = this.id('a prototype name after EXTERNPROTO');
    const decl = this.element('ExternProtoDeclare', offset);
    decl.attributes.push(['name', name]);
    const fields = this.interfaceOf(`EXTERNPROTO ${name}`, false, decl.children);
    const urls: string[] = [];
    if (this.is(PUNCT, '[')) {
      this.next();
      while (!this.is(PUNCT, ']')) urls.push(quoteString(this.string(`a url of EXTERNPROTO ${name}`)));
      this.next();
    } else urls.push(quoteString(this.string(`the url of EXTERNPROTO ${name}`)));
    decl.attributes.push(['url', urls.join(' ')]);
    this.protos[this.protos.length - 1]!.set(name, fields);
    return decl;
  }
}

const isDigit = (c: number): boolean => c >= 48 && c <= 57;
const isNumberChar = (c: number): boolean => isDigit(c) || c === 46 || c === 43 || c === 45 || c === 101 || c === 69
  || c === 120 || c === 88 || (c >= 97 && c <= 102) || (c >= 65 && c <= 70);
/** 19776-2 5.3: identifiers are any characters but these (and digits, + and - may not start one). */
const isIdChar = (c: number): boolean => c > 32 && c !== 34 && c !== 35 && c !== 39 && c !== 44 && c !== 46
  && c !== 91 && c !== 92 && c !== 93 && c !== 123 && c !== 125;

/** A number token as XML writes it: hexadecimal integers (0xFF, in SFInt32 and SFImage) made decimal; null when it is none. */
function numberText(t: string): string | null {
  if (/^[+-]?0[xX][0-9a-fA-F]+$/.test(t)) {
    const neg = t.startsWith('-');
    const v = parseInt(t.replace(/^[+-]/, ''), 16);
    return String(neg ? -v : v);
  }
  return /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t) ? t : null;
}

/** The text of a quoted ClassicVRML string: \" and \\ unescaped. */
function unquoteString(token: string): string {
  const body = token.slice(1, -1);
  return body.includes('\\') ? body.replace(/\\(.)/gs, '$1') : body;
}
