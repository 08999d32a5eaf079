// in:   a camera option and a pixel (from the top-left, centres at +0.5)
// out:  { origin, direction, shift } of the pixel's ray
// twin: shaders/camera.glsl
//
// Pixel → ray, the CPU twin of shaders/camera.glsl.
//
// Two camera models (article §3, "the camera"):
// - 'static': a physical observer hovering at radius r0. Its pixels measure
//   angles in its own orthonormal frame, where the radial direction is
//   stretched: tan θ_local = √(1 − 1/r0) · tan θ_coord. The shadow's angular
//   radius then obeys Synge's sin ψ = bc √(1 − 1/r0) / r0.
// - 'coordinate': the pixel direction is used as the flat-embedding direction
//   directly (the seed's camera; its shadow is too large close in).

import { R_HORIZON } from './constants.js';
import { ORBIT_DEFAULTS, orbitPosition } from './orbit.js';
import { addScaled, cross, dot, isFiniteVec3, length, normalize, sub } from './vec3.js';
import { aberrateToStatic, checkVelocity, motionVelocity, observerShift } from './motion.js';
import { isRainCamera, rainObserverFactorInv, rainRay } from './rain.js';

export { orbitPosition }; // re-exported: older imports of it from here keep working

export const CAMERA_MODELS = Object.freeze(['static', 'coordinate', 'zamo']);

/** The classic view (ORBIT_DEFAULTS): 20 rs out, 5° above the disk plane. */
export const CAMERA_DEFAULTS = Object.freeze({
  position: Object.freeze(orbitPosition(ORBIT_DEFAULTS.distance, ORBIT_DEFAULTS.inclination, ORBIT_DEFAULTS.azimuth)),
  target: Object.freeze([0, 0, 0]),
  up: Object.freeze([0, 1, 0]),
  fov: 45,
});

/**
 * Orthonormal camera basis { forward, right, up } from a camera option, with
 * the clear errors a user needs when the option cannot define one.
 */
export function cameraBasis(camera) {
  const position = camera.position ?? CAMERA_DEFAULTS.position;
  const target = camera.target ?? CAMERA_DEFAULTS.target;
  const up = camera.up ?? CAMERA_DEFAULTS.up;
  for (const [name, value] of [['position', position], ['target', target], ['up', up]]) {
    if (!isFiniteVec3(value)) throw new TypeError(`camera.${name}: expected three finite numbers, got ${JSON.stringify(value)}`);
  }
  const view = sub(target, position);
  if (length(view) === 0) throw new RangeError('camera.target: must differ from camera.position (zero-length view direction)');
  if (length(up) === 0) throw new RangeError('camera.up: must not be the zero vector');
  const forward = normalize(view);
  const side = cross(forward, normalize(up));
  if (length(side) < 1e-6) throw new RangeError('camera.up: must not be parallel to the view direction (target − position)');
  const right = normalize(side);
  return { forward, right, up: cross(right, forward) };
}

/**
 * The static observer's local direction n → the flat-embedding direction:
 * the radial component shrinks by √(1 − 1/r0), the tangential one stays (twin: localToCoordinate).
 */
export function localToCoordinate(position, n) {
  const r0 = length(position);
  const rhat = [position[0] / r0, position[1] / r0, position[2] / r0];
  const nr = dot(n, rhat);
  return normalize(addScaled(n, rhat, nr * (Math.sqrt(1 - R_HORIZON / r0) - 1)));
}

/** The inverse map: a coordinate direction at `position` → the static observer's frame. */
export function coordinateToLocal(position, d) {
  const r0 = length(position);
  const rhat = [position[0] / r0, position[1] / r0, position[2] / r0];
  const dr = dot(d, rhat);
  return normalize(addScaled(d, rhat, dr * (1 / Math.sqrt(1 - R_HORIZON / r0) - 1)));
}

/** A camera's velocity β: camera.velocity, else that of camera.motion (src/physics/motion.js), else none. */
export function cameraVelocity(camera) {
  const position = camera.position ?? CAMERA_DEFAULTS.position;
  if (camera.velocity !== undefined && camera.velocity !== null) return checkVelocity(camera.velocity);
  return camera.motion ? motionVelocity(camera.motion, position) : [0, 0, 0];
}

/**
 * The ray through pixel (px, py), counted from the top-left corner with pixel
 * centres at +0.5, for a camera with vertical field of view `fov` degrees.
 * Returns { origin, direction, shift }: direction the coordinate direction;
 * shift = ν_camera/ν_static for the light this pixel receives (1 unless the
 * camera moves: then the pixel's direction is in the camera's own frame and
 * is aberrated into the static observer's before the static model applies).
 * The rain camera (camera.rain, as resolveScene sets it, or camera.motion
 * 'fall' with no velocity) takes its ray from its own frame instead, inside
 * the horizon too (rain.js); `dark` is then true where the pixel sees no sky
 * of ours (E ≤ 0), its shift kept at 1, and `invB2` is the ray's 1/b² for the march.
 */
export function cameraRay(camera, width, height, px, py) {
  const basis = cameraBasis(camera);
  const fov = camera.fov ?? CAMERA_DEFAULTS.fov;
  const model = camera.model ?? 'static';
  const origin = [...(camera.position ?? CAMERA_DEFAULTS.position)];
  const tanHalf = Math.tan((fov * Math.PI) / 360);
  const sx = ((2 * px) / width - 1) * tanHalf * (width / height);
  const sy = (1 - (2 * py) / height) * tanHalf;
  let local = normalize(addScaled(addScaled(basis.forward, basis.right, sx), basis.up, sy));
  const rain = camera.rain ?? isRainCamera(camera, model);
  if (rain) {
    const ray = rainRay(origin, local);
    // The shift the Doppler switch holds: ε/E less the gravitational share (rain.js).
    return { origin, direction: ray.direction, shift: ray.dark ? 1 : ray.shift / rainObserverFactorInv(length(origin)), dark: ray.dark, invB2: ray.invB2 };
  }
  const velocity = cameraVelocity(camera);
  let shift = 1;
  if (dot(velocity, velocity) > 0) {
    if (model !== 'static' && model !== 'zamo') throw new RangeError("camera.velocity: a moving camera needs the 'static' camera model (its velocity is measured by the static observer), or 'zamo' with a spin");
    local = aberrateToStatic(local, velocity);
    shift = observerShift(local, velocity);
  }
  const direction = model === 'static' && length(origin) > R_HORIZON ? localToCoordinate(origin, local) : local;
  return { origin, direction, shift };
}
