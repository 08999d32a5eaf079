// The numbers behind the shift-parts figure (article §6): g round the disk's
// inner edge (the ISCO) seen from far away at inclination i, split into its
// gravitational factor (the same all round) and its Doppler factor, from the
// physics core (src/physics/diskShift.js); and the brightness contrast the
// renderer's g³ makes of it, with the bolometric g⁴ beside it.

import { DISK_DEFAULTS } from '../src/physics/constants.js';
import { beamingContrast, ringShifts } from '../src/physics/diskShift.js';

export const SHIFT_RADIUS = DISK_DEFAULTS.inner;

/** { points: [{ degrees, g, gravitational, doppler }], contrast (g³), bolometric (g⁴) } at inclination i. */
export function shiftCurves(inclination, r = SHIFT_RADIUS) {
  // Every 2°, 0° and 180° (the extremes) among them, and 360° again to close the curve.
  const points = ringShifts(r, inclination, 180).map((s) => ({ ...s, degrees: (s.phi * 180) / Math.PI }));
  points.push({ ...points[0], degrees: 360 });
  return { points, contrast: beamingContrast(r, inclination, 3), bolometric: beamingContrast(r, inclination, 4) };
}
