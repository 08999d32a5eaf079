// The fate image the CPU twin predicts for a scene (src/physics/trace.js: the
// same camera, march, disk and step budget as the shader, in double precision),
// and how two fate images are compared.

import { resolveScene } from '../../src/physics/scene.js';
import { fateBytes, traceImage } from '../../src/physics/trace.js';

/** The fate image of a scene's options by the CPU twin (trace.js), with every pixel's trace and the scene. */
export function expectedFateImage(options, width, height) {
  const scene = resolveScene(options);
  const traces = traceImage(scene, width, height);
  const data = new Uint8Array(width * height * 4);
  traces.forEach((trace, i) => data.set(fateBytes(trace), i * 4));
  return { width, height, data, traces, scene };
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
