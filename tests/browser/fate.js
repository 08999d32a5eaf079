// The fate image the CPU twin predicts for a scene: the same camera, preset,
// disk and step budget as the shader, traced in double precision.

import { crossesDiskAnnulus, traceRay } from '../../src/physics/integrator.js';
import { cameraRay } from '../../src/physics/camera.js';
import { resolveScene } from '../../src/physics/scene.js';

/** Classes of the fate output: R = undecided, G = crossed the disk annulus, B = escaped. */
export const fateBytes = (trace, disk) => [
  trace.fate === 'undecided' ? 255 : 0,
  disk && crossesDiskAnnulus(trace, disk) ? 255 : 0,
  trace.fate === 'escaped' ? 255 : 0,
  255,
];

/** Every pixel's CPU trace for a scene, with the disk the scene uses. */
export function traceScene(options, width, height) {
  const scene = resolveScene(options);
  const { camera, disk } = scene;
  const traces = [];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const { origin, direction } = cameraRay(camera, width, height, x + 0.5, y + 0.5);
      traces.push(traceRay(origin, direction, { quality: scene.quality, disk, lensing: scene.options.effects.lensing }));
    }
  }
  return { traces, disk };
}

export function expectedFateImage(options, width, height) {
  const { traces, disk } = traceScene(options, width, height);
  const data = new Uint8Array(width * height * 4);
  traces.forEach((trace, i) => data.set(fateBytes(trace, disk), i * 4));
  return { width, height, data, traces };
}

/**
 * Pixels where the two images differ, split by whether the expected image has
 * a different class among the pixel's 8 neighbours (a pixel straddling a
 * boundary, where float32 and float64 may round either way) or not.
 */
export function compareFates(actual, expected) {
  const { width, height } = expected;
  const at = (img, x, y) => img.data.readUInt32LE?.((y * width + x) * 4) ?? new DataView(img.data.buffer, img.data.byteOffset).getUint32((y * width + x) * 4, true);
  let boundary = 0;
  let interior = 0;
  const interiorPixels = [];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (at(actual, x, y) === at(expected, x, y)) continue;
      let straddles = false;
      for (let dy = -1; dy <= 1; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          const nx = x + dx;
          const ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < width && ny < height && at(expected, nx, ny) !== at(expected, x, y)) straddles = true;
        }
      }
      if (straddles) boundary++;
      else {
        interior++;
        interiorPixels.push([x, y]);
      }
    }
  }
  return { boundary, interior, interiorPixels: interiorPixels.slice(0, 10), total: width * height };
}
