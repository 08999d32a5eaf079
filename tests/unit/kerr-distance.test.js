// Two facts §9 quotes about a spinning hole's disk, from the physics core
// against independent forms: the energy radiated by gas that reaches the
// innermost stable orbit, 1 − E_ISCO, and how far apart in proper distance
// the radii are that crowd together in Boyer–Lindquist r near maximal spin.
import { describe, expect, it } from 'vitest';
import { circularOrbitEnergy, kerrDiskIsco, kerrHorizons, kerrPhotonOrbitRadii, properRadialDistance } from '../../src/physics/kerr.js';
import { integrate } from '../../src/physics/quadrature.js';
import { NUMBERS } from '../../src/page/numbers.js';

/** ∫ √(Σ/Δ) dr in the disk's plane by quadrature, with r = r₊ + t² to take the horizon's 1/√ singularity out. */
function properByQuadrature(r1, r2, spin) {
  const { outer, inner } = kerrHorizons(spin);
  const f = (t) => (2 * (outer + t * t)) / Math.sqrt(t * t + outer - inner);
  return integrate(f, Math.sqrt(r1 - outer), Math.sqrt(r2 - outer), 1e-13);
}

describe('a spinning hole\'s disk, measured', () => {
  it('radiates 1 − E_ISCO by its inner edge: BPT\'s E against E = √(1 − 2M/(3 r_ISCO))', () => {
    for (const spin of [-0.998, -0.5, 0, 0.5, 0.9, 0.998]) {
      const r = kerrDiskIsco(spin);
      expect(circularOrbitEnergy(r, spin)).toBeCloseTo(Math.sqrt(1 - 1 / (3 * r)), 12); // M = 1/2
    }
    expect(circularOrbitEnergy(3, 0)).toBeCloseTo(Math.sqrt(8 / 9), 14);
    expect([NUMBERS['kerr-binding-0'](), NUMBERS['kerr-binding-09'](), NUMBERS['kerr-binding-0998'](), NUMBERS['kerr-binding-against-0998']()]).toEqual(['5.7', '15.6', '32.1', '3.8']);
  });

  it('keeps the horizon, the photon orbit and the ISCO apart in proper distance as their r merge', () => {
    for (const spin of [0, 0.5, 0.9, 0.998]) {
      const { outer } = kerrHorizons(spin);
      for (const r2 of [kerrPhotonOrbitRadii(spin).prograde, kerrDiskIsco(spin), 12]) {
        if (r2 <= outer) continue;
        expect(properRadialDistance(outer, r2, spin)).toBeCloseTo(properByQuadrature(outer, r2, spin), 10);
      }
    }
    // Round a hole at rest: √(r(r − 1)) + ln(√r + √(r − 1)) from the horizon.
    expect(properRadialDistance(1, 12)).toBeCloseTo(Math.sqrt(132) + Math.log(Math.sqrt(12) + Math.sqrt(11)), 12);
    expect(NUMBERS['proper-distance-12']()).toBe('13.4');
    expect([NUMBERS['kerr-proper-horizon-photon-0998'](), NUMBERS['kerr-proper-photon-isco-0998']()]).toEqual(['0.31', '0.81']);
    // Towards spin 1 the ISCO's r closes on the photon orbit's while the ruler between them lengthens.
    const gaps = [1e-4, 1e-8, 1e-12].map((e) => {
      const spin = 1 - e;
      const photon = kerrPhotonOrbitRadii(spin).prograde;
      const isco = kerrDiskIsco(spin);
      return { r: isco - photon, proper: properRadialDistance(photon, isco, spin) };
    });
    for (let i = 1; i < gaps.length; i++) {
      expect(gaps[i].r).toBeLessThan(gaps[i - 1].r / 5);
      expect(gaps[i].proper).toBeGreaterThan(gaps[i - 1].proper + 0.3);
    }
    expect(() => properRadialDistance(0.5, 2, 0)).toThrow(/r\+ = 1/);
  });
});
