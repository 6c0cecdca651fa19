// The site build's own Vite plugin, for gallery.html and styles.html:
//   - fills the page's `<!-- scenes -->` marker with one card per file in
//     scenes/ (its name, WorldInfo title and description read from the
//     file), so a new scene shows up without editing the page;
//   - fills styles.html's `<!-- styles -->` marker with the style scenes in
//     the three drawing styles, and writes their exported SVG files
//     (styles/*.svg, by the built renderToString);
//   - serves the script-tag bundles (dist/x3d-svg.iife.js, the travel and
//     styles scripts it loads from beside itself, and their maps) and the
//     glyph data (dist/fonts/) at the site's root in the dev server, and
//     copies them and the scenes into the built site.
// The bundles are made by `npm run build`, which must run first.
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Plugin } from 'vite';
import { SceneState, parseX3D, renderSvg } from '../dist/index.js';

/** The files of dist/ that a page with the script tag needs, by the name it asks for them. */
export const BUNDLES = [
  'x3d-svg.iife.js', 'x3d-svg.iife.js.map', 'x3d-svg.travel.js', 'x3d-svg.travel.js.map', 'x3d-svg.styles.js', 'x3d-svg.styles.js.map',
  'x3d-svg.worker.js', 'x3d-svg.worker.js.map', 'x3d-svg.simplify.js', 'x3d-svg.simplify.js.map',
];

/** Picture size of each scene in the gallery, in CSS pixels. */
const WIDTH = 320;
const HEIGHT = 240;

export interface SceneInfo {
  file: string;
  title: string;
  description: string;
}

const XML_ENTITIES: Record<string, string> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };
const unescapeXml = (s: string): string =>
  s.replace(/&(#x[0-9a-f]+|#\d+|[a-z]+);/gi, (m, e: string) => {
    if (e[0] === '#') return String.fromCodePoint(e[1] === 'x' || e[1] === 'X' ? parseInt(e.slice(2), 16) : Number(e.slice(1)));
    return XML_ENTITIES[e] ?? m;
  });
const escapeHtml = (s: string): string =>
  s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** One attribute's value in the first element of `tag` whose attributes match `where` (a cheap read, not a parse). */
function attribute(text: string, tag: string, name: string, where?: RegExp): string {
  for (const m of text.matchAll(new RegExp(`<${tag}\\b([^>]*)>`, 'g'))) {
    const attrs = m[1]!;
    if (where && !where.test(attrs)) continue;
    const v = new RegExp(`\\b${name}\\s*=\\s*(?:"([^"]*)"|'([^']*)')`).exec(attrs);
    if (v) return unescapeXml(v[1] ?? v[2] ?? '');
  }
  return '';
}

/** A ClassicVRML file's META value for `key` (a cheap read, not a parse). */
function meta(text: string, key: string): string {
  const m = new RegExp(`^META\\s+"${key}"\\s+"((?:[^"\\\\]|\\\\.)*)"`, 'm').exec(text);
  return m ? m[1]!.replace(/\\(.)/g, '$1') : '';
}

/** The scene files of scenes/: XML and ClassicVRML. */
export const isScene = (f: string): boolean => /\.(x3d|x3dv)$/.test(f);

/** The scenes in `dir`, sorted: seed.x3d first, then by name. */
export function readScenes(dir: string): SceneInfo[] {
  return readdirSync(dir)
    .filter(isScene)
    .sort((a, b) => (a === 'seed.x3d' ? -1 : b === 'seed.x3d' ? 1 : a.localeCompare(b)))
    .map((file) => {
      const text = readFileSync(join(dir, file), 'utf8');
      return file.endsWith('.x3dv')
        ? { file, title: meta(text, 'title'), description: meta(text, 'description') }
        : {
          file,
          title: attribute(text, 'WorldInfo', 'title'),
          description: attribute(text, 'meta', 'content', /\bname\s*=\s*["']description["']/),
        };
    });
}

/** A card: the element to show (kept in a template until the card nears the viewport), and its caption. */
function card(s: SceneInfo): string {
  const src = `./scenes/${encodeURIComponent(s.file)}`;
  const fallback = s.description ? `<p>${escapeHtml(s.description)}</p>` : '';
  return `<figure class="card scene" data-scene="${escapeHtml(s.file)}">
  <div class="slot" style="width:${WIDTH}px;height:${HEIGHT}px"><template><x3d-svg src="${src}" toolbar width="${WIDTH}" height="${HEIGHT}">${fallback}</x3d-svg></template></div>
  <figcaption><a href="${src}"><code>${escapeHtml(s.file)}</code></a>${s.title ? ` <span class="title">${escapeHtml(s.title)}</span>` : ''}${s.description ? `<br><span class="description">${escapeHtml(s.description)}</span>` : ''}</figcaption>
</figure>`;
}

/** The gallery's body: the examples, then the timing table's scenes. */
export function galleryHtml(scenes: readonly SceneInfo[]): string {
  const timing = scenes.filter((s) => s.file.startsWith('timing-'));
  const examples = scenes.filter((s) => !s.file.startsWith('timing-'));
  const section = (id: string, heading: string, note: string, list: readonly SceneInfo[]): string => list.length === 0 ? '' : `
<section aria-labelledby="${id}">
<h2 id="${id}">${heading}</h2>
<p class="note">${note}</p>
<div class="scene-grid">
${list.map(card).join('\n')}
</div>
</section>`;
  return `<p class="count">${scenes.length} scenes.</p>`
    + section('examples', 'Examples', 'What x3d-svg draws today: primitives, meshes, lights, hatching, intersecting shapes.', examples)
    + section('timing', 'The timing table', 'The scenes of the original translator\'s timing table, 32 to 672 polygons at its own tessellation (here at x3d-svg\'s default one).', timing);
}

/** The scenes styles.html shows in every drawing style, and the size of their exported files. */
export const STYLE_SCENES = ['seed.x3d', 'golf.x3d', 'hatching.x3d', 'textures.x3d'];
const STYLES = [
  ['shaded', 'Shaded (the default)'], ['regions', 'Flat regions'], ['pen-and-ink', 'Pen and ink'],
] as const;
const EXPORT_WIDTH = 640, EXPORT_HEIGHT = 480;

/** An exported file's name: the scene's, then the style. */
export const exportName = (file: string, style: string): string => `styles/${file.replace(/\.x3d$/, '')}.${style}.svg`;

/** The exported SVGs of the style scenes, as renderToString writes them. */
export function styleExports(scenesDir: string): { name: string; svg: string; bytes: number; elements: number }[] {
  const out = [];
  for (const file of STYLE_SCENES) {
    const text = readFileSync(join(scenesDir, file), 'utf8');
    for (const [style] of STYLES) {
      // an exported file sits in styles/: its images are where the scene's are, in scenes/
      const state = new SceneState(parseX3D(text, { file }));
      for (const image of state.textures) if (image.href && !/^[a-z][\w+.-]*:/i.test(image.href)) image.href = `../scenes/${image.href}`;
      const { svg } = renderSvg(state, { style, width: EXPORT_WIDTH, height: EXPORT_HEIGHT });
      out.push({ name: exportName(file, style), svg, bytes: Buffer.byteLength(svg), elements: (svg.match(/<(polygon|path|linearGradient|pattern)\b/g) ?? []).length });
    }
  }
  return out;
}

/** styles.html's body: per scene, one live element per style, and links to the exported files. */
export function stylesHtml(scenes: readonly SceneInfo[], exports: ReturnType<typeof styleExports>): string {
  const rows = STYLE_SCENES.map((file) => {
    const s = scenes.find((x) => x.file === file);
    const src = `./scenes/${encodeURIComponent(file)}`;
    const figures = STYLES.map(([style, label]) => {
      const e = exports.find((x) => x.name === exportName(file, style))!;
      return `<figure class="card scene" data-scene="${escapeHtml(file)}" data-drawing="${style}">
  <div class="slot" style="width:${WIDTH}px;height:${HEIGHT}px"><template><x3d-svg src="${src}" drawing="${style}" toolbar width="${WIDTH}" height="${HEIGHT}"></x3d-svg></template></div>
  <figcaption>${label}: <a href="./${e.name}" download>${escapeHtml(e.name.slice(7))}</a> (${(e.bytes / 1024).toFixed(1)} kB, ${e.elements} elements, ${EXPORT_WIDTH} × ${EXPORT_HEIGHT})</figcaption>
</figure>`;
    }).join('\n');
    return `<section aria-labelledby="style-${escapeHtml(file)}">
<h2 id="style-${escapeHtml(file)}"><a href="${src}"><code>${escapeHtml(file)}</code></a>${s?.title ? ` ${escapeHtml(s.title)}` : ''}</h2>
<div class="scene-grid">
${figures}
</div>
</section>`;
  });
  return rows.join('\n');
}

export function sitePlugin(root: string): Plugin {
  const scenesDir = join(root, 'scenes');
  const dist = join(root, 'dist');
  return {
    name: 'x3d-svg-site',
    transformIndexHtml(html) {
      if (html.includes('<!-- styles -->')) return html.replace('<!-- styles -->', stylesHtml(readScenes(scenesDir), styleExports(scenesDir)));
      return html.includes('<!-- scenes -->') ? html.replace('<!-- scenes -->', galleryHtml(readScenes(scenesDir))) : html;
    },
    configureServer(server) {
      // the dev server answers the same URLs as the built site; /scenes/ is already the project's folder
      server.middlewares.use((req, res, next) => {
        const name = (req.url ?? '').split(/[?#]/)[0]!.replace(/^\//, '');
        if (name.startsWith('styles/') && name.endsWith('.svg')) {
          const e = styleExports(scenesDir).find((x) => x.name === name);
          if (!e) return next();
          res.setHeader('content-type', 'image/svg+xml');
          res.end(e.svg);
          return;
        }
        // glyph data for Text: beside the bundles, and where the source modules look for it (../fonts/ from src/text/)
        const font = /^(?:src\/)?fonts\/([a-z]+-[a-z]+\.json)$/.exec(name);
        if (font && existsSync(join(dist, 'fonts', font[1]!))) {
          res.setHeader('content-type', 'application/json');
          res.end(readFileSync(join(dist, 'fonts', font[1]!)));
          return;
        }
        if (!BUNDLES.includes(name)) return next();
        const file = join(dist, name);
        if (!existsSync(file)) {
          res.statusCode = 404;
          res.end(`dist/${name} is not built yet: run npm run build`);
          return;
        }
        res.setHeader('content-type', name.endsWith('.map') ? 'application/json' : 'text/javascript');
        res.end(readFileSync(file));
      });
    },
    generateBundle() {
      for (const name of BUNDLES) {
        const file = join(dist, name);
        if (!existsSync(file)) this.error(`dist/${name} is missing: run npm run build before npm run build:site`);
        this.emitFile({ type: 'asset', fileName: name, source: readFileSync(file) });
      }
      // the glyph data Text is drawn with, beside the bundles (and ../fonts/ from the site's assets/)
      const fonts = join(dist, 'fonts');
      if (!existsSync(fonts)) this.error('dist/fonts is missing: run npm run build before npm run build:site');
      for (const file of readdirSync(fonts).filter((f) => f.endsWith('.json'))) {
        this.emitFile({ type: 'asset', fileName: `fonts/${file}`, source: readFileSync(join(fonts, file)) });
      }
      for (const { file } of readScenes(scenesDir)) {
        this.emitFile({ type: 'asset', fileName: `scenes/${file}`, source: readFileSync(join(scenesDir, file)) });
      }
      // the files the scenes inline
      const parts = join(scenesDir, 'parts');
      if (existsSync(parts)) {
        for (const file of readdirSync(parts).filter((f) => f.endsWith('.x3d'))) {
          this.emitFile({ type: 'asset', fileName: `scenes/parts/${file}`, source: readFileSync(join(parts, file)) });
        }
      }
      // the images the scenes' textures name
      const images = join(scenesDir, 'images');
      if (existsSync(images)) {
        for (const file of readdirSync(images).filter((f) => /\.(png|jpe?g|gif|svg|webp)$/i.test(f))) {
          this.emitFile({ type: 'asset', fileName: `scenes/images/${file}`, source: readFileSync(join(images, file)) });
        }
      }
      for (const e of styleExports(scenesDir)) this.emitFile({ type: 'asset', fileName: e.name, source: e.svg });
    },
  };
}
