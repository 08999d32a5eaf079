// Every option given, the unset ones at their defaults: set() on a renderer
// that drew another scene then draws exactly `options`, as a fresh renderer
// would (set() merges, so a key left out would keep the last scene's value).

const CAMERA_KEYS = ['position', 'target', 'up', 'fov', 'model', 'velocity', 'motion'];
/** The test-only key of src/physics/scene.js: the Kerr march for a hole at rest. */
export const KERR_MARCH_AT_REST = Symbol.for('interstellar-black-hole: the Kerr march at spin 0');

export function completeOptions({ DEFAULT_OPTIONS }, options) {
  return {
    ...DEFAULT_OPTIONS,
    ...options,
    camera: { ...Object.fromEntries(CAMERA_KEYS.map((k) => [k, undefined])), ...DEFAULT_OPTIONS.camera, ...options.camera },
    effects: { ...DEFAULT_OPTIONS.effects, ...options.effects },
    disk: { ...DEFAULT_OPTIONS.disk, ...options.disk },
    sky: { ...DEFAULT_OPTIONS.sky, ...options.sky },
    [KERR_MARCH_AT_REST]: options[KERR_MARCH_AT_REST] === true,
  };
}
