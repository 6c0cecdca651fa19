/**
 * The render loop, top to bottom. Per camera change:
 *
 *   1. scene    bring cached world matrices up to date (only what changed),
 *               each LOD's level and each Billboard's turn for the eye
 *   2. view     camera → view matrix, projection, frustum planes, lights
 *   3. shapes   pick each shape's tessellation for its size on screen,
 *               cull whole shapes by bounding sphere against the frustum
 *   4. sky      the bound Background's sky and ground bands, first in
 *               the frame (backdrop/)
 *   5. order    exact visibility: traverse the scene's tree of separating
 *               planes and its clusters' BSPs, back to front
 *   6. faces    back-face cull, clip in homogeneous space, project, shade,
 *               in that order — or, for 'painter', in any order followed
 *               by a sort on centre depth (faces/, shade/)
 *   7. lines    line and point geometry over the faces, cut exactly where
 *               the faces hide it (lines/); then each Text line drawn, as
 *               text for readers (text/labels.ts)
 *
 * Then the drawing style (style/draw.ts) makes the frame a picture, and a
 * writer (svg/) turns it into SVG text or a live <svg>; ARCHITECTURE.md
 * says what each stage hands to the next.
 *
 * Nothing here allocates per polygon or per vertex; a frame whose camera,
 * size and scene are unchanged is not recomputed at all.
 */

import { Sky } from './backdrop/sky.js';
import { room } from './base/buffers.js';
import { now } from './base/clock.js';
import * as mat4 from './math/mat4.js';
import type { Mesh } from './geometry/mesh.js';
import { LimitError, count } from './limits.js';
import { LineStage } from './lines/draw.js';
import { OptionError, resolveRender, type RenderOptions, type ResolvedRenderOptions } from './options.js';
import { Frame, type FrameStats } from './pipeline/frame.js';
import { BACK_THEN_FRONT, drawFragments, drawShape, facePass } from './faces/draw.js';
import { View } from './pipeline/view.js';
import { Palette } from './pipeline/palette.js';
import { Camera } from './scene/camera.js';
import type { SceneState, ShapeInstance } from './scene/state.js';
import { FogState } from './shade/fog.js';
import { LightSet } from './shade/lighting.js';
import { GOURAUD_MIN_RADIUS, GOURAUD_MIN_SEGMENTS, LEVELS, chooseLevel, detailOf } from './tessellate/detail.js';
import { meshOfGeometry } from './tessellate/faceset.js';
import { unitMesh, type Detail } from './tessellate/unit-meshes.js';
import { ExactVisibility } from './visibility/exact.js';
import type { ClusterBsp } from './visibility/bsp.js';
import { MovingShapes } from './visibility/moving.js';
import { Occlusion } from './visibility/occlusion.js';
import { paintersOrder } from './visibility/painter.js';
import type { MeshGeometryNode, PrimitiveNode, TextNode } from './x3d/graph.js';
import { faceName, faceOf } from './text/fonts.js';
import { needFace } from './text/font-files.js';
import { textLevel, textMesh } from './text/mesh.js';
import { layoutText } from './text/layout.js';
import { TextLabels } from './text/labels.js';
import { MeshBuilder } from './geometry/mesh.js';
import { solidOf } from './scene/bounds.js';
import { highlightTurn } from './shade/probe.js';
import { Refinements } from './shade/refined.js';
import { DraftMeshes } from './tessellate/simplify.js';
import { layerRuns } from './faces/texture.js';
import { Panorama } from './backdrop/panorama.js';

/** What a Text draws while its face is not read yet. */
const EMPTY_TEXT = new MeshBuilder().build({ convex: false });

/** The coarsest draft level (see Renderer.setDraft). */
export const DRAFT_LEVELS = 3;

/** Gouraud boxes under a point or spot light: screen pixels per grid cell, and at most 2^MAX_BOX_LEVEL cells a side. */
const BOX_CELL_PX = 24;
const MAX_BOX_LEVEL = 4;
/** Round primitives with a highlight: segments no shorter than this on screen, in pixels. */
const HIGHLIGHT_PX = 3;


/** Frames in a row whose moving shapes cost more to place than the static order costs to build, before those moved by events join it. */
const SETTLE_AFTER = 3;

export class Renderer {
  readonly frame = new Frame();
  private readonly view = new View();
  private readonly lights = new LightSet();
  private readonly fog = new FogState();
  private readonly fogWorld = mat4.create();
  private readonly sky = new Sky();
  private readonly up = new Float64Array(3);
  private readonly skyWorld = mat4.create();
  private readonly faces = facePass(this.frame);
  private readonly last = new Float64Array(12);
  private readonly current = new Float64Array(12);
  private lastSize = [-1, -1];
  private lastVersion = -1;
  private readonly options: ResolvedRenderOptions;
  /** The options as given; `options` differs from them at draft levels above 0. */
  private readonly full: ResolvedRenderOptions;
  private draftLevel = 0;
  private readonly sphereDetail: Detail[];
  private readonly roundDetail: Detail[];
  /** Per shape instance: the mesh drawn this frame, and its mesh before refinement, with the level and geometry version it was made for. */
  private meshes: (Mesh | null)[] = [];
  private bases: (Mesh | null)[] = [];
  private readonly refined = new Refinements();
  private readonly runScratch = { order: new Uint32Array(0) };
  private readonly panorama = new Panorama();
  /** Meshes read from files, simplified for draft frames (tessellate/simplify.ts). */
  private readonly drafts = new DraftMeshes((base, m) => this.prepareDraft(base, m));
  /** This frame's largest screen error, in pixels, of a mesh drawn simplified. */
  private simplifiedPx = 0;
  private levels = new Int32Array(0);
  private versions = new Int32Array(0);
  /**
   * Whether shapes that events move may join the static order when placing
   * them each frame costs more (default true). An animated SVG keeps them
   * apart, so the static order, and the elements it draws, stay the same
   * from frame to frame.
   */
  settleMoving = true;
  /** The last time the exact order of the static shapes was built, and frames in a row whose moving shapes cost more to place. */
  private staticBuildMs = 0;
  private costlyPlacing = 0;
  /** Per shape instance: 1 when it passed frustum culling this frame. */
  private visible = new Uint8Array(0);
  /** Per bounding box a group gives (SceneState.boxes): 1 when it is out of view this frame. */
  private boxOut = new Uint8Array(0);
  /** The exact visibility structure, for visibility 'exact'. */
  private readonly exact: ExactVisibility | null;
  private readonly occlusion = new Occlusion();
  private readonly moving = new MovingShapes();
  private readonly lines = new LineStage();
  private readonly palette = new Palette();
  private readonly labels = new TextLabels();

  constructor(readonly scene: SceneState, options: RenderOptions = {}) {
    this.options = resolveRender(options);
    this.full = { ...this.options };
    this.faces.gouraud = this.options.shading === 'gouraud';
    this.faces.meshOrder = this.options.visibility === 'exact';
    this.faces.overlap = this.options.seamOverlap;
    this.faces.masks = this.options.outlineMasks;
    // every pixel the true outline crosses covered: √2 past it, which lies past the polygonal outline by up to
    // twice the tessellation's tolerance (its corners lie inside the true outline, and its edges inside them)
    this.faces.rimReach = this.frame.outlines.reach = 1.5 + 2 * this.options.tolerancePx;
    this.faces.trueOutlines = this.options.tessellation === 'auto';
    this.faces.tolerance = this.options.shadingTolerance / 255;
    this.faces.tex.tolerance = this.options.textureTolerance;
    this.exact = this.options.visibility === 'exact' ? new ExactVisibility() : null;
    const t = this.options.tessellation;
    const levels = t === 'auto' ? LEVELS.length : 1;
    this.sphereDetail = Array.from({ length: levels }, (_, i) => detailOf(t, 'sphere', i));
    this.roundDetail = Array.from({ length: levels }, (_, i) => detailOf(t, 'round', i));
  }

  /**
   * Draft quality for frames drawn while the user moves the camera:
   * 0 renders as configured; 1 shades flat and draws meshes of
   * MIN_SIMPLIFIED_FACES faces or more simplified within max(1 px,
   * tolerancePx); 2 also makes 'auto' tessellation 4× coarser (fewer
   * polygons) and meshes within max(1 px, 4 × tolerancePx), 2 px by
   * default; 3 makes the tessellation 16× coarser, with at most 32
   * segments, and meshes within max(1 px, 16 × tolerancePx), 8 px by
   * default (errors as the simplifier estimates them:
   * tessellate/simplify.ts). Textures are cut for perspective within 4,
   * 16 and 64 × textureTolerance. The next render() recomputes.
   */
  setDraft(level: number): void {
    const l = Math.max(0, Math.min(DRAFT_LEVELS, Math.floor(level) || 0));
    if (l === this.draftLevel) return;
    this.draftLevel = l;
    const o = this.options, f = this.full;
    o.shading = l >= 1 ? 'flat' : f.shading;
    o.tolerancePx = f.tolerancePx * (l >= 3 ? 16 : l >= 2 ? 4 : 1);
    o.maxSegments = l >= 3 ? Math.min(32, f.maxSegments) : f.maxSegments;
    this.faces.gouraud = o.shading === 'gouraud';
    this.faces.masks = f.outlineMasks && l === 0;
    // textures within 4, 16, 64 × textureTolerance (2, 8, 32 px by default): a textured face's pieces are most of its cost
    o.textureTolerance = f.textureTolerance * (l >= 3 ? 64 : l >= 2 ? 16 : l >= 1 ? 4 : 1);
    this.faces.tex.tolerance = o.textureTolerance;
    this.invalidate();
  }

  /** The view of the last frame computed (camera, projection, frustum). */
  get currentView(): View {
    return this.view;
  }

  get draft(): number {
    return this.draftLevel;
  }

  /** Forces the next render() to recompute even if nothing changed. */
  invalidate(): void {
    this.lastVersion = -1;
  }

  /**
   * Computes the frame for this camera and size. Returns false (and leaves
   * the previous frame in place) when nothing that affects it has changed.
   */
  render(camera: Camera, width: number, height: number): boolean {
    const t0 = now();
    const scene = this.scene, view = this.view, frame = this.frame;
    // 1. scene: world matrices brought up to date, each LOD's level and each Billboard's turn for this eye; nothing changed, nothing to do
    scene.update();
    if (scene.lods.length > 0) scene.chooseLevels(camera.position[0]!, camera.position[1]!, camera.position[2]!);
    if (scene.billboards.length > 0) scene.turnBillboards(camera.position, camera.up(this.up));
    if (!this.changed(camera, width, height)) return false;
    // 2. view: camera → view, projection and frustum; this frame's lights and fog
    view.setup(camera, width, height);
    // NavigationInfo's visibilityLimit is the far plane; 0 is none
    const limit = scene.navigationInfo?.visibilityLimit ?? 0;
    view.far = limit > 0 ? limit : Infinity;
    this.lights.forFrame(view.forward, scene.lights);
    this.fog.set(scene.fog?.node ?? null, scene.worldOf(this.fogWorld, scene.fog?.parent ?? -1), camera.position);
    this.faces.begin(view, this.lights, scene.navigationInfo?.headlight ?? true, this.fog);
    // 3. shapes: each one's mesh for its size on screen, whole shapes culled —
    // before the frame is begun, so a view past maxPolygons leaves the last frame whole
    const culled = this.chooseMeshes();
    frame.begin(width, height);
    frame.overlap = this.faces.overlap;
    frame.textures = scene.textures;
    // 4. sky: the Background behind everything
    const bg = scene.background;
    if (bg && this.options.backdrop) {
      frame.stats.backdrop = this.sky.draw(frame, view, bg.node, scene.worldOf(this.skyWorld, bg.parent), this.options.shadingTolerance / 255);
      // and its panorama's images, in front of them
      frame.stats.backdrop += this.panorama.draw(frame, view, scene.panorama(), this.skyWorld, this.options.textureTolerance);
    }
    // 5–6. order and faces, into the frame
    if (this.exact) this.drawExact(this.exact);
    else this.drawPainter();
    // the lights over textured faces, each run of them one blending layer
    if (scene.textures.length > 0) layerRuns(frame, this.runScratch);
    // fills within a step of one another drawn in one, where the tolerance allows it (pipeline/palette.ts)
    if (this.options.shadingTolerance >= 1.5) this.palette.apply(frame);
    // 7. lines: strokes and dots over the faces, hidden where they are
    this.lines.draw(frame, view, scene.shapes, this.meshes, this.fog, this.options.shadingTolerance / 255);
    // and the strings of the Text drawn, as text for readers
    this.labels.label(frame, view, scene.shapes);
    this.tally(frame.stats, culled, t0);
    return true;
  }

  /** Whether the camera, the size or the scene changed since the last frame (and remembers them). */
  private changed(camera: Camera, width: number, height: number): boolean {
    camera.snapshot(this.current);
    // a frame that held refinements back is drawn again, refined, when nothing changes (FrameStats.refinementsHeld)
    if (this.scene.version === this.lastVersion && width === this.lastSize[0] && height === this.lastSize[1]
      && sameNumbers(this.current, this.last) && this.frame.stats.refinementsHeld === 0) {
      return false;
    }
    this.last.set(this.current);
    this.lastSize[0] = width;
    this.lastSize[1] = height;
    this.lastVersion = this.scene.version;
    return true;
  }

  /**
   * Stage 3: every drawable shape's mesh for this view, and whether its
   * bounding sphere is in the frustum (`visible`); returns how many are not.
   * Past maxPolygons it throws a LimitError and draws nothing.
   */
  private chooseMeshes(): number {
    const shapes = this.scene.shapes, view = this.view;
    if (this.levels.length < shapes.length) {
      this.levels = new Int32Array(shapes.length);
      this.versions = new Int32Array(shapes.length).fill(-1);
      this.visible = new Uint8Array(shapes.length);
    }
    // the bounding boxes the file gives its groups: what one leaves out of view, all it holds is out of view
    const boxes = this.scene.boxes;
    this.boxOut = room(this.boxOut, boxes.length);
    for (let b = 0; b < boxes.length; b++) {
      const q = boxes[b]!.sphere;
      this.boxOut[b] = view.sphereOutside(q[0]!, q[1]!, q[2]!, q[3]!) || view.sphereBeyond(q) ? 1 : 0;
    }
    let polygons = 0, culled = 0;
    this.simplifiedPx = 0;
    const refine = this.options.shading === 'gouraud' && this.draftLevel === 0;
    for (const s of shapes) {
      this.visible[s.id] = 0;
      if (!s.drawable || s.kind === 'strokes') continue; // lines and points: the line stage's
      const mesh = this.meshes[s.id] = this.meshFor(s);
      if (mesh.faceCount === 0) continue;
      if ((polygons += mesh.faceCount) > this.options.maxPolygons) {
        this.lastVersion = -1; // nothing was drawn: the next call tries again
        throw new LimitError(`the scene needs more than ${count(this.options.maxPolygons)} polygons in this view; the limit is maxPolygons `
          + '(a coarser tessellation or tolerancePx lowers the count)', 'maxPolygons', this.options.maxPolygons);
      }
      if ((s.box >= 0 && this.boxOut[s.box] === 1)
        || view.sphereOutside(s.bounds[0]!, s.bounds[1]!, s.bounds[2]!, s.bounds[3]!) || view.sphereBeyond(s.bounds)
        || this.fog.beyond(s.bounds[0]!, s.bounds[1]!, s.bounds[2]!, s.bounds[3]!)) {
        culled++;
        continue;
      }
      this.visible[s.id] = 1;
    }
    // the shapes in view, refined where their lighting needs it (Gouraud, full quality), within what maxPolygons leaves
    this.refined.beginFrame();
    this.frameNumber++;
    if (refine) {
      let room = this.options.maxPolygons - polygons;
      // a live picture makes a new refinement in a task after the frame (refineLater) and this frame draws the base
      // mesh — not its first frame, which is drawn whole, nor a frame after one that held, which is there to refine
      const later = this.deferRefinements && this.exact !== null && this.frameNumber > 1 && this.frame.stats.refinementsHeld === 0;
      for (const s of shapes) {
        const mesh = this.meshes[s.id];
        if (this.visible[s.id] !== 1 || !mesh) continue;
        const fine = this.refined.meshFor(s, mesh, solidOf(s.geometry), s.kind === 'mesh', view, this.lights, mesh.faceCount + room,
          this.scene.navigationInfo?.headlight ?? true, later);
        if (fine !== mesh && fine.faceCount - mesh.faceCount <= room) {
          this.meshes[s.id] = fine;
          room -= fine.faceCount - mesh.faceCount;
        }
      }
      if (this.refined.deferred.length > 0) this.refineLater(this.refined.deferred.slice(), room);
    }
    return culled;
  }

  /** The frame's counts and compute time. */
  private tally(stats: FrameStats, culled: number, t0: number): void {
    stats.shapes = this.scene.shapes.length;
    stats.shapesCulled += culled; // the line stage counted its own
    if (this.exact?.fallback) {
      // the scene's order cost more than the budget to build: one sorted whole
      stats.clusters = 1;
      stats.clustersSorted = 1;
    }
    stats.drawn = this.frame.count;
    stats.simplifiedPx = this.simplifiedPx;
    stats.refinementsHeld = this.refined.held;
    stats.computeMs = now() - t0;
  }

  /** The mesh shape `id` was drawn with in the last frame (null if never drawn). */
  meshOf(id: number): Mesh | null {
    return this.meshes[id] ?? null;
  }

  private drawPainter(): void {
    const frame = this.frame, meshes = this.meshes;
    for (const s of this.scene.shapes) {
      const mesh = meshes[s.id];
      if (!s.drawable || !mesh || mesh.faceCount === 0) continue;
      if (this.visible[s.id] === 0) {
        frame.stats.polygonsIn += mesh.faceCount;
        frame.stats.culledFrustum += mesh.faceCount;
        continue;
      }
      drawShape(this.faces, s, mesh, solidOf(s.geometry));
    }
    paintersOrder(frame);
  }

  private drawExact(x: ExactVisibility): void {
    const frame = this.frame, stats = frame.stats, meshes = this.meshes, shapes = this.scene.shapes;
    const view = this.view;
    const before = now();
    x.prepare(this.scene, meshes);
    if (x.stats.rebuilds > 0) this.staticBuildMs = now() - before;
    if (x.fallback) {
      this.drawPainter();
      return;
    }
    x.traverse(view, this.visible);
    stats.occluded = this.occlusion.run(x, view, shapes, meshes, this.visible);
    const hidden = this.occlusion.hidden;
    // shapes and clusters left out whole
    for (const s of shapes) {
      const mesh = meshes[s.id];
      if (!s.drawable || !mesh || this.visible[s.id] === 1 || x.clusterOf[s.id]! >= 0) continue;
      stats.polygonsIn += mesh.faceCount;
      stats.culledFrustum += mesh.faceCount;
    }
    // shapes that turn with the viewer, slotted into the static order
    const moving = this.moving, placing = now();
    moving.place(x, view, shapes, meshes, this.visible, x.tolerance, this.scene.movingVersion);
    // slotting moving shapes in (and clustering them with what they meet) costing more frame after frame than
    // building the static order: shapes that events move are built into it instead (SceneState.settleAnimated)
    this.costlyPlacing = now() - placing > Math.max(this.staticBuildMs, 1) ? this.costlyPlacing + 1 : 0;
    if (this.settleMoving && this.costlyPlacing >= SETTLE_AFTER && this.scene.settleAnimated()) this.costlyPlacing = 0;
    stats.moving = moving.count;
    for (const c of moving.clusters) stats.moving += c.moving.length;
    stats.movingConflicts = moving.conflicts;
    let next = 0, merged = 0;
    let unseen = x.stats.fragments; // cluster fragments, less those of the clusters drawn
    for (let k = 0; k < x.count; k++) {
      while (next < moving.count && moving.at[next]! <= k) this.drawMoving(x, moving.ids[next++]!);
      while (merged < moving.clusters.length && moving.clusters[merged]!.at <= k) this.drawMerged(x, moving.clusters[merged++]!.bsp!);
      const item = x.order[k]!;
      if (moving.absorbed[k] === 1) {
        // drawn in a cluster with the moving shapes that intersect it
        const id = x.itemShape(item);
        if (id < 0) unseen -= x.clusters[x.itemCluster(item)]!.bsp!.fragments;
        continue;
      }
      const id = x.itemShape(item);
      if (hidden[k] === 1) {
        const c = id >= 0 ? null : x.clusters[x.itemCluster(item)]!.bsp!;
        const faces = c ? c.fragments : meshes[id]!.faceCount;
        if (c) unseen -= faces;
        stats.polygonsIn += faces;
        stats.culledOccluded += faces;
        continue;
      }
      if (id >= 0) {
        const s = shapes[id]!;
        drawShape(this.faces, s, meshes[id]!, solidOf(s.geometry), BACK_THEN_FRONT);
        continue;
      }
      const c = x.itemCluster(item), bsp = x.clusters[c]!.bsp!;
      const n = x.clusterOrder(c, view, shapes);
      unseen -= bsp.fragments;
      stats.polygonsIn += bsp.fragments;
      const kept = drawFragments(this.faces, bsp, x.instanceOf(c, shapes), x.fragments, 0, n, shapes, meshes);
      stats.culledBackface += bsp.fragments - kept;
    }
    while (next < moving.count) this.drawMoving(x, moving.ids[next++]!);
    while (merged < moving.clusters.length) this.drawMerged(x, moving.clusters[merged++]!.bsp!);
    stats.polygonsIn += unseen;
    stats.culledFrustum += unseen;
    for (let i = 0; i < frame.count; i++) frame.order[i] = i;
    stats.splits = x.stats.splits;
    stats.rebuilds = x.stats.rebuilds;
    stats.clusters = x.stats.clusters;
    stats.clustersSorted = x.stats.sorted;
  }

  /** A shape in a Billboard: a convex body back faces first, any other mesh through its object-space BSP. */
  private drawMoving(x: ExactVisibility, id: number): void {
    const s = this.scene.shapes[id]!, mesh = this.meshes[id]!;
    if (mesh.convex) {
      drawShape(this.faces, s, mesh, solidOf(s.geometry), BACK_THEN_FRONT);
      return;
    }
    const n = x.shapeOrder(s, mesh, this.view), bsp = x.lastShapeBsp!;
    const stats = this.frame.stats;
    stats.polygonsIn += bsp.fragments;
    stats.culledBackface += bsp.fragments - drawFragments(this.faces, bsp, s, x.fragments, 0, n, this.scene.shapes, this.meshes);
  }

  /** A cluster of the frame: moving shapes with the static ones they intersect (visibility/moving.ts). */
  private drawMerged(x: ExactVisibility, bsp: ClusterBsp): void {
    const stats = this.frame.stats;
    const n = x.orderOf(bsp, this.view);
    stats.polygonsIn += bsp.fragments;
    stats.culledBackface += bsp.fragments - drawFragments(this.faces, bsp, null, x.fragments, 0, n, this.scene.shapes, this.meshes);
  }

  /** Some PointLight or SpotLight reaches the shape. */
  private positionallyLit(s: ShapeInstance): boolean {
    const lights = this.scene.lights;
    for (const i of s.lights) if (lights[i]!.node.nodeType !== 'DirectionalLight') return true;
    return false;
  }

  /**
   * A Text's glyph mesh, flattened for its em's size on screen (text/):
   * nothing until its face is read (in a page it is fetched, and the next
   * frame after it arrives draws it).
   */
  private textMeshFor(s: ShapeInstance, g: TextNode): Mesh {
    const name = faceName(g.fontStyle), face = needFace(name) ? faceOf(name) : null;
    const id = s.id;
    if (!face) {
      this.versions[id] = -1; // try again next frame
      return (this.bases[id] = EMPTY_TEXT);
    }
    const v = this.view;
    const distance = Math.max(Math.hypot(s.bounds[0]! - v.eye[0]!, s.bounds[1]! - v.eye[1]!, s.bounds[2]! - v.eye[2]!) - s.bounds[3]!, v.near);
    const em = (v.focal * (g.fontStyle?.size ?? 1) * mat4.maxScale(s.object)) / distance;
    const level = textLevel(em, this.options.tolerancePx);
    const cached = this.bases[id];
    if (cached && cached !== EMPTY_TEXT && this.levels[id] === level && this.versions[id] === s.geometryVersion) return cached;
    const mesh = textMesh(g, face, level);
    this.labels.keep(id, layoutText(g, face).lines);
    this.bases[id] = mesh;
    this.levels[id] = level;
    this.versions[id] = s.geometryVersion;
    return mesh;
  }

  private meshFor(s: ShapeInstance): Mesh {
    const g = s.geometry;
    const o = this.options;
    let level = 0;
    if (o.tessellation === 'auto' && s.kind !== 'box' && s.kind !== 'mesh') {
      const v = this.view;
      const dx = s.bounds[0]! - v.eye[0]!, dy = s.bounds[1]! - v.eye[1]!, dz = s.bounds[2]! - v.eye[2]!;
      // Distance from the eye to the nearest point of the bounding sphere's
      // surface — from inside, the surface is still at least this far away.
      const distance = Math.max(Math.abs(Math.hypot(dx, dy, dz) - s.bounds[3]!), v.near);
      const current = this.bases[s.id] ? this.levels[s.id]! : -1;
      const radius = (v.focal * s.roundRadius) / distance;
      // Gouraud: enough segments for the shading, and for a highlight to span a few vertices — the normals
      // turning by its half-width, twice highlightTurn, a segment (down to HIGHLIGHT_PX per segment)
      const least = o.shading === 'gouraud' && radius >= GOURAUD_MIN_RADIUS
        ? Math.max(GOURAUD_MIN_SEGMENTS, Math.min(Math.PI / highlightTurn(s.material), (2 * Math.PI * radius) / HIGHLIGHT_PX)) : 0;
      level = chooseLevel(radius, o.tolerancePx, o.maxSegments, current, least);
    } else if (s.kind === 'box' && o.shading === 'gouraud' && this.positionallyLit(s)) {
      // A point or spot light's pool needs vertices inside a face: a grid of
      // about BOX_CELL_PX per cell on screen, in powers of two (level = log2 cells).
      const v = this.view;
      const distance = Math.max(Math.hypot(s.bounds[0]! - v.eye[0]!, s.bounds[1]! - v.eye[1]!, s.bounds[2]! - v.eye[2]!) - s.bounds[3]!, v.near);
      const size = (v.focal * 2 * s.bounds[3]!) / distance;
      level = Math.max(0, Math.min(MAX_BOX_LEVEL, Math.ceil(Math.log2(Math.max(1, size / BOX_CELL_PX)))));
    }
    if (g.nodeType === 'Text') return this.textMeshFor(s, g);
    const id = s.id;
    const cached = this.bases[id];
    if (!cached || this.levels[id] !== level || this.versions[id] !== s.geometryVersion) {
      this.bases[id] = s.kind === 'mesh' ? meshOfGeometry(g as MeshGeometryNode, this.options.normals, textured(s))
        : unitMesh(g as PrimitiveNode, (s.kind === 'sphere' ? this.sphereDetail : this.roundDetail)[level]!, 2 ** level);
      this.levels[id] = level;
      this.versions[id] = s.geometryVersion;
    }
    const mesh = this.bases[id]!;
    // (a simplified mesh's faces lie on none of the file's, so a textured one keeps its own)
    return s.kind === 'mesh' && this.draftLevel > 0 && !textured(s) ? this.draftOf(s, mesh) : mesh;
  }

  /**
   * In a live picture (a Viewer sets it): a shape whose lighting refinement
   * must be made anew (the camera moved, or a light) is drawn from its base
   * mesh, and the refinement — the refined mesh and its exact-visibility
   * order — made in a task after the frame, so letting go of a drag shows
   * the full-quality picture at once and its refined highlights a moment
   * later (FrameStats.refinementsHeld asks the viewer for that frame). Off,
   * as for a picture drawn once, the frame makes it.
   */
  deferRefinements = false;
  private frameNumber = 0;
  private released = false;

  private refineLater(ids: number[], room: number): void {
    const at = this.frameNumber;
    setTimeout(() => {
      // a frame since (the camera moved on) asked for its own
      if (this.released || this.frameNumber !== at) return;
      for (const id of ids) {
        const s = this.scene.shapes[id], base = s ? this.meshes[id] : null;
        if (!s || !base) continue;
        const fine = this.refined.meshFor(s, base, solidOf(s.geometry), s.kind === 'mesh', this.view, this.lights, base.faceCount + room,
          this.scene.navigationInfo?.headlight ?? true, false);
        if (fine !== base && this.exact && !base.convex) this.exact.prepareMesh(s, fine);
      }
    }, 0);
  }

  /** A simplified mesh just made (in a task of its own): its exact-visibility order built there too, not in the next frame. */
  private prepareDraft(base: Mesh, m: Mesh): void {
    // a shape whose mesh is not convex is a cluster of its own, ordered by its mesh's BSP, whatever mesh it draws
    if (!this.exact || base.convex) return;
    for (const s of this.scene.shapes) {
      if (this.bases[s.id] === base) {
        this.exact.prepareMesh(s, m);
        return;
      }
    }
  }

  /** A file's mesh while the camera moves: simplified within the draft's tolerance where that saves faces. */
  private draftOf(s: ShapeInstance, base: Mesh): Mesh {
    const mesh = this.drafts.meshFor(base, this.pixelsPerUnit(s), Math.max(1, this.options.tolerancePx));
    this.simplifiedPx = Math.max(this.simplifiedPx, this.drafts.lastErrorPx);
    return mesh;
  }

  /**
   * Pixels per unit of the shape's own space at the nearest depth of its
   * bounding sphere, in the last frame's view: a length l at depth z spans
   * focal · l / z pixels, and z is at most the distance, so off the axis
   * this is more than the distance would give.
   */
  private pixelsPerUnit(s: ShapeInstance): number {
    const v = this.view, e = v.eye, f = v.forward;
    const depth = (s.bounds[0]! - e[0]!) * f[0]! + (s.bounds[1]! - e[1]!) * f[1]! + (s.bounds[2]! - e[2]!) * f[2]! - s.bounds[3]!;
    return (v.focal * mat4.maxScale(s.object)) / Math.max(depth, v.near);
  }

  /** Stops the work this renderer left for later (simplified meshes still to be made): a viewer lets it go. */
  release(): void {
    this.released = true;
    this.drafts.stop();
  }

  /**
   * Asks for the simplified meshes the draft levels would draw from the
   * last frame's view, to be made between frames (tessellate/simplify.ts):
   * a viewer calls this after its first picture, so that the first motion
   * is as quick as the later ones.
   */
  prepareDrafts(): void {
    for (const s of this.scene.shapes) {
      const base = this.bases[s.id];
      if (s.kind !== 'mesh' || this.visible[s.id] !== 1 || !base) continue;
      const px = this.pixelsPerUnit(s);
      // the tolerances of draft levels 1, 2 and 3 (setDraft); the last asked is made first, so the coarsest,
      // which serves the slowest scenes, is asked last
      for (const f of [1, 4, 16]) this.drafts.prefetch(base, px, Math.max(1, this.full.tolerancePx * f));
    }
  }
}

function sameNumbers(a: Float64Array, b: Float64Array): boolean {
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** Picks a Viewpoint by index or description; the first one (bound by default) when omitted. */
export function cameraFor(scene: SceneState, viewpoint?: number | string): Camera {
  // by default the scene's own first Viewpoint (one in an inlined file is never bound first)
  let vp = scene.viewpoints[0]?.inlined === false ? scene.viewpoints[0] : null;
  if (typeof viewpoint === 'number') {
    vp = scene.viewpoints[viewpoint] ?? null;
    if (!vp) throw new OptionError(`the scene has ${scene.viewpoints.length} Viewpoint(s); there is no number ${viewpoint}`);
  } else if (typeof viewpoint === 'string') {
    vp = scene.viewpoints.find((v) => v.node.description === viewpoint || v.node.DEF === viewpoint) ?? null;
    if (!vp) throw new OptionError(`no Viewpoint has description or DEF '${viewpoint}'`);
  }
  return Camera.from(vp, scene.navigationInfo);
}

/** Whether a shape's Appearance has a texture: its file mesh is made with texture coordinates. */
function textured(s: ShapeInstance): boolean {
  return (s.shape.appearance?.texture ?? null) !== null;
}
