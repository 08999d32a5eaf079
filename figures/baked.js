// The figures' numbers that no reader's input changes, computed once at build
// time and shipped as data (scripts/figure-data.mjs turns this table into the
// module `virtual:figure-data`), so that no figure integrates a ray on the
// page's main thread when it mounts, nor the page as it loads. What a slider
// changes is still computed in the page: the impact figure's highlighted ray,
// the side view's rays, the bent-ray contrast at the slider's inclination.

import { bentBeamingContrast } from '../src/physics/bentShift.js';
import { B_CRIT, DISK_DEFAULTS } from '../src/physics/constants.js';
import { accuracyCurves } from './accuracyData.js';
import { flatAndCurved } from './flatCurvedData.js';
import { FAN, photonPath } from './impactParameterData.js';
import { rayInPlane } from './rayPlaneData.js';
import { lensedStarCurves } from './lensedStarData.js';
import { einsteinAngle, einsteinRing, starImages } from '../src/physics/lensMap.js';
import { catalogStars } from '../scripts/sky-data.mjs';

/** Each baked value by name, and the function of the physics core that computes it. */
export const BAKED = Object.freeze({
  accuracy: accuracyCurves,
  flatCurved: flatAndCurved,
  impactFan: () => FAN.map((ratio) => photonPath(ratio * B_CRIT)),
  rayPlane: () => rayInPlane(),
  lensedStar: lensedStarCurves,
  // §11's numbers: the exact total magnification at u = 1 (bisections of the lens map), and the catalogue's size.
  lensU1: () => starImages(20, einsteinAngle(20)).total,
  einsteinRing20: () => einsteinRing(20),
  lensU1At1000: () => starImages(1000, einsteinAngle(1000)).total,
  catalogStars: () => catalogStars().length,
  // The page's numbers that no slider changes and that cost rays or root-finding (src/page/numbers.js).
  edgeOnBent: () => bentBeamingContrast(DISK_DEFAULTS.inner, 90),
});

/**
 * Significant digits kept: relative 5e-8, a hundred-thousandth of a pixel on
 * the figures' scales (and far below the accuracy figure's smallest error).
 */
export const BAKED_DIGITS = 8;

/** Every baked value, as the JSON text the page ships: numbers to BAKED_DIGITS, none of them non-finite. */
export function bakeFigureData() {
  const values = Object.fromEntries(Object.entries(BAKED).map(([name, compute]) => [name, compute()]));
  return JSON.stringify(values, (key, value) => {
    if (typeof value !== 'number') return value;
    if (!Number.isFinite(value)) throw new RangeError(`figure data: ${key} is ${value}, which JSON cannot carry`);
    return Number(value.toPrecision(BAKED_DIGITS));
  });
}
