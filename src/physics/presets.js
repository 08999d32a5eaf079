// Quality presets, shared by the shader (through the define header) and the
// CPU twin. A preset says how a ray is marched: the step rule of article §4,
//   dt = clamp(stepFactor·r, minStep, maxStep),  dt = min(dt, diskStep) in the disk slab,
// the step budget, which camera model it implies when the scene names none, and
// whether the fate guard is on: a march whose outcome contradicts the exact
// capture criterion (exactFate in integrator.js) reports the ray as undecided.
//
// 'seed' is the stepping of the document the project grew from and stays
// unchanged forever as the baseline every measurement is compared against.

const freeze = (o) => Object.freeze(o);

export const QUALITY_PRESETS = freeze({
  seed: freeze({
    method: 'verlet',
    stepFactor: 0.12,
    minStep: 0.02,
    maxStep: 0.7,
    diskStep: 0.085,
    maxSteps: 380,
    cameraModel: 'coordinate',
    fateGuard: false,
  }),
  // The same Verlet march on a physical camera with a coarser and a finer step
  // rule. Their parameters are provisional: the accuracy-and-cost benchmark
  // chooses the final methods and numbers.
  draft: freeze({
    method: 'verlet',
    stepFactor: 0.2,
    minStep: 0.03,
    maxStep: 1.0,
    diskStep: 0.12,
    maxSteps: 260,
    cameraModel: 'static',
    fateGuard: true,
  }),
  default: freeze({
    method: 'verlet',
    stepFactor: 0.08,
    minStep: 0.015,
    maxStep: 0.6,
    diskStep: 0.07,
    maxSteps: 600,
    cameraModel: 'static',
    fateGuard: true,
  }),
  high: freeze({
    method: 'verlet',
    stepFactor: 0.04,
    minStep: 0.008,
    maxStep: 0.4,
    diskStep: 0.04,
    maxSteps: 1400,
    cameraModel: 'static',
    fateGuard: true,
  }),
});

export const PRESET_NAMES = Object.freeze(Object.keys(QUALITY_PRESETS));

const STEP_KEYS = ['stepFactor', 'minStep', 'maxStep', 'diskStep', 'maxSteps'];

/**
 * A preset name or an explicit step rule → a complete, validated step rule.
 * Explicit rules may give any subset of the keys; the rest come from 'seed'.
 */
export function resolveQuality(quality = 'default') {
  if (typeof quality === 'string') {
    const preset = QUALITY_PRESETS[quality];
    if (!preset) {
      throw new RangeError(
        `quality: unknown preset "${quality}"; expected one of ${PRESET_NAMES.map((n) => `'${n}'`).join(', ')}`,
      );
    }
    return { name: quality, ...preset };
  }
  if (quality === null || typeof quality !== 'object') {
    throw new TypeError(`quality: expected a preset name or an object of step parameters, got ${String(quality)}`);
  }
  const rule = { name: 'custom', ...QUALITY_PRESETS.seed, cameraModel: 'static', fateGuard: true, ...quality };
  if (typeof rule.fateGuard !== 'boolean') throw new TypeError(`quality.fateGuard: expected true or false, got ${String(rule.fateGuard)}`);
  if (rule.method !== 'verlet') {
    throw new RangeError(`quality.method: unknown method "${rule.method}"; expected 'verlet'`);
  }
  for (const key of STEP_KEYS) {
    const value = rule[key];
    if (typeof value !== 'number' || !Number.isFinite(value) || value <= 0) {
      throw new RangeError(`quality.${key}: expected a positive finite number, got ${String(value)}`);
    }
  }
  if (rule.minStep > rule.maxStep) {
    throw new RangeError(`quality: minStep (${rule.minStep}) must not exceed maxStep (${rule.maxStep})`);
  }
  rule.maxSteps = Math.floor(rule.maxSteps);
  return rule;
}
