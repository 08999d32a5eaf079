// The numbers behind the lensed-star figure (article §11): a star's light as a
// static camera passes it, by the exact lens map (src/physics/lensMap.js) and
// by the point lens, for cameras from r0 = 20 to 10⁴; baked at build time.

import { lightCurve } from '../src/physics/lensMap.js';

/** The cameras the figure offers, and the star's closest offset from the axis, in Einstein angles. */
export const LENS_RADII = Object.freeze([20, 100, 1000, 10000]);
export const CLOSEST = 0.3;
export const TIMES = Object.freeze(Array.from({ length: 61 }, (_, i) => -3 + i * 0.1));

/** { [r0]: [{ t, exact, point }] }: each camera's light curve (t in Einstein angles of sideways motion). */
export const lensedStarCurves = () => Object.fromEntries(LENS_RADII.map((r0) => [r0, lightCurve(r0, CLOSEST, TIMES)]));
