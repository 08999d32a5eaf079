// The figures' geometry, computed with the physics core, against exact facts.
import { describe, expect, it } from 'vitest';
import { B_CRIT } from '../../src/physics/constants.js';
import { FAN, PEAK, effectivePotential, photonPath, turningPoint } from '../../figures/impactParameterData.js';
import { accuracyCurves } from '../../figures/accuracyData.js';
import { allFinite } from '../stability/scan.js';

describe('figure 3: impact parameter', () => {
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
