// The numbers behind the impact-parameter figure (article §3), from the
// physics core alone: photon paths in their plane for a fan of impact
// parameters and for the slider's one, with fate and wrap count, and the
// effective potential V(r) = (1 − 1/r)/r² with the ray's 1/b² and turning point.

import { B_CRIT, R_PHOTON } from '../src/physics/constants.js';
import { turningRoots } from '../src/physics/exact.js';
import { traceRay } from '../src/physics/integrator.js';

/** Rays start this far out on the left, moving in +x, so their b is the offset to within 1e-9. */
const START = 1000;
const QUALITY = 'high';

/** The fan drawn behind the slider's ray, in units of bc. */
export const FAN = [0.25, 0.5, 0.75, 0.9, 0.97, 0.995, 1.005, 1.03, 1.1, 1.25, 1.5, 1.8, 2.2];

/** One ray of impact parameter b: { b, fate, path: [[x, y], …], wraps } in the plane of the figure. */
export function photonPath(b) {
  const trace = traceRay([-START, 0, b], [1, 0, 0], { quality: QUALITY, disk: null, record: true });
  // Angle swept around the hole, unwrapped step by step.
  let swept = 0;
  for (let i = 1; i < trace.path.length; i++) {
    const [x0, , z0] = trace.path[i - 1];
    const [x1, , z1] = trace.path[i];
    swept += Math.atan2(x0 * z1 - z0 * x1, x0 * x1 + z0 * z1);
  }
  const fate = trace.fate === 'escaped' ? 'escapes' : trace.fate === 'horizon' ? 'falls in' : 'undecided';
  return {
    b: trace.b,
    fate,
    // A straight line sweeps π; each further 2π is one wrap round the hole.
    wraps: Math.max(0, (Math.abs(swept) - Math.PI) / (2 * Math.PI)),
    path: trace.path.map(([x, , z]) => [x, z]),
  };
}

/** V(r) = (1 − 1/r)/r², the effective potential of radial motion: (dr/dλ)² = 1/b² − V. */
export const effectivePotential = (r) => (1 - 1 / r) / (r * r);

/** Where a ray from far away turns (1/b² = V), or null when it clears the peak and falls in. */
export function turningPoint(b) {
  if (!(b > B_CRIT)) return null;
  return 1 / turningRoots(b / B_CRIT - 1).uT;
}

export const PEAK = { r: R_PHOTON, V: effectivePotential(R_PHOTON) };
