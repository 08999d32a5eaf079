// in:   a ray's origin and coordinate direction, the plane preset's step rule
// out:  { fate, steps, skyDirection, diskCrossings, … } (null for a radial ray)
// twin: shaders/plane.glsl
//
// The ray in its own plane (article §4, "a better march"); twin of
// shaders/plane.glsl. Every Schwarzschild light ray stays in the plane of its
// starting position and direction. There, with u = 1/r as a function of the
// azimuth φ, the orbit equation u'' + u = (3/2)u² is a smooth 2-D ODE:
// integrate it with classical RK4 in φ and rebuild the 3-D position exactly,
// x = (1/u)(cos φ e₁ + sin φ e₂). This beats the 3-D Verlet march on three
// counts: no error off the plane, the disk plane's crossings are known in
// advance (φ_c + kπ) so a step lands exactly on each, and a ray escapes where
// u reaches 0 (infinity) rather than at a finite radius, so no bending is left undone.

import { R_HORIZON } from './constants.js';
import { addScaled, dot, length, normalize, scale } from './vec3.js';

/** u'' = (3/2)u² − u. */
const accelU = (u) => 1.5 * u * u - u;

/**
 * One classical RK4 step of (u, w = du/dφ) over dφ (twin: rk4Step).
 * Returns [u, w] after the step.
 */
export function rk4Step(u, w, dphi) {
  const k1u = w;
  const k1w = accelU(u);
  const k2u = w + 0.5 * dphi * k1w;
  const k2w = accelU(u + 0.5 * dphi * k1u);
  const k3u = w + 0.5 * dphi * k2w;
  const k3w = accelU(u + 0.5 * dphi * k2u);
  const k4u = w + dphi * k3w;
  const k4w = accelU(u + dphi * k3u);
  return [u + (dphi / 6) * (k1u + 2 * k2u + 2 * k3u + k4u), w + (dphi / 6) * (k1w + 2 * k2w + 2 * k3w + k4w)];
}

/**
 * The step in φ (twin: planeStep): at most `stepFactor`, and shorter where u
 * changes fast against its own size (a steep fall or climb), so that u grows
 * by at most a factor ~(1 + stepFactor) per step. `uFloor` keeps the steps of
 * a ray running out to u = 0 from shrinking without end.
 */
export function planeStep(u, w, rule) {
  const scaleU = Math.max(u, rule.uFloor);
  return rule.stepFactor / Math.sqrt(1 + (w / scaleU) ** 2);
}

/** The orbital plane's basis and the ray's start in it: { e1, e2, u, w } or null for a radial ray. */
export function planeOf(origin, direction) {
  const r0 = length(origin);
  const e1 = scale(origin, 1 / r0);
  const d = normalize(direction);
  const vr = dot(d, e1);
  const tangential = addScaled(d, e1, -vr);
  const s = length(tangential);
  if (s < 1e-12) return null; // h = 0: the ray runs along a radius and has no plane of its own
  return { e1, e2: scale(tangential, 1 / s), u: 1 / r0, w: -(vr / s) / r0, r0 };
}

/**
 * Where the orbital plane meets y = 0: y(φ) ∝ e₁.y cos φ + e₂.y sin φ vanishes
 * at φ = first + kπ (twin: firstCrossing). Returns { first, k } with k the
 * index of the first crossing after the march's start at φ = `after` (0, or
 * where a ray from inside the horizon reaches it), or null when the orbit lies
 * in the disk plane (then it never crosses it).
 */
export function firstCrossing(e1, e2, after = 0, margin = 1e-9) {
  if (Math.hypot(e1[1], e2[1]) < 1e-12) return null;
  const first = Math.atan2(e2[1], e1[1]) + Math.PI / 2;
  return { first, k: Math.floor((after + margin - first) / Math.PI) + 1 };
}

/** Position and unit direction at (u, w, φ) in the plane. */
export function planeState(plane, u, w, phi) {
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  const er = addScaled(scale(plane.e1, c), plane.e2, s);
  const ephi = addScaled(scale(plane.e1, -s), plane.e2, c);
  return { position: scale(er, 1 / u), direction: normalize(addScaled(scale(er, -w), ephi, u)) };
}

/**
 * The direction at infinity of a ray that reaches u = 0 within the next step
 * from (u, w) at φ: Newton's method on u(φ∞) = 0, each iterate an RK4 step
 * from the same start, so φ∞ carries RK4's accuracy (twin: skyAt).
 */
export function skyAt(plane, u, w, phi) {
  let dphi = -u / w;
  for (let i = 0; i < 2; i++) {
    const [ue, we] = rk4Step(u, w, dphi);
    dphi -= ue / we;
  }
  const phiInf = phi + dphi;
  return addScaled(scale(plane.e1, Math.cos(phiInf)), plane.e2, Math.sin(phiInf));
}

/** 16-point Gauss–Legendre on [−1, 1]: the positive nodes and their weights (the rule is symmetric). */
const GAUSS_16 = [
  [0.0950125098376374, 0.1894506104550685], [0.2816035507792589, 0.1826034150449236],
  [0.4580167776572274, 0.1691565193950025], [0.6178762444026438, 0.1495959888165767],
  [0.7554044083550030, 0.1246289712555339], [0.8656312023878318, 0.0951585116824928],
  [0.9445750230732326, 0.0622535239386479], [0.9894009349916499, 0.0271524594117541],
];

/**
 * The azimuth a ray traced back from inside the horizon sweeps as it rises
 * from u0 to the horizon (twin: insideSweep): ∫ du / √P(u) over [1, u0],
 * P(u) = u³ − u² + 1/b² ≥ 1/b² there, so no turning point, by 16-point
 * Gauss–Legendre in s = ln u (the integrand u/√P is smooth in s from u = 1 to
 * 1/RAIN_FLOOR). RK4 in φ cannot take this leg: where P ~ u³ is thousands of
 * times 1/b² its error in the first integral w² − P exceeds 1/b² itself, and
 * rays that should rise past the photon sphere turn back (at r = 0.05 the
 * default preset lost rays of b = 2 that way).
 */
export function insideSweep(u0, invB2) {
  const halfSpan = 0.5 * Math.log(u0);
  let sum = 0;
  for (const [x, weight] of GAUSS_16) {
    for (const s of [halfSpan * (1 - x), halfSpan * (1 + x)]) {
      const u = Math.exp(s);
      sum += (weight * u) / Math.sqrt(u * u * u - u * u + invB2);
    }
  }
  return halfSpan * sum;
}

/**
 * March a ray in its plane. Returns the same shape as traceRay's march:
 * { fate, steps, position, direction, skyDirection, diskCrossings, path },
 * plus `orbit`, the last integrated { u, w = du/dφ, φ } (for an escaped
 * ray, the step before it reached infinity).
 */
export function marchPlane(origin, direction, rule, { maxSteps, record, invB2 }) {
  const plane = planeOf(origin, direction);
  const diskCrossings = [];
  if (!plane) return null;
  const path = record ? [[...origin]] : undefined;
  let { u, w } = plane;
  let phi = 0;
  // The rain camera gives 1/b² from its own frame (rain.js), free of the cancellation in w² + u² − u³ inside.
  if (invB2 !== undefined) w = Math.sign(w) * Math.sqrt(Math.max(0, u * u * u - u * u + invB2));
  if (u > 1 / R_HORIZON && w < 0) {
    // Traced back from inside the horizon: its first leg, up to the horizon, by quadrature (insideSweep).
    const inverse = invB2 ?? w * w + u * u - u * u * u;
    phi = insideSweep(u, inverse);
    u = 1 / R_HORIZON;
    w = -Math.sqrt(inverse);
    if (record) path.push(planeState(plane, u, w, phi).position);
  }
  // Crossings of the plane y = 0 on the leg inside the horizon lie off the disk: the march starts after them.
  const crossings = firstCrossing(plane.e1, plane.e2, phi);
  let k = crossings?.k ?? 0;
  const crossingAt = (index) => (crossings ? crossings.first + index * Math.PI : Infinity);
  let crossing = crossingAt(k);
  const finish = (fate, steps, state, sky = null) => ({
    fate, steps, position: state.position, direction: sky ?? state.direction, velocity: sky ?? state.direction,
    skyDirection: sky, diskCrossings, path, orbit: { u, w, phi },
  });
  for (let step = 1; step <= maxSteps; step++) {
    let dphi = planeStep(u, w, rule);
    const landing = phi + dphi >= crossing;
    if (landing) dphi = crossing - phi;
    const [un, wn] = rk4Step(u, w, dphi);
    // Out to infinity within this step: φ∞ where u = 0 gives the sky direction ê_r(φ∞);
    // the path ends at the last finite point, already recorded.
    if (un <= 0) return finish('escaped', step, planeState(plane, u, w, phi), skyAt(plane, u, w, phi));
    u = un;
    w = wn;
    phi += dphi;
    // The 3-D state costs a sine and a cosine: build it only where something needs it.
    // Falling in: u past the horizon's and rising (a ray traced back from inside first rises through it).
    const done = u > 1 / R_HORIZON && w > 0;
    if (record || landing || done) {
      const state = planeState(plane, u, w, phi);
      if (record) path.push(state.position);
      if (landing) {
        const point = [...state.position];
        point[1] = 0;
        diskCrossings.push({ point, r: 1 / u, direction: state.direction });
        k += 1;
        crossing = crossingAt(k);
      }
      if (done) return finish('horizon', step, state);
    }
  }
  return finish('undecided', maxSteps, planeState(plane, u, w, phi));
}

