// The Kerr march's GLSL twin (shaders/kerr.glsl, float32 on SwiftShader)
// against its JS twin (src/physics/trace.js, which takes a spin to
// src/physics/kerrMarch.js; float64) over every pixel:
// the fate classes, the direction at infinity of every escaped ray and g at
// the first crossing of the disk, for spins up to 0.999999 and against the disk
// (−0.9), cameras inside the ergosphere, near the axis and moving included.

import { describe, expect, it } from 'vitest';
import { decodeDirection, decodeShift } from '../../src/physics/encode.js';
import { orbitPosition } from '../../src/physics/orbit.js';
import { angleBetween } from '../../src/physics/vec3.js';
import { compareFates, expectedFateImage } from './fate.js';
import { renderInPage, usePage } from './harness.js';

const WIDTH = 80;
const HEIGHT = 45;
/** Measured: no pixel off a class boundary differs; on boundaries ≤ 0.3% of the image. */
const MAX_BOUNDARY_FRACTION = 0.01;
/** rad; the 16-bit packing alone costs ~2e-5. Measured below. */
const MAX_MEDIAN_ANGLE = 1e-4;
const MAX_P99_ANGLE = 1e-3;
/**
 * A camera at r = 0.9 by a 0.998 hole sees the shadow's edge, where float32
 * rays are chaotic, over much of its image: measured p99 1.2e-3 rad, 1/30 of
 * its 0.038-rad pixels.
 */
const P99_ANGLE = { 'spin 0.998, camera in the ergosphere r = 0.9': 2e-3 };
const MAX_MEDIAN_SHIFT = 2e-4;
const MAX_P99_SHIFT = 3e-3;

const KERR_SCENES = {
  'spin 0.9, classic view': { spin: 0.9, camera: { position: orbitPosition(20, 85) } },
  'spin 0.998, tilted, high': { spin: 0.998, quality: 'high', camera: { position: orbitPosition(16, 70, 25), fov: 50 } },
  'spin −0.9 (against the disk), draft': { spin: -0.9, quality: 'draft', camera: { position: orbitPosition(20, 80, -15) } },
  'spin 0.998, camera in the ergosphere r = 0.9': { spin: 0.998, camera: { position: orbitPosition(0.9, 88), fov: 100 } },
  'spin 0.9, near the axis (1°)': { spin: 0.9, camera: { position: orbitPosition(15, 1, 40), fov: 60 } },
  'spin 0.999999, nearly extremal': { spin: 0.999999, camera: { position: orbitPosition(20, 86), fov: 40 } },
  'spin 0.9, the camera moving at 0.6 c against the ZAMO': { spin: 0.9, camera: { position: orbitPosition(8, 84, 20), velocity: [0.35, -0.1, -0.47], fov: 70 } },
};

const percentile = (sorted, q) => sorted[Math.floor(sorted.length * q)] ?? 0;

/**
 * The sorted angles between the shader's directions (the 'direction' image)
 * and `skyOf(trace)` for every pixel both the CPU trace and the fate image call escaped.
 */
function skyAngles(traces, fates, directions, skyOf) {
  const angles = [];
  traces.forEach((trace, i) => {
    if (trace.fate !== 'escaped' || fates.data[i * 4 + 2] !== 255) return;
    const d = decodeDirection(...directions.data.subarray(i * 4, i * 4 + 4));
    const s = skyOf(trace);
    angles.push(angleBetween(d, s));
  });
  return angles.sort((a, b) => a - b);
}

describe('GLSL twin of the Kerr march', () => {
  const context = usePage();

  it.each(Object.keys(KERR_SCENES))('%s', async (name) => {
    const options = KERR_SCENES[name];
    const expected = expectedFateImage(options, WIDTH, HEIGHT); // the JS twin: trace.js, the Kerr march for a spin
    const fates = await renderInPage(context.page, WIDTH, HEIGHT, { ...options, output: 'fate' });
    expect(context.errors).toEqual([]);
    const result = compareFates(fates, expected);
    expect(result.interior, `pixels off any boundary differ: ${JSON.stringify(result.interiorPixels)}`).toBe(0);
    expect(result.boundary / result.total).toBeLessThanOrEqual(MAX_BOUNDARY_FRACTION);
    // No ray broken (white), none undecided where the JS twin decided.
    for (let i = 0; i < WIDTH * HEIGHT; i++) expect(fates.data[i * 4] === 255 && fates.data[i * 4 + 2] === 255).toBe(false);

    const directions = await renderInPage(context.page, WIDTH, HEIGHT, { ...options, output: 'direction' });
    const angles = skyAngles(expected.traces, fates, directions, (t) => t.direction);
    expect(angles.length).toBeGreaterThan(WIDTH * HEIGHT * 0.2);
    expect(percentile(angles, 0.5)).toBeLessThan(MAX_MEDIAN_ANGLE);
    expect(percentile(angles, 0.99)).toBeLessThan(P99_ANGLE[name] ?? MAX_P99_ANGLE);

    const shifts = await renderInPage(context.page, WIDTH, HEIGHT, { ...options, output: 'shift' });
    const differences = [];
    expected.traces.forEach((t, i) => {
      const shader = decodeShift(shifts.data[i * 4], shifts.data[i * 4 + 1], shifts.data[i * 4 + 2]);
      if (t.g === null || !shader.crossed) return;
      differences.push(Math.abs(shader.g - t.g)); // kerrDiskRedshift, the moving camera's own factor included
    });
    differences.sort((a, b) => a - b);
    if (!name.includes('axis')) expect(differences.length).toBeGreaterThan(WIDTH * HEIGHT * 0.05);
    expect(percentile(differences, 0.5)).toBeLessThan(MAX_MEDIAN_SHIFT);
    expect(percentile(differences, 0.99)).toBeLessThan(MAX_P99_SHIFT);
  });

  it('at a spin of 1e-9 draws what the Schwarzschild march draws: the same fates, the same sky', async () => {
    const scene = { camera: { position: orbitPosition(20, 80, 30), fov: 50 } };
    const kerr = await renderInPage(context.page, WIDTH, HEIGHT, { ...scene, spin: 1e-9, output: 'fate' });
    const expected = expectedFateImage(scene, WIDTH, HEIGHT); // the CPU twin at spin 0: the Schwarzschild march
    const result = compareFates(kerr, expected);
    expect(result.interior, `pixels off any boundary differ: ${JSON.stringify(result.interiorPixels)}`).toBe(0);
    expect(result.boundary / result.total).toBeLessThanOrEqual(MAX_BOUNDARY_FRACTION);
    const directions = await renderInPage(context.page, WIDTH, HEIGHT, { ...scene, spin: 1e-9, output: 'direction' });
    const angles = skyAngles(expected.traces, kerr, directions, (t) => t.direction);
    expect(angles.length).toBeGreaterThan(WIDTH * HEIGHT * 0.3);
    expect(percentile(angles, 0.5)).toBeLessThan(MAX_MEDIAN_ANGLE);
    expect(percentile(angles, 0.99)).toBeLessThan(MAX_P99_ANGLE);
    expect(context.errors).toEqual([]);
  });
});
