// Exact Schwarzschild light bending, independent of the ray march: closed
// forms in elliptic integrals for the orbit u(φ), u = 1/r, of
//   (du/dφ)² = P(u) = u³ − u² + 1/b²     (Chandrasekhar 1983, §20).
// The tests check the march against these, and the page uses them to show
// live errors. Near b = bc everything is written in ε = b/bc − 1, since the
// two outer roots of P merge there and differences of them lose digits.

import { B_CRIT, R_HORIZON } from './constants.js';
import { cubicIntegral, ellipticF, ellipticKc } from './elliptic.js';

const THIRD = 1 / 3;

/**
 * Roots of P for b > bc: uA < 0 < uT ≤ uB, with uT = 1/r_min the turning
 * point of a ray from infinity and uB the inner turning point (r < 1.5).
 * cos θ = 1 − 27/(2b²), u_k = 1/3 + (2/3) cos(θ/3 − 2πk/3); with θ = π − ψ,
 * ψ = 2 asin √(δ/2), δ = 1 + cos θ = 2ε(2 + ε)/(1 + ε)² exact in ε.
 */
export function turningRoots(eps) {
  if (!(eps > 0)) throw new RangeError(`turningRoots: needs b > bc (ε > 0), got ε = ${eps}`);
  const delta = (2 * eps * (2 + eps)) / ((1 + eps) * (1 + eps));
  const psi = 2 * Math.asin(Math.min(1, Math.sqrt(delta / 2)));
  const x = psi / 3;
  const uA = THIRD - (2 / 3) * Math.cos(x);
  let uT = THIRD + (2 / 3) * Math.cos(Math.PI / 3 + x);
  const uB = THIRD + (2 / 3) * Math.cos(Math.PI / 3 - x);
  // uB − uT = (4/3) sin(π/3) sin x, free of the cancellation of the raw difference.
  const gapTB = (4 / 3) * Math.sin(Math.PI / 3) * Math.sin(x);
  // Far from the double root one Newton step polishes uT (≈ 1/b, small) to full precision.
  const b = B_CRIT * (1 + eps);
  if (eps > 1e-2) uT -= (uT * uT * uT - uT * uT + 1 / (b * b)) / (3 * uT * uT - 2 * uT);
  return { uA, uT, uB, gapTB };
}

/** Closest approach r_min of a ray from infinity with impact parameter b = bc(1 + ε). */
export const closestApproach = (eps) => 1 / turningRoots(eps).uT;

/**
 * Total deflection α of a ray from infinity back to infinity, b = bc(1 + ε):
 * Darwin (1959) with P = r_min, Q = √((P − 1)(P + 3)):
 *   α = 4 √(P/Q) [K(m) − F(ζ | m)] − π,  m = (Q − P + 3)/(2Q),
 *   sin² ζ = (Q − P + 1)/(Q − P + 3).
 * 1 − m = 2(2P − 3)/(Q(Q + 3 − P)) keeps the logarithmic divergence at bc exact.
 */
export function deflectionAtEpsilon(eps) {
  const { uT } = turningRoots(eps);
  const P = 1 / uT;
  const Q = Math.sqrt((P - 1) * (P + 3));
  // 2P − 3 = 3(2/3 − uT)/uT, written from the roots to keep its digits near bc.
  const twoPm3 = (3 * ((2 / 3 - uT) / uT));
  const oneMinusM = (2 * twoPm3) / (Q * (Q + 3 - P));
  const m = 1 - oneMinusM;
  const zeta = Math.asin(Math.sqrt((Q - P + 1) / (Q - P + 3)));
  return 4 * Math.sqrt(P / Q) * (ellipticKc(oneMinusM) - ellipticF(zeta, m)) - Math.PI;
}

/** Total deflection from infinity for impact parameter b > bc. */
export function deflectionFromInfinity(b) {
  if (!(b > B_CRIT)) throw new RangeError(`deflectionFromInfinity: b must exceed bc = ${B_CRIT}, got ${b}`);
  return deflectionAtEpsilon(b / B_CRIT - 1);
}

/**
 * The azimuth swept while u goes monotonically from y to x (y < x), for a ray
 * of impact parameter b = bc(1 + ε). Three real roots (ε > 0): Carlson's
 * closed form on whichever allowed interval holds [y, x]; one real root
 * (ε < 0): P has no zero for u > 0 and the smooth integral is done by quadrature.
 */
export function sweep(eps, y, x) {
  if (!(x > y)) return 0;
  if (eps <= 0) {
    const b = B_CRIT * (1 + eps);
    const invB2 = 1 / (b * b);
    return integrate((u) => 1 / Math.sqrt(u * u * u - u * u + invB2), y, x);
  }
  const { uA, uT, uB, gapTB } = turningRoots(eps);
  // Each factor of P, as a function of u, positive on the interval; the
  // factor that vanishes at a turning point uses gapTB there, not a difference.
  const outer = x <= uT;
  const factors = outer
    ? [(u) => u - uA, (u) => uT - u, (u) => (u === uT ? gapTB : uB - u)]
    : [(u) => u - uA, (u) => (u === uB ? gapTB : u - uT), (u) => u - uB];
  if (!outer && y < uB) throw new RangeError(`sweep: [${y}, ${x}] crosses the forbidden band (${uT}, ${uB})`);
  const at = (u) => factors.map((f) => Math.sqrt(Math.max(0, f(u))));
  return cubicIntegral(at(x), at(y), x - y);
}

import { integrate } from './quadrature.js';

/**
 * The exact ray from a camera at radius r0 with impact parameter b (or
 * b = bc(1 + eps) where given, for rays near the critical one), moving
 * outward (sr = +1) or inward (sr = −1). Its orbit is split into legs on which
 * u changes monotonically; φ is measured from the camera's position vector.
 */
export function exactRay({ r0, b, eps, sr }) {
  if (eps === undefined) eps = b / B_CRIT - 1;
  if (eps === 0) throw new RangeError('exactRay: b = bc exactly orbits forever; give b ≠ bc');
  if (sr !== 1 && sr !== -1) throw new RangeError(`exactRay: sr must be +1 or −1, got ${sr}`);
  const u0 = 1 / r0;
  const uH = 1 / R_HORIZON;
  const legs = [];
  let fate;
  let turningRadius = null;
  const leg = (from, to) => legs.push({ from, to });
  if (eps > 0) {
    const { uT, uB } = turningRoots(eps);
    if (u0 <= uT) {
      if (sr < 0) {
        leg(u0, uT);
        turningRadius = 1 / uT;
      }
      leg(sr < 0 ? uT : u0, 0);
      fate = 'escape';
    } else if (u0 >= uB) {
      if (sr > 0) {
        leg(u0, uB);
        turningRadius = 1 / uB;
      }
      leg(sr > 0 ? uB : u0, uH);
      fate = 'capture';
    } else {
      throw new RangeError(`exactRay: r0 = ${r0} lies where no ray of this b can be`);
    }
  } else {
    leg(u0, sr < 0 ? uH : 0);
    fate = sr < 0 ? 'capture' : 'escape';
  }
  let phi = 0;
  for (const l of legs) {
    l.phiFrom = phi;
    phi += sweep(eps, Math.min(l.from, l.to), Math.max(l.from, l.to));
    l.phiTo = phi;
  }
  const last = legs[legs.length - 1];
  const b2 = (B_CRIT * (1 + eps)) ** 2;
  return {
    fate,
    turningRadius,
    phiTotal: phi,
    legs,
    /** φ where the final leg reaches radius r1 (escaping rays: r1 ≥ r0 on the way out). */
    phiAtRadius(r1) {
      const u1 = 1 / r1;
      return last.phiFrom + sweep(eps, Math.min(last.from, u1), Math.max(last.from, u1));
    },
    /** Polar angle, in the orbital plane, of the velocity when the final leg reaches r1. */
    velocityDirectionAt(r1) {
      const u1 = 1 / r1;
      const slope = Math.sqrt(Math.max(0, u1 * u1 * u1 - u1 * u1 + 1 / b2)); // |du/dφ|
      const outward = last.to < last.from;
      return this.phiAtRadius(r1) + Math.atan2(u1, outward ? slope : -slope);
    },
    /** Radius at azimuth φ (0 ≤ φ ≤ phiTotal), by bisection on the closed form. */
    radiusAtPhi(target) {
      const l = legs.find((it) => target <= it.phiTo) ?? null;
      if (!l || target < 0) return null;
      let lo = l.from;
      let hi = l.to;
      const phiOf = (u) => l.phiFrom + sweep(eps, Math.min(l.from, u), Math.max(l.from, u));
      for (let i = 0; i < 200 && lo !== hi; i++) {
        const mid = (lo + hi) / 2;
        if (mid === lo || mid === hi) break;
        if (phiOf(mid) < target) lo = mid;
        else hi = mid;
      }
      return 1 / ((lo + hi) / 2);
    },
  };
}
