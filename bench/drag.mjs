// A page with the script-tag bundle in Debian's headless Chromium, and a
// drag of a Viewer in it: shared by the benchmarks that open one.
import { chromium } from 'playwright-core';
import { CHROMIUM, FLAGS, serve } from '../test/helpers/browser-serve.mjs';

const PAGE = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><body style="margin:0">
<div id="host"></div><script src="/dist/x3d-svg.iife.js"></script></body>`;

/** The project served, Chromium started, and a page with the bundle and a #host to draw into; close() ends both. */
export async function openViewerPage() {
  const site = await serve('.', { '/page.html': PAGE });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: FLAGS });
  const page = await browser.newPage({ viewport: { width: 700, height: 540 } });
  page.on('pageerror', (e) => { console.error(String(e)); process.exitCode = 1; });
  await page.goto(`${site.url}/page.html`);
  return {
    page, version: browser.version(),
    close: async () => { await browser.close(); await site.close(); },
  };
}

/**
 * Runs in the page (pass it to page.evaluate): a Viewer of the scene with
 * these options, dragged twice — a first drag (from a fresh Viewer, which
 * has to find its draft level) and a second one (starting where the first
 * left off, as every later drag does). Returns each drag's frames per
 * second, 95th-percentile frame interval, coarsest draft level, the
 * largest screen error of a mesh drawn simplified (pixels), polygons
 * drawn in the last draft frame and at full quality, the time from
 * letting go to the full-quality frame on screen (and to the frame with its
 * lighting refinements, which are made after it), and the latency from
 * input to picture (the Viewer's latency — the oldest camera change a
 * picture shows to the picture written — plus one display frame for the
 * paint). Frames per second count new pictures, not animation frames.
 */
export async function dragInPage([text, options, duration]) {
  const host = document.getElementById('host');
  host.replaceChildren();
  const v = new window.X3DSVG.Viewer(host, { width: 640, height: 480, ...options });
  v.load(text);
  const frame = () => new Promise((r) => requestAnimationFrame(r));
  await frame(); await frame();
  // the first picture first (from a worker, with a drawing style's code to load, it can take a while)
  for (const t0 = performance.now(); !v.stats;) {
    if (performance.now() - t0 > 60_000) throw new Error('no picture within a minute');
    await frame();
  }
  const fire = (type, x) => v.svg.dispatchEvent(new PointerEvent(type, { pointerId: 1, clientX: x, clientY: 240, bubbles: true, isPrimary: true }));
  const one = async (length) => {
    let x = 100;
    fire('pointerdown', x);
    // the moments a new picture was on screen: with frames from a worker, not every animation frame brings one
    const stamps = [], latencies = [];
    let maxLevel = 0, maxError = 0, seen = v.framesShown;
    const start = performance.now();
    while (performance.now() - start < length) {
      const t = await frame();
      if (v.framesShown !== seen) {
        seen = v.framesShown;
        stamps.push(t);
        latencies.push(v.latency);
      }
      x += 3;
      fire('pointermove', x);
      maxLevel = Math.max(maxLevel, v.quality);
      maxError = Math.max(maxError, v.stats.simplifiedPx ?? 0);
    }
    const draftDrawn = v.stats.drawn, draftElements = v.stats.elements;
    fire('pointerup', x);
    // until a full-quality frame is on screen; it shows the same camera as the last draft frame
    const up = performance.now();
    while (v.quality !== 0) await frame();
    await frame();
    const settle = performance.now() - up;
    // and until its lighting refinements are drawn too (made in a task after that frame: Renderer.deferRefinements)
    for (const t = performance.now(); v.stats.refinementsHeld > 0 && performance.now() - t < 10_000;) await frame();
    const refined = performance.now() - up;
    const gaps = stamps.slice(1).map((s, i) => s - stamps[i]);
    const mean = gaps.length ? gaps.reduce((s, g) => s + g, 0) / gaps.length : length;
    const sorted = [...gaps].sort((p, q) => p - q);
    const lat = latencies.slice(1).sort((p, q) => p - q);
    const frameMs = 1000 / 60;
    return {
      fps: 1000 / mean, p95: sorted[Math.floor(sorted.length * 0.95)] ?? length, maxLevel, maxError, draftDrawn, fullDrawn: v.stats.drawn, settle, refined,
      draftElements, fullElements: v.stats.elements,
      // from the oldest camera change a picture shows to the picture written, plus the paint that shows it (one display frame)
      latency: (lat[Math.floor(lat.length / 2)] ?? length) + frameMs, latencyP95: (lat[Math.floor(lat.length * 0.95)] ?? length) + frameMs,
      inWorker: v.inWorker,
    };
  };

  const first = await one(duration);
  await new Promise((r) => setTimeout(r, 300));
  const later = await one(duration);
  v.destroy();
  return { first, later };
}
