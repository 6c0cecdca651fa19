/**
 * parseX3D: X3D text in any of its encodings → typed scene graph.
 *
 * Three stages: a front end gives a plain element tree — for XML,
 * DOMParser in browsers and fast-xml-parser elsewhere; vrml.ts for
 * ClassicVRML and VRML97; json.ts for X3D JSON — prototypes are expanded
 * on it (protos.ts), and the reader below checks every element and
 * attribute against the node table and builds typed nodes. Only text that
 * does not parse or a root that is not <X3D> is fatal (X3DParseError with
 * line and column). Everything else — unknown nodes, bad values, dangling
 * USE — becomes a warning and the rest of the scene survives.
 */

import { outOfRange, parseField, rangeText, separatesValues, tupleSize, type FieldValue } from './fields.js';
import type { ChildNode, ImportStatement, Route, WarningCode, X3DNode, X3DScene, X3DWarning } from './graph.js';
import { resolveRoutes, type RouteStatement } from './routes.js';
import {
  NODE_SPECS, OTHER_X3D_NODES, STATEMENTS, fieldNameIgnoringCase, fieldSpec, internalFields, nodeNameIgnoringCase,
  type NodeKind, type NodeSpec,
} from './nodes.js';
import { parseXmlWithDom } from './xml-dom.js';
import { parseXmlWithoutDom } from './xml-fxp.js';
import { X3DParseError, assignPositions, blankMarkup, scanXml, type XmlElement } from './xml.js';
import { LimitError, count } from '../limits.js';
import { limitOf, type ParseOptions } from '../options.js';
import { declaredPolygons, isMeshGeometry } from './indices.js';
import { encodingOfText, formatOfText, type Encoding } from './sniff.js';
import { BASE_UNITS, inBaseUnits, type Units } from './units.js';
import { parseVrml, vrmlByName, type VrmlWarning } from './vrml.js';
import { parseX3DJson } from './json.js';
import { expandPrototypes, hasPrototypes } from './protos.js';

export { X3DParseError };

export type { ParseOptions };

/** Warnings kept per file; past them one more says how many were left out. */
export const MAX_WARNINGS = 1000;

/** Attributes every X3D element may carry that are not fields. */
const NON_FIELDS = new Set(['DEF', 'USE', 'containerField', 'class', 'id', 'style']);

function cloneDefault(v: FieldValue | null): unknown {
  return Array.isArray(v) ? v.slice() : v;
}

class Reader {
  readonly warnings: X3DWarning[] = [];
  /** Warnings past MAX_WARNINGS, counted and not kept (a file of a million bad attributes costs no million objects). */
  dropped = 0;
  constructor(private readonly maxValues: number, private readonly maxPolygons: number, private readonly file: string | undefined) {}
  private readonly defs = new Map<string, X3DNode>();
  private readonly open = new Set<X3DNode>();
  private readonly unsupported = new Map<string, X3DWarning>();

  warn(code: WarningCode, el: XmlElement, node: string, message: string, field?: string): void {
    if (this.full()) return;
    const w: X3DWarning = field === undefined
      ? { code, message, node, line: el.line, column: el.column }
      : { code, message, node, field, line: el.line, column: el.column };
    this.warnings.push(w);
  }

  /** True (and the warning counted) when MAX_WARNINGS are kept already. */
  full(): boolean {
    if (this.warnings.length < MAX_WARNINGS) return false;
    this.dropped++;
    return true;
  }

  /** A <unit> (UNIT statement): length and angle convert the file's values; mass and force have no field here. */
  unit(el: XmlElement): void {
    const category = attr(el, 'category') ?? '', factor = Number(attr(el, 'conversionFactor'));
    if (!(factor > 0) || !Number.isFinite(factor)) {
      this.warn('bad-value', el, 'unit', `the unit '${attr(el, 'name') ?? ''}' has no positive conversionFactor; it is ignored`, 'conversionFactor');
      return;
    }
    if (category === 'length' || category === 'angle') this.units = { ...this.units, [category]: factor };
    else if (category !== 'mass' && category !== 'force') {
      this.warn('bad-value', el, 'unit', `'${category}' is not a unit category (angle, force, length, mass); it is ignored`, 'category');
    }
  }

  /** One warning per unsupported node type, with a running count. */
  private noteUnsupported(el: XmlElement, what: 'X3D node' | 'statement' | 'element'): void {
    const prior = this.unsupported.get(el.name);
    if (prior) {
      prior.count = (prior.count ?? 1) + 1;
      return;
    }
    if (this.full()) return;
    const code: WarningCode = what === 'element' ? 'unknown-node' : 'unsupported-node';
    const message = what === 'element'
      ? `<${el.name}> is not an X3D node; it is skipped`
      : el.name === 'Script'
        ? '<Script> is not run: a script is code from the file, which x3d-svg does not execute; the rest of the scene still animates'
        : `<${el.name}> (${what}) is not supported yet; it is skipped`;
    const w: X3DWarning = { code, message, node: el.name, line: el.line, column: el.column, count: 1 };
    this.unsupported.set(el.name, w);
    this.warnings.push(w);
  }

  /** One warning per field of a node type that is read but not drawn, with a running count. */
  private noteUnsupportedField(el: XmlElement, node: string, field: string): void {
    const key = `${node} ${field}`, prior = this.unsupported.get(key);
    if (prior) {
      prior.count = (prior.count ?? 1) + 1;
      return;
    }
    if (this.full()) return;
    const w: X3DWarning = {
      code: 'unsupported-field', message: `field '${field}' of <${node}> is read but not drawn yet`, node, field,
      line: el.line, column: el.column, count: 1,
    };
    this.unsupported.set(key, w);
    this.warnings.push(w);
  }

  /** ROUTE statements as met, found once the whole file is read (x3d/routes.ts). */
  readonly routeStatements: RouteStatement[] = [];
  /** DEF names of nodes skipped (a type not drawn yet), so a ROUTE naming one says why it is ignored. */
  private readonly skippedDefs = new Map<string, string>();

  /** The file's ROUTEs with their ends found; a warning for each left out. */
  routes(): Route[] {
    const { routes, problems } = resolveRoutes(this.routeStatements, this.defs);
    for (const [s, message] of problems) {
      const skipped = this.skippedDefs.get(this.defs.has(s.fromNode) ? s.toNode : s.fromNode);
      const text = skipped && !(this.defs.has(s.fromNode) && this.defs.has(s.toNode))
        ? `ROUTE ${s.fromNode}.${s.fromField} TO ${s.toNode}.${s.toField}: <${skipped}> ${skipped === 'Script' ? 'is not run' : 'is not supported yet'}; the route is ignored` : message;
      this.warn('bad-route', { name: 'ROUTE', line: s.line, column: s.column, attributes: [], children: [] }, 'ROUTE', text);
    }
    return routes;
  }

  private route(el: XmlElement): void {
    // X3D written into an HTML page comes with its attribute names in lower case
    const at = (name: string): string => attr(el, name) ?? el.attributes.find(([k]) => k.toLowerCase() === name.toLowerCase())?.[1] ?? '';
    this.routeStatements.push({
      fromNode: at('fromNode'), fromField: at('fromField'), toNode: at('toNode'), toField: at('toField'), line: el.line, column: el.column,
    });
  }

  /** Reports every element of a skipped subtree so no node type is dropped silently. */
  private skip(el: XmlElement): void {
    const def = attr(el, 'DEF');
    if (def !== undefined && !this.skippedDefs.has(def)) this.skippedDefs.set(def, el.name);
    const known = NODE_SPECS.has(el.name);
    if (!known) {
      this.noteUnsupported(el, OTHER_X3D_NODES.has(el.name) ? 'X3D node' : STATEMENTS.has(el.name) ? 'statement' : 'element');
    }
    for (const c of el.children) this.skip(c);
  }

  /** The file's units of length and angle (UNIT statements), which its field values are converted from. */
  units: Units = BASE_UNITS;

  /** EXPORT statements (AS name → node) and IMPORT statements of the file (4.4.6). */
  readonly exports = new Map<string, X3DNode>();
  readonly imports: ImportStatement[] = [];

  /** <IMPORT> or <EXPORT>, which stand only in the Scene; false for any other element. */
  private statement(c: XmlElement, inScene: boolean): boolean {
    if (c.name !== 'IMPORT' && c.name !== 'EXPORT') return false;
    if (!inScene) {
      this.warn('misplaced-node', c, c.name, `<${c.name}> stands only in the <Scene>; it is ignored`);
      return true;
    }
    if (c.name === 'EXPORT') {
      const local = attr(c, 'localDEF') ?? '', as = attr(c, 'AS') || local;
      const node = this.defs.get(local);
      if (!node) this.warn('unknown-import', c, 'EXPORT', `<EXPORT localDEF='${local}'> names no DEF in this file; nothing is exported`, 'localDEF');
      else this.exports.set(as, node);
      return true;
    }
    const inline = attr(c, 'inlineDEF') ?? '', name = attr(c, 'importedDEF') ?? '', as = attr(c, 'AS') || name;
    const target = this.defs.get(inline);
    if (!target || target.nodeType !== 'Inline') {
      this.warn('unknown-import', c, 'IMPORT', `<IMPORT inlineDEF='${inline}'> names no Inline of this file; nothing is imported`, 'inlineDEF');
    } else {
      this.imports.push({ inline, name, as, line: c.line, column: c.column, node: null });
    }
    return true;
  }

  readChildren(el: XmlElement, target: X3DNode | null, parentName: string, into: ChildNode[] | null): void {
    for (const c of el.children) {
      if (this.statement(c, target === null)) continue;
      if (c.name === 'ROUTE') {
        this.route(c);
        continue;
      }
      const child = this.readNode(c);
      if (!child) continue;
      const spec = NODE_SPECS.get(child.nodeType)!;
      const container = attr(c, 'containerField') ?? spec.containerField;
      if (target === null) {
        // The Scene: it takes child nodes only.
        if (spec.kind === 'child' && into) into.push(child as ChildNode);
        else this.warn('misplaced-node', c, child.nodeType, `<${child.nodeType}> cannot be a root node of the Scene; it is skipped`);
        continue;
      }
      const fs = fieldSpec(parentName, container);
      if (!fs || (fs.type !== 'SFNode' && fs.type !== 'MFNode') || !accepts(fs.accepts, spec.kind)) {
        this.warn('misplaced-node', c, child.nodeType,
          `<${child.nodeType}> cannot go in field '${container}' of <${parentName}>; it is skipped`, container);
        continue;
      }
      const holder = target as unknown as Record<string, unknown>;
      if (fs.type === 'MFNode') {
        (holder[container] as X3DNode[]).push(child);
      } else if (holder[container] !== null) {
        this.warn('misplaced-node', c, child.nodeType,
          `<${parentName}> already has a ${container}; this <${child.nodeType}> is skipped`, container);
      } else {
        holder[container] = child;
      }
    }
  }

  readNode(el: XmlElement): X3DNode | null {
    let type = el.name;
    if (!NODE_SPECS.has(type)) {
      const fixed = nodeNameIgnoringCase(type);
      if (fixed && !OTHER_X3D_NODES.has(type)) {
        this.warn('node-name-case', el, fixed, `<${type}> should be spelled <${fixed}>; read as ${fixed}`);
        type = fixed;
      } else {
        this.skip(el);
        return null;
      }
    }
    const spec = NODE_SPECS.get(type)!;

    const use = attr(el, 'USE');
    if (use !== undefined) return this.readUse(el, type, use);

    const n: Record<string, unknown> = { nodeType: type };
    for (const fs of spec.fields) n[fs.name] = cloneDefault(fs.value);
    n.line = el.line;
    n.column = el.column;
    internalFields(n);
    const node = n as unknown as X3DNode;

    const def = attr(el, 'DEF');
    if (def !== undefined) {
      node.DEF = def;
      if (this.defs.has(def)) {
        this.warn('duplicate-def', el, type, `DEF name '${def}' is used twice; later USEs refer to this one`);
      }
      this.defs.set(def, node);
    }

    this.readFields(el, spec, n);
    this.open.add(node);
    this.readChildren(el, node, type, null);
    this.open.delete(node);
    if (isMeshGeometry(node)) {
      // refused from its sizes, before its faces are resolved (a 93-byte grid can declare billions)
      const polygons = declaredPolygons(node);
      if (polygons > this.maxPolygons) {
        const grid = node.nodeType === 'ElevationGrid' ? ` (xDimension ${count(node.xDimension)} × zDimension ${count(node.zDimension)})` : '';
        throw new X3DParseError(`<${type}> declares ${count(polygons)} polygons${grid}, `
          + `more than the limit of ${count(this.maxPolygons)} (maxPolygons)`, el.line, el.column, this.file, 'maxPolygons');
      }
    }
    if (spec.check) {
      for (const issue of spec.check(node)) {
        if (this.full()) break;
        const w: X3DWarning = { code: issue.code, message: issue.message, node: type, field: issue.field,
          line: el.line, column: el.column };
        if (issue.count !== undefined) w.count = issue.count;
        this.warnings.push(w);
      }
    }
    return node;
  }

  private readUse(el: XmlElement, type: string, name: string): X3DNode | null {
    const target = this.defs.get(name);
    if (!target) {
      this.warn('unknown-use', el, type, `USE='${name}' names no DEF before it; the node is skipped`, 'USE');
      return null;
    }
    if (target.nodeType !== type) {
      this.warn('unknown-use', el, type,
        `USE='${name}' names a <${target.nodeType}>, not a <${type}>; the node is skipped`, 'USE');
      return null;
    }
    if (this.open.has(target)) {
      this.warn('use-cycle', el, type, `USE='${name}' is inside its own DEF (a cycle); the node is skipped`, 'USE');
      return null;
    }
    for (const [k] of el.attributes) {
      if (k !== 'USE' && k !== 'containerField' && !k.includes(':') && !NON_FIELDS.has(k)) {
        this.warn('unknown-field', el, type, `<${type} USE='${name}'> ignores its other attributes ('${k}')`, k);
      }
    }
    if (el.children.length > 0) {
      this.warn('misplaced-node', el, type, `<${type} USE='${name}'> ignores its child elements`);
    }
    return target;
  }

  private readFields(el: XmlElement, spec: NodeSpec, n: Record<string, unknown>): void {
    for (const [rawName, text] of el.attributes) {
      // a page's own attributes (class, id, style) unless the node has a field of that name (FontStyle's style)
      if ((NON_FIELDS.has(rawName) && !fieldSpec(spec.name, rawName)) || rawName.includes(':') || rawName === 'xmlns') continue;
      let name = rawName;
      let fs = fieldSpec(spec.name, name);
      if (!fs) {
        const fixed = fieldNameIgnoringCase(spec.name, name);
        if (fixed) {
          this.warn('field-name-case', el, spec.name,
            `field '${rawName}' of <${spec.name}> should be spelled '${fixed}'; read as ${fixed}`, fixed);
          name = fixed;
          fs = fieldSpec(spec.name, fixed)!;
        } else {
          this.warn('unknown-field', el, spec.name, `<${spec.name}> has no field '${rawName}'; it is ignored`, rawName);
          continue;
        }
      }
      if (fs.type === 'SFNode' || fs.type === 'MFNode') {
        this.warn('bad-value', el, spec.name, `field '${name}' of <${spec.name}> takes child nodes, not text`, name);
        continue;
      }
      // an enormous list is refused before it is split: counting is cheap, building it is not
      if (text.length > 2 * this.maxValues && fs.type.startsWith('MF') && fs.type !== 'MFString') {
        const values = countValues(text);
        if (values > this.maxValues) {
          throw new X3DParseError(`attribute '${rawName}' of <${spec.name}> holds ${values.toLocaleString('en-US')} values, more than the limit of `
            + `${this.maxValues.toLocaleString('en-US')} (maxValues)`, el.line, el.column, this.file, 'maxValues');
        }
      }
      const r = parseField(fs.type, text, fs.entries === true);
      if (!r.ok) {
        this.warn('bad-value', el, spec.name,
          `field '${name}' of <${spec.name}>: ${r.reason} (${fs.type}); the default ${show(fs.value)} is used`, name);
        continue;
      }
      if (r.bad !== undefined) {
        const more = r.badCount! > 1 ? ` (and ${count(r.badCount! - 1)} more entr${r.badCount! > 2 ? 'ies' : 'y'} like it)` : '';
        this.warn('bad-value', el, spec.name,
          `field '${name}' of <${spec.name}>: "${r.bad.slice(0, 40)}" is not an integer${more}; what uses such an entry is skipped`, name);
      }
      if (this.units !== BASE_UNITS) r.value = inBaseUnits(spec.name, name, r.value, this.units) as FieldValue;
      if (fs.range) {
        const bad = outOfRange(r.value, fs.range, tupleSize(fs.type));
        if (bad !== null) {
          this.warn('out-of-range', el, spec.name,
            `field '${name}' of <${spec.name}>: ${bad} is outside ${rangeText(fs.range)}; the default ${show(fs.value)} is used`, name);
          continue;
        }
      }
      if (fs.unsupported) this.noteUnsupportedField(el, spec.name, name);
      n[name] = r.value;
    }
  }
}

/** How many values a field's text holds: runs between commas and white space, as fields.ts splits them. */
function countValues(text: string): number {
  let n = 0, inside = false;
  for (let i = 0; i < text.length; i++) {
    const sep = separatesValues(text.charCodeAt(i));
    if (!sep && !inside) n++;
    inside = !sep;
  }
  return n;
}

function accepts(fieldKind: NodeKind | undefined, nodeKind: NodeKind): boolean {
  return fieldKind === nodeKind;
}

function attr(el: XmlElement, name: string): string | undefined {
  for (const [k, v] of el.attributes) if (k === name) return v;
  return undefined;
}

function show(v: FieldValue | null): string {
  if (Array.isArray(v)) return v.length === 0 ? '(empty)' : `"${v.join(' ')}"`;
  return JSON.stringify(v);
}

function readXml(text: string, options: ParseOptions, maxDepth: number, blanks: readonly number[]): XmlElement {
  const mode = options.parser ?? 'auto';
  const Dom = options.DOMParser ?? (typeof DOMParser === 'undefined' ? undefined : DOMParser);
  if (mode === 'dom' || (mode === 'auto' && Dom)) {
    if (!Dom) throw new Error("parseX3D: parser 'dom' needs a DOMParser (pass options.DOMParser)");
    return parseXmlWithDom(text, options.file, maxDepth, Dom);
  }
  return parseXmlWithoutDom(blankMarkup(text, blanks), options.file, maxDepth);
}

/** The document's element tree, from the front end of its encoding, and how many elements it holds. */
function readTree(text: string, options: ParseOptions, encoding: Encoding): { root: XmlElement; elements: number; notes?: VrmlWarning[] } {
  const file = options.file;
  const maxDepth = limitOf(options, 'maxDepth');
  const limits = { maxDepth, maxElements: limitOf(options, 'maxElements'), maxValues: limitOf(options, 'maxValues') };
  if (encoding === 'classic') {
    const notes: VrmlWarning[] = [];
    const root = parseVrml(text, file, limits, notes);
    return { root, elements: countElements(root), notes };
  }
  if (encoding === 'json') {
    const root = parseX3DJson(text, file, limits);
    return { root, elements: countElements(root) };
  }
  // One scan first: both XML front ends then see only input they agree on.
  const tags = scanXml(text, limits, file);
  let root: XmlElement;
  try {
    root = readXml(text, options, maxDepth, tags.blanks);
  } catch (e) {
    if (e instanceof X3DParseError && e.line === 0) {
      throw new X3DParseError(e.reason, 1, 1, file);
    }
    throw e;
  }
  assignPositions(root, text, tags);
  return { root, elements: tags.offsets.length };
}

/** The element trees of the files EXTERNPROTOs name, read through options.externProtos and parsed in their own encoding. */
function externalReader(options: ParseOptions, maxDepth: number): (url: string) => XmlElement | null {
  const read = options.externProtos!;
  const trees = new Map<string, XmlElement | null>();
  return (url) => {
    if (trees.has(url)) return trees.get(url)!;
    let tree: XmlElement | null = null;
    try {
      const text = read(url, options.file);
      if (text !== null) {
        const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text, sniffed = encodingOfText(body);
        tree = readTree(body, { ...options, file: url, maxDepth }, sniffed === 'xml' && vrmlByName(body, url) ? 'classic' : sniffed).root;
      }
    } catch {
      tree = null; // the declaration's warning names the urls that could not be used
    }
    trees.set(url, tree);
    return tree;
  };
}

function countElements(el: XmlElement): number {
  let n = 1;
  for (const c of el.children) n += countElements(c);
  return n;
}

/**
 * Parses an X3D document in any of its text encodings — XML, ClassicVRML
 * (and VRML97), JSON — told from its first characters unless
 * `options.encoding` names one. Throws X3DParseError for text that does
 * not parse or a root that is not <X3D>; returns the scene with `warnings`
 * for everything else.
 */
export function parseX3D(text: string, options: ParseOptions = {}): X3DScene {
  const file = options.file;
  const maxBytes = limitOf(options, 'maxBytes');
  if (text.length > maxBytes) {
    throw new LimitError(`the document is ${count(text.length)} characters long, more than the limit of ${count(maxBytes)} (maxBytes)`,
      'maxBytes', maxBytes);
  }
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
  if (text.trim() === '') throw new X3DParseError('the document is empty', 1, 1, file);
  const sniffed = encodingOfText(text);
  const encoding = options.encoding === undefined || options.encoding === 'auto' ? (sniffed === 'xml' && vrmlByName(text, file) ? 'classic' : sniffed) : options.encoding;
  if (options.encoding === undefined || options.encoding === 'auto') {
    const other = formatOfText(text);
    if (other) throw new X3DParseError(other, 1, 1, file);
  }
  const { root, notes, ...counted } = readTree(text, options, encoding);
  let elements = counted.elements;
  if (root.name !== 'X3D') {
    throw new X3DParseError(`the root element is <${root.name}>; an X3D document starts with <X3D>`,
      root.line || 1, root.column || 1, file);
  }
  const reader = new Reader(limitOf(options, 'maxValues'), limitOf(options, 'maxPolygons'), file);
  const unread: string[] = [];
  for (const n of notes ?? []) reader.warnings.push({ code: 'no-header', node: 'X3D', line: n.line, column: n.column, message: n.message });
  const meta: Record<string, string> = {};
  const children: ChildNode[] = [];
  let scenes = 0;
  for (const el of root.children) {
    if (el.name === 'head') {
      for (const h of el.children) {
        if (h.name === 'meta') {
          const name = attr(h, 'name');
          if (name !== undefined) meta[name] = attr(h, 'content') ?? '';
        } else if (h.name === 'unit') {
          reader.unit(h);
        } else if (h.name !== 'component') {
          reader.warn('unknown-node', h, h.name, `<${h.name}> does not belong in <head>; it is ignored`);
        }
      }
    } else if (el.name === 'Scene') {
      if (++scenes > 1) {
        reader.warn('misplaced-node', el, 'Scene', 'a second <Scene> is ignored');
        continue;
      }
      let body = el.children;
      if (hasPrototypes(el)) {
        const expanded = expandPrototypes(el, { file, maxDepth: limitOf(options, 'maxDepth'), maxElements: limitOf(options, 'maxElements'), elements, unread,
          warn: (code, at, node, message, field) => reader.warn(code, at, node, message, field),
          ...(options.externProtos ? { external: externalReader(options, limitOf(options, 'maxDepth')) } : {}) });
        body = expanded.children;
        elements = expanded.elements;
      }
      reader.readChildren({ ...el, children: body }, null, 'Scene', children);
    } else {
      reader.warn('misplaced-node', el, el.name, `<${el.name}> cannot be a child of <X3D>; it is ignored`);
    }
  }
  const routes = reader.routes();
  if (reader.dropped > 0) {
    reader.warnings.push({
      code: 'more-warnings', node: 'X3D', line: root.line, column: root.column, count: reader.dropped,
      message: `${count(reader.dropped)} more warning${reader.dropped > 1 ? 's are' : ' is'} not listed (the first ${count(MAX_WARNINGS)} are)`,
    });
  }
  const scene: X3DScene = {
    profile: attr(root, 'profile') ?? '',
    version: attr(root, 'version') ?? '',
    meta,
    children,
    warnings: reader.warnings,
    elements,
    encoding,
    ...(reader.exports.size > 0 ? { exports: reader.exports } : {}),
    ...(reader.imports.length > 0 ? { imports: reader.imports } : {}),
    ...(routes.length > 0 ? { routes } : {}),
    ...(unread.length > 0 ? { externProtos: unread } : {}),
  };
  if (file !== undefined) (scene as { file?: string }).file = file;
  for (const w of scene.warnings) {
    if (w.code === 'unsupported-node' || w.code === 'unknown-node' || w.code === 'unsupported-field') {
      if ((w.count ?? 1) > 1) (w as { message: string }).message += ` (${w.count} in the file)`;
    }
  }
  return scene;
}

