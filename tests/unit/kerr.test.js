// The Kerr closed forms (src/physics/kerr.js) against the exact Kerr oracle
// (tests/fixtures/kerr-oracle.json, 40-digit values along two independent
// routes): horizons, ISCOs, photon orbits, the critical curve; and the
// Schwarzschild limit at spin 0.

import { describe, expect, it } from 'vitest';
import oracle from '../fixtures/kerr-oracle.json';
import {
  criticalCurve, kerrDiskIsco, kerrHorizons, kerrIscoRadii, kerrPhotonOrbitRadii, keplerOmega, sphericalPhotonOrbit, visiblePhotonShell, zamo,
} from '../../src/physics/kerr.js';
import { B_CRIT, MASS, R_HORIZON, R_ISCO, R_PHOTON } from '../../src/physics/constants.js';

const deg = Math.PI / 180;
// Closed forms in double precision: a few ulps of the radii (measured ≤ 4e-16 relative).
const RADII = 1e-14;

describe('horizons, ISCOs and photon orbits', () => {
  it.each(oracle.spins.map((s) => [s.a_star, s]))('spin %s', (spin, s) => {
    const horizons = kerrHorizons(spin);
    expect(horizons.outer).toBeCloseTo(Number(s.strings.r_plus), 14);
    expect(Math.abs(horizons.inner - s.r_minus)).toBeLessThan(RADII);
    const isco = kerrIscoRadii(spin);
    expect(Math.abs(isco.prograde / Number(s.strings.r_isco_pro) - 1)).toBeLessThan(RADII);
    expect(Math.abs(isco.retrograde / Number(s.strings.r_isco_retro) - 1)).toBeLessThan(RADII);
    const photon = kerrPhotonOrbitRadii(spin);
    expect(Math.abs(photon.prograde / Number(s.strings.r_photon_pro) - 1)).toBeLessThan(RADII);
    expect(Math.abs(photon.retrograde / Number(s.strings.r_photon_retro) - 1)).toBeLessThan(RADII);
  });

  it('reduce to Schwarzschild at spin 0, and the disk’s ISCO runs from 4.5 to 0.5 rs across the spins', () => {
    expect(kerrHorizons(0).outer).toBe(R_HORIZON);
    expect(kerrIscoRadii(0).prograde).toBeCloseTo(R_ISCO, 14);
    expect(kerrPhotonOrbitRadii(0).retrograde).toBeCloseTo(R_PHOTON, 14);
    expect(kerrDiskIsco(0.999999)).toBeLessThan(0.52);
    expect(kerrDiskIsco(-0.999999)).toBeGreaterThan(4.49);
    // A hole turning against the disk: the disk's orbits are its retrograde ones.
    expect(kerrDiskIsco(-0.9)).toBe(kerrIscoRadii(0.9).retrograde);
    for (let i = 0; i < 22; i++) expect(kerrDiskIsco(-0.99 + 0.09 * (i + 1))).toBeLessThan(kerrDiskIsco(-0.99 + 0.09 * i));
  });

  it('reject spins outside (-1, 1)', () => {
    expect(() => kerrHorizons(1)).toThrow(/spin: must lie in \(-1, 1\), got 1/);
    expect(() => kerrIscoRadii(Number.NaN)).toThrow(/spin: expected a finite number/);
  });
});

describe('the ZAMO and circular orbits', () => {
  it('is the static observer at spin 0 and drags with the hole', () => {
    const r = 7;
    const z0 = zamo(r, Math.PI / 2, 0);
    expect(z0.omega).toBe(0);
    expect(z0.alpha).toBeCloseTo(Math.sqrt(1 - R_HORIZON / r), 15);
    expect(z0.varpi).toBeCloseTo(r, 14);
    const z = zamo(r, Math.PI / 2, 0.9);
    expect(z.omega).toBeGreaterThan(0);
    expect(zamo(r, Math.PI / 2, -0.9).omega).toBeCloseTo(-z.omega, 15);
    // Inside the ergosphere (r < 2M at the equator) there is no static observer, but the ZAMO exists.
    const inside = zamo(0.9, Math.PI / 2, 0.9);
    expect(inside.alpha).toBeGreaterThan(0);
    expect(() => zamo(0.7, Math.PI / 2, 0.9)).toThrow(/not outside the outer horizon/);
  });

  it('gives Kepler’s Ω at spin 0 and BPT’s with a spin', () => {
    expect(keplerOmega(6, 0)).toBeCloseTo(Math.sqrt(MASS / 216), 15);
    const a = 0.5 * MASS;
    expect(keplerOmega(4, 0.5)).toBeCloseTo(Math.sqrt(MASS) / (8 + a * Math.sqrt(MASS)), 15);
  });
});

describe('the shadow’s edge: Bardeen’s critical curve', () => {
  const cases = oracle.spins.flatMap((s) => s.critical_curves.map((c) => [s.a_star, c.theta_o_deg, c]));

  it.each(cases)('spin %s at %s°', (spin, thetaDeg, c) => {
    const thetaO = thetaDeg * deg;
    const range = visiblePhotonShell(spin, thetaO);
    expect(Math.abs(range[0] - c.r_p_range[0])).toBeLessThan(1e-12);
    expect(Math.abs(range[1] - c.r_p_range[1])).toBeLessThan(1e-12);
    const curve = criticalCurve(spin, thetaO, c.points);
    c.alpha_beta.forEach(([alpha, beta], k) => {
      const point = curve[k * c.stride];
      expect(Math.abs(point.r - c.r_p[k]), `r at ${k}`).toBeLessThan(1e-12);
      expect(Math.abs(point.alpha - alpha), `α at ${k}`).toBeLessThan(1e-11);
      // β itself, √β², loses half its digits at the curve's ends, where β² → 0: compare β².
      expect(Math.abs(point.beta ** 2 - beta ** 2), `β² at ${k}`).toBeLessThan(1e-12);
      if (Math.abs(beta) > 1e-6) expect(Math.sign(point.beta), `β's sign at ${k}`).toBe(Math.sign(beta));
      if (spin !== 0) {
        const { xi, eta } = sphericalPhotonOrbit(point.r, spin);
        expect(Math.abs(xi - c.xi_eta[k][0])).toBeLessThan(1e-11);
        expect(Math.abs(eta - c.xi_eta[k][1])).toBeLessThan(1e-10);
      }
    });
  });

  it('is the circle of radius bc at spin 0, and mirrors for a hole turning the other way', () => {
    for (const p of criticalCurve(0, 60 * deg, 16)) expect(Math.hypot(p.alpha, p.beta)).toBeCloseTo(B_CRIT, 14);
    const plus = criticalCurve(0.9, 85 * deg, 16);
    const minus = criticalCurve(-0.9, 85 * deg, 16);
    plus.forEach((p, i) => {
      expect(minus[i].alpha).toBeCloseTo(-p.alpha, 12);
      expect(minus[i].beta).toBeCloseTo(p.beta, 12);
    });
  });

  it('is D-shaped and shifted for a fast spin seen edge-on: flat on the side that turns towards the camera', () => {
    const curve = criticalCurve(0.998, 90 * deg, 256);
    const alphas = curve.map((p) => p.alpha);
    const left = Math.min(...alphas);
    const right = Math.max(...alphas);
    expect(right + left).toBeGreaterThan(0.5); // the centre moves right, by more than a quarter of rs
    // The left (prograde) end is nearly straight: its points within 0.1 of the edge span most of the height.
    const flat = curve.filter((p) => p.alpha < left + 0.1).map((p) => p.beta);
    expect(Math.max(...flat) - Math.min(...flat)).toBeGreaterThan(1.5);
  });
});
