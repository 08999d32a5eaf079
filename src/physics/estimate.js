// How many steps the rays of a view take, estimated by the CPU twin on a
// coarse grid of pixels (the shader takes the same steps: it is the twin).

import { cameraRay } from './camera.js';
import { traceRay } from './integrator.js';
import { kerrCamera, marchKerr } from './kerrMarch.js';
import { resolveQuality } from './presets.js';

/** { mean, max } steps per ray over a cols×rows grid of the camera's view; with a spin, the Kerr march's (the ZAMO camera's). */
export function estimateSteps(camera, quality, disk, cols = 16, rows = 9, spin = 0) {
  let sum = 0;
  let max = 0;
  const kerr = spin === 0 ? null : { camera: kerrCamera(spin, camera.position), rule: resolveQuality(quality) };
  for (let y = 0; y < rows; y++) {
    for (let x = 0; x < cols; x++) {
      const { origin, direction } = cameraRay(kerr ? { ...camera, model: 'zamo' } : camera, cols, rows, x + 0.5, y + 0.5);
      const { steps } = kerr ? marchKerr(kerr.camera, direction, kerr.rule) : traceRay(origin, direction, { quality, disk });
      sum += steps;
      max = Math.max(max, steps);
    }
  }
  return { mean: sum / (cols * rows), max };
}
