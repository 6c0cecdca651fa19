/**
 * The scene as the renderer consumes it: the graph flattened once into
 * shape instances (one per path to a Shape, so a USE'd subtree is drawn
 * wherever it is used), each holding its world matrix, its inverse and
 * normal matrix, its world bounding sphere, its resolved material, fill and
 * line properties, and the lights that reach it (ISO/IEC 19775-1 17.2.1): a light that is not
 * `global` lights its siblings and their descendants, a global one every
 * shape in the scene; a PointLight or SpotLight besides reaches no farther
 * than its radius (17.2.2.4), so a shape whose bounding sphere lies wholly
 * outside a light's sphere of influence is left out of that light's list.
 *
 * Matrices are cached: `setField` on a Transform marks it changed, and the
 * next `update()` recomputes only the instances below it, and the light
 * lists of the shapes that moved (of every shape when a light changed).
 *
 * What DEF/USE shares stays shared: each Transform instance (one per path)
 * keeps one world matrix, computed from its parent's, so a shape costs a
 * matrix however deep it sits; a USE'd Shape's resolved material, fill and
 * line properties, and a USE'd mesh's points and bounds, are one object for
 * all its instances. Limits are checked as the scene is flattened, before
 * anything is built for it: shapes (maxShapes), nodes visited, nesting
 * (maxDepth) and the polygons its meshes declare, times their instances
 * (maxPolygons).
 */

import { grow, room } from '../base/buffers.js';
import { LimitError, count } from '../limits.js';
import { limitOf, type Limits } from '../options.js';
import * as mat4 from '../math/mat4.js';
import { coerceField } from '../x3d/create.js';
import type { FieldValue } from '../x3d/fields.js';
import type {
  BackgroundNode, StrokeGeometryNode, TextNode, BillboardNode, ChildNode, InlineNode, FogNode, MeshGeometryNode, GeometryNode, LightNode, NavigationInfoNode, ShapeNode, TransformNode,
  X3DNode, X3DScene,
} from '../x3d/graph.js';
import { declaredPolygons, isMeshGeometry } from '../x3d/indices.js';
import { AnimatedShapes } from './animated.js';
import { SensorScopes } from './sensors.js';
import { appearanceChanged, meshDataChanged, placeShape } from './changes.js';
import { BindingStacks, type BoundInstance } from './binding.js';
import { declaredSegments, isStrokeGeometry } from '../x3d/strokes.js';
import { declaredTextPolygons } from '../x3d/text-check.js';
import { InlineCycleError } from '../x3d/inlines.js';
import { backgroundCss, resolveFill, resolveLine, resolveMaterial, type ResolvedFill, type ResolvedLine, type ResolvedMaterial } from './appearance.js';
import { kindOf, pointsBounds, pointsOf, sphereAround } from './bounds.js';
import type { BoxInstance, ShapeInstance, ViewpointInstance } from './instances.js';
import { relist, type LightInstance } from './lights.js';
import { NO_GATES, innermostAnchor, lodLevel, open, type Gate, type LodInstance } from './gates.js';
import { billboardTurn } from './billboard.js';
import { localMatrix, sameMatrix, type LocalMatrix } from './transform.js';
import { TextureImages, emptyTexture, panoramaImages, resolveTexture, texturedMaterial, type ResolvedTexture, type TextureImage } from './texture.js';

export type { PrimitiveKind } from './bounds.js';
export type { BoxInstance, ShapeInstance, ViewpointInstance } from './instances.js';
export type { LightInstance } from './lights.js';
export { MAX_SHAPE_LIGHTS } from './lights.js';

const isLight = (n: ChildNode): n is LightNode =>
  n.nodeType === 'DirectionalLight' || n.nodeType === 'PointLight' || n.nodeType === 'SpotLight';

const _m = mat4.create();
const _s = mat4.create();
const _old = mat4.create();
const _eye = new Float64Array(3);
const _up = new Float64Array(3);

/** What one Shape node resolves to, shared by all its instances. */
interface ResolvedLook {
  readonly material: ResolvedMaterial;
  readonly fill: ResolvedFill;
  readonly line: ResolvedLine;
  readonly texture: ResolvedTexture;
  /** The file its texture's urls are relative to: the Inline's it was read from, or null. */
  readonly base: string | null;
}

/** What one mesh geometry node's points are, shared by all its instances (ShapeInstance.hull). */
interface MeshPoints {
  points: Float64Array;
  readonly bounds: Float64Array;
}

/** hullBounds of a primitive (it has no points). */
const NO_POINTS = new Float64Array(4);

export class SceneState {
  readonly shapes: ShapeInstance[] = [];
  readonly lights: LightInstance[] = [];
  readonly viewpoints: ViewpointInstance[] = [];
  /**
   * Transform instances (one per path to a Transform) in the order they
   * were met, each after the one it sits in: their nodes, the instance each
   * sits in (−1 for none), and their world matrices, 16 numbers each.
   */
  readonly transformNodes: (TransformNode | BillboardNode)[] = [];
  transformParents = new Int32Array(64);
  worlds = new Float64Array(64 * 16);
  /** The Transform instances that are Billboards, and each one's turn (a local matrix, 16 numbers per instance). */
  readonly billboards: number[] = [];
  private turns = new Float64Array(0);
  /** Per Transform instance: 1 when it is, or sits in, a Billboard; and 1 when it is one that turned in this pass. */
  private turning = new Uint8Array(64);
  private turned = new Uint8Array(0);
  private readonly turnMatrices = new Map<number, mat4.Mat4>();
  /** The bound NavigationInfo (events may bind another: bind()). */
  navigationInfo: NavigationInfoNode | null;
  readonly title: string;
  /** The first WorldInfo's info strings. */
  readonly worldInfo: readonly string[];
  /** Polygons the scene's meshes declare, each mesh once per instance (primitives, whose count depends on the view, not included). */
  readonly meshPolygons: number;
  /** Increments on every change that can alter the picture. */
  version = 0;
  /** Every path to an LOD node. */
  readonly lods: LodInstance[] = [];
  /** The bounding boxes grouping nodes give (ShapeInstance.box), one per path. */
  readonly boxes: BoxInstance[] = [];
  /** How many Inlines the node being flattened is inside, and which. */
  private inlined = 0;
  private readonly inlinePath: InlineNode[] = [];
  /** The box the shapes being flattened are inside (walk), −1 for none. */
  private box = -1;
  /** The nodes a ROUTE reaches (the scene's and its Inlines'): what sits under them may change from frame to frame. */
  private readonly animated = new Set<X3DNode>();
  /** Per Transform instance: a route reaches it or one above it; and the shapes that events may move. */
  private routed = new Uint8Array(64);
  private readonly animatable = new AnimatedShapes();
  private readonly sensorScopes = new SensorScopes();
  /** Every sensor of the scene, with the Transform instance whose coordinates it reports in and its path's grouping nodes. */
  readonly sensors = this.sensorScopes.all;
  /** Increments whenever some shape's placementVersion does. */
  placementVersion = 0;
  /** Increments when shapes stop being placed frame by frame (settleAnimated). */
  movingVersion = 0;

  private readonly locals = new Map<TransformNode, LocalMatrix>();
  /** Per Transform instance: 1 when the current refresh recomputed its world matrix. */
  private moved = new Uint8Array(0);
  /** Per shape (by id): the lights declared beside it or beside an ancestor, global or not, outermost first. */
  private readonly scopes: (readonly number[])[] = [];
  /** Shapes placed again by the current refresh (reused). */
  private readonly placed: ShapeInstance[] = [];
  /** How many lights are PointLights or SpotLights. */
  private positional = 0;
  private readonly changed = new Set<X3DNode>();
  private navigation: NavigationInfoNode | null = null;
  /** The bound Background (the first one) and the Transform instance it sits in. */
  background: { readonly node: BackgroundNode; readonly parent: number } | null = null;
  /** The bound Fog (the first one) and the Transform instance it sits in. */
  fog: { readonly node: FogNode; readonly parent: number } | null = null;
  /** Every Background, Fog and NavigationInfo met, on the binding stacks events bind and unbind them on. */
  private readonly bindables = new BindingStacks();
  private worldTitle = '';
  private info: string[] | null = null;
  private readonly looks = new Map<ShapeNode, ResolvedLook>();
  private readonly images = new TextureImages();
  /** The scene's texture images, one per texture node (TextureImage.id indexes it). */
  get textures(): readonly TextureImage[] {
    return this.images.list;
  }
  private readonly points = new Map<GeometryNode, MeshPoints>();

  private readonly maxShapes: number;
  private readonly maxLights: number;
  private readonly maxDepth: number;
  private readonly maxPolygons: number;
  /** Nodes visited while flattening, against 8 × maxShapes (empty groups USEd over and over cost time too). */
  private visited = 0;
  private polygons = 0;
  /** Per mesh geometry node: its declared polygons and its instances so far. */
  private readonly meshUses = new Map<GeometryNode, { polygons: number; uses: number }>();

  /**
   * Flattens the scene. Throws LimitError when DEF/USE expands it past a
   * limit: more than `maxShapes` shapes (a few nested groups, each USEd ten
   * times, make billions), nesting deeper than `maxDepth`, or meshes that
   * declare more than `maxPolygons` polygons in all.
   */
  constructor(readonly scene: X3DScene, options: Pick<Limits, 'maxShapes' | 'maxLights' | 'maxDepth' | 'maxPolygons'> = {}) {
    this.maxShapes = limitOf(options, 'maxShapes');
    this.maxLights = limitOf(options, 'maxLights');
    this.maxDepth = limitOf(options, 'maxDepth');
    this.maxPolygons = limitOf(options, 'maxPolygons');
    for (const r of scene.routes ?? []) this.animated.add(r.toNode);
    this.walk(scene.children, -1, [], 0, NO_GATES);
    // the scene's own Viewpoints first, those of inlined files after them (their numbers stay as files arrive)
    if (this.viewpoints.some((v) => v.inlined)) this.viewpoints.sort((a, b) => Number(a.inlined) - Number(b.inlined));
    this.meshPolygons = this.polygons;
    this.meshUses.clear();
    this.navigationInfo = this.navigation;
    this.title = this.worldTitle || scene.meta['title'] || '';
    this.worldInfo = this.info ?? [];
    this.refresh(true);
    this.panorama(); // its images among the textures from the start, for whoever reads them
  }

  private walk(nodes: readonly ChildNode[], parent: number, scope: readonly number[], depth: number, gates: readonly Gate[]): void {
    if (depth > this.maxDepth) {
      throw new LimitError(`the scene nests deeper than ${count(this.maxDepth)} levels through DEF/USE${this.named(parent)}; the limit is maxDepth`,
        'maxDepth', this.maxDepth);
    }
    let here: number[] | null = null;
    for (const n of nodes) {
      if (!isLight(n)) continue;
      if (this.lights.length >= this.maxLights) {
        throw new LimitError(`the scene expands to more than ${count(this.maxLights)} lights through DEF/USE${this.named(parent)}; the limit is maxLights`,
          'maxLights', this.maxLights);
      }
      const i = this.lights.push({
        node: n, parent, direction: new Float64Array(3), location: new Float64Array(3), radius: Infinity, gates, open: true,
      }) - 1;
      if (n.nodeType !== 'DirectionalLight') this.positional++;
      // global or not, kept in scope: `global` is read when the lists are made, so it may change
      (here ??= scope.slice()).push(i);
    }
    const lights = here ?? scope;
    // pointing sensors among these nodes sense the shapes below them, in place of any further out
    const outerSensors = this.sensorScopes.enter(nodes, parent, gates);
    // a lowered maxShapes still leaves room for the grouping a plain scene of that many shapes has
    const maxVisits = Math.max(8 * this.maxShapes, 1_000_000);
    if ((this.visited += nodes.length) > maxVisits) {
      throw new LimitError(`the scene expands to more than ${count(maxVisits)} nodes through DEF/USE; `
        + `the limit is maxShapes (${count(this.maxShapes)} shapes, 8 nodes each, at least 1,000,000)`, 'maxShapes', this.maxShapes);
    }
    for (const n of nodes) {
      const outer = this.box;
      if ('bboxSize' in n && n.bboxSize[0]! >= 0 && n.bboxSize[1]! >= 0 && n.bboxSize[2]! >= 0) {
        // in the node's own coordinates: a Transform's or Billboard's are those of its children (walked below, after it)
        const own = n.nodeType === 'Transform' || n.nodeType === 'Billboard' ? this.transformNodes.length : parent;
        this.box = this.boxes.push({ node: n, parent: own, sphere: new Float64Array(4) }) - 1;
      }
      this.flattenNode(n, parent, lights, depth, gates);
      this.box = outer;
    }
    this.sensorScopes.current = outerSensors;
  }

  /** Flattens one node of walk(). */
  private flattenNode(n: ChildNode, parent: number, lights: readonly number[], depth: number, gates: readonly Gate[]): void {
    switch (n.nodeType) {
      case 'Transform':
      case 'Billboard': {
        const t = this.transformNodes.push(n) - 1;
        if (t >= this.transformParents.length) {
          const parents = new Int32Array(t * 2), worlds = new Float64Array(t * 32);
          parents.set(this.transformParents);
          worlds.set(this.worlds);
          this.transformParents = parents;
          this.worlds = worlds;
          this.turning = grow(this.turning, t * 2);
        }
        this.transformParents[t] = parent;
        // what moves between frames (a Billboard, a Transform events change) is placed each frame, not built into the static order
        this.turning[t] = n.nodeType === 'Billboard' || (parent >= 0 && this.turning[parent] === 1) ? 1 : 0;
        this.routed = grow(this.routed, t + 1);
        this.routed[t] = this.animated.has(n) || (parent >= 0 && this.routed[parent] === 1) ? 1 : 0;
        if (n.nodeType === 'Billboard') {
          this.billboards.push(t);
          this.turns = grow(this.turns, (t + 1) * 16);
          mat4.identity(this.turns.subarray(t * 16, t * 16 + 16));
        }
        this.walk(n.children, t, lights, depth + 1, gates.concat({ node: n, choice: -1, lod: null }));
        break;
      }
      case 'Group':
      case 'StaticGroup':
      case 'Anchor':
      case 'Collision': // its proxy is for collisions only, never drawn
        if (n.children.length > 0) this.walk(n.children, parent, lights, depth + 1, gates.concat({ node: n, choice: -1, lod: null }));
        else this.walk(n.children, parent, lights, depth + 1, gates); // nothing below to hide: the nesting is still counted
        break;
      case 'Inline':
        // the inlined file's scene, once loaded (x3d/inlines.ts), behind its visible gate
        if (n.scene && n.load) {
          // files that inline each other through ones read already (x3d/inlines.ts shares those): a cycle
          if (this.inlinePath.some((i) => i.scene === n.scene)) {
            const names = [this.scene.file ?? 'the scene', ...this.inlinePath.map((i) => i.source ?? '?'), n.source ?? '?'];
            throw new InlineCycleError(`<Inline> inlines a file that inlines it: ${names.join(' → ')} (a cycle)`, n.line, n.column,
              this.inlinePath[this.inlinePath.length - 1]?.source ?? this.scene.file);
          }
          this.inlinePath.push(n);
          for (const r of n.scene.routes ?? []) this.animated.add(r.toNode);
          this.inlined++;
          this.walk(n.scene.children, parent, lights, depth + 1, gates.concat({ node: n, choice: -1, lod: null }));
          this.inlined--;
          this.inlinePath.pop();
        }
        break;
      case 'Switch':
        // every choice, each behind its own gate: whichChoice picks the one drawn
        n.children.forEach((c, i) => this.walk([c], parent, lights, depth + 1, gates.concat({ node: n, choice: i, lod: null })));
        break;
      case 'LOD': {
        // every level, each behind its own gate: the viewer's distance picks the one drawn
        const lod: LodInstance = { node: n, parent, level: 0 };
        this.lods.push(lod);
        const levels = n.children.length > 0 ? n.children : n.level;
        levels.forEach((c, i) => this.walk([c], parent, lights, depth + 1, gates.concat({ node: n, choice: i, lod })));
        break;
      }
      case 'Shape':
        if (n.geometry) this.addShape(n, n.geometry, parent, lights, gates);
        break;
      case 'Viewpoint':
        this.viewpoints.push({ node: n, parent, world: mat4.create(), inlined: this.inlined > 0 });
        break;
      case 'NavigationInfo':
        // bindable nodes in inlined files are not bound first (the scene's own are)
        if (this.inlined === 0) this.navigation ??= n;
        this.bindables.add(n, parent);
        break;
      case 'Fog':
        // the first Fog is bound (24.2.1); the others wait on the binding stack's bottom
        if (this.inlined === 0) this.fog ??= { node: n, parent };
        this.bindables.add(n, parent);
        break;
      case 'Background':
        if (this.inlined === 0) this.background ??= { node: n, parent };
        this.bindables.add(n, parent);
        break;
      case 'WorldInfo':
        if (this.inlined > 0) break;
        if (!this.worldTitle) this.worldTitle = n.title;
        this.info ??= n.info;
        break;
      default:
        break;
    }
  }

  /** " (copies of DEF 'a' inside DEF 'b')": the innermost and outermost named Transforms around an instance. */
  private named(parent: number): string {
    let inner: string | undefined, outer: string | undefined;
    for (let t = parent; t >= 0; t = this.transformParents[t]!) {
      const def = this.transformNodes[t]!.DEF;
      if (def === undefined) continue;
      inner ??= def;
      outer = def;
    }
    return inner === undefined ? '' : inner === outer ? ` (copies of DEF '${inner}')` : ` (copies of DEF '${inner}' inside DEF '${outer}')`;
  }

  private addShape(shape: ShapeNode, geometry: GeometryNode, parent: number, scope: readonly number[], gates: readonly Gate[]): void {
    if (this.shapes.length >= this.maxShapes) {
      throw new LimitError(`the scene expands to more than ${count(this.maxShapes)} shapes through DEF/USE${this.named(parent)}; the limit is maxShapes`,
        'maxShapes', this.maxShapes);
    }
    const drawnFromPoints = isMeshGeometry(geometry) || isStrokeGeometry(geometry) || geometry.nodeType === 'Text';
    if (drawnFromPoints) {
      // a line segment or a dot counts as a polygon
      let use = this.meshUses.get(geometry);
      const declared = isMeshGeometry(geometry) ? declaredPolygons(geometry)
        : geometry.nodeType === 'Text' ? declaredTextPolygons(geometry) : declaredSegments(geometry as StrokeGeometryNode);
      if (!use) this.meshUses.set(geometry, (use = { polygons: declared, uses: 0 }));
      use.uses++;
      if ((this.polygons += use.polygons) > this.maxPolygons) {
        const g = geometry;
        throw new LimitError(`the scene's meshes declare more than ${count(this.maxPolygons)} polygons${this.named(parent)}, `
          + `${count(use.uses)} of them instances of the <${g.nodeType}>${g.DEF ? ` DEF '${g.DEF}'` : ''} at line ${g.line} `
          + `(${count(use.polygons)} ${isStrokeGeometry(g) ? 'segments or dots, each counted as a polygon,' : 'polygons'} each); the limit is maxPolygons`, 'maxPolygons', this.maxPolygons);
      }
    }
    let look = this.looks.get(shape);
    if (!look) {
      look = {
        material: {
          lit: false, diffuse: new Float64Array(3), emissive: new Float64Array(3), specular: new Float64Array(3),
          ambientIntensity: 0, shininess: 0, transparency: 0,
        },
        fill: { filled: true, hatched: false, hatchColor: new Float64Array(3), hatchStyle: 1, given: false },
        line: { applied: false, linetype: 1, widthScale: 1, given: false, pointScale: 1, pointMin: 1, pointMax: 1, attenuation: new Float64Array([1, 0, 0]) },
        texture: emptyTexture(),
        base: this.inlinePath.length > 0 ? this.inlinePath[this.inlinePath.length - 1]!.source : null,
      };
      this.looks.set(shape, look);
    }
    let points: MeshPoints | undefined;
    if (drawnFromPoints && !(points = this.points.get(geometry))) {
      this.points.set(geometry, (points = { points: new Float64Array(0), bounds: new Float64Array(4) }));
    }
    this.scopes.push(scope);
    this.shapes.push({
      id: this.shapes.length,
      shape,
      geometry,
      kind: kindOf(geometry),
      parent,
      object: mat4.create(),
      inverse: mat4.create(),
      normal: mat4.create(),
      drawable: false,
      bounds: new Float64Array(4),
      roundRadius: 0,
      material: look.material,
      fill: look.fill,
      line: look.line,
      texture: look.texture,
      lights: [],
      hull: null,
      hullBounds: points?.bounds ?? NO_POINTS,
      geometryVersion: 0,
      placementVersion: 0,
      gates,
      // under a Billboard or a Transform that moves, in a Switch or LOD events change, or of a geometry they change
      moving: parent >= 0 && this.turning[parent] === 1,
      box: this.box,
      anchor: innermostAnchor(gates),
      sensors: this.sensorScopes.current,
    });
    // under a Transform or Switch a route reaches, or of a geometry it changes: moving once the animation runs (startAnimation)
    if ((parent >= 0 && this.routed[parent] === 1) || gates.some((g) => this.animated.has(g.node)) || this.animated.has(geometry)
      || ('coord' in geometry && !!geometry.coord && this.animated.has(geometry.coord))) this.animatable.add(this.shapes[this.shapes.length - 1]!);
  }

  /**
   * The animation is about to run frame after frame (a page playing it, an
   * animated document): the shapes events may move are placed into the
   * static visibility order each frame from now on, as a Billboard's are,
   * so that order is not built again when they move. A picture of one
   * moment (renderToString, with or without `time`) leaves them in it.
   */
  startAnimation(): void {
    if (this.animatable.place(true)) this.movedAnimated();
  }

  /**
   * Shapes events move (not a Billboard's) join the static order, built again whenever one moves: the renderer
   * asks for this when placing them each frame costs more. Returns whether there were any.
   */
  settleAnimated(): boolean {
    const any = this.animatable.place(false);
    if (any) this.movedAnimated();
    return any;
  }

  private movedAnimated(): void {
    this.placementVersion++; this.movingVersion++; this.version++;
  }

  /**
   * A set_bind event for a Background, Fog or NavigationInfo (scene/binding.ts;
   * the NavigationInfo's headlight and visibilityLimit follow it, the modes a
   * Viewer offers stay those of the first). Returns the node bound before and
   * after (the same: nothing changed), or null for a node this scene does not bind.
   */
  bind(node: X3DNode, on: boolean): { was: X3DNode | null; now: X3DNode | null } | null {
    const change = this.bindables.bind(node, on, (type) => (type === 'Background' ? this.background?.node : type === 'Fog' ? this.fog?.node : this.navigationInfo) ?? null);
    if (!change) return null;
    const bound = change.bound;
    if (node.nodeType === 'Background') this.background = bound as BoundInstance<BackgroundNode> | null;
    else if (node.nodeType === 'Fog') this.fog = bound as BoundInstance<FogNode> | null;
    else this.navigationInfo = (bound?.node as NavigationInfoNode | undefined) ?? null;
    if (change.now !== change.was) this.version++;
    return { was: change.was, now: change.now };
  }

  /**
   * Changes a field of a node in this scene, checked against the node
   * table (a string is parsed as in a file), and marks what depends on it.
   * Throws TypeError for an unknown field or a bad value.
   */
  setField(node: X3DNode, field: string, value: FieldValue): void {
    this.changeField(node, field, coerceField(node.nodeType, field, value));
  }

  /** setField for a value already of the field's type (an event of the scene's own, src/animate/): not checked again. */
  changeField(node: X3DNode, field: string, value: FieldValue): void {
    (node as unknown as Record<string, unknown>)[field] = value;
    if (node.nodeType === 'Transform') {
      const local = this.locals.get(node);
      if (local) local.stale = true;
    }
    this.changed.add(node);
    this.version++;
  }

  /**
   * Chooses each LOD's level for a viewer at world position (x, y, z): the
   * distance from the LOD's center, both in the LOD's own coordinates
   * (23.4.3). Only the shapes of an LOD whose level changed are placed
   * again; returns whether any did (the scene's version moves on).
   */
  chooseLevels(x: number, y: number, z: number): boolean {
    let changed = false;
    for (const l of this.lods) {
      this.worldOf(_m, l.parent);
      if (!mat4.invert(_s, _m)) continue;
      mat4.transformPointInto(_eye, 0, _s, x, y, z);
      const c = l.node.center, levels = l.node.children.length > 0 ? l.node.children.length : l.node.level.length;
      const level = lodLevel(l.node.range, levels, Math.hypot(_eye[0]! - c[0], _eye[1]! - c[1], _eye[2]! - c[2]));
      if (level === l.level) continue;
      l.level = level;
      this.changed.add(l.node);
      changed = true;
    }
    if (changed) {
      this.version++;
      this.update();
    }
    return changed;
  }

  /**
   * The bound Background's colour as CSS (its first sky colour, with its
   * transparency; null when wholly transparent, or when it is see-through
   * and drawn in bands, which then cover the picture), or undefined
   * without one.
   */
  backgroundColor(): string | null | undefined {
    return this.background ? backgroundCss(this.background.node) : undefined;
  }

  /**
   * Turns every Billboard to face the viewer at world point `eye` with world
   * up `up` (scene/billboard.ts), and brings what sits in them up to date.
   */
  turnBillboards(eye: ArrayLike<number>, up: ArrayLike<number>): void {
    const turns = this.turns, turned = this.turned = grow(this.turned, this.transformNodes.length);
    let pending = false;
    for (const t of this.billboards) {
      const node = this.transformNodes[t] as BillboardNode, parent = this.transformParents[t]!;
      // a Billboard in one that turned in this pass: the world matrices first (once, however many siblings)
      if (pending && parent >= 0 && this.turning[parent] === 1 && this.turnedAbove(parent)) {
        this.update();
        turned.fill(0);
        pending = false;
      }
      // the viewer in the Billboard's parent coordinates (its origin is the parent's)
      this.worldOf(_m, parent);
      if (!mat4.invert(_s, _m)) continue;
      mat4.transformPointInto(_eye, 0, _s, eye[0]!, eye[1]!, eye[2]!);
      mat4.transformDirectionInto(_up, 0, _s, up[0]!, up[1]!, up[2]!);
      for (let k = 0; k < 16; k++) _old[k] = turns[t * 16 + k]!;
      if (!billboardTurn(_old, node.axisOfRotation, _eye, _up)) continue;
      let same = true;
      for (let k = 0; k < 16 && same; k++) same = _old[k] === turns[t * 16 + k];
      if (same) continue;
      turns.set(_old, t * 16);
      this.changed.add(node);
      turned[t] = 1;
      pending = true;
    }
    this.update();
    if (pending) turned.fill(0);
  }

  /** Billboard instance t's turn, copied into a matrix of its own (kept per instance: no view made per frame). */
  private turnOf(t: number): mat4.Mat4 {
    let m = this.turnMatrices.get(t);
    if (!m) this.turnMatrices.set(t, (m = mat4.create()));
    for (let k = 0; k < 16; k++) m[k] = this.turns[t * 16 + k]!;
    return m;
  }

  /** Whether Transform instance t or one it sits in is a Billboard that turned in this pass. */
  private turnedAbove(t: number): boolean {
    for (let i = t; i >= 0; i = this.transformParents[i]!) if (this.turned[i] === 1) return true;
    return false;
  }

  /** A texture image none of whose urls loads: what uses it is drawn untextured from the next update. */
  textureFailed(image: TextureImage): void {
    this.textureRead(image, image.components, image.mean, true);
  }

  /** A texture image's pixels were read (its components and mean colour are known), or it failed to load. */
  textureRead(image: TextureImage, components: number, mean: number, failed = image.failed): void {
    if (image.components === components && image.mean === mean && image.failed === failed) return;
    Object.assign(image, { components, mean, failed });
    this.changed.add(image.node);
    this.version++;
  }

  /** The bound Background's six panorama images (nulls: none), registered with the scene's textures. */
  panorama(): readonly (TextureImage | null)[] {
    return this.background ? panoramaImages(this.images, this.background.node) : [];
  }

  /** A face Text is drawn with has been read (text/fonts.ts): each Text's bounds and place in the order are made again from its extent. */
  facesArrived(): void {
    for (const s of this.shapes) if (s.geometry.nodeType === 'Text') this.changed.add(s.geometry);
    if (this.changed.size > 0) this.version++;
  }

  /** Brings cached matrices and materials up to date; returns true if anything changed. */
  update(): boolean {
    if (this.changed.size === 0) return false;
    this.refresh(false);
    this.changed.clear();
    return true;
  }

  /** A grouping node on the path changed (its visible or whichChoice may have). */
  private gated(gates: readonly Gate[]): boolean {
    for (const g of gates) if (this.changed.has(g.node)) return true;
    return false;
  }

  /** The instance's transform moved in this refresh, or a or b (or b's mesh data) changed. */
  private touches(parent: number, a: X3DNode, b?: X3DNode | null): boolean {
    const changed = this.changed;
    return (parent >= 0 && this.moved[parent] === 1) || changed.has(a) || (!!b && changed.has(b)) || (!!b && meshDataChanged(this.changed, b));
  }

  /** The world matrix of Transform instance t (the identity for −1) into out. */
  worldOf(out: mat4.Mat4, t: number): mat4.Mat4 {
    if (t < 0) return mat4.identity(out);
    const w = this.worlds;
    for (let k = 0; k < 16; k++) out[k] = w[t * 16 + k]!;
    return out;
  }

  private refresh(all: boolean): void {
    // Transform instances, parents first: one matrix product each, and only where something above changed.
    const nodes = this.transformNodes, parents = this.transformParents, worlds = this.worlds, changed = this.changed;
    this.moved = room(this.moved, nodes.length);
    const moved = this.moved;
    for (let i = 0; i < nodes.length; i++) {
      const parent = parents[i]!;
      moved[i] = all || (parent >= 0 && moved[parent] === 1) || changed.has(nodes[i]!) ? 1 : 0;
      if (moved[i] === 0) continue;
      const node = nodes[i]!;
      const local = node.nodeType === 'Billboard' ? this.turnOf(i) : localMatrix(node, this.locals);
      if (parent >= 0) mat4.multiplyAt(worlds, i * 16, worlds, parent * 16, local);
      else worlds.set(local, i * 16);
    }
    // the grouping nodes' own bounding boxes, as world spheres
    for (const b of this.boxes) {
      if (!all && !(b.parent >= 0 && moved[b.parent] === 1)) continue;
      this.worldOf(_m, b.parent);
      const c = b.node.bboxCenter, z = b.node.bboxSize;
      mat4.transformPointInto(b.sphere, 0, _m, c[0]!, c[1]!, c[2]!);
      b.sphere[3] = (Math.hypot(z[0]!, z[1]!, z[2]!) / 2) * mat4.maxScale(_m);
    }
    // What Shape nodes and mesh geometry resolve to, once per node however many instances share it.
    for (const [shape, look] of this.looks) {
      if (!all && !changed.has(shape) && !appearanceChanged(this.changed, shape)) continue;
      resolveMaterial(look.material, shape);
      resolveTexture(look.texture, shape, this.images, look.base);
      texturedMaterial(look.material, look.texture);
      resolveFill(look.fill, shape);
      resolveLine(look.line, shape);
    }
    for (const [g, p] of this.points) {
      if (!all && !changed.has(g) && !meshDataChanged(this.changed, g)) continue;
      p.points = pointsOf(g as MeshGeometryNode | StrokeGeometryNode | TextNode);
      pointsBounds(p.points, p.bounds);
    }
    const placed = this.placed;
    placed.length = 0;
    for (const s of this.shapes) {
      if (!all && !this.touches(s.parent, s.shape, s.geometry) && !appearanceChanged(this.changed, s.shape) && !this.gated(s.gates)) continue;
      placed.push(s);
      const geometry = all || changed.has(s.geometry) || meshDataChanged(this.changed, s.geometry);
      if (geometry) {
        s.geometryVersion++; // its fields (side, top, solid, points …) may have changed
        if (s.kind === 'mesh') s.hull = this.points.get(s.geometry)!.points;
      }
      _old.set(s.object);
      const wasDrawable = s.drawable;
      placeShape(s, this.worldOf(_m, s.parent));
      if (geometry || s.drawable !== wasDrawable || (s.drawable && !sameMatrix(_old, s.object))) {
        s.placementVersion++;
        // what turns with the viewer is placed each frame, not built into the static order
        if (!s.moving) this.placementVersion++;
      }
    }
    let lightChanged = all;
    for (const l of this.lights) {
      if (!all && !this.touches(l.parent, l.node) && !this.gated(l.gates)) continue;
      lightChanged = true;
      l.open = open(l.gates);
      this.worldOf(_m, l.parent);
      const n = l.node;
      if (n.nodeType !== 'PointLight') {
        const [dx, dy, dz] = n.direction;
        mat4.transformDirectionInto(l.direction, 0, _m, dx, dy, dz);
        const len = Math.hypot(l.direction[0]!, l.direction[1]!, l.direction[2]!);
        if (len > 0) for (let i = 0; i < 3; i++) l.direction[i]! /= len;
      }
      if (n.nodeType !== 'DirectionalLight') {
        const [x, y, z] = n.location;
        mat4.transformPointInto(l.location, 0, _m, x, y, z);
        l.radius = n.radius * mat4.maxScale(_m);
      }
    }
    if (lightChanged) for (const s of this.shapes) relist(s.lights, this.lights, this.scopes[s.id]!, s.bounds);
    else if (this.positional > 0) for (const s of placed) relist(s.lights, this.lights, this.scopes[s.id]!, s.bounds);
    placed.length = 0;
    for (const v of this.viewpoints) {
      if (!all && !this.touches(v.parent, v.node)) continue;
      this.worldOf(v.world, v.parent);
    }
  }

  /** World bounding sphere of everything drawable: x y z r (r = 0 when empty). */
  bounds(out: Float64Array = new Float64Array(4)): Float64Array {
    return sphereAround(this.shapes.filter((s) => s.drawable).map((s) => s.bounds), out);
  }
}
