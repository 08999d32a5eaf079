// The benchmark's fixed scenes: the full disk
// scene at r0 = 20, a near camera at r0 = 6 and a far camera at r0 = 100.

import { orbitPosition } from '../src/physics/camera.js';

export const BENCH_SIZE = { width: 640, height: 360 };

export const BENCH_SCENES = {
  'full disk, r0 = 20': { time: 4, camera: { position: orbitPosition(20, 85), fov: 45 } },
  'near camera, r0 = 6': { time: 4, camera: { position: orbitPosition(6, 80, 25), fov: 80 } },
  'far camera, r0 = 100': { time: 4, camera: { position: orbitPosition(100, 82, -15), fov: 10 } },
};

/**
 * The full scene seen by a moving camera: what the motion costs (the
 * aberration per pixel, the camera's factor in g, the sky's shift), against
 * the same camera at rest in the same run.
 */
export const MOVING_VARIANTS = {
  'at rest': {},
  'on the orbit': { camera: { motion: 'orbit' } },
  'falling': { camera: { motion: 'fall' } },
  'falling, skyShift off': { camera: { motion: 'fall' }, effects: { skyShift: false } },
};

/** The frame-cost table's size: 960×540, the size the peers' frame times are quoted at. */
export const FRAME_COST_SIZE = { width: 960, height: 540 };

/**
 * The full scene at 'default', drawn the ways the renderer can: today's
 * frame before the split (one pass, procedural disk) is the reference.
 * mode 'moved': the camera moves before each frame; 'still': only the clock;
 * 'turned', 'tilted', 'rolled', 'zoomed': the camera dragged as a reader drags
 * it (tests/pages/bench.html says how).
 */
export const FRAME_COST_VARIANTS = {
  'one pass, procedural textures (before)': { patch: { passes: 'single', textures: 'procedural' }, mode: 'moved' },
  'one pass, baked textures': { patch: { passes: 'single' }, mode: 'moved' },
  // Each camera move marches every ray again where reuse is off (the reference) or nothing serves it.
  'split, first frame after a camera move, marched (reuse: false)': { patch: { reuse: false }, mode: 'moved' },
  // A Schwarzschild camera's rays from its radius's ray table (src/physics/rayTable.js): a move that keeps the radius.
  'split, first frame after a camera move, from the ray table': { patch: {}, mode: 'moved' },
  'split, camera at rest (shading only)': { patch: {}, mode: 'still' },
  'split, camera at rest, procedural textures': { patch: { textures: 'procedural' }, mode: 'still' },
  'split, after a camera move, antialiased (ray table)': { patch: { antialias: true }, mode: 'moved' },
  'split, camera at rest, antialiased': { patch: { antialias: true }, mode: 'still' },
  // A camera turned about the spin axis keeps its marched rays (src/physics/symmetry.js): each against its still frame.
  'split, orbit drag in azimuth, 0.5° a frame': { patch: {}, mode: 'turned' },
  'split, spin 0.9, camera at rest': { patch: { spin: 0.9 }, mode: 'still' },
  'split, spin 0.9, orbit drag in azimuth': { patch: { spin: 0.9 }, mode: 'turned' },
  'split, spin 0.9, first frame after a camera move (marched)': { patch: { spin: 0.9 }, mode: 'moved' },
  'split, orbiting in the disk’s plane, clock only': { patch: { camera: { position: orbitPosition(20, 90), motion: 'orbit', fov: 45 } }, mode: 'still' },
  'split, orbiting in the disk’s plane, its orbit played': { patch: { camera: { position: orbitPosition(20, 90), motion: 'orbit', fov: 45 } }, mode: 'turned' },
  // Moves the spin axis's symmetry does not serve: from the ray table (Schwarzschild; a new radius builds a new table), the spinning hole's marched.
  'split, tilt (orbit inclination), 0.5° a frame': { patch: {}, mode: 'tilted' },
  'split, roll about the line of sight, 0.5° a frame': { patch: {}, mode: 'rolled' },
  'split, zoom, a new radius each frame': { patch: {}, mode: 'zoomed' },
  'split, falling camera, a new radius each frame': { patch: { camera: { position: orbitPosition(8, 80, 20), motion: 'fall', fov: 80 } }, mode: 'zoomed' },
  'split, spin 0.9, tilt, 0.5° a frame (marched)': { patch: { spin: 0.9 }, mode: 'tilted' },
  'cost floor (a pass reading the same targets)': { floor: true },
};

/** The Kerr rows: each plane preset fast enough to time, at spin 0 (the reference frame), 0.9 and 0.998. */
export const KERR_PRESETS = ['draft', 'default', 'high'];
export const KERR_SPINS = [0, 0.9, 0.998];
