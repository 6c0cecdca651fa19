// @vitest-environment jsdom
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { livePolygons } from './helpers/svg.js';

// The single-file browser build (made by `npm run build`, which `npm test` runs first).
describe('dist/x3d-svg.iife.js', () => {
  const code = readFileSync('dist/x3d-svg.iife.js', 'utf8');

  it('carries no second XML parser: it parses with the page\'s DOMParser', () => {
    expect(code).not.toContain('XMLValidator');
  });

  it('defines the global X3DSVG, which renders a scene into a page', () => {
    // run it the way a <script> tag does: as global code
    (0, eval)(code);
    const api = (globalThis as unknown as { X3DSVG: typeof import('../src/index.js') }).X3DSVG;
    expect(typeof api.parseX3D).toBe('function');
    const host = document.createElement('div');
    document.body.append(host);
    const viewer = new api.Viewer(host, { width: 320, height: 240 });
    viewer.load(readFileSync('scenes/seed.x3d', 'utf8'));
    expect(livePolygons(host).length).toBeGreaterThan(50);
    const svg = api.renderToString(readFileSync('scenes/timing-cone.x3d', 'utf8'));
    expect(svg).toContain('<polygon');
  });
});
