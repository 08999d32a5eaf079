// in:   a pixel's direction at infinity and its neighbours', the stars near it
// out:  its footprint on the sky (the lens map's Jacobian), its magnification, its starlight
// twin: shaders/footprint.glsl (skyFootprint) and shaders/stars.glsl (starPoints)
//
// A pixel is a cone, not a ray: the lens maps it onto a patch of the sky whose
// size is the lens map's Jacobian J (screen → sky, per pixel), measured from
// the directions of the pixel's neighbours of the same fate (another fate, or
// another image of the sky, is another branch of the map and does not count).
// A star is a point: its image's light lands in the pixels whose footprints
// hold it, spread by a fixed point spread in screen space, and its total is
// the star's flux times μ = Ω_pixel / |det J|, the ratio of the image's solid
// angle to the source's. Unlensed, μ = 1 everywhere on the screen.

import { planckChromaticity } from './color.js';
import { cross, dot, length, normalize, sub } from './vec3.js';
import { footprintBand, footprintReach, starsNear } from './starIndex.js';
import { exactRay } from './exact.js';
import { MASS, R_HORIZON } from './constants.js';
import { keplerOmega } from './kerr.js';

/** The point spread: a Gaussian of this σ, in the camera's pixels, cut at POINT_SPREAD_REACH σ. */
export const POINT_SPREAD_SIGMA = 0.6;
export const POINT_SPREAD_REACH = 3;
/** The cut Gaussian's weight at its centre, 1 / (2πσ² (1 − e^(−reach²/2))), so that its whole is 1. */
export const POINT_SPREAD_PEAK = 1 / (2 * Math.PI * POINT_SPREAD_SIGMA * POINT_SPREAD_SIGMA * (1 - Math.exp(-0.5 * POINT_SPREAD_REACH * POINT_SPREAD_REACH)));

/** The solid angle the camera's pixel (px, py) sees, for a pinhole of vertical half-angle tan `tanHalfFov`: pixelAngle² cos³θ. */
export function pixelSolidAngle(width, height, tanHalfFov, px, py) {
  const pixelAngle = (2 * tanHalfFov) / height;
  const sx = ((2 * px) / width - 1) * tanHalfFov * (width / height);
  const sy = (1 - (2 * py) / height) * tanHalfFov;
  return (pixelAngle * pixelAngle) / (1 + sx * sx + sy * sy) ** 1.5;
}

/** Two unit vectors perpendicular to d and to each other (the tangent plane's axes both twins use). */
export function tangentBasis(d) {
  const e1 = normalize(cross(Math.abs(d[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0], d));
  return [e1, cross(d, e1)];
}

/**
 * The footprint from the directions of a pixel and its four neighbours
 * (null where a neighbour has another fate or image): { dx, dy, known },
 * the change of direction per pixel rightwards and downwards, by central
 * differences where both sides count, one-sided where one does; an axis with
 * neither takes the other's, turned a quarter round the pixel's direction
 * (a round footprint); with no neighbour at all `known` is false and the
 * footprint is `fallback` pixels of the camera's own, round.
 */
export function neighbourFootprint({ centre, left, right, up, down }, fallback) {
  const axis = (minus, plus) => (minus && plus ? sub(plus, minus).map((x) => x / 2) : plus ? sub(plus, centre) : minus ? sub(centre, minus) : null);
  let dx = axis(left, right);
  let dy = axis(up, down);
  if (!dx && !dy) {
    const [e1, e2] = tangentBasis(centre);
    return { dx: e1.map((x) => x * fallback), dy: e2.map((x) => x * fallback), known: false };
  }
  if (!dx) dx = cross(dy, centre);
  if (!dy) dy = cross(centre, dx);
  return { dx, dy, known: true };
}

/** The footprint's Jacobian in the tangent plane of d: { m: [[a, b], [c, d]] (columns dx, dy), det }. */
export function skyJacobian(d, { dx, dy }) {
  const [e1, e2] = tangentBasis(d);
  const m = [
    [dot(e1, dx), dot(e1, dy)],
    [dot(e2, dx), dot(e2, dy)],
  ];
  return { m, det: m[0][0] * m[1][1] - m[0][1] * m[1][0], e1, e2 };
}

/** μ = Ω_pixel / |det J|: the magnification the footprint measures. */
export const footprintMagnification = (d, footprint, pixelOmega) => pixelOmega / Math.abs(skyJacobian(d, footprint).det);

/** The footprint's radius on the sky that the point spread reaches (radians): POINT_SPREAD_REACH σ times J's Frobenius norm (≥ its largest stretch). */
export const footprintRadius = ({ dx, dy }) => POINT_SPREAD_REACH * POINT_SPREAD_SIGMA * Math.hypot(length(dx), length(dy));

/** The share of the point stars in a pixel's starlight: 1 while the index's lists hold the footprint, fading to 0 where they cannot (the sky's mean light takes over). */
export function pointShare(d, footprint) {
  const x = (footprintReach(d, footprintRadius(footprint)) - 0.5) / 0.5;
  const t = Math.min(1, Math.max(0, x));
  return 1 - t * t * (3 - 2 * t);
}

/**
 * The light of the point stars in one pixel (linear RGB, before the share):
 * each star of d's cell within reach, at its offset in pixels q = J⁻¹ (s − d),
 * adds flux · colour · PSF(q); the sum is scaled by μ. `g`: the sky's shift for
 * a moving camera (1 at rest), which moves each star's temperature to g·T
 * and its brightness by g³ where `beaming`.
 */
export function starPoints(index, d, footprint, pixelOmega, { g = 1, beaming = false } = {}) {
  const { m, det, e1, e2 } = skyJacobian(d, footprint);
  const radius = footprintRadius(footprint);
  const sigma2 = POINT_SPREAD_SIGMA * POINT_SPREAD_SIGMA;
  const sum = [0, 0, 0];
  for (const star of starsNear(index, d, footprintBand(d, radius))) {
    const t = sub(star.direction, d);
    if (dot(star.direction, d) <= 0 || length(t) > radius) continue;
    const tx = dot(e1, t);
    const ty = dot(e2, t);
    const qx = (m[1][1] * tx - m[0][1] * ty) / det;
    const qy = (-m[1][0] * tx + m[0][0] * ty) / det;
    const q2 = qx * qx + qy * qy;
    if (q2 > POINT_SPREAD_REACH * POINT_SPREAD_REACH * sigma2) continue;
    const w = Math.exp((-0.5 * q2) / sigma2) * POINT_SPREAD_PEAK;
    // At rest (g = 1) the star's colour is the index's, made once; a moving camera's shift makes its own.
    const light = g === 1 ? star.colour : planckChromaticity(g * star.temperature).map((c) => star.flux * c);
    const brightness = beaming ? g * g * g : 1;
    for (let k = 0; k < 3; k++) sum[k] += w * light[k] * brightness;
  }
  const mu = pixelOmega / Math.abs(det);
  return sum.map((x) => x * mu);
}

/**
 * The exact lens map of a static camera at r0 (exact.js): the ray leaving at
 * angle α from the direction of the hole reaches infinity at the angle φ from
 * the camera's position vector. Returns { phi, beta, mu, side }: β the
 * source's angle from the point straight behind the hole, and μ = sin α dα /
 * (sin β dβ), the image's magnification (the derivative by central
 * differences of the closed form, step h). null if the ray falls in.
 */
export function exactMagnification(r0, alpha, h = 1e-6) {
  const phiAt = (a) => {
    const b = (r0 * Math.sin(a)) / Math.sqrt(1 - R_HORIZON / r0);
    const ray = exactRay({ r0, b, sr: a < Math.PI / 2 ? -1 : 1 });
    return ray.fate === 'escape' ? ray.phiTotal : null;
  };
  const phi = phiAt(alpha);
  const lo = phiAt(alpha - h);
  const hi = phiAt(alpha + h);
  if (phi === null || lo === null || hi === null) return null;
  // φ in (0, π]: the primary image of a source β = π − φ off the axis behind, on the image's side; φ in (π, 2π): the secondary, on the other side.
  const wrapped = phi % (2 * Math.PI);
  const side = wrapped <= Math.PI ? 'same' : 'opposite';
  const beta = side === 'same' ? Math.PI - wrapped : wrapped - Math.PI;
  const dPhi = (hi - lo) / (2 * h);
  return { phi, beta, side, mu: Math.abs(Math.sin(alpha) / (Math.sin(beta) * dPhi)) };
}

/**
 * A pixel's footprint on the disk's texture (twin: shearedStreaks in
 * shaders/disk.glsl): the crossing point (x, z) moves by `across` and `down`
 * ([dx, dz] per pixel) between the pixel and its neighbours; the texture's
 * coordinates are phase = (φ − Ω(r) t) / 2π, φ = atan(−z, x), and ln r. Returns
 * { across: [d phase, d ln r], down: [...] }. `omega(r)` and its derivative
 * `omegaPrime(r)`: the gas's angular velocity (Kepler's, or Kerr's).
 */
export function diskTextureFootprint([x, z], across, down, shearTime, omegaPrime = (r) => keplerOmegaPrime(r, 0)) {
  const r = Math.hypot(x, z);
  const axis = ([dx, dz]) => {
    const dr = (x * dx + z * dz) / r;
    const dphi = (z * dx - x * dz) / (r * r);
    return [(dphi - shearTime * omegaPrime(r) * dr) / (2 * Math.PI), dr / r];
  };
  return { across: axis(across), down: axis(down) };
}

/** dΩ/dr of the gas's circular orbits (keplerOmega in kerr.js): −1.5 Ω² √(r/M), which at spin 0 is −1.5 Ω / r (twin: shearedStreaks). */
export function keplerOmegaPrime(r, spin) {
  const omega = keplerOmega(r, spin);
  return -1.5 * omega * omega * Math.sqrt(r / MASS);
}
