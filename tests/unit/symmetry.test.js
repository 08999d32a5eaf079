// The symmetry the split frame reuses (src/physics/symmetry.js): a camera
// turned about the spin axis sees every ray of the unturned one turned, in
// the CPU twin of the whole trace (float64), for Schwarzschild and Kerr, a
// camera at rest and one on its orbit; and axialTurn finds exactly those turns.
import { describe, expect, it } from 'vitest';
import { orbitPosition } from '../../src/physics/camera.js';
import { resolveScene } from '../../src/physics/scene.js';
import { NO_TURN, axialTurn, turnAbout } from '../../src/physics/symmetry.js';
import { tracePixel } from '../../src/physics/trace.js';
import { angleBetween } from '../../src/physics/vec3.js';

const turnBy = (angle) => ({ angle, cos: Math.cos(angle), sin: Math.sin(angle) });
const cameraOf = (scene) => ({ position: scene.camera.position, basis: scene.basis, velocity: scene.velocity });
const turnedOptions = (options, turn) => {
  const c = options.camera;
  return { ...options, camera: { ...c, position: turnAbout(c.position, turn), target: turnAbout(c.target ?? [0, 0, 0], turn), up: turnAbout(c.up ?? [0, 1, 0], turn), ...(c.velocity ? { velocity: turnAbout(c.velocity, turn) } : {}) } };
};

const SCENES = {
  'default, at rest': { camera: { position: orbitPosition(20, 85), fov: 45 } },
  'spin 0.9, the ZAMO camera': { spin: 0.9, camera: { position: orbitPosition(12, 80, 30), fov: 60 } },
  'orbiting in the disk’s plane': { quality: 'high', camera: { position: orbitPosition(10, 90), motion: 'orbit', fov: 70 } },
  'a velocity in world axes, turned with it': { camera: { position: orbitPosition(8, 70), velocity: [0.2, 0.1, -0.3], fov: 80 } },
};

describe('a camera turned about the spin axis', () => {
  it.each(Object.keys(SCENES))('%s: each ray is the unturned ray turned', (name) => {
    const base = resolveScene(SCENES[name]);
    const seen = { escaped: 0, crossings: 0 };
    for (const angle of [0.3, -2.1]) {
      const turn = turnBy(angle);
      const turned = resolveScene(turnedOptions(SCENES[name], turn));
      const found = axialTurn(cameraOf(base), cameraOf(turned));
      expect(found.angle).toBeCloseTo(angle, 12);
      for (const [px, py] of [[3.5, 10.5], [16.5, 8.5], [20.5, 12.5], [31.5, 17.5], [12.5, 3.5]]) {
        const a = tracePixel(base, 32, 18, px, py);
        const b = tracePixel(turned, 32, 18, px, py);
        seen.escaped += a.fate === 'escaped' ? 1 : 0;
        seen.crossings += a.crossings.length;
        expect(b.fate).toBe(a.fate);
        if (a.direction) expect(angleBetween(b.direction, turnAbout(a.direction, turn))).toBeLessThan(1e-9);
        expect(b.crossings.length).toBe(a.crossings.length);
        a.crossings.forEach((c, i) => {
          turnAbout(c.point, turn).forEach((x, k) => expect(b.crossings[i].point[k]).toBeCloseTo(x, 8));
        });
        if (a.g !== null) expect(b.g).toBeCloseTo(a.g, 10);
      }
    }
    expect(seen.escaped).toBeGreaterThan(0); // the pixels reach the sky and cross the disk plane
    expect(seen.crossings).toBeGreaterThan(0);
  });

  it('is found only where the whole camera turned: position, view, roll and velocity', () => {
    const base = resolveScene(SCENES['a velocity in world axes, turned with it']);
    const turn = turnBy(0.7);
    expect(axialTurn(cameraOf(base), cameraOf(base))).toEqual({ ...NO_TURN });
    const options = SCENES['a velocity in world axes, turned with it'];
    const turned = turnedOptions(options, turn);
    expect(axialTurn(cameraOf(base), cameraOf(resolveScene(turned))).angle).toBeCloseTo(0.7, 12);
    // The velocity left in world axes, the view tilted, the camera rolled, the radius changed: none is a turn.
    const breaks = [
      { ...turned, camera: { ...turned.camera, velocity: options.camera.velocity } },
      { ...turned, camera: { ...turned.camera, target: [0, 0.5, 0] } },
      { ...turned, camera: { ...turned.camera, up: [0.1, 1, 0] } },
      { ...turned, camera: { ...turned.camera, position: turned.camera.position.map((x) => x * 1.01) } },
      { ...options, camera: { ...options.camera, position: orbitPosition(8, 71) } },
    ];
    for (const other of breaks) expect(axialTurn(cameraOf(base), cameraOf(resolveScene(other)))).toBe(null);
  });

  it('takes its angle from the view when the camera sits on the axis', () => {
    const onAxis = { camera: { position: [0, 15, 0], target: [1, 0, 0], up: [0, 0, -1], fov: 60 } };
    const base = resolveScene(onAxis);
    const turn = turnBy(1.1);
    const turned = resolveScene(turnedOptions(onAxis, turn));
    expect(axialTurn(cameraOf(base), cameraOf(turned)).angle).toBeCloseTo(1.1, 12);
  });
});
