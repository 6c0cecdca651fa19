// Textures: how close x3d-svg's textured pictures come to an independent
// X3D browser, what the perspective pieces cost for the error they leave,
// and how textured scenes drag. In Debian's headless Chromium, one run:
//
//   1. against X_ITE (WebGL through SwiftShader, StraightenHorizon off): the
//      NIST conformance scenes that use ImageTexture (their image, vts.jpg,
//      is not in the corpus: a stand-in grid of the same name is made) and
//      scenes of our own — a checkerboard floor running to the horizon (the
//      hard case for affine pieces), the primitives' default mappings, a
//      TextureTransform, a PixelTexture, an ElevationGrid, a Background's
//      panorama. Each also without its textures, as a baseline: what the
//      texture adds to the difference is the texture's own.
//   2. the floor at each textureTolerance: pieces, the largest miss where a
//      piece shows (sampled against the exact ray–plane mapping), the
//      compute time, the SVG's size and Chromium's time to show it.
//   3. a textured cube, sphere, terrain and the floor dragged in a Viewer
//      beside the same scenes untextured (frames/s, polygons, elements).
//
//   npm run bench:textures [-- --write]
import { copyFileSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { dirname, join } from 'node:path';
import { PNG } from 'pngjs';
import { chromium } from 'playwright-core';
import { Renderer, SceneState, cameraFor, parseX3D, renderSvg } from '../dist/index.js';
import { placeImages } from '../dist/ui/images.js';
import { CHROMIUM, SWIFTSHADER, serve, xitePage } from '../test/helpers/browser-serve.mjs';
import { floorMiss } from '../test/helpers/textures.mjs';
import { dragInPage } from './drag.mjs';
import { writeResults, writeSection } from './report.mjs';

const W = 320, H = 240;
const TMP = '.bench-tmp/textures';
mkdirSync(TMP, { recursive: true });
for (const f of readdirSync('scenes/images')) copyFileSync(`scenes/images/${f}`, `${TMP}/${f}`);

// the stand-in for the conformance scenes' vts.jpg: a smooth PNG (browsers read an image by its bytes, not its name)
{
  const S = 128, png = new PNG({ width: S, height: S });
  for (let y = 0; y < S; y++) {
    for (let x = 0; x < S; x++) {
      // smooth, with nothing finer than the scenes show it (an image minified is filtered differently by each browser)
      const o = (y * S + x) * 4, bump = 40 * Math.sin((x / S) * Math.PI * 3) * Math.sin((y / S) * Math.PI * 2);
      png.data[o] = x * 2; png.data[o + 1] = 255 - y * 2; png.data[o + 2] = Math.round(120 + bump); png.data[o + 3] = 255;
    }
  }
  mkdirSync(`${TMP}/conformance`, { recursive: true });
  writeFileSync(`${TMP}/conformance/vts.jpg`, PNG.sync.write(png));
}

const x3d = (body) => `<X3D profile="Interchange" version="3.3"><Scene>${body}</Scene></X3D>`;
const FLOOR_VIEW = '<Viewpoint position="0 1.5 6" orientation="1 0 0 -0.15" fieldOfView="0.9"/>';
// the image times a white diffuse colour: X3D 3.3's rule (the image replaces the diffuse colour) and X_ITE's (X3D 4's: it
// multiplies it) draw the same picture, so what differs is the mapping; the default-Material row shows the two rules apart
const WHITE = `<Material diffuseColor="1 1 1"/>`;
const floor = (texture) => `${FLOOR_VIEW}<Shape><Appearance>${WHITE}${texture}</Appearance>
<IndexedFaceSet solid="false" coordIndex="0 1 2 3 -1"><Coordinate point="-50 0 50 50 0 50 50 0 -50 -50 0 -50"/>
<TextureCoordinate point="0 0 1 0 1 1 0 1"/></IndexedFaceSet></Shape>`;
// the checker's hard edges show the mapping at every square's corner, and how each browser filters an edge; the smooth
// image (nothing finer than a quarter of it) shows where the texture lands, whatever the filtering
const CHECKER = `<ImageTexture url='"checker.png"'/>`, GRID = `<ImageTexture url='"smooth.png"'/>`;
const prim = (geometry, texture, material = WHITE) => `<Viewpoint position="0 0.6 4.2" orientation="1 0 0 -0.12"/>
<Transform rotation="0 1 0 0.6"><Shape><Appearance>${material}${texture}</Appearance>${geometry}</Shape></Transform>`;
const TERRAIN = readFileSync('scenes/textures.x3d', 'utf8').match(/<ElevationGrid[\s\S]*?\/>/)[0];
const OWN = {
  'checkerboard floor to the horizon': floor(`${CHECKER}<TextureTransform scale="20 20"/>`),
  'box, checker': prim('<Box/>', CHECKER),
  'box, checker, default Material': prim('<Box/>', CHECKER, '<Material/>'),
  'sphere, smooth image': prim('<Sphere/>', GRID),
  'cylinder, smooth image': prim('<Cylinder/>', GRID),
  'cone, smooth image': prim('<Cone/>', GRID),
  'TextureTransform on a box': prim('<Box/>', `${GRID}<TextureTransform center="0.5 0.5" rotation="0.5" scale="2 1.5" translation="0.1 0"/>`),
  'PixelTexture on a box': prim('<Box/>', '<PixelTexture image="2 2 3 0xFF0000 0x00FF00 0x0000FF 0xFFFF00"/>'),
  'ElevationGrid terrain': `<Viewpoint position="4 6 14" orientation="1 0 0 -0.4"/><Shape><Appearance>${WHITE}<ImageTexture url='"terrain.png"'/></Appearance>${TERRAIN}</Shape>`,
  'Background panorama': `<Viewpoint position="0 0 0" orientation="-0.3 1 0 0.8" fieldOfView="1.6"/><Background frontUrl='"smooth.png"' leftUrl='"checker.png"' rightUrl='"terrain.png"' topUrl='"smooth.png"' bottomUrl='"checker.png"' backUrl='"smooth.png"'/>`,
};
const untextured = (text) => text.replace(/<(ImageTexture|PixelTexture|TextureTransform)\b[^>]*\/>/g, '').replace(/ (front|back|left|right|top|bottom)Url='[^']*'/g, '');

// the scenes as files beside their images (X_ITE reads them by url, relative to themselves)
const rows = [];
for (const [name, body] of Object.entries(OWN)) {
  const file = `${TMP}/${name.replace(/[^a-z]+/gi, '-')}.x3d`;
  writeFileSync(file, x3d(body));
  writeFileSync(file.replace('.x3d', '-plain.x3d'), untextured(x3d(body)));
  rows.push({ name, file, group: 'own' });
}
const INDEX = readFileSync('../shared/conformance/INDEX.tsv', 'utf8');
for (const rel of INDEX.split('\n').map((l) => l.split('\t')[0]).filter((p) => p && p.endsWith('.x3d'))) {
  const text = readFileSync(`../shared/conformance/${rel}`, 'utf8');
  if (!/<ImageTexture/.test(text) || !/vts\.jpg/.test(text)) continue;
  const file = `${TMP}/conformance/${rel}`;
  mkdirSync(dirname(file), { recursive: true });
  // a textured Appearance's Material white (see WHITE)
  writeFileSync(file, text.replace(/<Appearance>[\s\S]*?<\/Appearance>/g, (a) => (/ImageTexture/.test(a) && !/diffuseColor/.test(a) ? a.replace(/<Material\b/, `<Material diffuseColor='1 1 1'`) : a)));
  writeFileSync(file.replace('.x3d', '-plain.x3d'), untextured(readFileSync(file, 'utf8')));
  rows.push({ name: rel, file, group: 'conformance' });
}

// X_ITE's canvas and our picture under it, each W × H, and a host for the Viewer
const PAGE = xitePage(W, H, '<div id="host"></div>');
const site = await serve('.', { '/textures.html': PAGE });
const browser = await chromium.launch({ executablePath: CHROMIUM, args: SWIFTSHADER });
const page = await browser.newPage({ viewport: { width: 700, height: 1000 } });
page.on('pageerror', (e) => { console.error(String(e)); process.exitCode = 1; });
await page.goto(`${site.url}/textures.html`);
await page.waitForFunction(() => document.getElementById('xite').browser);
await page.evaluate(() => document.getElementById('xite').browser.setBrowserOption('StraightenHorizon', false));
const decode = (b) => PNG.sync.read(b).data;

/** Our SVG of a file, its images referenced by absolute urls on the site. */
function ourSvg(file, options = {}) {
  const state = new SceneState(parseX3D(readFileSync(file, 'utf8'), { parser: 'xml' }));
  placeImages(state, `${site.url}/${file}`);
  return renderSvg(state, { width: W, height: H, ...options });
}

/** An element's place on the page, W × H from its corner (a screenshot of the page there: an element's own waits for it to stand still). */
async function box(selector) {
  const b = await page.locator(selector).boundingBox();
  return { x: b.x, y: b.y, width: W, height: H };
}

/** X_ITE's picture of a file and ours, as RGBA, after their images have loaded. */
async function pictures(file) {
  await page.evaluate(async (u) => {
    await document.getElementById('xite').browser.loadURL(new X3D.MFString(u));
  }, `/${file}`);
  await page.waitForTimeout(700);
  const xite = decode(await page.screenshot({ clip: await box('#xite') }));
  const { svg } = ourSvg(file);
  await page.evaluate(async (s) => {
    const host = document.getElementById('ours');
    host.innerHTML = s;
    await Promise.all([...host.querySelectorAll('image')].map((img) => new Promise((r) => {
      const probe = new Image();
      probe.onload = probe.onerror = r;
      probe.src = img.getAttribute('href');
    })));
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  }, svg);
  return { xite, ours: decode(await page.screenshot({ clip: await box('#ours') })) };
}

/** Mean |ΔRGB| (0–255) over the pixels either picture covers (not black), and the share of them off by more than 20. */
function differ(a, b) {
  let union = 0, off = 0, sum = 0;
  for (let i = 0; i < W * H; i++) {
    const ca = a[i * 4] > 8 || a[i * 4 + 1] > 8 || a[i * 4 + 2] > 8, cb = b[i * 4] > 8 || b[i * 4 + 1] > 8 || b[i * 4 + 2] > 8;
    if (!ca && !cb) continue;
    union++;
    const d = (Math.abs(a[i * 4] - b[i * 4]) + Math.abs(a[i * 4 + 1] - b[i * 4 + 1]) + Math.abs(a[i * 4 + 2] - b[i * 4 + 2])) / 3;
    sum += d;
    if (d > 20) off++;
  }
  return { mean: union ? sum / union : 0, off: union ? off / union : 0 };
}

// --rows='name|name': only those scenes, and no other part (to look at a few; not for --write); --save: the pictures to test-output/textures/
const ONLY = process.argv.find((a) => a.startsWith('--rows='))?.slice(7).split('|');
const SAVE = process.argv.includes('--save');
if (SAVE) mkdirSync('test-output/textures', { recursive: true });
const save = (name, rgba) => {
  const png = new PNG({ width: W, height: H });
  png.data = Buffer.from(rgba);
  writeFileSync(`test-output/textures/${name.replace(/[^a-z0-9]+/gi, '-')}.png`, PNG.sync.write(png));
};
/**
 * Whether the two browsers' rules for the image's colour draw the scene differently: a textured shape whose diffuse
 * colour is not white, or whose geometry has colours (X3D 3.3: the image replaces them, which x3d-svg follows;
 * X3D 4 and X_ITE: it multiplies them).
 */
function ruleDiffers(file) {
  const text = readFileSync(file, 'utf8');
  const looks = text.match(/<Shape\b[\s\S]*?<\/Shape>/g) ?? [];
  return looks.some((shape) => /<(ImageTexture|PixelTexture)\b/.test(shape)
    && (/<Color(RGBA)?\b/.test(shape) || !/<Material\b[^>]*diffuseColor=['"]1 1 1['"]/.test(shape)) && /<Material\b/.test(shape));
}

const accuracy = [];
for (const r of rows) {
  if (ONLY && !ONLY.includes(r.name)) continue;
  const textured = await pictures(r.file);
  if (SAVE) { save(`${r.name}-ours`, textured.ours); save(`${r.name}-xite`, textured.xite); }
  const plain = await pictures(r.file.replace('.x3d', '-plain.x3d'));
  accuracy.push({ ...r, textured: differ(textured.ours, textured.xite), plain: differ(plain.ours, plain.xite), rule: ruleDiffers(r.file) });
  console.error(`${r.name}: ${accuracy.at(-1).textured.mean.toFixed(2)} (untextured ${accuracy.at(-1).plain.mean.toFixed(2)})`);
}

if (ONLY) { await browser.close(); await site.close(); process.exit(0); }

// 2. the floor, tolerance by tolerance
const FLOOR_FILE = rows[0].file;
const pareto = [];
const floorState = new SceneState(parseX3D(readFileSync(FLOOR_FILE, 'utf8'), { parser: 'xml' }));
placeImages(floorState, `${site.url}/${FLOOR_FILE}`);
for (const tolerance of [0.125, 0.25, 0.5, 1, 2, 4, 8, 16]) {
  const r = new Renderer(floorState, { textureTolerance: tolerance });
  const times = [];
  for (let k = 0; k < 7; k++) {
    r.invalidate();
    const t0 = performance.now();
    r.render(cameraFor(floorState), 640, 480);
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  const error = floorMiss(r.frame, 640, 480, { eye: [0, 1.5, 6], tilt: -0.15, fov: 0.9, repeat: 20 }).worst, pieces = r.frame.stats.texturePieces;
  const { svg } = renderSvg(floorState, { width: 640, height: 480, textureTolerance: tolerance });
  const show = await page.evaluate(async (s) => {
    const host = document.getElementById('ours');
    const ms = [];
    for (let k = 0; k < 5; k++) {
      host.innerHTML = '';
      await new Promise((r) => requestAnimationFrame(r));
      const t0 = performance.now();
      host.innerHTML = s;
      await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
      ms.push(performance.now() - t0);
    }
    return ms.sort((a, b) => a - b)[2];
  }, svg);
  pareto.push({ tolerance, pieces, error, computeMs: times[3], bytes: svg.length, showMs: show });
  console.error(`tolerance ${tolerance}: ${pieces} pieces, ${error.toFixed(3)} px`);
}

// 3. dragging, textured beside untextured, in alternating rounds
const DRAGS = {
  'textured cube': readFileSync(rows.find((r) => r.name === 'box, checker').file, 'utf8'),
  'textured sphere': readFileSync(rows.find((r) => r.name === 'sphere, smooth image').file, 'utf8'),
  'textured terrain': readFileSync(rows.find((r) => r.name === 'ElevationGrid terrain').file, 'utf8'),
  'checkerboard floor': readFileSync(FLOOR_FILE, 'utf8'),
};
const absolute = (text) => text.replace(/url='"([^"]+)"'/g, (_, u) => `url='"${site.url}/${TMP}/${u}"'`);
const drags = [];
for (const [name, text] of Object.entries(DRAGS)) {
  const best = { textured: null, plain: null };
  for (let round = 0; round < 2; round++) {
    for (const kind of ['textured', 'plain']) {
      const t = kind === 'textured' ? absolute(text) : untextured(text);
      const { later } = await page.evaluate(dragInPage, [t, {}, 2500]);
      if (!best[kind] || later.fps > best[kind].fps) best[kind] = later;
    }
  }
  drags.push({ name, ...best });
  console.error(`${name}: ${best.textured.fps.toFixed(1)} fps textured, ${best.plain.fps.toFixed(1)} untextured`);
}

const version = browser.version();
await browser.close();
await site.close();

const f = (v, d = 2) => v.toFixed(d);
const pct = (v) => `${(v * 100).toFixed(1)} %`;
const accuracyTable = (group) => [
  '| scene | textured: mean \\|ΔRGB\\| | off by > 20 | untextured: mean \\|ΔRGB\\| | off by > 20 |',
  '|---|---:|---:|---:|---:|',
  ...accuracy.filter((r) => r.group === group).map((r) => `| ${r.name}${r.rule ? ' †' : ''} | ${f(r.textured.mean)} | ${pct(r.textured.off)} | ${f(r.plain.mean)} | ${pct(r.plain.off)} |`),
].join('\n');
const mean = (group, k) => { const a = accuracy.filter((r) => r.group === group && !r.rule); return a.reduce((s, r) => s + r[k].mean, 0) / a.length; };
const report = [
  `Machine: ${cpus()[0]?.model ?? 'unknown'} × ${cpus().length}, Node ${process.version}, headless Chromium ${version} (Debian; X_ITE through SwiftShader). \`npm run bench:textures\`.`,
  '',
  `**Against X_ITE**, ${W}×${H}, the same Chromium drawing both: mean |ΔRGB| (0–255) over the pixels either picture covers, and the share of them off by more than 20. Each scene also without its textures (the material alone): the difference the texture adds is the step from that column to the first. Own scenes:`,
  '',
  accuracyTable('own'),
  '',
  `The NIST conformance scenes with ImageTexture (their vts.jpg stood in for by a grid image of the same name):`,
  '',
  accuracyTable('conformance'),
  '',
  `† The two rules for the image's colour differ there: X3D 3.3 says an RGB image replaces the diffuse colour (and a Color node's), which x3d-svg follows; X_ITE multiplies them, as X3D 4 does. The scenes of our own give their textured shapes a white diffuse colour, where the two rules agree, but for the one row that shows the difference; the conformance scenes' textured Materials without a diffuseColor are made white the same way.`,
  '',
  `Means over the rows without †: own scenes ${f(mean('own', 'textured'))} textured against ${f(mean('own', 'plain'))} untextured; conformance ${f(mean('conformance', 'textured'))} against ${f(mean('conformance', 'plain'))}.`,
  '',
  `**Perspective pieces, error against cost**: the checkerboard floor at 640×480 at each \`textureTolerance\`. Error: the largest miss, in pixels, between where a piece's affine map puts the texture and where the exact projection does, sampled where each piece shows (every 7.7 × 1.3 px). Compute: \`Renderer.render\`, median of 7. Show: Chromium taking the SVG text into the page until the next frame, median of 5.`,
  '',
  '| tolerance (px) | pieces | largest error (px) | compute (ms) | SVG (kB) | show (ms) |',
  '|---:|---:|---:|---:|---:|---:|',
  ...pareto.map((p) => `| ${p.tolerance} | ${p.pieces} | ${f(p.error, 3)} | ${f(p.computeMs, 1)} | ${f(p.bytes / 1024, 0)} | ${f(p.showMs, 1)} |`),
  '',
  `**Dragging** (bench/drag.mjs: a Viewer at 640×480 with adaptive quality, as shipped, one 3-px pointer move per animation frame, 2.5 s, the later of two drags, the better of 2 rounds, textured and untextured alternating): frames per second; the elements of the last draft frame (textures cut within 4–64 × the tolerance) and of the full-quality frame after it; settle: from letting go to that frame on screen.`,
  '',
  '| scene | textured fps | elements (draft / full) | settle (ms) | untextured fps | elements (draft / full) | settle (ms) |',
  '|---|---:|---:|---:|---:|---:|---:|',
  ...drags.map((d) => `| ${d.name} | ${f(d.textured.fps, 1)} | ${d.textured.draftElements} / ${d.textured.fullElements} | ${f(d.textured.settle, 0)} | ${f(d.plain.fps, 1)} | ${d.plain.draftElements} / ${d.plain.fullElements} | ${f(d.plain.settle, 0)} |`),
].join('\n');
console.log(report);
if (process.argv.includes('--write')) {
  writeSection('BENCHMARKS.md', 'textures', report);
  writeResults('textures', { accuracy, pareto, drags, version });
}
