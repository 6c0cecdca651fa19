/**
 * The scene's event model (ISO/IEC 19775-1 v3.3, 4.4.8): its ROUTEs, its
 * TimeSensors, interpolators and event utilities, run tick by tick.
 *
 * A tick is one timestamp. The sensors send their events first; each event
 * goes along every ROUTE from its field, and what it reaches may send
 * events of its own, all of the same timestamp (the cascade, 4.4.8.3).
 * A field sends at most one event a timestamp, so a loop of ROUTEs ends
 * where it comes back to a field that has sent already. An event that
 * reaches a field of a drawn node (a Transform's translation, a Material's
 * diffuseColor, a Switch's whichChoice, a Coordinate's point…) changes it
 * through SceneState, which recomputes only what depends on it; the node
 * then sends the new value from that field, so ROUTEs may leave it too.
 *
 * Script nodes are not run (they are code from the file): the reader warns
 * of them, and the rest of the scene runs.
 */

import type { EventNode, Route, X3DNode, X3DScene } from '../x3d/graph.js';
import { outOfRange, rangeText, tupleSize, type FieldValue } from '../x3d/fields.js';
import { fieldSpec } from '../x3d/nodes.js';
import { easeFraction, hermite, hsvColor, lerpValues, segment, slerpNormals, slerpRotation } from './interpolate.js';
import { TimeSensorClock, type SensorEvent } from './time-sensor.js';
import { EnvironmentSensors } from './environment.js';
import type { Camera } from '../scene/camera.js';
import type { SceneState } from '../scene/state.js';

/** What the animation changes the scene through: SceneState.changeField. */
export interface FieldSink {
  changeField(node: X3DNode, field: string, value: FieldValue): void;
  /**
   * A bindable node is bound (on) or unbound by a set_bind event: the node
   * bound before and after, which then say so (isBound, bindTime); null
   * where the sink does not bind that node. Absent: binding is not followed.
   */
  bind?(node: X3DNode, on: boolean): { was: X3DNode | null; now: X3DNode | null } | null;
}

/** Scene time (seconds since 1970, as X3D's time fields count) at the load of a scene run to a time given (the command's --time): fixed, so its pictures do not depend on the clock. */
export const FIXED_EPOCH = 1e9;
/** The step (seconds) at which such a run ticks. */
export const FIXED_STEP = 1 / 60;
/** The latest time such a run goes to. */
export const MAX_RUN_SECONDS = 3600;

/**
 * The scene as it is `seconds` after it loads: its event graph run from
 * the load at FIXED_STEP, the last tick at `seconds` exactly. Returns the
 * animation (its warnings say what the scene could not take).
 */
export function runTo(scene: X3DScene, sink: FieldSink, seconds: number, view?: Viewed): Animation {
  if (!(seconds >= 0) || seconds > MAX_RUN_SECONDS) throw new RangeError(`a time of ${seconds} s is outside 0 to ${MAX_RUN_SECONDS} s`);
  const a = new Animation(scene, sink), look = view ? lookAround(a, view) : null;
  const tick = (t: number): void => {
    a.tick(t);
    look?.(t);
  };
  tick(FIXED_EPOCH);
  if (!a.animated && !look) return a;
  const steps = Math.floor(seconds / FIXED_STEP + 1e-9);
  for (let k = 1; k <= steps; k++) tick(FIXED_EPOCH + k * FIXED_STEP);
  if (seconds > steps * FIXED_STEP) tick(FIXED_EPOCH + seconds);
  return a;
}

/** The camera a scene is drawn from, for its ProximitySensors and VisibilitySensors in a run with no viewer (the command's). */
export interface Viewed {
  readonly state: SceneState;
  readonly camera: Camera;
  readonly width: number;
  readonly height: number;
}

/**
 * What a run's environmental sensors see after each tick, from the one
 * camera (null when the scene has none): their events are carried at once.
 */
export function lookAround(a: Animation, view: Viewed): ((now: number) => void) | null {
  const { state } = view;
  const around = [...state.sensors.keys()].filter((s) => s.nodeType === 'ProximitySensor' || s.nodeType === 'VisibilitySensor');
  if (around.length === 0) return null;
  const events: [X3DNode, string, FieldValue][] = [];
  const sensors = new EnvironmentSensors(around, (sensor, out) => state.worldOf(out, state.sensors.get(sensor)?.parent ?? -1),
    (sensor, field, value) => { events.push([sensor, field, value]); });
  return (now) => {
    state.update();
    sensors.observe(view.camera, view.width, view.height, now);
    if (events.length > 0) a.inject(events.splice(0));
  };
}

/** Most events one tick may carry: a cascade past it is cut short (a runaway scene). */
const MAX_EVENTS = 1_000_000;

const _t = new Float64Array(1);

export class Animation {
  /** The scene's routes by their sending node, then field. */
  private readonly from = new Map<X3DNode, Map<string, Route[]>>();
  private readonly clocks: TimeSensorClock[] = [];
  /** The tick's number, and per node the fields that sent in it (a field sends once a timestamp). */
  private tickNumber = 0;
  private readonly sent = new Map<X3DNode, Map<string, number>>();
  private readonly queue: [X3DNode, string, FieldValue][] = [];
  private cascading = false;
  private readonly sensorEvents: SensorEvent[] = [];
  /** The time of the last tick (seconds), and whether the scene's clock has been started. */
  now = 0;
  private loaded = false;
  /** Events carried in the last tick. */
  events = 0;
  /** What the events did that the scene could not take (each node and field once). */
  readonly warnings: string[] = [];
  private readonly refused = new Set<string>();
  /** The routes of the scene and its Inlines, and the event nodes they join. */
  readonly routes: readonly Route[];

  constructor(scene: X3DScene, private readonly sink: FieldSink) {
    const routes: Route[] = [];
    const seen = new Set<X3DNode>();
    collect(scene, routes, seen, this.clocks, new Set());
    this.routes = routes;
    for (const r of routes) {
      let byField = this.from.get(r.fromNode);
      if (!byField) this.from.set(r.fromNode, (byField = new Map()));
      const list = byField.get(r.fromField);
      if (list) list.push(r);
      else byField.set(r.fromField, [r]);
    }
  }

  /** Whether anything in the scene can change with time: a TimeSensor, or a route. */
  get animated(): boolean {
    return this.clocks.length > 0 && this.routes.length > 0;
  }

  /** Whether some TimeSensor is running (a later tick may change the scene). */
  get running(): boolean {
    return this.clocks.some((c) => c.active && !c.paused);
  }

  /**
   * Runs the tick at `now` (seconds; the first tick is the scene's load).
   * Returns the events it carried.
   */
  tick(now: number): number {
    this.now = now;
    this.tickNumber++;
    this.events = 0;
    for (const c of this.clocks) {
      const out = this.sensorEvents;
      out.length = 0;
      if (this.loaded) c.tick(now, out);
      else c.load(now, out);
      for (const [field, value] of out) this.send(c.node, field, value);
    }
    this.loaded = true;
    this.cascade();
    return this.events;
  }

  /**
   * Events from outside the event graph (the page's pointer and keys
   * through the sensors), sent at one new timestamp, the scene time
   * staying where the last tick left it; returns the events carried.
   */
  inject(events: readonly (readonly [X3DNode, string, FieldValue])[]): number {
    // sent from within a cascade (a Viewpoint the page binds because an event asked): they join it
    if (this.cascading) {
      for (const [node, field, value] of events) this.send(node, field, value);
      return 0;
    }
    this.tickNumber++;
    this.events = 0;
    for (const [node, field, value] of events) this.send(node, field, value);
    this.cascade();
    return this.events;
  }

  private cascade(): void {
    const q = this.queue;
    this.cascading = true;
    try {
      for (let i = 0; i < q.length && this.events < MAX_EVENTS; i++) {
        const [node, field, value] = q[i]!;
        this.receive(node, field, value);
      }
    } finally {
      this.cascading = false;
      q.length = 0;
    }
  }

  /** Node's field sends value (once a timestamp): it goes along each route from there. */
  private send(node: X3DNode, field: string, value: FieldValue): void {
    let fields = this.sent.get(node);
    if (!fields) this.sent.set(node, (fields = new Map()));
    if (fields.get(field) === this.tickNumber) return;
    fields.set(field, this.tickNumber);
    const routes = this.from.get(node)?.get(field);
    if (!routes) return;
    for (const r of routes) {
      this.events++;
      this.queue.push([r.toNode, r.toField, Array.isArray(value) ? value.slice() as FieldValue : value]);
    }
  }

  /** An event reaches field of node. */
  private receive(node: X3DNode, field: string, value: FieldValue): void {
    if (field === 'set_bind') {
      const change = this.sink.bind?.(node, value === true);
      if (change && change.was !== change.now) {
        if (change.was) this.bound(change.was, false);
        if (change.now) this.bound(change.now, true);
      }
      return;
    }
    const behaviour = BEHAVIOURS[node.nodeType];
    if (behaviour && behaviour(node as EventNode, field, value, this)) return;
    // an inputOutput field: set, then sent on; a value outside the field's range is not taken
    const spec = fieldSpec(node.nodeType, field);
    if (spec?.range) {
      const bad = outOfRange(value, spec.range, tupleSize(spec.type));
      if (bad !== null) {
        const key = `${node.DEF ?? node.nodeType}.${field}`;
        if (!this.refused.has(key)) {
          this.refused.add(key);
          this.warnings.push(`an event gave ${key} the value ${bad}, outside ${rangeText(spec.range)}; it is not taken`);
        }
        return;
      }
    }
    if (isEventNode(node)) (node as unknown as Record<string, unknown>)[field] = value;
    else this.sink.changeField(node, field, value);
    this.send(node, field, value);
  }

  /** For the behaviours, and a bindable node's isBound and bindTime: node sends field. */
  emit(node: X3DNode, field: string, value: FieldValue): void {
    this.send(node, field, value);
  }

  /** A bindable node was bound or unbound (by an event or by the page): it says so, at the time now. */
  bound(node: X3DNode, on: boolean): void {
    this.send(node, 'isBound', on);
    if (on) this.send(node, 'bindTime', this.now);
  }
}

const EVENT_TYPES = new Set([
  'TimeSensor', 'ColorInterpolator', 'CoordinateInterpolator', 'CoordinateInterpolator2D', 'NormalInterpolator', 'OrientationInterpolator',
  'PositionInterpolator', 'PositionInterpolator2D', 'ScalarInterpolator', 'EaseInEaseOut', 'SplinePositionInterpolator', 'SplinePositionInterpolator2D',
  'SplineScalarInterpolator', 'BooleanFilter', 'BooleanSequencer', 'BooleanToggle', 'BooleanTrigger', 'IntegerSequencer', 'IntegerTrigger', 'TimeTrigger',
  'TouchSensor', 'PlaneSensor', 'CylinderSensor', 'SphereSensor', 'KeySensor', 'StringSensor', 'ProximitySensor', 'VisibilitySensor',
]);
const isEventNode = (n: X3DNode): n is EventNode => EVENT_TYPES.has(n.nodeType);

/** The routes and TimeSensors of a scene and the scenes its Inlines hold. */
function collect(scene: X3DScene, routes: Route[], seen: Set<X3DNode>, clocks: TimeSensorClock[], scenes: Set<X3DScene>): void {
  if (scenes.has(scene)) return;
  scenes.add(scene);
  if (scene.routes) routes.push(...scene.routes);
  const visit = (n: X3DNode): void => {
    if (seen.has(n)) return;
    seen.add(n);
    if (n.nodeType === 'TimeSensor') clocks.push(new TimeSensorClock(n));
    if (n.nodeType === 'Inline' && n.scene) collect(n.scene, routes, seen, clocks, scenes);
    const fields = n as unknown as Record<string, unknown>;
    for (const key of ['children', 'level']) {
      const list = fields[key];
      if (Array.isArray(list)) for (const c of list) if (c && typeof c === 'object' && 'nodeType' in c) visit(c as X3DNode);
    }
  };
  for (const c of scene.children) visit(c);
}

/** What an event node does with an event; true when the event was its own input (not a field to set). */
type Behaviour = (node: EventNode, field: string, value: FieldValue, a: Animation) => boolean;

const fieldsOf = (n: EventNode): Record<string, unknown> => n as unknown as Record<string, unknown>;

/** An interpolator of values `size` numbers long, mixed by `mix`; `list`: value_changed is a whole list per key. */
function interpolator(size: number, mix: (values: readonly number[], i: number, t: number, out: number[], count: number) => void, list = false): Behaviour {
  return (node, field, value, a) => {
    if (field !== 'set_fraction') return false;
    const f = fieldsOf(node), key = f.key as number[], values = f.keyValue as number[];
    const i = segment(key, value as number, _t);
    if (i < 0 || values.length === 0) return true;
    const count = list ? Math.floor(values.length / size / key.length) : 1;
    if (count === 0) return true;
    const out = new Array<number>(size * count);
    mix(values, i, _t[0]!, out, count);
    a.emit(node, 'value_changed', size === 1 && !list ? out[0]! : out);
    return true;
  };
}

const linear = (size: number) => (values: readonly number[], i: number, t: number, out: number[], count: number): void => lerpValues(values, size * count, i, t, out);

/** A sequencer's value at the fraction: the value of the last key at or before it (30.3.1). */
function sequencer(): Behaviour {
  const index = new WeakMap<EventNode, number>();
  return (node, field, value, a) => {
    const f = fieldsOf(node), key = f.key as number[], values = f.keyValue as (number | boolean)[];
    const n = Math.min(key.length, values.length);
    if (n === 0) return field === 'set_fraction' || field === 'next' || field === 'previous';
    let i: number;
    if (field === 'set_fraction') {
      const x = value as number;
      i = 0;
      while (i + 1 < n && key[i + 1]! <= x) i++;
    } else if (field === 'next' || field === 'previous') {
      if (value !== true) return true;
      const at = index.get(node) ?? 0;
      i = field === 'next' ? (at + 1) % n : (at + n - 1) % n;
    } else return false;
    if (index.get(node) === i && field === 'set_fraction') return true;
    index.set(node, i);
    a.emit(node, 'value_changed', values[i]!);
    return true;
  };
}

const BEHAVIOURS: Record<string, Behaviour> = {
  PositionInterpolator: interpolator(3, linear(3)),
  PositionInterpolator2D: interpolator(2, linear(2)),
  ScalarInterpolator: interpolator(1, linear(1)),
  CoordinateInterpolator: interpolator(3, linear(3), true),
  CoordinateInterpolator2D: interpolator(2, linear(2), true),
  NormalInterpolator: interpolator(3, (v, i, t, out, count) => slerpNormals(v, count, i, t, out), true),
  OrientationInterpolator: interpolator(4, (v, i, t, out) => slerpRotation(v, i, t, out)),
  ColorInterpolator: interpolator(3, (v, i, t, out) => hsvColor(v, i, t, out)),
  SplinePositionInterpolator: splineOf(3),
  SplinePositionInterpolator2D: splineOf(2),
  SplineScalarInterpolator: splineOf(1),
  EaseInEaseOut: (node, field, value, a) => {
    if (field !== 'set_fraction') return false;
    const f = fieldsOf(node), key = f.key as number[];
    const i = segment(key, value as number, _t);
    a.emit(node, 'modifiedFraction_changed', i < 0 ? value : easeFraction(key, f.easeInEaseOut as number[], i, _t[0]!));
    return true;
  },
  BooleanSequencer: sequencer(),
  IntegerSequencer: sequencer(),
  BooleanFilter: (node, field, value, a) => {
    if (field !== 'set_boolean') return false;
    a.emit(node, value ? 'inputTrue' : 'inputFalse', value);
    a.emit(node, 'inputNegate', !value);
    return true;
  },
  BooleanToggle: (node, field, value, a) => {
    if (field !== 'set_boolean') return false;
    if (value === true) {
      const f = fieldsOf(node);
      f.toggle = !f.toggle;
      a.emit(node, 'toggle', f.toggle as boolean);
    }
    return true;
  },
  BooleanTrigger: (node, field, _value, a) => {
    if (field !== 'set_triggerTime') return false;
    a.emit(node, 'triggerTrue', true);
    return true;
  },
  IntegerTrigger: (node, field, value, a) => {
    if (field !== 'set_boolean') return false;
    if (value === true) a.emit(node, 'triggerValue', fieldsOf(node).integerKey as number);
    return true;
  },
  TimeTrigger: (node, field, _value, a) => {
    if (field !== 'set_boolean') return false;
    a.emit(node, 'triggerTime', a.now);
    return true;
  },
};

function splineOf(size: number): Behaviour {
  return (node, field, value, a) => {
    if (field !== 'set_fraction') return false;
    const f = fieldsOf(node), key = f.key as number[], values = f.keyValue as number[];
    const i = segment(key, value as number, _t);
    if (i < 0 || values.length < key.length * size) return true;
    const out = new Array<number>(size);
    if (key.length === 1) for (let k = 0; k < size; k++) out[k] = values[k]!;
    else hermite(key, values, size, f.keyVelocity as number[], f.closed as boolean, f.normalizeVelocity as boolean, i, _t[0]!, out);
    a.emit(node, 'value_changed', size === 1 ? out[0]! : out);
    return true;
  };
}
