// Each effect switch removes its code by the preprocessor: the source the
// compiler is handed (the define header plus the shaders, preprocessed)
// carries the effect's code when it is on and none of it when it is off.
// (tests/browser/effects.test.js checks the compiled program shrinks too.)

import { describe, expect, it } from 'vitest';
import { buildDefines } from '../../src/gl/program/defines.js';
import { EFFECT_DEFAULTS, EFFECT_NAMES } from '../../src/physics/scene.js';
import { fragmentSource } from '../../src/gl/program/shaderSource.js';
import { resolveQuality } from '../../src/physics/presets.js';
import { preprocess } from './preprocess.js';

/** Code that only the effect needs: present when it is on, absent when it is off. */
const MARKERS = {
  lensing: ['accel(', 'distanceToSphere'],
  disk: ['diskSurfaceDensity', 'diskEmission', 'periodicFbm'],
  diskVolume: ['DISK_VOLUME_SAMPLES', 'diskSegmentLight'],
  diskAnimation: ['uShearWeight.x', 'uShearTime.y'],
  doppler: ['orbitalSpeed'],
  beaming: ['g * g * g'],
  gravitationalRedshift: ['* uObserverFactorInv'],
  stars: ['starPoints', 'uStarRecords', 'starDensity'],
  galaxy: ['galacticBand', 'uMilkyWay'],
  skyShift: ['skyShift()', 'GALAXY_TEMPERATURE)'],
  tonemap: ['acesTonemap'],
};

/** The preprocessed fragment source, comments stripped (they may name what they describe). */
const compiled = (effects, quality = 'default', moving = false) =>
  preprocess(fragmentSource(buildDefines({ quality: resolveQuality(quality), cameraModel: 'static', effects, output: 'color', moving }).header))
    .text.replace(/\/\/.*$/gm, '');

describe('switched-off effects are not compiled', () => {
  it('every effect has markers', () => {
    expect(Object.keys(MARKERS).sort()).toEqual([...EFFECT_NAMES].sort());
  });

  it.each(EFFECT_NAMES)('%s', (name) => {
    // Verlet for the markers that live in its march (the accel law, the volumetric step).
    const quality = ['lensing', 'diskVolume'].includes(name) ? 'seed' : 'default';
    // The sky's shift exists only for a moving camera.
    const moving = name === 'skyShift';
    const on = compiled({ ...EFFECT_DEFAULTS }, quality, moving);
    const off = compiled({ ...EFFECT_DEFAULTS, [name]: false }, quality, moving);
    for (const marker of MARKERS[name]) {
      expect(on, `${marker} with ${name} on`).toContain(marker);
      expect(off, `${marker} with ${name} off`).not.toContain(marker);
    }
  });

  it('a view of lensed stars alone carries no disk code at all', () => {
    const stars = compiled({ ...Object.fromEntries(EFFECT_NAMES.map((n) => [n, false])), lensing: true, stars: true });
    for (const marker of [...MARKERS.disk, ...MARKERS.doppler, ...MARKERS.galaxy, 'diskCrossingLight', 'planeStep']) {
      if (marker === 'planeStep') expect(stars).toContain(marker);
      else expect(stars).not.toContain(marker);
    }
  });

  it('skyShift on or off, a camera at rest gets the same program', () => {
    const header = (skyShift) => buildDefines({ quality: resolveQuality('default'), cameraModel: 'static', effects: { ...EFFECT_DEFAULTS, skyShift }, output: 'color' });
    expect(header(true)).toEqual(header(false));
  });

  it('a camera at rest compiles none of the moving camera’s code; a moving one does', () => {
    const header = (moving) => buildDefines({ quality: resolveQuality('default'), cameraModel: 'static', effects: { ...EFFECT_DEFAULTS }, output: 'color', moving }).header;
    const rest = preprocess(fragmentSource(header(false))).text.replace(/\/\/.*$/gm, '');
    const moving = preprocess(fragmentSource(header(true))).text.replace(/\/\/.*$/gm, '');
    for (const marker of ['aberrateToStatic', 'observerShift', 'uCameraVelocity']) {
      expect(rest).not.toContain(marker);
      expect(moving).toContain(marker);
    }
  });

  it('the preprocessor here follows #if/#elif/#else/#endif', () => {
    const src = '#define A\n#if defined(A) && !defined(B)\nyes\n#elif defined(B)\nno1\n#else\nno2\n#endif\n#ifndef A\nno3\n#endif';
    expect(preprocess(src).text).toBe('#define A\nyes');
  });
});
