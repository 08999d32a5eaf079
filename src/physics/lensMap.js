// in:   a static camera's radius r0 and a star's angle β from the point straight behind the hole
// out:  the star's two images: where they appear and how bright, exactly; the point-lens limit
//
// The lens map of a static camera (exact.js's closed-form sweep): the ray
// leaving at α from the hole's direction reaches infinity at φ(α) from the
// camera's position vector, so a star β off the axis behind the hole has a
// primary image where φ = π − β (on its own side) and a secondary where
// φ = π + β (on the other), each magnified by μ = sin α dα / (sin β dβ)
// (footprint.js, exactMagnification). Far from the hole this tends to the
// point lens of weak-field lensing (Einstein 1936; Paczyński 1986), a source u
// Einstein angles θE = √(2 rs / r0) off the axis brightened by
// A = (u² + 2) / (u √(u² + 4)); close in the two part, and the figure of §11
// shows where. (Higher images, after whole turns round the hole, are left out:
// each is e^(−2π) ≈ 1/535 of the one before.)

import { R_HORIZON } from './constants.js';
import { exactMagnification } from './footprint.js';
import { shadowAngularRadius } from './shadow.js';

/** The Einstein angle of a source at infinity for a camera at r0, in the weak field: √(2 rs / r0). */
export const einsteinAngle = (r0) => Math.sqrt((2 * R_HORIZON) / r0);

/** The point lens's total magnification of a source u Einstein angles off the axis. */
export const pointLensMagnification = (u) => (u * u + 2) / (u * Math.sqrt(u * u + 4));

/** The point lens's two images' magnifications (u > 0): [primary, secondary] = (A ± 1) / 2. */
export const pointLensImages = (u) => {
  const A = pointLensMagnification(u);
  return [(A + 1) / 2, (A - 1) / 2];
};

/** α of the image whose ray sweeps φ (in (π/2, 2π)), bisected on the exact lens map between the shadow's edge and 90°. */
export function imageAngle(r0, phi) {
  let lo = shadowAngularRadius(r0) * (1 + 1e-12);
  let hi = Math.PI / 2;
  for (let i = 0; i < 80; i++) {
    const mid = (lo + hi) / 2;
    if (exactMagnification(r0, mid).phi > phi) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

/**
 * A star β (radians, > 0) off the axis behind the hole, seen from a static camera at r0:
 * its primary and secondary images { alpha (from the hole's direction), mu }, and their total.
 */
export function starImages(r0, beta) {
  const primary = imageAngle(r0, Math.PI - beta);
  const secondary = imageAngle(r0, Math.PI + beta);
  const images = [primary, secondary].map((alpha) => ({ alpha, mu: exactMagnification(r0, alpha).mu }));
  return { primary: images[0], secondary: images[1], total: images[0].mu + images[1].mu };
}

/** The Einstein ring's angle from the hole's direction: the image of the star straight behind (φ = π). */
export const einsteinRing = (r0) => imageAngle(r0, Math.PI);

/**
 * The light curve of a star the camera passes: the camera at r0 moves sideways
 * so that the star's offset from the axis behind the hole goes as
 * β(t) = θE √(u0² + t²), t in Einstein angles; returns [{ t, exact, point }],
 * the total magnification by the exact map and by the point lens.
 */
export function lightCurve(r0, u0, ts) {
  const thetaE = einsteinAngle(r0);
  return ts.map((t) => {
    const u = Math.hypot(u0, t);
    return { t, exact: starImages(r0, u * thetaE).total, point: pointLensMagnification(u) };
  });
}
