// in:   a camera's position and named motion or velocity β, a pixel's direction
// out:  β, the aberrated direction, the camera's factor, the motion's path
// twin: shaders/motion.glsl
//
// A camera that moves (twin: shaders/motion.glsl): its velocity β measured
// by the static observer at its position, in the renderer's frame, and what
// the motion does to the light it receives. The pixels measure directions in
// the moving camera's own frame; aberrateToStatic carries each one into the
// static observer's frame (the Lorentz transformation of the photon's
// direction), where the static camera model takes over, and observerShift is
// the frequency factor γ(1 + β·n̂) between the static observer and the camera
// for light arriving from n̂, which multiplies every g.

import { B_CRIT, MASS, R_HORIZON, R_PHOTON } from './constants.js';
import { ORBIT_LIMITS, orbitalSpeed } from './orbit.js';
import { RAIN_FLOOR, onRainPath, rainSpeed } from './rain.js';
import { shadowAngularRadius } from './shadow.js';
import { addScaled, cross, dot, isFiniteVec3, length, normalize, scale } from './vec3.js';

/**
 * Named motions: 'static' (hovering), circular geodesic orbits either way
 * round +y, radial free fall from rest at infinity ('fall'), and radial free
 * fall from rest at the camera's own radius ('drop').
 */
export const CAMERA_MOTIONS = Object.freeze(['static', 'orbit', 'orbit-retrograde', 'fall', 'drop']);

const AXIS = [0, 1, 0];

/** Speed at radius r of a fall from rest at infinity, as the static observer there measures it: √(rs/r) (outside the horizon; inside, rain.js's river speed). */
export const fallSpeed = (r) => rainSpeed(r);

/**
 * Speed at radius r of a fall from rest at r0 (energy E = √(1 − rs/r0) per
 * unit mass), as the static observer there measures it:
 * v = √(1 − (1 − rs/r)/E²) = √((rs/r − rs/r0)/(1 − rs/r0)); fallSpeed as r0 → ∞.
 */
export function dropSpeed(r, r0) {
  if (!(r0 > R_HORIZON && r > R_HORIZON && r <= r0)) throw new RangeError(`dropSpeed: needs rs < r ≤ r0, got r = ${r}, r0 = ${r0}`);
  return Math.sqrt(Math.max(0, R_HORIZON / r - R_HORIZON / r0) / (1 - R_HORIZON / r0));
}

/**
 * β of a named motion at `position`: 'orbit' moves along ŷ × r̂ (as the disk's
 * gas does) at √(M/(r0 − 2M)), only outside the photon sphere and off the
 * axis; 'orbit-retrograde' the other way; 'fall' inwards at √(rs/r0);
 * 'drop' at rest: it starts its fall from there (motionPath runs it). Inside
 * the horizon, where no one hovers, only 'fall' exists (the rain observer,
 * down to RAIN_FLOOR), and its velocity is the river's in Painlevé–Gullstrand
 * coordinates, −√(rs/r) r̂ (faster than light there; rain.js).
 */
export function motionVelocity(motion, position) {
  if (!CAMERA_MOTIONS.includes(motion)) {
    throw new RangeError(`camera.motion: unknown motion "${motion}"; expected one of ${CAMERA_MOTIONS.map((m) => `'${m}'`).join(', ')}`);
  }
  const r0 = length(position);
  if (motion === 'fall') {
    if (!onRainPath(r0)) throw new RangeError(`camera.motion: the falling camera goes down to r = ${RAIN_FLOOR} (a twentieth of the horizon's radius), not to r = ${r0}`);
    return scale(position, -fallSpeed(r0) / r0);
  }
  if (!(r0 > R_HORIZON)) {
    throw new RangeError(`camera.motion: the camera at r = ${r0} is inside the horizon, where no observer hovers, orbits or stands still to start a drop; only 'fall' (falling from rest far away) goes on inside`);
  }
  if (motion === 'static' || motion === 'drop') return [0, 0, 0];
  const rhat = scale(position, 1 / r0);
  if (!(r0 > R_PHOTON)) {
    throw new RangeError(`camera.motion: no circular orbit at r = ${r0}; orbits exist only outside the photon sphere, r > ${R_PHOTON}`);
  }
  const along = cross(AXIS, rhat);
  if (length(along) < 1e-9) throw new RangeError("camera.motion: an orbit about the y axis has no direction on the axis itself; move the camera off it");
  const speed = orbitalSpeed(r0); // a circular geodesic: the disk's gas moves at the same speed
  return scale(normalize(along), motion === 'orbit' ? speed : -speed);
}

/** Checks a velocity option: three finite numbers with |β| < 1. */
export function checkVelocity(velocity) {
  if (!isFiniteVec3(velocity)) throw new TypeError(`camera.velocity: expected three finite numbers, got ${JSON.stringify(velocity)}`);
  const beta = length(velocity);
  if (!(beta < 1)) throw new RangeError(`camera.velocity: |β| must be below 1 (the speed of light), got ${beta}`);
  return velocity;
}

/**
 * A direction n' the moving camera sees light arrive from (its pixel's ray,
 * unit, in its own frame) → the same photon's arrival direction n in the
 * static frame. The photon travels along k' = −n'; relativistic velocity
 * addition gives k = [k'∥ + β + k'⊥/γ] / (1 + β·k'), and n = −k.
 */
export function aberrateToStatic(n, velocity) {
  const beta = length(velocity);
  if (beta === 0) return [...n];
  const b = scale(velocity, 1 / beta);
  const k = scale(n, -1);
  const kb = dot(k, b);
  const gamma = 1 / Math.sqrt(1 - beta * beta);
  const parallel = kb + beta;
  const perpendicular = addScaled(k, b, -kb);
  const denominator = 1 + beta * kb;
  const kStatic = addScaled(scale(perpendicular, 1 / (gamma * denominator)), b, parallel / denominator);
  return scale(kStatic, -1);
}

/** ν_camera / ν_static for light arriving from n (unit, static frame): γ(1 + β·n). */
export function observerShift(n, velocity) {
  const beta2 = dot(velocity, velocity);
  if (beta2 === 0) return 1;
  return (1 + dot(velocity, n)) / Math.sqrt(1 - beta2);
}

/**
 * The shadow's angular radius for a camera moving straight towards the hole
 * at β (β < 0: away from it), from the static one ψ_s by aberration:
 * cos ψ = (cos ψ_s + β)/(1 + β cos ψ_s).
 */
export function movingShadowRadius(psiStatic, beta) {
  const c = Math.cos(psiStatic);
  return Math.acos(Math.min(1, Math.max(-1, (c + beta) / (1 + beta * c))));
}

/**
 * The shadow seen by a camera at `position` moving at β = `velocity` (as the
 * static observer there measures it), in any direction. A boost maps circles
 * on the sky to circles (the aberration is conformal on the celestial sphere:
 * Penrose 1959), so the static shadow, a circle of radius ψ_s round the
 * direction d of the hole, stays a circle: the image of the static one's two
 * points in the plane of d and β, which by symmetry are the ends of a
 * diameter, give its centre and radius. Returns { radius (rad), centre (unit,
 * the camera's frame), hole (where the camera sees the direction that points
 * at the hole in the static frame), rest (ψ_s) }; movingShadowRadius is the
 * case β ∥ d.
 */
export function movingShadowCircle(position, velocity, psiStatic) {
  const d = scale(normalize(position), -1);
  const toCamera = (n) => aberrateToStatic(n, scale(velocity, -1));
  const across = addScaled(velocity, d, -dot(velocity, d));
  const e = length(across) > 1e-12 * Math.max(1, length(velocity)) ? normalize(across) : normalize(cross(d, Math.abs(d[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0]));
  const rim = (angle) => toCamera(addScaled(scale(d, Math.cos(angle)), e, Math.sin(angle)));
  const [a, b] = [rim(psiStatic), rim(-psiStatic)];
  const chord = Math.atan2(length(cross(a, b)), dot(a, b));
  return { radius: chord / 2, centre: normalize(addScaled(a, b, 1)), hole: toCamera(d), rest: psiStatic };
}

/**
 * The shadow's angular radius seen by a camera falling from rest at infinity
 * as it reaches the horizon: finite, though the hovering camera's tends to π
 * there. With x = 1 − rs/r → 0, cos ψ_s ≈ −1 + bc²x/(2rs²) and β ≈ 1 − x/2, so
 * the aberration gives cos ψ → (bc² − rs²)/(bc² + rs²), that is
 * ψ = 2 arctan(rs/bc) (42.1° at rest: cos ψ = 23/31).
 */
export const fallingShadowAtHorizon = () => 2 * Math.atan(R_HORIZON / B_CRIT);

/** The shadow's angular radius seen by a camera falling from rest at infinity as it passes r: the static one aberrated at √(rs/r). */
export const fallingShadowRadius = (r) => movingShadowRadius(shadowAngularRadius(r), fallSpeed(r));

/**
 * Where a moving camera is after τ (rs/c) on its path from `start`:
 * 'orbit' (and 'orbit-retrograde') runs round the circular geodesic through
 * start whose velocity there is motionVelocity's, at the angular speed
 * Ω = √(M/r³) seen from far away (τ is then the far observer's time);
 * 'fall' drops radially, r(τ) = (r0^{3/2} − (3/2)√rs τ)^{2/3} in the
 * camera's own time (dr/dτ = −√(rs/r)), through the horizon, until `floor`
 * (RAIN_FLOOR, r = 0.05); 'drop' falls from rest at r0 on the cycloid
 * r = (r0/2)(1 + cos η), τ = √(r0³/(4 rs)) (η + sin η) (dr/dτ = −√(rs/r − rs/r0)),
 * also in the camera's own time, until `floor` (1.05, the orbit's nearest: its
 * hovering start has no frame inside, so it ends outside the horizon). Returns
 * { position, velocity (β, as motionVelocity would measure it there), done }.
 */
export function motionPath(motion, start, tau, floor = motion === 'fall' ? RAIN_FLOOR : ORBIT_LIMITS.distance.min) {
  const r0 = length(start);
  if (motion === 'static') return { position: [...start], velocity: [0, 0, 0], done: false };
  if (motion === 'drop') {
    const r = Math.max(floor, dropRadius(r0, tau));
    const position = scale(start, r / r0);
    return { position, velocity: scale(normalize(start), -dropSpeed(r, r0)), done: r <= floor };
  }
  if (motion === 'fall') {
    const base = r0 ** 1.5 - 1.5 * Math.sqrt(R_HORIZON) * tau;
    const r = base > 0 ? Math.max(floor, base ** (2 / 3)) : floor;
    const position = scale(start, r / r0);
    return { position, velocity: motionVelocity('fall', position), done: r <= floor };
  }
  const v0 = motionVelocity(motion, start); // checks the orbit exists here
  const tangent = normalize(v0);
  const speed = length(v0);
  const angle = Math.sqrt(MASS / r0 ** 3) * tau;
  const rhat = scale(start, 1 / r0);
  const position = addScaled(scale(rhat, r0 * Math.cos(angle)), tangent, r0 * Math.sin(angle));
  const along = addScaled(scale(rhat, -Math.sin(angle)), tangent, Math.cos(angle));
  return { position, velocity: scale(along, speed), done: false };
}

/** The radius after proper time τ of a fall from rest at r0: η from η + sin η = τ/√(r0³/(4 rs)) by bisection (monotonic on [0, π]). */
function dropRadius(r0, tau) {
  const target = tau / Math.sqrt(r0 ** 3 / (4 * R_HORIZON));
  if (!(target > 0)) return r0;
  if (target >= Math.PI) return 0;
  let [lo, hi] = [0, Math.PI];
  for (let i = 0; i < 80; i++) {
    const mid = (lo + hi) / 2;
    if (mid + Math.sin(mid) < target) lo = mid;
    else hi = mid;
  }
  return (r0 / 2) * (1 + Math.cos((lo + hi) / 2));
}
