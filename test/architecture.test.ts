// The house rules ARCHITECTURE.md states, held against the code: no module
// imports itself round a circle of imports, and no folder of src/ does
// either (a stage may use the stages below it, never one above). Type-only
// imports count: they tie the files as much for a reader.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, normalize, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const SRC = 'src';

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}

/** Each source file's imports of other source files (relative specifiers, `.js` naming the `.ts`). */
function imports(): Map<string, Set<string>> {
  const graph = new Map<string, Set<string>>();
  for (const f of files(SRC)) {
    const text = readFileSync(f, 'utf8');
    const out = new Set<string>();
    for (const m of text.matchAll(/(?:\bfrom\s*|\bimport\s*\(\s*|\bimport\s+)['"](\.{1,2}\/[^'"]+)['"]/g)) {
      out.add(normalize(join(dirname(f), m[1]!.replace(/\.js$/, '.ts'))));
    }
    graph.set(f, out);
  }
  return graph;
}

/** The strongly connected parts with more than one member (Tarjan 1972): each is a circle of imports. */
function circles(graph: Map<string, Set<string>>): string[][] {
  let next = 0;
  const index = new Map<string, number>(), low = new Map<string, number>(), stack: string[] = [], on = new Set<string>();
  const out: string[][] = [];
  const visit = (v: string): void => {
    index.set(v, next); low.set(v, next); next++;
    stack.push(v); on.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!graph.has(w)) continue;
      if (!index.has(w)) { visit(w); low.set(v, Math.min(low.get(v)!, low.get(w)!)); } else if (on.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
    }
    if (low.get(v) === index.get(v)) {
      const part: string[] = [];
      let w: string;
      do { w = stack.pop()!; on.delete(w); part.push(w); } while (w !== v);
      if (part.length > 1) out.push(part.sort());
    }
  };
  for (const v of graph.keys()) if (!index.has(v)) visit(v);
  return out;
}

/** A file's room: its folder under src/, or the file itself for one at the root. */
const room = (f: string): string => {
  const parts = relative(SRC, f).split(/[\\/]/);
  return parts[0]!;
};

describe('architecture', () => {
  const graph = imports();

  it('reads every module and its imports', () => {
    expect(graph.size).toBeGreaterThan(80);
    // every relative import names a file that exists
    const missing = [...graph].flatMap(([f, to]) => [...to].filter((t) => !graph.has(t)).map((t) => `${f} → ${t}`));
    expect(missing).toEqual([]);
  });

  it('has no circle of imports between files', () => {
    expect(circles(graph)).toEqual([]);
  });

  it('has no circle of imports between the folders of src/', () => {
    const rooms = new Map<string, Set<string>>();
    for (const [f, to] of graph) {
      const r = room(f);
      if (!rooms.has(r)) rooms.set(r, new Set());
      for (const t of to) if (room(t) !== r) rooms.get(r)!.add(room(t));
    }
    expect(rooms.size).toBeGreaterThan(15);
    expect(circles(rooms)).toEqual([]);
  });

  it('finds a circle when there is one (the check itself)', () => {
    const g = new Map([['a', new Set(['b'])], ['b', new Set(['c'])], ['c', new Set(['a'])], ['d', new Set(['a'])]]);
    expect(circles(g)).toEqual([['a', 'b', 'c']]);
  });
});
