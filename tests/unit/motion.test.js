// A moving camera on the CPU, against independent results: the aberration of
// every pixel against the Lorentz boost of the photon's 4-momentum (1e-12),
// the named motions' speeds, the shadow's edge seen falling straight in
// against the aberration formula, and the disk's g seen from an orbiting
// camera against the ratio of the two observers' p·u (Minkowski products in
// each one's local static frame, with the photon's conserved energy).

import { describe, expect, it } from 'vitest';
import { cameraRay, coordinateToLocal, localToCoordinate } from '../../src/physics/camera.js';
import { aberrateToStatic, dropSpeed, fallSpeed, motionPath, motionVelocity, movingShadowCircle, movingShadowRadius, observerShift } from '../../src/physics/motion.js';
import { exactFate, impactParameter } from '../../src/physics/integrator.js';
import { orbitPosition } from '../../src/physics/orbit.js';
import { diskRedshift } from '../../src/physics/redshift.js';
import { NUMBERS } from '../../src/page/numbers.js';
import { shadowAngularRadius } from '../../src/physics/shadow.js';
import { RAIN_FLOOR } from '../../src/physics/rain.js';
import { traceRay } from '../../src/physics/integrator.js';
import { addScaled, angleBetween, cross, dot, length, normalize, scale } from '../../src/physics/vec3.js';

/** The photon's 4-momentum (E, p) in the moving frame, boosted by −β back to the static frame: (E, p) there. */
function boostToStatic(E, p, beta) {
  const b2 = beta[0] ** 2 + beta[1] ** 2 + beta[2] ** 2;
  const gamma = 1 / Math.sqrt(1 - b2);
  const bp = beta[0] * p[0] + beta[1] * p[1] + beta[2] * p[2];
  const Es = gamma * (E + bp);
  const ps = p.map((c, i) => c + ((gamma - 1) * bp / b2 + gamma * E) * beta[i]);
  return { E: Es, p: ps };
}

describe('a moving camera', () => {
  const VELOCITIES = [[0.3, 0, 0], [0, -0.6, 0.2], [-0.5, 0.5, 0.5], [0, 0, 0.99]];
  const DIRECTIONS = [[0, 0, -1], normalize([1, 2, 3]), normalize([-0.3, 0.1, 0.9]), [1, 0, 0]];

  it('aberrates each pixel’s direction as the Lorentz boost of the photon’s 4-momentum does, to 1e-12', () => {
    for (const beta of VELOCITIES) {
      for (const n of DIRECTIONS) {
        // The photon seen arriving from n' travels along k' = −n' with energy 1 in the camera's frame.
        const { E, p } = boostToStatic(1, n.map((c) => -c), beta);
        const expected = p.map((c) => -c / E);
        const actual = aberrateToStatic(n, beta);
        for (let i = 0; i < 3; i++) expect(Math.abs(actual[i] - expected[i])).toBeLessThan(1e-12);
        expect(length(actual)).toBeCloseTo(1, 14);
        // ν_camera/ν_static = 1/E: the observer's shift for light arriving from the static direction.
        expect(Math.abs(observerShift(actual, beta) - 1 / E)).toBeLessThan(1e-12);
      }
    }
  });

  it('moves as each named motion says: orbit along ŷ × r̂ at √(M/(r0 − 2M)), fall inwards at √(1/r0)', () => {
    const at = [3, 0, 4]; // r0 = 5 in the disk plane
    const orbit = motionVelocity('orbit', at);
    expect(length(orbit)).toBeCloseTo(Math.sqrt(0.5 / 4), 15);
    expect(orbit[0] * 4 - orbit[2] * 3).toBeGreaterThan(0); // along ŷ × r̂ = (z, 0, −x)/r
    expect(motionVelocity('orbit-retrograde', at)).toEqual(orbit.map((c) => -c));
    const fall = motionVelocity('fall', at);
    fall.forEach((c, i) => expect(c / length(fall)).toBeCloseTo(-at[i] / 5, 15));
    expect(length(fall)).toBeCloseTo(Math.sqrt(1 / 5), 15);
    expect(motionVelocity('static', at)).toEqual([0, 0, 0]);
    expect(() => motionVelocity('orbit', [0, 1.4, 0.2])).toThrow(/photon sphere/);
    expect(() => motionVelocity('orbit', [0, 10, 0])).toThrow(/axis/);
    expect(() => motionVelocity('warp', at)).toThrow(/unknown motion "warp"/);
    expect(() => cameraRay({ position: at, velocity: [0.6, 0.9, 0] }, 4, 4, 2, 2)).toThrow(/below 1/);
    expect(() => cameraRay({ position: at, motion: 'fall', model: 'coordinate' }, 4, 4, 2, 2)).toThrow(/'static' camera model/);
  });

  it('sees the shadow shrink by the aberration formula when falling straight in (CPU trace of the edge)', () => {
    for (const [r0, beta] of [[20, 0.5], [6, -0.3], [3, Math.sqrt(1 / 3)]]) {
      const camera = { position: [0, 0, r0], velocity: [0, 0, -beta] }; // towards the hole for β > 0
      // The edge: the pixel angle where the traced fate flips, found by bisection on a 1-pixel-wide view.
      const fate = (angle) => {
        const t = Math.tan(angle);
        const { origin, direction } = cameraRay({ ...camera, fov: 2 * Math.atan(t) * (180 / Math.PI) }, 1, 1, 0.5, 0); // the pixel at the top edge
        return traceRay(origin, direction, { quality: 'reference', disk: null }).fate;
      };
      let lo = 1e-3;
      let hi = Math.PI / 2 - 1e-3;
      for (let k = 0; k < 40; k++) {
        const mid = (lo + hi) / 2;
        if (fate(mid) === 'horizon') lo = mid;
        else hi = mid;
      }
      const expected = movingShadowRadius(shadowAngularRadius(r0), beta);
      expect(Math.abs((lo + hi) / 2 - expected), `r0 = ${r0}, β = ${beta}`).toBeLessThan(2e-6);
    }
  });

  it('gives the disk’s g seen from an orbiting camera as the ratio of the two observers’ p·u', () => {
    const r0 = 8;
    const camera = { position: orbitPosition(r0, 90, 30), fov: 40, motion: 'orbit' };
    const beta = motionVelocity('orbit', camera.position);
    let checked = 0;
    for (let y = 0; y < 9; y++) {
      for (let x = 0; x < 16; x++) {
        const { origin, direction, shift } = cameraRay(camera, 16, 9, x + 0.5, y + 0.5);
        const trace = traceRay(origin, direction, { quality: 'reference', disk: null });
        const hit = trace.diskCrossings.find((c) => c.r >= 3 && c.r <= 12);
        if (!hit) continue;
        const g = diskRedshift(hit.point, hit.direction, r0) * shift;
        // Independently: p·u in each observer's local static frame, with the photon's Killing energy E = 1,
        // so its local energy is 1/√(1 − 1/r); u = γ(1, β); the photon moves along −(traced direction).
        const pu = (r, travelLocal, velocity) => {
          const gamma = 1 / Math.sqrt(1 - velocity.reduce((s, c) => s + c * c, 0));
          const e = 1 / Math.sqrt(1 - 1 / r);
          return gamma * e * (1 - velocity.reduce((s, c, i) => s + c * travelLocal[i], 0));
        };
        const kEmit = coordinateToLocal(hit.point, hit.direction).map((c) => -c);
        const phiHat = normalize([hit.point[2], 0, -hit.point[0]]); // ŷ × r̂: the gas's direction
        const gasBeta = phiHat.map((c) => c * Math.sqrt(0.5 / (hit.r - 1)));
        const kCamera = coordinateToLocal(origin, direction).map((c) => -c);
        const exact = pu(r0, kCamera, beta) / pu(hit.r, kEmit, gasBeta);
        expect(Math.abs(g / exact - 1)).toBeLessThan(1e-6);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(20);
  });

  it('moves along its path: an orbit keeps r0 and comes round after 2π/Ω; a fall obeys dr/dτ = −√(rs/r)', () => {
    const start = orbitPosition(8, 60, 10); // off the disk plane: the orbit is an inclined great circle
    const period = (2 * Math.PI) / Math.sqrt(0.5 / 8 ** 3);
    for (const tau of [0, period / 7, period / 3]) {
      const { position, velocity } = motionPath('orbit', start, tau);
      expect(length(position)).toBeCloseTo(8, 12);
      expect(Math.abs(position.reduce((s, c, i) => s + c * velocity[i], 0))).toBeLessThan(1e-12); // tangential
      expect(length(velocity)).toBeCloseTo(Math.sqrt(0.5 / 7), 14);
    }
    motionPath('orbit', start, period).position.forEach((c, i) => expect(c).toBeCloseTo(start[i], 9));
    expect(motionPath('orbit', start, 0).velocity).toEqual(motionVelocity('orbit', start));
    // The fall: a centred difference of r(τ) against −√(1/r), and the floor reached in finite time.
    const fallStart = [0, 0, 20];
    for (const tau of [1, 20, 50]) {
      const h = 1e-4;
      const r = (t) => length(motionPath('fall', fallStart, t).position);
      expect((r(tau + h) - r(tau - h)) / (2 * h)).toBeCloseTo(-Math.sqrt(1 / r(tau)), 6);
      expect(length(motionPath('fall', fallStart, tau).velocity)).toBeCloseTo(Math.sqrt(1 / r(tau)), 12);
    }
    // Through the horizon, not stopped at it: r = 0.5 after (2/3)(20^{3/2} − 0.5^{3/2}), still falling.
    const inside = motionPath('fall', fallStart, (2 / 3) * (20 ** 1.5 - 0.5 ** 1.5));
    expect(length(inside.position)).toBeCloseTo(0.5, 9);
    expect(inside.done).toBe(false);
    const end = motionPath('fall', fallStart, (2 / 3) * 20 ** 1.5);
    expect(end.done).toBe(true);
    expect(length(end.position)).toBe(RAIN_FLOOR);
    expect(RAIN_FLOOR).toBe(0.05);
    // The drop starts at rest, which no one can inside: it ends outside, at the orbit's nearest.
    expect(length(motionPath('drop', fallStart, 1e4).position)).toBe(1.05);
  });

  it('drops from rest at its own radius: dr/dτ = −√(rs/r − rs/r0), its energy E = √(1 − rs/r0) kept, the floor at τ short of π r0^{3/2}/2', () => {
    const r0 = 20;
    const start = orbitPosition(r0, 84);
    expect(motionVelocity('drop', start)).toEqual([0, 0, 0]); // at rest where it starts
    expect(motionPath('drop', start, 0).position.map((c, i) => c - start[i]).every((d) => Math.abs(d) < 1e-12)).toBe(true);
    const E = Math.sqrt(1 - 1 / r0);
    const r = (t) => length(motionPath('drop', start, t).position);
    for (const tau of [5, 40, 100, 130]) {
      const h = 1e-4;
      expect((r(tau + h) - r(tau - h)) / (2 * h)).toBeCloseTo(-Math.sqrt(1 / r(tau) - 1 / r0), 6);
      // The static observer's speed and the conserved energy: γ √(1 − rs/r) = E.
      const v = length(motionPath('drop', start, tau).velocity);
      expect(v).toBeCloseTo(dropSpeed(r(tau), r0), 12);
      expect(Math.sqrt(1 - 1 / r(tau)) / Math.sqrt(1 - v * v)).toBeCloseTo(E, 12);
      // Along the camera's own direction, inwards.
      const along = normalize(motionPath('drop', start, tau).velocity);
      normalize(start).forEach((c, i) => expect(along[i]).toBeCloseTo(-c, 12));
    }
    // Far out it is the fall from infinity; it reaches the floor before the centre's τ = π r0^{3/2}/2.
    expect(dropSpeed(3, 1e12)).toBeCloseTo(fallSpeed(3), 10);
    const end = motionPath('drop', start, (Math.PI / 2) * r0 ** 1.5);
    expect(end.done).toBe(true);
    expect(length(end.position)).toBeCloseTo(1.05, 12);
    expect(() => dropSpeed(0.9, 20)).toThrow(/rs < r ≤ r0/);
  });
});

describe('the shadow of a camera moving across the line of sight', () => {
  // The exact edge, found without the circle: a camera-frame direction is in the shadow when the
  // ray it sees, taken to the static frame and to the flat embedding, falls in by the exact criterion.
  const inShadow = (position, velocity, n) => {
    const direction = localToCoordinate(position, aberrateToStatic(n, velocity));
    return exactFate(length(position), dot(position, direction) < 0, impactParameter(position, direction).b) === 'horizon';
  };

  it.each([
    ['riding the ISCO in the disk\'s plane', [0, 0, 3], 'orbit'],
    ['on the retrograde orbit at 6', orbitPosition(6, 70, 40), 'orbit-retrograde'],
    ['at 0.9 c sideways and inwards at 10', orbitPosition(10, 60, -30), [0.6, -0.2, -0.5]],
  ])('stays a circle, smaller and moved towards the motion: %s', (name, position, motion) => {
    const velocity = typeof motion === 'string' ? motionVelocity(motion, position) : motion;
    const psi = shadowAngularRadius(length(position));
    const circle = movingShadowCircle(position, velocity, psi);
    expect(circle.radius).toBeLessThan(psi);
    // The edge in 24 directions round the predicted centre, bisected on the exact fate: all at the predicted radius.
    const helper = Math.abs(circle.centre[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
    const t1 = normalize(cross(circle.centre, helper));
    const t2 = cross(circle.centre, t1);
    for (let k = 0; k < 24; k++) {
      const phi = (2 * Math.PI * k) / 24;
      const along = (alpha) => {
        const t = addScaled(scale(t1, Math.cos(phi)), t2, Math.sin(phi));
        return addScaled(scale(circle.centre, Math.cos(alpha)), t, Math.sin(alpha));
      };
      let [lo, hi] = [0, Math.PI * 0.999];
      expect(inShadow(position, velocity, along(lo))).toBe(true);
      expect(inShadow(position, velocity, along(hi))).toBe(false);
      for (let i = 0; i < 60; i++) {
        const mid = (lo + hi) / 2;
        if (inShadow(position, velocity, along(mid))) lo = mid;
        else hi = mid;
      }
      expect(Math.abs((lo + hi) / 2 - circle.radius), `${name}, ${k}`).toBeLessThan(1e-9);
    }
  });

  it('riding the ISCO: 40.89° against 45° hovering, its centre 22.2° ahead of the hole\'s static direction, the hole itself 30° ahead', () => {
    const position = [0, 0, 3];
    const circle = movingShadowCircle(position, motionVelocity('orbit', position), shadowAngularRadius(3));
    const deg = 180 / Math.PI;
    const d = [0, 0, -1];
    expect(circle.radius * deg).toBeCloseTo(40.893, 3);
    expect(circle.rest * deg).toBeCloseTo(45, 12);
    expect(angleBetween(circle.centre, d) * deg).toBeCloseTo(22.208, 3);
    // The hole's direction moves by the aberration of a right angle at β = 1/2: sin θ' = 1/γ, 30° exactly.
    expect(angleBetween(circle.hole, d) * deg).toBeCloseTo(30, 10);
    expect(dot(circle.centre, [1, 0, 0])).toBeGreaterThan(0); // ahead: the orbit moves along +x here
    // The article quotes these, computed by the same function at the ISCO in the disk's plane.
    expect([NUMBERS['orbit-shadow-radius']({}), NUMBERS['orbit-shadow-rest']({}), NUMBERS['orbit-shadow-centre']({}), NUMBERS['orbit-hole-ahead']({})]).toEqual(['40.9', '45', '22.2', '30']);
  });

  it('is movingShadowRadius for motion straight at the hole, and the static shadow at rest', () => {
    const position = orbitPosition(6, 80, 20);
    const psi = shadowAngularRadius(6);
    const inward = scale(normalize(position), -0.4);
    expect(movingShadowCircle(position, inward, psi).radius).toBeCloseTo(movingShadowRadius(psi, 0.4), 12);
    expect(movingShadowCircle(position, [0, 0, 0], psi).radius).toBeCloseTo(psi, 12);
  });
});
