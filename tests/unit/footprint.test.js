// The pixel's cone on the sky (src/physics/footprint.js) against the exact
// lens map of a static camera (src/physics/exact.js), and stars as points.

import { describe, expect, it } from 'vitest';
import { exactMagnification, footprintMagnification, neighbourFootprint, pixelSolidAngle, pointShare, starPoints } from '../../src/physics/footprint.js';
import { buildStarIndex } from '../../src/physics/starIndex.js';
import { resolveScene } from '../../src/physics/scene.js';
import { tracePixel } from '../../src/physics/trace.js';
import { cameraRay } from '../../src/physics/camera.js';
import { coordinateToLocal } from '../../src/physics/camera.js';
import { exactRay } from '../../src/physics/exact.js';
import { angleBetween, cross, dot, normalize } from '../../src/physics/vec3.js';
import { R_HORIZON } from '../../src/physics/constants.js';

const R0 = 20;
const WIDTH = 480;
const HEIGHT = 480;
const FOV = 30;
const camera = { position: [0, 0, R0], target: [0, 0, 0], up: [0, 1, 0], fov: FOV, model: 'static' };
const tanHalf = Math.tan((FOV * Math.PI) / 360);

/** The exact direction at infinity of pixel (px, py)'s ray: the closed-form sweep in its plane (null if it falls in). */
function exactDirection(px, py) {
  const { direction } = cameraRay(camera, WIDTH, HEIGHT, px, py);
  const p = camera.position;
  const rhat = normalize(p);
  const local = coordinateToLocal(p, direction);
  const alpha = angleBetween(local, rhat.map((x) => -x));
  const b = (R0 * Math.sin(alpha)) / Math.sqrt(1 - R_HORIZON / R0);
  const ray = exactRay({ r0: R0, b, sr: dot(local, rhat) < 0 ? -1 : 1 });
  if (ray.fate !== 'escape') return null;
  const t = normalize(cross(cross(rhat, local), rhat));
  return rhat.map((x, i) => Math.cos(ray.phiTotal) * x + Math.sin(ray.phiTotal) * t[i]);
}

const localAlpha = (px, py) => {
  const sx = ((2 * px) / WIDTH - 1) * tanHalf;
  const sy = (1 - (2 * py) / HEIGHT) * tanHalf;
  return Math.atan(Math.hypot(sx, sy));
};

const footprintAt = (directionOf, px, py) =>
  neighbourFootprint({ centre: directionOf(px, py), left: directionOf(px - 1, py), right: directionOf(px + 1, py), up: directionOf(px, py - 1), down: directionOf(px, py + 1) });

describe('the footprint and its magnification', () => {
  // Pixels from α = 9° (the shadow’s edge is at 7.3°) to 20° off the hole, up to the Einstein ring (20.2°).
  const pixels = [[340.5, 340.5], [370.5, 360.5], [420.5, 390.5], [470.5, 470.5]];

  it('equals the exact lens map’s magnification sin α dα / (sin β dβ) to 1e-3 (directions from the closed form)', () => {
    for (const [px, py] of pixels) {
      const mu = footprintMagnification(exactDirection(px, py), footprintAt(exactDirection, px, py), pixelSolidAngle(WIDTH, HEIGHT, tanHalf, px, py));
      const exact = exactMagnification(R0, localAlpha(px, py)).mu;
      expect(Math.abs(mu / exact - 1)).toBeLessThan(1e-3);
    }
  });

  it('is measured by the renderer’s own marched rays (the CPU twin of trace.glsl) to 1e-3', () => {
    const scene = resolveScene({ camera, quality: 'reference', effects: { disk: false } });
    const marched = (px, py) => tracePixel(scene, WIDTH, HEIGHT, px, py).direction;
    for (const [px, py] of pixels) {
      const mu = footprintMagnification(marched(px, py), footprintAt(marched, px, py), pixelSolidAngle(WIDTH, HEIGHT, tanHalf, px, py));
      expect(Math.abs(mu / exactMagnification(R0, localAlpha(px, py)).mu - 1)).toBeLessThan(1e-3);
    }
  });

  it('is 1 without lensing, at every pixel of the frame, the pixel’s solid angle included', () => {
    // Looking away from the hole (straight rays towards it would meet the horizon).
    const scene = resolveScene({ camera: { ...camera, target: [0, 0, 2 * R0], model: 'coordinate' }, effects: { lensing: false, disk: false } });
    const straight = (px, py) => tracePixel(scene, WIDTH, HEIGHT, px, py).direction;
    for (const [px, py] of [[0.5, 0.5], [240.5, 240.5], [100.5, 400.5], [479.5, 10.5]]) {
      const mu = footprintMagnification(straight(px, py), footprintAt(straight, px, py), pixelSolidAngle(WIDTH, HEIGHT, tanHalf, px, py));
      expect(Math.abs(mu - 1)).toBeLessThan(1e-4);
    }
  });

  it('far from the hole, tends to the point lens A = (u² + 2)/(u √(u² + 4)), and parts from it by about θE closer in', () => {
    // The images of a source u Einstein angles off the axis behind the hole, θ± = (√(u² + 4) ± u) θE / 2,
    // θE = √(2 rs / r0) for a source at infinity: the exact lens map puts the source where the point lens does,
    // and the two images' magnifications add up to A, to within a few θE (the weak field's next order).
    const parting = (r0) => {
      const thetaE = Math.sqrt((2 * R_HORIZON) / r0);
      let worst = 0;
      for (const u of [0.5, 1, 2]) {
        const plus = exactMagnification(r0, ((Math.sqrt(u * u + 4) + u) / 2) * thetaE);
        const minus = exactMagnification(r0, ((Math.sqrt(u * u + 4) - u) / 2) * thetaE);
        expect(plus.side).toBe('same');
        expect(minus.side).toBe('opposite');
        const A = (u * u + 2) / (u * Math.sqrt(u * u + 4));
        worst = Math.max(worst, Math.abs(plus.beta / thetaE / u - 1), Math.abs(minus.beta / thetaE / u - 1), Math.abs((plus.mu + minus.mu) / A - 1));
      }
      return { worst, thetaE };
    };
    const far = parting(1e6);
    const near = parting(1e4);
    expect(far.worst).toBeLessThan(3 * far.thetaE);
    expect(near.worst).toBeLessThan(3 * near.thetaE);
    expect(near.worst).toBeGreaterThan(5 * far.worst); // the difference is the strong field's, shrinking with θE
  });

  it('without any usable neighbour, falls back to a round footprint of the camera’s pixel', () => {
    const f = neighbourFootprint({ centre: [0, 0, 1], left: null, right: null, up: null, down: null }, 0.001);
    expect(f.known).toBe(false);
    expect(footprintMagnification([0, 0, 1], f, 1e-6)).toBeCloseTo(1, 9);
  });
});

describe('stars as points', () => {
  it('a star’s light summed over the pixels round it is its flux × μ, wherever it falls in a pixel, unlensed', () => {
    const scene = resolveScene({ camera: { ...camera, model: 'coordinate' }, effects: { lensing: false, disk: false } });
    const straight = (px, py) => tracePixel(scene, WIDTH, HEIGHT, px, py).direction;
    for (const [fx, fy] of [[0, 0], [0.3, 0.7], [0.5, 0.5]]) {
      const star = { direction: straight(200.5 + fx, 150.5 + fy), flux: 1, temperature: 6500 };
      const index = buildStarIndex([star]);
      let total = 0;
      for (let py = 145.5; py < 157; py++) {
        for (let px = 195.5; px < 207; px++) {
          const d = straight(px, py);
          const light = starPoints(index, d, footprintAt(straight, px, py), pixelSolidAngle(WIDTH, HEIGHT, tanHalf, px, py));
          total += 0.2126 * light[0] + 0.7152 * light[1] + 0.0722 * light[2];
        }
      }
      expect(total).toBeCloseTo(1, 2);
    }
  });

  it('the points take the whole of a footprint the index holds, and hand it to the mean light where it cannot', () => {
    const small = neighbourFootprint({ centre: [0, 0, 1], left: null, right: [1e-3, 0, 1], up: null, down: [0, 1e-3, 1] });
    expect(pointShare([0, 0, 1], small)).toBe(1);
    const large = neighbourFootprint({ centre: [0, 0, 1], left: null, right: normalize([0.05, 0, 1]), up: null, down: normalize([0, 0.05, 1]) });
    expect(pointShare([0, 0, 1], large)).toBe(0);
  });
});

describe('the disk texture’s footprint', () => {
  it('is the derivative of the sheared texture’s coordinates along the pixel’s two axes (against finite differences)', async () => {
    const { diskTextureFootprint } = await import('../../src/physics/footprint.js');
    const { keplerOmega } = await import('../../src/physics/kerr.js');
    const omega = (r) => keplerOmega(r, 0.9);
    const omegaPrime = (r) => (omega(r * (1 + 1e-7)) - omega(r * (1 - 1e-7))) / (2e-7 * r);
    const { keplerOmegaPrime } = await import('../../src/physics/footprint.js');
    for (const r of [3, 6.5, 11]) {
      expect(keplerOmegaPrime(r, 0.9) / omegaPrime(r)).toBeCloseTo(1, 6); // the shader's closed form
      expect(keplerOmegaPrime(r, 0)).toBeCloseTo(-1.5 * keplerOmega(r, 0) / r, 12);
    }
    const coordinates = ([x, z], t) => [(Math.atan2(-z, x) - omega(Math.hypot(x, z)) * t) / (2 * Math.PI), Math.log(Math.hypot(x, z))];
    for (const [point, t] of [[[4, -2], 30], [[-7, 5], 200], [[0.5, 9], 0]]) {
      const across = [1e-3, 4e-4];
      const down = [-2e-4, 8e-4];
      const f = diskTextureFootprint(point, across, down, t, omegaPrime);
      for (const [step, got] of [[across, f.across], [down, f.down]]) {
        const h = 1e-4;
        const plus = coordinates([point[0] + h * step[0], point[1] + h * step[1]], t);
        const minus = coordinates([point[0] - h * step[0], point[1] - h * step[1]], t);
        expect(got[0]).toBeCloseTo((plus[0] - minus[0]) / (2 * h), 7);
        expect(got[1]).toBeCloseTo((plus[1] - minus[1]) / (2 * h), 9);
      }
    }
  });
});
