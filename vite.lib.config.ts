// The single-file browser bundle: dist/x3d-svg.iife.js, exposing `X3DSVG`.
// It parses with DOMParser, so the Node XML front end is swapped for a stub.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

export default defineConfig({
  publicDir: false, // the site's public files are not part of the library
  resolve: {
    alias: [
      { find: /^\.\/xml-fxp\.js$/, replacement: fileURLToPath(new URL('./src/x3d/xml-fxp.browser.ts', import.meta.url)) },
    ],
  },
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    sourcemap: true,
    minify: true,
    lib: {
      entry: fileURLToPath(new URL('./src/index.ts', import.meta.url)),
      name: 'X3DSVG',
      formats: ['iife'],
      fileName: () => 'x3d-svg.iife.js',
    },
  },
});
