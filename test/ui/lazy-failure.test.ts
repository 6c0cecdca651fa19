// @vitest-environment jsdom
// When the code of a travelling mode cannot be loaded (the second script is
// missing on the server), the viewer says so and keeps a mode that works.
import { readFileSync } from 'node:fs';
import { describe, expect, it, vi } from 'vitest';

vi.mock('../../src/ui/lazy.js', () => ({
  loadTravel: () => Promise.reject(new Error('could not load x3d-svg.travel.js')),
}));

const { Viewer } = await import('../../src/ui/viewer.js');

describe('a travelling mode that cannot load', () => {
  it('rejects, falls back to EXAMINE, reports the change, and navigation still works', async () => {
    const changes: string[] = [];
    const host = document.createElement('div');
    document.body.append(host);
    const v = new Viewer(host, { width: 200, height: 200, onChange: (w) => changes.push(`${w}:${v.mode}`) });
    v.load(readFileSync('scenes/seed.x3d', 'utf8'));
    await expect(v.setMode('WALK')).rejects.toThrow('could not load x3d-svg.travel.js');
    expect(v.mode).toBe('EXAMINE');
    expect(changes).toEqual(['mode:EXAMINE']);
    const p0 = [...v.camera.position];
    v.svg.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
    expect([...v.camera.position]).not.toEqual(p0);
  });

  it('reports a failure of the scene\'s own first mode through onError', async () => {
    const errors: string[] = [];
    const host = document.createElement('div');
    document.body.append(host);
    const v = new Viewer(host, { width: 200, height: 200, onError: (e) => errors.push(e.message) });
    v.load(`<X3D><Scene><NavigationInfo type='"FLY"'/><Shape><Box/></Shape></Scene></X3D>`);
    await new Promise((r) => setTimeout(r, 0));
    expect(errors).toEqual(['could not load x3d-svg.travel.js']);
    expect(v.mode).toBe('EXAMINE');
  });
});
