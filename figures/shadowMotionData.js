// The numbers behind the moving-shadow figure (article §7): the shadow's
// angular radius for a camera moving straight towards the hole (β > 0) or
// away (β < 0) at several radii, from the static shadow through the
// aberration formula (src/physics/motion.js), and where radial free fall
// from rest at infinity puts each radius (β = √(rs/r0)); and the two
// cameras side by side all the way down, hovering and falling.

import { fallSpeed, fallingShadowAtHorizon, fallingShadowRadius, movingShadowRadius } from '../src/physics/motion.js';
import { shadowAngularRadius } from '../src/physics/shadow.js';

export const MOTION_RADII = Object.freeze([1.2, 3, 20]);
const DEG = 180 / Math.PI;

/** { r0: { curve: [{ beta, degrees }], fall: { beta, degrees }, rest: degrees } } */
export function shadowMotionCurves(count = 121) {
  return Object.fromEntries(MOTION_RADII.map((r0) => {
    const psi = shadowAngularRadius(r0);
    const curve = Array.from({ length: count }, (_, k) => {
      const beta = -0.95 + (1.9 * k) / (count - 1);
      return { beta, degrees: movingShadowRadius(psi, beta) * DEG };
    });
    const beta = fallSpeed(r0);
    return [r0, { curve, fall: { beta, degrees: movingShadowRadius(psi, beta) * DEG }, rest: psi * DEG }];
  }));
}

/** The radii of the second panel: log-spaced from just above the horizon out to 30 rs. */
export const ALONG_RANGE = Object.freeze({ min: 1.001, max: 30 });

/**
 * The shadow's radius along the fall, against r: { hovering: [{ r, degrees }],
 * falling: [{ r, degrees }], horizon (the falling camera's limit at r = 1, degrees) }.
 * Hovering it tends to 180° at the horizon; falling, to 2 arctan(rs/bc).
 */
export function shadowAlongFall(count = 121) {
  const radii = Array.from({ length: count }, (_, k) => ALONG_RANGE.min * (ALONG_RANGE.max / ALONG_RANGE.min) ** (k / (count - 1)));
  return {
    hovering: radii.map((r) => ({ r, degrees: shadowAngularRadius(r) * DEG })),
    falling: radii.map((r) => ({ r, degrees: fallingShadowRadius(r) * DEG })),
    horizon: fallingShadowAtHorizon() * DEG,
  };
}
