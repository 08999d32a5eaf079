// The double-precision Kerr ray (src/physics/kerrRay.js) against the exact
// Kerr oracle's 200 rays from ZAMO cameras (r0 = 20, 50; θ0 = 60°, 85°; five
// spins): constants, fate, crossings, redshift and direction at infinity. A
// ray δ from the shadow's edge winds about ln(1/δ)/π more half-orbits, so its
// errors grow as 1/δ: they are compared as error × δ (δ = 1 for rays the
// oracle gives no δ). Bounds: the worst measured at tolerance 1e-12, ×3.

import { describe, expect, it } from 'vitest';
import oracle from '../fixtures/kerr-oracle.json';
import { kerrDiskShift, kerrPotentials, traceKerrRay, zamoPhoton } from '../../src/physics/kerrRay.js';

const rays = oracle.spins.flatMap((s) => s.rays.map((ray) => ({ ...ray, spin: s.a_star })));
const traced = new Map(rays.map((ray) => [ray.id, traceKerrRay(ray.spin, ray.r0, ray.theta0, ray.n_zamo)]));
const weight = (ray) => (ray.delta_rad === null ? 1 : Math.abs(ray.delta_rad));
const nearEdge = (ray) => ray.delta_rad !== null && Math.abs(ray.delta_rad) < 1e-3;

describe('a ray near a spinning hole, traced in double precision', () => {
  it('has the photon’s constants of the ZAMO camera’s direction to the last bits', () => {
    for (const ray of rays) {
      const t = traced.get(ray.id);
      expect(Math.abs(t.xi - ray.xi) / (1 + Math.abs(ray.xi)), ray.id).toBeLessThan(2e-15); // measured 4.7e-16
      expect(Math.abs(t.eta - ray.eta) / (1 + Math.abs(ray.eta)), ray.id).toBeLessThan(3e-15); // measured 8.3e-16
      expect(Math.abs(t.Ecam - ray.E_cam), ray.id).toBeLessThan(1e-15);
    }
  });

  it('starts on the photon’s first integrals: (dr/dλ)² = R(r0) and (dθ/dλ)² = Θ(θ0)', () => {
    for (const ray of rays) {
      const p = zamoPhoton(ray.spin, ray.r0, ray.theta0, ray.n_zamo);
      const { R, Theta } = kerrPotentials(ray.r0, ray.theta0, ray.spin, p.xi, p.eta);
      // Against the size of the terms R and Θ are differences of (r⁴, and η + ξ² cot²θ).
      expect(Math.abs(p.vr ** 2 - R) / ray.r0 ** 4, ray.id).toBeLessThan(1e-14);
      expect(Math.abs(p.vtheta ** 2 - Theta) / (1 + Math.abs(p.eta) + p.xi ** 2 / Math.tan(ray.theta0) ** 2), ray.id).toBeLessThan(1e-14);
    }
  });

  it('meets every ray’s fate, near the shadow’s edge too (δ down to 1e-6)', () => {
    for (const ray of rays) expect(traced.get(ray.id).fate, ray.id).toBe(ray.fate);
  });

  it('crosses the disk plane as often and where the exact ray does', () => {
    for (const ray of rays) {
      const t = traced.get(ray.id);
      if (!nearEdge(ray)) expect(t.crossings.length, ray.id).toBe(ray.crossings.length);
      if (ray.crossings.length === 0) continue;
      expect(Math.abs(t.crossings[0].r / ray.crossings[0].r - 1) * weight(ray), ray.id).toBeLessThan(1.5e-8); // measured 4.2e-9
    }
  });

  it('gives g = ν_camera/ν_gas on the disk: the formula exact, the traced crossings within their error', () => {
    for (const ray of rays) {
      ray.crossings.forEach((c, i) => {
        if (c.g === null) return;
        expect(Math.abs(kerrDiskShift(c.r, ray.spin, ray.xi, ray.E_cam) - c.g), `${ray.id} #${i}`).toBeLessThan(1e-13);
        if (i === 0) expect(Math.abs(traced.get(ray.id).crossings[0].g - c.g) * weight(ray), ray.id).toBeLessThan(1.5e-9); // measured 3.6e-10
      });
    }
  });

  it('arrives from the exact direction at infinity', () => {
    const bound = { sky: 6e-9, lensed_far: 1.5e-8, lensed_near: 3e-7 }; // measured 1.9e-9, 4.1e-9, 9.4e-8
    for (const ray of rays) {
      if (ray.fate !== 'escape' || !(ray.kind in bound)) continue;
      const t = traced.get(ray.id);
      const error = Math.hypot(t.thetaInf - ray.theta_inf, Math.sin(ray.theta_inf) * (t.phiInf - ray.phi_inf));
      expect(error * weight(ray), ray.id).toBeLessThan(bound[ray.kind]);
    }
  });
});
