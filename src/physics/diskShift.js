// The disk's frequency shift g split into its parts, and the numbers the
// article quotes from it (§5–6). The camera is far away at inclination i
// (degrees from the disk's axis; 90° is edge-on), and the light's path to it
// is taken as straight, as in the disk-map figures; the renderer bends it.

import { R_HORIZON } from './constants.js';
import { diskRedshift, orbitalSpeed } from './redshift.js';

/** Unit vector from the disk towards a far camera at inclination i, azimuth 0 (towards +z). */
export const towardsCamera = (inclination) => {
  const i = (inclination * Math.PI) / 180;
  return [0, Math.cos(i), Math.sin(i)];
};

/**
 * g at azimuth φ (radians, from +x towards +z) on the ring of radius r, and its two factors:
 * gravitational √(1 − 1/r), and Doppler 1/[γ(1 − β·n̂)] (their product is diskRedshift).
 */
export function ringShift(r, inclination, phi) {
  const point = [r * Math.cos(phi), 0, r * Math.sin(phi)];
  const ray = towardsCamera(inclination).map((c) => -c); // the traced ray runs against the light
  const g = diskRedshift(point, ray);
  const gravitational = Math.sqrt(1 - R_HORIZON / r);
  return { phi, g, gravitational, doppler: g / gravitational };
}

/** `samples` points round the ring, φ = 2πk/samples (so φ = 0 and π, the extremes, are among them). */
export const ringShifts = (r, inclination, samples = 360) =>
  Array.from({ length: samples }, (_, k) => ringShift(r, inclination, (2 * Math.PI * k) / samples));

/**
 * The inclination (degrees) above which the Doppler part of g swings above one
 * somewhere round the ring at r: its largest value, 1/[γ(1 − β sin i)] where
 * the gas comes straight at the camera's side, passes one when β sin i > 1 − 1/γ.
 * Closer to face-on the time dilation γ wins all round. (Straight light paths,
 * as ringShift takes them.)
 */
export function dopplerSwingInclination(r) {
  const beta = orbitalSpeed(r);
  const gamma = 1 / Math.sqrt(1 - beta * beta);
  return (Math.asin((1 - 1 / gamma) / beta) * 180) / Math.PI;
}

/**
 * How much brighter the approaching side of the ring at r looks than the
 * receding side, (g_max / g_min)^power: power 3 is the renderer's brightness
 * rule (I ∝ g³), 4 the bolometric one. The extremes lie where the gas moves
 * straight along the line of sight's projection, φ = 0 and π.
 */
export function beamingContrast(r, inclination, power = 3) {
  const gs = ringShifts(r, inclination, 720).map((s) => s.g);
  return (Math.max(...gs) / Math.min(...gs)) ** power;
}

/** The same in closed form, from the gas speed alone: ((1 + β sin i)/(1 − β sin i))^power. */
export function beamingContrastClosedForm(r, inclination, power = 3) {
  const b = orbitalSpeed(r) * Math.sin((inclination * Math.PI) / 180);
  return ((1 + b) / (1 - b)) ** power;
}

/**
 * Where a thin disk with a zero-torque inner edge at r_in is hottest: its
 * flux goes as r⁻³(1 − √(r_in/r)) (Shakura–Sunyaev, Newtonian), largest at
 * r = (49/36) r_in. The renderer does not use this profile: it takes the
 * far-field law T ∝ r^(−3/4) all the way in, hottest at the inner edge.
 */
export const thinDiskPeakRadius = (inner) => (49 / 36) * inner;

/** The thin-disk temperature profile with the zero-torque edge, up to a constant factor. */
export const thinDiskTemperature = (r, inner) => (r <= inner ? 0 : (r ** -3 * (1 - Math.sqrt(inner / r))) ** 0.25);

