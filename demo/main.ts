// The demo page: every scene in scenes/ in one live Viewer, the original
// translator's perspective buttons, and the counts of the last frame; on a
// phone the menus fold behind a button, and `?` lists the keys.
import { Viewer, X3DParseError, decodeX3D, inflateX3D, type NavigationMode, type Style, type TessellationOption, type ViewName, type X3DScene } from '../src/index.js';
import { keysPanel } from '../src/element/keys-panel.js';
import { keysSentence } from '../src/ui/keys.js';

const scenes = import.meta.glob('../scenes/*.{x3d,x3dv}', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;
const names = Object.keys(scenes).sort((a, b) => (a.endsWith('/seed.x3d') ? -1 : b.endsWith('/seed.x3d') ? 1 : a.localeCompare(b)));

const $ = <T extends HTMLElement>(id: string): T => document.getElementById(id) as T;
const stage = $<HTMLDivElement>('stage');
const picker = $<HTMLSelectElement>('scene');
const tessellation = $<HTMLSelectElement>('tessellation');
const visibility = $<HTMLSelectElement>('visibility');
const shading = $<HTMLSelectElement>('shading');
const drawing = $<HTMLSelectElement>('drawing');
const navigation = $<HTMLSelectElement>('navigation');
const viewpoint = $<HTMLSelectElement>('viewpoint');
const stats = $<HTMLParagraphElement>('stats');
const messages = $<HTMLDivElement>('messages');

const fold = $<HTMLButtonElement>('fold');
const help = $<HTMLButtonElement>('help');
const keys = keysPanel(document, 'keys', (open) => help.setAttribute('aria-expanded', String(open)));
$<HTMLDivElement>('view').append(keys.element);

for (const name of names) picker.add(new Option(name.replace(/^.*\//, ''), name));

let viewer: Viewer | null = null;
let current = { text: scenes[names[0]!]!, file: names[0]!.replace(/^.*\//, '') };

function size(): [number, number] {
  const r = stage.getBoundingClientRect();
  return [Math.max(1, Math.round(r.width)), Math.max(1, Math.round(r.height))];
}

function showMessages(scene: X3DScene | null, error: unknown): void {
  messages.replaceChildren();
  if (error) {
    const box = document.createElement('div');
    box.className = 'error';
    box.textContent = error instanceof X3DParseError ? error.message : String(error);
    messages.append(box);
  }
  for (const w of scene?.warnings ?? []) {
    const p = document.createElement('p');
    p.className = 'warning';
    p.textContent = `${current.file}:${w.line}:${w.column}: ${w.message}`;
    messages.append(p);
  }
}

function build(): void {
  viewer?.destroy();
  const [width, height] = size();
  const t = tessellation.value as 'auto' | 'seed';
  viewer = new Viewer(stage, {
    width, height, tessellation: t as TessellationOption,
    visibility: visibility.value as 'exact' | 'painter', shading: shading.value as 'gouraud' | 'flat',
    style: drawing.value as Style,
  });
  // the regions and pen-and-ink code arrives on first use: report the picture once it is drawn
  const v = viewer;
  load();
  void v.styleReady.then(() => { if (viewer === v) report(); });
}

function load(): void {
  if (!viewer) return;
  try {
    const scene = viewer.load(current.text, { file: current.file });
    showMessages(scene, null);
    fillMenus(viewer);
    showPlay(viewer);
    keys.update(viewer.mode);
    // `?` lists the keys here too: the picture's description says so
    const desc = viewer.svg.querySelector('desc');
    if (desc?.textContent) desc.textContent = desc.textContent.replace(keysSentence(), keysSentence(true));
  } catch (e) {
    // The viewer keeps its last good picture; say why the new one failed.
    showMessages(null, e);
  }
  report();
}

/** Play or Pause, for a scene that moves. */
const play = $<HTMLButtonElement>('play');
function showPlay(v: Viewer): void {
  play.hidden = !v.animated;
  play.textContent = v.paused ? 'Play' : 'Pause';
  play.setAttribute('aria-pressed', String(!v.paused));
}
play.addEventListener('click', () => {
  if (!viewer) return;
  if (viewer.paused) viewer.play();
  else viewer.pause();
  showPlay(viewer);
});

/** The navigation modes the scene allows and its Viewpoints, for the two menus. */
function fillMenus(v: Viewer): void {
  navigation.replaceChildren(...v.modes.map((m) => new Option(m[0] + m.slice(1).toLowerCase(), m, false, m === v.mode)));
  const vps = v.viewpoints;
  viewpoint.replaceChildren(...(vps.length ? vps : ['(default view)']).map((d, i) => new Option(d, String(i), false, i === v.viewpoint)));
  viewpoint.disabled = vps.length < 2;
}

function report(): void {
  const s = viewer?.stats, st = viewer?.styleStats;
  if (!s) return;
  stats.textContent = `${s.polygonsIn} polygons in · ${s.culledBackface} back-facing · ${s.culledFrustum} off-screen`
    + ` · ${s.shapesCulled}/${s.shapes} shapes culled · ${s.occluded} hidden behind others · ${s.drawn} drawn${s.elements > 0 ? ` in ${s.elements} elements` : ''}`
    + ` · ${s.clusters} clusters, ${s.splits} fragments split off, ${s.rebuilds} rebuilt`
    + ` · ${s.gradients} gradients (+${s.shadingPieces} pieces)${s.hatches > 0 ? ` · ${s.hatches} hatched` : ''} · ${s.attributesWritten} attributes written`
    + ` · ${s.computeMs.toFixed(1)} ms compute + ${s.writeMs.toFixed(1)} ms DOM`
    + (st ? ` · ${st.regions} regions, ${st.strokes} strokes, ${st.outlines} outline pieces (${st.mapMs.toFixed(1)} ms map, ${st.inkMs.toFixed(1)} ms ink, in the DOM time)` : '')
    + (viewer!.quality > 0 ? ` · draft level ${viewer!.quality} while moving` : '');
}

picker.addEventListener('change', () => {
  current = { text: scenes[picker.value]!, file: picker.value.replace(/^.*\//, '') };
  load();
});
$<HTMLInputElement>('file').addEventListener('change', async (e) => {
  const f = (e.target as HTMLInputElement).files?.[0];
  if (!f) return;
  try {
    // any encoding, gzip-compressed or not: inflated within the byte limit, then decoded as the file says
    const bytes = await inflateX3D(new Uint8Array(await f.arrayBuffer()), 128 << 20, f.name);
    current = { text: decodeX3D(bytes, f.name), file: f.name };
  } catch (err) {
    showMessages(null, err);
    return;
  }
  load();
});
tessellation.addEventListener('change', build);
visibility.addEventListener('change', build);
shading.addEventListener('change', build);
drawing.addEventListener('change', build);
navigation.addEventListener('change', () => {
  if (!viewer) return;
  void viewer.setMode(navigation.value as NavigationMode);
  keys.update(viewer.mode);
});
fold.addEventListener('click', () => fold.setAttribute('aria-expanded', String(fold.getAttribute('aria-expanded') !== 'true')));
const toggleKeys = (): void => {
  if (keys.open) keys.hide();
  else if (viewer) keys.show(viewer.mode, document.activeElement);
};
help.addEventListener('click', toggleKeys);
stage.addEventListener('keydown', (e) => {
  if (e.altKey || e.ctrlKey || e.metaKey) return;
  if (e.key === '?') toggleKeys();
  else if (e.key === 'Escape' && keys.open) keys.hide();
  else return;
  e.preventDefault();
});
viewpoint.addEventListener('change', () => viewer?.setViewpoint(Number(viewpoint.value)));
for (const b of document.querySelectorAll<HTMLButtonElement>('[data-view]')) {
  b.addEventListener('click', () => {
    if (b.dataset.view === 'fit') viewer?.fitAll();
    else viewer?.view(b.dataset.view as ViewName | 'reset');
  });
}
// the counts follow every frame drawn, whatever moved the camera (stats are updated in place)
let shown = -1;
const follow = (): void => {
  const ms = viewer?.stats?.computeMs ?? -1;
  if (ms !== shown) {
    shown = ms;
    report();
  }
  requestAnimationFrame(follow);
};
requestAnimationFrame(follow);
new ResizeObserver(() => {
  const [w, h] = size();
  viewer?.resize(w, h);
}).observe(stage);

build();
