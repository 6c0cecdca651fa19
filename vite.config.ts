// The demo site: index.html (the live viewer), gallery.html (every scene in
// scenes/, each in an <x3d-svg> element from the script-tag bundle; see
// demo/site-plugin.ts), styles.html (scenes in the shaded, flat-region and
// pen-and-ink styles, with their exported files), conformance.html (the NIST conformance gallery,
// which reads the scenes in ../shared/conformance), bench.html (the timing
// table) and api.html (the API reference).
// Relative URLs throughout, so the built site works from any sub-path; in
// the browser x3d-svg parses with DOMParser, so the Node XML front end is
// swapped for its stub as in the script-tag bundle.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { sitePlugin } from './demo/site-plugin.js';

const here = (p: string): string => fileURLToPath(new URL(p, import.meta.url));

export default defineConfig({
  base: './',
  plugins: [sitePlugin(here('.'))],
  resolve: {
    alias: [
      { find: /^\.\/xml-fxp\.js$/, replacement: here('./src/x3d/xml-fxp.browser.ts') },
      { find: /^\.\/text\/font-files\.js$/, replacement: here('./src/text/font-files.browser.ts') },
    ],
  },
  server: { host: '127.0.0.1', port: 5173, fs: { allow: ['.', '../shared/conformance'] } },
  preview: { host: '127.0.0.1', port: 4173 },
  build: {
    outDir: 'dist-site',
    chunkSizeWarningLimit: 2000, // the gallery carries all 220 conformance scenes
    rollupOptions: {
      input: {
        index: here('./index.html'), gallery: here('./gallery.html'), styles: here('./styles.html'), conformance: here('./conformance.html'),
        bench: here('./bench.html'), api: here('./api.html'),
      },
    },
  },
});
