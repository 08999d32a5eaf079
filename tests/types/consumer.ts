// The type test (npm run typecheck): valid uses of the package compile under
// --strict, and each `@ts-expect-error` line must be an error, or tsc fails.

import {
  configure,
  createBlackHole,
  DEFAULT_MEMORY_BUDGET,
  defineBlackHoleView,
  memoryUsage,
  EFFECT_NAMES,
  PRESET_NAMES,
  ShaderCompileError,
  WebGLUnavailableError,
  type BlackHole,
  type BlackHoleOptions,
  type BlackHoleViewElement,
  type EffectName,
} from 'interstellar-black-hole';
import { shaderSources, SHADER_FILES } from 'interstellar-black-hole/shaders';

const canvas = document.createElement('canvas');
const options: BlackHoleOptions = {
  camera: { position: [0, 2, 20], fov: 40, model: 'static' },
  quality: 'high',
  effects: { doppler: false, beaming: false },
  disk: { outer: 14 },
  time: null,
  exposure: 1.2,
  output: 'color',
  pixelRatio: 2,
};
const hole: BlackHole = createBlackHole(canvas, options);
hole.set({ quality: { method: 'plane', stepFactor: 0.1 } }).set({ time: 3 });
void hole.ready.then((h) => h.render());
const blob: Promise<Blob> = hole.toBlob('image/png');
const fps: number = 1000 / hole.stats.frameMs;
// The split frame, its textures, antialiasing and the frame budget.
hole.set({ passes: 'auto', textures: 'baked', antialias: true, frameBudget: 30 });
hole.set({ textures: 'filtered' });
// A memory budget: the renderer's own, and the page's for every view.
hole.set({ memoryBudget: 128 });
const scale: number = hole.stats.internalScale + hole.stats.sharedBytes;
const inForce: number = configure({ memoryBudget: DEFAULT_MEMORY_BUDGET / 2 }).memoryBudget;
const held: number = memoryUsage().bytes;
// @ts-expect-error: the budget is a number of MiB
configure({ memoryBudget: '64' });
const step: { presented: boolean; pending: boolean } = hole.advance(16);
const path: 'split' | 'single' | '' = hole.stats.path;
const pixels: Uint8Array = hole.readPixels().data;
const refined: Promise<{ width: number; height: number; data: Uint8Array }> = hole.readPixels({ antialias: true });
const refinedBlob: Promise<Blob> = hole.toBlob('image/png', undefined, { antialias: true });
// A spinning hole: its spin, the ZAMO camera, the disk's inner edge at the spin's ISCO (null).
hole.set({ spin: 0.9, camera: { model: 'zamo' }, disk: { inner: null } });
const spinNow: number = hole.options.spin;
// @ts-expect-error the spin is a number
hole.set({ spin: '0.9' });
// The sky: the catalogue turned into the equatorial frame, a list of one's own stars, the loading state.
hole.set({ sky: { stars: 'catalog', galaxy: 'procedural', orientation: 'equatorial' } });
hole.set({ sky: { stars: [{ direction: [0, 0, -1], magnitude: 2, temperature: 5800 }], orientation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] } });
const skyState: 'catalog' | 'loading' | 'unavailable' | 'procedural' | 'list' | '' = hole.stats.sky;
const starCount: number = hole.stats.stars + hole.stats.skyPasses;
// @ts-expect-error a star needs a temperature
hole.set({ sky: { stars: [{ direction: [0, 0, -1], magnitude: 2 }] } });
// @ts-expect-error no such orientation
hole.set({ sky: { orientation: 'ecliptic' } });
const names: readonly EffectName[] = EFFECT_NAMES;
const presets: readonly string[] = PRESET_NAMES;
defineBlackHoleView('my-black-hole');

try {
  createBlackHole(canvas);
} catch (error) {
  if (error instanceof WebGLUnavailableError || error instanceof ShaderCompileError) console.log(error.message);
}

// The element, typed by its tag name.
const view = document.createElement('black-hole-view');
const typed: BlackHoleViewElement = view;
view.distance = 30;
view.controls = 'greedy';
view.alt = 'Gargantua';
const azimuth: number = view.azimuth;
view.addEventListener('camera-change', (event) => {
  const { distance, source } = event.detail;
  console.log(distance.toFixed(1), source === 'user-interaction');
});
view.addEventListener('load', (event) => console.log(event.detail.programKey));
view.addEventListener('error', (event) => console.log(event.error, event.message));
view.addEventListener('black-hole-context-lost', (event) => console.log(event.type));
const shownOn: HTMLCanvasElement | OffscreenCanvas = hole.canvas;
const picture: Promise<Blob> = view.toBlob();
view.frameBudget = 0;
view.antialias = true;
view.spin = -0.5;
view.skyStars = 'procedural';
view.skyStars = [{ direction: [1, 0, 0], magnitude: 0, temperature: 10000 }];
view.skyOrientation = 'galactic';
view.skyGalaxy = 'catalog';
const found = document.querySelector('black-hole-view');
if (found) found.exposure = 2;

const program = shaderSources({ quality: 'draft', effects: { stars: false } });
const lines: number = program.fragment.split('\n').length + Object.keys(SHADER_FILES).length;

// Wrong uses are errors.
// @ts-expect-error quality is a preset name or a step rule, not a number
createBlackHole(canvas, { quality: 42 });
// @ts-expect-error no effect is called 'doplper'
createBlackHole(canvas, { effects: { doplper: false } });
// @ts-expect-error 'sepia' is not an output
hole.set({ output: 'sepia' });
// @ts-expect-error passes is 'auto' or 'single'
hole.set({ passes: 'double' });
// @ts-expect-error the refined pixels are a promise
const notYet: Uint8Array = hole.readPixels({ antialias: true }).data;
// @ts-expect-error the camera's fov is a number of degrees
createBlackHole(canvas, { camera: { fov: '45' } });
// @ts-expect-error controls take 'cooperative', 'greedy' or 'none'
view.controls = 'lazy';
// @ts-expect-error distance is a number
view.distance = 'far';
// @ts-expect-error a plane rule has no minStep
hole.set({ quality: { method: 'plane', minStep: 0.1 } });

export { blob, fps, names, presets, typed, azimuth, picture, lines, spinNow };
