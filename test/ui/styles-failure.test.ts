// @vitest-environment jsdom
// When the regions and pen-and-ink code cannot be loaded (the styles script
// is missing on the server), the viewer and the element say so, and the
// element keeps the picture it had.
import { readFileSync } from 'node:fs';
import { describe, expect, it, vi } from 'vitest';

vi.mock('../../src/ui/lazy.js', () => ({
  loadTravel: () => Promise.reject(new Error('could not load x3d-svg.travel.js')),
  loadStyles: () => Promise.reject(new Error('could not load x3d-svg.styles.js, which the regions and pen-and-ink styles need')),
}));

const { Viewer } = await import('../../src/ui/viewer.js');
const { defineX3DSvg } = await import('../../src/element/define.js');
const seed = readFileSync('scenes/seed.x3d', 'utf8');

describe('a drawing style whose code cannot load', () => {
  it('rejects styleReady, reports through onError and draws nothing broken', async () => {
    const errors: string[] = [];
    const host = document.createElement('div');
    document.body.append(host);
    const v = new Viewer(host, { width: 200, height: 150, style: 'pen-and-ink', onError: (e) => errors.push(e.message) });
    v.load(seed);
    await expect(v.styleReady).rejects.toThrow(/could not load x3d-svg\.styles\.js/);
    expect(errors).toEqual(['could not load x3d-svg.styles.js, which the regions and pen-and-ink styles need']);
    expect(v.svg.querySelectorAll('path[d]').length).toBe(0);
    // the camera still moves and nothing throws
    v.orbit(0.2, 0);
    expect(() => v.render()).not.toThrow();
  });

  it('leaves the element with its last picture and the reason, and settles ready', async () => {
    defineX3DSvg();
    const el = document.createElement('x3d-svg') as HTMLElement & { source: string | null; ready: Promise<void>; error: Error | null };
    el.setAttribute('width', '200');
    el.setAttribute('height', '150');
    document.body.append(el);
    el.source = seed;
    await el.ready;
    const root = el.shadowRoot!;
    const before = root.querySelectorAll('svg > g > path, svg > g > polygon, svg > g > g > path, svg > g > g > polygon').length;
    expect(before).toBeGreaterThan(50);
    el.setAttribute('drawing', 'pen-and-ink');
    await el.ready;
    expect(root.querySelectorAll('svg > g > path, svg > g > polygon, svg > g > g > path, svg > g > g > polygon').length).toBe(before);
    expect(el.error?.message).toMatch(/could not load x3d-svg\.styles\.js/);
    expect(root.textContent).toMatch(/could not load x3d-svg\.styles\.js/);
  });
});
