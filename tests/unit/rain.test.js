// The rain camera (src/physics/rain.js, twin shaders/rain.glsl): the 'fall'
// camera's own frame, regular through the horizon. Checked against what does
// not share its formulas: the static observer's route outside (aberration,
// then the static camera), the photon's four-momentum in Painlevé–Gullstrand
// coordinates, the exact orbit in elliptic integrals (exact.js) for rays
// from inside, and the march's own fates at the edge of the black region.

import { describe, expect, it } from 'vitest';
import { RAIN_FLOOR, rainObserverFactorInv, rainRay, rainShadowRadius, rainSkyShift, rainSpeed, rainTimeLeft } from '../../src/physics/rain.js';
import { aberrateToStatic, fallingShadowAtHorizon, fallingShadowRadius, motionPath, observerShift } from '../../src/physics/motion.js';
import { localToCoordinate } from '../../src/physics/camera.js';
import { exactRay, sweep } from '../../src/physics/exact.js';
import { traceRay } from '../../src/physics/integrator.js';
import { insideSweep, planeOf } from '../../src/physics/plane.js';
import { resolveScene } from '../../src/physics/scene.js';
import { B_CRIT } from '../../src/physics/constants.js';
import { addScaled, angleBetween, cross, dot, length, normalize, scale } from '../../src/physics/vec3.js';

/** A seeded generator, so that the "random" rays are the same every run. */
function random(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}
const unit = (next) => normalize([2 * next() - 1, 2 * next() - 1, 2 * next() - 1]);
/** The direction ψ off the inward one at `position`, turned towards `side`. */
const offInward = (position, psi, side = [1, 0, 0]) => {
  const inward = scale(normalize(position), -1);
  const across = normalize(addScaled(side, inward, -dot(side, inward)));
  return addScaled(scale(inward, Math.cos(psi)), across, Math.sin(psi));
};

describe('the rain camera', () => {
  it('outside the horizon, is the static observer’s route: the same coordinate direction and the same factor', () => {
    const next = random(7);
    for (const r of [1.0001, 1.01, 1.3, 2, 6, 40]) {
      const position = scale(unit(next), r);
      const velocity = scale(position, -rainSpeed(r) / r);
      for (let i = 0; i < 20; i++) {
        const n = unit(next);
        const ray = rainRay(position, n);
        const toStatic = aberrateToStatic(n, velocity);
        expect(angleBetween(ray.direction, localToCoordinate(position, toStatic)), `r = ${r}`).toBeLessThan(r < 1.001 ? 1e-9 : 1e-12);
        // ε/E = (ν_cam/ν_static)(ν_static/ν_∞)
        expect(ray.shift / (observerShift(toStatic, velocity) * rainObserverFactorInv(r))).toBeCloseTo(1, r < 1.001 ? 8 : 11);
        expect(ray.dark).toBe(false);
      }
    }
  });

  it('gives E, L and the ray’s sense from the photon’s momentum in Painlevé–Gullstrand coordinates, which is null', () => {
    const next = random(11);
    for (const r of [0.05, 0.3, 0.9999, 1, 1.0001, 3]) {
      const v = rainSpeed(r);
      for (let i = 0; i < 20; i++) {
        const position = scale(unit(next), r);
        const n = unit(next);
        const rhat = normalize(position);
        const nr = dot(n, rhat);
        // p = ε(e_t − n), e_t = ∂t − v ∂r: p^t = 1, p^r = −(v + n_r), r p^⊥ = −n⊥ (ε = 1).
        const [pt, pr, pPerp] = [1, -(v + nr), length(addScaled(n, rhat, -nr))];
        // ds² = −(1 − v²) dt² + 2v dt dr + dr² + r² dΩ²
        expect(-(1 - v * v) * pt * pt + 2 * v * pt * pr + pr * pr + pPerp * pPerp).toBeCloseTo(0, 12);
        const E = (1 - v * v) * pt - v * pr; // −p_t
        const ray = rainRay(position, n);
        expect(ray.energy).toBeCloseTo(E, 12);
        expect(ray.dark).toBe(!(E > 0));
        if (ray.dark) continue;
        expect(ray.b).toBeCloseTo((r * pPerp) / E, 10);
        expect(ray.outward).toBe(-pr > 0); // traced back, the ray goes against p^r
        expect(ray.shift * rainObserverFactorInv(r)).toBeGreaterThan(0);
        // The coordinate direction the march takes has the same b and sense.
        const h = length(cross(position, ray.direction));
        expect(Math.sqrt(h * h / (1 - (h * h) / r ** 3))).toBeCloseTo(ray.b, 8);
        expect(dot(ray.direction, rhat) > 0).toBe(ray.outward);
      }
    }
  });

  it('goes from outside to inside with no jump: at r = 1 ± 1e-9 the same rays and factors', () => {
    const next = random(3);
    for (let i = 0; i < 50; i++) {
      const dir = unit(next);
      const n = unit(next);
      const [a, b] = [rainRay(scale(dir, 1 + 1e-9), n), rainRay(scale(dir, 1 - 1e-9), n)];
      if (a.dark || b.dark) continue;
      expect(angleBetween(a.direction, b.direction)).toBeLessThan(1e-7);
      expect(a.shift / b.shift).toBeCloseTo(1, 7);
    }
  });

  it('sees black a cap round the inward direction whose edge is the closed form, the falling camera’s shadow outside', () => {
    for (const r of [1.0001, 1.2, 1.5, 2, 3, 20]) expect(rainShadowRadius(r)).toBeCloseTo(fallingShadowRadius(r), 11);
    expect(rainShadowRadius(1)).toBeCloseTo(fallingShadowAtHorizon(), 12);
    expect(rainShadowRadius(1) * 180 / Math.PI).toBeCloseTo(42.10, 2);
    // Inside it widens, towards 90° at the centre, and always holds the E ≤ 0 cap (cos ψ ≥ 1/v).
    let last = rainShadowRadius(1);
    for (const r of [0.9, 0.5, 0.2, 0.1, RAIN_FLOOR, 1e-3, 1e-6]) {
      const edge = rainShadowRadius(r);
      expect(edge).toBeGreaterThan(last);
      expect(edge).toBeGreaterThan(Math.acos(1 / rainSpeed(r)));
      expect(edge).toBeLessThan(Math.PI / 2);
      last = edge;
    }
    expect(rainShadowRadius(1e-8)).toBeCloseTo(Math.PI / 2, 3);
    // At the edge b = bc exactly.
    for (const r of [0.05, 0.5, 0.99]) {
      const position = [0, 0, r];
      expect(rainRay(position, offInward(position, rainShadowRadius(r))).b / B_CRIT).toBeCloseTo(1, 12);
    }
  });

  it('the march’s own fates put the edge where the closed form does (bisection on the fates, default preset)', () => {
    for (const r of [0.9999, 0.7, 0.3, 0.1, RAIN_FLOOR]) {
      const position = [0.3 * r, 0.1 * r, Math.sqrt(0.9) * r];
      const fate = (psi) => {
        const ray = rainRay(position, offInward(position, psi, [0, 1, 0]));
        return ray.dark ? 'horizon' : traceRay(position, ray.direction, { quality: 'default', invB2: ray.invB2 }).fate;
      };
      const edge = rainShadowRadius(r);
      expect(fate(edge - 2e-3), `r = ${r}`).toBe('horizon');
      expect(fate(edge + 2e-3), `r = ${r}`).toBe('escaped');
      expect(fate(0), `r = ${r}`).toBe('horizon'); // straight in: E < 0 inside
      expect(fate(Math.PI), `r = ${r}`).toBe('escaped'); // straight out
    }
  });

  it('sweeps the leg inside the horizon by quadrature to the exact sweep (Carlson’s closed form, exact.js), 1e-9', () => {
    for (const u0 of [1.0001, 1.5, 4, 20]) {
      for (const b of [0.01, 0.5, 1.5, 2.5, 2.59]) expect(Math.abs(insideSweep(u0, 1 / (b * b)) / sweep(b / B_CRIT - 1, 1, u0) - 1)).toBeLessThan(1e-9);
    }
  });

  it('marches rays from inside to the exact direction at infinity as well as the same ray from the horizon out', () => {
    const next = random(5);
    const skyError = (position, direction, b, quality, sr = 1) => {
      const marched = traceRay(position, direction, { quality, invB2: 1 / (b * b) });
      expect(marched.fate).toBe('escaped');
      const exact = exactRay({ r0: length(position), b, sr });
      expect(exact.fate).toBe('escape');
      const { e1, e2 } = planeOf(position, direction);
      return angleBetween(marched.skyDirection, addScaled(scale(e1, Math.cos(exact.phiTotal)), e2, Math.sin(exact.phiTotal)));
    };
    let count = 0;
    let worstReference = 0;
    for (const r of [0.9999, 0.5, 0.1, RAIN_FLOOR]) {
      for (let i = 0; i < 40; i++) {
        const position = scale(unit(next), r);
        const ray = rainRay(position, unit(next));
        if (ray.dark || !(ray.b < B_CRIT * 0.995)) continue; // the sky's rays, short of the critical one
        // What is left is the march's own from the horizon out: the same ray from r = 1.0001, outwards
        // (its step grid a little other, so its error too: measured within 1.2× of it).
        const from = scale(normalize(position), 1.0001);
        const along = normalize(addScaled(scale(normalize(position), Math.sqrt(1.0001 ** 2 - ray.b ** 2 * (1 - 1 / 1.0001))), normalize(addScaled(ray.direction, normalize(position), -dot(ray.direction, normalize(position)))), ray.b));
        expect(skyError(position, ray.direction, ray.b, 'default')).toBeLessThan(1.5 * skyError(from, along, ray.b, 'default') + 1e-7);
        worstReference = Math.max(worstReference, skyError(position, ray.direction, ray.b, 'reference'));
        count += 1;
      }
    }
    expect(count).toBeGreaterThan(60);
    expect(worstReference).toBeLessThan(1e-7);
  });

  it('shifts the sky by 1/(1 − v cos ψ): redshifted overhead (by 1/2 at the horizon), blueshifted towards the edge', () => {
    for (const r of [3, 1, 0.5, 0.1]) {
      const position = [0, r, 0];
      for (const psi of [0.01, 0.5, 1, 1.5, 2, 3].map((f) => rainShadowRadius(r) + (f / 3) * (Math.PI - rainShadowRadius(r)))) {
        const ray = rainRay(position, offInward(position, psi));
        expect(ray.shift).toBeCloseTo(rainSkyShift(r, psi), 12);
      }
    }
    expect(rainSkyShift(1, Math.PI)).toBeCloseTo(0.5, 12);
    expect(rainSkyShift(0.05, Math.PI)).toBeCloseTo(1 / (1 + Math.sqrt(20)), 12);
  });

  it('has (2/3) r^{3/2} of its own time left, as its path says', () => {
    for (const [r0, r1] of [[20, 1], [3, 0.5], [1, 0.05]]) {
      const path = motionPath('fall', [0, 0, r0], rainTimeLeft(r0) - rainTimeLeft(r1));
      expect(length(path.position)).toBeCloseTo(r1, 9);
    }
    expect(rainTimeLeft(1)).toBeCloseTo(2 / 3, 12);
  });
});

describe('a camera inside the horizon', () => {
  const inside = { position: [0, 0.2, 0.5], target: [0, 0, 0] };
  it('is the falling camera, down to r = 0.05, on the plane march with lensing', () => {
    const scene = resolveScene({ camera: { ...inside, motion: 'fall' } });
    expect(scene.rain).toBe(true);
    expect(scene.observerFactorInv).toBe(1);
    expect(resolveScene({ camera: { position: [0, 0, 0.05], target: [1, 0, 0], motion: 'fall' } }).r0).toBe(0.05);
  });

  it('is refused, naming why, for every other camera', () => {
    const cases = [
      [{ camera: inside }, /inside the horizon .*only camera.motion 'fall'/],
      [{ camera: { ...inside, motion: 'static' } }, /inside the horizon/],
      [{ camera: { ...inside, motion: 'drop' } }, /inside the horizon/],
      [{ camera: { ...inside, velocity: [0, 0, -0.5] } }, /camera.velocity is a speed measured by a hovering observer/],
      [{ camera: { position: [0, 0, 0.04], target: [1, 0, 0], motion: 'fall' } }, /goes down to r = 0.05/],
      [{ camera: { ...inside, motion: 'fall' }, quality: 'seed' }, /plane march/],
      [{ camera: { ...inside, motion: 'fall' }, effects: { lensing: false } }, /straight rays have no inside/],
      [{ camera: { ...inside, motion: 'fall' }, spin: 0.5 }, /Cauchy horizon/],
    ];
    for (const [options, message] of cases) expect(() => resolveScene(options), JSON.stringify(options)).toThrow(message);
  });
});

describe('the numbers §8 quotes', () => {
  it('from the closed forms, each against what does not share them', async () => {
    const { NUMBERS } = await import('../../src/page/numbers.js');
    const deg = 180 / Math.PI;
    // The cap's edge by bisection on b(ψ) = r sin ψ / (1 − v cos ψ) = bc, from the E = 0 side.
    const edgeByBisection = (r) => {
      const v = rainSpeed(r);
      let [lo, hi] = [Math.acos(Math.min(1, 1 / v)) + 1e-12, Math.PI];
      for (let i = 0; i < 200; i++) {
        const mid = (lo + hi) / 2;
        if ((r * Math.sin(mid)) / (1 - v * Math.cos(mid)) > B_CRIT) lo = mid;
        else hi = mid;
      }
      return (lo + hi) / 2;
    };
    expect(NUMBERS['rain-cap-half']()).toBe((edgeByBisection(0.5) * deg).toFixed(1));
    expect(NUMBERS['rain-cap-half']()).toBe('53.3');
    expect(NUMBERS['rain-cap-floor']()).toBe((edgeByBisection(0.05) * deg).toFixed(1));
    expect(NUMBERS['rain-floor']()).toBe('0.05');
    expect(NUMBERS['rain-speed-floor']()).toBe(Math.sqrt(20).toFixed(1));
    expect(NUMBERS['rain-overhead-horizon']()).toBe('0.50'); // 1/(1 + v), v = 1
    expect(NUMBERS['rain-overhead-floor']()).toBe((1 / (1 + Math.sqrt(20))).toFixed(2));
    expect(NUMBERS['rain-time-horizon']()).toBe('0.67'); // ∫₀¹ √r dr
    // At the edge, 1 − v cos ψ = r sin ψ / bc: the shift there is bc / (r sin ψ).
    expect(NUMBERS['rain-edge-shift-half']()).toBe((B_CRIT / (0.5 * Math.sin(edgeByBisection(0.5)))).toFixed(1));
  });
});
