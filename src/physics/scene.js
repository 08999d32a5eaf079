// A scene: the renderer's options, their defaults, deep merging of partial
// updates, validation that names the option and the allowed values when input
// is bad, and the resolved scene the shader and its CPU twin both draw from
// (step rule, camera model and basis, disk, observer factor, and with a spin
// the ZAMO camera's Kerr constants). Pure: the
// renderer, the bench, the tests and the figures resolve a scene the same way.

import { DISK_DEFAULTS, R_HORIZON, R_ISCO, ESCAPE_RADIUS } from './constants.js';
import { boyerLindquist, kerrDiskIsco, kerrHorizons, kerrPhotonOrbitRadii } from './kerr.js';
import { kerrCamera } from './kerrMarch.js';
import { CAMERA_DEFAULTS, CAMERA_MODELS, cameraBasis, cameraVelocity } from './camera.js';
import { resolveQuality } from './presets.js';
import { observerFactor } from './redshift.js';
import { length } from './vec3.js';
import { SKY_DEFAULTS, resolveSky } from './skyFrame.js';
import { RAIN_FLOOR, isRainCamera, onRainPath, rainObserverFactorInv } from './rain.js';

/**
 * Effect switches; each one becomes an EFFECT_* define when on, and the code
 * of one that is off is not compiled. lensing: off traces straight rays (for
 * comparison); diskVolume: off takes the disk as a thin sheet at each
 * crossing; diskAnimation: off freezes the texture (one noise layer, no clocks);
 * skyShift: the stars and the galactic band shifted in colour and brightness
 * for a moving camera (compiled only when the camera moves).
 */
export const EFFECT_DEFAULTS = Object.freeze({
  lensing: true,
  disk: true,
  diskVolume: true,
  diskAnimation: true,
  doppler: true,
  beaming: true,
  gravitationalRedshift: true,
  stars: true,
  galaxy: true,
  skyShift: true,
  tonemap: true,
});
export const EFFECT_NAMES = Object.freeze(Object.keys(EFFECT_DEFAULTS));
/**
 * 'color' the picture; 'fate' the classes of each ray; 'direction' each
 * escaped ray's direction at infinity; 'shift' g at each ray's first disk
 * crossing, the camera's motion included (see shaders/encode.glsl).
 */
export const OUTPUTS = Object.freeze(['color', 'fate', 'direction', 'shift']);
/**
 * The disk's and the galactic band's noise: 'baked' into textures once (the
 * disk's per disk) and fetched at one point a pixel (the default);
 * 'filtered', baked too, with the disk's texture given mip levels and read
 * over each pixel's footprint on the gas (where the context renders to float
 * targets and the frame is split; dearer on a software sampler, see the
 * README's cost table); or 'procedural', hashed per lookup (kept for
 * comparison).
 */
export const TEXTURES = Object.freeze(['baked', 'filtered', 'procedural']);
/**
 * 'auto': a geometry pass that marches every ray into float render targets and
 * a shading pass that colours them, so that a frame where only the time or a
 * shading option changed re-shades without re-marching (where the browser can
 * render to float targets, and for every preset but the Verlet ones); 'single':
 * one pass that marches and shades.
 */
export const PASSES = Object.freeze(['auto', 'single']);

/**
 * disk.inner null: the innermost stable circular orbit of the hole's spin
 * (3 rs at spin 0). spin = a/M in (−1, 1), 0 a Schwarzschild hole; negative:
 * the hole turns against the disk (src/physics/kerr.js has the conventions).
 */
export const DEFAULT_OPTIONS = Object.freeze({
  camera: CAMERA_DEFAULTS,
  quality: 'default',
  effects: EFFECT_DEFAULTS,
  disk: Object.freeze({ ...DISK_DEFAULTS, inner: null }),
  spin: 0,
  time: null,
  exposure: 1,
  output: 'color',
  pixelRatio: null,
  textures: 'baked',
  passes: 'auto',
  antialias: false,
  reuse: true,
  frameBudget: null,
  memoryBudget: null,
  sky: SKY_DEFAULTS,
});

const TOP_KEYS = Object.keys(DEFAULT_OPTIONS);
const CAMERA_KEYS = ['position', 'target', 'up', 'fov', 'model', 'velocity', 'motion'];
const DISK_KEYS = Object.keys(DISK_DEFAULTS);
const SKY_KEYS = Object.keys(SKY_DEFAULTS);
const PLANE_PRESETS = "'draft', 'default', 'high', 'reference'";
const list = (names) => names.map((n) => `'${n}'`).join(', ');

function checkKeys(object, allowed, where) {
  if (object === null || typeof object !== 'object' || Array.isArray(object)) {
    throw new TypeError(`${where}: expected an object, got ${JSON.stringify(object)}`);
  }
  for (const key of Object.keys(object)) {
    if (!allowed.includes(key)) throw new RangeError(`${where}: unknown option "${key}"; expected one of ${list(allowed)}`);
  }
}

function checkNumber(value, name, { min = -Infinity, max = Infinity, open = false } = {}) {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new TypeError(`${name}: expected a finite number, got ${String(value)}`);
  }
  const below = open ? value <= min : value < min;
  const above = open ? value >= max : value > max;
  if (below || above) {
    const [lo, hi] = open ? ['(', ')'] : ['[', ']'];
    throw new RangeError(`${name}: must lie in ${lo}${min}, ${max}${hi}, got ${value}`);
  }
}

/** A memory budget in MiB (src/gl/page/memoryBudget.js): a number in (0, 2²⁰). */
export function checkMemoryBudget(value, name = 'memoryBudget') {
  checkNumber(value, name, { min: 0, max: 2 ** 20, open: true });
  return value;
}

/** Defaults ← current ← partial, one level deep for the nested groups. */
export function mergeOptions(current, partial = {}) {
  checkKeys(partial, TOP_KEYS, 'options');
  const merged = { ...current, ...partial };
  const keys = { camera: CAMERA_KEYS, disk: DISK_KEYS, effects: EFFECT_NAMES, sky: SKY_KEYS };
  for (const group of ['camera', 'effects', 'disk', 'sky']) {
    if (partial[group] !== undefined) {
      checkKeys(partial[group], keys[group], group);
      merged[group] = { ...current[group], ...partial[group] };
    }
  }
  return merged;
}

/**
 * Whether a preset (a name or a step rule) can draw a spinning hole: the Kerr
 * march takes the plane presets' step rule, and the Verlet ones ('seed') are
 * Schwarzschild-only. The one statement of that rule: validation refuses a
 * spin with any other, and the page's spin slider asks here.
 */
export const takesSpin = (quality) => resolveQuality(quality).method === 'plane';

/** The camera model a scene draws with; with a spin only the ZAMO, the one observer that exists down to the horizon. */
function resolveCameraModel(camera, quality, spin) {
  const model = camera.model ?? undefined; // null, like undefined: the preset's own
  if (model !== undefined && !CAMERA_MODELS.includes(model)) {
    throw new RangeError(`camera.model: unknown model "${model}"; expected one of ${list(CAMERA_MODELS)}`);
  }
  if (spin === 0) return model === 'zamo' ? 'static' : (model ?? quality.cameraModel); // the ZAMO of a hole at rest is the static observer
  if (!takesSpin(quality)) {
    throw new RangeError(`spin: a spinning hole is traced by the Kerr march of the presets ${PLANE_PRESETS}; the ${quality.name} preset (method '${quality.method}') is Schwarzschild-only`);
  }
  if (model !== undefined && model !== 'zamo') {
    throw new RangeError(`camera.model: '${model}' is Schwarzschild-only (inside a spinning hole's ergosphere no observer can stay static); with a spin the camera is the ZAMO: leave camera.model unset or give 'zamo'`);
  }
  return 'zamo';
}

/**
 * A disk option (partial; the defaults fill the rest) → the disk: its inner
 * edge null means the ISCO of the spin, and must lie outside the photon orbit
 * of the gas's sense, where circular orbits exist. The one statement of both,
 * for the scene and for traceRay's own `disk` option.
 */
export function resolveDisk(partial, spin = 0) {
  const disk = { ...DISK_DEFAULTS, inner: null, ...partial };
  const isco = spin === 0 ? R_ISCO : kerrDiskIsco(spin);
  const photon = spin === 0 ? R_HORIZON : kerrPhotonOrbitRadii(spin)[spin > 0 ? 'prograde' : 'retrograde'];
  const inner = disk.inner ?? isco;
  checkNumber(inner, 'disk.inner', { min: photon, max: ESCAPE_RADIUS, open: true });
  return { ...disk, inner };
}

/** Throws a TypeError or RangeError naming the first bad option; returns the resolved scene. */
export function validateOptions(options) {
  const quality = resolveQuality(options.quality);
  checkNumber(options.spin, 'spin', { min: -1, max: 1, open: true });
  const spin = options.spin;
  const camera = options.camera;
  const cameraModel = resolveCameraModel(camera, quality, spin);
  const basis = cameraBasis(camera);
  const r0 = length(camera.position);
  // The rain camera ('fall') is the one that goes on inside (rain.js); its model is checked with the other moving cameras' below.
  const rain = isRainCamera(camera);
  if (spin !== 0) {
    const { outer } = kerrHorizons(spin);
    const { r } = boyerLindquist(camera.position, spin);
    if (!(r > outer)) throw new RangeError(`camera.position: Boyer–Lindquist r = ${r} is inside the horizon (r+ = ${outer} at spin ${spin}); a spinning hole's interior (its inner, Cauchy horizon) is not drawn: a camera must stay outside it`);
  } else if (!(r0 > R_HORIZON)) {
    if (!rain) {
      const given = camera.velocity !== undefined && camera.velocity !== null ? 'camera.velocity is a speed measured by a hovering observer, and no one hovers there' : 'no observer can hover or orbit there';
      throw new RangeError(`camera.position: r = ${r0} is inside the horizon (r ≤ ${R_HORIZON}); ${given}: only camera.motion 'fall' (falling from rest far away) goes on inside`);
    }
    if (!onRainPath(r0)) throw new RangeError(`camera.position: the falling camera goes down to r = ${RAIN_FLOOR} (a twentieth of the horizon's radius), not to r = ${r0}`);
    if (!options.effects.lensing) throw new RangeError('effects.lensing: straight rays have no inside of the horizon to start from; a camera inside needs lensing on');
    if (quality.method !== 'plane') throw new RangeError(`quality: the ${quality.name} preset (method '${quality.method}') marches in 3-D coordinates that start only outside the horizon; a camera inside takes the plane march of the presets ${PLANE_PRESETS}`);
  }
  checkNumber(camera.fov, 'camera.fov', { min: 0, max: 180, open: true });
  for (const name of EFFECT_NAMES) {
    if (typeof options.effects[name] !== 'boolean') {
      throw new TypeError(`effects.${name}: expected true or false, got ${String(options.effects[name])}`);
    }
  }
  const disk = resolveDisk(options.disk, spin);
  checkNumber(disk.outer, 'disk.outer', { min: disk.inner, max: ESCAPE_RADIUS });
  if (!(disk.outer > disk.inner)) throw new RangeError(`disk.outer: must exceed disk.inner (${disk.inner}), got ${disk.outer}`);
  checkNumber(disk.halfThickness, 'disk.halfThickness', { min: 0, max: 2, open: true });
  checkNumber(disk.temperature, 'disk.temperature', { min: 0, max: 1e6, open: true });
  if (options.time !== null) checkNumber(options.time, 'time');
  checkNumber(options.exposure, 'exposure', { min: 0, max: 1e6, open: true });
  if (!OUTPUTS.includes(options.output)) {
    throw new RangeError(`output: unknown output "${options.output}"; expected one of ${list(OUTPUTS)}`);
  }
  if (!TEXTURES.includes(options.textures)) {
    throw new RangeError(`textures: unknown value "${options.textures}"; expected one of ${list(TEXTURES)}`);
  }
  if (!PASSES.includes(options.passes)) {
    throw new RangeError(`passes: unknown value "${options.passes}"; expected one of ${list(PASSES)}`);
  }
  if (typeof options.antialias !== 'boolean') throw new TypeError(`antialias: expected true or false, got ${String(options.antialias)}`);
  if (typeof options.reuse !== 'boolean') throw new TypeError(`reuse: expected true or false, got ${String(options.reuse)}`);
  if (options.frameBudget !== null) checkNumber(options.frameBudget, 'frameBudget', { min: 0, max: 10000, open: true });
  if (options.pixelRatio !== null) checkNumber(options.pixelRatio, 'pixelRatio', { min: 0, max: 16, open: true });
  if (options.memoryBudget !== null) checkMemoryBudget(options.memoryBudget);
  if (camera.velocity !== undefined && camera.velocity !== null && camera.motion !== undefined) {
    throw new RangeError('camera: give camera.velocity or camera.motion, not both');
  }
  if (options.output === 'shift' && quality.method === 'verlet' && options.effects.lensing) {
    throw new RangeError("output: 'shift' is written by the plane march and straight rays; the Verlet presets ('seed', method 'verlet') do not record it");
  }
  if (spin !== 0 && camera.motion !== undefined && camera.motion !== 'static') {
    throw new RangeError(`camera.motion: the named motions are Schwarzschild geodesics, drawn around a hole at rest only; with a spin give camera.velocity (β as the ZAMO there measures it), or set spin: 0`);
  }
  const velocity = cameraVelocity(camera); // checks |β| < 1 and where each named motion exists
  const moving = velocity.some((c) => c !== 0);
  if (moving && cameraModel !== 'static' && cameraModel !== 'zamo') {
    throw new RangeError(`camera.velocity: a moving camera needs the 'static' camera model (the ${quality.name} preset implies '${cameraModel}'); set camera.model: 'static'`);
  }
  const sky = resolveSky(options.sky);
  return { quality, cameraModel, basis, r0, velocity, moving, disk, sky };
}

/**
 * Test-only: an options object holding this key set to true draws a hole at
 * rest with the Kerr march (its ZAMO camera is then the static observer). No
 * option reaches it (it is no string key, so mergeOptions' checks never see it,
 * and no declaration names it); it exists so that a test can hold the Kerr
 * march at spin 0 to the Schwarzschild frame it must equal.
 */
export const KERR_MARCH_AT_REST = Symbol.for('interstellar-black-hole: the Kerr march at spin 0');

/**
 * Options (partial, over the defaults) → the scene as both twins draw it:
 * { options (merged), quality (resolved step rule), cameraModel, camera (with
 * its model and velocity), velocity (β, [0, 0, 0] when static), moving, basis,
 * r0, spin, kerr (null at spin 0, else the ZAMO camera's constants: kerrCamera
 * in kerrMarch.js; non-null exactly when the Kerr march draws the scene), diskShape (the disk's geometry, its inner edge resolved),
 * disk (diskShape, or null when the disk is off), observerFactorInv
 * (1/√(1 − 1/r0), the static camera's share of every g; 1 for the rain
 * camera inside the horizon), rain (the 'fall' camera: its own frame,
 * regular through the horizon, sets each pixel's ray up: rain.js), sky (the sky
 * option checked, with its stars' key: resolveSky in skyFrame.js) }. Throws like
 * validateOptions.
 */
export function resolveScene(partial = {}, base = DEFAULT_OPTIONS) {
  const options = mergeOptions(base, partial);
  const { quality, cameraModel: model, basis, r0, velocity, moving, disk, sky } = validateOptions(options);
  const kerrAtRest = options.spin === 0 && options[KERR_MARCH_AT_REST] === true;
  if (kerrAtRest && !takesSpin(quality)) throw new RangeError(`the Kerr march takes the presets ${PLANE_PRESETS}, not ${quality.name}`);
  if (kerrAtRest && !(r0 > R_HORIZON)) throw new RangeError('the Kerr march starts outside the horizon only');
  const cameraModel = kerrAtRest ? 'zamo' : model;
  const rain = isRainCamera(options.camera, cameraModel);
  return {
    options,
    quality,
    cameraModel,
    camera: { ...options.camera, model: cameraModel, velocity, motion: undefined, rain },
    velocity,
    moving,
    rain,
    basis,
    r0,
    spin: options.spin,
    kerr: options.spin === 0 && !kerrAtRest ? null : kerrCamera(options.spin, options.camera.position),
    diskShape: disk,
    disk: options.effects.disk ? disk : null,
    observerFactorInv: rain ? rainObserverFactorInv(r0) : 1 / observerFactor(r0),
    sky,
  };
}
