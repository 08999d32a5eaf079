// The twin test: the shader's fate output (through createBlackHole, float32 on
// SwiftShader) against its CPU twin, tracePixel in src/physics/trace.js
// (float64), over every pixel, the 'direction' output against its sky
// direction and the 'shift' output against its g. Fates must agree except
// on pixels that straddle a boundary between classes; directions to the
// bounds below. The day the GLSL and the JS drift apart, this fails.

import { describe, expect, it } from 'vitest';
import { orbitPosition } from '../../src/physics/camera.js';
import { SHIFT_RANGE, decodeDirection, decodeShift } from '../../src/physics/encode.js';
import { cross, dot } from '../../src/physics/vec3.js';
import { compareFates, expectedFateImage } from './fate.js';
import { usePage, renderInPage } from './harness.js';

const WIDTH = 96;
const HEIGHT = 54;
/** Share of pixels whose fate may differ, on a class boundary only (measured: none of them). */
const MAX_BOUNDARY_FRACTION = 0.005;
/**
 * Angle (rad) between the shader's and the CPU's sky direction. The 16-bit
 * packing alone costs ~2e-5; measured median ≤ 2.5e-5 and 99th percentile
 * ≤ 1e-4, while a 10% change of the step rule in one twin moves the 99th
 * percentile to 1e-3 – 1e-2. (Rays within ~1e-4 of bc are chaotic in float32,
 * hence a percentile, not the maximum.)
 */
const MAX_MEDIAN_ANGLE = 5e-5;
const MAX_P99_ANGLE = 2e-4;

const SCENES = {
  'seed, classic view': { quality: 'seed', camera: { position: orbitPosition(20, 85) } },
  'default, classic view': { camera: { position: orbitPosition(20, 85) } },
  'draft, classic view': { quality: 'draft', camera: { position: orbitPosition(20, 85) } },
  'reference, tilted': { quality: 'reference', camera: { position: orbitPosition(16, 70, 25), fov: 50 } },
  'near camera r0 = 6': { quality: 'default', camera: { position: orbitPosition(6, 75, 30), fov: 90 } },
  'far camera r0 = 100': { quality: 'default', camera: { position: orbitPosition(100, 80, -20), fov: 12 } },
  'photon ring close-up, high': { quality: 'high', camera: { position: orbitPosition(20, 60), target: [2.6, 0, 0], fov: 8 } },
  'no lensing (straight rays)': { effects: { lensing: false }, camera: { position: orbitPosition(8, 70), fov: 70 } },
  'no disk': { quality: 'seed', effects: { disk: false }, camera: { position: orbitPosition(12, 40), fov: 60 } },
  'falling camera r0 = 6': { camera: { position: orbitPosition(6, 80, 20), motion: 'fall', fov: 80 } },
  'falling camera inside the horizon, r0 = 0.5': { camera: { position: orbitPosition(0.5, 80, 20), target: [2, 0, 0], motion: 'fall', fov: 110 } },
  'falling camera near the centre, r0 = 0.05': { camera: { position: orbitPosition(0.05, 80, 20), target: [3, 0, 0], motion: 'fall', fov: 120 } },
  'orbiting camera r0 = 10, high': { quality: 'high', camera: { position: orbitPosition(10, 88), motion: 'orbit', fov: 60 } },
  'budget runs out (undecided), Verlet': { quality: { stepFactor: 0.12, minStep: 0.02, maxStep: 0.7, diskStep: 0.085, maxSteps: 120 }, camera: { position: orbitPosition(20, 85) } },
  'budget runs out (undecided), plane': { quality: { method: 'plane', maxSteps: 25 }, camera: { position: orbitPosition(20, 85) } },
};

describe('GLSL twin of the physics core', () => {
  const context = usePage();

  it.each(Object.keys(SCENES))('%s', async (name) => {
    const options = { ...SCENES[name], output: 'fate' };
    const actual = await renderInPage(context.page, WIDTH, HEIGHT, options);
    expect(context.errors).toEqual([]);
    const expected = expectedFateImage(options, WIDTH, HEIGHT);
    const result = compareFates(actual, expected);
    expect(result.interior, `pixels off any boundary differ: ${JSON.stringify(result.interiorPixels)}`).toBe(0);
    expect(result.boundary / result.total).toBeLessThanOrEqual(MAX_BOUNDARY_FRACTION);
    if (name.startsWith('budget')) expect(expected.data.some((v, i) => i % 4 === 0 && v === 255)).toBe(true);

    // The sky direction of every ray both twins call escaped.
    const directions = await renderInPage(context.page, WIDTH, HEIGHT, { ...SCENES[name], output: 'direction' });
    const angles = [];
    expected.traces.forEach((trace, i) => {
      if (trace.fate !== 'escaped' || actual.data[i * 4 + 2] !== 255) return;
      const d = decodeDirection(...directions.data.subarray(i * 4, i * 4 + 4));
      const s = trace.direction;
      angles.push(Math.atan2(Math.hypot(...cross(d, s)), dot(d, s)));
    });
    angles.sort((a, b) => a - b);
    const median = angles[Math.floor(angles.length / 2)] ?? 0;
    const p99 = angles[Math.floor(angles.length * 0.99)] ?? 0;
    expect(angles.length).toBeGreaterThan(WIDTH * HEIGHT * 0.2);
    expect(median).toBeLessThan(MAX_MEDIAN_ANGLE);
    expect(p99).toBeLessThan(MAX_P99_ANGLE);
  });
});

/** g at the first disk crossing, shader against CPU: 16 bits over [0, 4] cost 3e-5; float32 the rest (measured below 1e-4). */
const MAX_MEDIAN_SHIFT = 2e-4;
const MAX_P99_SHIFT = 2e-3;
const SHIFT_SCENES = {
  'camera at rest r0 = 20': { camera: { position: orbitPosition(20, 80, 10), fov: 40 } },
  'falling camera r0 = 8': { camera: { position: orbitPosition(8, 80, 20), motion: 'fall', fov: 70 } },
  'orbiting camera r0 = 10': { camera: { position: orbitPosition(10, 86), motion: 'orbit', fov: 60 } },
  'retrograde orbit r0 = 6': { camera: { position: orbitPosition(6, 84, -30), motion: 'orbit-retrograde', fov: 80 } },
  // Inside the horizon the camera's whole factor ε/E = 1/(1 + v n_r) is the motion's (rain.js), in every g.
  'falling camera inside the horizon r0 = 0.5, looking down at the disk': { camera: { position: orbitPosition(0.5, 30), target: [0, -1, 0], motion: 'fall', fov: 120 } },
};

describe('GLSL twin of the disk’s g, the camera’s motion included', () => {
  const context = usePage();

  it.each(Object.keys(SHIFT_SCENES))('%s', async (name) => {
    const options = { ...SHIFT_SCENES[name], output: 'shift' };
    const image = await renderInPage(context.page, WIDTH, HEIGHT, options);
    expect(context.errors).toEqual([]);
    const { traces } = expectedFateImage(options, WIDTH, HEIGHT);
    const differences = [];
    let crossedBoth = 0;
    traces.forEach((trace, index) => {
      const i = index * 4;
      const shader = decodeShift(image.data[i], image.data[i + 1], image.data[i + 2]);
      // The output holds g over [0, 4]; inside the horizon, near the black cap's edge, the gas is blueshifted past it.
      if (trace.g === null || !shader.crossed || trace.g >= SHIFT_RANGE) return;
      crossedBoth++;
      differences.push(Math.abs(shader.g - trace.g));
    });
    differences.sort((a, b) => a - b);
    expect(crossedBoth).toBeGreaterThan(WIDTH * HEIGHT * 0.1);
    expect(differences[Math.floor(differences.length / 2)]).toBeLessThan(MAX_MEDIAN_SHIFT);
    expect(differences[Math.floor(differences.length * 0.99)]).toBeLessThan(MAX_P99_SHIFT);
  });
});

// The camera on a circular orbit in the disk's plane moves with the gas at its own radius
// (both along ∂t + Ω∂φ): the light of every crossing on that ring arrives at g = 1 exactly
// (tests/unit/disk-shift.test.js bisects the CPU twin's crossings onto r0 and finds it to 1e-6).
// Here the shader's 'shift' output, on a ring of gas 0.04 wide round r0: each crossing is off
// r0 by up to 0.02, which the CPU twin's g at the same crossing measures; the shader's g lies
// within that plus the output's 16-bit step of 1. The same ring seen hovering is shifted.
describe('the shader’s g for a camera riding its own orbit', () => {
  const context = usePage();
  const R0 = 6;
  const ring = { inner: R0 - 0.02, outer: R0 + 0.02 };
  const riding = { camera: { position: orbitPosition(R0, 90), motion: 'orbit', fov: 100 }, disk: ring, effects: { diskVolume: false }, output: 'shift' };
  const SIZE = 240;

  it('is 1 on the ring of gas at the camera’s radius, on every image of it', async () => {
    const image = await renderInPage(context.page, SIZE, SIZE, riding);
    const hovering = await renderInPage(context.page, SIZE, SIZE, { ...riding, camera: { ...riding.camera, motion: 'static' } });
    expect(context.errors).toEqual([]);
    const { traces } = expectedFateImage(riding, SIZE, SIZE);
    const off = [];
    const still = [];
    traces.forEach((trace, index) => {
      const i = index * 4;
      const shader = decodeShift(image.data[i], image.data[i + 1], image.data[i + 2]);
      // The output holds g over [0, 4]; inside the horizon, near the black cap's edge, the gas is blueshifted past it.
      if (trace.g === null || !shader.crossed || trace.g >= SHIFT_RANGE) return;
      expect(Math.abs(trace.g - 1)).toBeLessThan(2e-2); // the ring is thin: the CPU's g is 1 to its width
      off.push(Math.abs(shader.g - 1) - Math.abs(trace.g - 1));
    });
    for (let i = 0; i < hovering.data.length; i += 4) {
      const rest = decodeShift(hovering.data[i], hovering.data[i + 1], hovering.data[i + 2]);
      if (rest.crossed) still.push(rest.g);
    }
    // Seen from inside the plane the ring is a line and its lensed images thin arcs: measured 34
    // pixels, the shader's g within 3.0e-5 of what the CPU's own offset from r0 allows.
    expect(off.length).toBeGreaterThanOrEqual(24);
    expect(Math.max(...off)).toBeLessThan(1e-4);
    // Hovering, the same gas is shifted both ways (its Doppler no longer cancels the camera's).
    expect(Math.min(...still)).toBeLessThan(0.9);
    expect(Math.max(...still)).toBeGreaterThan(1.1);
  });
});
