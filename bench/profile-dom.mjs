// Where a camera change's time goes in the browser: a CPU profile (DevTools
// protocol) of the Viewer orbiting a 10k-polygon scene in headless Chromium,
// self time by function. Shows how much of the DOM update is the browser's
// own setAttribute work (which any SVG renderer pays) and how much is ours.
//
//   npm run bench:profile [-- --flat]   (--flat: as the timing table's x3d-svg column, flat shading, no seam overlap)
import { chromium } from 'playwright-core';
import { CHROMIUM, FLAGS, UNTHROTTLED, serve } from '../test/helpers/browser-serve.mjs';

const FLAT = process.argv.includes('--flat');

// 78 spheres of 16 × 8 polygons: the 10k row of the timing table
const n = 78, side = Math.ceil(Math.sqrt(n));
let body = '';
for (let i = 0; i < n; i++) {
  const x = ((i % side) - (side - 1) / 2) * (8 / side), y = (Math.floor(i / side) - (side - 1) / 2) * (8 / side);
  body += `<Transform translation="${x.toFixed(3)} ${y.toFixed(3)} 0"><Shape><Appearance><Material diffuseColor="0.8 0.4 0.3"/></Appearance><Sphere radius="${(3 / side).toFixed(3)}"/></Shape></Transform>`;
}
const scene = `<X3D><Scene><Viewpoint position="0 0 12"/>${body}</Scene></X3D>`;

const site = await serve('.', { '/profile.html': '<!doctype html><link rel="icon" href="data:,"><script src="/dist/x3d-svg.iife.js"></script><div id="host"></div>' });
const browser = await chromium.launch({ executablePath: CHROMIUM, args: [...FLAGS, ...UNTHROTTLED] });
const page = await browser.newPage();
await page.goto(`${site.url}/profile.html`);
await page.evaluate(([text, options]) => {
  window.viewer = new X3DSVG.Viewer(document.getElementById('host'), { width: 640, height: 480, tessellation: { segments: 16 }, ...options });
  window.viewer.load(text);
}, [scene, FLAT ? { shading: 'flat', seamOverlap: 0 } : {}]);
const orbit = (frames) => page.evaluate(async (k) => {
  let write = 0, compute = 0;
  for (let i = 0; i < k; i++) {
    window.viewer.orbit(0.05, 0.01);
    window.viewer.render();
    write += window.viewer.stats.writeMs;
    compute += window.viewer.stats.computeMs;
    await new Promise((r) => requestAnimationFrame(r));
  }
  return { write: write / k, compute: compute / k };
}, frames);
await orbit(20); // warm-up
const cdp = await page.context().newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
await cdp.send('Profiler.start');
const FRAMES = 30;
const times = await orbit(FRAMES);
const { profile } = await cdp.send('Profiler.stop');
await browser.close();
await site.close();

const byId = new Map(profile.nodes.map((node) => [node.id, node]));
const self = new Map();
for (let i = 0; i < profile.samples.length; i++) {
  const f = byId.get(profile.samples[i]).callFrame;
  const key = f.url ? `${f.functionName || '(anonymous)'} (${f.url.split('/').pop()})` : f.functionName || '(anonymous)';
  self.set(key, (self.get(key) ?? 0) + (profile.timeDeltas[i] ?? 0));
}
console.log(`${FRAMES} camera changes of a ${n}-sphere, 9,984-polygon scene at 640 × 480${FLAT ? ', flat shading, no seam overlap' : ''}; Chromium ${browser.version()}`);
console.log(`x3d-svg's own figures per frame: compute ${times.compute.toFixed(2)} ms, DOM update ${times.write.toFixed(2)} ms`);
console.log('self time per frame, by function (the bundle is minified, so our functions show short names):');
for (const [name, us] of [...self].sort((a, b) => b[1] - a[1]).slice(0, 12)) {
  console.log(`  ${(us / 1000 / FRAMES).toFixed(2).padStart(7)} ms  ${name}`);
}
