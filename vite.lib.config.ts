// The script-tag bundles, in dist/:
//   x3d-svg.iife.js    the global `X3DSVG` and the <x3d-svg> element (src/iife/iife.ts);
//   x3d-svg.travel.js  the WALK, FLY and LOOKAT modes, which the first one
//                      loads when a page first uses them (`--mode travel`);
//   x3d-svg.styles.js  the regions and pen-and-ink styles and the polygon
//                      clipper they need, loaded likewise (`--mode styles`);
//   x3d-svg.worker.js  the drawing worker of Viewer's `worker` option
//                      (`--mode worker`);
//   x3d-svg.simplify.js  meshoptimizer's mesh simplifier, loaded the first
//                      time a coarser mesh is asked for, for the frames
//                      drawn while the camera moves (`--mode simplify`).
//
// A script cannot import modules, split into chunks or hold Node code, so a
// few modules have a twin in src/iife/ (or, for the XML front end, beside
// them) that the bundles are built with instead: TWINS below. Each twin
// says at its top which module it stands in for and why. The swap is by
// resolved file, so it holds whatever path the importing module uses.
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

const here = (p: string): string => fileURLToPath(new URL(p, import.meta.url));

/** Module → its twin in the script-tag bundles. */
const TWINS: Record<string, string> = {
  // DOMParser does the parsing in a page: no fast-xml-parser
  [here('./src/x3d/xml-fxp.ts')]: here('./src/x3d/xml-fxp.browser.ts'),
  // lazy parts are scripts of their own, loaded by a <script> element
  [here('./src/ui/lazy.ts')]: here('./src/iife/lazy.ts'),
  // the worker is x3d-svg.worker.js beside the bundle
  [here('./src/parallel/spawn.ts')]: here('./src/iife/spawn.ts'),
  // glyph data is fetched from fonts/ beside the bundle, not read from files
  [here('./src/text/font-files.ts')]: here('./src/iife/font-files.ts'),
  // the mesh simplifier is a script of its own, loaded by the first two likewise
  [here('./src/tessellate/simplifier.ts')]: here('./src/iife/simplifier.ts'),
  // synchronous drawing borrows the styles script once it is loaded
  [here('./src/style/link.ts')]: here('./src/iife/link.ts'),
};

function twins(mode: string): Plugin {
  // the styles script and the worker are the real thing: they carry the styles' code themselves
  const swapped = mode === 'styles' || mode === 'worker'
    ? Object.fromEntries(Object.entries(TWINS).filter(([from]) => from !== here('./src/style/link.ts'))) : TWINS;
  return {
    name: 'script-tag-twins',
    enforce: 'pre',
    async resolveId(source, importer, options) {
      const resolved = await this.resolve(source, importer, { ...options, skipSelf: true });
      const twin = resolved ? swapped[resolved.id] : undefined;
      return twin ?? resolved;
    },
  };
}

export default defineConfig(({ mode }) => {
  const part = mode === 'travel' ? { entry: './src/ui/travel.ts', name: 'X3DSVGTravel', file: 'x3d-svg.travel.js' }
    : mode === 'styles' ? { entry: './src/style/styles.ts', name: 'X3DSVGStyles', file: 'x3d-svg.styles.js' }
      : mode === 'worker' ? { entry: './src/parallel/worker.ts', name: 'X3DSVGWorker', file: 'x3d-svg.worker.js' }
      : mode === 'simplify' ? { entry: './src/iife/simplify.ts', name: 'X3DSVGSimplify', file: 'x3d-svg.simplify.js' }
      : { entry: './src/iife/iife.ts', name: 'X3DSVG', file: 'x3d-svg.iife.js' };
  return {
    publicDir: false, // the site's public files are not part of the library
    plugins: [twins(mode)],
    build: {
      outDir: 'dist',
      emptyOutDir: false,
      sourcemap: true,
      minify: true,
      lib: {
        entry: here(part.entry),
        name: part.name,
        formats: ['iife' as const],
        fileName: () => part.file,
      },
    },
  };
});
