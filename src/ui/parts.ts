/**
 * The files a scene in a page names, read with the page's fetch: the files
 * of its EXTERNPROTOs (x3d/protos.ts) and of its Inlines (x3d/inlines.ts).
 *
 * parseX3D is synchronous, so an EXTERNPROTO's file cannot be waited for
 * while the scene is parsed. The Viewer parses with `reader`, which answers
 * from the files read so far, and the parse lists the others
 * (X3DScene.externProtos); the first picture is drawn without their
 * instances, those files are fetched, and the scene is
 * parsed again and drawn from the same camera once they are here (each url
 * is asked for once, so a file that fails does not loop). Then the Inlines
 * are read — an inlined file's EXTERNPROTO files before it is parsed — and
 * the scene drawn again as each part arrives: parts that
 * arrive together are drawn once, in the next animation frame. A later
 * load() leaves whatever is still on its way unused.
 */

import { cancelFrame, requestFrame } from '../base/clock.js';
import { limitOf, type ViewerOptions } from '../options.js';
import type { X3DScene } from '../x3d/graph.js';
import { fetchX3D } from '../x3d/fetch.js';
import { loadInlines, unloadedInlines } from '../x3d/inlines.js';
import { parseX3D } from '../x3d/parse.js';

export interface PartsHost {
  options(): ViewerOptions;
  /** False once the viewer is destroyed. */
  alive(): boolean;
  /** Draws a grown or re-parsed scene from the camera it has now. */
  rebuild(scene: X3DScene): void;
  report(e: unknown): void;
}

/** Rounds of EXTERNPROTO files a page reads for one scene: a file's own EXTERNPROTOs are the next round. */
const MAX_ROUNDS = 8;

export class SceneParts {
  /** Counts loads: what was read for an earlier one is dropped. */
  private load = 0;
  private pending = 0;
  /** EXTERNPROTO files by absolute url: their text, or null when they could not be read. */
  private readonly protoFiles = new Map<string, string | null>();

  constructor(private readonly host: PartsHost) {}

  /** The url the scene's relative urls resolve against: `from` (its file) against the page. */
  static base(from: string | undefined, page: string): string {
    try {
      return from === undefined ? page : new URL(from, page).href;
    } catch {
      return page;
    }
  }

  /** parseX3D's externProtos for a scene whose own url is `base`: the files read so far. */
  reader(base: string): (url: string, from: string | undefined) => string | null {
    return (url, from) => this.protoFiles.get(absolute(url, from, base) ?? '') ?? null;
  }

  /**
   * After a load: the EXTERNPROTO files it asked for, then its Inlines.
   * `reparse` parses the scene's text again (with `reader`), or is null for
   * a scene given as a graph.
   */
  start(scene: X3DScene, base: string, reparse: (() => X3DScene) | null): void {
    const load = ++this.load;
    if (this.pending) { cancelFrame(this.pending); this.pending = 0; }
    // the EXTERNPROTO files the scene wanted and did not have, each asked for once
    const wanted = this.missing(scene, base);
    if (typeof fetch !== 'function' || this.host.options().inlines === false) return;
    const maxBytes = limitOf(this.host.options(), 'maxBytes');
    if (wanted.length === 0 || !reparse) return this.inlines(scene, base, load);
    // the files, then the scene parsed again; a file they name in turn (an EXTERNPROTO of an EXTERNPROTO's file) is asked for then
    const round = (urls: string[], rounds: number): void => {
      this.fetchAll(urls, maxBytes)
        .then(() => {
          if (load !== this.load || !this.host.alive()) return;
          let again: X3DScene;
          try {
            again = reparse();
          } catch (e) {
            this.host.report(e);
            return;
          }
          const more = this.missing(again, base);
          if (more.length > 0 && rounds > 1) return round(more, rounds - 1);
          this.host.rebuild(again);
          this.inlines(again, base, load);
        })
        .catch((e: unknown) => this.host.report(e));
    };
    round(wanted, MAX_ROUNDS);
  }

  /** The EXTERNPROTO files a parse wanted and that were not asked for yet. */
  private missing(scene: X3DScene, base: string): string[] {
    return [...new Set((scene.externProtos ?? []).map((u) => absolute(u, undefined, base)).filter((u): u is string => u !== null))]
      .filter((u) => !this.protoFiles.has(u));
  }

  /** Reads EXTERNPROTO files into protoFiles: their text, or null for one that cannot be read (asked for once). */
  private async fetchAll(urls: readonly string[], maxBytes: number): Promise<void> {
    await Promise.all(urls.map((u) => fetchX3D(u, maxBytes).then((t) => this.protoFiles.set(u, t), () => this.protoFiles.set(u, null))));
  }

  stop(): void {
    this.load++;
    if (this.pending) cancelFrame(this.pending);
    this.pending = 0;
  }

  private inlines(scene: X3DScene, base: string, load: number): void {
    if (unloadedInlines(scene).length === 0) return;
    const options = this.host.options(), maxBytes = limitOf(options, 'maxBytes');
    // an inlined file that declares EXTERNPROTOs: their files are read before the loader parses it
    const read = async (url: string): Promise<string> => {
      const text = await fetchX3D(url, maxBytes);
      if (text.includes('EXTERNPROTO') || text.includes('ExternProtoDeclare')) {
        try {
          const first = parseX3D(text, { ...options, file: url, externProtos: this.reader(url) });
          await this.fetchAll(this.missing(first, url), maxBytes);
        } catch {
          // the loader's own parse says what is wrong with the file
        }
      }
      return text;
    };
    loadInlines(scene, read, {
      ...options, base,
      externProtos: this.reader(base),
      onPart: () => {
        if (load !== this.load || !this.host.alive() || this.pending) return;
        this.pending = requestFrame(() => {
          this.pending = 0;
          if (load !== this.load || !this.host.alive()) return;
          try {
            this.host.rebuild(scene);
          } catch (e) {
            // past a limit with the new part: the picture so far stays
            this.host.report(e);
          }
        });
      },
    }).catch((e: unknown) => {
      if (load === this.load && this.host.alive()) this.host.report(e);
    });
  }
}

function absolute(url: string, from: string | undefined, base: string): string | null {
  try {
    return new URL(url, from === undefined ? base : new URL(from, base)).href;
  } catch {
    return null;
  }
}
