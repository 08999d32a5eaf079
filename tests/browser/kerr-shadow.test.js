// The spinning hole's shadow in rendered fate images against its exact edge:
// the oracle's critical photons (ξ, η) of Bardeen's curve (tests/fixtures/
// kerr-oracle.json), mapped into the ZAMO camera's pixels at r0 by the
// inverse of the camera's map (n_φ = −ξ/(ϖE), n_θ = ∓√Θ(θ0)/(√Σ E),
// n_r = −√R(r0)/(√(ΣΔ)E); the oracle's README). Along rays from the exact
// curve's centre, the rendered edge (the first escaped pixel) must lie within
// one pixel of it. For a spin of 0.998 the edge is D-shaped and shifted
// sideways; the test says so before it compares. Measured: the worst
// point 0.46–0.55 px off; rendered at 0.9 × the spin, 6–13 px (1 px at 17°).

import { describe, expect, it } from 'vitest';
import oracle from '../fixtures/kerr-oracle.json';
import { cameraBasis } from '../../src/physics/camera.js';
import { fromTetrad, kerrMetricFunctions, renderPoint, zamo, zamoAxes } from '../../src/physics/kerr.js';
import { kerrPotentials } from '../../src/physics/kerrRay.js';
import { renderInPage, usePage } from './harness.js';

const SIZE = 241;
const R0 = 500;
const FOV = 0.8; // degrees: the shadow, ~5.2/500 rad across at spin 0, spans ~170 pixels

const dot = (p, q) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];

/** The exact edge in pixels (x right, y down), for spin (negative: the mirrored curve) and inclination in degrees. */
function exactEdge(spin, degrees) {
  const curve = oracle.spins.find((s) => s.a_star === Math.abs(spin)).critical_curves.find((c) => c.theta_o_deg === degrees);
  const theta0 = (degrees * Math.PI) / 180;
  const position = renderPoint(R0, theta0, 0, spin);
  const basis = cameraBasis({ position, target: [0, 0, 0], up: [0, 1, 0] });
  const axes = zamoAxes(theta0, 0);
  const { omega, varpi, alpha } = zamo(R0, theta0, spin);
  const { sigma, delta } = kerrMetricFunctions(R0, theta0, spin);
  const tanHalf = Math.tan((FOV * Math.PI) / 360);
  const points = curve.xi_eta.map(([xiAbs, eta], i) => {
    const xi = Math.sign(spin) * xiAbs;
    const E = (1 - omega * xi) / alpha;
    const { R, Theta } = kerrPotentials(R0, theta0, spin, xi, eta);
    const up = curve.alpha_beta[i][1] >= 0 ? 1 : -1;
    const n = [-Math.sqrt(Math.max(0, R)) / (Math.sqrt(sigma * delta) * E), (-up * Math.sqrt(Math.max(0, Theta))) / (Math.sqrt(sigma) * E), -xi / (varpi * E)];
    const local = fromTetrad(axes, n);
    const sx = dot(local, basis.right) / dot(local, basis.forward);
    const sy = dot(local, basis.up) / dot(local, basis.forward);
    return [(SIZE / 2) * (1 + sx / tanHalf), (SIZE / 2) * (1 - sy / tanHalf)];
  });
  return { position, points };
}

describe('the spinning hole’s shadow, rendered, against Bardeen’s critical curve', () => {
  const context = usePage();

  it.each([
    [0.998, 85, 'high'],
    [0.998, 60, 'default'],
    [0.9, 90, 'high'],
    [-0.998, 85, 'high'],
    [0.5, 17, 'default'],
  ])('spin %s, inclination %s°, %s: the edge within one pixel', async (spin, degrees, quality) => {
    const { position, points } = exactEdge(spin, degrees);
    const image = await renderInPage(context.page, SIZE, SIZE, {
      spin, quality, output: 'fate', effects: { disk: false }, camera: { position, target: [0, 0, 0], up: [0, 1, 0], fov: FOV },
    });
    expect(context.errors).toEqual([]);
    const escaped = (x, y) => {
      const [i, j] = [Math.floor(x), Math.floor(y)];
      if (i < 0 || j < 0 || i >= SIZE || j >= SIZE) return true;
      return image.data[(j * SIZE + i) * 4 + 2] === 255;
    };
    const centre = [0, 1].map((k) => points.reduce((s, p) => s + p[k], 0) / points.length);
    const width = Math.max(...points.map((p) => p[0])) - Math.min(...points.map((p) => p[0]));
    if (Math.abs(spin) > 0.9 && degrees > 80) {
      // Shifted sideways (towards the side that turns away from us) and flattened on the other: not a centred circle.
      expect(Math.sign(centre[0] - SIZE / 2)).toBe(Math.sign(spin));
      expect(Math.abs(centre[0] - SIZE / 2)).toBeGreaterThan(0.05 * width);
      const flat = points.filter((p) => Math.abs(p[1] - centre[1]) < 0.2 * width);
      const left = flat.filter((p) => p[0] < centre[0]).map((p) => centre[0] - p[0]);
      const right = flat.filter((p) => p[0] > centre[0]).map((p) => p[0] - centre[0]);
      expect(Math.abs(Math.max(...left) - Math.max(...right))).toBeGreaterThan(0.02 * width);
    }
    let worst = 0;
    for (const p of points) {
      const direction = [p[0] - centre[0], p[1] - centre[1]];
      const exact = Math.hypot(...direction);
      const unit = direction.map((c) => c / exact);
      let r = 0;
      while (!escaped(centre[0] + unit[0] * r, centre[1] + unit[1] * r) && r < SIZE) r += 0.05;
      worst = Math.max(worst, Math.abs(r - exact));
    }
    expect(worst).toBeLessThanOrEqual(1);
  });
});
