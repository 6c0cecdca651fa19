/**
 * The nodes that make and pass on events (ISO/IEC 19775-1 v3.3: Time 8,
 * Interpolation 19, Event utilities 30): their fields as a file sets them,
 * and the events each takes and sends, which only a ROUTE reaches. The
 * parser reads the fields from EVENT_NODE_SPECS like any node's; what the
 * nodes do is in src/animate/.
 */

import type { FieldType, FieldValue, Range } from './fields.js';

/** A field as nodes.ts's table holds it (its FieldSpec, of which these nodes need no more). */
interface FieldSpec {
  readonly name: string;
  readonly type: FieldType;
  readonly value: FieldValue | null;
  readonly range?: Range;
  readonly accepts?: 'metadata';
}
/** A node as the table holds it (NodeSpec). */
interface NodeSpec {
  readonly name: string;
  readonly kind: 'child';
  readonly containerField: 'children';
  readonly fields: readonly FieldSpec[];
}

const f = (name: string, type: FieldType, value: FieldValue | null, range?: Range): FieldSpec => (range ? { name, type, value, range } : { name, type, value });
const metadata: FieldSpec = { name: 'metadata', type: 'SFNode', value: null, accepts: 'metadata' };
const POSITIVE: Range = { min: 0, max: Infinity, minOpen: true };

/** key and keyValue of an interpolator or sequencer whose values are of `type`. */
const keyed = (type: FieldType): FieldSpec[] => [metadata, f('key', 'MFFloat', []), f('keyValue', type, [])];
/** The spline interpolators' own fields (19.4.8–19.4.11). */
const spline = (type: FieldType, velocity: FieldType): FieldSpec[] => [
  ...keyed(type), f('closed', 'SFBool', false), f('keyVelocity', velocity, []), f('normalizeVelocity', 'SFBool', false),
];

export const EVENT_NODE_SPECS: readonly NodeSpec[] = [
  // 8.4.1
  {
    name: 'TimeSensor', kind: 'child', containerField: 'children', fields: [
      metadata, f('cycleInterval', 'SFTime', 1, POSITIVE), f('enabled', 'SFBool', true), f('loop', 'SFBool', false),
      f('pauseTime', 'SFTime', 0), f('resumeTime', 'SFTime', 0), f('startTime', 'SFTime', 0), f('stopTime', 'SFTime', 0),
      f('description', 'SFString', ''),
    ],
  },
  // 19.4.1–19.4.7, 19.4.3 EaseInEaseOut
  { name: 'ColorInterpolator', kind: 'child', containerField: 'children', fields: keyed('MFColor') },
  { name: 'CoordinateInterpolator', kind: 'child', containerField: 'children', fields: keyed('MFVec3f') },
  { name: 'CoordinateInterpolator2D', kind: 'child', containerField: 'children', fields: keyed('MFVec2f') },
  { name: 'NormalInterpolator', kind: 'child', containerField: 'children', fields: keyed('MFVec3f') },
  { name: 'OrientationInterpolator', kind: 'child', containerField: 'children', fields: keyed('MFRotation') },
  { name: 'PositionInterpolator', kind: 'child', containerField: 'children', fields: keyed('MFVec3f') },
  { name: 'PositionInterpolator2D', kind: 'child', containerField: 'children', fields: keyed('MFVec2f') },
  { name: 'ScalarInterpolator', kind: 'child', containerField: 'children', fields: keyed('MFFloat') },
  { name: 'EaseInEaseOut', kind: 'child', containerField: 'children', fields: [metadata, f('key', 'MFFloat', []), f('easeInEaseOut', 'MFVec2f', [])] },
  { name: 'SplinePositionInterpolator', kind: 'child', containerField: 'children', fields: spline('MFVec3f', 'MFVec3f') },
  { name: 'SplinePositionInterpolator2D', kind: 'child', containerField: 'children', fields: spline('MFVec2f', 'MFVec2f') },
  { name: 'SplineScalarInterpolator', kind: 'child', containerField: 'children', fields: spline('MFFloat', 'MFFloat') },
  // 30.4
  { name: 'BooleanFilter', kind: 'child', containerField: 'children', fields: [metadata] },
  { name: 'BooleanSequencer', kind: 'child', containerField: 'children', fields: keyed('MFBool') },
  { name: 'BooleanToggle', kind: 'child', containerField: 'children', fields: [metadata, f('toggle', 'SFBool', false)] },
  { name: 'BooleanTrigger', kind: 'child', containerField: 'children', fields: [metadata] },
  { name: 'IntegerSequencer', kind: 'child', containerField: 'children', fields: keyed('MFInt32') },
  { name: 'IntegerTrigger', kind: 'child', containerField: 'children', fields: [metadata, f('integerKey', 'SFInt32', -1)] },
  { name: 'TimeTrigger', kind: 'child', containerField: 'children', fields: [metadata] },
  // 20.4: pointing device sensors
  { name: 'TouchSensor', kind: 'child', containerField: 'children', fields: [metadata, f('description', 'SFString', ''), f('enabled', 'SFBool', true)] },
  {
    name: 'PlaneSensor', kind: 'child', containerField: 'children', fields: [
      metadata, f('autoOffset', 'SFBool', true), f('axisRotation', 'SFRotation', [0, 0, 1, 0]), f('description', 'SFString', ''), f('enabled', 'SFBool', true),
      f('maxPosition', 'SFVec2f', [-1, -1]), f('minPosition', 'SFVec2f', [0, 0]), f('offset', 'SFVec3f', [0, 0, 0]),
    ],
  },
  {
    name: 'CylinderSensor', kind: 'child', containerField: 'children', fields: [
      metadata, f('autoOffset', 'SFBool', true), f('axisRotation', 'SFRotation', [0, 0, 1, 0]), f('description', 'SFString', ''),
      f('diskAngle', 'SFFloat', Math.PI / 12, { min: 0, max: Math.PI / 2, minOpen: true, maxOpen: true }), f('enabled', 'SFBool', true),
      f('maxAngle', 'SFFloat', -1), f('minAngle', 'SFFloat', 0), f('offset', 'SFFloat', 0),
    ],
  },
  {
    name: 'SphereSensor', kind: 'child', containerField: 'children', fields: [
      metadata, f('autoOffset', 'SFBool', true), f('description', 'SFString', ''), f('enabled', 'SFBool', true), f('offset', 'SFRotation', [0, 1, 0, 0]),
    ],
  },
  // 21.4: key device sensors
  { name: 'KeySensor', kind: 'child', containerField: 'children', fields: [metadata, f('enabled', 'SFBool', true)] },
  { name: 'StringSensor', kind: 'child', containerField: 'children', fields: [metadata, f('deletionAllowed', 'SFBool', true), f('enabled', 'SFBool', true)] },
  // 22.4: environmental sensors
  ...['ProximitySensor', 'VisibilitySensor'].map((name): NodeSpec => ({
    name, kind: 'child', containerField: 'children', fields: [
      metadata, f('center', 'SFVec3f', [0, 0, 0]), f('enabled', 'SFBool', true), f('size', 'SFVec3f', [0, 0, 0], { min: 0, max: Infinity }),
    ],
  })),
];

/** The pointing device sensors: a shape under one (a descendant of its parent group) is sensed by it (20.2.1). */
export const POINTING_SENSORS: ReadonlySet<string> = new Set(['TouchSensor', 'PlaneSensor', 'CylinderSensor', 'SphereSensor']);
/** Every sensor the scene's walk keeps a place for (its coordinate system, for the environmental ones). */
export const SENSORS: ReadonlySet<string> = new Set([...POINTING_SENSORS, 'KeySensor', 'StringSensor', 'ProximitySensor', 'VisibilitySensor']);

/** The type of the values an interpolator or sequencer sends: its keyValue's single-value type. */
const SINGLE: Partial<Record<FieldType, FieldType>> = {
  MFColor: 'SFColor', MFVec3f: 'SFVec3f', MFVec2f: 'SFVec2f', MFRotation: 'SFRotation', MFFloat: 'SFFloat', MFBool: 'SFBool', MFInt32: 'SFInt32',
};

/** An event field that is not a field a file sets: what a node takes in (input) or sends out (output). */
export interface EventSpec {
  readonly name: string;
  readonly type: FieldType;
  readonly direction: 'in' | 'out';
}

const ins = (type: FieldType, ...names: string[]): EventSpec[] => names.map((name) => ({ name, type, direction: 'in' }));
const outs = (type: FieldType, ...names: string[]): EventSpec[] => names.map((name) => ({ name, type, direction: 'out' }));

/** Events of an interpolator whose keyValue is of `type`: set_fraction in, value_changed out (a whole list for Coordinate and Normal). */
function interpolatorEvents(name: string, keyValue: FieldType): EventSpec[] {
  const list = name.startsWith('Coordinate') || name === 'NormalInterpolator';
  return [...ins('SFFloat', 'set_fraction'), ...outs(list ? keyValue : SINGLE[keyValue]!, 'value_changed')];
}

/** Each event node's input-only and output-only fields (its inputOutput fields are its FieldSpecs). */
export const EVENTS: ReadonlyMap<string, readonly EventSpec[]> = new Map<string, EventSpec[]>([
  ['TimeSensor', [...outs('SFTime', 'cycleTime', 'elapsedTime', 'time'), ...outs('SFFloat', 'fraction_changed'), ...outs('SFBool', 'isActive', 'isPaused')]],
  ...EVENT_NODE_SPECS.filter((s) => s.name.endsWith('Interpolator') || s.name.endsWith('Interpolator2D'))
    .map((s): [string, EventSpec[]] => [s.name, interpolatorEvents(s.name, s.fields.find((x) => x.name === 'keyValue')!.type)]),
  ['EaseInEaseOut', [...ins('SFFloat', 'set_fraction'), ...outs('SFFloat', 'modifiedFraction_changed')]],
  ['BooleanFilter', [...ins('SFBool', 'set_boolean'), ...outs('SFBool', 'inputFalse', 'inputNegate', 'inputTrue')]],
  ['BooleanSequencer', [...ins('SFFloat', 'set_fraction'), ...ins('SFBool', 'next', 'previous'), ...outs('SFBool', 'value_changed')]],
  ['BooleanToggle', ins('SFBool', 'set_boolean')],
  ['BooleanTrigger', [...ins('SFTime', 'set_triggerTime'), ...outs('SFBool', 'triggerTrue')]],
  ['IntegerSequencer', [...ins('SFFloat', 'set_fraction'), ...ins('SFBool', 'next', 'previous'), ...outs('SFInt32', 'value_changed')]],
  ['IntegerTrigger', [...ins('SFBool', 'set_boolean'), ...outs('SFInt32', 'triggerValue')]],
  ['TimeTrigger', [...ins('SFBool', 'set_boolean'), ...outs('SFTime', 'triggerTime')]],
  ['TouchSensor', [...outs('SFVec3f', 'hitNormal_changed', 'hitPoint_changed'), ...outs('SFVec2f', 'hitTexCoord_changed'), ...outs('SFBool', 'isActive', 'isOver'), ...outs('SFTime', 'touchTime')]],
  ['PlaneSensor', [...outs('SFBool', 'isActive', 'isOver'), ...outs('SFVec3f', 'trackPoint_changed', 'translation_changed')]],
  ['CylinderSensor', [...outs('SFBool', 'isActive', 'isOver'), ...outs('SFRotation', 'rotation_changed'), ...outs('SFVec3f', 'trackPoint_changed')]],
  ['SphereSensor', [...outs('SFBool', 'isActive', 'isOver'), ...outs('SFRotation', 'rotation_changed'), ...outs('SFVec3f', 'trackPoint_changed')]],
  ['KeySensor', [...outs('SFInt32', 'actionKeyPress', 'actionKeyRelease'), ...outs('SFBool', 'altKey', 'controlKey', 'shiftKey', 'isActive'), ...outs('SFString', 'keyPress', 'keyRelease')]],
  ['StringSensor', [...outs('SFString', 'enteredText', 'finalText'), ...outs('SFBool', 'isActive')]],
  ['ProximitySensor', [...outs('SFVec3f', 'centerOfRotation_changed', 'position_changed'), ...outs('SFRotation', 'orientation_changed'), ...outs('SFTime', 'enterTime', 'exitTime'), ...outs('SFBool', 'isActive')]],
  ['VisibilitySensor', [...outs('SFTime', 'enterTime', 'exitTime'), ...outs('SFBool', 'isActive')]],
  // bindable nodes (7.2.2): bound by an event, and saying when
  ...['Viewpoint', 'OrthoViewpoint', 'NavigationInfo', 'Background', 'Fog'].map((name): [string, EventSpec[]] => [name, [...ins('SFBool', 'set_bind'), ...outs('SFBool', 'isBound'), ...outs('SFTime', 'bindTime')]]),
]);

/** Fields of the drawn nodes a ROUTE may not reach once the scene is running (initializeOnly in 19775-1). */
export const INITIALIZE_ONLY: ReadonlySet<string> = new Set([
  'bboxCenter', 'bboxSize', 'solid', 'ccw', 'convex', 'creaseAngle', 'colorPerVertex', 'normalPerVertex',
  'beginCap', 'endCap', 'crossSection', 'spine', 'xDimension', 'zDimension', 'xSpacing', 'zSpacing',
  'repeatS', 'repeatT', 'global',
]);
