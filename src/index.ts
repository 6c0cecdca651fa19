/**
 * x3d-svg: X3D scenes as live SVG, with no plugin and no WebGL.
 *
 *   parseX3D(text)            X3D (XML, ClassicVRML, VRML97, JSON) → typed scene graph (+ warnings)
 *   renderToString(scene)     → a standalone SVG document
 *   new Viewer(el).load(text) → a live <svg>, re-rendered in place
 *
 * The <x3d-svg> element is in 'x3d-svg/element' (and the script-tag bundle).
 */

export { parseX3D, X3DParseError } from './x3d/parse.js';
export { createNode } from './x3d/create.js';
export { InlineCycleError, loadInlines, loadInlinesSync, type InlineOptions } from './x3d/inlines.js';
export type * from './x3d/graph.js';
export type { FieldType, FieldValue } from './x3d/fields.js';
export { renderToString, renderSvg, renderSvgFrom } from './render-to-string.js';
export { renderAnimatedSvg, type AnimatedOptions, type AnimatedSvgResult } from './render-animated.js';
export { loadFonts } from './text/load.js';
export {
  OptionError, DEFAULT_LIMITS, type Limits, type OutputOptions, type StringOptions, type ParseOptions, type RenderOptions, type Shading,
  type Visibility, type NormalWeighting, type TessellationOption, type PenOptions, type ViewerOptions, type NavigationMode, type Style,
} from './options.js';
export { LimitError } from './limits.js';
export { decodeX3D } from './x3d/decode.js';
export { inflateX3D, isGzip } from './x3d/inflate.js';
export { Renderer, cameraFor } from './render.js';
export type { FrameStats } from './pipeline/frame.js';
export type { RegionMap, Region, Boundary } from './regions/map.js';
export { drawStyle } from './style/link.js';
export type { StyleStats, Styled } from './style/styles.js';
export type { Illustration } from './style/pen.js';
export { SceneState, type ShapeInstance } from './scene/state.js';
export { Camera } from './scene/camera.js';
export { Viewer, type MoveOptions } from './ui/viewer.js';
export type { ImageOptions } from './ui/export.js';
export type { ViewName } from './ui/navigate.js';
export { Point3D } from './geometry/point.js';
export { Polygon } from './geometry/polygon.js';
export { Primitive, Box, Cone, Cylinder, Sphere, type PrimitiveDetail } from './tessellate/primitive.js';
export type { Mesh } from './geometry/mesh.js';
