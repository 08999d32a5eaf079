// A camera turned about the spin axis keeps the split frame's marched geometry
// (src/physics/symmetry.js, shaders/turn.glsl): the frame drawn from the
// stored rays, turned, against the same camera marched afresh, per pixel
// within 2/255 on colour; and a move that is no such turn marches again.

import { describe, expect, it } from 'vitest';
import { orbitPosition } from '../../src/physics/camera.js';
import { usePage } from './harness.js';

const WIDTH = 96;
const HEIGHT = 54;
/**
 * Per colour channel, in 1/255. The turned frame is the first march's float32 rays turned; the
 * fresh one marches float32 rays from inputs that differ in their last bits, and a ray grazing a
 * caustic or the shadow's edge can land a little elsewhere in either (measured: every pixel
 * within 1/255 but one in 5184, at 4/255, spin 0.9 turned 0.5°). The exact symmetry is the CPU
 * twin's (tests/unit/symmetry.test.js, float64).
 */
const MAX = 2;
const NEAR_EDGE = { share: 0.001, max: 8 };
const ANGLES = [0.5, 3, -20, 137].map((degrees) => (degrees * Math.PI) / 180);

// The stars are off: a point star's pixels follow each pixel's footprint, which the float32
// march's own error (≈1e-6 rad a ray) moves where the lens changes fast, near the shadow, and a
// fresh march and a turned one differ by that error there. The Milky Way stays, read over the footprint.
const SCENES = {
  'default, the classic view': { time: 4, effects: { stars: false }, camera: { position: orbitPosition(20, 85), fov: 45 } },
  'spin 0.9 (the ZAMO camera)': { time: 4, effects: { stars: false }, spin: 0.9, camera: { position: orbitPosition(12, 80, 30), fov: 60 } },
  'orbiting camera in the disk’s plane': { time: 4, effects: { stars: false }, quality: 'high', camera: { position: orbitPosition(10, 90), motion: 'orbit', fov: 70 } },
  'looking away from the hole, antialiased': { time: 4, effects: { stars: false }, antialias: true, camera: { position: orbitPosition(8, 60, 10), target: [4, -2, 9], fov: 90 } },
};

describe('a camera turned about the spin axis', () => {
  const context = usePage('/tests/pages/split.html');

  it.each(Object.keys(SCENES))('%s: drawn from the stored rays turned, as if marched afresh', async (name) => {
    const { frames, resting } = await context.page.evaluate((w, h, o, a) => window.turnedFrames(w, h, o, a), WIDTH, HEIGHT, SCENES[name], ANGLES);
    expect(context.errors).toEqual([]);
    expect(resting).toEqual([{ kind: 'rotated', marches: 0, skyPasses: 0 }, { kind: 'rotated', marches: 0, skyPasses: 0 }]); // at rest after a turn: the turned rays and their sky kept
    for (const result of frames) {
      expect(result.frameKind, `${result.angle}`).toBe('rotated');
      expect(result.marches, 'no march after the first').toBe(0);
      expect(result.freshKind).toBe('march');
      expect(result.difference.over2 / (WIDTH * HEIGHT), `turned by ${result.angle} rad`).toBeLessThanOrEqual(NEAR_EDGE.share);
      expect(result.difference.max, `turned by ${result.angle} rad`).toBeLessThanOrEqual(result.difference.over2 ? NEAR_EDGE.max : MAX);
      expect(result.difference.mean).toBeLessThan(0.02);
    }
  });

  it('turns the stored rays under a memory budget too, read at the internal scale it asks for', async () => {
    const { frames, resting } = await context.page.evaluate((w, h, o, a) => window.turnedFrames(w, h, o, a, { scale: 0.5 }), WIDTH, HEIGHT, SCENES['default, the classic view'], ANGLES);
    expect(context.errors).toEqual([]);
    expect(resting).toEqual([{ kind: 'rotated', marches: 0, skyPasses: 0 }, { kind: 'rotated', marches: 0, skyPasses: 0 }]);
    for (const result of frames) {
      expect(result.scales).toEqual([0.5, 0.5]);
      expect([result.frameKind, result.marches, result.freshKind]).toEqual(['rotated', 0, 'march']);
      expect(result.difference.over2 / (WIDTH * HEIGHT), `turned by ${result.angle} rad`).toBeLessThanOrEqual(NEAR_EDGE.share);
      expect(result.difference.max, `turned by ${result.angle} rad`).toBeLessThanOrEqual(result.difference.over2 ? NEAR_EDGE.max : MAX);
      expect(result.difference.mean).toBeLessThan(0.02);
    }
  });

  it('makes its rays again when the velocity, given in world axes, does not turn with the camera', async () => {
    const scene = { time: 4, effects: { stars: false }, camera: { position: orbitPosition(10, 80), velocity: [0.2, 0, -0.1], fov: 60 } };
    const { frames: [result] } = await context.page.evaluate((w, h, o, a) => window.turnedFrames(w, h, o, a, { turnVelocity: false }), WIDTH, HEIGHT, scene, [0.3]);
    // Not turned: marched, or (once its program has compiled) from the ray table of this Schwarzschild camera's radius.
    expect(['march', 'table']).toContain(result.frameKind);
    expect(result.marches).toBe(1);
    expect(result.difference.max).toBeLessThanOrEqual(MAX);
  });

  it('turns the stored rays where the browser draws to four buffers only: the directions are in the first geometry target', async () => {
    const scene = SCENES['default, the classic view'];
    const { frames: [result] } = await context.page.evaluate((w, h, o, a) => window.turnedFrames(w, h, o, a, { drawBuffers: 4 }), WIDTH, HEIGHT, scene, [0.3]);
    expect(result.frameKind).toBe('rotated');
    expect(result.marches).toBe(0);
    expect(result.difference.max).toBeLessThanOrEqual(NEAR_EDGE.max);
  });
});
