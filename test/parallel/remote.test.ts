// The drawing worker's protocol, with the worker's own code on the other
// end of an in-process channel: frames equal the page's own, ordered, and
// input coalesces to the newest camera while a frame is out.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { RemoteFrames } from '../../src/parallel/remote.js';
import { serve } from '../../src/parallel/worker.js';
import type { FromWorker, ToWorker } from '../../src/parallel/protocol.js';
import { Renderer, cameraFor } from '../../src/render.js';
import { SceneState } from '../../src/scene/state.js';
import { frameToSvg } from '../../src/svg/string.js';
import { orbit } from '../../src/ui/navigate.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { drawStyle } from '../../src/style/styles.js';

const golf = parseX3D(readFileSync('scenes/golf.x3d', 'utf8'));

/** A worker in the same thread: messages are held until deliver() (as they would be while the worker computes). */
function channel() {
  const toWorker: ToWorker[] = [], toPage: FromWorker[] = [];
  const worker = { onmessage: null as ((e: { data: ToWorker }) => void) | null, postMessage: (m: FromWorker) => { toPage.push(structuredClone(m)); } };
  serve(worker);
  const fake = {
    onmessage: null as ((e: { data: FromWorker }) => void) | null, onerror: null,
    postMessage: (m: ToWorker) => { toWorker.push(structuredClone(m)); },
    terminate: () => {},
  };
  return {
    fake: fake as unknown as Worker,
    /** The worker takes the messages sent so far and the page takes the answers. */
    deliver(): void {
      while (toWorker.length) worker.onmessage!({ data: toWorker.shift()! });
      while (toPage.length) fake.onmessage!({ data: toPage.shift()! });
    },
    sent: (): ToWorker[] => toWorker,
  };
}

describe('the drawing worker', () => {
  it('gives the same frame as the page computes itself, shaded and in pen and ink', () => {
    for (const style of ['shaded', 'pen-and-ink'] as const) {
      const c = channel();
      const shown: { svg: string; layers: string }[] = [];
      const remote = new RemoteFrames(golf, { style }, 1, {
        onFrame: (f, styled) => shown.push({ svg: frameToSvg(f, { precision: 1, background: null, title: '' }), layers: JSON.stringify(styled?.layers ?? null) }),
        onError: (e) => { throw e; },
      }, [c.fake]);
      const state = new SceneState(golf);
      const camera = cameraFor(state);
      orbit(camera, state.bounds().slice(0, 3) as unknown as Float64Array, 0.4, 0.1);
      remote.request(camera, 320, 240, 0);
      c.deliver();
      const local = new Renderer(new SceneState(golf), style === 'shaded' ? {} : { shading: 'flat', seamOverlap: 0 });
      local.render(camera, 320, 240);
      expect(shown.length).toBe(1);
      expect(shown[0]!.svg).toBe(frameToSvg(local.frame, { precision: 1, background: null, title: '' }));
      if (style !== 'shaded') expect(shown[0]!.layers).toBe(JSON.stringify(drawStyle(local, style, 1).layers));
      remote.destroy();
    }
  });

  it('sends one request at a time and, while one is out, keeps only the newest camera', () => {
    const c = channel();
    const shown: number[] = [];
    const state = new SceneState(golf);
    const camera = cameraFor(state), centre = state.bounds().slice(0, 3) as unknown as Float64Array;
    const remote = new RemoteFrames(golf, {}, 1, { onFrame: (f) => shown.push(f.stats.drawn), onError: (e) => { throw e; } }, [c.fake]);
    c.deliver(); // the scene
    remote.request(camera, 200, 150, 0);
    for (let k = 0; k < 5; k++) { orbit(camera, centre, 0.2, 0); remote.request(camera, 200, 150, 0); }
    const frames = c.sent().filter((m) => m.type === 'frame');
    expect(frames.map((m) => (m as { id: number }).id)).toEqual([1]); // one out
    c.deliver(); // the first comes back, and the newest (6) goes out before it is written
    expect(c.sent().map((m) => (m as { id: number }).id)).toEqual([6]);
    c.deliver();
    expect(shown.length).toBe(2);
    expect(remote.sent).toBe(2);
    // the picture is the newest camera's, after the first's (the frame before it counts: a shape seen from
    // elsewhere the frame before is drawn unrefined)
    const localState = new SceneState(golf), local = new Renderer(localState);
    local.render(cameraFor(localState), 200, 150);
    local.render(camera, 200, 150);
    expect(shown[1]).toBe(local.frame.stats.drawn);
    remote.destroy();
  });

  it('shows nothing for an answer to a request no longer out, nor for one that changed nothing', async () => {
    const shown: number[] = [];
    const posted: ToWorker[] = [];
    const fake = { onmessage: null as ((e: { data: FromWorker }) => void) | null, onerror: null, postMessage: (m: ToWorker) => posted.push(m), terminate: () => {} };
    const remote = new RemoteFrames(golf, {}, 1, { onFrame: (f) => shown.push(f.count), onError: () => {} }, [fake as unknown as Worker]);
    const state = new SceneState(golf);
    const r = new Renderer(state);
    const camera = cameraFor(state);
    r.render(camera, 100, 80);
    const { packFrame } = await import('../../src/parallel/protocol.js');
    const p = packFrame(r.frame).packed;
    const reply = (id: number, changed = true): void => fake.onmessage!({ data: { type: 'frame', id, changed, frame: structuredClone(p), workMs: 1 } });
    remote.request(camera, 100, 80, 0); // 1 goes out
    remote.request(camera, 100, 80, 0); // 2 waits
    reply(7); // an answer to nothing out: ignored
    expect(shown.length).toBe(0);
    reply(1); // shown, and 2 goes out
    expect(shown.length).toBe(1);
    reply(2, false); // nothing changed: nothing to show
    expect(shown.length).toBe(1);
    expect(remote.dropped).toBe(1);
    expect(posted.filter((m) => m.type === 'frame').map((m) => (m as { id: number }).id)).toEqual([1, 2]);
    remote.destroy();
  });

  it('merges object groups into the frame one worker draws, ordered by depth (painter)', () => {
    const workers = [channel(), channel(), channel()];
    const shown: string[] = [];
    const state = new SceneState(golf);
    const camera = cameraFor(state);
    const remote = new RemoteFrames(golf, { visibility: 'painter' }, 1, {
      onFrame: (f) => shown.push(frameToSvg(f, { precision: 1, background: null, title: '' })), onError: (e) => { throw e; },
    }, workers.map((w) => w.fake));
    remote.request(camera, 200, 150, 0);
    for (const w of workers) w.deliver();
    expect(shown.length).toBe(1);
    const local = new Renderer(new SceneState(golf), { visibility: 'painter' });
    local.render(camera, 200, 150);
    // the same polygons; with equal depths the order may differ, so compare the sorted polygon texts and the count
    const polys = (svg: string): string[] => [...svg.matchAll(/<polygon [^>]*>/g)].map((m) => m[0]).sort();
    expect(polys(shown[0]!)).toEqual(polys(frameToSvg(local.frame, { precision: 1, background: null, title: '' })));
    remote.destroy();
  });

  it('reports a worker-side failure with its name and keeps going', () => {
    const c = channel();
    const errors: string[] = [];
    const remote = new RemoteFrames(golf, { maxPolygons: 10 }, 1, { onFrame: () => {}, onError: (e) => errors.push(`${e.name}: ${e.message}`) }, [c.fake]);
    remote.request(cameraFor(new SceneState(golf)), 100, 80, 0);
    c.deliver();
    expect(errors.length).toBe(1);
    expect(errors[0]).toMatch(/^LimitError: .*maxPolygons/);
    expect(remote.busy).toBe(false);
    remote.destroy();
  });
});

describe('object groups and failures', () => {
  it('merges groups of whole shapes into the picture one thread draws, exact visibility within each', async () => {
    const { frameIds } = await import('../reference/zbuffer.mjs');
    const seed = parseX3D(readFileSync('scenes/seed.x3d', 'utf8'));
    const workers = [channel(), channel()];
    const state = new SceneState(seed);
    const camera = cameraFor(state);
    orbit(camera, state.bounds().slice(0, 3) as unknown as Float64Array, 0.6, 0.2);
    let shown: Int32Array | null = null;
    const remote = new RemoteFrames(seed, {}, 1, { onFrame: (f) => { shown = frameIds(f) as Int32Array; }, onError: (e) => { throw e; } },
      workers.map((w) => w.fake), Int32Array.from(state.shapes, (s) => s.id % 2));
    remote.request(camera, 160, 120, 0);
    for (const w of workers) w.deliver();
    const local = new Renderer(new SceneState(seed));
    local.render(camera, 160, 120);
    const ids = frameIds(local.frame) as Int32Array;
    expect(shown).not.toBeNull();
    let differ = 0;
    for (let i = 0; i < ids.length; i++) if (ids[i] !== shown![i]) differ++;
    expect(differ).toBe(0);
    remote.destroy();
  });

  it('hands drawing back when a worker cannot load or build the scene, and then stays quiet', () => {
    const failed: string[] = [], shown: number[] = [];
    const fake = { onmessage: null as ((e: { data: FromWorker }) => void) | null, onerror: null as ((e: unknown) => void) | null, postMessage: () => {}, terminate: () => {} };
    const remote = new RemoteFrames(golf, {}, 1, { onFrame: () => shown.push(1), onError: () => {}, onFailed: (e) => failed.push(e.message) }, [fake as unknown as Worker]);
    const onmessage = fake.onmessage!;
    fake.onerror!({ message: '', preventDefault: () => {} });
    expect(failed).toEqual(['the drawing worker failed: its script could not be loaded']);
    // destroyed: later requests and late answers do nothing
    remote.request(cameraFor(new SceneState(golf)), 100, 80, 0);
    onmessage({ data: { type: 'frame', id: 1, changed: false, workMs: 0 } });
    expect(shown).toEqual([]);
    expect(fake.onmessage).toBeNull();
    const again = new RemoteFrames(golf, {}, 1, { onFrame: () => {}, onError: () => {}, onFailed: (e) => failed.push(e.message) }, [fake as unknown as Worker]);
    fake.onmessage!({ data: { type: 'error', id: 0, message: 'the scene did not build', name: 'Error' } });
    expect(failed[1]).toBe('the scene did not build');
    again.destroy();
  });

  it('refuses a workers count that is not a whole number', () => {
    expect(() => new RemoteFrames(golf, {}, 1, { onFrame: () => {}, onError: () => {} }, Number.NaN)).toThrow(/workers must be a whole number/);
  });
});
