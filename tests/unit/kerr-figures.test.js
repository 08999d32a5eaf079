// @vitest-environment happy-dom
// The spinning hole's figures (19, 20), the accuracy figure's Kerr curve and
// the numbers §9 quotes, against the exact Kerr oracle: the radii and the
// shadow's extent come out as the oracle has them, the figures draw them
// without NaN and follow the page's spin.

import { describe, expect, it } from 'vitest';
import oracle from '../fixtures/kerr-oracle.json';
import { orbitCurves, orbitRadii } from '../../figures/kerrOrbitsData.js';
import { shadowEdge } from '../../figures/kerrShadowData.js';
import * as kerrOrbits from '../../figures/kerrOrbits.js';
import * as kerrShadow from '../../figures/kerrShadow.js';
import { measureKerrRule } from '../../figures/accuracyData.js';
import { NUMBERS } from '../../src/page/numbers.js';
import { circularOrbitSpeed, kerrDiskIsco } from '../../src/physics/kerr.js';
import { kerrForwardShift, kerrForwardXi } from '../../src/physics/kerrMarch.js';
import { kerrPotentials } from '../../src/physics/kerrRay.js';
import { orbitalSpeed } from '../../src/physics/redshift.js';
import { B_CRIT } from '../../src/physics/constants.js';

const spins = oracle.spins.filter((s) => s.a_star > 0);

describe('the spinning hole’s figures and numbers', () => {
  it('Figure 20’s radii are the oracle’s, with the disk’s sense swapped for a hole turning against it', () => {
    for (const s of spins) {
      const plus = orbitRadii(s.a_star);
      expect(plus.horizon).toBeCloseTo(s.r_plus, 12);
      expect(plus.iscoWith).toBeCloseTo(s.r_isco_pro, 12);
      expect(plus.iscoAgainst).toBeCloseTo(s.r_isco_retro, 12);
      expect(plus.photonWith).toBeCloseTo(s.r_photon_pro, 12);
      expect(plus.photonAgainst).toBeCloseTo(s.r_photon_retro, 12);
      const minus = orbitRadii(-s.a_star);
      expect(minus.iscoWith).toBeCloseTo(s.r_isco_retro, 12);
      expect(minus.photonWith).toBeCloseTo(s.r_photon_retro, 12);
    }
    const curves = orbitCurves();
    // The disk's inner edge moves in monotonically as the spin turns with it.
    const isco = curves.iscoWith.map(([, r]) => r);
    expect(isco.every((r, i) => i === 0 || r < isco[i - 1])).toBe(true);
    expect(isco[0]).toBeGreaterThan(4.4);
    expect(isco.at(-1)).toBeLessThan(0.6);
  });

  it('Figure 21’s edge is the oracle’s critical curve: a circle of radius bc at rest, the D at 0.998', () => {
    const rest = shadowEdge(0, 90);
    expect(rest.shift).toBeCloseTo(0, 12);
    expect(rest.width / 2).toBeCloseTo(B_CRIT, 12);
    for (const s of spins) {
      for (const curve of s.critical_curves) {
        const alphas = curve.alpha_beta.map(([a]) => a);
        const edge = shadowEdge(s.a_star, curve.theta_o_deg);
        // The oracle keeps every 4th point of its curve; the extremes lie at ψ = 0 and π, which it keeps.
        expect(edge.left).toBeCloseTo(Math.min(...alphas), 9);
        expect(edge.right).toBeCloseTo(Math.max(...alphas), 9);
        expect(shadowEdge(-s.a_star, curve.theta_o_deg).shift).toBeCloseTo(-edge.shift, 12);
      }
    }
  });

  it('§9 quotes the oracle’s radii and shadow, to the digits it shows', () => {
    const s998 = oracle.spins.find((s) => s.a_star === 0.998);
    const s9 = oracle.spins.find((s) => s.a_star === 0.9);
    expect(NUMBERS['kerr-horizon-0998']()).toBe(s998.r_plus.toFixed(2));
    expect(NUMBERS['kerr-isco-0998']()).toBe(s998.r_isco_pro.toFixed(2));
    expect(NUMBERS['kerr-isco-09']()).toBe(s9.r_isco_pro.toFixed(2));
    expect(NUMBERS['kerr-isco-against-0998']()).toBe(s998.r_isco_retro.toFixed(2));
    expect(NUMBERS['kerr-photon-with-0998']()).toBe(s998.r_photon_pro.toFixed(2));
    expect(NUMBERS['kerr-photon-against-0998']()).toBe(s998.r_photon_retro.toFixed(2));
    const edgeOn = s998.critical_curves.find((c) => c.theta_o_deg === 90).alpha_beta.map(([a]) => a);
    expect(NUMBERS['kerr-shadow-left-0998']()).toBe(Math.min(...edgeOn).toFixed(2));
    expect(NUMBERS['kerr-shadow-right-0998']()).toBe(Math.max(...edgeOn).toFixed(2));
    expect(NUMBERS['kerr-shadow-shift-0998']()).toBe(((Math.min(...edgeOn) + Math.max(...edgeOn)) / 2).toFixed(2));
    // The gas's speed through the local frame: at rest the static observer's; the ISCO values the text quotes.
    expect(circularOrbitSpeed(3, 0)).toBeCloseTo(orbitalSpeed(3), 14);
    expect(Number(NUMBERS['kerr-isco-speed-0998']())).toBeLessThan(Number(NUMBERS['kerr-isco-speed-09']()));
    // The forward photon's g: at rest the closed form, and it grows with the spin, as the text says.
    const beta = Math.sqrt(0.5 / (3 - 1));
    expect(kerrForwardShift(3, 0)).toBeCloseTo(Math.sqrt(1 - 1 / 3) * Math.sqrt((1 + beta) / (1 - beta)), 13);
    expect(NUMBERS['kerr-forward-g-0']()).toBe('1.41');
    expect(Number(NUMBERS['kerr-forward-g-09']())).toBeGreaterThan(1.41);
    expect(Number(NUMBERS['kerr-forward-g-0998']())).toBeGreaterThan(Number(NUMBERS['kerr-forward-g-09']()));
    // It is a turning point of the photon's radial potential at the emitter (R = 0, R' ≠ 0): tangent to the orbit.
    for (const spin of [0.5, 0.9, -0.9]) {
      const r = kerrDiskIsco(spin);
      expect(Math.abs(kerrPotentials(r, Math.PI / 2, spin, kerrForwardXi(r, spin), 0).R) / r ** 4).toBeLessThan(1e-14);
    }
  });

  it('Figure 8’s Kerr curve converges: error falls with the step, to the reference’s 1e-7', () => {
    const coarse = measureKerrRule({ method: 'plane', stepFactor: 0.3, uFloor: 0.05, maxSteps: 20000 });
    const fine = measureKerrRule({ method: 'plane', stepFactor: 0.04, uFloor: 0.05, maxSteps: 20000 });
    expect(fine.steps).toBeGreaterThan(5 * coarse.steps);
    expect(fine.error).toBeLessThan(coarse.error / 1e3);
    expect(fine.error).toBeLessThan(1e-7);
  });

  it('the figures draw without NaN and follow the page’s spin and inclination', () => {
    const orbits = document.createElement('div');
    const o = kerrOrbits.mount(orbits, { spin: 0 });
    expect(orbits.querySelector('title').textContent).toMatch(/ISCO 3\.000 rs with the disk/);
    o.update({ spin: 0.998 });
    expect(orbits.querySelector('title').textContent).toMatch(/ISCO 0\.618 rs with the disk and 4\.497 against/);
    expect(orbits.innerHTML).not.toMatch(/NaN/);
    const shadow = document.createElement('div');
    const f = kerrShadow.mount(shadow, { spin: 0, kerrInclination: 90 });
    const before = shadow.querySelector('[data-curve="current"]').getAttribute('d');
    f.update({ spin: 0.998, kerrInclination: 90 });
    expect(shadow.querySelector('[data-curve="current"]').getAttribute('d')).not.toBe(before);
    expect(shadow.querySelector('title').textContent).toMatch(/shifted by 1\.22 rs/);
    f.update({ spin: 0.998, kerrInclination: 17 });
    expect(shadow.querySelectorAll('.reference-curve').length).toBe(4);
    expect(shadow.innerHTML).not.toMatch(/NaN/);
    o.destroy();
    f.destroy();
    expect(orbits.children.length + shadow.children.length).toBe(0);
  });
});
