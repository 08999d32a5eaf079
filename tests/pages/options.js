// Every option given, the unset ones at their defaults: set() on a renderer
// that drew another scene then draws exactly `options`, as a fresh renderer
// would (set() merges, so a key left out would keep the last scene's value).

const CAMERA_KEYS = ['position', 'target', 'up', 'fov', 'model', 'velocity', 'motion'];

export function completeOptions({ DEFAULT_OPTIONS }, options) {
  return {
    ...DEFAULT_OPTIONS,
    ...options,
    camera: { ...Object.fromEntries(CAMERA_KEYS.map((k) => [k, undefined])), ...DEFAULT_OPTIONS.camera, ...options.camera },
    effects: { ...DEFAULT_OPTIONS.effects, ...options.effects },
    disk: { ...DEFAULT_OPTIONS.disk, ...options.disk },
  };
}
