// Cases the property tests found, kept by name so they stay as they are now.
import type { Shading, Visibility } from '../../src/options.js';
import type { SceneCase } from './arbitraries.js';

export interface Regression {
  name: string;
  /** Which property's check the case is run through (properties.test.ts). */
  property: 'bounds' | 'zbuffer';
  scene: SceneCase;
  visibility?: Visibility;
  shading?: Shading;
  width?: number;
  height?: number;
}

export const REGRESSIONS: Regression[] = [
  {
    // Looking straight up (view direction along the up vector) at a cylinder beside the camera, in a tall
    // narrow picture: the seam overlap took a wedge point 6.2 px past the guard band (one viewport off
    // screen, so unseen). Wedge points now stop within 32 overlaps (16 px) of their corner.
    name: 'a seam-overlap corner a few pixels past the guard band',
    property: 'bounds',
    scene: {
      nodes: [{ kind: 'shape', geometry: 'Cylinder', size: 1, color: [0, 0, 0] }],
      camera: { position: [1, -1, 1], look: [0, 1, 0], up: [0, 1, 0], fieldOfView: 0.2940545680092621 },
      light: null,
    },
    visibility: 'exact', shading: 'gouraud', width: 67, height: 236,
  },
  {
    // Two cylinders 4e-17 apart in size: the same surface twice. A z-buffer picks either by rounding; so
    // may exact visibility. The reference now reports such ties (zbufferTies) and either answer is right.
    name: 'two coinciding cylinders (z-fighting)',
    property: 'zbuffer',
    scene: {
      nodes: [
        { kind: 'shape', geometry: 'Cylinder', size: 0.3, color: [0, 0, 0] },
        { kind: 'shape', geometry: 'Cylinder', size: 0.30000000000000004, color: [0, 0, 0] },
      ],
      camera: { position: [0, 0, 0.5], look: [0, 0, -1], up: [0, 1, 0], fieldOfView: 0.5 },
      light: null,
    },
  },
  {
    // Mirrored transforms (negative scales) and a camera looking along its own up vector: a neighbour
    // seen edge-on made a wedge point run 200 px along an edge, 82 px past the guard band. Off screen
    // here, but such a spike could cross the picture. Fixed: wedge points stop within 32 overlaps.
    name: 'a wedge point run far along a nearly edge-on neighbour',
    property: 'bounds',
    scene: {"nodes": [{"kind": "transform", "translation": [1, 0, -1], "rotation": [0, 1, 0, -2.210061077568184e-163], "scale": [-1, 1, -1], "scaleOrientation": [0, 1, 0, 2e-323], "children": [{"kind": "transform", "translation": [-1, 1.0000000000000327e-12, -1], "rotation": [0, 1, 0, -4e-323], "scale": [-1, -1, -1], "scaleOrientation": [6.956327769888361e-81, -0.9999999999999997, -3.075782221471627e-15, 9.339598457423095e-306], "children": [{"kind": "shape", "geometry": "IndexedFaceSet", "size": 1, "color": [2.4717909394756614e-210, 3.3409674165507254e-221, 2.058854864792268e-303]}, {"kind": "shape", "geometry": "Sphere", "size": 1, "color": [2.779719672991395e-180, 2.7404676990493938e-297, 4.273379061571229e-79]}]}]}, {"kind": "transform", "translation": [1, 1, 1], "rotation": [-8.4e-323, -3.078771678540526e-11, 0.9999999999999996, -4.7433201472101994e-114], "scale": [1, 1, -1], "scaleOrientation": [0, 1, 0, -6.9999999999999964], "children": [{"kind": "shape", "geometry": "Cylinder", "size": 1, "color": [4.417533322481741e-271, 8.208683363010653e-82, 1.0497146057066276e-227]}, {"kind": "transform", "translation": [-1, -1, 0.0010598975711508664], "rotation": [0, 1, 0, 4.915972657243932e-130], "scale": [-1, 1, -1], "scaleOrientation": [0, 1, 0, 1.7514646163614986e-23], "children": [{"kind": "shape", "geometry": "Cylinder", "size": 1, "color": [5.615197638274873e-219, 4.529295547973611e-117, 2.6267862782621742e-64]}, {"kind": "shape", "geometry": "Cone", "size": 1, "color": [3.165871506831198e-114, 1.0586510489738035e-47, 4.588397433779278e-125]}]}, {"kind": "transform", "translation": [-1.000000000035258, 1, -1], "rotation": [0, 1, 0, 3.683275137319819e-139], "scale": [-1, 1, -1], "scaleOrientation": [0, 1, 0, 2.0287990697766977e-146], "children": [{"kind": "shape", "geometry": "Cone", "size": 1, "color": [9.308373878162366e-57, 1.1862527021947237e-195, 1.4570065480911625e-177]}, {"kind": "shape", "geometry": "Cone", "size": 1, "color": [7.991371521924876e-19, 9.431877060549995e-247, 1.881467174425438e-46]}, {"kind": "shape", "geometry": "Box", "size": 1, "color": [1.9428003220430307e-162, 3.7354981203471283e-100, 2.2590419965648513e-206]}]}]}, {"kind": "shape", "geometry": "Box", "size": 1, "color": [5.511264090794107e-131, 2.0890090408832248e-262, 4.291497388075399e-267]}], "camera": {"position": [1.000000000000049e-12, 1, -1], "look": [1, 0, 0], "up": [1, 0, 0], "fieldOfView": 0.18165791104813725}, "light": [-0.9999999999999986, 5.9443145097076955e-189, -1.7657289925355173e-56]},
    visibility: 'exact', shading: 'flat', width: 145, height: 238,
  },
];
