// The hard cases the stability suite renders, each defined by its options alone.

import { orbitPosition } from '../../src/physics/camera.js';

export const HARD_CAMERAS = {
  'r0 = 1.01, looking out': { camera: { position: [0, 0.2, 1.0], target: [0, 2, 10], fov: 90 } },
  'r0 = 1.2, inside the photon sphere': { camera: { position: orbitPosition(1.2, 80), target: [0, 0, 0], fov: 120 } },
  'r0 = 1.49': { camera: { position: orbitPosition(1.49, 80), target: [3, 0, 0], fov: 120 } },
  'r0 = 1.5 exactly': { camera: { position: [0, 0, 1.5], target: [3, 0, 1.5], fov: 120 } },
  'r0 = 2.5, inside the disk’s inner edge': { camera: { position: orbitPosition(2.5, 88), fov: 100 } },
  'in the disk plane': { camera: { position: [0, 0, 20], fov: 50 } },
  'inside the disk slab': { camera: { position: [0, 0.05, 8], fov: 70 } },
  'on the axis, looking down it': { camera: { position: [0, 20, 0], up: [0, 0, -1], fov: 50 } },
  'r0 = 1e3': { camera: { position: orbitPosition(1e3, 80, 30), fov: 1.2 } },
  'r0 = 1e3, wide view (most rays miss the escape sphere)': { camera: { position: orbitPosition(1e3, 80, 30), fov: 30 } },
  'r0 = 1e4': { camera: { position: orbitPosition(1e4, 80, 30), fov: 0.12 } },
  'narrow 1° field on the photon ring': { camera: { position: orbitPosition(20, 80), target: [0, 2.62, 0], fov: 1 } },
  'wide 150° field': { camera: { position: orbitPosition(12, 80), fov: 150 } },
};

/** Falling cameras (radial free fall from rest at infinity), looking at the hole or, deep in, out along the fall. */
export const MOVING_CAMERAS = {
  'falling at r0 = 20': { camera: { position: orbitPosition(20, 84), motion: 'fall', fov: 60 } },
  'falling at r0 = 3': { camera: { position: orbitPosition(3, 84), motion: 'fall', fov: 100 } },
  'falling at r0 = 1.2': { camera: { position: orbitPosition(1.2, 84), motion: 'fall', fov: 120 } },
  'falling at r0 = 1.05, looking out': { camera: { position: [0, 0, 1.05], target: [0, 0.5, 5], motion: 'fall', fov: 120 } },
  'orbiting at r0 = 1.6, just outside the photon sphere': { camera: { position: orbitPosition(1.6, 89), motion: 'orbit', fov: 120 } },
};

/**
 * The falling camera through the horizon and on inside (rain.js): at r = 1 ± 1e-4, where the
 * hovering observer's frame it no longer uses would be singular; halfway; and near the centre,
 * where v = √(rs/r) reaches 4.5 and 1 + v cos ψ vanishes at the black cap's edge.
 */
export const INSIDE_CAMERAS = {
  'falling at r0 = 1 + 1e-4, looking in': { camera: { position: orbitPosition(1.0001, 84), motion: 'fall', fov: 120 } },
  'falling at r0 = 1 − 1e-4, looking in': { camera: { position: orbitPosition(0.9999, 84), motion: 'fall', fov: 120 } },
  'falling at r0 = 1 − 1e-4, looking out': { camera: { position: [0, 0, 0.9999], target: [0, 0.5, 5], motion: 'fall', fov: 120 } },
  'falling at r0 = 0.5, looking across the fall': { camera: { position: orbitPosition(0.5, 84), target: [3, 0, 0], motion: 'fall', fov: 120 } },
  'falling at r0 = 0.1, looking in': { camera: { position: orbitPosition(0.1, 84), motion: 'fall', fov: 160 } },
  'falling at r0 = 0.05, looking across the fall': { camera: { position: orbitPosition(0.05, 84), target: [3, 0, 0], motion: 'fall', fov: 120 } },
  'falling at r0 = 0.05, looking out': { camera: { position: [0, 0, 0.05], target: [0, 0.5, 5], motion: 'fall', fov: 120 } },
};

/**
 * A spinning hole's hard cases: the near-extremal spin 0.998 and
 * its frame dragging, cameras inside the ergosphere (r < 2M = 1 at the
 * equator) and on or near the spin axis, rays grazing the prograde and
 * retrograde photon orbits (the critical curve's ends edge-on: α = −1.055
 * and 3.498 at r0 = ∞, looked at from r0 = 20 through 3°), inclinations 0°
 * and 90°, and a spin 1e-6 short of the limit.
 */
export const KERR_CAMERAS = {
  'spin 0.998, classic view': { spin: 0.998, camera: { position: orbitPosition(20, 85), fov: 60 } },
  'spin 0.999999, nearly extremal (float32 meets Δ ≈ 0 at the capture radius)': { spin: 0.999999, camera: { position: orbitPosition(20, 86), fov: 40 } },
  'spin 0.998, in the ergosphere (r = 0.69), looking at the hole': { spin: 0.998, camera: { position: orbitPosition(0.85, 88), fov: 120 } },
  'spin 0.998, in the ergosphere, looking out along the dragging': { spin: 0.998, camera: { position: orbitPosition(0.85, 88), target: [-5, 0.3, 0], fov: 120 } },
  'spin 0.9, on the axis, looking down it (0°)': { spin: 0.9, camera: { position: [0, 20, 0], up: [0, 0, -1], fov: 50 } },
  'spin −0.998, 0.5° from the axis': { spin: -0.998, camera: { position: orbitPosition(15, 0.5, 30), fov: 60 } },
  'spin 0.998, edge-on (90°)': { spin: 0.998, camera: { position: orbitPosition(20, 90), fov: 40 } },
  'spin 0.998, grazing the prograde photon orbit': { spin: 0.998, camera: { position: orbitPosition(20, 90), target: [-1.055, 0, 0], fov: 3 } },
  'spin 0.998, grazing the retrograde photon orbit': { spin: 0.998, camera: { position: orbitPosition(20, 90), target: [3.498, 0, 0], fov: 3 } },
  'spin 0.998, in the ergosphere, moving at 0.9 c against the dragging': { spin: 0.998, camera: { position: orbitPosition(0.85, 88), velocity: [-0.9, 0, 0], fov: 120 } },
};
