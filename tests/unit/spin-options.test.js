// The spin option: what it accepts, what it refuses (with the option named),
// the camera model and disk it implies, and the program it asks for.

import { describe, expect, it } from 'vitest';
import oracle from '../fixtures/kerr-oracle.json';
import { sceneDefines } from '../../src/gl/program/defines.js';
import { orbitPosition } from '../../src/physics/orbit.js';
import { resolveScene } from '../../src/physics/scene.js';

const radii = (a) => oracle.spins.find((s) => s.a_star === a);

describe('the spin option', () => {
  it.each([
    [{ spin: 1 }, RangeError, /spin: must lie in \(-1, 1\), got 1/],
    [{ spin: -1 }, RangeError, /spin: must lie in \(-1, 1\)/],
    [{ spin: Number.NaN }, TypeError, /spin: expected a finite number/],
    [{ spin: '0.5' }, TypeError, /spin: expected a finite number, got 0.5/],
    [{ spin: 0.9, quality: 'seed' }, RangeError, /spin: .*the seed preset \(method 'verlet'\) is Schwarzschild-only/],
    [{ spin: 0.9, quality: { method: 'verlet' } }, RangeError, /Schwarzschild-only/],
    [{ spin: 0.9, camera: { model: 'coordinate' } }, RangeError, /camera.model: 'coordinate' is Schwarzschild-only.*'zamo'/],
    [{ spin: 0.5, camera: { model: 'static' } }, RangeError, /camera.model: 'static' is Schwarzschild-only/],
    [{ spin: 0.9, camera: { motion: 'fall' } }, RangeError, /camera.motion: the named motions are Schwarzschild geodesics.*camera.velocity.*spin: 0/],
    [{ spin: 0.9, camera: { motion: 'orbit' } }, RangeError, /camera.motion: the named motions are Schwarzschild geodesics/],
    [{ spin: 0.9, camera: { velocity: [0, 0, 1] } }, RangeError, /camera.velocity/],
    [{ spin: 0.9, camera: { position: [0.8, 0, 0] } }, RangeError, /camera.position: Boyer–Lindquist r = 0.66\d* is inside the horizon \(r\+ = 0.71794/],
    [{ spin: 0.9, disk: { inner: 0.75 } }, RangeError, /disk.inner: must lie in \(0.7789\d*, 40\), got 0.75/],
    [{ spin: -0.9, disk: { inner: 1.9 } }, RangeError, /disk.inner: must lie in \(1.9551\d*, 40\)/],
  ])('refuses %j', (options, type, message) => {
    expect(() => resolveScene(options)).toThrow(type);
    expect(() => resolveScene(options)).toThrow(message);
  });

  it('puts the disk’s inner edge at the ISCO of the gas’s sense (the oracle’s radii), unless given', () => {
    expect(resolveScene({}).diskShape.inner).toBe(3);
    expect(resolveScene({ spin: 0.9 }).diskShape.inner).toBeCloseTo(radii(0.9).r_isco_pro, 7);
    expect(resolveScene({ spin: -0.9 }).diskShape.inner).toBeCloseTo(radii(0.9).r_isco_retro, 7);
    expect(resolveScene({ spin: 0.998 }).diskShape.inner).toBeCloseTo(radii(0.998).r_isco_pro, 7);
    expect(resolveScene({ spin: 0.9, disk: { inner: 2 } }).diskShape.inner).toBe(2);
    expect(resolveScene({ spin: 0.9, effects: { disk: false } }).disk).toBeNull();
  });

  it('draws with the ZAMO camera, which at spin 0 is the static one (the same program)', () => {
    const kerr = resolveScene({ spin: 0.9 });
    expect(kerr.cameraModel).toBe('zamo');
    expect(resolveScene({ spin: 0.9, camera: { model: 'zamo' } }).cameraModel).toBe('zamo');
    expect(kerr.kerr.r).toBeGreaterThan(19.99);
    expect(resolveScene({}).kerr).toBeNull();
    const zamoAtRest = resolveScene({ camera: { model: 'zamo' } });
    expect(zamoAtRest.cameraModel).toBe('static');
    expect(sceneDefines(zamoAtRest).header).toBe(sceneDefines(resolveScene({})).header);
  });

  it('compiles the Kerr march only with a spin, and its sign is a uniform, not a program', () => {
    expect(sceneDefines(resolveScene({})).header).not.toMatch(/KERR/);
    const header = sceneDefines(resolveScene({ spin: 0.5 })).header;
    expect(header).toMatch(/^#define KERR$/m);
    expect(sceneDefines(resolveScene({ spin: -0.998 })).header).toBe(header);
    expect(sceneDefines(resolveScene({ spin: 0.5 })).key).toMatch(/^default\/zamo\//);
  });

  it('moves the ZAMO camera at a velocity the ZAMO measures, in the Kerr program with the moving camera’s code', () => {
    const scene = resolveScene({ spin: 0.9, camera: { velocity: [0, 0, -0.5] } });
    expect(scene).toMatchObject({ moving: true, cameraModel: 'zamo', velocity: [0, 0, -0.5] });
    const header = sceneDefines(scene).header;
    expect(header).toMatch(/^#define KERR$/m);
    expect(header).toMatch(/^#define CAMERA_MOVING$/m);
    expect(resolveScene({ spin: 0.9, camera: { motion: 'static' } }).moving).toBe(false);
  });

  it('lets the camera into the ergosphere, outside the horizon', () => {
    const scene = resolveScene({ spin: 0.998, camera: { position: orbitPosition(0.9, 88) } });
    expect(scene.kerr.r).toBeLessThan(1); // the ergosphere's edge at the equator is r = 2M = 1
    expect(scene.kerr.alpha).toBeGreaterThan(0);
  });
});
