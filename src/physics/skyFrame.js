// in:   a star's magnitude and B−V, the sky option's orientation
// out:  its flux and temperature; the rotation from the catalogue's axes to the renderer's
// twin: the star records shaders/stars.glsl reads (src/gl/textures/skyTextures.js uploads them)
//
// The real sky's frame and photometry, one statement of each:
// - the catalogue's axes are equatorial (J2000: x towards right ascension 0h,
//   y towards 6h, z the north celestial pole), the renderer's y is the disk's
//   axis; `orientation` says how one sits in the other;
// - a star's flux is 10^(−0.4 (m − STAR_MAGNITUDE_UNIT)) in the renderer's
//   linear units (the sum over its image's pixels at exposure 1, unlensed), so
//   that the ratio of two stars' light is the one their magnitudes give;
// - its colour is a blackbody's at the temperature its B−V gives
//   (Ballesteros 2012), through the Planck code the disk's gas uses, so a
//   moving camera's Doppler and gravitational shift act on it as on the gas.

import { CAMERA_DEFAULTS } from './camera.js';
import { normalize } from './vec3.js';

/** The magnitude whose star's flux is 1 (the page's exposure 1 shows magnitude 8 faintly and saturates above 1). */
export const STAR_MAGNITUDE_UNIT = 4;
/** B−V of a star the catalogue has none for: the Sun's. */
export const SOLAR_BV = 0.65;

export const starFlux = (magnitude) => 10 ** (-0.4 * (magnitude - STAR_MAGNITUDE_UNIT));

/** Ballesteros (2012, EPL 97, 34008): T = 4600 K (1/(0.92 B−V + 1.7) + 1/(0.92 B−V + 0.62)). */
export function starTemperature(bv) {
  const c = bv ?? SOLAR_BV;
  return 4600 * (1 / (0.92 * c + 1.7) + 1 / (0.92 * c + 0.62));
}

/**
 * Equatorial (ICRS, J2000) → galactic axes (x towards the galactic centre, z
 * the north galactic pole): the matrix of the Hipparcos catalogue's
 * introduction (ESA 1997, vol. 1, §1.5.3), rows the galactic axes.
 */
export const EQUATORIAL_TO_GALACTIC = Object.freeze([
  [-0.0548755604, -0.8734370902, -0.4838350155],
  [0.4941094279, -0.44482963, 0.7469822445],
  [-0.867666149, -0.1980763734, 0.4559837762],
]);

/** 'equatorial': the north celestial pole along +y, right ascension 0h along +x (so 6h along −z: a rotation, not a mirror). */
const EQUATORIAL = Object.freeze([
  [1, 0, 0],
  [0, 0, 1],
  [0, -1, 0],
]);

export const SKY_ORIENTATIONS = Object.freeze(['galactic', 'equatorial']);

const multiply = (a, b) => a.map((row) => [0, 1, 2].map((j) => row[0] * b[0][j] + row[1] * b[1][j] + row[2] * b[2][j]));
export const transpose = (m) => [0, 1, 2].map((i) => [m[0][i], m[1][i], m[2][i]]);
export const applyMatrix = (m, v) => m.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);

/**
 * 'galactic': the galactic plane is the disk's plane, its north pole +y, and
 * the galactic centre straight behind the hole as the default camera sees it
 * (at that camera's azimuth, on the plane): galactic x → that direction, z → +y,
 * y → +y × it.
 */
function galacticOrientation() {
  const [px, , pz] = CAMERA_DEFAULTS.position;
  const n = Math.hypot(px, pz);
  const centre = [-px / n, 0, -pz / n];
  const side = [-centre[2], 0, centre[0]]; // +y × centre
  const galacticToRenderer = transpose([centre, side, [0, 1, 0]]);
  return multiply(galacticToRenderer, EQUATORIAL_TO_GALACTIC);
}

/**
 * The sky option's orientation ('galactic', 'equatorial' or a 3×3 rotation
 * given as three rows, renderer = M · equatorial) → that rotation, checked.
 */
export function orientationMatrix(orientation = 'galactic') {
  if (orientation === 'galactic') return galacticOrientation();
  if (orientation === 'equatorial') return EQUATORIAL.map((row) => [...row]);
  if (!Array.isArray(orientation) || orientation.length !== 3 || !orientation.every((row) => Array.isArray(row) && row.length === 3 && row.every(Number.isFinite))) {
    throw new TypeError(`sky.orientation: expected 'galactic', 'equatorial' or a 3×3 rotation (three rows of three finite numbers), got ${JSON.stringify(orientation)}`);
  }
  const product = multiply(orientation, transpose(orientation));
  const error = Math.max(...product.flatMap((row, i) => row.map((x, j) => Math.abs(x - (i === j ? 1 : 0)))));
  const det = orientation[0][0] * (orientation[1][1] * orientation[2][2] - orientation[1][2] * orientation[2][1])
    - orientation[0][1] * (orientation[1][0] * orientation[2][2] - orientation[1][2] * orientation[2][0])
    + orientation[0][2] * (orientation[1][0] * orientation[2][1] - orientation[1][1] * orientation[2][0]);
  if (error > 1e-6 || det < 0) throw new RangeError(`sky.orientation: a 3×3 rotation must be orthonormal with determinant +1 (M·Mᵀ is off the identity by ${error.toPrecision(3)}, det ${det.toPrecision(6)})`);
  return orientation.map((row) => [...row]);
}

/** The catalogue's equatorial direction of right ascension `ra` and declination `dec` (radians). */
export function equatorialDirection(ra, dec) {
  return [Math.cos(dec) * Math.cos(ra), Math.cos(dec) * Math.sin(ra), Math.sin(dec)];
}

/** The rotation from the renderer's axes to the Milky Way cube map's (src/sky/catalog.js: equatorial x, z → y, y → −z), for the shader. */
export const rendererToCube = (orientation) => multiply(EQUATORIAL, transpose(orientationMatrix(orientation)));

/** One star of a user's list, checked: { direction (any length but zero), magnitude, temperature (K) }. */
function userStar(star, i) {
  const where = `sky.stars[${i}]`;
  if (star === null || typeof star !== 'object') throw new TypeError(`${where}: expected { direction, magnitude, temperature }, got ${JSON.stringify(star)}`);
  const { direction, magnitude, temperature } = star;
  if (!Array.isArray(direction) || direction.length !== 3 || !direction.every(Number.isFinite)) throw new TypeError(`${where}.direction: expected three finite numbers, got ${JSON.stringify(direction)}`);
  if (Math.hypot(...direction) === 0) throw new RangeError(`${where}.direction: must not be the zero vector`);
  if (typeof magnitude !== 'number' || !Number.isFinite(magnitude)) throw new TypeError(`${where}.magnitude: expected a finite number, got ${String(magnitude)}`);
  if (typeof temperature !== 'number' || !(temperature > 0) || !Number.isFinite(temperature)) throw new RangeError(`${where}.temperature: expected a temperature in kelvin (> 0), got ${String(temperature)}`);
  return { direction: normalize(direction), flux: starFlux(magnitude), temperature };
}

/** Checks a user's list (throws the named error of its first bad star); returns it resolved. */
export const userStars = (list) => list.map(userStar);

export const SKY_STARS = Object.freeze(['catalog', 'procedural']);
export const SKY_GALAXIES = Object.freeze(['catalog', 'procedural']);
export const SKY_DEFAULTS = Object.freeze({ stars: 'catalog', galaxy: 'catalog', orientation: 'galactic' });

/**
 * The sky option (merged over SKY_DEFAULTS), checked: a named error for an
 * unknown name, a bad star of a list, or an orientation that is no rotation.
 * Returns { stars, galaxy, orientation, starsKey, list }: list is a user's
 * stars resolved (unit directions, fluxes), or null; starsKey says which stars
 * these are (a list by its content), so that the renderer rebuilds their
 * textures only when it changes.
 */
export function resolveSky(sky) {
  const { stars, galaxy, orientation } = sky;
  if (typeof orientation === 'string' && !SKY_ORIENTATIONS.includes(orientation)) {
    throw new RangeError(`sky.orientation: unknown value "${orientation}"; expected 'galactic', 'equatorial' or a 3×3 rotation`);
  }
  let starsKey;
  let list = null;
  if (Array.isArray(stars)) {
    list = userStars(stars);
    starsKey = `list:${JSON.stringify(list)}`;
  } else if (SKY_STARS.includes(stars)) {
    starsKey = stars === 'catalog' ? `catalog:${JSON.stringify(orientationMatrix(orientation))}` : 'procedural';
  } else {
    throw new RangeError(`sky.stars: unknown value ${JSON.stringify(stars)}; expected 'catalog', 'procedural' or a list of { direction, magnitude, temperature }`);
  }
  if (!SKY_GALAXIES.includes(galaxy)) throw new RangeError(`sky.galaxy: unknown value ${JSON.stringify(galaxy)}; expected 'catalog' or 'procedural'`);
  orientationMatrix(orientation);
  return { stars, galaxy, orientation, starsKey, list };
}
