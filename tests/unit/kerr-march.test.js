// The renderer's Kerr march (src/physics/kerrMarch.js, the JS twin of
// shaders/kerr.glsl) against the exact Kerr oracle's 200 rays from ZAMO
// cameras (five spins, r0 = 20 and 50, θ0 = 60° and 85°), preset by preset:
// every fate, the sky direction of every escaped ray and the first disk
// crossing's radius and g. Errors near the shadow's edge grow as 1/δ (δ the
// ray's angle from it), so they are compared as error × δ over all rays, and
// as they are over the rays farther than 0.01 rad. Bounds: the worst
// measured, ×2.5 (the README's Kerr accuracy table).
// Also: the BL ↔ renderer mapping, g's two parts, spin 0 against the
// Schwarzschild plane march, the mirror symmetry of a negative spin.

import { describe, expect, it } from 'vitest';
import oracle from '../fixtures/kerr-oracle.json';
import { boyerLindquist, fromTetrad, renderPoint, skyDirection } from '../../src/physics/kerr.js';
import { kerrCamera, kerrDiskRedshift, kerrPhoton, marchKerr, turnAboutAxis } from '../../src/physics/kerrMarch.js';
import { kerrDiskShift } from '../../src/physics/kerrRay.js';
import { marchPlane } from '../../src/physics/plane.js';
import { QUALITY_PRESETS } from '../../src/physics/presets.js';
import { orbitPosition } from '../../src/physics/orbit.js';
import { ESCAPE_RADIUS } from '../../src/physics/constants.js';
import { angleBetween } from '../../src/physics/vec3.js';

const rays = oracle.spins.flatMap((s) => s.rays.map((ray) => ({ ...ray, spin: s.a_star })));
const angle = angleBetween;
const FATES = { escaped: 'escape', horizon: 'capture', undecided: 'undecided' };

const localOf = (camera, n) => fromTetrad(camera.axes, n);

function march(ray, rule) {
  const camera = kerrCamera(ray.spin, renderPoint(ray.r0, ray.theta0, 0, ray.spin));
  return { ...marchKerr(camera, localOf(camera, ray.n_zamo), rule), camera };
}

/** Measured worst (×δ over all rays; and over rays with δ ≥ 0.01) of sky angle, relative crossing radius, g. */
const BOUNDS = {
  draft: { dirWeighted: 1e-4, rWeighted: 1.2e-3, gWeighted: 4.5e-6, dir: 3.3e-4, r: 2.5e-3, g: 5e-5 }, // measured 4.1e-5, 4.5e-4, 1.8e-6; 1.3e-4, 1e-3, 2e-5
  default: { dirWeighted: 6.5e-6, rWeighted: 7e-5, gWeighted: 2.8e-7, dir: 2e-5, r: 1.7e-4, g: 3.3e-6 }, // 2.6e-6, 2.8e-5, 1.1e-7; 8.1e-6, 6.6e-5, 1.3e-6
  high: { dirWeighted: 5.3e-7, rWeighted: 5.8e-6, gWeighted: 2.2e-8, dir: 1.6e-6, r: 1.4e-5, g: 2.8e-7 }, // 2.1e-7, 2.3e-6, 8.9e-9; 6.5e-7, 5.4e-6, 1.1e-7
  reference: { dirWeighted: 5.3e-8, rWeighted: 1.4e-9, gWeighted: 5.3e-12, dir: 5.3e-8, r: 3.3e-9, g: 6.5e-11 }, // 2.1e-8, 5.5e-10, 2.1e-12; 2.1e-8, 1.3e-9, 2.6e-11
};

describe('the Kerr march against the exact rays', () => {
  it('starts from the photon the ZAMO camera sees (ξ, η, E_cam to rounding)', () => {
    for (const ray of rays) {
      const camera = kerrCamera(ray.spin, renderPoint(ray.r0, ray.theta0, 0, ray.spin));
      const photon = kerrPhoton(camera, localOf(camera, ray.n_zamo));
      expect(Math.abs(photon.xi - ray.xi) / (1 + Math.abs(ray.xi)), ray.id).toBeLessThan(1e-14);
      expect(Math.abs(photon.eta - ray.eta) / (1 + Math.abs(ray.eta)), ray.id).toBeLessThan(1e-13);
      expect(Math.abs(photon.Ecam - ray.E_cam), ray.id).toBeLessThan(1e-14);
    }
  });

  it.each(Object.keys(BOUNDS))('%s: every fate, and the sky, crossings and g within the preset’s bounds', (preset) => {
    const rule = QUALITY_PRESETS[preset];
    const worst = { dirWeighted: 0, rWeighted: 0, gWeighted: 0, dir: 0, r: 0, g: 0 };
    let escaped = 0;
    for (const ray of rays) {
      const m = march(ray, rule);
      // All 200, near the edge too (δ down to 1e-6): measured, no preset misses one.
      expect(FATES[m.fate], ray.id).toBe(ray.fate);
      const delta = ray.delta_rad === null ? 1 : Math.abs(ray.delta_rad);
      const far = delta >= 1e-2;
      const note = (key, error) => {
        worst[`${key}Weighted`] = Math.max(worst[`${key}Weighted`], error * delta);
        if (far) worst[key] = Math.max(worst[key], error);
      };
      if (ray.fate === 'escape') {
        escaped++;
        note('dir', angle(m.direction, skyDirection(ray.theta_inf, ray.phi_inf)));
      }
      // The first crossing where a disk can be: r ≤ ESCAPE_RADIUS, and outside the capture radius,
      // where the march ends a falling ray (inside every disk's inner edge).
      const where = (c) => c.r <= ESCAPE_RADIUS && c.r > 1 / m.camera.uCapture;
      const exact = ray.crossings.find(where);
      const found = m.crossings.find(where);
      if (exact) {
        expect(found, ray.id).toBeDefined();
        note('r', Math.abs(found.r / exact.r - 1));
        if (exact.g !== null) note('g', Math.abs(kerrDiskRedshift(found.r, ray.spin, m.xi, m.Ecam) - exact.g));
      }
    }
    expect(escaped).toBeGreaterThan(100);
    for (const [key, bound] of Object.entries(BOUNDS[preset])) expect(worst[key], key).toBeLessThan(bound);
    if (preset === 'reference') expect(worst.g).toBeLessThan(1e-6); // the reference preset's bound on g
  });
});

describe('the Kerr march’s parts', () => {
  it('maps renderer points to Boyer–Lindquist coordinates and back', () => {
    for (const spin of [0, 0.5, -0.9, 0.998]) {
      for (const [r, theta, phi] of [[20, 1.2, 0.3], [0.9, Math.PI / 2, -2], [5, 0.01, 1], [50, 3.1, 3]]) {
        const back = boyerLindquist(renderPoint(r, theta, phi, spin), spin);
        expect(Math.abs(back.r - r) / r).toBeLessThan(1e-14);
        expect(Math.abs(back.theta - theta)).toBeLessThan(1e-12);
        expect(Math.abs(back.phi - phi)).toBeLessThan(1e-12);
      }
    }
  });

  it('g: its gravitational and Doppler parts multiply to the closed form E_cam/(u^t(1 − Ωξ))', () => {
    for (const spin of [0.5, 0.998, -0.9]) {
      for (const [r, xi] of [[2, 1.3], [6, -4], [11, 0]]) {
        const whole = kerrDiskRedshift(r, spin, xi, 1.02);
        const parts = kerrDiskRedshift(r, spin, xi, 1.02, { doppler: false }) * kerrDiskRedshift(r, spin, xi, 1.02, { gravitational: false });
        expect(Math.abs(parts / whole - 1)).toBeLessThan(1e-14);
        if (spin > 0) expect(Math.abs(whole / kerrDiskShift(r, spin, xi, 1.02) - 1)).toBeLessThan(1e-13);
      }
    }
  });

  it('at spin 0 is the Schwarzschild plane march: same fates, the same sky and crossings (both at \'reference\', ~1e-8)', () => {
    const rule = QUALITY_PRESETS.reference;
    const position = orbitPosition(20, 80, 30);
    const camera = kerrCamera(0, position);
    let compared = 0;
    for (let i = 0; i < 150; i++) {
      const a = (i * 2.399963) % (2 * Math.PI);
      const spread = 0.35 * Math.sqrt((i + 0.5) / 150);
      const forward = position.map((x) => -x / 20);
      const side = [Math.cos(a) * spread, Math.sin(a) * spread, 0];
      const local = forward.map((x, k) => x + side[k]);
      const n = Math.hypot(...local);
      const d = local.map((x) => x / n);
      const kerr = marchKerr(camera, d, rule);
      // The static camera's local direction, shrunk radially into the coordinate one the plane march takes.
      const rhat = position.map((x) => x / 20);
      const dr = d.reduce((s, x, k) => s + x * rhat[k], 0);
      const coordinate = d.map((x, k) => x + rhat[k] * dr * (Math.sqrt(1 - 1 / 20) - 1));
      const plane = marchPlane(position, coordinate, rule, { maxSteps: rule.maxSteps });
      expect(FATES[kerr.fate]).toBe({ escaped: 'escape', horizon: 'capture', undecided: 'undecided' }[plane.fate]);
      if (kerr.fate === 'escaped') {
        expect(angle(kerr.direction, plane.skyDirection)).toBeLessThan(1e-7);
        compared++;
      }
      const first = plane.diskCrossings.find((c) => c.r > 1.5);
      if (first) expect(Math.abs(kerr.crossings[0].r / first.r - 1)).toBeLessThan(1e-7);
    }
    expect(compared).toBeGreaterThan(80);
  });

  it('a hole turning the other way mirrors every ray (z → −z)', () => {
    const mirror = ([x, y, z]) => [x, y, -z];
    const rule = QUALITY_PRESETS.high;
    const position = orbitPosition(12, 70, 20);
    for (let i = 0; i < 60; i++) {
      const d = [-0.8 + 0.01 * i, 0.3 - 0.01 * i, -0.5 + 0.017 * i];
      const n = Math.hypot(...d);
      const local = d.map((x) => x / n);
      const plus = marchKerr(kerrCamera(0.9, position), local, rule);
      const minus = marchKerr(kerrCamera(-0.9, mirror(position)), mirror(local), rule);
      expect(minus.fate).toBe(plus.fate);
      expect(minus.steps).toBe(plus.steps);
      if (plus.fate === 'escaped') expect(angle(minus.direction, mirror(plus.direction))).toBeLessThan(1e-12);
      expect(minus.crossings.map((c) => c.r)).toEqual(plus.crossings.map((c) => c.r).map((r) => expect.closeTo(r, 10)));
    }
  });

  it('turns φ the oracle’s way (x̂ towards −ẑ) and ends on a unit direction', () => {
    const camera = kerrCamera(0.998, orbitPosition(15, 75, 10));
    const local = [-0.95, 0.2, 0.24].map((x) => x / Math.hypot(-0.95, 0.2, 0.24));
    const m = marchKerr(camera, local, QUALITY_PRESETS.high);
    expect(m.fate).toBe('escaped');
    expect(Math.abs(Math.hypot(...m.direction) - 1)).toBeLessThan(1e-12);
    expect(turnAboutAxis([1, 0, 0], Math.PI / 2).map((x) => Math.round(x * 1e12) / 1e12)).toEqual([0, 0, -1]); // +φ: x̂ towards −ẑ
  });
});
