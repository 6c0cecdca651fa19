// Two references for x3d-svg's pictures, and how far apart all three are:
//   analytic  test/reference/raycast.mjs (exact primitives, per-sample lighting)
//   X_ITE     an independent X3D browser (WebGL), in Debian's headless Chromium
//             with SwiftShader, rendering the same file at the same size
//   x3d-svg   our SVG, drawn by the same Chromium
// Where X_ITE and the analytic reference agree and we differ, the difference
// is ours; where the two references differ from each other, it is a matter
// of convention (how each shades, samples and anti-aliases).
//
//   npm run bench:reference [-- --write]
import { mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { PNG } from 'pngjs';
import { chromium } from 'playwright-core';
import { Renderer, SceneState, cameraFor, parseX3D } from '../dist/index.js';
import { rotateInto } from '../dist/math/quat.js';
import { raycast } from '../test/reference/raycast.mjs';
import { CHROMIUM, SWIFTSHADER, serve, xitePage } from '../test/helpers/browser-serve.mjs';
import { writeSection } from './report.mjs';

const W = 320, H = 240;
const SCENES = ['seed.x3d', 'timing-spheres-10-cone.x3d', 'golf.x3d', 'interlocking-bars.x3d', 'pierced-box.x3d', 'creased-and-smooth.x3d', 'vertex-colors.x3d', 'point-and-spot-lights.x3d', 'extrusion.x3d'];

const PAGE = xitePage(W, H);

// Backgrounds: the sky and ground against the spec's formula (colour linear in the angle from the zenith), and X_ITE
const SKY = 'skyColor="0 0.1 0.5, 0.3 0.5 0.9, 0.9 0.9 1" skyAngle="1.2 1.57" groundColor="0.1 0.2 0.05, 0.3 0.4 0.2, 0.6 0.55 0.4" groundAngle="0.9 1.5"';
const SKY_ONLY = 'skyColor="1 1 0.6, 0.2 0.6 1, 0.9 0.3 0.1, 0.1 0 0.2" skyAngle="0.8 1.9 2.6"';
const bg = (background, viewpoint, around = '') => `<X3D version="4.0"><Scene><Viewpoint ${viewpoint}/>${
  around ? `<Transform ${around}><Background ${background}/></Transform>` : `<Background ${background}/>`}</Scene></X3D>`;
const BACKGROUNDS = {
  'level, a little up': bg(SKY, 'orientation="1 0 0 0.25"'),
  'down, rolled, wide': bg(SKY, 'orientation="0.6 0.2 0.3 -1.2" fieldOfView="1.4"'),
  'up near the zenith': bg(SKY, 'orientation="1 0.2 0 1.3" fieldOfView="1.2"'),
  'sky below the horizon, very wide, rolled': bg(SKY_ONLY, 'orientation="0.3 0.1 1 0.7" fieldOfView="2.6"'),
  'turned by its Transform': bg(SKY, 'orientation="0 1 0 0.5"', 'rotation="0.2 0 1 0.6"'),
};
// files of their own, so that X_ITE reads them as X3D (the page routes answer as HTML)
const slug = (name) => `/.bench-tmp/bg-${name.replace(/[^a-z]+/g, '-')}.x3d`;
mkdirSync('.bench-tmp', { recursive: true });
for (const [name, text] of Object.entries(BACKGROUNDS)) writeFileSync(`.${slug(name)}`, text);

const site = await serve('.', { '/reference.html': PAGE });
const browser = await chromium.launch({ executablePath: CHROMIUM, args: SWIFTSHADER });
const page = await browser.newPage({ viewport: { width: W + 20, height: 2 * H + 20 } });
page.on('pageerror', (e) => { console.error(String(e)); process.exitCode = 1; });
await page.goto(`${site.url}/reference.html`);
await page.waitForFunction(() => document.getElementById('xite').browser);
// X_ITE levels a Viewpoint's roll unless told not to
await page.evaluate(() => document.getElementById('xite').browser.setBrowserOption('StraightenHorizon', false));

const decode = (buffer) => PNG.sync.read(buffer).data;

/**
 * Mean |ΔRGB| (0–255) over pixels either picture covers, and the share
 * covered by only one. Coverage is read the same way from all three
 * pictures: a pixel not black (so a surface lit to black counts as background
 * in every one of them).
 */
function differ(a, b) {
  let union = 0, only = 0, sum = 0;
  for (let i = 0; i < W * H; i++) {
    const ca = a[i * 4] > 8 || a[i * 4 + 1] > 8 || a[i * 4 + 2] > 8;
    const cb = b[i * 4] > 8 || b[i * 4 + 1] > 8 || b[i * 4 + 2] > 8;
    if (!ca && !cb) continue;
    union++;
    if (ca !== cb) only++;
    sum += (Math.abs(a[i * 4] - b[i * 4]) + Math.abs(a[i * 4 + 1] - b[i * 4 + 1]) + Math.abs(a[i * 4 + 2] - b[i * 4 + 2])) / 3;
  }
  return { mean: union ? sum / union : 0, only: union ? only / union : 0 };
}

// --held-out: only the scenes of bench/held-out, which the renderer was not tuned on (and --save: their pictures to test-output/held-out/)
const HELD_OUT_ONLY = process.argv.includes('--held-out'), SAVE = process.argv.includes('--save');
// --options='{"seamOverlap":0}': render options for x3d-svg's held-out pictures (to see what a setting does to the figures; not for --write)
const OPTIONS = JSON.parse(process.argv.find((a) => a.startsWith('--options='))?.slice(10) ?? '{}');
if (Object.keys(OPTIONS).length > 0 && process.argv.includes('--write')) throw new Error('--options is for looking, not for --write');
const rows = [];
for (const file of HELD_OUT_ONLY ? [] : SCENES) {
  await page.evaluate(async (url) => {
    const canvas = document.getElementById('xite');
    await canvas.browser.loadURL(new X3D.MFString(url));
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  }, `/scenes/${file}`);
  await page.waitForTimeout(300);
  const xite = decode(await page.locator('#xite').screenshot());
  await page.evaluate(async ([url, w, h]) => {
    const text = await (await fetch(url)).text();
    document.getElementById('ours').innerHTML = X3DSVG.renderToString(text, { width: w, height: h });
  }, [`/scenes/${file}`, W, H]);
  const ours = decode(await page.locator('#ours svg').screenshot());
  const state = new SceneState(parseX3D(readFileSync(`scenes/${file}`, 'utf8'), { parser: 'xml' }));
  // meshes are cast as the renderer tessellates them
  const meshes = new Renderer(state);
  meshes.render(cameraFor(state), W, H);
  const ref = raycast(state, cameraFor(state), W, H, { samples: 3, meshOf: (s) => meshes.meshOf(s.id) });
  const analytic = new Uint8Array(W * H * 4);
  for (let i = 0; i < W * H; i++) {
    for (let c = 0; c < 3; c++) analytic[i * 4 + c] = Math.round(ref.rgb[i * 3 + c] * 255);
    analytic[i * 4 + 3] = 255;
  }
  // one rule of coverage for all three pictures, so the pairs compare alike
  rows.push({ file, oursAnalytic: differ(ours, analytic), oursXite: differ(ours, xite), xiteAnalytic: differ(xite, analytic) });
}
/** The spec's colour at angle a from the pole (24.4.1): linear in the angle between the given ones. */
function specColor(colors, angles, a) {
  const at = (i) => colors.slice(i * 3, i * 3 + 3);
  for (let i = 1; i <= angles.length; i++) {
    const a0 = i === 1 ? 0 : angles[i - 2], a1 = angles[i - 1];
    if (a <= a1) { const t = a1 > a0 ? (a - a0) / (a1 - a0) : 1; return [0, 1, 2].map((c) => at(i - 1)[c] * (1 - t) + at(i)[c] * t); }
  }
  return at(angles.length);
}

/** The Background as the formula paints it, pixel centre by pixel centre, 3×3 samples. */
function formulaPicture(text) {
  const state = new SceneState(parseX3D(text, { parser: 'xml' }));
  const camera = cameraFor(state), node = state.background.node;
  const world = new Float64Array(16);
  state.worldOf(world, state.background.parent);
  const f = Math.min(W, H) / 2 / Math.tan(camera.fieldOfView / 2);
  const d = new Float64Array(3), out = new Uint8Array(W * H * 4);
  const ground = node.groundColor.length / 3 > node.groundAngle.length;
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const sum = [0, 0, 0];
      for (let sy = 0; sy < 3; sy++) {
        for (let sx = 0; sx < 3; sx++) {
          rotateInto(d, 0, camera.orientation, (x + (sx + 0.5) / 3 - W / 2) / f, -(y + (sy + 0.5) / 3 - H / 2) / f, -1);
          const ly = world[4] * d[0] + world[5] * d[1] + world[6] * d[2];
          const phi = Math.acos(Math.max(-1, Math.min(1, ly / (Math.hypot(world[4], world[5], world[6]) * Math.hypot(d[0], d[1], d[2])))));
          const c = ground && phi >= Math.PI / 2 ? specColor(node.groundColor, node.groundAngle, Math.PI - phi) : specColor(node.skyColor, node.skyAngle, phi);
          for (let k = 0; k < 3; k++) sum[k] += c[k] / 9;
        }
      }
      for (let k = 0; k < 3; k++) out[(y * W + x) * 4 + k] = Math.round(sum[k] * 255);
      out[(y * W + x) * 4 + 3] = 255;
    }
  }
  return out;
}

/** Mean |ΔRGB| (0–255) over every pixel, and the share off by more than 4. */
function whole(a, b) {
  let sum = 0, off = 0;
  for (let i = 0; i < W * H; i++) {
    const e = (Math.abs(a[i * 4] - b[i * 4]) + Math.abs(a[i * 4 + 1] - b[i * 4 + 1]) + Math.abs(a[i * 4 + 2] - b[i * 4 + 2])) / 3;
    sum += e;
    if (e > 4) off++;
  }
  return { mean: sum / (W * H), only: off / (W * H) };
}

/** X_ITE's picture of the file at `url` and ours of the same `text`, as RGBA. */
async function pictures(url, text) {
  await page.evaluate(async (u) => {
    const canvas = document.getElementById('xite');
    await canvas.browser.loadURL(new X3D.MFString(u));
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  }, url);
  await page.waitForTimeout(300);
  const xite = decode(await page.locator('#xite').screenshot());
  await page.evaluate(async ([t, w, h, o]) => {
    await X3DSVG.loadFonts(X3DSVG.parseX3D(t)); // a Text's face, fetched before the string is drawn
    document.getElementById('ours').innerHTML = X3DSVG.renderToString(t, { width: w, height: h, ...o });
  }, [text, W, H, OPTIONS]);
  return { xite, ours: decode(await page.locator('#ours svg').screenshot()) };
}

// Held-out scenes: written to the kinds of scene users reported defects on (transparency, meshes, spot and near
// point lights, highlights), against X_ITE only (the analytic reference casts primitives and meshes, not these lights' pools per pixel)
const HELD_OUT = readdirSync('bench/held-out').filter((f) => f.endsWith('.x3d')).sort();
const held = [];
if (SAVE) mkdirSync('test-output/held-out', { recursive: true });
for (const file of HELD_OUT) {
  const text = readFileSync(`bench/held-out/${file}`, 'utf8');
  const { xite, ours } = await pictures(`/bench/held-out/${file}`, text);
  // the same scene before a white sky: what each picture covers, and how much of each pixel, is what changes
  const white = text.replace(/<Scene>/, '<Scene><Background skyColor="1 1 1"/>');
  const url = `/.bench-tmp/held-${held.length}.x3d`;
  writeFileSync(`.${url}`, white);
  const onWhite = await pictures(url, white);
  const area = { ours: alpha(ours, onWhite.ours), xite: alpha(xite, onWhite.xite) };
  // the exact silhouettes (primitives cast, meshes as tessellated), for scenes with nothing see-through
  let exact = null;
  if (!/transparency="0*\.?0*[1-9]/.test(text)) {
    const state = new SceneState(parseX3D(text, { parser: 'xml' }));
    const meshes = new Renderer(state);
    meshes.render(cameraFor(state), W, H);
    exact = raycast(state, cameraFor(state), W, H, { samples: 4, meshOf: (s) => meshes.meshOf(s.id) }).coverage;
  }
  held.push({
    file, d: differ(ours, xite), off: offBy(ours, xite, 20), area: cover(area.ours, area.xite),
    oursExact: exact && cover(area.ours, exact), xiteExact: exact && cover(area.xite, exact), where: exact && whereDiffers(area.ours, exact),
  });
  if (SAVE) {
    for (const [name, rgba] of [['ours', ours], ['xite', xite]]) {
      const png = new PNG({ width: W, height: H });
      png.data = Buffer.from(rgba);
      writeFileSync(`test-output/held-out/${file.replace('.x3d', '')}-${name}.png`, PNG.sync.write(png));
    }
    // where the coverage differs: red, x3d-svg's own; green, the other picture's
    for (const [name, other] of [['xite', area.xite], ['exact', exact]]) {
      if (!other) continue;
      const png = new PNG({ width: W, height: H });
      for (let i = 0; i < W * H; i++) {
        const d = area.ours[i] - other[i];
        png.data[i * 4] = Math.round(255 * Math.max(0, d));
        png.data[i * 4 + 1] = Math.round(255 * Math.max(0, -d));
        png.data[i * 4 + 2] = Math.round(64 * Math.min(area.ours[i], other[i]));
        png.data[i * 4 + 3] = 255;
      }
      writeFileSync(`test-output/held-out/${file.replace('.x3d', '')}-cover-${name}.png`, PNG.sync.write(png));
    }
  }
}

/**
 * How much of each pixel a picture covers, from the same view drawn before
 * black and before white: 1 where the two agree, 0 where they differ as the
 * backgrounds do. Dark surfaces count as covered, and an edge pixel as the
 * share of it the surface covers.
 */
function alpha(onBlack, onWhite) {
  const a = new Float32Array(W * H);
  for (let i = 0; i < W * H; i++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d += onWhite[i * 4 + c] - onBlack[i * 4 + c];
    a[i] = Math.min(1, Math.max(0, 1 - d / (3 * 255)));
  }
  return a;
}

/**
 * Where x3d-svg's coverage differs from the exact one, as shares of the area
 * either covers (they add up to cover()): more or less than the exact
 * coverage inside (pixels it covers whole), on the rim (pixels it covers in
 * part) and outside.
 */
function whereDiffers(ours, exact) {
  const parts = { overInside: 0, underInside: 0, overRim: 0, underRim: 0, overOutside: 0 };
  let union = 0;
  for (let i = 0; i < W * H; i++) {
    const d = ours[i] - exact[i], where = exact[i] >= 0.999 ? 'Inside' : exact[i] <= 0.001 ? 'Outside' : 'Rim';
    union += Math.max(ours[i], exact[i]);
    if (d > 0) parts[`over${where}`] += d;
    else if (where !== 'Outside') parts[`under${where}`] -= d;
  }
  for (const k of Object.keys(parts)) parts[k] = union ? parts[k] / union : 0;
  return parts;
}

/** Covered area only one of two coverage maps has, as a share of the area either covers: Σ|a − b| / Σ max(a, b). */
function cover(a, b) {
  let only = 0, union = 0;
  for (let i = 0; i < W * H; i++) { only += Math.abs(a[i] - b[i]); union += Math.max(a[i], b[i]); }
  return union ? only / union : 0;
}

/** Share of the pixels either picture covers whose mean |ΔRGB| is above `limit`. */
function offBy(a, b, limit) {
  let union = 0, off = 0;
  for (let i = 0; i < W * H; i++) {
    const ca = a[i * 4] > 8 || a[i * 4 + 1] > 8 || a[i * 4 + 2] > 8, cb = b[i * 4] > 8 || b[i * 4 + 1] > 8 || b[i * 4 + 2] > 8;
    if (!ca && !cb) continue;
    union++;
    if ((Math.abs(a[i * 4] - b[i * 4]) + Math.abs(a[i * 4 + 1] - b[i * 4 + 1]) + Math.abs(a[i * 4 + 2] - b[i * 4 + 2])) / 3 > limit) off++;
  }
  return union ? off / union : 0;
}

const skies = [];
for (const [name, text] of HELD_OUT_ONLY ? [] : Object.entries(BACKGROUNDS)) {
  const { xite, ours } = await pictures(slug(name), text);
  const formula = formulaPicture(text);
  skies.push({ name, oursFormula: whole(ours, formula), oursXite: whole(ours, xite), xiteFormula: whole(xite, formula) });
}

// Lines and points: where the lit pixels of one picture lie from those of the other
const LINE_SCENES = [
  ['../shared/conformance/Geometry/IndexedLineSet/default_LineSet.x3d', 'IndexedLineSet/default_LineSet.x3d'],
  ['../shared/conformance/Geometry/IndexedLineSet/colorIndex_color.x3d', 'IndexedLineSet/colorIndex_color.x3d'],
  ['../shared/conformance/Geometry/PointSet/mixcolors.x3d', 'PointSet/mixcolors.x3d'],
  ['scenes/lines.x3d', 'lines.x3d'],
];
const strokes = [];
for (const [path, name] of HELD_OUT_ONLY ? [] : LINE_SCENES) {
  let text;
  try { text = readFileSync(path, 'utf8'); } catch { continue; } // no conformance scenes here
  text = text.replace(/<Background[^>]*\/>/g, ''); // on black, so lit pixels are what is drawn
  const url = `/.bench-tmp/lines-${strokes.length}.x3d`;
  writeFileSync(`.${url}`, text);
  const { xite, ours } = await pictures(url, text);
  strokes.push({ name, reach: reach(ours, xite), colour: differ(ours, xite) });
}

// Text: X_ITE draws with fonts of its own (Droid, PT Sans, Ubuntu), so the glyphs differ; the layout is compared by where the lit pixels are
const textScene = (text, style) => `<X3D version="3.3"><Scene><Viewpoint position="0 0 10"/><Shape><Appearance><Material diffuseColor="1 1 1"/></Appearance><Text ${text}><FontStyle ${style}/></Text></Shape></Scene></X3D>`;
const TEXT_SCENES = {
  'one line, justify MIDDLE MIDDLE': textScene('string=\'"Hello, world"\'', 'family=\'"SANS"\' justify=\'"MIDDLE" "MIDDLE"\''),
  'two lines, justify END, spacing 1.5': textScene('string=\'"First line" "second"\'', 'family=\'"SERIF"\' justify=\'"END"\' spacing="1.5"'),
  'vertical, two columns, justify MIDDLE': textScene('string=\'"ABC" "xyz"\'', 'family=\'"SANS"\' horizontal="false" justify=\'"MIDDLE" "MIDDLE"\''),
  'stretched by length 7, justify BEGIN': textScene('string=\'"narrow"\' length="7"', 'family=\'"SANS"\' justify=\'"BEGIN" "MIDDLE"\''),
};
const texts = [];
for (const [name, text] of HELD_OUT_ONLY ? [] : Object.entries(TEXT_SCENES)) {
  const url = `/.bench-tmp/text-${texts.length}.x3d`;
  writeFileSync(`.${url}`, text);
  const { xite, ours } = await pictures(url, text);
  texts.push({ name, box: boxes(ours, xite), reach: reach(ours, xite) });
}

/** The lit pixels' bounding boxes of the two pictures: the mean |Δ| of their four edges, in px. */
function boxes(a, b) {
  const box = (p) => {
    let x0 = W, y0 = H, x1 = -1, y1 = -1;
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      const i = (y * W + x) * 4;
      if (p[i] > 24 || p[i + 1] > 24 || p[i + 2] > 24) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
    }
    return [x0, y0, x1, y1];
  };
  const ba = box(a), bb = box(b);
  return ba.reduce((s, v, i) => s + Math.abs(v - bb[i]), 0) / 4;
}

/**
 * Lit pixels (not black) of each picture against the other's: the mean
 * distance in px from a lit pixel to the nearest lit pixel of the other
 * picture, both ways averaged, and the share farther than 1.5 px.
 */
function reach(a, b) {
  const lit = (p) => Uint8Array.from({ length: W * H }, (_, i) => (p[i * 4] > 24 || p[i * 4 + 1] > 24 || p[i * 4 + 2] > 24 ? 1 : 0));
  const la = lit(a), lb = lit(b);
  const dist = (mask) => {
    // two-pass chamfer distance (3-4), in px
    const d = new Float64Array(W * H).fill(1e9);
    for (let i = 0; i < W * H; i++) if (mask[i]) d[i] = 0;
    const at = (x, y) => d[y * W + x];
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      let v = d[y * W + x];
      if (x > 0) v = Math.min(v, at(x - 1, y) + 1);
      if (y > 0) v = Math.min(v, at(x, y - 1) + 1, x > 0 ? at(x - 1, y - 1) + 1.414 : 1e9, x + 1 < W ? at(x + 1, y - 1) + 1.414 : 1e9);
      d[y * W + x] = v;
    }
    for (let y = H - 1; y >= 0; y--) for (let x = W - 1; x >= 0; x--) {
      let v = d[y * W + x];
      if (x + 1 < W) v = Math.min(v, at(x + 1, y) + 1);
      if (y + 1 < H) v = Math.min(v, at(x, y + 1) + 1, x + 1 < W ? at(x + 1, y + 1) + 1.414 : 1e9, x > 0 ? at(x - 1, y + 1) + 1.414 : 1e9);
      d[y * W + x] = v;
    }
    return d;
  };
  const da = dist(la), db = dist(lb);
  let sum = 0, far = 0, n = 0;
  for (let i = 0; i < W * H; i++) {
    if (la[i]) { n++; sum += db[i]; if (db[i] > 1.5) far++; }
    if (lb[i]) { n++; sum += da[i]; if (da[i] > 1.5) far++; }
  }
  return { mean: n ? sum / n : 0, far: n ? far / n : 0 };
}

const version = browser.version();
await browser.close();
await site.close();
rmSync('.bench-tmp', { recursive: true, force: true });

const cell = (d) => `${d.mean.toFixed(2)} / ${(d.only * 100).toFixed(2)} %`;
const xiteVersion = JSON.parse(readFileSync('node_modules/x_ite/package.json', 'utf8')).version;
const lines = [
  `${cpus()[0]?.model ?? 'unknown CPU'} × ${cpus().length}; headless Chromium ${version} (SwiftShader WebGL for X_ITE ${xiteVersion}); ${W} × ${H} px; each scene's bound Viewpoint.`,
  'Each cell: mean |ΔRGB| (0–255) over pixels either picture covers / share of those covered by only one picture (covered: not black, in all three alike).',
  '',
  '| scene | x3d-svg vs analytic | x3d-svg vs X_ITE | X_ITE vs analytic |',
  '|---|---:|---:|---:|',
  ...rows.map((r) => `| ${r.file} | ${cell(r.oursAnalytic)} | ${cell(r.oursXite)} | ${cell(r.xiteAnalytic)} |`),
  '',
  'Backgrounds (sky and ground bands; scenes made by bench/reference.mjs): the formula is the spec\'s colour, linear in the angle',
  'from the zenith (24.4.1), 3×3 samples per pixel. Each cell: mean |ΔRGB| (0–255) over every pixel / share of pixels off by more than 4.',
  '',
  '| view | x3d-svg vs formula | x3d-svg vs X_ITE | X_ITE vs formula |',
  '|---|---:|---:|---:|',
  ...skies.map((r) => `| ${r.name} | ${cell(r.oursFormula)} | ${cell(r.oursXite)} | ${cell(r.xiteFormula)} |`),
  '',
  'Lines and points (conformance scenes with no faces, and lines.x3d, its Background left out, with lines among faces), x3d-svg against X_ITE. Lit pixels: any channel above 24.',
  'Reach: mean distance (px) from a lit pixel of one picture to the nearest lit pixel of the other, both ways / share farther than 1.5 px.',
  'Colour: mean |ΔRGB| over pixels either picture covers / share covered by only one (thin strokes anti-alias differently, so this share is large).',
  '',
  '| scene | reach | colour |',
  '|---|---:|---:|',
  ...strokes.map((r) => `| ${r.name} | ${r.reach.mean.toFixed(2)} px / ${(r.reach.far * 100).toFixed(2)} % | ${cell(r.colour)} |`),
  '',
  'Text (scenes made by bench/reference.mjs), x3d-svg against X_ITE, whose fonts are its own (Droid, PT Sans, Ubuntu: the glyphs differ, so this measures the layout).',
  'Box: mean |Δ| of the four edges of the lit pixels\' bounding box, in px. Reach as above.',
  '',
  '| text | box | reach |',
  '|---|---:|---:|',
  ...texts.map((r) => `| ${r.name} | ${r.box.toFixed(1)} px | ${r.reach.mean.toFixed(2)} px / ${(r.reach.far * 100).toFixed(2)} % |`),
];
const mean = (f) => held.reduce((sum, r) => sum + f(r), 0) / Math.max(1, held.length);
const pct = (v) => `${(v * 100).toFixed(2)} %`;
/** The mean of one column over the scenes that have it. */
const meanOf = (key) => { const v = held.filter((r) => r[key] !== null); return v.reduce((s, r) => s + r[key], 0) / Math.max(1, v.length); };
const heldLines = [
  `Held-out scenes (bench/held-out: written to the kinds of scene users reported defects on, not tuned on), x3d-svg against X_ITE ${xiteVersion} (StraightenHorizon off).`,
  'Colour error: mean |ΔRGB| (0–255) over pixels either picture covers (not black); off by > 20: the share of those pixels off by more than 20.',
  'Coverage: each picture drawn again before a white sky; a pixel\'s covered share is 1 − (its change)/255, so a dark surface counts and an edge pixel counts in part.',
  'Coverage mismatch: Σ|a − b| / Σ max(a, b) over the two maps. The exact silhouettes are cast (primitives exactly, meshes as tessellated, 4×4 samples a pixel),',
  'for the scenes with nothing see-through. X_ITE draws round primitives as fixed polygons (its outline is not the exact one either) and resolves coverage by',
  'multisampling. Each SVG polygon is anti-aliased on its own, so where several faces seen nearly edge-on share a rim pixel their partial coverages add up to more',
  'than the pixel\'s; small closed convex shapes are drawn masked by their outline, anti-aliased once (pipeline/outlines.ts; for round primitives their true',
  'outline). `node bench/reference.mjs --held-out --options=\'{"outlineMasks":false}\'` gives the figures drawn face by face.',
  '',
  '| scene | colour error | off by > 20 | coverage mismatch | x3d-svg vs exact | X_ITE vs exact |',
  '|---|---:|---:|---:|---:|---:|',
  ...held.map((r) => `| ${r.file} | ${r.d.mean.toFixed(2)} | ${pct(r.off)} | ${pct(r.area)} | ${r.oursExact === null ? '—' : pct(r.oursExact)} | ${r.xiteExact === null ? '—' : pct(r.xiteExact)} |`),
  `| **mean** | **${mean((r) => r.d.mean).toFixed(2)}** | **${pct(mean((r) => r.off))}** | **${pct(mean((r) => r.area))}** | **${pct(meanOf('oursExact'))}** | **${pct(meanOf('xiteExact'))}** |`,
];
// where x3d-svg's coverage differs from the exact silhouettes (--held-out only)
const whereLines = [
  '',
  `Where x3d-svg's coverage differs from the exact one (shares of the area either covers; they add up to "x3d-svg vs exact")${Object.keys(OPTIONS).length ? `, with ${JSON.stringify(OPTIONS)}` : ''}:`,
  'inside: pixels the exact silhouette covers whole; rim: pixels it covers in part; outside: pixels it does not cover.',
  '',
  '| scene | more inside | less inside | more on the rim | less on the rim | more outside |',
  '|---|---:|---:|---:|---:|---:|',
  ...held.filter((r) => r.where).map((r) => `| ${r.file} | ${pct(r.where.overInside)} | ${pct(r.where.underInside)} | ${pct(r.where.overRim)} | ${pct(r.where.underRim)} | ${pct(r.where.overOutside)} |`),
];
if (HELD_OUT_ONLY) {
  console.log([lines[0], '', ...heldLines, ...whereLines].join('\n'));
  process.exit(process.exitCode ?? 0);
}
lines.push('', ...heldLines, ...whereLines);
const text = lines.join('\n');
console.log(text);
if (process.argv.includes('--write')) writeSection('BENCHMARKS.md', 'reference', text);
