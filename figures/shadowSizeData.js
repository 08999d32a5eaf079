// The numbers behind the shadow-size figure (article §3): the shadow's angular
// radius against the camera's radius for the two camera models, from the
// physics core's shadowAngularRadius (Synge's exact formula for the static
// camera; the flat-embedding angle for the coordinate one).

import { shadowAngularRadius } from '../src/physics/shadow.js';

export const R0_RANGE = Object.freeze([1.05, 300]);
const DEG = 180 / Math.PI;

/** { static, coordinate }: [{ r0, degrees }] on a log grid of camera radii. */
export function shadowCurves(count = 120) {
  const [lo, hi] = R0_RANGE;
  const radii = Array.from({ length: count }, (_, k) => lo * (hi / lo) ** (k / (count - 1)));
  const curve = (model) => radii.map((r0) => ({ r0, degrees: shadowAngularRadius(r0, model) * DEG }));
  return { static: curve('static'), coordinate: curve('coordinate') };
}

/** The coordinate camera's shadow against the static one's at r0: the ratio of angular radii, minus one. */
export const coordinateExcess = (r0) => shadowAngularRadius(r0, 'coordinate') / shadowAngularRadius(r0, 'static') - 1;

/**
 * Where the coordinate camera's shadow is widest against the static one's, outside the photon
 * sphere (inside it both take ψ → π − ψ, and at it both are 90°): { r0, excess }, by
 * golden-section search on (1.5, 20), where the excess has its one maximum.
 */
export function coordinateExcessPeak() {
  const phi = (Math.sqrt(5) - 1) / 2;
  let [a, b] = [1.5, 20];
  for (let i = 0; i < 80; i++) {
    const c = b - phi * (b - a);
    const d = a + phi * (b - a);
    if (coordinateExcess(c) > coordinateExcess(d)) b = d;
    else a = c;
  }
  const r0 = (a + b) / 2;
  return { r0, excess: coordinateExcess(r0) };
}
