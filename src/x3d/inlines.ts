/**
 * Inline (ISO/IEC 19775-1, 9.4.2): the scenes of other files, read and
 * parsed into the Inline nodes that name them.
 *
 * An Inline's `url` list is tried in order, each relative to the file that
 * names it; the first that reads and parses is its scene (a `load` false
 * Inline is left out). The files it inlines are read in turn, so a whole
 * tree of files loads. Each file is read and parsed once however many
 * Inlines name it (they share its scene, as USE shares a node), its DEF
 * names stay its own, and EXPORT/IMPORT (4.4.6) carry a name across.
 *
 * A file that inlines itself, directly or through others, is an error
 * naming the chain: found here when the file is on the way to itself, and
 * where the scene is flattened (scene/state.ts) when the cycle closes
 * through a file read already, whose scene is shared. The limits hold over the whole tree: elements count
 * across every file against maxElements, at most maxFiles files are
 * read (or tried), and the shapes, polygons and nesting they make are counted when the
 * scene is flattened (scene/state.ts walks into each Inline). A url that
 * cannot be read or parsed is a warning at the Inline, naming each url and
 * why; the warnings of an inlined file name that file.
 *
 * Reading is the caller's: `read` returns a file's text (the command reads
 * local files; the page fetches with its own rules). InlineLoader makes the
 * requests and takes the answers; loadInlinesSync and loadInlines drive it.
 */

import { LimitError, count } from '../limits.js';
import { limitOf, type ParseOptions } from '../options.js';
import type { ChildNode, InlineNode, X3DNode, X3DScene, X3DWarning } from './graph.js';
import { MAX_WARNINGS, X3DParseError, parseX3D } from './parse.js';

/** A file that inlines itself, directly or through others: the chain is in the message. */
export class InlineCycleError extends X3DParseError {
  constructor(reason: string, line: number, column: number, file?: string) {
    super(reason, line, column, file);
    this.name = 'InlineCycleError';
  }
}

/** Anchors of inlined files whose urls were said again relative to the scene's file (once, however often loaded). */
const rebased = new WeakSet<X3DNode>();

/** One Inline's files to try, absolute, in order. */
export interface InlineRequest {
  readonly node: InlineNode;
  readonly urls: readonly string[];
  /** The files from the scene's own down to the one that names this Inline. */
  readonly chain: readonly string[];
}

/** How to load: the parse options, the root file's own url (`base`), and how urls are named in messages (default: as they are). */
export interface InlineOptions extends ParseOptions {
  base?: string;
  name?: (url: string) => string;
}

export class InlineLoader {
  /** Parsed files by absolute url (each read once). */
  private readonly parsed = new Map<string, X3DScene>();
  private readonly pending: InlineRequest[] = [];
  /** Why a url could not be read or parsed (each url is tried once), and which files each file has inlined. */
  private readonly failed = new Map<string, string>();
  private readonly parseErrors = new Map<string, X3DParseError>();
  private readonly seen = new Set<InlineNode>();
  private elements: number;
  private files = 0;
  private dropped = 0;
  private readonly maxElements: number;
  private readonly maxFiles: number;
  private rootBase: string | undefined;

  constructor(private readonly root: X3DScene, private readonly options: InlineOptions = {}) {
    this.maxElements = limitOf(options, 'maxElements');
    this.maxFiles = limitOf(options, 'maxFiles');
    this.elements = root.elements ?? 0;
    const own = options.base ?? root.file;
    this.rootBase = own;
    this.collect(root, own === undefined ? [] : [own], own);
  }

  /** The Inlines whose files are still to be read (and forgets them: each is asked for once). */
  take(): InlineRequest[] {
    return this.pending.splice(0);
  }

  /**
   * Gives the text read from `url` for request r: parsed (within what is
   * left of maxElements) and attached. Throws for text that does not parse,
   * and for a cycle or a limit passed (which end the loading).
   */
  attach(r: InlineRequest, url: string, text: string): void {
    let scene = this.parsed.get(url);
    // a file read already is shared; a cycle through such files is found where the scene is flattened (scene/state.ts)
    const before = this.parseErrors.get(url);
    if (!scene && before) throw before;
    if (!scene) {
      this.count();
      const left = this.maxElements - this.elements;
      if (left < 1) throw elementsError(this.maxElements);
      try {
        scene = parseX3D(text, { ...this.options, file: this.named(url), maxElements: left });
      } catch (e) {
        if (e instanceof X3DParseError && e.limit === 'maxElements') throw elementsError(this.maxElements, url);
        if (e instanceof X3DParseError && e.limit === undefined) { this.failed.set(url, e.message); this.parseErrors.set(url, e); }
        throw e;
      }
      this.elements += scene.elements ?? 0;
      this.parsed.set(url, scene);
      for (const w of scene.warnings) this.warn(w.file ? w : { ...w, file: this.named(url) });
      this.collect(scene, [...r.chain, url], url);
    }
    r.node.scene = scene;
    r.node.source = url;
    this.importFrom(r.node, scene);
  }

  /** Why url could not be read or parsed before, if it could not. */
  failure(url: string): string | undefined {
    return this.failed.get(url);
  }

  /** A url that could not be read: remembered (it is not tried again) and counted as a file. */
  unreadable(url: string, reason: string): void {
    if (this.failed.has(url)) return;
    this.failed.set(url, reason);
    this.count();
  }

  /** One more file tried, against maxFiles. */
  private count(): void {
    if (++this.files > this.maxFiles) {
      throw new LimitError(`the scene's Inlines name more than ${count(this.maxFiles)} files (read, or tried and failed); the limit is maxFiles`,
        'maxFiles', this.maxFiles);
    }
  }

  /** Whether the file at url is parsed already (attach() then needs no text). */
  has(url: string): boolean {
    return this.parsed.has(url);
  }

  /** None of r's urls could be read: a warning at the Inline saying why for each. */
  fail(r: InlineRequest, reasons: readonly string[]): void {
    const n = r.node, from = r.chain[r.chain.length - 1];
    const w: X3DWarning = {
      code: 'inline-failed', node: 'Inline', field: 'url', line: n.line, column: n.column,
      message: r.urls.length === 0
        ? '<Inline> has no url it could read; it draws nothing'
        : `<Inline> could not read ${r.urls.map((u, i) => `'${this.named(u)}' (${reasons[i] ?? 'not tried'})`).join(', ')}; it draws nothing`,
    };
    if (from !== undefined && r.chain.length > 1) w.file = this.named(from);
    this.warn(w);
  }

  /** A warning for the scene, within twice MAX_WARNINGS in all; past that, counted (finish() says how many). */
  private warn(w: X3DWarning): void {
    if (this.root.warnings.length >= 2 * MAX_WARNINGS) { this.dropped++; return; }
    this.root.warnings.push(w);
  }

  /** Says how many warnings were left out, if any. */
  finish(): void {
    if (this.dropped === 0) return;
    this.root.warnings.push({
      code: 'more-warnings', node: 'Inline', line: 1, column: 1, count: this.dropped,
      message: `${count(this.dropped)} more warning${this.dropped > 1 ? 's' : ''} about inlined files ${this.dropped > 1 ? 'are' : 'is'} not listed`,
    });
    this.dropped = 0;
  }

  private named(url: string): string {
    return this.options.name ? this.options.name(url) : url;
  }

  /** Queues the loadable Inlines of one file's scene, each node once. */
  private collect(scene: X3DScene, chain: readonly string[], base: string | undefined): void {
    const visit = (n: X3DNode, seen: Set<X3DNode>): void => {
      if (seen.has(n)) return;
      seen.add(n);
      // an inlined file's Anchors link relative to that file: said again relative to the scene's own
      if (n.nodeType === 'Anchor' && chain.length > 1 && base !== undefined && !rebased.has(n)) {
        rebased.add(n);
        n.url = n.url.map((u) => rebase(u, base, this.rootBase));
      }
      if (n.nodeType === 'Inline') {
        if (!n.load || this.seen.has(n)) return;
        this.seen.add(n);
        // loaded by an earlier loader (the same scene shown again): what its file inlines may not be
        if (n.scene && n.source) {
          if (!this.parsed.has(n.source)) {
            this.parsed.set(n.source, n.scene);
            this.elements += n.scene.elements ?? 0;
            this.count();
          }
          this.collect(n.scene, [...chain, n.source], n.source);
          return;
        }
        const urls: string[] = [];
        for (const u of n.url) {
          const abs = resolveUrl(u, base);
          if (abs === null) continue;
          if (chain.includes(abs)) {
            throw new InlineCycleError(`<Inline> inlines a file that inlines it: ${[...chain, abs].map((u) => this.named(u)).join(' → ')} (a cycle)`,
              n.line, n.column, chain.length > 1 ? this.named(chain[chain.length - 1]!) : this.root.file);
          }
          urls.push(abs);
        }
        this.pending.push({ node: n, urls, chain });
        return;
      }
      for (const v of Object.values(n)) {
        if (Array.isArray(v)) { for (const c of v) if (isNode(c)) visit(c, seen); } else if (isNode(v)) visit(v, seen);
      }
    };
    const seen = new Set<X3DNode>();
    for (const c of scene.children) visit(c, seen);
  }

  /** Resolves the root's IMPORTs of this Inline from its file's EXPORTs. */
  private importFrom(node: InlineNode, scene: X3DScene): void {
    for (const imp of this.root.imports ?? []) {
      if (imp.inline !== node.DEF) continue;
      imp.node = scene.exports?.get(imp.name) ?? null;
      if (!imp.node) {
        this.warn({
          code: 'unknown-import', node: 'IMPORT', field: 'importedDEF', line: imp.line, column: imp.column,
          message: `<IMPORT inlineDEF='${imp.inline}' importedDEF='${imp.name}'>: ${this.named(node.source ?? '')} exports no '${imp.name}'`,
        });
      }
    }
  }
}

function elementsError(max: number, url?: string): LimitError {
  return new LimitError(`the scene and the files it inlines have more than ${count(max)} elements${url ? ` (reading ${short(url)})` : ''}; the limit is maxElements`,
    'maxElements', max);
}

const isNode = (v: unknown): v is X3DNode => typeof v === 'object' && v !== null && typeof (v as { nodeType?: unknown }).nodeType === 'string';

/** The last part of a url or path, for messages. */
function short(url: string): string {
  const clean = url.replace(/[?#].*$/, '');
  return clean.slice(clean.lastIndexOf('/') + 1) || url;
}

/**
 * A relative url of the file at `from`, said relative to the scene's own
 * file `root` (the same place, whoever reads it); absolute when the two are
 * of different origins or there is no root. Fragments and absolute urls
 * stay as they are.
 */
export function rebase(url: string, from: string, root: string | undefined): string {
  const u = url.trim();
  if (u === '' || u.startsWith('#') || /^[a-zA-Z][a-zA-Z0-9+.-]*:/.test(u)) return url;
  let abs: URL, top: URL;
  try {
    abs = new URL(u, from);
    if (root === undefined) return abs.href;
    top = new URL(root);
  } catch {
    return url;
  }
  if (abs.origin !== top.origin || abs.protocol !== top.protocol) return abs.href;
  const a = abs.pathname.split('/'), b = top.pathname.split('/').slice(0, -1);
  let i = 0;
  while (i < a.length - 1 && i < b.length && a[i] === b[i]) i++;
  return '../'.repeat(b.length - i) + a.slice(i).join('/') + abs.search + abs.hash;
}

/** A url from a file, made absolute against the file's own (null: relative with nothing to be relative to, or not a url). */
export function resolveUrl(url: string, base: string | undefined): string | null {
  const u = url.trim();
  if (u === '') return null;
  try {
    return base === undefined ? new URL(u).href : new URL(u, base).href;
  } catch {
    return null;
  }
}

/** Reads every Inline of the scene, and the Inlines of what they read, with a reader that answers at once. */
export function loadInlinesSync(scene: X3DScene, read: (url: string) => string, options: InlineOptions = {}): X3DScene {
  const loader = new InlineLoader(scene, options);
  for (let batch = loader.take(); batch.length > 0; batch = loader.take()) {
    for (const r of batch) {
      const tries = attempts(loader, r);
      for (let step = tries.next(); !step.done;) {
        let answer: string | Error;
        try {
          answer = read(step.value);
        } catch (e) {
          answer = e instanceof Error ? e : new Error(String(e));
        }
        step = tries.next(answer);
      }
    }
  }
  loader.finish();
  return scene;
}

/**
 * The same with a reader that answers later (fetch): each Inline's urls in
 * order, the Inlines of one file at once, and `onPart` after each file is
 * attached (a page can draw the scene as it arrives).
 */
export async function loadInlines(
  scene: X3DScene, read: (url: string) => Promise<string>,
  options: InlineOptions & { onPart?: (scene: X3DScene) => void } = {},
): Promise<X3DScene> {
  const loader = new InlineLoader(scene, options);
  // one read per file, however many Inlines ask for it at once
  const reading = new Map<string, Promise<string>>();
  const run = async (r: InlineRequest): Promise<void> => {
    const tries = attempts(loader, r);
    let step = tries.next();
    while (!step.done) {
      const url = step.value;
      let p = reading.get(url);
      if (!p) reading.set(url, p = read(url));
      let answer: string | Error;
      try {
        answer = await p;
      } catch (e) {
        answer = e instanceof Error ? e : new Error(String(e));
      }
      step = tries.next(answer);
    }
    if (!step.value) return;
    options.onPart?.(scene);
    await Promise.all(loader.take().map(run));
  };
  await Promise.all(loader.take().map(run));
  loader.finish();
  return scene;
}

/**
 * One Inline's urls in order: yields each url whose text is needed and
 * takes back the text (or why it could not be read); attaches the first
 * that reads and parses, or says at the Inline why none did. Returns
 * whether one was attached. A url known to fail is not tried again, and
 * one read already needs no text.
 */
function* attempts(loader: InlineLoader, r: InlineRequest): Generator<string, boolean, string | Error> {
  const reasons: string[] = [];
  for (const url of r.urls) {
    const known = loader.failure(url);
    if (known !== undefined) { reasons.push(known); continue; }
    let text = '';
    if (!loader.has(url)) {
      const answer = yield url;
      if (answer instanceof Error) {
        reasons.push(answer.message);
        loader.unreadable(url, answer.message);
        continue;
      }
      text = answer;
    }
    try {
      loader.attach(r, url, text);
      return true;
    } catch (e) {
      if (e instanceof X3DParseError && e.limit === undefined && !(e instanceof InlineCycleError)) { reasons.push(e.message); continue; }
      throw e;
    }
  }
  loader.fail(r, reasons);
  return false;
}

/** The Inlines of a scene not loaded (load true, no scene): what a renderer that reads no files leaves out. */
export function unloadedInlines(scene: X3DScene): InlineNode[] {
  const out: InlineNode[] = [];
  const seen = new Set<X3DNode>();
  const visit = (n: X3DNode): void => {
    if (seen.has(n)) return;
    seen.add(n);
    if (n.nodeType === 'Inline') {
      if (n.load && !n.scene && n.url.length > 0) out.push(n);
      else if (n.scene) for (const c of n.scene.children) visit(c);
      return;
    }
    for (const v of Object.values(n)) {
      if (Array.isArray(v)) { for (const c of v) if (isNode(c)) visit(c); } else if (isNode(v)) visit(v);
    }
  };
  for (const c of scene.children as ChildNode[]) visit(c);
  return out;
}

