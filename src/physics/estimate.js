// How many steps the rays of a view take, estimated by the CPU twin on a
// coarse grid of pixels (the shader takes the same steps: it is the twin).

import { cameraRay } from './camera.js';
import { traceRay } from './integrator.js';

/** { mean, max } steps per ray over a cols×rows grid of the camera's view. */
export function estimateSteps(camera, quality, disk, cols = 16, rows = 9) {
  let sum = 0;
  let max = 0;
  for (let y = 0; y < rows; y++) {
    for (let x = 0; x < cols; x++) {
      const { origin, direction } = cameraRay(camera, cols, rows, x + 0.5, y + 0.5);
      const { steps } = traceRay(origin, direction, { quality, disk });
      sum += steps;
      max = Math.max(max, steps);
    }
  }
  return { mean: sum / (cols * rows), max };
}
