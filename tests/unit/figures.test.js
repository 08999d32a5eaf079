// The figures' geometry, computed with the physics core, against exact facts.
import { describe, expect, it } from 'vitest';
import { B_CRIT } from '../../src/physics/constants.js';
import { FAN, PEAK, effectivePotential, photonPath, turningPoint } from '../../figures/impactParameterData.js';
import fs from 'node:fs';
import { B_OVER_BC, KERR_RATIOS, accuracyCurves } from '../../figures/accuracyData.js';
import { allFinite } from '../stability/scan.js';
import { shadowAlongFall } from '../../figures/shadowMotionData.js';
import { fallingShadowAtHorizon } from '../../src/physics/motion.js';

describe('the impact-parameter figure', () => {
  it('flips the fate exactly at bc', () => {
    for (const eps of [1e-3, 1e-5]) {
      expect(photonPath(B_CRIT * (1 - eps)).fate).toBe('falls in');
      expect(photonPath(B_CRIT * (1 + eps)).fate).toBe('escapes');
    }
  });

  it('wraps more the closer b comes to bc from above, about −ln(b/bc − 1)/2π turns', () => {
    const wraps = [1e-1, 1e-2, 1e-3, 1e-4].map((eps) => photonPath(B_CRIT * (1 + eps)).wraps);
    for (let i = 1; i < wraps.length; i++) expect(wraps[i]).toBeGreaterThan(wraps[i - 1]);
    // Bozza's limit: deflection ≈ −ln(ε) − 0.40, i.e. (deflection)/2π extra turns.
    expect(wraps[3]).toBeCloseTo((-Math.log(1e-4) - 0.40023) / (2 * Math.PI), 1);
  });

  it('turns where 1/b² meets V(r), and V peaks on the photon sphere', () => {
    for (const ratio of [1.01, 1.5, 3]) {
      const b = ratio * B_CRIT;
      expect(effectivePotential(turningPoint(b))).toBeCloseTo(1 / (b * b), 12);
    }
    expect(turningPoint(0.9 * B_CRIT)).toBeNull();
    expect(PEAK.V).toBeCloseTo(1 / (B_CRIT * B_CRIT), 14); // the peak is 1/bc²: why bc is critical
  });

  it('draws only finite paths', () => {
    for (const ratio of FAN) expect(allFinite(photonPath(ratio * B_CRIT).path)).toBe(true);
  });
});

describe('figure A: accuracy against steps', () => {
  it('its caption names the fans the curves are measured on (they differ)', () => {
    const html = fs.readFileSync(new URL('../../index.html', import.meta.url), 'utf8').replace(/\s+/g, ' ');
    expect(html).toContain(`impact parameters from ${B_OVER_BC[0]} to ${B_OVER_BC.at(-1)} times critical`);
    expect(html).toContain(`from ${KERR_RATIOS[0]} to ${KERR_RATIOS.at(-1)} times critical only`);
    expect(KERR_RATIOS[0]).toBeGreaterThan(B_OVER_BC[0]);
  });

  it('has RK4 in the plane beat Verlet at every step count it shares, and errors that fall with the step', () => {
    const { curves, presets } = accuracyCurves();
    for (const curve of Object.values(curves)) {
      for (let i = 1; i < curve.points.length; i++) {
        expect(curve.points[i].steps).toBeGreaterThan(curve.points[i - 1].steps);
        expect(curve.points[i].error).toBeLessThan(curve.points[i - 1].error);
      }
    }
    expect(presets.default.error * 100).toBeLessThan(presets.seed.error);
    expect(presets.default.steps).toBeLessThan(presets.seed.steps);
  });
});

describe('figures 5 and 6: Doppler and aberration', async () => {
  const { wavefronts, aberrate } = await import('../../src/physics/doppler.js');

  it('places each wavefront where the source was when it sent it', () => {
    const fronts = wavefronts(0.5, 5, 2);
    fronts.forEach((f, i) => {
      expect(f.t).toBe(-2 * (i + 1));
      expect(f.cx).toBeCloseTo(0.5 * f.t, 14); // the source's position then
      expect(f.r).toBeCloseTo(-f.t, 14); // light has travelled c·|t| since
    });
    // Ahead of the source the fronts are (1 − v) apart, behind it (1 + v): the Doppler ratio 3 at v = c/2.
    const ahead = fronts[1].cx + fronts[1].r - (fronts[0].cx + fronts[0].r);
    const behind = fronts[0].cx - fronts[0].r - (fronts[1].cx - fronts[1].r);
    expect(behind / ahead).toBeCloseTo(3, 12);
  });

  it('aberrates as the Lorentz transformation of the photon’s momentum does', () => {
    const beta = 0.5;
    const gamma = 1 / Math.sqrt(1 - beta * beta);
    for (let i = 0; i < 12; i++) {
      const t = -Math.PI + (2 * Math.PI * (i + 0.5)) / 12;
      // (E, px, py) = (1, cos t, sin t) boosted along x.
      const E = gamma * (1 + beta * Math.cos(t));
      const px = gamma * (Math.cos(t) + beta);
      const py = Math.sin(t);
      const { theta, doppler } = aberrate(t, beta);
      expect(theta).toBeCloseTo(Math.atan2(py, px), 12);
      expect(doppler).toBeCloseTo(E, 12);
    }
    expect(aberrate(0, 0.5).doppler / aberrate(Math.PI, 0.5).doppler).toBeCloseTo(3, 12);
    expect(() => aberrate(0, 1)).toThrow(/β must lie in/);
  });
});

describe('figures 1, 2, 4 and 7', async () => {
  const { flatAndCurved, IMPACT } = await import('../../figures/flatCurvedData.js');
  const { meridian } = await import('../../figures/sphereGeodesics.js');
  const { sideViewRays } = await import('../../figures/sideViewData.js');
  const { diskMap } = await import('../../figures/diskMapData.js');
  const { exactRay } = await import('../../src/physics/exact.js');
  const { traceRay } = await import('../../src/physics/integrator.js');

  it('the flat-and-curved figure bends its ray as the exact orbit does', () => {
    const { curved } = flatAndCurved();
    expect(allFinite(curved)).toBe(true);
    const r0 = Math.hypot(60, IMPACT);
    const t = traceRay([-60, 0, IMPACT], [1, 0, 0], { quality: 'reference', disk: null });
    const exact = exactRay({ r0, b: t.b, sr: -1 });
    // φ runs from the start's direction towards the motion, clockwise in this (x, z) picture.
    const expected = Math.atan2(IMPACT, -60) - exact.phiTotal;
    const angle = Math.atan2(t.skyDirection[2], t.skyDirection[0]);
    expect(Math.abs(Math.atan2(Math.sin(angle - expected), Math.cos(angle - expected)))).toBeLessThan(1e-8);
  });

  it('the globe figure’s walkers start apart and meet at the pole', () => {
    const a = meridian(-0.22);
    const b = meridian(0.22);
    expect(Math.hypot(a[0][0] - b[0][0], a[0][1] - b[0][1])).toBeGreaterThan(40);
    expect(a.at(-1)[0]).toBeCloseTo(b.at(-1)[0], 9);
    expect(a.at(-1)[1]).toBeCloseTo(b.at(-1)[1], 9);
  });

  it('the side view sorts its rays as traceRay does: far-side rays come over the top or from under', () => {
    const rays = sideViewRays(1.2);
    const far = rays.filter((r) => r.kind === 'far');
    expect(far.some((r) => r.from === 'above')).toBe(true);
    expect(far.some((r) => r.from === 'below')).toBe(true);
    for (const r of far) expect(r.landing[0]).toBeLessThan(0);
    for (const r of rays.filter((x) => x.kind === 'near')) expect(r.landing[0]).toBeGreaterThan(0);
    expect(allFinite(rays.map((r) => r.path))).toBe(true);
  });

  it('the disk map brightens and blues the approaching side, within the oracle’s bounds at the ISCO', () => {
    const patches = diskMap(85);
    const left = patches.filter((p) => p.x < -2.5 && Math.abs(p.z) < 1.5);
    const right = patches.filter((p) => p.x > 2.5 && Math.abs(p.z) < 1.5);
    const mean = (list, f) => list.reduce((s, p) => s + f(p), 0) / list.length;
    expect(mean(left, (p) => p.g)).toBeGreaterThan(mean(right, (p) => p.g));
    expect(mean(left, (p) => p.rgb[2] / Math.max(1, p.rgb[0]))).toBeGreaterThan(mean(right, (p) => p.rgb[2] / Math.max(1, p.rgb[0])));
    for (const p of patches) {
      expect(p.g).toBeGreaterThan(Math.SQRT2 / 3 - 1e-9); // |λ| ≤ b_max: √2/3 ≤ g ≤ √2 at r = 3, looser further out
      expect(p.rgb.every((c) => c >= 0 && c <= 255)).toBe(true);
    }
  });
});

describe('the shadow along the fall (Figure 17, below)', () => {
  it('grows all the way down for both cameras, the falling one towards its finite limit, the hovering one towards the whole sky', () => {
    const { hovering, falling, horizon } = shadowAlongFall();
    expect(horizon).toBeCloseTo((fallingShadowAtHorizon() * 180) / Math.PI, 12);
    expect(horizon).toBeCloseTo((2 * Math.atan(1 / B_CRIT) * 180) / Math.PI, 12);
    for (let i = 1; i < falling.length; i++) {
      expect(falling[i].r).toBeGreaterThan(falling[i - 1].r);
      expect(falling[i].degrees).toBeLessThan(falling[i - 1].degrees); // further out, smaller
      expect(hovering[i].degrees).toBeLessThan(hovering[i - 1].degrees);
      expect(falling[i].degrees).toBeLessThan(hovering[i].degrees);
    }
    // Just above the horizon (r = 1.001): the falling camera within half a degree of its limit, never past it.
    expect(falling[0].degrees).toBeLessThan(horizon);
    expect(horizon - falling[0].degrees).toBeLessThan(0.5);
    expect(hovering[0].degrees).toBeGreaterThan(170);
  });
});
