// in:   a crossing's point, the ray's direction there, the camera's radius
// out:  g and its two parts (diskRedshiftParts)
// twin: shaders/redshift.glsl
//
// The disk's frequency shift g = ν_obs / ν_emit (article §6), the CPU twin of
// shaders/redshift.glsl.
//
// In the frame of a static observer at the emitter the gas moves on a circle
// with speed β = √(M/(r − 2M)) (β = 1/2 at the ISCO), and
//   g = √(1 − 1/r) / [γ (1 − β·n̂)] / √(1 − 1/r_obs),
// with n̂ the physical photon's direction (towards the camera) in that local
// frame: the traced ray's direction reversed and converted from coordinates.
// The last factor moves the observer from infinity to a static camera at r_obs.

import { DISK_AXIS, R_HORIZON } from './constants.js';
import { coordinateToLocal } from './camera.js';
import { orbitalSpeed } from './orbit.js';
import { cross, dot, length, normalize, scale } from './vec3.js';

export { orbitalSpeed }; // defined with the other circular-orbit facts in orbit.js

/** Gravitational factor of a static observer at r_obs (1 at infinity). */
export const observerFactor = (observerRadius) =>
  observerRadius === Infinity ? 1 : Math.sqrt(1 - R_HORIZON / observerRadius);

/**
 * g's two parts for gas at `point` sending light back along the traced ray
 * `rayDirection` to a static camera at r_obs: { gravitational: √(1 − 1/r)/√(1 − 1/r_obs),
 * doppler: 1/[γ(1 − β·n̂)] } (twin: the two #ifdef parts of diskRedshift in redshift.glsl).
 */
export function diskRedshiftParts(point, rayDirection, observerRadius = Infinity) {
  const r = length(point);
  const n = scale(coordinateToLocal(point, normalize(rayDirection)), -1);
  const beta = orbitalSpeed(r);
  const gamma = 1 / Math.sqrt(1 - beta * beta);
  const phiHat = normalize(cross(DISK_AXIS, point)); // gas velocity direction: angular momentum along +y
  return { gravitational: Math.sqrt(1 - R_HORIZON / r) / observerFactor(observerRadius), doppler: 1 / (gamma * (1 - beta * dot(phiHat, n))) };
}

export function diskRedshift(point, rayDirection, observerRadius = Infinity) {
  const { gravitational, doppler } = diskRedshiftParts(point, rayDirection, observerRadius);
  return gravitational * doppler;
}
