// Quality presets, shared by the shader (through the define header) and the
// CPU twin. A preset says how a ray is marched (article §4): its method and
// step rule, for 'verlet'
//   dt = clamp(stepFactor·r, minStep, maxStep),  dt = min(dt, diskStep) in the disk slab,
// and for 'plane' dφ = stepFactor / √(1 + (u'/max(u, uFloor))²) (src/physics/plane.js);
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
  // The presets below march in the ray's plane (src/physics/plane.js) with
  // RK4 in φ. Their step factors come from the benchmark (bench/, README):
  // on its three scenes 'draft' takes ~1/5 of the seed's steps and is still
  // 5–500× more accurate, 'default' is ≥ 75× more accurate on every error
  // the benchmark measures, 'high' keeps the sky below 5e-7 rad on screen
  // (both asserted in tests/unit/accuracy-targets.test.js),
  // and 'reference' (for the CPU: figures, tests) is good to ~1e-9.
  draft: freeze({ method: 'plane', stepFactor: 0.3, uFloor: 0.05, maxSteps: 200, cameraModel: 'static', fateGuard: true }),
  default: freeze({ method: 'plane', stepFactor: 0.15, uFloor: 0.05, maxSteps: 400, cameraModel: 'static', fateGuard: true }),
  high: freeze({ method: 'plane', stepFactor: 0.08, uFloor: 0.05, maxSteps: 800, cameraModel: 'static', fateGuard: true }),
  reference: freeze({ method: 'plane', stepFactor: 0.01, uFloor: 0.05, maxSteps: 20000, cameraModel: 'static', fateGuard: true }),
});

export const PRESET_NAMES = Object.freeze(Object.keys(QUALITY_PRESETS));

/** The parameters each method takes (all positive numbers). */
const METHOD_KEYS = {
  verlet: ['stepFactor', 'minStep', 'maxStep', 'diskStep', 'maxSteps'],
  plane: ['stepFactor', 'uFloor', 'maxSteps'],
};
const METHODS = Object.keys(METHOD_KEYS);

/**
 * A preset name or an explicit step rule → a complete, validated step rule.
 * Explicit rules name a method ('verlet' unless given) and any subset of its
 * parameters; the rest come from the first preset of that method.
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
  const method = quality.method ?? 'verlet';
  if (!METHODS.includes(method)) {
    throw new RangeError(`quality.method: unknown method "${method}"; expected one of ${METHODS.map((m) => `'${m}'`).join(', ')}`);
  }
  const keys = METHOD_KEYS[method];
  const base = PRESET_NAMES.map((n) => QUALITY_PRESETS[n]).find((p) => p.method === method);
  const defaults = Object.fromEntries(keys.map((k) => [k, base[k]]));
  const rule = { name: 'custom', cameraModel: 'static', fateGuard: true, ...defaults, ...quality, method };
  if (typeof rule.fateGuard !== 'boolean') throw new TypeError(`quality.fateGuard: expected true or false, got ${String(rule.fateGuard)}`);
  for (const key of Object.keys(quality)) {
    if (!['name', 'method', 'cameraModel', 'fateGuard', ...keys].includes(key)) {
      throw new RangeError(`quality.${key}: not a parameter of the '${method}' method; expected ${keys.join(', ')}`);
    }
  }
  for (const key of keys) {
    const value = rule[key];
    if (typeof value !== 'number' || !Number.isFinite(value) || value <= 0) {
      throw new RangeError(`quality.${key}: expected a positive finite number, got ${String(value)}`);
    }
  }
  if (method === 'verlet' && rule.minStep > rule.maxStep) {
    throw new RangeError(`quality: minStep (${rule.minStep}) must not exceed maxStep (${rule.maxStep})`);
  }
  rule.maxSteps = Math.floor(rule.maxSteps);
  return rule;
}
