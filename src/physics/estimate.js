// How many steps the rays of a view take, estimated by the CPU twin
// (trace.js) on a coarse grid of pixels: the shader takes the same steps.

import { resolveScene } from './scene.js';
import { tracePixel } from './trace.js';

/** { mean, max } steps per ray over a cols×rows grid of a resolved scene's view. */
export function estimateSceneSteps(scene, cols = 16, rows = 9) {
  let sum = 0;
  let max = 0;
  for (let y = 0; y < rows; y++) {
    for (let x = 0; x < cols; x++) {
      const { steps } = tracePixel(scene, cols, rows, x + 0.5, y + 0.5);
      sum += steps;
      max = Math.max(max, steps);
    }
  }
  return { mean: sum / (cols * rows), max };
}

/**
 * The same from a camera, a preset, a disk (null: none) and a spin; with a
 * spin, the Kerr march's (the ZAMO camera's).
 */
export function estimateSteps(camera, quality, disk, cols = 16, rows = 9, spin = 0) {
  const scene = resolveScene({ camera, quality, spin, ...(disk ? { disk } : { effects: { disk: false } }) });
  return estimateSceneSteps(scene, cols, rows);
}
