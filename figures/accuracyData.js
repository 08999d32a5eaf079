// The numbers behind the accuracy figure, computed on the CPU with the
// physics core: for each method and a sweep of its step factor, the mean
// steps per ray and the worst sky-direction error at infinity (against the
// exact reference) over a fan of rays from r0 = 20 with b from 1.05 bc to 7 bc.

import { B_CRIT } from '../src/physics/constants.js';
import { exactRay } from '../src/physics/exact.js';
import { QUALITY_PRESETS } from '../src/physics/presets.js';
import { fromTetrad, renderPoint, skyDirection, sphericalPhotonOrbit, kerrPhotonOrbitRadii, zamo } from '../src/physics/kerr.js';
import { traceKerrRay } from '../src/physics/kerrRay.js';
import { resolveScene } from '../src/physics/scene.js';
import { traceDirection } from '../src/physics/trace.js';
import { angleBetween } from '../src/physics/vec3.js';

const R0 = 20;
export const B_OVER_BC = [1.05, 1.1, 1.3, 1.6, 2, 3, 5, 7];

export const SWEEPS = {
  verlet: { label: 'Verlet in 3-D (the seed’s march)', factors: [0.4, 0.24, 0.12, 0.06, 0.03], rule: (k) => ({ method: 'verlet', stepFactor: k, minStep: k / 6, maxStep: 0.7 * (k / 0.12), diskStep: 0.085, maxSteps: 20000 }) },
  plane: { label: 'RK4 in the ray’s plane', factors: [0.6, 0.4, 0.3, 0.15, 0.08, 0.04, 0.02], rule: (k) => ({ method: 'plane', stepFactor: k, uFloor: 0.05, maxSteps: 20000 }) },
};

function fan() {
  return B_OVER_BC.map((ratio) => {
    const b = ratio * B_CRIT;
    const sinTheta = 1 / (R0 * Math.sqrt(1 / (b * b) + 1 / R0 ** 3));
    const exact = exactRay({ r0: R0, eps: ratio - 1, sr: -1 });
    return { origin: [R0, 0, 0], direction: [-Math.sqrt(1 - sinTheta * sinTheta), 0, sinTheta], phiInf: exact.phiTotal };
  });
}

/**
 * The fan's camera with a step rule: at r0 = 20 on +x, its directions taken as
 * they are (the coordinate model), no disk, as the renderer would march them (trace.js).
 */
const fanScene = (rule) => resolveScene({ camera: { position: [R0, 0, 0], model: 'coordinate' }, quality: rule, effects: { disk: false } });

/** { steps, error } of one step rule over the fan. */
export function measureRule(rule, rays = fan()) {
  let steps = 0;
  let error = 0;
  const scene = fanScene(rule);
  for (const ray of rays) {
    const t = traceDirection(scene, ray.direction);
    steps += t.steps;
    const angle = Math.atan2(t.direction[2], t.direction[0]) - ray.phiInf;
    error = Math.max(error, Math.abs(Math.atan2(Math.sin(angle), Math.cos(angle))));
  }
  return { steps: steps / rays.length, error: Math.max(error, 1e-16) };
}

/**
 * The spinning hole's fan (section 9): from a ZAMO camera at r0 = 20 in the
 * disk's plane, rays in that plane with ξ the same multiples of the critical
 * ξ of each sense (with the spin and against it), where the camera can see
 * them (|n_φ| < 1), each with its direction at infinity from the reference
 * (kerrRay.js at 1e-13). From 1.6 times critical only: closer in, a ray by
 * this hole winds so often that the reference itself is only good to 1e-4
 * (its answers at 1e-12 and 1e-13 differ by that at 1.05).
 */
export const KERR_RATIOS = B_OVER_BC.filter((ratio) => ratio >= 1.6);
export const KERR_SPIN = 0.998;
function kerrFan() {
  const spin = KERR_SPIN;
  const position = renderPoint(R0, Math.PI / 2, 0, spin);
  const { camera } = kerrFanScene(position, 'default');
  const { omega, varpi, alpha } = zamo(R0, Math.PI / 2, spin);
  const radii = kerrPhotonOrbitRadii(spin);
  const rays = [];
  for (const r of [radii.prograde, radii.retrograde]) {
    const critical = sphericalPhotonOrbit(r, spin).xi;
    for (const ratio of KERR_RATIOS) {
      const xi = ratio * critical;
      const nphi = (-xi * alpha) / (varpi * (1 - omega * xi));
      if (!(Math.abs(nphi) < 0.999)) continue;
      const n = [-Math.sqrt(1 - nphi * nphi), 0, nphi];
      const exact = traceKerrRay(spin, R0, Math.PI / 2, n, { tolerance: 1e-13 });
      const local = fromTetrad(camera.axes, n);
      rays.push({ local, sky: skyDirection(exact.thetaInf, exact.phiInf) });
    }
  }
  return { position, rays };
}

/** The spinning fan's ZAMO camera with a step rule: { scene, camera (its kerrCamera) }. */
function kerrFanScene(position, rule) {
  const scene = resolveScene({ spin: KERR_SPIN, camera: { position }, quality: rule, effects: { disk: false } });
  return { scene, camera: scene.kerr };
}

/** { steps, error } of the Kerr march with one step rule over the spinning fan. */
export function measureKerrRule(rule, { position, rays } = kerrFan()) {
  let steps = 0;
  let error = 0;
  const { scene } = kerrFanScene(position, rule);
  for (const ray of rays) {
    const m = traceDirection(scene, ray.local);
    steps += m.steps;
    error = Math.max(error, angleBetween(m.direction, ray.sky));
  }
  return { steps: steps / rays.length, error: Math.max(error, 1e-16) };
}

/** Every sweep's curve (the two Schwarzschild marches, and the Kerr march at spin 0.998) and every preset's point. */
export function accuracyCurves() {
  const rays = fan();
  const curves = Object.fromEntries(
    Object.entries(SWEEPS).map(([method, sweep]) => [method, { label: sweep.label, points: sweep.factors.map((k) => measureRule(sweep.rule(k), rays)) }]),
  );
  const spinning = kerrFan();
  curves.kerr = { label: `Kerr march, spin ${KERR_SPIN}`, points: SWEEPS.plane.factors.map((k) => measureKerrRule(SWEEPS.plane.rule(k), spinning)) };
  const presets = Object.fromEntries(Object.keys(QUALITY_PRESETS).map((name) => [name, { method: QUALITY_PRESETS[name].method, ...measureRule(name, rays) }]));
  return { curves, presets };
}
