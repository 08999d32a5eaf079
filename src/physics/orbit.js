// The orbit view: a camera on a sphere round the hole, looking at it, given by
// distance, inclination and azimuth. The element's attributes, its drag and
// zoom limits, the page's URL state and the renderer's default camera all read
// these values from here, so each is written once; and the speed of a circular
// orbit, shared by the disk's gas and an orbiting camera.

import { MASS } from './constants.js';
import { RAIN_FLOOR } from './rain.js';

/** The classic view: 20 rs out, 5° above the disk plane. */
export const ORBIT_DEFAULTS = Object.freeze({ distance: 20, inclination: 85, azimuth: 0 });

/**
 * How far an orbit may go. Inclination stops short of the axis (0° and 180°),
 * where the camera's "up" (+y) would be parallel to the view; distance stays
 * outside the horizon (r = 1) by a margin, and short of where float32 loses
 * the impact parameter (see the README's stability notes).
 */
export const ORBIT_LIMITS = Object.freeze({
  distance: Object.freeze({ min: 1.05, max: 1e4 }),
  inclination: Object.freeze({ min: 0.5, max: 179.5 }),
});

const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));

/** Speed of a circular orbit (the disk's gas, an orbiting camera) measured by a static observer at radius r: √(M/(r − 2M)). */
export const orbitalSpeed = (r) => Math.sqrt(MASS / (r - 2 * MASS));

/**
 * The nearest an orbit view's camera with `motion` may come: outside the
 * horizon by ORBIT_LIMITS' margin, but the falling camera goes on inside, to
 * the end of its fall (RAIN_FLOOR), so a reader turning it there keeps it there.
 */
export const nearestDistance = (motion) => (motion === 'fall' ? RAIN_FLOOR : ORBIT_LIMITS.distance.min);

/** An orbit brought inside ORBIT_LIMITS (its nearest distance `minDistance`), azimuth wrapped into (−360°, 360°). */
export function clampOrbit({ distance, inclination, azimuth }, minDistance = ORBIT_LIMITS.distance.min) {
  const { distance: d, inclination: i } = ORBIT_LIMITS;
  return { distance: clamp(distance, minDistance, d.max), inclination: clamp(inclination, i.min, i.max), azimuth: azimuth % 360 };
}

/**
 * Camera position on a sphere around the hole: `distance` from it,
 * `inclination` degrees from the disk's axis (+y; 90° is edge-on) and
 * `azimuth` degrees about that axis, measured from +z towards +x.
 */
export function orbitPosition(distance, inclination, azimuth = 0) {
  const i = (inclination * Math.PI) / 180;
  const a = (azimuth * Math.PI) / 180;
  return [distance * Math.sin(i) * Math.sin(a), distance * Math.cos(i), distance * Math.sin(i) * Math.cos(a)];
}

/** The inverse of orbitPosition: a position → { distance, inclination, azimuth } (degrees). */
export function orbitOf(position) {
  const [x, y, z] = position;
  const distance = Math.hypot(x, y, z);
  return {
    distance,
    inclination: (Math.acos(Math.min(1, Math.max(-1, y / distance))) * 180) / Math.PI,
    azimuth: (Math.atan2(x, z) * 180) / Math.PI,
  };
}
