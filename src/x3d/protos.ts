/**
 * Prototypes (ISO/IEC 19775-1 4.4.4), expanded on the element tree before
 * the reader sees it, whichever encoding the tree came from: XML's
 * ProtoDeclare / ProtoInstance / ExternProtoDeclare / fieldValue / IS /
 * connect, and ClassicVRML's PROTO / EXTERNPROTO / IS, which vrml.ts writes
 * as the same elements.
 *
 * An instance becomes a copy of its prototype's body: every IS connection
 * takes the instance's value of the prototype field (its fieldValue, else
 * the field's default), DEF names inside the body are the instance's own
 * (renamed so that two instances never share one), and nested instances
 * and declarations are expanded in their turn. The first node of the body
 * is the instance, under the instance's DEF and containerField; the rest of
 * the body is not drawn (4.4.4.3). An EXTERNPROTO is read from the file its
 * url names, through `external` (the caller's reader of other files); one
 * that cannot be read leaves its instances out, with a warning.
 *
 * Expansion is counted against the document's limits: every element it
 * makes counts towards maxElements, and instances nested in instances
 * towards maxDepth, so a prototype that instantiates itself, or a small
 * file that doubles its nodes at every level, stops with an X3DParseError.
 */

import type { WarningCode } from './graph.js';
import { X3DParseError, type XmlElement } from './xml.js';
import { count } from '../limits.js';

type El = { name: string; attributes: [string, string][]; children: XmlElement[]; line: number; column: number };

interface Field { type: string; access: string; text: string | undefined; nodes: readonly XmlElement[] }
interface Decl {
  name: string;
  fields: Map<string, Field>;
  body: readonly XmlElement[];
  /** The prototypes declared where this one is (its body may use them). */
  scope: Scope;
  /** For an EXTERNPROTO not read (yet): its urls, and where it is declared. */
  external?: { urls: string[]; at: XmlElement; tried: boolean };
  /** Where the file it is declared in is, relative to the scene's file ('' for the scene's own): an EXTERNPROTO's relative urls start there. */
  dir: string;
}
type Scope = { parent: Scope | null; protos: Map<string, Decl> };

export interface ProtoContext {
  file: string | undefined;
  maxDepth: number;
  maxElements: number;
  /** Elements the document holds before expansion (counted from them). */
  elements: number;
  warn(code: WarningCode, el: XmlElement, node: string, message: string, field?: string): void;
  /**
   * The element tree of the file a url names (relative to the scene's
   * file), or null when it cannot be read; absent: EXTERNPROTOs are not read.
   */
  external?: (url: string) => XmlElement | null;
  /** Collects the urls (as written, without #name) of EXTERNPROTOs with instances whose files were not read. */
  unread?: string[];
}

const DECLARATIONS = new Set(['ProtoDeclare', 'ExternProtoDeclare']);

/** True when the tree holds a prototype declaration or instance anywhere (the common file has none: nothing to copy). */
export function hasPrototypes(el: XmlElement): boolean {
  if (DECLARATIONS.has(el.name) || el.name === 'ProtoInstance') return true;
  for (const c of el.children) if (hasPrototypes(c)) return true;
  return false;
}

/** The Scene's children with every prototype expanded (the input is not changed), and the elements the document holds then. */
export function expandPrototypes(scene: XmlElement, ctx: ProtoContext): { children: XmlElement[]; elements: number } {
  const x = new Expander(ctx);
  const children = x.list(scene.children, { parent: null, protos: new Map() }, 1, new Map());
  return { children, elements: x.count };
}

class Expander {
  private elements: number;
  get count(): number { return this.elements; }
  private instances = 0;
  /** Instances being expanded, one inside another. */
  private nesting = 0;
  constructor(private readonly ctx: ProtoContext) {
    this.elements = ctx.elements;
  }

  private fail(reason: string, el: XmlElement, limit: 'maxDepth' | 'maxElements'): never {
    throw new X3DParseError(reason, el.line, el.column, this.ctx.file, limit);
  }

  private made(el: XmlElement): void {
    if (++this.elements > this.ctx.maxElements) {
      this.fail(`prototype instances expand to more than the limit of ${count(this.ctx.maxElements)} elements (maxElements)`, el, 'maxElements');
    }
  }

  /** A list of sibling elements, expanded; declarations among them join `scope` in document order. */
  list(children: readonly XmlElement[], scope: Scope, depth: number, types: Map<string, string>): XmlElement[] {
    const out: XmlElement[] = [];
    if (depth > this.ctx.maxDepth && children.length > 0) {
      this.fail(`prototype instances make the scene nest deeper than the limit of ${count(this.ctx.maxDepth)} (maxDepth)`, children[0]!, 'maxDepth');
    }
    for (const c of children) {
      if (c.name === 'ProtoDeclare') this.declare(c, scope);
      else if (c.name === 'ExternProtoDeclare') this.declareExternal(c, scope);
      else if (c.name === 'ProtoInstance') {
        const n = this.instance(c, scope, depth, types);
        if (n) out.push(n);
      } else out.push(this.copy(c, scope, depth, types));
    }
    return out;
  }

  private copy(el: XmlElement, scope: Scope, depth: number, types: Map<string, string>): XmlElement {
    const def = attr(el, 'DEF');
    if (def !== undefined) types.set(def, el.name);
    if (el.children.length === 0) return el;
    const children = el.name === 'ProtoBody' || DECLARATIONS.has(el.name) ? el.children : this.list(el.children, scope, depth + 1, types);
    return children === el.children ? el : { ...el, children };
  }

  private find(scope: Scope, name: string): Decl | undefined {
    for (let s: Scope | null = scope; s; s = s.parent) {
      const d = s.protos.get(name);
      if (d) return d;
    }
    return undefined;
  }

  private interfaceOf(fieldEls: readonly XmlElement[], owner: string): Map<string, Field> {
    const fields = new Map<string, Field>();
    for (const f of fieldEls) {
      if (f.name !== 'field') continue;
      const name = attr(f, 'name');
      if (!name) {
        this.ctx.warn('bad-value', f, owner, `a <field> of prototype '${owner}' has no name; it is ignored`, 'name');
        continue;
      }
      fields.set(name, { type: attr(f, 'type') ?? '', access: attr(f, 'accessType') ?? 'inputOutput', text: attr(f, 'value'), nodes: f.children });
    }
    return fields;
  }

  private declare(el: XmlElement, scope: Scope, dir = ''): void {
    const name = attr(el, 'name');
    if (!name) return void this.ctx.warn('bad-value', el, 'ProtoDeclare', '<ProtoDeclare> has no name; it is ignored', 'name');
    const iface = el.children.find((c) => c.name === 'ProtoInterface');
    const body = el.children.find((c) => c.name === 'ProtoBody');
    if (!body) this.ctx.warn('bad-value', el, 'ProtoDeclare', `prototype '${name}' has no <ProtoBody>; its instances draw nothing`);
    if (scope.protos.has(name)) this.ctx.warn('duplicate-def', el, 'ProtoDeclare', `prototype '${name}' is declared twice; later instances use this one`);
    scope.protos.set(name, { name, fields: this.interfaceOf(iface?.children ?? [], name), body: body?.children ?? [], scope, dir });
  }

  private declareExternal(el: XmlElement, scope: Scope, dir = ''): void {
    const name = attr(el, 'name');
    if (!name) return void this.ctx.warn('bad-value', el, 'ExternProtoDeclare', '<ExternProtoDeclare> has no name; it is ignored', 'name');
    const urls = [...(attr(el, 'url') ?? '').matchAll(/"((?:[^"\\]|\\.)*)"/g)].map((m) => m[1]!.replace(/\\(.)/g, '$1'));
    if (urls.length === 0 && attr(el, 'url')) urls.push(attr(el, 'url')!);
    scope.protos.set(name, { name, fields: this.interfaceOf(el.children, name), body: [], scope, dir, external: { urls, at: el, tried: false } });
  }

  /** An EXTERNPROTO's declaration from its file, read once: the ProtoDeclare its url's #name (or its own name) names. */
  private resolve(d: Decl): void {
    const ext = d.external!;
    if (ext.tried) return;
    ext.tried = true;
    const read = this.ctx.external;
    const tried: string[] = [];
    for (const url of ext.urls) {
      const hash = url.indexOf('#'), path = within(d.dir, hash < 0 ? url : url.slice(0, hash)), wanted = hash < 0 ? d.name : url.slice(hash + 1);
      if (!read || path === '') { tried.push(url); continue; }
      const root = read(path);
      if (!root) { tried.push(url); continue; }
      // the file's prototypes, its own EXTERNPROTOs among them (whose urls are relative to it)
      const scope: Scope = { parent: null, protos: new Map() }, dir = path.slice(0, path.lastIndexOf('/') + 1);
      const scene = root.children.find((c) => c.name === 'Scene') ?? root;
      for (const c of scene.children) {
        if (c.name === 'ProtoDeclare') this.declare(c, scope, dir);
        else if (c.name === 'ExternProtoDeclare') this.declareExternal(c, scope, dir);
      }
      const found = scope.protos.get(wanted) ?? (hash < 0 ? [...scope.protos.values()][0] : undefined);
      if (!found) { tried.push(url); continue; }
      if (found.external) this.resolve(found);
      if (found.external) { tried.push(url); continue; }
      // the external declaration's defaults are the file's; the local interface names which fields there are
      d.body = found.body;
      d.scope = found.scope;
      d.dir = found.dir;
      for (const [k, f] of found.fields) {
        const local = d.fields.get(k);
        d.fields.set(k, local ? { ...local, text: f.text, nodes: f.nodes } : f);
      }
      delete d.external;
      return;
    }
    for (const url of ext.urls) {
      const path = within(d.dir, url.includes('#') ? url.slice(0, url.indexOf('#')) : url);
      if (path !== '' && !this.ctx.unread?.includes(path)) this.ctx.unread?.push(path);
    }
    this.ctx.warn('inline-failed', ext.at, 'ExternProtoDeclare', read
      ? `EXTERNPROTO '${d.name}': none of its urls could be read (${tried.join(', ') || 'none given'}); its instances are left out`
      : `EXTERNPROTO '${d.name}' is not read here (no reader of other files); its instances are left out`, 'url');
  }

  private instance(el: XmlElement, scope: Scope, depth: number, types: Map<string, string>): XmlElement | null {
    const name = attr(el, 'name') ?? '';
    const use = attr(el, 'USE');
    if (use !== undefined) {
      // a USE of an instance is a USE of the node it became
      const type = types.get(use);
      return { name: type ?? 'Group', attributes: el.attributes.filter(([k]) => k === 'USE' || k === 'containerField'), children: [], line: el.line, column: el.column };
    }
    const d = this.find(scope, name);
    if (!d) {
      this.ctx.warn('unknown-proto', el, 'ProtoInstance', `<ProtoInstance name='${name}'> names no prototype declared before it; it is skipped`, 'name');
      return null;
    }
    if (d.external) this.resolve(d);
    if (d.external) return null;
    if (this.nesting + 1 > this.ctx.maxDepth) {
      this.fail(`prototype instances are nested deeper than the limit of ${count(this.ctx.maxDepth)} (maxDepth): does '${name}' contain itself?`, el, 'maxDepth');
    }
    // the instance's field values: fieldValue children, else the declared defaults
    const values = new Map<string, { text: string | undefined; nodes: readonly XmlElement[] }>();
    for (const c of el.children) {
      if (c.name !== 'fieldValue') continue;
      const f = attr(c, 'name') ?? '';
      if (!d.fields.has(f)) {
        this.ctx.warn('unknown-field', c, name, `prototype '${name}' has no field '${f}'; the value is ignored`, f);
        continue;
      }
      values.set(f, { text: attr(c, 'value'), nodes: this.list(c.children, scope, depth, types) });
    }
    const first = d.body.find((c) => !DECLARATIONS.has(c.name) && c.name !== 'ROUTE' && c.name !== 'IMPORT' && c.name !== 'EXPORT');
    if (!first) {
      this.ctx.warn('bad-value', el, name, `prototype '${name}' has no node in its body; the instance draws nothing`);
      return null;
    }
    const k = ++this.instances;
    const renames = new Map<string, string>();
    collectDefs(d.body, renames, k);
    const instanceDef = attr(el, 'DEF');
    const firstDef = attr(first, 'DEF');
    if (instanceDef !== undefined && firstDef !== undefined) renames.set(firstDef, instanceDef);
    const bodyTypes = new Map<string, string>();
    const copy = (src: XmlElement): XmlElement => {
      // a prototype declared in the body is its own: its IS and DEF names are not this instance's
      if (DECLARATIONS.has(src.name)) return src;
      this.made(src);
      const attributes: [string, string][] = [];
      for (const [a, v] of src.attributes) attributes.push([a, (a === 'DEF' || a === 'USE' || a === 'fromNode' || a === 'toNode') && renames.has(v) ? renames.get(v)! : v]);
      const children: XmlElement[] = [];
      for (const c of src.children) {
        if (c.name === 'IS') continue;
        children.push(copy(c));
      }
      const out: El = { name: src.name, attributes, children, line: src.line, column: src.column };
      const is = src.children.find((c) => c.name === 'IS');
      if (is) this.connect(out, is, d, values, name);
      return out;
    };
    this.placed = new Map();
    this.instanceMark = `'${k}`;
    const body = d.body.map(copy);
    // nested declarations and instances of the body, in the prototype's own scope
    const inner: Scope = { parent: d.scope, protos: new Map() };
    this.nesting++;
    const expanded = this.list(body, inner, depth, bodyTypes);
    this.nesting--;
    const node = expanded[0];
    if (!node) return null;
    const attributes = node.attributes.filter(([a]) => a !== 'DEF' && a !== 'containerField');
    if (instanceDef !== undefined) {
      attributes.push(['DEF', instanceDef]);
      types.set(instanceDef, node.name);
    } else if (firstDef !== undefined) {
      attributes.push(['DEF', attr(node, 'DEF') ?? firstDef]);
    }
    const container = attr(el, 'containerField') ?? attr(node, 'containerField');
    if (container !== undefined) attributes.push(['containerField', container]);
    return { ...node, attributes, line: el.line, column: el.column };
  }

  /** Applies an element's IS connections: each nodeField takes the instance's value of its protoField. */
  private connect(out: El, is: XmlElement, d: Decl, values: Map<string, { text: string | undefined; nodes: readonly XmlElement[] }>, proto: string): void {
    for (const c of is.children) {
      if (c.name !== 'connect') continue;
      const nodeField = attr(c, 'nodeField') ?? '', protoField = attr(c, 'protoField') ?? '';
      const f = d.fields.get(protoField);
      if (!f) {
        this.ctx.warn('unknown-field', c, proto, `IS names '${protoField}', which prototype '${proto}' does not declare; the connection is ignored`, protoField);
        continue;
      }
      if (f.access === 'inputOnly' || f.access === 'outputOnly') continue; // events carry no initial value
      const given = values.get(protoField);
      const v = given ?? { text: f.text, nodes: f.nodes };
      const isNodes = f.type === 'SFNode' || f.type === 'MFNode';
      // a default value is the declaration's: each instance places its own copy, with DEF names of its own
      const own = given === undefined;
      if (out.name === 'ProtoInstance') {
        // a nested instance: its fieldValue
        out.children = out.children.filter((x) => !(x.name === 'fieldValue' && attr(x, 'name') === nodeField));
        const fv: El = { name: 'fieldValue', attributes: [['name', nodeField]], children: isNodes ? v.nodes.map((n) => this.reuse(n, null, own)) : [], line: c.line, column: c.column };
        if (!isNodes && v.text !== undefined) fv.attributes.push(['value', v.text]);
        out.children.push(fv);
      } else if (out.name === 'field') {
        // a Script's own field
        out.attributes = out.attributes.filter(([a]) => a !== 'value');
        if (!isNodes && v.text !== undefined) out.attributes.push(['value', v.text]);
        if (isNodes) out.children = v.nodes.map((n) => this.reuse(n, null, own));
      } else if (isNodes) {
        out.children = out.children.filter((x) => attr(x, 'containerField') !== nodeField);
        for (const n of v.nodes) out.children.push(this.reuse(n, nodeField, own));
      } else {
        out.attributes = out.attributes.filter(([a]) => a !== nodeField);
        if (v.text !== undefined) out.attributes.push([nodeField, v.text]);
      }
    }
  }

  /**
   * A node given as a field value, placed in the body of one instance
   * (`container`: the field it fills, null in a fieldValue). The first
   * place gets a copy — every element of it counted, as the reader reads
   * them all — and, for a `fresh` (default) value, DEF names of this
   * instance's own; a further place of the same value is a USE of it, the
   * copy then named if it had no DEF, so one value is one node.
   */
  private placed = new Map<XmlElement, El>();
  private instanceMark = '';
  private reuse(n: XmlElement, container: string | null, fresh: boolean): XmlElement {
    const withContainer = (attributes: [string, string][]): [string, string][] => (container === null ? attributes
      : [...attributes.filter(([a]) => a !== 'containerField'), ['containerField', container]]);
    const prior = this.placed.get(n);
    if (prior) {
      this.made(n);
      let def = attr(prior, 'DEF');
      if (def === undefined) prior.attributes.push(['DEF', def = `${n.name}_${this.instances}_${this.placed.size}`]);
      return { name: n.name, attributes: withContainer([['USE', def]]), children: [], line: n.line, column: n.column };
    }
    let renames: Map<string, string> | null = null;
    if (fresh) {
      renames = new Map();
      collectDefs([n], renames, 0);
      for (const [k] of renames) renames.set(k, `${k}${this.instanceMark}`);
    }
    const clone = (e: XmlElement, top: boolean): El => {
      this.made(e);
      const attributes = e.attributes.map(([a, v]): [string, string] => [a, renames && (a === 'DEF' || a === 'USE') && renames.has(v) ? renames.get(v)! : v]);
      return { name: e.name, attributes: top ? withContainer(attributes) : attributes, children: e.children.map((c) => clone(c, false)), line: e.line, column: e.column };
    };
    const copy = clone(n, true);
    if (attr(n, 'USE') === undefined) this.placed.set(n, copy);
    return copy;
  }
}

/** A url as seen from the scene's file: one relative to a file in `dir` starts there; an absolute one is itself. */
function within(dir: string, url: string): string {
  return dir === '' || url === '' || /^[a-z][\w+.-]*:|^\//i.test(url) ? url : dir + url;
}

/** Every DEF name in a prototype body, renamed for instance k (name'k), so instances keep their own. */
function collectDefs(els: readonly XmlElement[], renames: Map<string, string>, k: number): void {
  for (const e of els) {
    if (e.name === 'ProtoDeclare' || e.name === 'ExternProtoDeclare') continue; // a nested declaration's names are its own
    const def = attr(e, 'DEF');
    if (def !== undefined) renames.set(def, `${def}'${k}`);
    collectDefs(e.children, renames, k);
  }
}

function attr(el: XmlElement, name: string): string | undefined {
  for (const [k, v] of el.attributes) if (k === name) return v;
  return undefined;
}
