// api.html, the API reference written by hand, held against the code: every
// export of the package (src/index.ts) and of the script-tag bundle
// (src/iife/iife.ts), the Viewer's public members, the option fields, the
// attributes the <x3d-svg> element observes and the command's flags must be
// named on the page, so that the page cannot quietly fall behind.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { describe, expect, it } from 'vitest';
import * as api from '../src/index.js';

const read = (path: string): string => readFileSync(new URL(`../${path}`, import.meta.url), 'utf8');
const code = (path: string): string => read(path).replace(/\/\*[\s\S]*?\*\//g, '').replace(/^\s*\/\/.*$/gm, '').replace(/\s\/\/ .*$/gm, '');

/** The names a module exports, read from its source: export lists, `export (type) * from`, declarations. */
function exportsOf(path: string): Set<string> {
  const text = code(path);
  const names = new Set<string>();
  for (const m of text.matchAll(/export\s+(?:type\s+)?\{([^}]*)\}/g)) {
    for (const part of m[1]!.split(',')) {
      const name = part.trim().replace(/^type\s+/, '').split(/\s+as\s+/).pop()!.trim();
      if (name) names.add(name);
    }
  }
  for (const m of text.matchAll(/export\s+(?:type\s+)?\*\s+from\s+['"](.+?)['"]/g)) {
    for (const n of exportsOf(join(dirname(path), m[1]!).replace(/\.js$/, '.ts'))) names.add(n);
  }
  for (const m of text.matchAll(/export\s+(?:declare\s+)?(?:abstract\s+)?(?:interface|type|class|function|const|let|enum)\s+([A-Za-z_$][\w$]*)/g)) {
    names.add(m[1]!);
  }
  return names;
}

/** The body of `export class|interface NAME … {`, up to its closing brace at the start of a line. */
function bodyOf(path: string, declaration: string): string {
  const text = code(path);
  const start = text.search(new RegExp(`export (?:abstract )?${declaration}\\b[^{]*\\{`));
  if (start < 0) throw new Error(`${declaration} not found in ${path}`);
  const end = text.indexOf('\n}', start);
  return text.slice(text.indexOf('{', start) + 1, end);
}

/** Fields of an interface (one level deep). */
const fieldsOf = (path: string, name: string): string[] =>
  [...bodyOf(path, `interface ${name}`).matchAll(/^ {2}(?:readonly )?(\w+)\??:/gm)].map((m) => m[1]!);

/** Public methods, getters and fields of a class. */
const membersOf = (path: string, name: string): string[] =>
  [...bodyOf(path, `class ${name}`).matchAll(/^ {2}(?!private |constructor)(?:static |readonly |async |get |set )*(\w+)\s*[(:=<]/gm)].map((m) => m[1]!);

const page = read('api.html');
const entities: Record<string, string> = { lt: '<', gt: '>', amp: '&', quot: '"', '#39': "'" };
const text = (html: string): string => html.replace(/<[^>]+>/g, '').replace(/&(lt|gt|amp|quot|#39);/g, (_, e: string) => entities[e]!);
/** Every identifier written in code on the page. */
const inCode = new Set([...page.matchAll(/<(code|pre)>([\s\S]*?)<\/\1>/g)].flatMap((m) => text(m[2]!).split(/[^\w$-]+|-(?=\W|$)/)));
/** The first cells of a table's rows, as text. */
const firstCells = (id: string): string[] => {
  const table = new RegExp(`<table id="${id}">([\\s\\S]*?)</table>`).exec(page);
  if (!table) throw new Error(`no table #${id} on api.html`);
  return [...table[1]!.matchAll(/<tr><td>([\s\S]*?)<\/td>/g)].map((m) => text(m[1]!));
};
const missing = (names: Iterable<string>): string[] => [...names].filter((n) => !inCode.has(n)).sort();

describe('api.html', () => {
  it('names every export of the package and of the script-tag bundle', () => {
    const index = exportsOf('src/index.ts');
    // the source reading misses nothing that the module really exports
    expect(Object.keys(api).filter((k) => !index.has(k))).toEqual([]);
    expect(index.size).toBeGreaterThan(60);
    expect(missing(index)).toEqual([]);
    expect(missing(exportsOf('src/iife/iife.ts'))).toEqual([]);
  });

  it('names every public member of the Viewer and every option', () => {
    expect(missing(membersOf('src/ui/viewer.ts', 'Viewer'))).toEqual([]);
    for (const [path, name] of [
      ['src/options.ts', 'ViewerOptions'], ['src/ui/viewer.ts', 'MoveOptions'], ['src/options.ts', 'OutputOptions'], ['src/options.ts', 'RenderOptions'],
      ['src/options.ts', 'StringOptions'], ['src/options.ts', 'ParseOptions'], ['src/options.ts', 'Limits'], ['src/options.ts', 'PenOptions'],
      ['src/pipeline/frame.ts', 'FrameStats'],
      ['src/x3d/graph.ts', 'X3DScene'], ['src/x3d/graph.ts', 'X3DWarning'],
    ] as const) {
      const fields = fieldsOf(path, name);
      expect(fields.length, `${name} has fields`).toBeGreaterThan(0);
      expect(missing(fields), name).toEqual([]);
    }
  });

  it('lists exactly the attributes the <x3d-svg> element observes', () => {
    const list = /const ATTRIBUTES = \[([^\]]*)\]/.exec(read('src/element/element.ts'));
    expect(list).not.toBeNull();
    const observed = [...list![1]!.matchAll(/'([^']+)'/g)].map((m) => m[1]!);
    expect(observed.length).toBeGreaterThan(5);
    expect(firstCells('element-attributes').sort()).toEqual([...observed].sort());
  });

  it('lists every flag of the command', () => {
    const options = /options:\s*\{([\s\S]*?)\n {6}\},/.exec(code('src/cli/main.ts'));
    expect(options).not.toBeNull();
    const flags = [...options![1]!.matchAll(/^\s*'?([a-z-]+)'?: \{ type:/gm)].map((m) => `--${m[1]}`);
    expect(flags.length).toBeGreaterThan(10);
    const listed = firstCells('cli-flags').join(' ');
    expect(flags.filter((f) => !new RegExp(`${f}(?![\\w-])`).test(listed))).toEqual([]);
  });
});
