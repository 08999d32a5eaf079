// in:   a camera radius r0 and a plane preset's step rule; then a ray's origin (at r0) and coordinate direction
// out:  the table of every ray's path at r0 (buildRayTable); a ray's fate, direction at infinity and disk crossings from it (lookupRay)
// twin: shaders/rayTable.glsl (marchTable)
//
// A Schwarzschild ray lies in the plane of the hole, the camera and its
// direction, and its path there, u = 1/r against the azimuth φ swept from the
// camera, depends only on r0 and the angle ψ between the ray's direction and
// the outward radial one (cot ψ = −w/u, w = du/dφ: the impact parameter b and
// the radial sign, as ψ gives them at r0). So every pixel of every camera
// orientation at r0, moving or not (the aberration is done before: the ray's
// coordinate direction is the key), shares one family of paths. It is marched
// once per radius with the preset's RK4 in φ (plane.js), into rows of (u, w)
// at evenly spaced fractions of each path's sweep, and a pixel finds its fate,
// its direction at infinity and its disk crossings by interpolation: cubic
// Lagrange across four rows, cubic Hermite along φ (w' = (3/2)u² − u is known).
//
// The sweep diverges like −ln|ψ − ψc| at the critical angle ψc (b = bc: the
// photon sphere, Chandrasekhar 1983 §20; the rays of the photon ring), so the
// rows are spaced evenly in a key (tableKey) that is ln|ψ − ψc| near ψc, where
// the sweep is linear in it, ln of the angle from the radius near a radius,
// where a path's shape scales with that angle, and even between. Rays the rows do not
// serve to the march's accuracy are marched: within TABLE_GUARD of ψc (their
// fate is the march's own to decide: the fate guard; the rows nearest it wind
// about twice round the photon sphere), and within TABLE_RADIAL of a radius.
// Escaped rays are below ψc, captured ones above it, at every r0 outside the horizon.

import { B_CRIT, R_HORIZON } from './constants.js';
import { firstCrossing, planeOf, planeStep, rk4Step } from './plane.js';
import { addScaled, normalize, scale } from './vec3.js';

/** Rows on each side of ψc, and the (u, w) samples a row holds after its header texel. */
export const TABLE_ROWS = 512;
export const TABLE_COLUMNS = 256;
/** The scale of the key's logarithm at ψc: rows farther than β from ψc are spaced geometrically. */
export const TABLE_BETA = 1e-6;
/** The rows start where Q = 2 tan(|ψ − ψc|/2) (the angle itself, to 1e-10 here) is TABLE_GUARD; nearer ψc a ray is marched. */
export const TABLE_GUARD = 3e-5;
/** And at the radius (ψ = 0 or π) the same, with the radius's own scale: a ray within TABLE_RADIAL of it is marched. */
export const TABLE_RADIAL = 1e-4;
/** The smallest camera radius served: nearer the horizon, and inside it, rays are marched. */
export const TABLE_MIN_RADIUS = 1.02 * R_HORIZON;
/** The largest: past it the shadow (π − ψc ≈ bc/r0) is so small that its side's rows would crowd into the guards; rays are marched. */
export const TABLE_MAX_RADIUS = 2000;
/** Texels a row takes: a header (its sweep; y unused) and the samples. */
export const TABLE_WIDTH = TABLE_COLUMNS + 1;

/** Whether a camera at radius r0 has a table (else every ray is marched). */
export const tableServes = (r0) => r0 >= TABLE_MIN_RADIUS && r0 <= TABLE_MAX_RADIUS;

/** ψc at r0: cot² ψc = r0²/bc² − 1 + 1/r0 (b = bc), the root past π/2 outside the photon sphere. */
export function criticalAngle(r0) {
  const cot2 = Math.max(0, (r0 * r0) / (B_CRIT * B_CRIT) - 1 + 1 / r0);
  return Math.atan2(1, (r0 > 1.5 ? -1 : 1) * Math.sqrt(cot2));
}

/**
 * The key of a ray on its side of ψc, from Q = 2 tan(q/2), q = |ψ − ψc|, and
 * P = 2 tan(p/2), p its angle from the radius on that side (ψ below ψc, π − ψ
 * above): ln(1 + Q/β) − ln(1 + P/TABLE_RADIAL), which spaces the rows
 * geometrically towards ψc (where the sweep grows like −ln q) and towards the
 * radius (where a path's shape scales with p), and evenly between. Half-angle
 * tangents because a ray gives them without an arctangent, 2 sin/(1 + cos):
 * GLSL's atan need only be good to 4096 ulp, which a key needs a thousand times better.
 */
export const tableKey = (Q, P) => Math.log1p(Q / TABLE_BETA) - Math.log1p(P / TABLE_RADIAL);

/** 2 tan(a/2) of the angle a ∈ [0, π] whose sine and cosine are given, each way round where it keeps its digits (twin: halfTangent). */
export const halfTangent = (sine, cosine) => (cosine >= 0 ? (2 * sine) / (1 + cosine) : (2 * (1 - cosine)) / sine);

/** The key of the ray at angle q from ψc on a side that spans `span`. */
const keyAt = (q, span) => tableKey(2 * Math.tan(q / 2), 2 * Math.tan((span - q) / 2));

/** The table's keys at r0: ψc, and per side (0: ψ < ψc, escaped; 1: above, captured) its span, first key and key step. */
export function tableKeys(r0) {
  const psiCrit = criticalAngle(r0);
  const span = [psiCrit, Math.PI - psiCrit];
  const [guard, radial] = [TABLE_GUARD, TABLE_RADIAL].map((t) => 2 * Math.atan(t / 2));
  const first = span.map((a) => keyAt(guard, a));
  const last = span.map((a) => keyAt(a - radial, a));
  return { r0, psiCrit, span, first, step: first.map((f, side) => (last[side] - f) / (TABLE_ROWS - 1)), guard, radial };
}

/** ψ of row `row` on `side`: its key inverted by bisection (the key rises with q). */
function rowAngle(keys, side, row) {
  const key = keys.first[side] + row * keys.step[side];
  const span = keys.span[side];
  let lo = keys.guard;
  let hi = span - keys.radial;
  for (let i = 0; i < 100 && hi - lo > 1e-16 * span; i++) {
    const mid = 0.5 * (lo + hi);
    if (keyAt(mid, span) < key) lo = mid;
    else hi = mid;
  }
  const q = 0.5 * (lo + hi);
  return side === 0 ? keys.psiCrit - q : keys.psiCrit + q;
}

/**
 * The sweep to a path's end from (u, w) at φ = 0: where u reaches 0 (escaped)
 * or 1/R_HORIZON rising (captured), each found by Newton's method on RK4
 * steps from the last step's start, as skyAt finds φ∞.
 */
function pathSweep(u0, w0, rule, captured) {
  let u = u0;
  let w = w0;
  let phi = 0;
  const target = captured ? 1 / R_HORIZON : 0;
  for (let step = 0; step < rule.maxSteps * 100; step++) {
    const dphi = planeStep(u, w, rule);
    const [un, wn] = rk4Step(u, w, dphi);
    if (captured ? un >= target && wn > 0 : un <= 0) {
      let d = (target - u) / w;
      for (let i = 0; i < 3; i++) {
        const [ue, we] = rk4Step(u, w, d);
        d -= (ue - target) / we;
      }
      return phi + d;
    }
    u = un;
    w = wn;
    phi += dphi;
  }
  throw new Error(`buildRayTable: the path of w0/u0 = ${w0 / u0} did not end`);
}

/**
 * The ray table at camera radius r0 for the plane preset `rule`:
 * { keys, data } with data a Float32Array of 2·TABLE_ROWS rows of
 * TABLE_WIDTH (x, y) pairs (an RG32F texture's texels, row after row):
 * texel 0 of a row is (its sweep, 0), texel 1 + c
 * its (u, w) at φ = c / (TABLE_COLUMNS − 1) × its sweep.
 */
export function buildRayTable(r0, rule) {
  if (!tableServes(r0)) throw new RangeError(`buildRayTable: r0 must lie in [${TABLE_MIN_RADIUS}, ${TABLE_MAX_RADIUS}], got ${r0}`);
  const keys = tableKeys(r0);
  const data = new Float32Array(2 * TABLE_ROWS * TABLE_WIDTH * 2);
  const u0 = 1 / r0;
  for (let side = 0; side < 2; side++) {
    for (let row = 0; row < TABLE_ROWS; row++) {
      const psi = rowAngle(keys, side, row);
      const w0 = -u0 / Math.tan(psi);
      const base = (side * TABLE_ROWS + row) * TABLE_WIDTH * 2;
      const end = pathSweep(u0, w0, rule, side === 1);
      data[base] = end;
      // Again from the start, each step landing on the next sample's φ.
      const spacing = end / (TABLE_COLUMNS - 1);
      let u = u0;
      let w = w0;
      let phi = 0;
      data[base + 2] = u;
      data[base + 3] = w;
      for (let c = 1; c < TABLE_COLUMNS; c++) {
        const at = c * spacing;
        while (phi < at) {
          const plain = planeStep(u, w, rule);
          const last = plain >= at - phi;
          [u, w] = rk4Step(u, w, last ? at - phi : plain);
          phi = last ? at : phi + plain;
        }
        data[base + 2 + 2 * c] = u;
        data[base + 3 + 2 * c] = w;
      }
    }
  }
  return { keys, data };
}

/** Cubic Lagrange weights at t ∈ [0, 3] on the nodes 0, 1, 2, 3. */
function lagrange(t) {
  const a = t;
  const b = t - 1;
  const c = t - 2;
  const d = t - 3;
  return [(-b * c * d) / 6, (a * c * d) / 2, (-a * b * d) / 2, (a * b * c) / 6];
}

/** u'' = (3/2)u² − u: the Hermite tangent of w. */
const accelU = (u) => 1.5 * u * u - u;

/**
 * Where a ray sits among the rows, from its Q and P (tableKey): { first (the
 * stencil's first row), weights } or null (marched).
 */
export function tableStencil(keys, side, Q, P) {
  if (!(Q >= TABLE_GUARD && P >= TABLE_RADIAL)) return null;
  const t = (tableKey(Q, P) - keys.first[side]) / keys.step[side];
  const first = Math.min(Math.max(Math.floor(t) - 1, 0), TABLE_ROWS - 4);
  return { first, weights: lagrange(t - first) };
}

/** u and w of row `index` at the fraction `tau` of its own sweep (Hermite in φ between its samples). */
function rowState(data, index, tau) {
  const base = index * TABLE_WIDTH * 2;
  const spacing = data[base] / (TABLE_COLUMNS - 1);
  const x = tau * (TABLE_COLUMNS - 1);
  const c = Math.min(Math.floor(x), TABLE_COLUMNS - 2);
  const f = x - c;
  const at = base + 2 + 2 * c;
  const [ua, wa, ub, wb] = [data[at], data[at + 1], data[at + 2], data[at + 3]];
  const h00 = (1 + 2 * f) * (1 - f) * (1 - f);
  const h10 = f * (1 - f) * (1 - f);
  const h01 = f * f * (3 - 2 * f);
  const h11 = f * f * (f - 1);
  return [
    h00 * ua + h10 * spacing * wa + h01 * ub + h11 * spacing * wb,
    h00 * wa + h10 * spacing * accelU(ua) + h01 * wb + h11 * spacing * accelU(ub),
  ];
}

/**
 * The ray from `origin` (at the table's r0) along the coordinate direction
 * `direction`, from the table: { fate: 'escaped' | 'horizon', sweep (to
 * infinity or to the horizon), skyDirection (unit; null unless escaped),
 * diskCrossings: [{ point, r, direction }] (every crossing of y = 0 on the
 * way, as marchPlane lists them) }, or null where the table does not serve
 * the ray (then march it).
 */
export function lookupRay(table, origin, direction) {
  const plane = planeOf(origin, direction);
  if (!plane) return null;
  const { keys, data } = table;
  if (Math.abs(plane.r0 - keys.r0) > 1e-9 * keys.r0) throw new RangeError(`lookupRay: the ray starts at r = ${plane.r0}, the table is for r0 = ${keys.r0}`);
  const d = normalize(direction);
  const vr = d[0] * plane.e1[0] + d[1] * plane.e1[1] + d[2] * plane.e1[2];
  const s = Math.sqrt(Math.max(0, 1 - vr * vr));
  // ψ − ψc without the cancellation of the difference: the sine and cosine of (vr, s) turned back by ψc.
  const sinDelta = s * Math.cos(keys.psiCrit) - vr * Math.sin(keys.psiCrit);
  const cosDelta = vr * Math.cos(keys.psiCrit) + s * Math.sin(keys.psiCrit);
  const side = sinDelta < 0 ? 0 : 1;
  // The angle from the radius on that side: ψ, or π − ψ.
  const stencil = tableStencil(keys, side, halfTangent(Math.abs(sinDelta), cosDelta), halfTangent(s, side === 0 ? vr : -vr));
  if (!stencil) return null;
  const rows = [0, 1, 2, 3].map((i) => side * TABLE_ROWS + stencil.first + i);
  const blend = (values) => values.reduce((sum, v, i) => sum + stencil.weights[i] * v, 0);
  const sweep = blend(rows.map((index) => data[index * TABLE_WIDTH * 2]));
  const escaped = side === 0;
  const diskCrossings = [];
  const crossings = firstCrossing(plane.e1, plane.e2, 0);
  for (let k = crossings?.k ?? 0; crossings && crossings.first + k * Math.PI < sweep; k++) {
    const phi = crossings.first + k * Math.PI;
    const states = rows.map((index) => rowState(data, index, phi / sweep));
    const u = blend(states.map(([uu]) => uu));
    const w = blend(states.map(([, ww]) => ww));
    const er = addScaled(scale(plane.e1, Math.cos(phi)), plane.e2, Math.sin(phi));
    const ephi = addScaled(scale(plane.e1, -Math.sin(phi)), plane.e2, Math.cos(phi));
    const point = scale(er, 1 / u);
    point[1] = 0;
    diskCrossings.push({ point, r: 1 / u, direction: normalize(addScaled(scale(er, -w), ephi, u)) });
  }
  const skyDirection = escaped ? addScaled(scale(plane.e1, Math.cos(sweep)), plane.e2, Math.sin(sweep)) : null;
  return { fate: escaped ? 'escaped' : 'horizon', sweep, skyDirection, diskCrossings };
}
