// The shadow's angular radius seen by a camera at radius r0: the angle between
// the direction to the hole and the shadow's edge (article §3).
// Rays leave the camera at angle θ from the outward radial; the edge is the
// ray with impact parameter exactly bc.

import { B_CRIT, R_HORIZON, R_PHOTON } from './constants.js';

/**
 * 'static' (physical camera, Synge 1966): sin ψ = bc √(1 − 1/r0) / r0.
 * 'coordinate' (flat-embedding directions): 1/bc² = 1/(r0 sin θ)² − 1/r0³.
 * Inside the photon sphere the edge is the escape cone's, so ψ > 90°.
 */
export function shadowAngularRadius(r0, model = 'static') {
  if (!(r0 > R_HORIZON)) throw new RangeError(`shadowAngularRadius: r0 must exceed the horizon radius 1, got ${r0}`);
  if (model !== 'static' && model !== 'coordinate') {
    throw new RangeError(`shadowAngularRadius: unknown camera model "${model}"; expected 'static' or 'coordinate'`);
  }
  const sinPsi =
    model === 'coordinate'
      ? 1 / (r0 * Math.sqrt(1 / (B_CRIT * B_CRIT) + 1 / (r0 * r0 * r0)))
      : (B_CRIT * Math.sqrt(1 - R_HORIZON / r0)) / r0;
  const psi = Math.asin(Math.min(1, sinPsi));
  return r0 >= R_PHOTON ? psi : Math.PI - psi;
}
