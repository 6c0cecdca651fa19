// The pictures a refactoring must leave as they are: every scene in scenes/
// and every fourth NIST conformance scene, drawn in each style by
// renderToString and by a Viewer into a DOM, and the scenes of scenes/ with
// more renderer settings (VARIANTS), each reduced to a SHA-256 of its SVG
// text. Used with any build of the library (the module object `x3dsvg`):
// scripts/picture-hashes.mjs writes the hashes of one build into
// test/fixtures/pictures.json, and test/pictures.test.ts holds the sources
// against them.
import { createHash } from 'node:crypto';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

/** The scene of a file with the local files its Inlines name read in (builds that have loadInlinesSync). */
export function sceneOf(x3dsvg, text, file) {
  const scene = x3dsvg.parseX3D(text, { parser: 'xml', file });
  if (!x3dsvg.loadInlinesSync) return scene;
  return x3dsvg.loadInlinesSync(scene, (url) => {
    if (!url.startsWith('file:')) throw new Error('local files only');
    return readFileSync(fileURLToPath(url), 'utf8');
  }, { parser: 'xml', base: pathToFileURL(resolve(file)).href });
}

export const STYLES = ['shaded', 'regions', 'pen-and-ink'];
/** More renderer settings, drawn for the scenes of scenes/ in the shaded style (each named in the key). */
export const VARIANTS = {
  painter: { visibility: 'painter' },
  flat: { shading: 'flat', seamOverlap: 0 },
  'seed-overlap-2': { tessellation: 'seed', seamOverlap: 2 },
  'precision-3': { precision: 3, shadingTolerance: 0.5 },
};
export const WIDTH = 240, HEIGHT = 180;

/** The scene files drawn, in a fixed order: scenes/*.x3d, then every fourth conformance scene. */
export function pictureFiles(conformance = process.env.X3D_CONFORMANCE ?? '../shared/conformance') {
  const files = readdirSync('scenes').filter((f) => f.endsWith('.x3d')).sort().map((f) => join('scenes', f));
  const nist = [];
  const walk = (d) => {
    for (const f of readdirSync(d).sort()) {
      const p = join(d, f);
      if (statSync(p).isDirectory()) walk(p);
      else if (p.endsWith('.x3d')) nist.push(p);
    }
  };
  try { walk(conformance); } catch { /* no conformance scenes here */ }
  return files.concat(nist.filter((_, i) => i % 4 === 0));
}

const sha = (s) => createHash('sha256').update(s).digest('hex').slice(0, 24);

/**
 * { "file style": hash } for renderToString, and "file style dom" for a
 * Viewer's <svg> (when `document` is given: a DOM to draw into).
 */
export async function pictureHashes(x3dsvg, files, document) {
  const out = {};
  const draw = (scene, options) => {
    try {
      if (typeof scene === 'string') throw new Error(scene);
      return x3dsvg.renderToString(scene, { parser: 'xml', width: WIDTH, height: HEIGHT, ...options });
    } catch (e) {
      return `error: ${e.message}`;
    }
  };
  for (const f of files) {
    const text = readFileSync(f, 'utf8');
    const name = f.replace(/^.*?(scenes|conformance)\//, '$1/');
    let scene;
    try {
      scene = sceneOf(x3dsvg, text, f);
    } catch (e) {
      scene = e.message;
    }
    for (const style of STYLES) {
      out[`${name} ${style}`] = sha(draw(scene, { style }));
      // a scene of its own: a Viewer plays the scene's animation, which changes its nodes' fields
      if (document) out[`${name} ${style} dom`] = await domHash(x3dsvg, document, typeof scene === 'string' ? scene : sceneOf(x3dsvg, text, f), name, style);
    }
    if (!name.startsWith('scenes/')) continue;
    for (const [variant, options] of Object.entries(VARIANTS)) out[`${name} shaded ${variant}`] = sha(draw(scene, options));
  }
  return out;
}

/** A Viewer's <svg> after loading the scene, as a hash. */
async function domHash(x3dsvg, document, text, name, style) {
  const host = document.createElement('div');
  document.body.appendChild(host);
  let v;
  try {
    if (typeof text === 'string') throw new Error(text);
    v = new x3dsvg.Viewer(host, { width: WIDTH, height: HEIGHT, style, adaptive: false, interactive: false, parser: 'xml', inlines: false });
    await v.styleReady;
    v.load(text, { file: name });
    // the live writer's ids carry a tag of the page and a count of writers
    // (a page makes an image's url absolute against its own address, which differs from page to page: the file's name stays)
    return sha(host.innerHTML.replace(/x3dsvg[a-z0-9]+-\d+-/g, 'x3dsvg-').replace(/ href="[^"#][^"]*\//g, ' href="'));
  } catch (e) {
    return sha(`error: ${e.message}`);
  } finally {
    v?.destroy();
    host.remove();
  }
}
