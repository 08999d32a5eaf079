// The disk's g seen from far away, with the light's path bent as the renderer
// bends it (article §6): diskShift.js takes the path to the camera as straight,
// so the photon leaves the gas along the camera's direction; bent, it leaves
// along the direction the orbit equation gives. The direct image of the ring's
// point at angle ψ from the camera's direction is the ray that sweeps ψ on its
// way out: a ray of impact parameter b from radius r sweeps
//   outwards at once:        Δφ = ∫₀^{1/r} du/√P(u),
//   inwards past a periapsis: Δφ = ∫_{1/r}^{u_T} du/√P(u) + ∫₀^{u_T} du/√P(u),
// with P(u) = u³ − u² + 1/b² (exact.js's sweep, in closed form). Both grow
// with the one parameter that runs b from 0 up to the tangential ray's
// b_t = r/√(1 − 1/r) and back down towards bc, so ψ's image is found by bisection.

import { localToCoordinate } from './camera.js';
import { B_CRIT, DISK_AXIS, R_HORIZON } from './constants.js';
import { sweep, turningRoots } from './exact.js';
import { towardsCamera } from './diskShift.js';
import { diskRedshiftParts } from './redshift.js';
import { addScaled, cross, dot, length, normalize, scale } from './vec3.js';

/** The angle swept on the way to infinity from radius r by the ray of parameter s ∈ [0, 2] (see above). */
function swept(r, s) {
  const u0 = 1 / r;
  const bTangent = r / Math.sqrt(1 - R_HORIZON / r);
  const outward = s <= 1;
  const b = outward ? s * bTangent : bTangent - (s - 1) * (bTangent - B_CRIT);
  const eps = b / B_CRIT - 1;
  if (b === 0) return { b, outward, angle: 0 };
  // The periapsis u_T (1/b² = u_T² − u_T³) of a ray that has one, at or beyond 1/r; at the
  // tangential ray's b it is 1/r itself, which rounding may put a hair on either side of.
  const uT = eps > 0 ? turningRoots(eps).uT : Infinity;
  const uStart = Math.min(u0, uT);
  if (outward) return { b, outward, angle: sweep(eps, 0, uStart) };
  // Inwards first, to the periapsis, and out again.
  return { b, outward, angle: sweep(eps, uStart, uT) + sweep(eps, 0, uT) };
}

/**
 * The direct image of the ring point at `point` (in the plane y = 0) seen by
 * a camera far away along the unit vector `toCamera`: { b, outward (the photon
 * leaves the gas moving outwards, or first falls to a periapsis), n (its
 * direction there, unit, in the static observer's frame) }.
 */
export function directImage(point, toCamera) {
  const r = length(point);
  const rhat = scale(point, 1 / r);
  const psi = Math.acos(Math.max(-1, Math.min(1, dot(rhat, toCamera))));
  let [lo, hi] = [0, 2 - 1e-12];
  for (let i = 0; i < 100; i++) {
    const mid = (lo + hi) / 2;
    if (swept(r, mid).angle < psi) lo = mid;
    else hi = mid;
  }
  const { b, outward } = swept(r, (lo + hi) / 2);
  const across = addScaled(toCamera, rhat, -dot(toCamera, rhat));
  const t = length(across) > 1e-12 ? normalize(across) : normalize(cross(rhat, DISK_AXIS));
  const sinAlpha = Math.min(1, (b * Math.sqrt(1 - R_HORIZON / r)) / r);
  const cosAlpha = Math.sqrt(1 - sinAlpha * sinAlpha) * (outward ? 1 : -1);
  return { b, outward, n: addScaled(scale(rhat, cosAlpha), t, sinAlpha) };
}

/**
 * g at azimuth φ on the ring of radius r seen from far away at `inclination`
 * (degrees from the disk's axis), the light's path bent: the renderer's own
 * formula (redshift.js's diskRedshiftParts) for the traced ray that leaves
 * the gas against n̂, the photon's direction there.
 */
export function bentRingShift(r, inclination, phi) {
  const point = [r * Math.cos(phi), 0, r * Math.sin(phi)];
  const { n, b } = directImage(point, towardsCamera(inclination));
  const { gravitational, doppler } = diskRedshiftParts(point, localToCoordinate(point, scale(n, -1)));
  return { phi, b, g: gravitational * doppler, gravitational, doppler };
}

/**
 * The approaching side's brightness over the receding side's on the ring at
 * r, (g_max/g_min)^power, with the light bent, and where the extremes sit:
 * { contrast, max: { phi, g }, min: { phi, g } } (φ in degrees). Straight
 * paths put them at 180° and 0° (diskShift.js's beamingContrast).
 */
export function bentBeamingContrast(r, inclination, power = 3, samples = 90) {
  const shifts = Array.from({ length: samples }, (_, k) => bentRingShift(r, inclination, (2 * Math.PI * k) / samples));
  const refine = (pick) => {
    // Golden-section search round the best sample.
    let best = shifts.reduce((a, s) => (pick(s.g, a.g) ? s : a));
    let [lo, hi] = [best.phi - (2 * Math.PI) / samples, best.phi + (2 * Math.PI) / samples];
    const q = (Math.sqrt(5) - 1) / 2;
    for (let i = 0; i < 60; i++) {
      const a = hi - q * (hi - lo);
      const c = lo + q * (hi - lo);
      if (pick(bentRingShift(r, inclination, a).g, bentRingShift(r, inclination, c).g)) hi = c;
      else lo = a;
    }
    best = bentRingShift(r, inclination, (lo + hi) / 2);
    const degrees = (((best.phi * 180) / Math.PI) % 360 + 360) % 360;
    return { phi: degrees, g: best.g };
  };
  const max = refine((x, y) => x > y);
  const min = refine((x, y) => x < y);
  return { contrast: (max.g / min.g) ** power, max, min };
}
