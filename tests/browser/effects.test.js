// Effect switches in the compiled program: switching one off makes the
// program the driver builds smaller (its SPIR-V, on SwiftShader) and drops
// the uniforms only it used; and an effect switched off draws what the full
// program draws with that effect neutralised.

import { describe, expect, it } from 'vitest';
import { DISK_TIME_SCALE, SHEAR_PERIOD } from '../../src/physics/constants.js';
import { EFFECT_DEFAULTS, EFFECT_NAMES } from '../../src/physics/scene.js';
import { orbitPosition } from '../../src/physics/camera.js';
import { renderInPage, usePage } from './harness.js';

/** Uniforms that only one effect reads: inactive in the linked program when it is off. */
const OWN_UNIFORMS = { disk: ['uDiskInner', 'uDiskTemperature'], diskAnimation: ['uShearTime', 'uShearWeight'], gravitationalRedshift: ['uObserverFactorInv'] };
/** Largest channel difference (0–255) between an effect switched off and its neutralised full program. */
const NEUTRAL_TOLERANCE = 2;

describe('effect switches, compiled', () => {
  const context = usePage('/tests/pages/effects.html');
  const compiled = (options) => context.page.evaluate((o) => window.compiled(o), options);

  it.each(EFFECT_NAMES)('%s off: a smaller program, without its uniforms', async (name) => {
    const quality = ['lensing', 'diskVolume'].includes(name) ? 'seed' : 'default';
    // The sky's shift is compiled only for a moving camera.
    const camera = name === 'skyShift' ? { position: [0, 2, 20], motion: 'fall' } : undefined;
    const full = await compiled({ quality, camera });
    const off = await compiled({ quality, camera, effects: { [name]: false } });
    expect(full.linked && off.linked).toBe(true);
    expect(off.translated.length).toBeLessThan(full.translated.length);
    for (const uniform of OWN_UNIFORMS[name] ?? []) {
      expect(full.uniforms).toContain(uniform);
      expect(off.uniforms).not.toContain(uniform);
    }
  });
});

describe('effect switches, drawn', () => {
  const context = usePage();
  const maxDiff = (a, b) => a.data.reduce((m, v, i) => Math.max(m, Math.abs(v - b.data[i])), 0);
  const camera = { position: orbitPosition(18, 75, 20), fov: 50 };

  it('a still disk is the animated disk at the moment its first clock has all the weight', async () => {
    const stillTime = (0.5 * SHEAR_PERIOD) / DISK_TIME_SCALE;
    const still = await renderInPage(context.page, 96, 54, { camera, time: 0, effects: { diskAnimation: false } });
    const animated = await renderInPage(context.page, 96, 54, { camera, time: stillTime });
    expect(maxDiff(still, animated)).toBeLessThanOrEqual(NEUTRAL_TOLERANCE);
  });

  it('no stars and no galactic band is a black sky', async () => {
    const none = Object.fromEntries(EFFECT_NAMES.map((n) => [n, false]));
    const image = await renderInPage(context.page, 48, 27, { camera, effects: { ...none, lensing: true, tonemap: true } });
    expect(Math.max(...image.data.filter((_, i) => i % 4 !== 3))).toBe(0);
  });

  it('a thin disk and a volumetric one agree seen face-on, where the chord through the slab is short', async () => {
    const faceOn = { position: [0, 20, 0], up: [0, 0, -1], fov: 50 };
    const thin = await renderInPage(context.page, 96, 54, { camera: faceOn, time: 3, effects: { diskVolume: false, stars: false, galaxy: false } });
    const thick = await renderInPage(context.page, 96, 54, { camera: faceOn, time: 3, effects: { stars: false, galaxy: false } });
    let sum = 0;
    for (let i = 0; i < thin.data.length; i++) sum += Math.abs(thin.data[i] - thick.data[i]);
    expect(sum / thin.data.length).toBeLessThan(3); // mean channel difference, 0–255
    expect(context.errors).toEqual([]);
  });

  it('the sky’s shift blues what a falling camera sees ahead, and a camera at rest draws the same either way', async () => {
    const falling = { position: [0, 0.5, 4], target: [0, 0, 0], fov: 120, motion: 'fall' };
    const sky = { disk: false, galaxy: false, tonemap: false };
    const blueness = (image) => {
      let red = 0;
      let blue = 0;
      for (let i = 0; i < image.data.length; i += 4) {
        red += image.data[i];
        blue += image.data[i + 2];
      }
      return blue / red;
    };
    // Dim, so that no star saturates (a white core has no colour to shift).
    const shifted = await renderInPage(context.page, 96, 54, { camera: falling, exposure: 0.05, effects: sky });
    const unshifted = await renderInPage(context.page, 96, 54, { camera: falling, exposure: 0.05, effects: { ...sky, skyShift: false } });
    expect(shifted.stats.programKey).toContain('skyShift');
    expect(blueness(shifted)).toBeGreaterThan(1.15 * blueness(unshifted));
    const rest = await renderInPage(context.page, 96, 54, { camera, time: 3 });
    const restOff = await renderInPage(context.page, 96, 54, { camera, time: 3, effects: { skyShift: false } });
    expect(rest.stats.programKey).toBe(restOff.stats.programKey);
    expect(maxDiff(rest, restOff)).toBe(0);
    expect(context.errors).toEqual([]);
  });

  it('has a default for every switch', () => {
    expect(Object.keys(EFFECT_DEFAULTS)).toEqual(EFFECT_NAMES);
  });
});
