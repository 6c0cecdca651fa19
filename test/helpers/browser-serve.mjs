// Helpers for pages under test and benchmark: serve(root, pages, later) serves
// files below root on 127.0.0.1, plus in-memory pages by path, and answers
// that come when a promise settles (`later`: path → () => Promise<text or async iterable of chunks>); and the one place
// that says where Chromium is and which flags every headless run takes.
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize, resolve } from 'node:path';

const TYPES = {
  '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.x3d': 'model/x3d+xml', '.svg': 'image/svg+xml', '.json': 'application/json', '.map': 'application/json',
};

export async function serve(root, pages = {}, later = {}) {
  const base = resolve(root);
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (later[path] !== undefined) {
      // text, or chunks sent as they come (an async iterable: a page the parser reads in parts)
      later[path]().then(async (text) => {
        res.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'text/plain' });
        if (typeof text === 'string') return res.end(text);
        for await (const chunk of text) res.write(chunk);
        res.end();
      });
      return;
    }
    if (pages[path] !== undefined) {
      res.writeHead(200, { 'content-type': 'text/html' });
      res.end(pages[path]);
      return;
    }
    const file = normalize(join(base, path));
    if (!file.startsWith(base) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404);
      res.end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
    createReadStream(file).pipe(res);
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}`, close: () => new Promise((ok) => server.close(() => ok())) };
}

/** Debian's Chromium, or CHROMIUM_PATH. */
export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** Flags for every headless run: no sandbox, no GPU, no traffic beyond loopback. */
export const FLAGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

/** For timing: no vsync and no frame-rate cap, so frames below 16.7 ms can be seen. */
export const UNTHROTTLED = ['--disable-frame-rate-limit', '--disable-gpu-vsync'];

/** For WebGL pages (X_ITE): software WebGL through SwiftShader instead of no GPU at all. */
export const SWIFTSHADER = FLAGS.filter((f) => f !== '--disable-gpu').concat(['--use-angle=swiftshader', '--enable-unsafe-swiftshader']);

/**
 * A page with X_ITE (its canvas #xite, w × h, on black) and the script-tag
 * bundle, and #ours below it, w × h, for x3d-svg's picture of the same
 * scene; `more`: markup after them.
 */
export function xitePage(w, h, more = '') {
  return `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<script src="/node_modules/x_ite/dist/x_ite.min.js"></script>
<script src="/dist/x3d-svg.iife.js"></script>
<body style="margin:0;background:#000">
<x3d-canvas id="xite" splashScreen="false" notifications="false" contextMenu="false" timings="false"
  style="width:${w}px;height:${h}px;display:block"></x3d-canvas>
<div id="ours" style="width:${w}px;height:${h}px;overflow:hidden"></div>${more}
</body>`;
}
