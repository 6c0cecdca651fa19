import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { renderAnimatedSvg } from '../../src/render-animated.js';
import { renderSvg, renderToString } from '../../src/render-to-string.js';
import { runTo } from '../../src/animate/animation.js';
import { SceneState } from '../../src/scene/state.js';
import { parseX3D } from '../../src/x3d/parse.js';
import { main } from '../../src/cli/main.js';

const demo = readFileSync('scenes/animation.x3d', 'utf8');
const size = { width: 160, height: 120 };

/** The polygons (as "x,y x,y …" corner lists) an animated document shows at frame k of n, in paint order. */
function frameOf(svg: string, k: number, n: number): string[] {
  const at = (element: string, name: string, fixed: string): string => {
    const m = new RegExp(`<animate attributeName="${name}"[^>]*keyTimes="([^"]*)" values="([^"]*)"`).exec(element);
    if (!m) return fixed;
    const times = m[1]!.split(';').map(Number), values = m[2]!.split(';');
    let v = values[0]!;
    for (let i = 0; i < times.length; i++) if (times[i]! <= k / n + 1e-9) v = values[i]!;
    return v;
  };
  const out: string[] = [];
  for (const m of svg.matchAll(/<path d="([^"]*)" fill="[^"]*"[^>]*>(.*?)<\/path>/g)) {
    const [, d, inner] = m;
    if (at(inner!, 'display', /display="none"/.test(m[0]) ? 'none' : 'inline') === 'none') continue;
    for (const sub of at(inner!, 'd', d!).split('Z')) if (sub) out.push(sub.slice(1));
  }
  return out;
}
/** The polygons of a still picture, in paint order (not the outlines its masks are made of, in <defs>). */
function still(svg: string): string[] {
  const body = svg.slice(svg.indexOf('</defs>') + 1);
  return [...body.matchAll(/<polygon points="([^"]*)"|<path d="([^"]*)" fill/g)]
    .flatMap((m) => (m[1] !== undefined ? [m[1]] : m[2]!.split('Z').filter(Boolean).map((s) => s.slice(1))));
}

/** The scene drawn at time t as a playing picture draws it: what events move slotted into the static order (and so not refined for its light). */
function playing(text: string, t: number): string {
  const scene = parseX3D(text), state = new SceneState(scene);
  state.startAnimation();
  runTo(scene, state, t);
  return renderSvg(state, size).svg;
}

describe('animated SVG', () => {
  it('shows, at each frame, the polygons of the scene at that time, painted in its order', () => {
    const r = renderAnimatedSvg(demo, { ...size, duration: 1, fps: 4 });
    expect(r.frames).toBe(4);
    expect(r.svg).toMatch(/<animate attributeName="d" dur="1s" repeatCount="indefinite" calcMode="discrete" keyTimes="0;/);
    for (let k = 0; k < 4; k++) expect(frameOf(r.svg, k, 4)).toEqual(still(playing(demo, k / 4)));
  });

  it('writes a still scene once: nothing in it animates', () => {
    const r = renderAnimatedSvg(readFileSync('scenes/seed.x3d', 'utf8'), { ...size, duration: 2, fps: 10 });
    expect(r.frames).toBe(20);
    expect(r.svg).not.toMatch(/<animate/);
    expect(r.svg.match(/<path /g)!.length).toBe(frameOf(r.svg, 0, 20).length);
    expect(frameOf(r.svg, 0, 20)).toEqual(still(renderToString(readFileSync('scenes/seed.x3d', 'utf8'), size)));
  });

  it('keeps the elements of shapes that hold still while others move', () => {
    // a ball bouncing in front of a row of still boxes
    const boxes = [-3, -1.5, 0, 1.5, 3].map((x) => `<Transform translation='${x} 0 -2'><Shape><Appearance><Material/></Appearance><Box/></Shape></Transform>`).join('');
    const text = `<X3D><Scene><Viewpoint position='0 0 10'/>${boxes}<Transform DEF='B'><Shape><Appearance><Material diffuseColor='1 0 0'/></Appearance><Sphere radius='0.5'/></Shape></Transform>
      <TimeSensor DEF='C' cycleInterval='1' loop='true'/><PositionInterpolator DEF='P' key='0 0.5 1' keyValue='-3 0 0 3 0 0 -3 0 0'/>
      <ROUTE fromNode='C' fromField='fraction_changed' toNode='P' toField='set_fraction'/><ROUTE fromNode='P' fromField='value_changed' toNode='B' toField='translation'/></Scene></X3D>`;
    const r = renderAnimatedSvg(text, { ...size, duration: 1, fps: 8 });
    for (let k = 0; k < 8; k++) expect(frameOf(r.svg, k, 8)).toEqual(still(playing(text, k / 8)));
    // the boxes' elements never change: each box polygon (as the boxes alone draw) is an element with nothing animated
    const alone = new Set(still(renderToString(`<X3D><Scene><Viewpoint position='0 0 10'/>${boxes}</Scene></X3D>`, size)));
    const fixed = new Set([...r.svg.matchAll(/<path d="M([^"]*)Z" fill="[^"]*"[^>]*><\/path>/g)].map((m) => m[1]!));
    expect(alone.size).toBeGreaterThan(10);
    for (const d of alone) expect(fixed.has(d)).toBe(true);
    // and the ball's move
    expect(r.svg).toMatch(/<animate attributeName="d"/);
  });

  it('the command writes it with --animate and --fps, and refuses what does not go with them', async () => {
    const out: string[] = [], err: string[] = [];
    const io = { stdout: (d: string | Uint8Array) => { out.push(String(d)); }, stderr: (t: string) => { err.push(t); } };
    expect(await main(['scenes/animation.x3d', '--animate', '0.5', '--fps', '4', '--width', '80', '--height', '60'], io)).toBe(0);
    expect(out.join('')).toMatch(/^<svg [^]*<animate attributeName=/);
    for (const [args, message] of [
      [['--fps', '4'], /--fps sets the frames a second of --animate/],
      [['--animate', '1', '--time', '2'], /give it or --time, not both/],
      [['--animate', '1', '-o', 'x.png'], /not PNG/],
      [['--animate', '0'], /--animate expects seconds above 0/],
      [['--animate', '100', '--fps', '60'], /more than 3600 frames/],
    ] as [string[], RegExp][]) {
      err.length = 0;
      expect(await main(['scenes/animation.x3d', ...args], io)).toBe(2);
      expect(err.join('')).toMatch(message);
    }
  });
});
