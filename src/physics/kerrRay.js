// A ray from a ZAMO camera near a spinning hole, traced backwards in double
// precision: the CPU reference the Kerr shader's float32 march is held to.
// Mino time λ (for light, dλ = dσ/Σ, σ the affine parameter) with the second-order forms
// d²r/dλ² = R′(r)/2 and d²θ/dλ² = Θ′(θ)/2, which need no sign bookkeeping at
// turning points, and dφ/dλ from the constants (ξ = L_z/E, η = Q/E²);
// Dormand–Prince 5(4) with adaptive steps; each crossing of the disk plane
// θ = π/2 found by Newton on a partial step. Conventions: src/physics/kerr.js.

import { MASS } from './constants.js';
import { kerrHorizons, kerrMetricFunctions, keplerOmega, zamo } from './kerr.js';

const M = MASS;
const HALF_PI = Math.PI / 2;
/** Beyond this radius the rest of the bending, ∝ 1/r, is added in closed form (its error ∝ 1/r²). */
const FAR = 1e6;

/**
 * The constants of the photon the ZAMO camera at (r0, θ0) sees arriving from
 * the unit direction n = (n_r, n_θ, n_φ) of its frame: { xi, eta, Ecam, vr, vtheta },
 * vr and vtheta the backward ray's dr/dλ and dθ/dλ at the camera.
 */
export function zamoPhoton(spin, r0, theta0, n) {
  const a = spin * M;
  const length = Math.hypot(n[0], n[1], n[2]);
  const [nr, nt, np] = n.map((c) => c / length);
  const { omega, varpi, alpha } = zamo(r0, theta0, spin);
  const { sigma, delta } = kerrMetricFunctions(r0, theta0, spin);
  const Ecam = 1 / (alpha - omega * varpi * np);
  const xi = -varpi * Ecam * np;
  const ptheta = -Math.sqrt(sigma) * Ecam * nt;
  const cos = Math.cos(theta0);
  const sin = Math.sin(theta0);
  const eta = ptheta * ptheta + cos * cos * ((xi * xi) / (sin * sin) - a * a);
  return { xi, eta, Ecam, vr: nr * Math.sqrt(sigma * delta) * Ecam, vtheta: nt * Math.sqrt(sigma) * Ecam };
}

/** The radial and polar potentials R(r), Θ(θ) of a photon (ξ, η). */
export function kerrPotentials(r, theta, spin, xi, eta) {
  const a = spin * M;
  const delta = r * r - 2 * M * r + a * a;
  const cos = Math.cos(theta);
  const sin = Math.sin(theta);
  return {
    R: (r * r + a * a - a * xi) ** 2 - delta * (eta + (xi - a) ** 2),
    Theta: eta + a * a * cos * cos - (xi * xi * cos * cos) / (sin * sin),
  };
}

/** g = ν_camera/ν_emitter for gas on the prograde circular orbit at r (BPT's u^t), the camera's E_cam included. */
export function kerrDiskShift(r, spin, xi, Ecam) {
  const a = spin * M;
  const s = Math.sqrt(M);
  const ut = (r ** 1.5 + a * s) / (r ** 0.75 * Math.sqrt(r ** 1.5 - 3 * M * Math.sqrt(r) + 2 * a * s));
  return Ecam / (ut * (1 - keplerOmega(r, spin) * xi));
}

// Dormand–Prince 5(4) tableau (the system is autonomous: no nodes needed).
const A = [
  [],
  [1 / 5],
  [3 / 40, 9 / 40],
  [44 / 45, -56 / 15, 32 / 9],
  [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
  [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
  [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
];
const B5 = [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0];
const B4 = [5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40];

/** Σ_j weights[j]·k[j][i], in the order j = 0, 1, … (a plain loop: this is the reference's inner loop). */
function weighted(weights, k, i) {
  let sum = 0;
  for (let j = 0; j < weights.length; j++) sum += weights[j] * k[j][i];
  return sum;
}

function dopriStep(f, y, h) {
  const n = y.length;
  const k = [];
  for (let s = 0; s < 7; s++) {
    const ys = new Array(n);
    for (let i = 0; i < n; i++) ys[i] = y[i] + h * weighted(A[s], k, i);
    k.push(f(ys));
  }
  const y5 = new Array(n);
  const y4 = new Array(n);
  for (let i = 0; i < n; i++) {
    y5[i] = y[i] + h * weighted(B5, k, i);
    y4[i] = y[i] + h * weighted(B4, k, i);
  }
  return { y5, y4 };
}

/**
 * Traces the ray the ZAMO camera at (r0, θ0, φ0 = 0) sees arriving from n.
 * Returns { fate: 'escape' | 'capture' | 'undecided', thetaInf, phiInf (BL,
 * unwrapped), crossings: [{ r, phi, g (r ≥ the prograde ISCO: see kerrDiskShift) }],
 * xi, eta, Ecam, steps }.
 */
export function traceKerrRay(spin, r0, theta0, n, { tolerance = 1e-12, maxSteps = 200000 } = {}) {
  const a = spin * M;
  const photon = zamoPhoton(spin, r0, theta0, n);
  const { xi, eta, Ecam } = photon;
  const rPlus = kerrHorizons(spin).outer;
  // y = (r, dr/dλ, θ, dθ/dλ, φ) of the backward ray; φ runs backwards along the physical photon's dφ/dλ.
  const f = ([r, vr, theta, vtheta]) => {
    const delta = r * r - 2 * M * r + a * a;
    const sin = Math.sin(theta);
    const cos = Math.cos(theta);
    const P = r * r + a * a - a * xi;
    const dR = 4 * r * P - (2 * r - 2 * M) * (eta + (xi - a) ** 2);
    const dTheta = -2 * a * a * sin * cos + (2 * xi * xi * cos) / (sin * sin * sin);
    return [vr, dR / 2, vtheta, dTheta / 2, -((a * (2 * M * r - a * xi)) / delta + xi / (sin * sin))];
  };
  let y = [r0, photon.vr, theta0, photon.vtheta, 0];
  let h = 1e-3 / Math.max(1, Math.abs(photon.vr) / (r0 * r0));
  const crossings = [];
  const result = (fate, extra = {}) => ({ fate, crossings, xi, eta, Ecam, thetaInf: null, phiInf: null, ...extra });
  for (let step = 0; step < maxSteps; step++) {
    const { y5, y4 } = dopriStep(f, y, h);
    const scale = y.map((v, i) => tolerance * (1 + Math.abs(v) + Math.abs(y5[i])));
    const error = Math.max(...y5.map((v, i) => Math.abs(v - y4[i]) / scale[i]));
    if (!(error <= 1)) {
      h *= Math.max(0.1, 0.9 * error ** -0.2);
      if (!(Math.abs(h) > 1e-300)) return result('undecided', { steps: step });
      continue;
    }
    // The disk plane crossed within this step: Newton on θ(h′) = π/2 from the step's start.
    if ((y[2] - HALF_PI) * (y5[2] - HALF_PI) < 0) {
      let hc = (h * (HALF_PI - y[2])) / (y5[2] - y[2]);
      let yc = y5;
      for (let i = 0; i < 6; i++) {
        yc = dopriStep(f, y, hc).y5;
        hc -= (yc[2] - HALF_PI) / yc[3];
      }
      yc = dopriStep(f, y, hc).y5;
      crossings.push({ r: yc[0], phi: yc[4], g: kerrDiskShift(yc[0], spin, xi, Ecam) });
    }
    y = y5;
    if (y[0] <= rPlus * (1 + 1e-9)) return result('capture', { steps: step });
    if (y[0] >= FAR && y[1] > 0) {
      // What is left of the bending beyond r, to first order in 1/r: dr/dλ → r², so
      // ∫ dθ = ∫ (dθ/dλ)/(dr/dλ) dr → (dθ/dλ)·r/(dr/dλ), and dφ likewise with dφ/dλ → −ξ/sin²θ.
      const [r, vr, theta, vtheta, phi] = y;
      const sin = Math.sin(theta);
      return result('escape', { thetaInf: theta + vtheta * (r / vr), phiInf: phi - (xi / (sin * sin)) * (r / vr), steps: step });
    }
    h *= Math.min(5, 0.9 * Math.max(error, 1e-10) ** -0.2);
  }
  return result('undecided', { steps: maxSteps });
}
