// The script-tag bundles, in dist/:
//   x3d-svg.iife.js    the global `X3DSVG` and the <x3d-svg> element (src/iife.ts);
//   x3d-svg.travel.js  the WALK, FLY and LOOKAT modes, which the first one
//                      loads when a page first uses them (`--mode travel`).
// They parse with DOMParser, so the Node XML front end is swapped for a
// stub, and lazy.ts for its script-loading twin.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = (p: string): string => fileURLToPath(new URL(p, import.meta.url));

export default defineConfig(({ mode }) => {
  const travel = mode === 'travel';
  return {
    publicDir: false, // the site's public files are not part of the library
    resolve: {
      alias: [
        { find: /^\.\/xml-fxp\.js$/, replacement: here('./src/x3d/xml-fxp.browser.ts') },
        { find: /^\.\/lazy\.js$/, replacement: here('./src/ui/lazy.iife.ts') },
      ],
    },
    build: {
      outDir: 'dist',
      emptyOutDir: false,
      sourcemap: true,
      minify: true,
      lib: {
        entry: here(travel ? './src/ui/travel.ts' : './src/iife.ts'),
        name: travel ? 'X3DSVGTravel' : 'X3DSVG',
        formats: ['iife' as const],
        fileName: () => (travel ? 'x3d-svg.travel.js' : 'x3d-svg.iife.js'),
      },
    },
  };
});
