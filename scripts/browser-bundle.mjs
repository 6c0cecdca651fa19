// Bundles a few lines of user code that import x3d-svg the way a web app's
// build would: vite (rolldown underneath), browser resolution, minified, in
// memory. Used by `npm run size` and by the package test, so the sizes in
// the README and the tree-shaking checks come from the same kind of bundle.
//
// `root` is a project folder in which `x3d-svg` resolves through
// node_modules (an installed package, or a link to this checkout).
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { build } from 'vite';

/**
 * Returns the chunks of the bundle of `source` (ES module text): each with
 * its file name, code, and `lazy` — true for a chunk that the page loads
 * only through a dynamic import, not when the entry runs.
 *
 * @param {string} root
 * @param {string} source
 * @param {{ name?: string, ssr?: boolean }} [options] name: the entry's file name; ssr: a Node build instead
 * @returns {Promise<{ fileName: string, code: string, lazy: boolean }[]>}
 */
export async function bundleForBrowser(root, source, { name = 'entry', ssr = false } = {}) {
  const entry = join(root, `${name}.js`);
  writeFileSync(entry, source);
  const result = await build({
    root,
    configFile: false,
    logLevel: 'silent',
    publicDir: false,
    cacheDir: join(root, '.vite-cache'),
    // a Node build bundles every dependency too, so the two can be compared
    ...(ssr ? { ssr: { noExternal: true } } : {}),
    build: {
      write: false,
      minify: true,
      sourcemap: false,
      modulePreload: false,
      reportCompressedSize: false,
      ...(ssr ? { ssr: entry } : {}),
      rollupOptions: { input: entry, preserveEntrySignatures: 'strict' },
    },
  });
  const output = (Array.isArray(result) ? result[0] : result).output.filter((c) => c.type === 'chunk');
  // what the entry pulls in statically loads at once; the rest waits for an import()
  const eager = new Set();
  const visit = (fileName) => {
    if (eager.has(fileName)) return;
    eager.add(fileName);
    for (const dep of output.find((c) => c.fileName === fileName)?.imports ?? []) visit(dep);
  };
  for (const c of output) if (c.isEntry) visit(c.fileName);
  return output.map((c) => ({ fileName: c.fileName, code: c.code, lazy: !eager.has(c.fileName) }));
}
