// Every number the article's prose quotes, computed by the physics core at
// load (and again when the parameter it depends on changes), so the text and
// the code cannot disagree. In index.html: <span data-number="name"></span>.

import { B_CRIT, DISK_DEFAULTS, ESCAPE_RADIUS, R_HORIZON } from '../physics/constants.js';
import { bentBeamingContrast } from '../physics/bentShift.js';
import { beamingContrast, dopplerSwingInclination, thinDiskPeakRadius } from '../physics/diskShift.js';
import { shadowAngularRadius } from '../physics/shadow.js';
import { dropSpeed, fallSpeed, fallingShadowAtHorizon, fallingShadowRadius, motionVelocity, movingShadowCircle } from '../physics/motion.js';
import { coordinateExcess, coordinateExcessPeak } from '../../figures/shadowSizeData.js';
import { orbitalSpeed } from '../physics/redshift.js';
import { circularOrbitEnergy, circularOrbitSpeed, kerrDiskIsco, kerrHorizons, kerrPhotonOrbitRadii, properRadialDistance } from '../physics/kerr.js';
import { kerrForwardShift } from '../physics/kerrMarch.js';
import { shadowEdge } from '../../figures/kerrShadowData.js';
import { orbitPosition } from '../physics/orbit.js';
import baked from 'virtual:figure-data';
import { IMPACT } from '../../figures/flatCurvedData.js';
import { angleBetween } from '../physics/vec3.js';
import { einsteinAngle, pointLensMagnification } from '../physics/lensMap.js';
import { RAIN_FLOOR, rainShadowRadius, rainSkyShift, rainSpeed, rainTimeLeft } from '../physics/rain.js';
import { TABLE_ROWS } from '../physics/rayTable.js';
import { COST_FRAMES, COST_SIZE, COST_SLOW_FRAMES, COST_SLOW_MS } from './measureCost.js';

const DEG = 180 / Math.PI;
const HERO_R0 = 20;

/** A value computed on first use and kept (numbers that no parameter changes, refilled at every slider step). */
const once = (compute) => {
  let value;
  return () => (value ??= compute());
};

/** The shadow seen riding the ISCO in the disk's plane, and the angles it is moved by (degrees). */
const iscoShadow = once(() => {
  const position = orbitPosition(DISK_DEFAULTS.inner, 90);
  const circle = movingShadowCircle(position, motionVelocity('orbit', position), shadowAngularRadius(DISK_DEFAULTS.inner));
  const towards = position.map((x) => -x / DISK_DEFAULTS.inner);
  return { radius: circle.radius * DEG, rest: circle.rest * DEG, centre: angleBetween(circle.centre, towards) * DEG, hole: angleBetween(circle.hole, towards) * DEG };
});
const excessPeak = once(coordinateExcessPeak);
// Bardeen's curve edge-on: 160 points, ~2 ms each, that no slider changes.
const EDGE_0998 = once(() => shadowEdge(0.998, 90));
const EDGE_0 = once(() => shadowEdge(0, 90));

/** The ISCO ring's extremes of g with the light bent, for the inclination last asked (~15 ms each). */
let bentRing = null;
const bentRingAt = (inclination) => {
  if (bentRing?.inclination !== inclination) bentRing = { inclination, ...bentBeamingContrast(DISK_DEFAULTS.inner, inclination) };
  return bentRing;
};
const bentContrast = (inclination, power) => (bentRingAt(inclination).max.g / bentRingAt(inclination).min.g) ** power;

/** 1 − E at the disk's inner edge, in percent: what gas has radiated by the time it gets there. */
const bindingAtIsco = (spin) => (100 * (1 - circularOrbitEnergy(kerrDiskIsco(spin), spin))).toFixed(1);
/** The proper radial distance between two of a spinning hole's radii in the disk's plane. */
const properBetween = (spin, from, to) => properRadialDistance(from(spin), to(spin), spin).toFixed(2);
const horizonOf = (spin) => kerrHorizons(spin).outer;
const photonWith = (spin) => kerrPhotonOrbitRadii(spin).prograde;

/** name → (state) → the text shown. */
export const NUMBERS = {
  'bc-over-horizon': () => (B_CRIT / R_HORIZON).toFixed(1),
  'escape-radius': () => String(ESCAPE_RADIUS),
  'seed-shadow-excess': () => (100 * coordinateExcess(HERO_R0)).toFixed(1),
  'seed-shadow-excess-peak': () => (100 * excessPeak().excess).toFixed(1),
  'seed-shadow-excess-peak-r': () => excessPeak().r0.toFixed(1),
  'seed-shadow-deficit-12': () => (-100 * coordinateExcess(1.2)).toFixed(0),
  'shadow-20-degrees': () => (shadowAngularRadius(HERO_R0) * DEG).toFixed(2),
  'peak-radius': () => thinDiskPeakRadius(DISK_DEFAULTS.inner).toFixed(1),
  'contrast-edge-on': () => beamingContrast(DISK_DEFAULTS.inner, 90).toFixed(0),
  'map-inclination': (state) => String(state.inclination),
  'orbit-speed-isco': () => orbitalSpeed(DISK_DEFAULTS.inner).toFixed(2),
  'doppler-swing-inclination': () => dopplerSwingInclination(DISK_DEFAULTS.inner).toFixed(1),
  'orbit-shadow-radius': () => iscoShadow().radius.toFixed(1),
  'orbit-shadow-rest': () => iscoShadow().rest.toFixed(0),
  'orbit-shadow-centre': () => iscoShadow().centre.toFixed(1),
  'orbit-hole-ahead': () => iscoShadow().hole.toFixed(0),
  'flat-curved-b': () => IMPACT.toFixed(1),
  'ray-table-rays': () => String(2 * TABLE_ROWS), // the ray table's rows: one marched path each
  'cost-size': () => `${COST_SIZE.width}×${COST_SIZE.height}`, // Figure 9's measurement (src/page/measureCost.js)
  'cost-frames': () => String(COST_FRAMES),
  'cost-slow-frames': () => String(COST_SLOW_FRAMES),
  'cost-slow-ms': () => String(COST_SLOW_MS),
  'flat-curved-b-over-bc': () => (IMPACT / B_CRIT).toFixed(2),
  'flat-curved-deflection': () => (baked.flatCurved.deflection * DEG).toFixed(0), // both computed at build time (figures/baked.js)
  'fall-speed-3': () => fallSpeed(DISK_DEFAULTS.inner).toFixed(2),
  'fall-speed-20': () => fallSpeed(HERO_R0).toFixed(2),
  'catalog-stars': () => baked.catalogStars.toLocaleString('en-GB').replace(/,/g, ' '),
  'einstein-ring-20': () => (baked.einsteinRing20 * DEG).toFixed(1),
  'einstein-angle-20': () => (einsteinAngle(HERO_R0) * DEG).toFixed(1),
  'lens-u1-20': () => baked.lensU1.toFixed(3),
  'lens-u1-point': () => pointLensMagnification(1).toFixed(3),
  'lens-part-1000': () => (100 * Math.abs(baked.lensU1At1000 / pointLensMagnification(1) - 1)).toFixed(1),
  'drop-speed-3': () => dropSpeed(DISK_DEFAULTS.inner, HERO_R0).toFixed(2),
  'fall-shadow-3-rest': () => (shadowAngularRadius(DISK_DEFAULTS.inner) * DEG).toFixed(0),
  'fall-shadow-3': () => (fallingShadowRadius(DISK_DEFAULTS.inner) * DEG).toFixed(0),
  'fall-shadow-12-rest': () => (shadowAngularRadius(1.2) * DEG).toFixed(0),
  'fall-shadow-12': () => (fallingShadowRadius(1.2) * DEG).toFixed(0),
  'fall-shadow-20': () => (fallingShadowRadius(HERO_R0) * DEG).toFixed(1),
  'fall-shadow-20-rest': () => (shadowAngularRadius(HERO_R0) * DEG).toFixed(1),
  'fall-shadow-horizon': () => (fallingShadowAtHorizon() * DEG).toFixed(1),
  // §8, through the horizon (rain.js): the black cap, the sky overhead, the river's speed and the time left.
  'rain-floor': () => String(RAIN_FLOOR),
  'rain-cap-half': () => (rainShadowRadius(0.5) * DEG).toFixed(1),
  'rain-cap-floor': () => (rainShadowRadius(RAIN_FLOOR) * DEG).toFixed(1),
  'rain-speed-floor': () => rainSpeed(RAIN_FLOOR).toFixed(1),
  'rain-overhead-horizon': () => rainSkyShift(R_HORIZON, Math.PI).toFixed(2),
  'rain-overhead-floor': () => rainSkyShift(RAIN_FLOOR, Math.PI).toFixed(2),
  'rain-time-horizon': () => rainTimeLeft(R_HORIZON).toFixed(2),
  'rain-edge-shift-half': () => rainSkyShift(0.5, rainShadowRadius(0.5)).toFixed(1),
  // With the renderer's bent rays (bentShift.js), and along straight paths as Figure 15 draws them.
  'contrast-map': (state) => bentContrast(state.inclination, 3).toFixed(1),
  'contrast-map-bolometric': (state) => bentContrast(state.inclination, 4).toFixed(0),
  'contrast-map-straight': (state) => beamingContrast(DISK_DEFAULTS.inner, state.inclination).toFixed(1),
  'contrast-map-bolometric-straight': (state) => beamingContrast(DISK_DEFAULTS.inner, state.inclination, 4).toFixed(0),
  'contrast-edge-on-bent-offset': () => (baked.edgeOnBent.max.phi - 180).toFixed(0),
  // A spinning hole (§9), at the spins the text names.
  'kerr-horizon-0998': () => kerrHorizons(0.998).outer.toFixed(2),
  'kerr-isco-09': () => kerrDiskIsco(0.9).toFixed(2),
  'kerr-isco-0998': () => kerrDiskIsco(0.998).toFixed(2),
  'kerr-isco-against-0998': () => kerrDiskIsco(-0.998).toFixed(2),
  'kerr-photon-with-0998': () => kerrPhotonOrbitRadii(0.998).prograde.toFixed(2),
  'kerr-photon-against-0998': () => kerrPhotonOrbitRadii(0.998).retrograde.toFixed(2),
  'kerr-isco-speed-09': () => circularOrbitSpeed(kerrDiskIsco(0.9), 0.9).toFixed(2),
  'kerr-isco-speed-0998': () => circularOrbitSpeed(kerrDiskIsco(0.998), 0.998).toFixed(2),
  'kerr-forward-g-0': () => kerrForwardShift(DISK_DEFAULTS.inner, 0).toFixed(2),
  'kerr-forward-g-09': () => kerrForwardShift(kerrDiskIsco(0.9), 0.9).toFixed(2),
  'kerr-forward-g-0998': () => kerrForwardShift(kerrDiskIsco(0.998), 0.998).toFixed(2),
  'kerr-shadow-left-0998': () => EDGE_0998().left.toFixed(2),
  'kerr-shadow-right-0998': () => EDGE_0998().right.toFixed(2),
  'kerr-shadow-shift-0998': () => EDGE_0998().shift.toFixed(2),
  'kerr-shadow-radius-0': () => EDGE_0().right.toFixed(2),
  'kerr-binding-0': () => bindingAtIsco(0),
  'kerr-binding-09': () => bindingAtIsco(0.9),
  'kerr-binding-0998': () => bindingAtIsco(0.998),
  'kerr-binding-against-0998': () => bindingAtIsco(-0.998),
  'kerr-proper-horizon-photon-0998': () => properBetween(0.998, horizonOf, photonWith),
  'kerr-proper-photon-isco-0998': () => properBetween(0.998, photonWith, kerrDiskIsco),
  'proper-distance-12': () => properRadialDistance(R_HORIZON, 12).toFixed(1),
};

/** Fills every [data-number] under `root`; an unknown name is an error, not a blank. */
export function fillNumbers(state, root = document) {
  for (const el of root.querySelectorAll('[data-number]')) {
    const compute = NUMBERS[el.dataset.number];
    if (!compute) throw new Error(`data-number="${el.dataset.number}": no such number in src/page/numbers.js`);
    el.textContent = compute(state);
  }
}
