// in:   a ray's origin and direction
// out:  { fate, skyDirection, diskCrossings (at most one), … }
// twin: shaders/straight.glsl
//
// Rays without gravity: straight lines, for the side-by-side comparison the
// `lensing` switch offers (twin: shaders/straight.glsl). The horizon is then
// just a black ball of radius 1 and the disk a flat annulus.

import { ESCAPE_RADIUS, R_HORIZON } from './constants.js';
import { addScaled, dot, length, normalize } from './vec3.js';

export function marchStraight(origin, direction, { record } = {}) {
  const d = normalize(direction);
  const along = -dot(origin, d); // distance to the point of closest approach
  const closest = addScaled(origin, d, Math.max(0, along));
  const hits = along > 0 && length(closest) < R_HORIZON;
  // Where the line enters the ball |x| = 1: s = along − √(1 − |closest|²).
  const sHit = hits ? along - Math.sqrt(R_HORIZON * R_HORIZON - dot(closest, closest)) : Infinity;
  const diskCrossings = [];
  if (origin[1] !== 0 && origin[1] * d[1] < 0) {
    const s = -origin[1] / d[1];
    if (s < sHit) {
      const point = addScaled(origin, d, s);
      point[1] = 0;
      diskCrossings.push({ point, r: length(point), direction: d });
    }
  }
  const end = hits ? addScaled(origin, d, sHit) : origin;
  return {
    fate: hits ? 'horizon' : 'escaped',
    steps: 1,
    position: end,
    direction: d,
    velocity: d,
    skyDirection: hits ? null : d,
    diskCrossings,
    path: record ? [[...origin], hits ? end : addScaled(origin, d, ESCAPE_RADIUS)] : undefined, // an escaping path drawn out to the escape radius
  };
}
