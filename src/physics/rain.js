// in:   the rain camera's position (0 < r, inside the horizon too) and a pixel's direction in its own frame
// out:  the ray's coordinate direction for the plane march, its E and b, the camera's factor, and whether it is dark
// twin: shaders/rain.glsl
//
// The rain observer: the 'fall' camera, falling from rest at infinity. In
// Painlevé–Gullstrand coordinates (the "river" of Hamilton & Lisle 2008,
// Am. J. Phys. 76, 519)
//   ds² = −dt² + (dr + v dt)² + r² dΩ²,  v = √(rs/r),
// space is flat and flows inwards at v, faster than light inside the
// horizon; the rain observer rides the flow, and its frame (e_t = ∂t − v ∂r,
// e_r = ∂r, and the two angular units) is regular at r = rs. A photon that
// reaches it from the direction n (unit, in its frame; n_r = n·r̂, n⊥ = |n −
// n_r r̂|) with energy ε there has p = ε(e_t − n), so
//   E = −p_t = ε (1 + v n_r),  L = ε r n⊥,  b = L/E = r n⊥ / (1 + v n_r),
// and p^r = −ε (v + n_r): traced back from the camera the ray moves outwards
// where v + n_r > 0. The orbit equation (du/dφ)² = 1/b² − u² + u³ is the same
// inside as outside, so the plane march takes the ray from its start.
//
// Which pixels see our sky. Inside the horizon r falls along every light ray
// toward the future, so traced back each ray rises. With E < 0 it rose from
// the other exterior of the eternal hole; with b > bc it turned round outside
// the horizon below the photon sphere and came, earlier, out of the white
// hole. A hole made by collapse has neither (the collapsing star is there
// instead), so those pixels are black; b > bc is the march's own horizon fate
// (u climbs back through 1), E ≤ 0 is decided here. The black region is a cap
// round the inward direction: E ≤ 0 where cos ψ ≥ 1/v (ψ from the inward
// direction), and at its edge b = bc: rainShadowRadius.
//
// The camera's factor ν_camera/ν_∞ = ε/E = 1/(1 + v n_r) for every pixel, the
// sky's shift (skyShift). Outside it is split as the static camera's is:
// 1/√(1 − rs/r) is the gravitational part (observerFactorInv) and the rest
// the motion's (the Doppler part); inside, where no one hovers, all of it is
// the motion's.

import { B_CRIT, R_HORIZON, R_PHOTON } from './constants.js';
import { addScaled, dot, length, normalize, scale } from './vec3.js';

/** The rain camera goes down to a twentieth of the horizon's radius (v ≈ 4.5 there), no further. */
export const RAIN_FLOOR = 0.05 * R_HORIZON;

/**
 * A camera option is the rain camera: motion 'fall' with no velocity of its
 * own, on the static camera model (whose pixels the rain frame reads; the
 * test-only Kerr march at rest keeps its ZAMO).
 */
export const isRainCamera = (camera, model = 'static') =>
  camera.motion === 'fall' && (camera.velocity === undefined || camera.velocity === null) && model === 'static';

/** r is on the rain camera's path: at or above RAIN_FLOOR (a rounding of it, as orbitPosition(0.05, …) gives, included). */
export const onRainPath = (r) => r >= RAIN_FLOOR * (1 - 1e-12);

/** The river's speed at r, √(rs/r): the rain observer's through the flat space of these coordinates. */
export const rainSpeed = (r) => Math.sqrt(R_HORIZON / r);

/** Proper time the rain observer at r has left until r = 0: (2/3) r^{3/2} (rs/c). */
export const rainTimeLeft = (r) => (2 / 3) * (r / R_HORIZON) ** 1.5;

/** The share of the camera's factor the gravitational switch holds: 1/√(1 − rs/r) outside, 1 inside (no one hovers there). */
export const rainObserverFactorInv = (r) => (r > R_HORIZON ? 1 / Math.sqrt(1 - R_HORIZON / r) : 1);

/**
 * The ray a rain camera at `position` receives from `n` (unit, its own
 * frame). Returns { direction (the coordinate direction at the camera, unit,
 * as the plane march takes it; the radial one where n⊥ = 0), energy (E/ε),
 * b (L/E; Infinity where E ≤ 0), invB2 (1/b², for the march: inside the
 * horizon the direction's own 1/b² = w² + u² − u³ is a difference of numbers
 * thousands of times larger), outward (traced back it rises), shift
 * (ν_camera/ν_∞ = ε/E), dark (E ≤ 0: it comes from no region a collapsed
 * hole has) }.
 */
export function rainRay(position, n) {
  const r = length(position);
  const rhat = scale(position, 1 / r);
  const v = rainSpeed(r);
  const nr = dot(n, rhat);
  const t = addScaled(n, rhat, -nr); // the tangential part, |t| = n⊥
  const energy = 1 + v * nr;
  const outward = v + nr > 0;
  if (!(energy > 0)) return { direction: rhat, energy, b: Infinity, invB2: 0, outward, shift: Infinity, dark: true };
  const b = (r * length(t)) / energy;
  const invB2 = (energy / r) ** 2 / dot(t, t); // 1/b², as the march takes it (Infinity on a radius, which it marches as one)
  // dr : r dφ = √(r² − b²(1 − rs/r)) : b, written as b·t̂ = (r/E)·t so that b = 0 needs no division.
  const radial = Math.sqrt(Math.max(0, r * r - b * b * (1 - R_HORIZON / r)));
  const direction = normalize(addScaled(scale(rhat, outward ? radial : -radial), t, r / energy));
  return { direction, energy, b, invB2, outward, shift: 1 / energy, dark: false };
}

/**
 * The angular radius, from the inward direction, of what the rain camera at
 * r sees black (closed form, inside the horizon and out): the pixels whose
 * b = r sin ψ / (1 − v cos ψ) equals bc. With R = √(r² + bc² v²) and
 * δ = atan2(bc v, r), r sin ψ + bc v cos ψ = R sin(ψ + δ) = bc: below the
 * photon sphere the edge is the root where b falls through bc outwards,
 * ψ = π − δ − asin(bc/R); above it the rays inside the edge fall in, and the
 * edge is the other root, asin(bc/R) − δ. At the horizon it is 2 atan(rs/bc)
 * (42.1°), fallingShadowAtHorizon in motion.js; at r → 0 it tends to 90°.
 */
export function rainShadowRadius(r) {
  if (!(r > 0)) throw new RangeError(`rainShadowRadius: needs r > 0, got ${r}`);
  const v = rainSpeed(r);
  const bigR = Math.hypot(r, B_CRIT * v);
  const delta = Math.atan2(B_CRIT * v, r);
  const root = Math.asin(B_CRIT / bigR);
  return r <= R_PHOTON ? Math.PI - delta - root : root - delta;
}

/** ν_camera/ν_∞ for sky light reaching the rain camera at r from ψ (rad) off the inward direction: 1/(1 − v cos ψ). */
export const rainSkyShift = (r, psi) => 1 / (1 - rainSpeed(r) * Math.cos(psi));
