// Every physical and numerical constant of the project, defined once.
// Units: rs = 2M = 1, G = c = 1 (so M = 1/2); u = 1/r.
// The shader receives these through the generated define header
// (src/gl/program/defines.js); nothing in shaders/ restates a number defined here.

/** Schwarzschild radius: the event horizon. */
export const R_HORIZON = 1;
/** Mass in these units (rs = 2M). */
export const MASS = 0.5;
/** Circular photon orbit, r = 3M = 1.5 rs (article §3). */
export const R_PHOTON = 1.5;
/** Critical impact parameter bc = 3√3/2 rs: rays with b < bc are captured. */
export const B_CRIT = (3 * Math.sqrt(3)) / 2;
/** Innermost stable circular orbit, r = 6M = 3 rs: the disk's inner edge. */
export const R_ISCO = 3;

/** Where a ray counts as escaped and samples the sky (article §4). */
export const ESCAPE_RADIUS = 40;

/** Disk defaults: outer edge, half-thickness of the volumetric slab, temperature at the ISCO (K). */
export const DISK_DEFAULTS = Object.freeze({
  inner: R_ISCO,
  outer: 12,
  halfThickness: 0.12,
  temperature: 6500,
});

/**
 * Time scale of the disk animation: simulated rs/c per second of wall time.
 * Gas at the ISCO (Ω = √(M/r³) ≈ 0.136) then orbits about once every 10 s.
 */
export const DISK_TIME_SCALE = 4.6;

/**
 * Restart period of each of the disk texture's two clocks, in rs/c (about
 * 52 s of wall time; see src/gl/frame/shear.js). A still disk (diskAnimation off)
 * shows the texture as it is half a period into a clock.
 */
export const SHEAR_PERIOD = 240;

/** Unit vector of the disk gas's angular momentum (and of "up"): +y. */
export const DISK_AXIS = Object.freeze([0, 1, 0]);

/**
 * The disk's noise (shaders/diskNoise.glsl): cells around the orbit (long
 * streaks along φ), cells per unit of ln r (narrower across), octaves (each
 * halves the cell). The baked texture's size follows from them (src/gl/textures/diskTexture.js).
 */
export const DISK_STREAK_CELLS = 24;
export const DISK_RING_CELLS = 10;
export const DISK_NOISE_OCTAVES = 5;
