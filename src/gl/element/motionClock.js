// The clock play() runs a <black-hole-view>'s camera by: its named motion's
// path (motionPath) from where the camera was, DISK_TIME_SCALE rs/c per second
// of wall time times the element's time-scale, so that the camera and the
// disk's gas keep one clock.

import { DISK_TIME_SCALE } from '../../physics/constants.js';
import { motionPath } from '../../physics/motion.js';

/** A clock at the start of `motion`'s path from `start`. */
export const createMotionClock = (motion, start) => ({ motion, start, tau: 0, last: null, camera: null });

/**
 * Advances `clock` to `now` (ms; the first tick only starts it) and returns
 * { camera (the renderer's camera option there, with the path's velocity),
 * position, done (a fall has reached its floor) }.
 */
export function tickMotionClock(clock, now, timeScale = 1) {
  if (clock.last !== null) clock.tau += ((now - clock.last) / 1000) * DISK_TIME_SCALE * timeScale;
  clock.last = now;
  const path = motionPath(clock.motion, clock.start, clock.tau);
  // The fall is the rain camera's (through the horizon, where no velocity measured by a hovering observer exists); the others carry the path's velocity.
  const moving = clock.motion === 'fall' ? { motion: 'fall', velocity: undefined } : { motion: undefined, velocity: path.velocity };
  clock.camera = { position: path.position, target: [0, 0, 0], up: [0, 1, 0], ...moving };
  return { camera: clock.camera, position: path.position, done: path.done };
}
