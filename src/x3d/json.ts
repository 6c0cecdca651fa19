/**
 * X3D's JSON encoding (ISO/IEC 19776-5): text → the element tree the XML
 * front ends give, so that one reader (parse.ts) builds the scene graph.
 *
 * The JSON is read by a parser of its own (RFC 8259), not JSON.parse, so
 * that every element keeps the line and column it starts at and the limits
 * hold while it is read. The encoding's rules: a node is an object of one
 * key, its type; inside it "@name" keys are fields (numbers, strings,
 * booleans, or arrays of them), "-name" keys hold nodes of containerField
 * name (one object, or an array), "#comment" and "#sourceCode" are not
 * fields, and other keys (head, Scene, meta, field, fieldValue, IS,
 * connect, ProtoInterface, ProtoBody …) are statements, an object or an
 * array of them. Field values are written as the XML encoding writes them:
 * an array of strings is an MFString of quoted strings.
 */

import { quoteString } from './fields.js';
import { scanNumbers } from './numbers.js';
import { LineIndex } from './positions.js';
import { X3DParseError, type XmlElement } from './xml.js';
import { count } from '../limits.js';

export interface JsonLimits { maxDepth: number; maxElements: number; maxValues: number }

type El = { name: string; attributes: [string, string][]; children: XmlElement[]; line: number; column: number };

/** Statements whose "-children" are their content, not a field named children. */
const HOLDERS = new Set(['Scene', 'ProtoBody', 'fieldValue', 'field']);

/** Parses X3D JSON text into an <X3D> element tree; throws X3DParseError with line and column. */
export function parseX3DJson(text: string, file: string | undefined, limits: JsonLimits): XmlElement {
  return new JsonReader(text, file, limits).document();
}

class JsonReader {
  private i = 0;
  private depth = 0;
  private elementDepth = 0;
  private elements = 0;
  private readonly lines: LineIndex;
  constructor(private readonly text: string, private readonly file: string | undefined, private readonly limits: JsonLimits) {
    this.lines = new LineIndex(text);
  }

  private fail(reason: string, at = this.i, limit?: 'maxDepth' | 'maxElements' | 'maxValues'): never {
    const [line, column] = this.lines.at(at);
    throw new X3DParseError(reason, line, column, this.file, limit);
  }

  private space(): void {
    const t = this.text;
    while (this.i < t.length) {
      const c = t.charCodeAt(this.i);
      if (c === 32 || c === 10 || c === 13 || c === 9) this.i++;
      else break;
    }
  }

  private peek(): number {
    this.space();
    return this.text.charCodeAt(this.i);
  }

  private expect(ch: string, what: string): void {
    if (this.peek() !== ch.charCodeAt(0)) this.fail(`expected '${ch}' ${what}, found ${this.found()}`);
    this.i++;
  }

  private found(): string {
    return this.i >= this.text.length ? 'the end of the file' : `'${this.text.slice(this.i, this.i + 12).split(/[\r\n]/)[0]}'`;
  }

  private element(name: string, at: number): El {
    if (++this.elements > this.limits.maxElements) {
      this.fail(`the document has more than the limit of ${count(this.limits.maxElements)} elements (maxElements)`, at, 'maxElements');
    }
    const [line, column] = this.lines.at(at);
    return { name, attributes: [], children: [], line, column };
  }

  /**
   * One more level of objects and arrays. A node takes three (its object,
   * its type's object, the array of a field's nodes), so they may nest four
   * times deeper than maxDepth; elements are held to maxDepth itself (body).
   */
  private enter(at: number): void {
    if (++this.depth > 4 * this.limits.maxDepth + 8) {
      this.fail(`objects and arrays are nested deeper than the limit of ${count(4 * this.limits.maxDepth + 8)} (4 × maxDepth + 8)`, at, 'maxDepth');
    }
  }

  document(): XmlElement {
    if (this.peek() !== 123) this.fail(`an X3D JSON document is an object ({ "X3D": … }), found ${this.found()}`);
    let root: XmlElement | null = null;
    this.object((key, at) => {
      if (key !== 'X3D') return this.skipValue();
      if (this.peek() !== 123) this.fail(`"X3D" holds an object, found ${this.found()}`);
      root = this.body('X3D', at);
    });
    this.space();
    if (this.i < this.text.length) this.fail(`text after the end of the document: ${this.found()}`);
    if (!root) this.fail('the document has no "X3D" object', 0);
    return root;
  }

  /** Reads an object, calling `entry` with each key (the value not yet read). */
  private object(entry: (key: string, at: number) => void): void {
    const open = this.i;
    this.expect('{', 'to open an object');
    this.enter(open);
    if (this.peek() === 125) { this.i++; this.depth--; return; }
    for (;;) {
      if (this.peek() !== 34) this.fail(`expected a key (a quoted string), found ${this.found()}`);
      const at = this.i, key = this.string();
      this.expect(':', `after the key "${key}"`);
      entry(key, at);
      const c = this.peek();
      if (c === 44) { this.i++; continue; }
      if (c === 125) { this.i++; break; }
      this.fail(`expected ',' or '}' in the object, found ${this.found()}`);
    }
    this.depth--;
  }

  /** The content of an element named `name` (an object of fields, node lists and statements). */
  private body(name: string, at: number): El {
    const e = this.element(name, at);
    if (++this.elementDepth > this.limits.maxDepth) this.fail(`elements are nested deeper than the limit of ${count(this.limits.maxDepth)} (maxDepth)`, at, 'maxDepth');
    this.object((key, keyAt) => {
      const c = key.charCodeAt(0);
      if (c === 64) { // '@': a field
        const text = this.fieldText(key.slice(1), keyAt);
        if (text !== null) e.attributes.push([key.slice(1), text]);
      } else if (c === 45) { // '-': nodes of a containerField
        this.nodes(e, key.slice(1), HOLDERS.has(name) && key === '-children' ? null : key.slice(1));
      } else if (c === 35 || c === 36 || (name === 'X3D' && key !== 'head' && key !== 'Scene' && this.peek() === 34)) {
        this.skipValue(); // #comment, #sourceCode, $id; the X3D object's "encoding" and "JSON schema" 
      } else {
        // a statement: one object, or an array of them
        const p = this.peek();
        if (p === 91) {
          this.array(() => {
            if (this.peek() !== 123) this.fail(`"${key}" holds objects, found ${this.found()}`);
            e.children.push(this.body(key, this.i));
          });
        } else if (p === 123) e.children.push(this.body(key, keyAt));
        else this.fail(`"${key}" holds an object or an array of objects, found ${this.found()}`);
      }
    });
    this.elementDepth--;
    return e;
  }

  /** Nodes: one node object ({ "Type": {…} }) or an array of them, appended to e's children. */
  private nodes(e: El, field: string, container: string | null): void {
    const one = (): void => {
      if (this.peek() !== 123) this.fail(`the field "-${field}" holds node objects, found ${this.found()}`);
      this.object((type, at) => {
        if (type.startsWith('#')) return this.skipValue(); // { "#comment": … } among nodes
        if (this.peek() !== 123) this.fail(`the node "${type}" is an object, found ${this.found()}`);
        const n = this.body(type, at);
        if (container !== null && !n.attributes.some(([k]) => k === 'containerField')) n.attributes.push(['containerField', container]);
        e.children.push(n);
      });
    };
    if (this.peek() === 91) this.array(one);
    else if (this.text.startsWith('null', this.i)) this.i += 4; // SFNode null: no node
    else one();
  }

  private array(item: () => void): void {
    const open = this.i;
    this.expect('[', 'to open an array');
    this.enter(open);
    if (this.peek() === 93) { this.i++; this.depth--; return; }
    for (;;) {
      item();
      const c = this.peek();
      if (c === 44) { this.i++; continue; }
      if (c === 93) { this.i++; break; }
      this.fail(`expected ',' or ']' in the array, found ${this.found()}`);
    }
    this.depth--;
  }

  /** A field's value as the XML encoding writes it; null for null. */
  private fieldText(name: string, at: number): string | null {
    const c = this.peek();
    if (c === 91) {
      // a list of numbers as it lies in the text, when it is plainly one (numbers.ts)
      const run = scanNumbers(this.text, this.i + 1, true);
      if (run.count > 0 && this.text.charCodeAt(run.end) === 93 && run.bad < 0) {
        if (run.count > this.limits.maxValues) this.fail(`field "${name}" holds more than the limit of ${count(this.limits.maxValues)} values (maxValues)`, at, 'maxValues');
        const text = this.text.slice(this.i + 1, run.end);
        this.i = run.end + 1;
        return text;
      }
      const parts: string[] = [];
      this.array(() => {
        const p = this.peek();
        if (p === 34) parts.push(quoteString(this.string()));
        else if (p === 91 || p === 123) this.fail(`field "${name}" holds values, not ${p === 91 ? 'arrays' : 'objects'}`);
        else parts.push(this.scalar(name));
        if (parts.length > this.limits.maxValues) this.fail(`field "${name}" holds more than the limit of ${count(this.limits.maxValues)} values (maxValues)`, at, 'maxValues');
      });
      return parts.join(' ');
    }
    if (c === 34) return this.string();
    if (c === 123) this.fail(`field "${name}" holds a value, not an object (nodes go in "-${name}")`);
    if (this.text.startsWith('null', this.i)) { this.i += 4; return null; }
    return this.scalar(name);
  }

  /** A number (its own text) or a boolean. */
  private scalar(name: string): string {
    const t = this.text;
    if (t.startsWith('true', this.i)) { this.i += 4; return 'true'; }
    if (t.startsWith('false', this.i)) { this.i += 5; return 'false'; }
    const m = /-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?/y;
    m.lastIndex = this.i;
    const r = m.exec(t);
    if (!r) this.fail(`expected a value of field "${name}", found ${this.found()}`);
    this.i += r[0].length;
    return r[0];
  }

  /** A JSON string at the cursor, unescaped. */
  private string(): string {
    const t = this.text, start = ++this.i;
    let out: string | null = null, from = start;
    for (;;) {
      if (this.i >= t.length) this.fail('a string is not closed (no ending ")', start - 1);
      const c = t.charCodeAt(this.i);
      if (c === 34) break;
      if (c < 32) this.fail('a control character inside a string (write it as \\n, \\t …)');
      if (c === 92) {
        out = (out ?? '') + t.slice(from, this.i);
        const e = t[this.i + 1];
        const simple: Record<string, string> = { '"': '"', '\\': '\\', '/': '/', b: '\b', f: '\f', n: '\n', r: '\r', t: '\t' };
        if (e !== undefined && simple[e] !== undefined) { out += simple[e]; this.i += 2; }
        else if (e === 'u' && /^[0-9a-fA-F]{4}$/.test(t.slice(this.i + 2, this.i + 6))) {
          out += String.fromCharCode(parseInt(t.slice(this.i + 2, this.i + 6), 16));
          this.i += 6;
        } else this.fail(`'\\${e ?? ''}' is not an escape of JSON`);
        from = this.i;
        continue;
      }
      this.i++;
    }
    const s = out === null ? t.slice(start, this.i) : out + t.slice(from, this.i);
    this.i++;
    return s;
  }

  private skipValue(): void {
    const c = this.peek();
    if (c === 123) this.object(() => this.skipValue());
    else if (c === 91) this.array(() => this.skipValue());
    else if (c === 34) this.string();
    else if (this.text.startsWith('null', this.i)) this.i += 4;
    else this.scalar('(skipped)');
  }
}

