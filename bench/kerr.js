// The Kerr half of the benchmark's accuracy: for a grid of pixels
// of the full scene with a spin, each preset's Kerr march (the shader's JS
// twin) against the double-precision reference (src/physics/kerrRay.js,
// Dormand–Prince at 1e-11): the angle between their directions at infinity
// and the relative error of the first disk-plane crossing (where a disk can
// be: r ≤ 40, outside the capture radius), as medians and 99th percentiles
// (the rays nearest the shadow's edge, whose errors grow as 1/δ, are the
// last percent); and the steps per pixel.

import { cameraRay } from '../src/physics/camera.js';
import { traceKerrRay } from '../src/physics/kerrRay.js';
import { skyDirection, toTetrad } from '../src/physics/kerr.js';
import { resolveScene } from '../src/physics/scene.js';
import { tracePixel } from '../src/physics/trace.js';
import { angleBetween } from '../src/physics/vec3.js';

const percentile = (values, q) => [...values].sort((a, b) => a - b)[Math.min(values.length - 1, Math.floor(values.length * q))] ?? 0;

/** { preset: { sky: { median, p99 }, crossing: { median, p99 }, steps: { mean, max } } } for one spin. */
export function measureKerrAccuracy(options, spin, presets, grid) {
  const scene = resolveScene({ ...options, spin });
  const camera = scene.kerr;
  const inside = (c) => c.r <= 40 && c.r > 1 / camera.uCapture;
  const pixels = [];
  for (let y = 0; y < grid.height; y++) {
    for (let x = 0; x < grid.width; x++) {
      const { direction } = cameraRay(scene.camera, grid.width, grid.height, x + 0.5, y + 0.5);
      const n = toTetrad(camera.axes, direction);
      const exact = traceKerrRay(spin, camera.r, camera.theta, n, { tolerance: 1e-11 });
      const sky = exact.fate === 'escape' ? skyDirection(exact.thetaInf, exact.phiInf + camera.phi) : null;
      pixels.push({ x: x + 0.5, y: y + 0.5, exact, sky, crossing: exact.crossings.find(inside) });
    }
  }
  const out = {};
  for (const preset of presets) {
    const presetScene = resolveScene({ ...options, spin, quality: preset });
    const sky = [];
    const crossing = [];
    let steps = 0;
    let maxSteps = 0;
    for (const p of pixels) {
      const m = tracePixel(presetScene, grid.width, grid.height, p.x, p.y);
      steps += m.steps;
      maxSteps = Math.max(maxSteps, m.steps);
      if (p.sky && m.fate === 'escaped') sky.push(angleBetween(m.direction, p.sky));
      const mine = m.crossings.find(inside);
      if (p.crossing && mine) crossing.push(Math.abs(mine.r / p.crossing.r - 1));
    }
    out[preset] = {
      sky: { median: percentile(sky, 0.5), p99: percentile(sky, 0.99) },
      crossing: { median: percentile(crossing, 0.5), p99: percentile(crossing, 0.99) },
      steps: { mean: steps / pixels.length, max: maxSteps },
    };
  }
  return out;
}
