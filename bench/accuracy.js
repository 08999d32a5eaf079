// The error half of the benchmark, on the CPU twin: for a grid of pixels of a
// scene, each preset's rays against the exact reference (src/physics/exact.js).
//
// - Image-space sky error: the angle on screen between where a background
//   point appears and where it appears in the exact image. With S(x) the exact
//   sky direction seen at screen position x and S̃(x) the preset's, the point
//   S̃(x) appears in the exact image at x + δ with S(x + δ) = S̃(x), so
//   δ = J⁻¹ (S̃ − S), J = ∂S/∂x (2×2, in a basis tangent to the sky at S,
//   by central differences of the exact map over ±1/4 pixel); the error is |δ|
//   converted to radians by the pixel's angular size. The lensing map's
//   compression near the shadow is what makes a large sky error small on screen.
// - Shadow-edge error: |b_edge/bc − 1|, b_edge the impact parameter where the
//   raw march (fate guard off) flips from capture to escape, by bisection, for
//   rays from the scene's camera radius; the shadow's angular radius has the same relative error.
// - Disk-crossing radius errors: the first and second crossings of y = 0
//   (k = 0, 1) against the exact orbit's radius at the same crossing azimuth
//   φ_c + kπ, relative, where both exist within r ≤ 40.
// Rays within |b/bc − 1| < 1e-3 are left out, as the targets say.

import { B_CRIT } from '../src/physics/constants.js';
import { cameraRay } from '../src/physics/camera.js';
import { exactRay } from '../src/physics/exact.js';
import { impactParameter, traceRay } from '../src/physics/integrator.js';
import { tracePixel } from '../src/physics/trace.js';
import { resolveQuality } from '../src/physics/presets.js';
import { planeOf } from '../src/physics/plane.js';
import { buildRayTable } from '../src/physics/rayTable.js';
import { addScaled, cross, dot, length, normalize, scale, sub } from '../src/physics/vec3.js';
import { resolveScene } from '../src/physics/scene.js';

export const NEAR_CRITICAL = 1e-3;
const CROSSING_MAX_R = 40;

/** The exact picture of one ray: fate, sky direction, and the k-th crossing radius. */
function exactPicture(origin, direction) {
  const plane = planeOf(origin, direction);
  const r0 = length(origin);
  const { b } = impactParameter(origin, direction);
  const sr = dot(origin, direction) < 0 ? -1 : 1;
  const ray = exactRay({ r0, b, sr });
  const sky = ray.fate === 'escape' ? addScaled(scale(plane.e1, Math.cos(ray.phiTotal)), plane.e2, Math.sin(ray.phiTotal)) : null;
  return { plane, b, ray, sky };
}

/** The azimuth of the k-th crossing of y = 0 after the start, in the ray's plane. */
function crossingPhi(plane, k) {
  const first = Math.atan2(plane.e2[1], plane.e1[1]) + Math.PI / 2;
  const base = first - Math.floor(first / Math.PI) * Math.PI; // in [0, π)
  return base + k * Math.PI;
}

function tangentBasis(s) {
  const helper = Math.abs(s[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const t1 = normalize(cross(helper, s));
  return [t1, cross(s, t1)];
}

function screenError(camera, width, height, px, py, exactSky, approxSky, pixelAngle) {
  const h = 0.25;
  const at = (x, y) => {
    const { origin, direction } = cameraRay(camera, width, height, x, y);
    return exactPicture(origin, direction).sky;
  };
  const samples = [at(px + h, py), at(px - h, py), at(px, py + h), at(px, py - h)];
  if (samples.some((s) => !s)) return null; // the neighbourhood straddles the shadow's edge
  const [t1, t2] = tangentBasis(exactSky);
  const dx = scale(sub(samples[0], samples[1]), 1 / (2 * h));
  const dy = scale(sub(samples[2], samples[3]), 1 / (2 * h));
  const J = [[dot(dx, t1), dot(dy, t1)], [dot(dx, t2), dot(dy, t2)]];
  const det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  if (!(Math.abs(det) > 0)) return null;
  const d = sub(approxSky, exactSky);
  const e = [dot(d, t1), dot(d, t2)];
  const dpx = (J[1][1] * e[0] - J[0][1] * e[1]) / det;
  const dpy = (-J[1][0] * e[0] + J[0][0] * e[1]) / det;
  return Math.hypot(dpx, dpy) * pixelAngle;
}

/** b where the raw march flips from capture to escape, for inward rays from r0. */
export function shadowEdgeB(quality, r0) {
  const rule = { ...resolveQuality(quality), fateGuard: false };
  const fate = (b) => {
    const sinTheta = 1 / (r0 * Math.sqrt(1 / (b * b) + 1 / r0 ** 3));
    return traceRay([0, 0, r0], [sinTheta, 0, -Math.sqrt(1 - sinTheta * sinTheta)], { quality: rule, disk: null }).fate;
  };
  let lo = B_CRIT * 0.97;
  let hi = B_CRIT * 1.03;
  for (let i = 0; i < 40; i++) {
    const mid = (lo + hi) / 2;
    if (fate(mid) === 'escaped') hi = mid;
    else lo = mid;
  }
  return (lo + hi) / 2;
}

const percentile = (values, q) => {
  if (!values.length) return 0;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
};

/**
 * Errors and step counts of `quality` on a width×height grid of the scene;
 * `table`: its rays from the camera radius's ray table (rayTable.js) where it serves them, as a dragged split frame's.
 */
export function measureAccuracy(sceneOptions, quality, { width = 48, height = 27, table = false } = {}) {
  // The rays alone, as the renderer marches them (trace.js), without the disk's light (and so
  // without the Verlet march's finer steps in the disk's slab): the errors are the march's.
  const scene = resolveScene({ ...sceneOptions, quality, effects: { ...sceneOptions.effects, disk: false } });
  const { camera } = scene;
  const rayTable = table ? buildRayTable(length(camera.position), scene.quality) : null;
  const pixelAngle = (2 * Math.tan((camera.fov * Math.PI) / 360)) / height;
  const sky = [];
  const crossing = [[], []];
  const steps = [];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const px = x + 0.5;
      const py = y + 0.5;
      const { origin, direction } = cameraRay(camera, width, height, px, py);
      const trace = tracePixel(scene, width, height, px, py, { table: rayTable });
      steps.push(trace.steps);
      const exact = exactPicture(origin, direction);
      if (Math.abs(exact.b / B_CRIT - 1) < NEAR_CRITICAL) continue;
      if (exact.sky && trace.fate === 'escaped') {
        const e = screenError(camera, width, height, px, py, exact.sky, trace.direction, pixelAngle);
        if (e !== null) sky.push(e);
      }
      for (let k = 0; k < 2; k++) {
        const found = trace.crossings[k];
        const rExact = exact.ray.radiusAtPhi(crossingPhi(exact.plane, k));
        if (!found || rExact === null || rExact > CROSSING_MAX_R) continue;
        crossing[k].push(Math.abs(found.r - rExact) / rExact);
      }
    }
  }
  const r0 = length(camera.position);
  return {
    sky: { max: Math.max(0, ...sky), median: percentile(sky, 0.5), count: sky.length },
    shadowEdge: Math.abs(shadowEdgeB(scene.quality, r0) / B_CRIT - 1),
    crossing0: { max: Math.max(0, ...crossing[0]), median: percentile(crossing[0], 0.5), count: crossing[0].length },
    crossing1: { max: Math.max(0, ...crossing[1]), median: percentile(crossing[1], 0.5), count: crossing[1].length },
    steps: { mean: steps.reduce((a, b) => a + b, 0) / steps.length, max: Math.max(...steps) },
  };
}
