// in:   a ray's origin and coordinate direction, options { quality, disk, lensing, maxSteps, record }
// out:  traceRay's { fate, steps, skyDirection, diskCrossings, … }, and the Verlet march's pieces
// twin: shaders/integrator.glsl and shaders/verlet.glsl
//
// The ray march of article §4: traceRay and the seed's velocity-Verlet march,
// the CPU twins of shaders/integrator.glsl and verlet.glsl. (The plane march
// is src/physics/plane.js, twin of plane.glsl; straight rays straight.js.)
//
// A photon in Schwarzschild spacetime (rs = 1) moves in a flat embedding
// under the exactly equivalent central force a = −(3/2) h² x / r⁵, where
// h = |x × v| is conserved. Rays are traced backwards from the camera.

import { B_CRIT, DISK_DEFAULTS, ESCAPE_RADIUS, R_HORIZON, R_PHOTON } from './constants.js';
import { resolveQuality } from './presets.js';
import { addScaled, cross, dot, isFiniteVec3, length, mix, normalize, scale } from './vec3.js';
import { marchPlane } from './plane.js';
import { marchStraight } from './straight.js';
import { resolveDisk } from './scene.js';

/** a = −1.5 h² x / r⁵ (twin: accel in integrator.glsl). */
export function accel(p, h2) {
  const r2 = dot(p, p);
  const r = Math.sqrt(r2);
  return addScaled([0, 0, 0], p, (-1.5 * h2) / (r2 * r2 * r));
}

/** True inside the volumetric disk slab, where the step is refined (twin: insideDiskSlab). */
export function insideDiskSlab(p, disk) {
  if (!disk) return false;
  const r = length(p);
  return Math.abs(p[1]) < disk.halfThickness && r > disk.inner - disk.halfThickness && r < disk.outer + disk.halfThickness;
}

/** dt = clamp(k·r, minStep, maxStep), min(dt, diskStep) in the slab (twin: stepSize). */
export function stepSize(p, rule, disk) {
  const r = length(p);
  let dt = Math.min(Math.max(rule.stepFactor * r, rule.minStep), rule.maxStep);
  if (insideDiskSlab(p, disk)) dt = Math.min(dt, rule.diskStep);
  return dt;
}

/**
 * Distance along the unit direction d from p to the sphere |x| = R, entering
 * it; null when the straight line misses the sphere or leaves it (twin: distanceToSphere).
 */
export function distanceToSphere(p, d, R) {
  const pd = dot(p, d);
  // disc = R² − |p⊥|², with p⊥ the part of p across the line. The textbook
  // pd² − (|p|² − R²) subtracts two numbers of size r0², and in the float32
  // twin beyond r0 ≈ 2e5 misses the sphere at random.
  const perp = addScaled(p, d, -pd);
  const disc = R * R - dot(perp, perp);
  if (pd >= 0 || disc < 0) return null;
  // The nearer root −pd − √disc, written as c / (−pd + √disc) to avoid cancellation.
  return (dot(p, p) - R * R) / (-pd + Math.sqrt(disc));
}

/**
 * The velocity on arriving at `p` (radius R) along the straight asymptote from
 * radius r0: the tangential part keeps h = R·|v_t|, the radial part grows as
 * the first integral |v|² − h²/r³ = const requires (twin: enterSphere).
 */
export function enterSphere(p, v, h2, r0) {
  const R = length(p);
  const rhat = [p[0] / R, p[1] / R, p[2] / R];
  const vr = dot(v, rhat);
  const vt = addScaled(v, rhat, -vr);
  const vrNew = -Math.sqrt(vr * vr + h2 * (1 / (R * R * R) - 1 / (r0 * r0 * r0)));
  return addScaled(vt, rhat, vrNew);
}

/**
 * The exact fate of a ray leaving radius r0 with impact parameter b (article §3;
 * twin: exactFate): below bc nothing turns it round, so it falls in if it starts
 * inward; above bc it turns at a radius on its own side of the photon sphere,
 * escaping from outside and falling in from inside.
 */
export function exactFate(r0, inward, b) {
  if (b < B_CRIT) return inward ? 'horizon' : 'escaped';
  return r0 > R_PHOTON ? 'escaped' : 'horizon';
}

/**
 * h = |x × v̂| and the impact parameter b of the ray from `origin` along
 * `direction`, from the first integral 1/b² = (|v|² − h²/r³)/h² with |v| = 1.
 */
export function impactParameter(origin, direction) {
  const hv = cross(origin, normalize(direction));
  const h2 = dot(hv, hv);
  const r0 = length(origin);
  return { h2, b: Math.sqrt(h2 / (1 - h2 / (r0 * r0 * r0))) };
}

/** A ray along a radius (h = 0): straight in to the horizon, or straight out to the sky. */
function marchRadial(p, v, record) {
  const inward = dot(p, v) < 0;
  const position = inward ? scale(normalize(p), R_HORIZON) : p;
  return {
    fate: inward ? 'horizon' : 'escaped',
    steps: 1,
    position,
    direction: v,
    velocity: v,
    skyDirection: inward ? null : v,
    diskCrossings: [], // a radius meets y = 0 only at the centre, behind the horizon
    path: record ? [[...p], position] : undefined,
  };
}


/** The crossing of y = 0 between p and pn (linear in the step), or null. */
function planeCrossing(p, v, pn, vn) {
  if (p[1] === 0 || Math.sign(p[1]) === Math.sign(pn[1])) return null;
  const s = p[1] / (p[1] - pn[1]);
  const point = mix(p, pn, s);
  point[1] = 0;
  return { point, r: length(point), direction: normalize(mix(v, vn, s)) };
}

/** The disk the Verlet march refines its steps in (only it reads one): none, or a hole at rest's. */
const verletDisk = (disk) => (disk === null || disk === false ? null : resolveDisk(disk ?? {}));

/**
 * Trace one ray backwards from `origin` along the coordinate direction `direction`.
 * Returns { fate, steps, position, direction, velocity, skyDirection, diskCrossings, path?, h, b }:
 * `velocity` is the unnormalised final v, `h` and `b` the ray's angular momentum and impact parameter.
 * `options.lensing: false` traces the straight line instead (the renderer's lensing switch).
 */
export function traceRay(origin, direction, options = {}) {
  if (!isFiniteVec3(origin)) throw new TypeError(`traceRay: origin must be three finite numbers, got ${JSON.stringify(origin)}`);
  if (!isFiniteVec3(direction)) throw new TypeError(`traceRay: direction must be three finite numbers, got ${JSON.stringify(direction)}`);
  if (length(direction) === 0) throw new RangeError('traceRay: direction must not be the zero vector');
  const rule = resolveQuality(options.quality ?? 'default');
  const escapeRadius = options.escapeRadius ?? ESCAPE_RADIUS;
  const maxSteps = options.maxSteps ?? rule.maxSteps;
  const record = Boolean(options.record);

  const v = normalize(direction);
  const { h2, b: fromDirection } = impactParameter(origin, v); // h² is conserved along the ray: computed once
  // The rain camera's 1/b², from its own frame (rain.js): inside the horizon the direction's is cancellation.
  const invB2 = options.invB2;
  const b = invB2 === undefined ? fromDirection : 1 / Math.sqrt(invB2);
  const r0 = length(origin);
  const inward = dot(origin, v) < 0;
  // Near bc the march's own error decides the outcome (the seed's steps act as
  // if bc were ~0.6% smaller): with the guard on, such a ray is undecided, not wrong.
  const guard = (fate) => (rule.fateGuard && fate !== 'undecided' && fate !== exactFate(r0, inward, b) ? 'undecided' : fate);
  const extras = { h: Math.sqrt(h2), b };

  if (r0 < R_HORIZON && (rule.method !== 'plane' || options.lensing === false)) {
    // Inside the horizon only the plane march takes a ray from its start (the rain camera's, rain.js:
    // the orbit equation holds there too); the Verlet march and straight rays have nowhere to go.
    return { fate: 'horizon', steps: 0, position: [...origin], direction: v, velocity: v, skyDirection: null, diskCrossings: [], path: record ? [[...origin]] : undefined, ...extras };
  }
  if (options.lensing === false) return { ...marchStraight(origin, v, { record }), ...extras };
  const marched = rule.method === 'plane'
    ? marchPlane(origin, v, rule, { maxSteps, record, invB2 }) ?? marchRadial(origin, v, record)
    : marchVerlet(origin, v, h2, rule, verletDisk(options.disk), { maxSteps, record, escapeRadius });
  return { ...marched, fate: guard(marched.fate), ...extras };
}

/**
 * The seed's march: velocity Verlet on the force law with the preset's
 * adaptive step, stopping inside the horizon or outward past `escapeRadius`
 * (twin: marchVerlet in verlet.glsl).
 */
export function marchVerlet(origin, direction, h2, rule, disk, { maxSteps, record, escapeRadius }) {
  let p = [...origin];
  let v = direction;
  const r0 = length(p);
  const diskCrossings = [];
  const path = record ? [[...p]] : undefined;
  const result = (fate, steps) => ({
    fate,
    steps,
    position: p,
    direction: normalize(v),
    velocity: v,
    skyDirection: fate === 'escaped' ? normalize(v) : null,
    diskCrossings,
    path,
  });
  // A camera beyond the escape radius: out there the bending left is below what
  // the march itself ignores past escapeRadius (≈ 3b³/8r⁴), so the ray goes
  // straight to the sphere instead of spending its step budget on empty space.
  if (r0 > escapeRadius) {
    const s = distanceToSphere(p, v, escapeRadius);
    if (s === null) return result('escaped', 0);
    const pn = addScaled(p, v, s);
    const vn = enterSphere(pn, v, h2, r0);
    const crossing = planeCrossing(p, v, pn, vn);
    if (crossing) diskCrossings.push(crossing);
    p = pn;
    v = vn;
    if (record) path.push([...p]);
  }

  for (let step = 1; step <= maxSteps; step++) {
    const dt = stepSize(p, rule, disk);
    const a1 = accel(p, h2);
    const pn = addScaled(addScaled(p, v, dt), a1, 0.5 * dt * dt);
    const a2 = accel(pn, h2);
    const vn = addScaled(v, addScaled(a1, a2, 1), 0.5 * dt);
    const crossing = planeCrossing(p, v, pn, vn);
    if (crossing) diskCrossings.push(crossing);
    p = pn;
    v = vn;
    if (record) path.push([...p]);
    const r = length(p);
    if (r < R_HORIZON) return result('horizon', step);
    if (r > escapeRadius && dot(p, v) > 0) return result('escaped', step);
  }
  return result('undecided', maxSteps);
}

/** True when a crossing lies on the disk's annulus (the fate output's green bit). */
export function crossesDiskAnnulus(trace, disk = DISK_DEFAULTS) {
  return trace.diskCrossings.some((c) => c.r >= disk.inner && c.r <= disk.outer);
}
