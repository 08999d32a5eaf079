// in:   the sky option's stars ('catalog', 'procedural' or a list) and orientation, the loaded catalogue
// out:  the stars the renderer draws: { direction (renderer axes, unit), flux, temperature }
//
// The catalogue's stars are turned into the renderer's axes by the
// orientation; a user's own list is given in the renderer's axes and is never
// turned; the procedural field is a fixed list, drawn by the same points and
// filtering as the catalogue's.

import { applyMatrix, orientationMatrix, starFlux, starTemperature } from '../physics/skyFrame.js';

/** The procedural field: as many stars as the catalogue has to magnitude 6.8, in the same proportion per magnitude (≈ ×2.66 per magnitude, as stars.8.json has). */
export const PROCEDURAL_STARS = 12000;
const PROCEDURAL_FAINTEST = 7.5;
const PER_MAGNITUDE = Math.log10(2.66);

/** A small seeded generator (mulberry32), so the procedural sky is the same everywhere. */
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

let procedural = null;

/** The procedural field's stars (made once). */
export function proceduralStars() {
  if (procedural) return procedural;
  const next = random(104729);
  procedural = Array.from({ length: PROCEDURAL_STARS }, () => {
    const z = 2 * next() - 1;
    const phi = 2 * Math.PI * next();
    const rho = Math.sqrt(1 - z * z);
    const magnitude = PROCEDURAL_FAINTEST + Math.log10(1 - next()) / PER_MAGNITUDE;
    const bv = -0.3 + 2.1 * next() ** 1.5;
    return { direction: [rho * Math.cos(phi), z, rho * Math.sin(phi)], flux: starFlux(magnitude), temperature: starTemperature(bv) };
  });
  return procedural;
}

/**
 * The stars to draw for `sky` (the resolved option): the catalogue's
 * (`catalog`: decodeSky's, or null while it loads: no stars yet), the
 * procedural field, or the user's list.
 */
export function skyStars(sky, catalog) {
  if (sky.list) return sky.list; // a user's list, checked and resolved with the options (resolveSky)
  if (sky.stars === 'procedural') return proceduralStars();
  if (!catalog) return [];
  const m = orientationMatrix(sky.orientation);
  return catalog.stars.map((s) => ({ direction: applyMatrix(m, s.direction), flux: starFlux(s.magnitude), temperature: starTemperature(s.bv) }));
}
