// A spinning (Kerr) hole's closed forms, the groundwork of the spin option:
// horizons, the innermost stable circular orbit and the circular
// photon orbits in the disk's plane (Bardeen, Press & Teukolsky 1972), the
// locally non-rotating (ZAMO) observer, circular orbits, and the shadow's
// edge, Bardeen's (1973) critical curve of spherical photon orbits.
//
// Units rs = 2M = 1 (M = 1/2). spin = a/M in (−1, 1), a = spin·M, signed: the
// spin axis is +y, the disk's gas always orbits with angular momentum along
// +y, so a negative spin is a hole turning against the disk. Boyer–Lindquist
// coordinates (t, r, θ, φ), θ from +y; φ grows from +x towards −z (the
// renderer's frame, as tests/fixtures/kerr-oracle.json's README states).

import { MASS } from './constants.js';

const M = MASS;

function checkSpin(spin) {
  if (typeof spin !== 'number' || !Number.isFinite(spin)) throw new TypeError(`spin: expected a finite number, got ${String(spin)}`);
  if (!(spin > -1 && spin < 1)) throw new RangeError(`spin: must lie in (-1, 1), got ${spin}`);
  return spin * M;
}

/** The outer and inner horizons, r± = M ± √(M² − a²). */
export function kerrHorizons(spin) {
  const a = checkSpin(spin);
  const root = Math.sqrt(M * M - a * a);
  return { outer: M + root, inner: M - root };
}

/** BPT eq. 2.21 for |spin|: { prograde, retrograde } ISCO radii (orbits with and against the hole's turning). */
export function kerrIscoRadii(spin) {
  checkSpin(spin);
  const s = Math.abs(spin);
  const z1 = 1 + Math.cbrt(1 - s * s) * (Math.cbrt(1 + s) + Math.cbrt(1 - s));
  const z2 = Math.sqrt(3 * s * s + z1 * z1);
  const root = Math.sqrt((3 - z1) * (3 + z1 + 2 * z2));
  return { prograde: M * (3 + z2 - root), retrograde: M * (3 + z2 + root) };
}

/** The disk's inner edge: its gas orbits along +y, with the hole for spin ≥ 0 and against it below. */
export function kerrDiskIsco(spin) {
  const radii = kerrIscoRadii(spin);
  return spin >= 0 ? radii.prograde : radii.retrograde;
}

/** BPT eq. 2.18 for |spin|: the circular photon orbits in the equatorial plane, { prograde, retrograde }. */
export function kerrPhotonOrbitRadii(spin) {
  checkSpin(spin);
  const s = Math.abs(spin);
  const orbit = (sign) => 2 * M * (1 + Math.cos((2 / 3) * Math.acos(-sign * s)));
  return { prograde: orbit(1), retrograde: orbit(-1) };
}

/** Σ, Δ and A at (r, θ). */
export function kerrMetricFunctions(r, theta, spin) {
  const a = checkSpin(spin);
  const cos = Math.cos(theta);
  const sin = Math.sin(theta);
  const delta = r * r - 2 * M * r + a * a;
  return { sigma: r * r + a * a * cos * cos, delta, A: (r * r + a * a) ** 2 - a * a * delta * sin * sin };
}

/**
 * The ZAMO (locally non-rotating observer) at (r, θ): its frame-dragging
 * angular velocity ω = 2Mar/A, the circumferential radius ϖ = √(A/Σ) sin θ
 * and the lapse α = √(ΣΔ/A). At spin 0 it is the static observer.
 */
export function zamo(r, theta, spin) {
  const a = spin * M;
  const { sigma, delta, A } = kerrMetricFunctions(r, theta, spin);
  if (!(delta > 0)) throw new RangeError(`zamo: r = ${r} is not outside the outer horizon (${kerrHorizons(spin).outer})`);
  return { omega: (2 * M * a * r) / A, varpi: Math.sqrt(A / sigma) * Math.sin(theta), alpha: Math.sqrt((sigma * delta) / A) };
}

/** Ω of a circular equatorial orbit with angular momentum along +y, √M / (r^{3/2} + a√M) for signed a. */
export function keplerOmega(r, spin) {
  const a = checkSpin(spin);
  return Math.sqrt(M) / (r ** 1.5 + a * Math.sqrt(M));
}

/** Bardeen's (ξ, η) = (L_z/E, Q/E²) of the spherical photon orbit at radius r (spin ≠ 0). */
export function sphericalPhotonOrbit(r, spin) {
  const a = checkSpin(spin);
  if (a === 0) throw new RangeError('sphericalPhotonOrbit: at spin 0 every photon orbit is at r = 1.5 (ξ, η are not functions of r)');
  const xi = -(r ** 3 - 3 * M * r * r + a * a * r + a * a * M) / (a * (r - M));
  const eta = -(r ** 3 * (r ** 3 - 6 * M * r * r + 9 * M * M * r - 4 * a * a * M)) / (a * a * (r - M) ** 2);
  return { xi, eta };
}

/** β² on the screen of a far observer at inclination θo for the photon orbit at r: η + a² cos²θo − ξ² cot²θo. */
function betaSquared(r, spin, thetaO) {
  const a = spin * M;
  const { xi, eta } = sphericalPhotonOrbit(r, spin);
  const cot = Math.cos(thetaO) / Math.sin(thetaO);
  return eta + a * a * Math.cos(thetaO) ** 2 - xi * xi * cot * cot;
}

/**
 * The radii [r_lo, r_hi] of the photon shell a far observer at θo sees
 * (β² ≥ 0); r_lo is the end of the orbits that turn with the hole. β² depends
 * on a² alone, so the shell is the same for ±spin.
 */
export function visiblePhotonShell(spin, thetaO) {
  checkSpin(spin);
  if (spin === 0) return [3 * M, 3 * M];
  const s = Math.abs(spin);
  const { prograde, retrograde } = kerrPhotonOrbitRadii(s);
  const f = (r) => betaSquared(r, s, thetaO);
  // β² is positive inside the shell and at most 0 at the equatorial orbits; find its peak, then each root.
  let peak = prograde;
  const scan = 64;
  for (let i = 1; i < scan; i++) {
    const r = prograde + ((retrograde - prograde) * i) / scan;
    if (f(r) > f(peak)) peak = r;
  }
  const root = (outsideEnd) => {
    if (f(outsideEnd) >= 0) return outsideEnd; // edge-on: the equatorial orbits themselves
    let out = outsideEnd;
    let inn = peak;
    for (let i = 0; i < 200 && Math.abs(out - inn) > 1e-16 * peak; i++) {
      const mid = 0.5 * (out + inn);
      if (f(mid) >= 0) inn = mid;
      else out = mid;
    }
    return inn;
  };
  return [root(prograde), root(retrograde)];
}

/**
 * Bardeen's critical curve, the edge of the shadow for an observer at
 * infinity and inclination θo (radians from +y), as `points` screen points
 * { alpha, beta, r, psi }: α = −ξ / sin θo (right, along e_φ), β = ±√β² (up, +y),
 * r_p = r_lo + (r_hi − r_lo)(1 − cos ψ)/2 over ψ ∈ [0, 2π), β ≥ 0 for ψ ≤ π.
 * In units of rs; at spin 0 the circle of radius bc = 3√3 M.
 */
export function criticalCurve(spin, thetaO, points = 64) {
  checkSpin(spin);
  if (!(thetaO > 0 && thetaO < Math.PI)) throw new RangeError(`criticalCurve: the inclination must lie in (0, π), got ${thetaO}`);
  const curve = [];
  if (spin === 0) {
    const bc = 3 * Math.sqrt(3) * M;
    for (let i = 0; i < points; i++) {
      const psi = (2 * Math.PI * i) / points;
      curve.push({ alpha: -bc * Math.cos(psi), beta: bc * Math.sin(psi), r: 3 * M, psi });
    }
    return curve;
  }
  // ψ = 0 at r_lo, the orbits that turn with the hole: on the left for spin > 0 (α < 0, where the
  // disk's gas comes towards a camera looking along −ẑ), on the right when the hole turns against the disk.
  const [lo, hi] = visiblePhotonShell(spin, thetaO);
  for (let i = 0; i < points; i++) {
    const psi = (2 * Math.PI * i) / points;
    const r = lo + ((hi - lo) * (1 - Math.cos(psi))) / 2;
    const { xi } = sphericalPhotonOrbit(r, spin);
    const beta2 = Math.max(0, betaSquared(r, spin, thetaO));
    curve.push({ alpha: -xi / Math.sin(thetaO), beta: (psi <= Math.PI ? 1 : -1) * Math.sqrt(beta2), r, psi });
  }
  return curve;
}

// The Boyer–Lindquist ↔ renderer mapping, stated once (the oracle's
// convention): a renderer point (x, y, z) is the flat oblate-spheroidal
// embedding x = √(r²+a²) sinθ cosφ, y = r cosθ, z = −√(r²+a²) sinθ sinφ of
// (r, θ, φ); far away it is the spherical one, so directions at infinity are
// (sinθ cosφ, cosθ, −sinθ sinφ). The disk's gas, in the plane θ = π/2, is
// drawn at BL radius r: its texture and temperature are functions of r.

/** (r, θ, φ) of the renderer point `position` for `spin` (inverts the embedding above). */
export function boyerLindquist(position, spin) {
  const a = checkSpin(spin);
  const [x, y, z] = position;
  const b = x * x + y * y + z * z - a * a;
  const r = Math.sqrt(0.5 * (b + Math.sqrt(b * b + 4 * a * a * y * y)));
  const theta = Math.acos(Math.min(1, Math.max(-1, y / r)));
  return { r, theta, phi: x === 0 && z === 0 ? 0 : Math.atan2(-z, x) };
}

/** The renderer point of (r, θ, φ). */
export function renderPoint(r, theta, phi, spin) {
  const a = checkSpin(spin);
  const rho = Math.sqrt(r * r + a * a) * Math.sin(theta);
  return [rho * Math.cos(phi), r * Math.cos(theta), -rho * Math.sin(phi)];
}

/** The unit vector of the BL direction (θ, φ) at infinity (also each direction's ê_r). */
export const skyDirection = (theta, phi) => [Math.sin(theta) * Math.cos(phi), Math.cos(theta), -Math.sin(theta) * Math.sin(phi)];

/**
 * The ZAMO's spatial axes at (θ, φ) drawn in the renderer's flat frame: ê_r,
 * ê_θ (towards +θ: "down" at the equator) and ê_φ (towards +φ: −z at φ = 0).
 * A camera's pixel direction, measured in this frame, has the tetrad
 * components n = (n·ê_r, n·ê_θ, n·ê_φ); at spin 0 this is the static camera.
 */
export function zamoAxes(theta, phi) {
  const [st, ct, sp, cp] = [Math.sin(theta), Math.cos(theta), Math.sin(phi), Math.cos(phi)];
  return { r: [st * cp, ct, -st * sp], theta: [ct * cp, -st, -ct * sp], phi: [-sp, 0, -cp] };
}

/** A direction in the renderer's frame → its ZAMO tetrad components (n·ê_r, n·ê_θ, n·ê_φ), `axes` from zamoAxes. */
export const toTetrad = (axes, d) => [axes.r, axes.theta, axes.phi].map((e) => e[0] * d[0] + e[1] * d[1] + e[2] * d[2]);

/** Tetrad components (n_r, n_θ, n_φ) → the direction in the renderer's frame. */
export const fromTetrad = (axes, [nr, nt, np]) => [0, 1, 2].map((i) => nr * axes.r[i] + nt * axes.theta[i] + np * axes.phi[i]);

/**
 * The speed v (in c) of gas on the circular equatorial orbit at r (angular
 * momentum along +y) through the ZAMO's frame there, ϖ(Ω − ω)/α; at spin 0
 * the static observer's √(M/(r − 2M)).
 */
export function circularOrbitSpeed(r, spin) {
  const { omega, varpi, alpha } = zamo(r, Math.PI / 2, spin);
  return (varpi * (keplerOmega(r, spin) - omega)) / alpha;
}

/**
 * The energy per unit rest mass of gas on the circular equatorial orbit at r
 * with angular momentum along +y (BPT eq. 2.12, a signed: negative against
 * the hole): E = (r^{3/2} − 2M r^{1/2} + a M^{1/2}) / [r^{3/4} (r^{3/2} − 3M r^{1/2} + 2a M^{1/2})^{1/2}].
 * Gas that spirals in through the disk has radiated 1 − E by the time it
 * reaches the orbit at r: at the ISCO, the disk's efficiency.
 */
export function circularOrbitEnergy(r, spin) {
  const a = checkSpin(spin);
  const s = Math.sqrt(r);
  const m = Math.sqrt(M);
  return (r * s - 2 * M * s + a * m) / (r ** 0.75 * Math.sqrt(r * s - 3 * M * s + 2 * a * m));
}

/**
 * Proper radial distance in the disk's plane, at one Boyer–Lindquist time,
 * from r1 out to r2 (both outside the outer horizon): ∫ √(g_rr) dr with
 * g_rr = Σ/Δ = r²/[(r − r₊)(r − r₋)] at the equator, in closed form
 * F(r2) − F(r1), F(r) = √((r − r₊)(r − r₋)) + (r₊ + r₋) ln(√(r − r₊) + √(r − r₋)).
 * At spin 0 the distance from the horizon to r is √(r(r − 1)) + ln(√r + √(r − 1)).
 */
export function properRadialDistance(r1, r2, spin = 0) {
  const { outer, inner } = kerrHorizons(spin);
  if (!(r1 >= outer && r2 >= r1)) throw new RangeError(`properRadialDistance: needs r+ = ${outer} ≤ r1 ≤ r2, got r1 = ${r1}, r2 = ${r2}`);
  const F = (r) => Math.sqrt((r - outer) * (r - inner)) + (outer + inner) * Math.log(Math.sqrt(r - outer) + Math.sqrt(r - inner));
  return F(r2) - F(r1);
}
