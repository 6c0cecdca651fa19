/**
 * A TimeSensor's clock (ISO/IEC 19775-1 v3.3, 8.4.1, with the pause and
 * resume of X3DTimeDependentNode, 8.3.1): given the time now, whether it
 * runs and the events it sends.
 *
 * - It starts at startTime once enabled, and runs until stopTime (when
 *   that is after startTime) or, not looping, the end of its first cycle.
 * - While it runs it sends fraction_changed and time each tick, and
 *   cycleTime at each cycle's start. The fraction is the elapsed time (paused
 *   spells left out) over cycleInterval, whole cycles taken off; at the end
 *   of a cycle it is 1, not 0.
 * - At pauseTime (once it has started) it holds still and sends isPaused
 *   TRUE; at a resumeTime after that it goes on from where it held.
 * - When it stops it sends a last fraction (1 at the end of a cycle) and
 *   isActive FALSE.
 * - While it runs, a new startTime or cycleInterval is kept for the next run
 *   but not used. A looping sensor already started when the scene loads
 *   starts its first cycle at the load, so its picture does not depend on
 *   the wall clock.
 */

import type { EventNode } from '../x3d/graph.js';

/** The fields a TimeSensor reads. */
interface TimeFields {
  cycleInterval: number;
  enabled: boolean;
  loop: boolean;
  pauseTime: number;
  resumeTime: number;
  startTime: number;
  stopTime: number;
}

/** An event a sensor sends: its field and value. */
export type SensorEvent = readonly [field: string, value: number | boolean];

export class TimeSensorClock {
  active = false;
  paused = false;
  /** When this run started, its cycle interval, when its current cycle started, and the time spent paused. */
  private start = 0;
  private interval = 1;
  private cycleStart = 0;
  private pausedFor = 0;
  private pausedAt = 0;
  private lastFraction = 0;
  /** The pauseTime last acted on (a pause happens once per value). */
  private pauseTaken = NaN;

  constructor(readonly node: EventNode) {}

  private get f(): TimeFields {
    return this.node as unknown as TimeFields;
  }

  /** At load (time `now`): a looping sensor that has started and not stopped runs from now. */
  load(now: number, out: SensorEvent[]): void {
    const f = this.f;
    if (f.enabled && f.loop && f.startTime <= now && !(f.stopTime > f.startTime && f.stopTime <= now)) this.begin(now, out);
    this.tick(now, out);
  }

  /** The events of the tick at time `now`, into out (the clock only goes forward). */
  tick(now: number, out: SensorEvent[]): void {
    const f = this.f;
    if (!this.active) {
      if (!f.enabled || now < f.startTime) return;
      const stop = f.stopTime > f.startTime ? f.stopTime : Infinity;
      // started, and neither stopped nor (not looping) past its one cycle
      if (now >= stop || (!f.loop && now >= f.startTime + f.cycleInterval)) return;
      this.begin(f.startTime, out);
    }
    if (!f.enabled) return this.end(now, this.lastFraction, out);
    // a pauseTime reached in this run (each value once), then a later resumeTime reached
    if (!this.paused && f.pauseTime >= this.start && f.pauseTime <= now && f.pauseTime !== this.pauseTaken) {
      this.pauseTaken = f.pauseTime;
      this.paused = true;
      this.pausedAt = f.pauseTime;
      out.push(['isPaused', true], ['elapsedTime', this.elapsed(f.pauseTime)]);
    }
    if (this.paused && f.resumeTime > this.pausedAt && f.resumeTime <= now) {
      this.paused = false;
      this.pausedFor += f.resumeTime - this.pausedAt;
      out.push(['isPaused', false]);
    }
    const stop = f.stopTime > this.start ? f.stopTime : Infinity;
    if (now >= stop) return this.end(stop, this.fractionAt(stop), out);
    if (this.paused) return;
    const elapsed = this.elapsed(now);
    if (!f.loop && elapsed >= this.interval) return this.end(now, 1, out);
    const cycles = Math.floor(elapsed / this.interval);
    const cycleStart = this.start + this.pausedFor + cycles * this.interval;
    if (cycleStart > this.cycleStart) {
      this.cycleStart = cycleStart;
      out.push(['cycleTime', now]);
    }
    this.lastFraction = this.fraction(elapsed);
    out.push(['fraction_changed', this.lastFraction], ['time', now], ['elapsedTime', elapsed]);
  }

  private begin(at: number, out: SensorEvent[]): void {
    const f = this.f;
    this.active = true;
    this.paused = false;
    this.start = at;
    this.cycleStart = at;
    this.interval = f.cycleInterval;
    this.pausedFor = 0;
    this.lastFraction = 0;
    out.push(['isActive', true], ['cycleTime', at]);
  }

  private end(at: number, fraction: number, out: SensorEvent[]): void {
    this.active = false;
    const wasPaused = this.paused;
    this.paused = false;
    this.lastFraction = fraction;
    out.push(['fraction_changed', fraction], ['time', at], ['elapsedTime', this.elapsed(at)], ['isActive', false]);
    if (wasPaused) out.push(['isPaused', false]);
  }

  private elapsed(now: number): number {
    return Math.max(0, now - this.start - this.pausedFor - (this.paused ? now - this.pausedAt : 0));
  }

  private fractionAt(t: number): number {
    return this.paused ? this.lastFraction : this.fraction(this.elapsed(t));
  }

  /** elapsed / cycleInterval, whole cycles taken off; 1 where a cycle has just ended. */
  private fraction(elapsed: number): number {
    const x = elapsed / this.interval, frac = x - Math.floor(x);
    return frac === 0 && elapsed > 0 ? 1 : frac;
  }
}
