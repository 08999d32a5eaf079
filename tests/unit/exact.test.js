// The exact reference (src/physics/exact.js) against the oracle's 40-digit
// tables, and against the independent strong- and weak-field limits.
import { describe, expect, it } from 'vitest';
import { B_CRIT, closestApproach, deflectionAtEpsilon, deflectionFromInfinity, exactRay } from '../../src/physics/index.js';
import { num, oracle } from './oracle.js';

const EXACT_REL = 1e-10; // the reference's bar; measured worst ≈ 2e-12
const EXACT_ABS = 1e-10;

describe('deflection from infinity (Darwin, Carlson R_F)', () => {
  it.each(oracle.deflection_from_infinity.map((row) => [row.b_over_bc_minus_1, row]))('b/bc − 1 = %s', (eps, row) => {
    const alpha = deflectionAtEpsilon(eps);
    expect(Math.abs(alpha - num(row.alpha)) / num(row.alpha)).toBeLessThan(EXACT_REL);
    expect(Math.abs(closestApproach(eps) - num(row.r_min)) / num(row.r_min)).toBeLessThan(EXACT_REL);
  });

  it('approaches Bozza’s strong-deflection limit −ln(b/bc − 1) − 0.40023 near bc', () => {
    const bbar = num(oracle.constants.strong_deflection_bbar);
    for (const eps of [1e-10, 1e-8, 1e-6]) expect(Math.abs(deflectionAtEpsilon(eps) - (-Math.log(eps) + bbar))).toBeLessThan(10 * eps ** 0.5);
  });

  it('approaches the weak-field series 4x + (15π/4)x² + (128/3)x³, x = M/b, far away', () => {
    for (const b of [200, 1000, 5000]) {
      const x = 0.5 / b;
      const series = 4 * x + ((15 * Math.PI) / 4) * x * x + (128 / 3) * x ** 3;
      expect(Math.abs(deflectionFromInfinity(b) - series)).toBeLessThan(200 * x ** 4);
    }
  });

  it('refuses b ≤ bc with a clear error', () => {
    expect(() => deflectionFromInfinity(B_CRIT)).toThrow(/b must exceed bc/);
  });
});

describe('finite rays from a camera at r0', () => {
  const rows = oracle.deflection_finite;
  it.each(rows.map((row) => [`r0=${row.r0} b/bc=${row.b_over_bc} ${row.direction}`, row]))('%s', (_, row) => {
    const ray = exactRay({ r0: row.r0, eps: num(row.b_over_bc) - 1, sr: row.sr });
    expect(ray.fate).toBe(row.fate);
    expect(Math.abs(ray.phiTotal - num(row.phi_total))).toBeLessThan(EXACT_ABS);
    if (row.turning_radius) expect(Math.abs(ray.turningRadius - num(row.turning_radius))).toBeLessThan(EXACT_ABS);
    if (row.r1_40) {
      expect(Math.abs(ray.phiAtRadius(40) - num(row.r1_40.delta_phi))).toBeLessThan(EXACT_ABS);
      expect(Math.abs(ray.velocityDirectionAt(40) - num(row.r1_40.velocity_direction))).toBeLessThan(EXACT_ABS);
    }
  });
});

describe('disk crossings by the exact orbit', () => {
  it.each(oracle.disk_crossings.map((row) => [row.label, row]))('%s', (_, row) => {
    const eps = num(row.b) / B_CRIT - 1;
    const ray = exactRay({ r0: num(row.r0), eps, sr: row.direction_sense === 'inward' ? -1 : 1 });
    expect(ray.fate).toBe(row.fate);
    for (const crossing of row.crossings) {
      const r = ray.radiusAtPhi(num(crossing.phi));
      expect(Math.abs(r - num(crossing.r)) / num(crossing.r)).toBeLessThan(1e-9);
    }
  });
});
