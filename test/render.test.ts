import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../src/render.js';
import { renderToString } from '../src/render-to-string.js';
import { SceneState } from '../src/scene/state.js';
import { frameToSvg } from '../src/svg/string.js';
import { parseXml, x3d } from './helpers/parse.js';
import { rasterize } from './reference/compare.mjs';
import { numbersOf, polygonsOf, rgb } from './helpers/svg.js';
import { orbit } from '../src/ui/navigate.js';
import { lumpyMesh } from './robustness/bombs.mjs';

const FLAT = { shading: 'flat' } as const;
const render = (scene: string, options = {}): string => renderToString(parseXml(x3d(scene)), options);
const lit = (geometry: string, material = ''): string =>
  `<Shape><Appearance><Material ${material}/></Appearance>${geometry}</Shape>`;

describe('a default Box from the default Viewpoint', () => {
  // Viewpoint at z = 10, fieldOfView π/4 on a 512 px square: f = 256 / tan(π/8) = 618.039 px.
  // The front face (z = 1) is 9 units away: half-width 618.039 / 9 = 68.671 px about the centre.
  const svg = render(lit('<Box/>'));
  const polys = polygonsOf(svg);

  it('projects to the exact expected square', () => {
    expect(polys).toHaveLength(1);
    const xs = polys[0]!.points.map((p) => p[0]), ys = polys[0]!.points.map((p) => p[1]);
    expect(Math.min(...xs)).toBe(187.3);
    expect(Math.max(...xs)).toBe(324.7);
    expect(Math.min(...ys)).toBe(187.3);
    expect(Math.max(...ys)).toBe(324.7);
  });

  it('shades the front face 0.8 under the headlight: rgb(204, 204, 204)', () => {
    expect(rgb(polys[0]!.fill)).toEqual([204, 204, 204]);
  });

  it('is a valid standalone SVG document with the size asked for', () => {
    expect(svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg" width="512" height="512" viewBox="0 0 512 512">')).toBe(true);
    expect(svg.trimEnd().endsWith('</svg>')).toBe(true);
  });
});

describe('renderToString', () => {
  it('draws a Shape without Material unlit white', () => {
    expect(polygonsOf(render('<Shape><Box/></Shape>'))[0]!.fill).toBe('#ffffff');
  });

  it('evaluates the X3D lighting equation for a coloured DirectionalLight', () => {
    // headlight off; red light, intensity 0.5, ambientIntensity 0.5, shining along −z onto the front face:
    // R = 1·(0.5·0.2 + 0.5·1)·0.8 = 0.48 → 122; G = B = 0
    const svg = render('<NavigationInfo headlight="false"/><DirectionalLight color="1 0 0" intensity="0.5" ambientIntensity="0.5"/>'
      + lit('<Box/>'));
    expect(rgb(polygonsOf(svg)[0]!.fill)).toEqual([122, 0, 0]);
  });

  it('lights with PointLight and SpotLight at the face centre (flat shading)', () => {
    // the Box's front face centre (0 0 1) is 2 from a light at 0 0 3: att = 1/d → 0.8 · 0.5 = 0.4 → 102
    const point = render('<NavigationInfo headlight="false"/><PointLight location="0 0 3" attenuation="0 1 0"/>' + lit('<Box/>'), FLAT);
    expect(rgb(polygonsOf(point)[0]!.fill)).toEqual([102, 102, 102]);
    // straight down the spot's axis: full light; 1 off the axis (spotAngle ≈ 0.46 > cutOffAngle): none
    const spot = (x: number): string => render(`<NavigationInfo headlight="false"/><SpotLight location="${x} 0 3" cutOffAngle="0.3"/>` + lit('<Box/>'), FLAT);
    expect(rgb(polygonsOf(spot(0))[0]!.fill)).toEqual([204, 204, 204]);
    expect(rgb(polygonsOf(spot(1))[0]!.fill)).toEqual([0, 0, 0]);
  });

  it('adds emissive colour and the specular term', () => {
    // headlight and viewer straight ahead of the face centre: N·H = 1, so specular = specularColor
    const svg = render(lit('<Box/>', 'diffuseColor="0.2 0.2 0.2" specularColor="0.5 0 0" emissiveColor="0 0 0.25" shininess="0.5"'), FLAT);
    const [r, g, b] = rgb(polygonsOf(svg)[0]!.fill);
    expect(r).toBe(Math.round((0.2 + 0.5) * 255));
    expect(g).toBe(Math.round(0.2 * 255));
    expect(b).toBe(Math.round(0.45 * 255));
  });

  it('turns transparency into fill opacity', () => {
    expect(polygonsOf(render(lit('<Box/>', 'transparency="0.25"')))[0]!.opacity).toBe(0.75);
  });

  it('culls back faces of solid geometry and draws them lit from their own side when solid is false', () => {
    const scene = new SceneState(parseXml(x3d(lit('<Box/>'))));
    const r = new Renderer(scene);
    r.render(cameraFor(scene), 512, 512);
    expect(r.frame.stats).toMatchObject({ polygonsIn: 6, culledBackface: 5, drawn: 1 });
    // inside a non-solid box, looking at the far wall: it is drawn, lit by the headlight
    const inside = render('<Viewpoint position="0 0 0"/>' + lit('<Box size="4 4 4" solid="false"/>'));
    // a 45° view from the centre of a 4-unit box sees only the far wall
    expect(polygonsOf(inside).map((p) => p.fill)).toEqual(['#cccccc']);
    expect(polygonsOf(inside)[0]!.points).toHaveLength(4);
  });

  it('culls shapes outside the view frustum whole: behind, and beyond each side', () => {
    // at depth 10 the view reaches 10·tan(π/8) ≈ 4.1 to each side; these spheres sit at 6
    const around = ['0 0 30', '16 0 0', '-16 0 0', '0 16 0', '0 -16 0']
      .map((t) => `<Transform translation="${t}">${lit('<Sphere/>')}</Transform>`).join('');
    const scene = new SceneState(parseXml(x3d(lit('<Box/>') + around)));
    const r = new Renderer(scene);
    r.render(cameraFor(scene), 512, 512);
    expect(r.frame.stats.shapesCulled).toBe(5);
    expect(r.frame.stats.drawn).toBe(1);
    // a sphere just inside the left edge is kept
    const edge = new SceneState(parseXml(x3d(`<Transform translation="-4.5 0 0">${lit('<Sphere/>')}</Transform>`)));
    const r2 = new Renderer(edge);
    r2.render(cameraFor(edge), 512, 512);
    expect(r2.frame.stats.shapesCulled).toBe(0);
    expect(r2.frame.stats.drawn).toBeGreaterThan(0);
  });

  it('accounts for every polygon: in = back-facing + outside the view + drawn', () => {
    const scene = new SceneState(parseXml(readFileSync('scenes/seed.x3d', 'utf8')));
    const r = new Renderer(scene);
    const camera = cameraFor(scene);
    for (const [x, y, z] of [[0, 1, 14], [0, 0, 0.5], [3, 3, 0], [-30, 0, 0], [0, 0, -14]]) {
      camera.position.set([x!, y!, z!]);
      r.render(camera, 400, 300);
      const s = r.frame.stats;
      // Gouraud shading may draw a polygon in several pieces
      expect(s.polygonsIn + s.shadingPieces).toBe(s.culledBackface + s.culledFrustum + s.drawn);
      expect(s.polygonsIn).toBeGreaterThan(0);
    }
  });

  it('tessellates a long thin cylinder by its radius, not its length', () => {
    const segments = (geometry: string): number => {
      const scene = new SceneState(parseXml(x3d(lit(geometry))));
      // flat shading: the outline alone decides (Gouraud asks for at least 16 segments)
      const r = new Renderer(scene, { shading: 'flat' });
      r.render(cameraFor(scene), 512, 512);
      return r.frame.stats.polygonsIn;
    };
    // A 0.1-unit radius 10 units away is ~6 px: 12 segments (+ 2 caps) keep its outline within
    // 0.5 px. Its length must not count as a radius (regression: it got 64 segments).
    expect(segments('<Cylinder radius="0.1" height="8"/>')).toBeLessThanOrEqual(12 + 2);
    expect(segments('<Cylinder radius="3" height="0.2"/>')).toBeGreaterThan(segments('<Cylinder radius="0.1" height="8"/>'));
  });

  it('rejects tessellation options that make no sense', () => {
    expect(() => render(lit('<Sphere/>'), { tolerancePx: -1 })).toThrow('tolerancePx must be a positive number');
    expect(() => render(lit('<Sphere/>'), { tessellation: { segments: Number.NaN } })).toThrow('tessellation must be');
  });

  it('never writes a NaN or a wild coordinate with the camera inside or touching objects', () => {
    for (const position of ['0 0 0', '0 0 1', '0 0 1.125', '0.99 0.99 0.99', '1 1 1', '0 0 -1']) {
      const svg = render(`<Viewpoint position="${position}"/>` + lit('<Box solid="false"/>') + lit('<Sphere radius="1.5" solid="false"/>'));
      const nums = numbersOf(svg);
      expect(nums.every(Number.isFinite)).toBe(true);
      expect(nums.every((v) => v >= -512 && v <= 1024)).toBe(true);
    }
  });

  it('paints back to front across shapes', () => {
    // a red box in front of a green one, overlapping on screen: green must come first
    const svg = render('<Transform translation="0.5 0 -5">' + lit('<Box/>', 'diffuseColor="0 1 0"') + '</Transform>'
      + lit('<Box/>', 'diffuseColor="1 0 0"'));
    const fills = polygonsOf(svg).map((p) => p.fill);
    expect(fills).toEqual(['#00ff00', '#ff0000']);
  });

  it('gives the seed translator\'s polygon counts with tessellation "seed"', () => {
    const counts = (file: string): number => {
      const scene = new SceneState(parseXml(readFileSync(`scenes/${file}`, 'utf8')));
      const r = new Renderer(scene, { tessellation: 'seed' });
      r.render(cameraFor(scene), 512, 512);
      return r.frame.stats.polygonsIn;
    };
    expect(counts('timing-cone.x3d')).toBe(32);
    expect(counts('timing-spheres-01.x3d')).toBe(64);
    expect(counts('timing-spheres-10.x3d')).toBe(640);
    expect(counts('timing-spheres-10-cone.x3d')).toBe(672);
  });

  it('is deterministic: the same input gives the same string', () => {
    const text = readFileSync('scenes/seed.x3d', 'utf8');
    expect(renderToString(parseXml(text))).toBe(renderToString(parseXml(text)));
  });

  it('renders the Viewpoint asked for, by number or description', () => {
    const scene = lit('<Box/>') + '<Viewpoint description="near" position="0 0 5"/><Viewpoint description="far" position="0 0 20"/>';
    const width = (svg: string): number => {
      const xs = polygonsOf(svg)[0]!.points.map((p) => p[0]);
      return Math.max(...xs) - Math.min(...xs);
    };
    expect(width(render(scene, { viewpoint: 'far' }))).toBeLessThan(width(render(scene, { viewpoint: 0 })));
    expect(width(render(scene, { viewpoint: 1 }))).toBe(width(render(scene, { viewpoint: 'far' })));
    expect(() => render(scene, { viewpoint: 5 })).toThrow('the scene has 2 Viewpoint(s); there is no number 5');
  });

  it('applies fieldOfView to the smaller side of the picture', () => {
    // the Box's front face is as tall on a wide picture as it is wide on a tall one
    const wide = polygonsOf(render(lit('<Box/>'), { width: 800, height: 400 }))[0]!.points;
    const tall = polygonsOf(render(lit('<Box/>'), { width: 400, height: 800 }))[0]!.points;
    const span = (ps: [number, number][], k: 0 | 1): number => Math.max(...ps.map((p) => p[k])) - Math.min(...ps.map((p) => p[k]));
    expect(span(wide, 1)).toBeCloseTo(span(tall, 0), 1);
    expect(span(wide, 1)).toBeCloseTo(2 * (200 / Math.tan(0.785398 / 2)) / 9, 0);
  });

  it('escapes the title and rejects a background that is not a colour', () => {
    const svg = render('<WorldInfo title="a &lt;b&gt; &amp; &quot;c&quot;"/>');
    expect(svg).toContain('<title>a &lt;b&gt; &amp; &quot;c&quot;</title>');
    expect(() => render('', { background: 'url(javascript:alert(1))' })).toThrow(RangeError);
    expect(render('', { background: null })).not.toContain('<rect');
  });
});

describe('Renderer', () => {
  it('draws a view the same whatever it drew before (regression: a vertex of an earlier shape\'s outline stayed pinned)', () => {
    // the seed scene turned: its shiny sphere is refined for each eye, a mesh of more faces than the one before it
    const text = readFileSync('scenes/seed.x3d', 'utf8');
    const view = (history: boolean, visibility: 'painter' | 'exact'): string => {
      const state = new SceneState(parseXml(text));
      const r = new Renderer(state, { visibility }), camera = cameraFor(state);
      if (history) r.render(camera, 320, 240);
      orbit(camera, camera.centerOfRotation, 0.7, 0.2);
      r.render(camera, 320, 240);
      // (after another view the sphere is drawn unrefined first, the frame before having seen it elsewhere)
      if (r.frame.stats.refinementsHeld > 0) r.render(camera, 320, 240);
      expect(r.frame.stats.refinementsHeld).toBe(0);
      return frameToSvg(r.frame, { precision: 2, background: null, title: '' });
    };
    for (const visibility of ['painter', 'exact'] as const) expect(view(true, visibility)).toBe(view(false, visibility));
  });

  it('keeps its tessellation to itself when renderers share a scene (regression: the first one\'s meshes were reused)', () => {
    const scene = new SceneState(parseXml(x3d(lit('<Sphere/>'))));
    const counts = [{ tessellation: 'seed' as const }, { tessellation: { segments: 16 } }, {}].map((o) => {
      const r = new Renderer(scene, o);
      r.render(cameraFor(scene), 512, 512);
      return r.frame.stats.polygonsIn;
    });
    expect(counts[0]).toBe(64);
    expect(counts[1]).toBe(16 * 8);
    expect(counts[2]).not.toBe(counts[0]);
  });

  it('rebuilds a mesh when its geometry changes', () => {
    const scene = new SceneState(parseXml(x3d(lit('<Cylinder/>'))));
    const r = new Renderer(scene, { tessellation: { segments: 12 } });
    const camera = cameraFor(scene);
    r.render(camera, 512, 512);
    expect(r.frame.stats.polygonsIn).toBe(14);
    scene.setField(scene.shapes[0]!.geometry, 'top', false);
    r.render(camera, 512, 512);
    expect(r.frame.stats.polygonsIn).toBe(13);
  });

  it('does no work when nothing changed, and recomputes when the camera or scene does', () => {
    const scene = new SceneState(parseXml(x3d('<Transform DEF="t">' + lit('<Sphere/>') + '</Transform>')));
    const r = new Renderer(scene);
    const camera = cameraFor(scene);
    expect(r.render(camera, 300, 200)).toBe(true);
    expect(r.render(camera, 300, 200)).toBe(false);
    camera.position[0] = 1;
    expect(r.render(camera, 300, 200)).toBe(true);
    expect(r.render(camera, 300, 201)).toBe(true);
    scene.setField(scene.scene.children[0]!, 'translation', '0 1 0');
    expect(r.render(camera, 300, 201)).toBe(true);
    expect(r.render(camera, 300, 201)).toBe(false);
  });
});

describe('mesh geometry', () => {
  const triangle = (colors: string, point = '-1 -1 0, 1 -1 0, 0 1 0'): string =>
    `<Shape><IndexedFaceSet coordIndex="0 1 2"><Coordinate DEF="c" point="${point}"/>${colors}</IndexedFaceSet></Shape>`;

  it('shows per-vertex colours of unlit geometry as they are, interpolated', () => {
    const svg = render(triangle('<Color color="1 0 0, 1 0 0, 1 0 0"/>'), FLAT);
    expect(polygonsOf(svg).map((p) => p.fill)).toEqual(['#ff0000']);
    // red to blue: a gradient between (nearly) the two
    const grad = render(triangle('<Color color="1 0 0, 1 0 0, 0 0 1"/>'));
    const stops = [...grad.matchAll(/stop-color="(#[0-9a-f]{6})"/g)].map((m) => rgb(m[1]!));
    expect(stops.length).toBeGreaterThanOrEqual(2);
    expect(Math.max(...stops.map((c) => c[0]!))).toBeGreaterThan(240);
    expect(Math.max(...stops.map((c) => c[2]!))).toBeGreaterThan(240);
    expect(stops.every((c) => c[1] === 0)).toBe(true);
  });

  it('redraws when a Coordinate changes, and bounds the mesh by its points', () => {
    const scene = new SceneState(parseXml(x3d(triangle(''))));
    const r = new Renderer(scene, FLAT);
    const camera = cameraFor(scene);
    r.render(camera, 200, 200);
    const before = [...r.frame.xy.subarray(0, 6)];
    expect(scene.shapes[0]!.bounds[3]).toBeCloseTo(Math.hypot(1, 1), 12);
    const coord = (scene.shapes[0]!.geometry as { coord: { nodeType: 'Coordinate' } }).coord;
    scene.setField(coord as never, 'point', '-2 -1 0, 2 -1 0, 0 1 0');
    expect(r.render(camera, 200, 200)).toBe(true);
    const after = [...r.frame.xy.subarray(0, 6)];
    expect(after[0]).toBeLessThan(before[0]!);
    expect(after[2]).toBeGreaterThan(before[2]!);
    expect(scene.shapes[0]!.bounds[3]).toBeCloseTo(Math.hypot(2, 1), 12);
  });

  it('draws an ElevationGrid as two triangles per cell, facing up', () => {
    const grid = '<Viewpoint position="1 5 1" orientation="1 0 0 -1.5707963"/><Shape><Appearance><Material/></Appearance>'
      + '<ElevationGrid xDimension="3" zDimension="3" xSpacing="1" zSpacing="1" height="0 0 0 0 0.5 0 0 0 0"/></Shape>';
    const scene = new SceneState(parseXml(x3d(grid)));
    const r = new Renderer(scene, FLAT);
    r.render(cameraFor(scene), 200, 200);
    // 4 cells, 8 triangles, all seen from above (solid: none would show from below)
    expect(r.frame.stats.polygonsIn).toBe(8);
    expect(r.frame.stats.culledBackface).toBe(0);
  });
});

describe('mesh edge cases', () => {
  it('leaves out a mesh with no points (regression: it was drawable, with bounds at the origin)', () => {
    const scene = new SceneState(parseXml(x3d('<Shape><IndexedFaceSet coordIndex="0 1 2"/></Shape><Transform translation="5 0 0"><Shape><Box/></Shape></Transform>')));
    expect(scene.shapes[0]!.drawable).toBe(false);
    const b = scene.bounds();
    expect(b[0]).toBeCloseTo(5, 12);
  });
});

describe('boxes under point and spot lights', () => {
  it('light a Box face with the pool in its middle, not only at its corners (a grid of vertices, Gouraud)', () => {
    // the front face's centre is 2 from a light at 0 0 3: att = 1/2 → 0.8 · 0.5 = 0.4 → 102 at the centre
    const state = new SceneState(parseXml(x3d('<NavigationInfo headlight="false"/><PointLight location="0 0 3" attenuation="0 1 0"/>' + lit('<Box/>'))));
    const r = new Renderer(state);
    r.render(cameraFor(state), 512, 512);
    expect(r.frame.stats.polygonsIn).toBeGreaterThan(6);
    const image = rasterize(frameToSvg(r.frame, { precision: 1, background: '#000000', title: '' }));
    const centre = image.pixels[(256 * 512 + 256) * 4]!;
    expect(Math.abs(centre - 102)).toBeLessThanOrEqual(3);
    // towards a corner, farther from the light: darker than the centre
    const corner = image.pixels[(192 * 512 + 320) * 4]!;
    expect(corner).toBeLessThan(centre - 10);
  });
});

describe('refinements made after the frame in a live picture (Renderer.deferRefinements)', () => {
  const SVG = { precision: 2, background: null, title: '' };
  // a shiny lumpy mesh (not convex): its highlight is followed from the eye, and its refined mesh needs its own order
  const text = x3d(lumpyMesh(24, 12).replace('<Material diffuseColor="0.8 0.6 0.4"/>', '<Material diffuseColor="0.8 0.6 0.4" specularColor="0.9 0.9 0.9" shininess="0.3"/>'));
  const setup = (defer: boolean) => {
    const state = new SceneState(parseXml(text));
    const r = new Renderer(state, {}), camera = cameraFor(state);
    r.deferRefinements = defer;
    r.render(camera, 320, 240);
    // a drag: draft frames, then the camera holds still
    r.setDraft(1);
    for (let i = 0; i < 3; i++) { orbit(camera, camera.centerOfRotation, 0.1, 0.05); r.render(camera, 320, 240); }
    r.setDraft(0);
    return { r, camera };
  };

  it('the first full-quality frame draws the base mesh and holds; after the task, the same view is the refined frame a picture drawn at once has', async () => {
    const now = setup(false), later = setup(true);
    now.r.render(now.camera, 320, 240);
    expect(now.r.frame.stats.refinementsHeld).toBe(0);
    later.r.render(later.camera, 320, 240);
    expect(later.r.frame.stats.refinementsHeld).toBe(1);
    // drawn from the base mesh: fewer polygons than the refined frame
    expect(later.r.frame.stats.drawn).toBeLessThan(now.r.frame.stats.drawn);
    await new Promise((ok) => setTimeout(ok, 0));
    expect(later.r.render(later.camera, 320, 240)).toBe(true);
    expect(later.r.frame.stats.refinementsHeld).toBe(0);
    expect(frameToSvg(later.r.frame, SVG)).toBe(frameToSvg(now.r.frame, SVG));
  });

  it('a frame before the task ran makes the refinement itself; a task the frames moved on from does nothing', async () => {
    const now = setup(false), later = setup(true);
    now.r.render(now.camera, 320, 240);
    later.r.render(later.camera, 320, 240);
    expect(later.r.frame.stats.refinementsHeld).toBe(1);
    // the viewer asks again at once: this frame refines, not waiting for the task
    expect(later.r.render(later.camera, 320, 240)).toBe(true);
    expect(later.r.frame.stats.refinementsHeld).toBe(0);
    expect(frameToSvg(later.r.frame, SVG)).toBe(frameToSvg(now.r.frame, SVG));
    await new Promise((ok) => setTimeout(ok, 0));
    // nothing changed since: the task left the frame as it was
    expect(later.r.render(later.camera, 320, 240)).toBe(false);
  });
});
