// Draws the benchmark plots as SVG from bench/results/*.json, and writes the
// README's headline figures from them:
//   bench/plots/time-vs-error.svg      compute time against image error, Pareto front
//   bench/plots/frame-vs-polygons.svg  frame time against polygon count: x3d-svg, three.js, raw-DOM floor
//   node bench/plots.mjs   (after bench:accuracy and bench:browser with --write)
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';

const W = 640, H = 400, L = 70, R = 90, T = 30, B = 50;
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

function axes(title, xLabel, yLabel, xs, ys, logX, logY) {
  const fx = logX ? Math.log10 : (v) => v, fy = logY ? Math.log10 : (v) => v;
  const [x0, x1] = [Math.min(...xs.map(fx)), Math.max(...xs.map(fx))];
  const [y0, y1] = [Math.min(...ys.map(fy), logY ? Infinity : 0), Math.max(...ys.map(fy))];
  const padX = (x1 - x0) * 0.05 || 1, padY = (y1 - y0) * 0.08 || 1;
  const X = (v) => L + ((fx(v) - (x0 - padX)) / (x1 - x0 + 2 * padX)) * (W - L - R);
  const Y = (v) => H - B - ((fy(v) - (y0 - padY)) / (y1 - y0 + 2 * padY)) * (H - T - B);
  const ticks = (lo, hi, log) => {
    if (log) { const out = []; for (let e = Math.floor(lo); e <= Math.ceil(hi); e++) for (const m of [1, 2, 5]) out.push(+(m * 10 ** e).toPrecision(3)); return out; }
    const step = 10 ** Math.floor(Math.log10((hi - lo) / 4 || 1));
    const out = []; for (let v = Math.ceil(lo / step) * step; v <= hi; v += step) out.push(+v.toPrecision(6)); return out;
  };
  let svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="11">`
    + `<rect width="${W}" height="${H}" fill="#fff"/><text x="${W / 2}" y="18" text-anchor="middle" font-size="13">${esc(title)}</text>`
    + `<line x1="${L}" y1="${H - B}" x2="${W - R}" y2="${H - B}" stroke="#333"/><line x1="${L}" y1="${T}" x2="${L}" y2="${H - B}" stroke="#333"/>`
    + `<text x="${(L + W - R) / 2}" y="${H - 12}" text-anchor="middle">${esc(xLabel)}</text>`
    + `<text transform="translate(16 ${(T + H - B) / 2}) rotate(-90)" text-anchor="middle">${esc(yLabel)}</text>`;
  for (const v of ticks(x0 - padX, x1 + padX, logX)) {
    const x = X(v); if (x < L || x > W - R) continue;
    svg += `<line x1="${x}" y1="${H - B}" x2="${x}" y2="${H - B + 4}" stroke="#333"/><text x="${x}" y="${H - B + 16}" text-anchor="middle">${v}</text>`;
  }
  for (const v of ticks(y0 - padY, y1 + padY, logY)) {
    const y = Y(v); if (y < T || y > H - B) continue;
    svg += `<line x1="${L - 4}" y1="${y}" x2="${L}" y2="${y}" stroke="#333"/><line x1="${L}" y1="${y}" x2="${W - R}" y2="${y}" stroke="#eee"/><text x="${L - 6}" y="${y + 4}" text-anchor="end">${v}</text>`;
  }
  return { svg, X, Y };
}

mkdirSync('bench/plots', { recursive: true });

const acc = JSON.parse(readFileSync('bench/results/accuracy.json', 'utf8'));
{
  const { svg: head, X, Y } = axes('Run time against error (bench:accuracy)', 'compute ms per camera change', 'image error (mean |ΔRGB|, 0–255)',
    acc.map((r) => r.ms), acc.map((r) => r.imageError), true, false);
  let svg = head;
  const front = acc.filter((r) => r.front).sort((a, b) => a.ms - b.ms);
  svg += `<polyline fill="none" stroke="#0a7" stroke-width="1.5" points="${front.map((r) => `${X(r.ms)},${Y(r.imageError)}`).join(' ')}"/>`;
  for (const r of acc) {
    svg += `<circle cx="${X(r.ms)}" cy="${Y(r.imageError)}" r="${r.isDefault ? 6 : 4}" fill="${r.front ? '#0a7' : '#999'}" stroke="${r.isDefault ? '#000' : 'none'}"/>`
      + `<text x="${X(r.ms) + 8}" y="${Y(r.imageError) - 6}" font-size="10">${esc(r.name)}</text>`;
  }
  writeFileSync('bench/plots/time-vs-error.svg', `${svg}</svg>\n`);
}

const br = JSON.parse(readFileSync('bench/results/browser.json', 'utf8'));
const vis = JSON.parse(readFileSync('bench/results/visibility.json', 'utf8'));
const shading = JSON.parse(readFileSync('bench/results/shading.json', 'utf8'));
const seams = JSON.parse(readFileSync('bench/results/seams.json', 'utf8'));
const styles = JSON.parse(readFileSync('bench/results/styles.json', 'utf8'));
const parallel = JSON.parse(readFileSync('bench/results/parallel.json', 'utf8'));
/** The browser table's rows of meshes (scenes other than the timing table and the sphere grids). */
const MESH_ROW = /^(lumpy|blob|cad|bushes)/;
{
  // the timing table and the sphere grids: one scene family along the polygon axis
  const rows = br.rows.filter((r) => !MESH_ROW.test(r.label));
  const all = rows.flatMap((r) => [r.frame, r.threeFrame, r.floorFrame, r.shippedFrame ?? r.frame]);
  const { svg: head, X, Y } = axes(`Frame time against polygons: the timing table and grids of spheres (bench:browser, Chromium ${br.chromium})`, 'polygons', 'ms per camera change',
    rows.map((r) => r.polygons), all, true, true);
  let svg = head;
  const series = [['x3d-svg, flat', 'frame', '#c33'], ['x3d-svg as shipped (Gouraud, seams)', 'shippedFrame', '#e90'], ['three.js SVGRenderer', 'threeFrame', '#36c'], ['raw-DOM floor', 'floorFrame', '#777']];
  series.forEach(([name, key, color], k) => {
    const pts = [...rows].sort((a, b) => a.polygons - b.polygons);
    svg += `<polyline fill="none" stroke="${color}" stroke-width="1.5" points="${pts.map((r) => `${X(r.polygons)},${Y(r[key])}`).join(' ')}"/>`;
    for (const r of pts) svg += `<circle cx="${X(r.polygons)}" cy="${Y(r[key])}" r="2.5" fill="${color}"/>`;
    svg += `<rect x="${L + 12}" y="${T + 8 + k * 16}" width="12" height="3" fill="${color}"/><text x="${L + 30}" y="${T + 13 + k * 16}">${esc(name)}</text>`;
  });
  writeFileSync('bench/plots/frame-vs-polygons.svg', `${svg}</svg>\n`);
}
console.log('wrote bench/plots/time-vs-error.svg and bench/plots/frame-vs-polygons.svg');

// The README's headline figures, from the same results, with the targets and whether they are met.
{
  const rows = br.rows.filter((r) => !MESH_ROW.test(r.label)), meshes = br.rows.filter((r) => MESH_ROW.test(r.label));
  const seedRows = rows.filter((r) => /^(cone|spheres-)/.test(r.label));
  const big = rows.filter((r) => r.polygons >= 9000);
  const small = rows.filter((r) => r.polygons <= 1100);
  const row = (label) => rows.find((r) => r.label === label);
  const range = (xs, d = 1) => `${Math.min(...xs).toFixed(d)}–${Math.max(...xs).toFixed(d)}`;
  // ratios are medians of the turn-by-turn ratios (bench/browser.mjs)
  const ratio = (r) => r.threeRatio.median, floor = (r) => r.floorRatio.median;
  const def = acc.find((r) => r.isDefault);
  const k10 = row('10k');
  const seedMax = Math.max(...seedRows.map((r) => r.frame));
  const floorMax = Math.max(...rows.map(floor));
  const lines = [
    `- **The original translator's timing table** (32 to 672 polygons, its tessellation): a whole camera change — compute, DOM update and paint — takes ${range(seedRows.map((r) => r.frame))} ms flat-shaded (target: one 60 Hz frame, 16.7 ms — ${seedMax <= 16.7 ? 'met' : 'not met'}); as shipped, with Gouraud gradients and seam overlap, ${range(seedRows.map((r) => r.shippedFrame))} ms (${seedRows.filter((r) => r.shippedFrame <= 16.7).length} of ${seedRows.length} rows within 16.7 ms). The original took ~30–60 ms for 32 polygons and up to a second for 672, on a 2003 PC.`,
    `- **Against three.js's SVGRenderer**, same meshes and camera path, both flat-shaded: ${range(seedRows.map(ratio), 2)}× the speed per frame across the timing table, ${ratio(k10).toFixed(2)}× on the grid of 78 spheres (10k polygons), ${range(rows.filter((r) => r.polygons >= 45000).map(ratio), 2)}× on the grids of 50k–100k. Target: 3× at ~10k with exact visibility on (x3d-svg's default; three.js only sorts) — ${ratio(k10) >= 3 ? 'met in this run' : 'not met in this run'}.`,
    ...(() => {
      const m = (label) => meshes.find((r) => r.label === label);
      const l10 = m('lumpy 10k');
      if (!l10) return [];
      const shipped = (r) => r.threeFrame / r.shippedFrame;
      const list = meshes.map((r) => `${r.label} ${ratio(r).toFixed(2)}× flat, ${shipped(r).toFixed(2)}× as shipped (${r.elements} and ${r.shippedElements} elements for ${r.drawn} polygons)`).join('; ');
      return [`- **On meshes as users bring them** (lumpy: a closed mesh whose every vertex has its own radius and every face its own normal, 1k–100k triangles; blob: a smooth closed mesh of broad lumps; cad: an L-bracket of coplanar triangles; bushes: a modelled scene from the Web3D examples), against three.js SVGRenderer in the same run: ${list}. Targets at lumpy 10k: flat ≥ 4× three.js — ${ratio(l10) >= 4 ? 'met' : 'not met'} (${ratio(l10).toFixed(2)}×); as shipped ≥ 2× — ${shipped(l10) >= 2 ? 'met' : 'not met'} (${shipped(l10).toFixed(2)}×); as shipped within 1.5× of flat — ${l10.shippedFrame <= 1.5 * l10.frame ? 'met' : 'not met'} (${(l10.shippedFrame / l10.frame).toFixed(2)}×).`];
    })(),
    `- **Against the raw-DOM floor** (writing and painting the same precomputed polygons, an element each, as three.js draws them; x3d-svg draws the polygons of one fill that may be painted in any order among themselves as one path; medians of ratios taken turn by turn): ${range(small.map(floor), 2)}× up to 1k polygons, ${range(big.map(floor), 2)}× from 10k to 100k. Target: within 1.3× at every size — ${floorMax <= 1.3 ? 'met' : 'not met yet'}.`,
    `- **Memory**: JS heap after 10, 1000 and 10,000 camera changes of the seed scene (after a full garbage collection): ${(br.memory.after10 / 1e6).toFixed(3)}, ${(br.memory.after1000 / 1e6).toFixed(3)} and ${(br.memory.after10000 / 1e6).toFixed(3)} MB — the caches fill during the first changes (coordinate texts, one per position the picture has used), then the heap ${Math.abs(br.memory.after10000 - br.memory.after1000) < 0.01 * br.memory.after1000 ? 'stays flat' : 'keeps changing'}.`,
    `- **Accuracy**: the default tessellation keeps outlines ${def.silhouettePx.toFixed(2)} px from the exact ones on average (analytic reference, nine scenes with meshes and point and spot lights among them, three views each) and ${def.front ? 'sits on' : 'is off'} the Pareto front of compute time against image error. (The analytic reference lights every pixel; Gouraud shading, the default, interpolates between vertices.)`,
    (() => {
      const g = shading.map((r) => r.gouraud), f = shading.map((r) => r.flat);
      const g0 = seams.filter((r) => r.shading === 'gouraud');
      const smooth = g0.filter((r) => ['sphere', 'cylinder'].includes(r.name));
      return `- **Smooth shading**: against Gouraud shading of the same vertex colours (z-buffer), the gradients are off by ${range(g.map((r) => r.mean), 2)} of 255 on average and ${range(g.map((r) => r.p99))} at the 99th percentile over ${shading.length} scenes (flat shading: ${range(f.map((r) => r.mean), 2)} and ${range(f.map((r) => r.p99))}). Seams: crack pixels along interior edges go from ${range(g0.map((r) => r.cracks[0].cracks), 0)} to ${range(g0.map((r) => r.cracks[0.5].cracks), 0)} per scene with the 0.5 px overlap — none on spheres and cylinders (${smooth.map((r) => `${r.name} ${r.cracks[0].cracks} → ${r.cracks[0.5].cracks}`).join(', ')}); outlines move ${range(g0.map((r) => r.moved[0.5].gained), 3)} px on average.`;
    })(),
    (() => {
      const pct = (t) => (100 * t[1] / t[0]).toFixed(t[1] === 0 ? 0 : 3);
      const ratio = (r) => r.traverseMs / r.sortMs, again = (r) => r.traverseAgainMs / r.sortAgainMs;
      const slower = vis.rows.filter((r) => ratio(r) > 1);
      const over = vis.rows.filter((r) => r.fragments / r.faces > 2);
      const rnd = vis.accuracy.auto;
      const x = (r) => `${r.name} ${(r.fragments / r.faces).toFixed(2)}×`;
      return `- **Exact visibility**: against a z-buffer on 300 random scenes of intersecting primitives, ${pct(rnd.exact)} % of pixels show the wrong object (painter's order: ${pct(rnd.painter)} %). `
        + `Per camera change, walking the structure takes ${range(vis.rows.map(ratio), 2)}× the time of painter's sort, each timed after its own render (${range(vis.rows.map(again), 2)}× repeated), from 18 to 100k polygons `
        + `(target: no slower — ${slower.length === 0 ? 'met' : `not met for ${slower.map((r) => r.name).join(', ')}`}). `
        + `Splitting leaves the random scenes ${(rnd.fragments / rnd.faces).toFixed(2)}× their faces (worst scene ${rnd.worst.toFixed(2)}×) and ${vis.rows.filter((r) => r.clusters > 0 && r.fragments / r.faces <= 2).map(x).join(', ')} `
        + `(target ≤ 2× — ${over.length === 0 ? 'met' : `not met for ${over.map(x).join(', ')}`}; the pierced box needs about 2.6× by geometry alone).`;
    })(),
    (() => {
      const range2 = (xs, d = 1) => `${Math.min(...xs).toFixed(d)}–${Math.max(...xs).toFixed(d)}`;
      const cell = (r, name) => r.cells[['shaded (default)', 'shaded, flat, painter', 'regions', 'pen-and-ink'].indexOf(name)];
      const worstTone = Math.max(...styles.tones.map((t) => t.x1.mean));
      const stray = Math.max(...styles.strays.map((s) => s.worst));
      const seed = styles.live.find((l) => l.label === 'seed scene');
      return `- **Drawing styles**: the flat region export is ${range2(styles.rows.map((r) => cell(r, 'regions').bytes / cell(r, 'shaded, flat, painter').bytes), 2)}× the size of the painter's-order polygons of the same flat picture (smaller where faces hide each other or share a fill, larger where the cuts add corners) in ${range2(styles.rows.map((r) => cell(r, 'shaded, flat, painter').elements / cell(r, 'regions').elements))}× fewer elements, with every region once and nothing drawn over. Pen and ink: ink within ${range2(styles.tones.map((t) => t.x1.mean), 3)} of each region's tone on average over ${styles.tones.length} scenes (regions of at least 30 interior pixels) (target ≤ 0.05 — ${worstTone <= 0.05 ? 'met' : 'not met'}), strokes at most ${stray.toFixed(2)} px outside their regions (target: none beyond a pixel — ${stray <= 1 ? 'met' : 'not met'}), and a pen-and-ink Viewer of the seed scene drags at ${seed.off.later.fps.toFixed(0)} frames/s at full quality, ${seed.on.later.fps.toFixed(0)} with adaptive quality (target ≥ 6 — ${seed.off.later.fps >= 6 ? 'met' : 'not met'}).`;
    })(),
    ...(() => {
      // bench:parallel-cli, once it has been run with --write
      if (!existsSync('bench/results/parallel-cli.json')) return [];
      const cli = JSON.parse(readFileSync('bench/results/parallel-cli.json', 'utf8'));
      const [seed, big] = cli.results;
      const fps = Math.min(...cli.results.map((r) => Math.max(r.one.fps, r.many.fps)));
      const slow = cli.results.filter((r) => r.latency >= 200).map((r) => `${r.label}, ${Math.round(r.latency)} ms`);
      return [`- **Batches on the command line** (\`--turntable ${cli.views}\`, whole command): ${seed.one.fps.toFixed(0)} frames/s for the seed scene and ${big.one.fps.toFixed(0)} for ${big.polygons} polygons on one thread, ${seed.many.fps.toFixed(0)} and ${big.many.fps.toFixed(0)} on ${cli.parallelism} (${cli.parallelism} separate processes side by side: ${seed.side.toFixed(0)} and ${big.side.toFixed(0)}), the files byte for byte the same (target ≥ 6 frames/s — ${fps >= 6 ? 'met' : 'not met'}); one picture from start to file in ${Math.round(seed.latency)} and ${Math.round(big.latency)} ms (target < 200 ms — ${slow.length === 0 ? 'met' : `not met for ${slow.map((x) => x.split(',')[0]).join(', ')}`}).`];
    })(),
    (() => {
      const row = (label) => parallel.results.find((r) => r.label === label);
      const gain = (r) => (r.worker.later.fps / r.page.later.fps).toFixed(2);
      const seedInk = row('seed scene, pen and ink'), big = row('780 spheres (100k)'), table = parallel.results.filter((r) => /\(\d+\)$/.test(r.label) && !/k\)$/.test(r.label));
      const meets = (r) => r.fps >= 6 && r.latency < 200;
      const k10 = row('78 spheres (10k)');
      const worst = Math.min(...parallel.results.map((r) => r.worker.later.fps / r.page.later.fps));
      const best = Math.max(...parallel.results.map((r) => r.worker.later.fps / r.page.later.fps));
      return `- **Frames from a worker** (seed 003's pipeline, in headless Chromium on 2 cores): ${range([worst, best], 2)}× the page's frames per second (most for ${parallel.results.find((r) => r.worker.later.fps / r.page.later.fps === best).label}), with more latency (at 10k polygons ${k10.page.later.latency.toFixed(0)} → ${k10.worker.later.latency.toFixed(0)} ms from input to picture); object groups ${range(parallel.results.filter((r) => r.groups).map((r) => r.groups.later.fps / r.page.later.fps), 2)}× — the browser's own DOM and paint work, which no worker takes, is most of a frame. Seed 003's criteria (≥ 6 frames/s, < 200 ms from input to picture) are met ${table.every((r) => meets(r.page.later)) ? 'on every timing-table scene' : 'not on every timing-table scene'}, and missed at 100k polygons either way.`;
    })(),
  ];
  const readme = readFileSync('README.md', 'utf8');
  const start = '<!-- headline:start -->', end = '<!-- headline:end -->';
  const a = readme.indexOf(start), b = readme.indexOf(end);
  if (a >= 0 && b > a) {
    writeFileSync('README.md', `${readme.slice(0, a + start.length)}\n${lines.join('\n')}\n${readme.slice(b)}`);
    console.log('updated the README headline figures');
  }
}
