// src/physics/trace.js, the CPU twin of shaders/trace.glsl: a pixel is taken
// through the scene's camera to the march the shader's preprocessor would
// pick (straight rays without lensing, the Kerr march for a spin, else the
// preset's Schwarzschild march), and its outputs are those march's, with g
// under the effect switches. (Against the shader: tests/browser/twin.test.js
// and kerr-twin.test.js; against the exact reference: accuracy-targets.)

import { describe, expect, it } from 'vitest';
import { cameraRay } from '../../src/physics/camera.js';
import { traceRay } from '../../src/physics/integrator.js';
import { kerrDiskRedshift, marchKerr } from '../../src/physics/kerrMarch.js';
import { orbitPosition } from '../../src/physics/orbit.js';
import { diskRedshift, diskRedshiftParts } from '../../src/physics/redshift.js';
import { resolveScene } from '../../src/physics/scene.js';
import { fateBytes, traceImage, tracePixel } from '../../src/physics/trace.js';

const W = 24;
const H = 14;
const classic = { camera: { position: orbitPosition(20, 85), fov: 45 } };

describe('tracePixel', () => {
  it('at rest marches what traceRay marches from the camera\'s ray, for every preset and camera model', () => {
    for (const quality of ['seed', 'draft', 'default']) {
      for (const camera of [classic.camera, { ...classic.camera, model: 'coordinate' }, { position: orbitPosition(8, 80, 20), motion: 'fall', fov: 70 }]) {
        if (quality === 'seed' && camera.motion) continue; // a moving camera needs the static model
        const scene = resolveScene({ quality, camera });
        for (const [x, y] of [[3.5, 2.5], [12.5, 7.5], [20.5, 11.5]]) {
          const { origin, direction, shift, invB2 } = cameraRay(scene.camera, W, H, x, y);
          const expected = traceRay(origin, direction, { quality: scene.quality, disk: scene.disk, invB2 });
          const t = tracePixel(scene, W, H, x, y);
          expect([t.fate, t.steps, t.direction, t.crossings, t.shift]).toEqual([expected.fate, expected.steps, expected.skyDirection, expected.diskCrossings, shift]);
        }
      }
    }
  });

  it('with a spin marches the Kerr march from the ZAMO camera, and g is the Kerr disk\'s', () => {
    const scene = resolveScene({ ...classic, spin: 0.9 });
    let lit = 0;
    for (let y = 0.5; y < H; y += 3) {
      for (let x = 0.5; x < W; x += 3) {
        const { direction, shift } = cameraRay(scene.camera, W, H, x, y);
        const m = marchKerr(scene.kerr, direction, scene.quality);
        const t = tracePixel(scene, W, H, x, y);
        expect([t.fate, t.steps, t.crossings]).toEqual([m.fate, m.steps, m.crossings]);
        expect(t.direction).toEqual(m.fate === 'escaped' ? m.direction : null);
        const hit = m.crossings.find((c) => c.r >= scene.disk.inner && c.r <= scene.disk.outer);
        expect(t.g).toBe(hit ? kerrDiskRedshift(hit.r, 0.9, m.xi, m.Ecam) * shift : null);
        if (hit) lit++;
      }
    }
    expect(lit).toBeGreaterThan(3);
  });

  it('without lensing draws straight rays, a spinning hole\'s too, its disk crossed once', () => {
    for (const spin of [0, 0.998]) {
      const scene = resolveScene({ ...classic, spin, effects: { lensing: false } });
      const pixels = traceImage(scene, W, H);
      expect(pixels.every((t) => t.steps === 1 && t.crossings.length <= 1)).toBe(true);
      expect(pixels.some((t) => t.fate === 'horizon')).toBe(true);
      expect(pixels.filter((t) => t.g !== null).every((t) => Number.isFinite(t.g) && t.g > 0)).toBe(true);
    }
  });

  it('gives g only where its effects are on: gravitational, Doppler with the camera\'s factor, both, neither', () => {
    const camera = { position: orbitPosition(10, 86), motion: 'orbit', fov: 60 };
    const effects = (gravitationalRedshift, doppler) => resolveScene({ camera, effects: { gravitationalRedshift, doppler } });
    const scene = effects(true, true);
    const pixels = traceImage(scene, W, H);
    const hits = pixels.map((t, i) => [t, i]).filter(([t]) => t.g !== null);
    expect(hits.length).toBeGreaterThan(20);
    for (const [t, i] of hits) {
      const c = t.crossings.find((k) => k.r >= scene.disk.inner && k.r <= scene.disk.outer);
      const parts = diskRedshiftParts(c.point, c.direction, scene.r0);
      expect(t.g).toBeCloseTo(diskRedshift(c.point, c.direction, scene.r0) * t.shift, 12);
      const at = (s) => tracePixel(s, W, H, (i % W) + 0.5, Math.floor(i / W) + 0.5).g;
      expect(at(effects(true, false))).toBeCloseTo(parts.gravitational, 12);
      expect(at(effects(false, true))).toBeCloseTo(parts.doppler * t.shift, 12);
      expect(at(effects(false, false))).toBe(1);
    }
  });

  it('writes the fate output\'s bytes, and no crossing without a disk', () => {
    const withDisk = traceImage(resolveScene(classic), W, H);
    const noDisk = traceImage(resolveScene({ ...classic, effects: { disk: false } }), W, H);
    expect(withDisk.some((t) => fateBytes(t)[1] === 255)).toBe(true);
    expect(noDisk.every((t) => !t.crossedDisk && t.g === null)).toBe(true);
    expect(fateBytes(withDisk[0])).toEqual([0, 0, 255, 255]); // a corner of the classic view: sky
  });
});
