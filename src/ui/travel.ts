/**
 * The travelling navigation modes (loaded on first use; EXAMINE and NONE
 * are in controls.ts):
 *
 *   WALK    hold a drag: up/down offset from the press point walks ahead or
 *           back at up to twice NavigationInfo speed, left/right turns;
 *           with a second button (or Shift) the drag slides sideways and
 *           up or down. Arrow keys walk and turn. The camera stays level
 *           and keeps its height unless it slides up or down.
 *   FLY     as WALK, but ahead means along the view direction and the
 *           vertical offset pitches: steer by where you hold.
 *   LOOKAT  click an object: the camera turns to it and moves in until it
 *           fills the view. The wheel zooms.
 *
 * Movement is speed × time, so it does not depend on the frame rate.
 */

import { unitsPerPixel, type ModeHandler, type NavigationHost } from './controls.js';
import { fly, lookAt, turn, walk, zoom } from './navigate.js';

/** Turning rate at full offset, radians per second. */
const TURN_RATE = 1.2;
/** Offsets (as a fraction of half the picture) smaller than this do nothing, so a press can be still. */
const DEAD_ZONE = 0.04;

const rate = (offset: number): number => {
  const o = Math.max(-1, Math.min(1, offset));
  return Math.abs(o) < DEAD_ZONE ? 0 : o - Math.sign(o) * DEAD_ZONE;
};

function traveller(host: NavigationHost, flying: boolean): ModeHandler {
  let holding = false, secondary = false, x0 = 0, y0 = 0, ox = 0, oy = 0;
  // key-held motion: ahead, turn (−1, 0, 1)
  let keyAhead = 0, keyTurn = 0;
  const keys = new Set<string>();
  const move = flying ? fly : walk;
  return {
    press(x, y, second) {
      holding = true;
      secondary = second;
      x0 = x;
      y0 = y;
      ox = oy = 0;
    },
    drag(x, y) {
      ox = rate((x - x0) / (host.width / 2));
      oy = rate((y - y0) / (host.height / 2));
    },
    release() { holding = false; ox = oy = 0; },
    click() {},
    pinch(scale) {
      // spreading two fingers moves ahead by the distance it would zoom in
      const k = unitsPerPixel(host) * Math.min(host.width, host.height) * 0.5;
      move(host.camera, Math.log(scale > 0 ? scale : 1) * k, 0);
      host.moved();
    },
    wheel(steps) {
      move(host.camera, -steps * host.speed * 0.5, 0);
      host.moved();
      return true;
    },
    key(key, down) {
      let used = true;
      if (down) keys.add(key);
      else keys.delete(key);
      switch (key) {
        case 'ArrowUp': case 'ArrowDown': case 'ArrowLeft': case 'ArrowRight': break;
        default: used = false;
      }
      keyAhead = (keys.has('ArrowUp') ? 1 : 0) - (keys.has('ArrowDown') ? 1 : 0);
      keyTurn = (keys.has('ArrowLeft') ? 1 : 0) - (keys.has('ArrowRight') ? 1 : 0);
      return used;
    },
    tick(dt) {
      const c = host.camera, speed = host.speed;
      let moving = keyAhead !== 0 || keyTurn !== 0;
      if (moving) {
        turn(c, keyTurn * TURN_RATE * dt, 0);
        move(c, keyAhead * speed * dt, 0);
      }
      if (holding) {
        if (ox !== 0 || oy !== 0) {
          moving = true;
          if (secondary) {
            // slide: sideways, and up or down along worldUp
            move(c, 0, ox * 2 * speed * dt);
            const u = c.worldUp, k = -oy * 2 * speed * dt;
            for (let i = 0; i < 3; i++) c.position[i] = c.position[i]! + u[i]! * k;
          } else if (flying) {
            turn(c, -ox * TURN_RATE * dt, -oy * TURN_RATE * dt);
            move(c, speed * dt, 0);
          } else {
            turn(c, -ox * TURN_RATE * dt, 0);
            move(c, -oy * 2 * speed * dt, 0);
          }
        }
      }
      if (moving) host.moved();
      return holding || keyAhead !== 0 || keyTurn !== 0;
    },
  };
}

export function walkMode(host: NavigationHost): ModeHandler {
  return traveller(host, false);
}

export function flyMode(host: NavigationHost): ModeHandler {
  return traveller(host, true);
}

export function lookAtMode(host: NavigationHost): ModeHandler {
  return {
    press() {}, drag() {}, release() {}, pinch() {},
    click(x, y) {
      const s = host.pick(x, y);
      if (!s) return;
      const to = host.camera.clone();
      lookAt(to, s[0]!, s[1]!, s[2]!, s[3]!);
      host.travelTo(to);
    },
    wheel(steps) {
      zoom(host.camera, host.camera.centerOfRotation, Math.exp(Math.max(-1, Math.min(1, steps * 0.2))));
      host.moved();
      return true;
    },
    key() { return false; },
    tick() { return false; },
  };
}
