/**
 * The UNIT statement (ISO/IEC 19775-1 4.3.6, "Standard units and
 * coordinate system"): a file may give its lengths and angles in units of
 * its own, each with the factor that converts it to the base unit (metre,
 * radian). Values the file gives for fields of that category are
 * multiplied by the factor as they are read; defaults stay in base units.
 *
 * The fields of each category, for the nodes the reader knows: lengths are
 * sizes, distances and positions; angles are angles and the angle of each
 * rotation (its fourth value).
 */

export type UnitCategory = 'length' | 'angle';

/** How a field's values scale: every value, or the angle of each rotation. */
type Scaled = 'length' | 'angle' | 'rotation';

const BBOX = { bboxCenter: 'length', bboxSize: 'length' } as const;
const FIELDS: Record<string, Record<string, Scaled>> = {
  Group: BBOX, StaticGroup: BBOX, Switch: BBOX, Collision: BBOX, Inline: BBOX, Billboard: BBOX, Anchor: BBOX, Shape: BBOX,
  LOD: { ...BBOX, center: 'length', range: 'length' },
  Transform: { ...BBOX, center: 'length', translation: 'length', rotation: 'rotation', scaleOrientation: 'rotation' },
  Box: { size: 'length' },
  Cone: { bottomRadius: 'length', height: 'length' },
  Cylinder: { radius: 'length', height: 'length' },
  Sphere: { radius: 'length' },
  ElevationGrid: { xSpacing: 'length', zSpacing: 'length', height: 'length', creaseAngle: 'angle' },
  IndexedFaceSet: { creaseAngle: 'angle' },
  Extrusion: { crossSection: 'length', spine: 'length', orientation: 'rotation', creaseAngle: 'angle' },
  Text: { length: 'length', maxExtent: 'length' },
  FontStyle: { size: 'length' },
  Coordinate: { point: 'length' },
  Viewpoint: { position: 'length', centerOfRotation: 'length', orientation: 'rotation', fieldOfView: 'angle' },
  NavigationInfo: { avatarSize: 'length', speed: 'length', visibilityLimit: 'length' },
  Fog: { visibilityRange: 'length' },
  Background: { skyAngle: 'angle', groundAngle: 'angle' },
  PointLight: { location: 'length', radius: 'length' },
  SpotLight: { location: 'length', radius: 'length', beamWidth: 'angle', cutOffAngle: 'angle' },
};

export interface Units { length: number; angle: number }

export const BASE_UNITS: Readonly<Units> = { length: 1, angle: 1 };

/** A field's value in base units: `value` as read, scaled when the file's unit for the field's category is not the base one. */
export function inBaseUnits(node: string, field: string, value: unknown, units: Units): unknown {
  const how = FIELDS[node]?.[field];
  if (!how) return value;
  const k = how === 'length' ? units.length : units.angle;
  if (k === 1) return value;
  if (typeof value === 'number') return value * k;
  if (!Array.isArray(value)) return value;
  const out = (value as number[]).slice();
  if (how === 'rotation') for (let i = 3; i < out.length; i += 4) out[i] = out[i]! * k;
  else for (let i = 0; i < out.length; i++) out[i] = out[i]! * k;
  return out;
}
