// The numbers behind the ray-plane figure (article §4): one camera ray traced
// with the 'reference' preset and drawn in its own orbital plane, with the
// line where that plane cuts the disk's plane. The ray meets the disk plane
// only on that line, at φ = φ₀ + kπ from the camera's direction: the angles
// the default march lands a step on exactly (src/physics/plane.js).

import { B_CRIT } from '../src/physics/constants.js';
import { firstCrossing, planeOf } from '../src/physics/plane.js';
import { traceRay } from '../src/physics/integrator.js';
import { dot } from '../src/physics/vec3.js';

/**
 * The figure's ray: from a camera at r0 = 12, `elevation` degrees above the
 * disk plane, aimed past the hole sideways (along z) with b just above bc, so
 * it winds round the photon sphere and crosses the disk plane several times.
 */
export const FIGURE_RAY = Object.freeze({ r0: 12, bOverBc: 1.003, elevation: 30 });

/** The camera's position, and a direction from it with impact parameter b in the plane of its radial and ẑ. */
function aim(r0, b, elevation) {
  const e = (elevation * Math.PI) / 180;
  const rhat = [Math.cos(e), Math.sin(e), 0];
  const sinTheta = 1 / (r0 * Math.sqrt(1 / (b * b) + 1 / r0 ** 3)); // angle from the inward radial (coordinate directions)
  const cosTheta = Math.sqrt(1 - sinTheta * sinTheta);
  return { origin: rhat.map((c) => c * r0), direction: [-cosTheta * rhat[0], -cosTheta * rhat[1], sinTheta] };
}

/** { path: [[x, y]] in the plane (rs), crossings: [{ x, y, phi, r }], first (φ₀), fate, b } */
export function rayInPlane({ r0, bOverBc, elevation } = FIGURE_RAY) {
  const { origin, direction } = aim(r0, bOverBc * B_CRIT, elevation);
  const plane = planeOf(origin, direction);
  const trace = traceRay(origin, direction, { quality: 'reference', record: true, disk: null });
  const project = (p) => [dot(p, plane.e1), dot(p, plane.e2)];
  const path = trace.path.filter((p) => Math.hypot(...p) < 3 * r0).map(project);
  const { first } = firstCrossing(plane.e1, plane.e2);
  // The march records crossings in order; the k-th lies at φ₀ + kπ (φ measured from the camera's direction).
  const crossings = trace.diskCrossings.map((c, k) => {
    const [x, y] = project(c.point);
    return { x, y, r: c.r, k, phi: first + k * Math.PI };
  });
  return { path, crossings, first, fate: trace.fate, b: trace.b, camera: project(origin) };
}
