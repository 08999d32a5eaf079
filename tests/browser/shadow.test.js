// shadowAngularRadius(r0) against the shadow measured in rendered fate images.
// The camera looks at the hole (inside the photon sphere, where the shadow
// covers more than a hemisphere, it looks straight away and measures the
// escape cone instead); the edge is found along the image's central row.

import { describe, expect, it } from 'vitest';
import { shadowAngularRadius } from '../../src/physics/shadow.js';
import { aberrateToStatic, motionVelocity, movingShadowRadius } from '../../src/physics/motion.js';
import { R_PHOTON } from '../../src/physics/constants.js';
import { usePage } from './harness.js';
import { measureShadowEdge } from './shadowEdge.js';

const SIZE = 241; // odd, so the centre pixel looks exactly along the axis
/**
 * The 'high' preset draws the shadow ~0.1% too small (its effective bc),
 * 'seed' ~0.6%: the measured edge must lie within that of the exact value,
 * plus one pixel.
 */
const EDGE_SLACK = { high: 0.002, seed: 0.008 };

describe('shadow size', () => {
  const context = usePage();

  const cases = [
    [1.2, 'static', 'high'], [2, 'static', 'high'], [6, 'static', 'high'], [20, 'static', 'high'], [100, 'static', 'high'],
    [6, 'coordinate', 'seed'], [20, 'coordinate', 'seed'],
  ];
  it.each(cases)('r0 = %s, %s camera, %s preset', async (r0, model, quality) => {
    const expected = shadowAngularRadius(r0, model);
    // Look at the hole, or inside the photon sphere straight away from it, so the edge is in view.
    const look = r0 >= R_PHOTON ? 0 : Math.PI;
    const offset = Math.abs(expected - look);
    const fov = Math.min(170, (2.6 * offset * 180) / Math.PI);
    const { edges, pixel } = await measureShadowEdge(context.page, { r0, look, fov, model, quality, size: SIZE });
    expect(context.errors).toEqual([]);
    // The middle row crosses the edge twice, symmetric about the view's centre.
    expect(edges).toHaveLength(2);
    const edge = edges[1];
    const slack = EDGE_SLACK[quality] * offset + pixel;
    const distance = (a) => Math.abs(a - look);
    expect(offset).toBeGreaterThan(Math.min(distance(edge.inside), distance(edge.outside)) - slack);
    expect(offset).toBeLessThan(Math.max(distance(edge.inside), distance(edge.outside)) + slack);
  });
});

describe('shadow seen by a moving camera', () => {
  const context = usePage();

  // Falling straight in at √(1/r0): the static shadow ψ_s carried through cos ψ = (cos ψ_s + β)/(1 + β cos ψ_s).
  it.each([20, 3, 1.2, 1.05])('falling at r0 = %s: within a pixel of the aberration formula', async (r0) => {
    const expected = movingShadowRadius(shadowAngularRadius(r0), Math.sqrt(1 / r0));
    const look = expected < Math.PI / 2 ? 0 : Math.PI;
    const offset = Math.abs(expected - look);
    const fov = Math.min(170, (2.6 * offset * 180) / Math.PI);
    const { edges, pixel } = await measureShadowEdge(context.page, { r0, look, fov, model: 'static', motion: 'fall', size: SIZE });
    expect(context.errors).toEqual([]);
    expect(edges).toHaveLength(2);
    const slack = EDGE_SLACK.high * offset + pixel;
    for (const edge of edges) {
      const d = [edge.inside, edge.outside].map((a) => Math.abs(a - look));
      expect(offset).toBeGreaterThan(Math.min(...d) - slack);
      expect(offset).toBeLessThan(Math.max(...d) + slack);
    }
  });

  // On an orbit the camera moves across the line of sight (along +x here): the shadow shifts and
  // is no longer symmetric. Its two edges on the middle row are the static edges at ±ψ_s, aberrated.
  it.each([6, 20])('orbiting at r0 = %s: both edges within a pixel of the aberrated static edges', async (r0) => {
    const psi = shadowAngularRadius(r0);
    const beta = motionVelocity('orbit', [0, 0, r0]);
    const expected = [-1, 1].map((side) => {
      const n = aberrateToStatic([side * Math.sin(psi), 0, -Math.cos(psi)], beta.map((c) => -c)); // static → moving frame
      return Math.atan2(n[0], -n[2]);
    }).sort((a, b) => a - b);
    expect(expected[0] + expected[1]).toBeGreaterThan(0.005); // visibly off-centre, towards the motion
    const fov = (2.6 * Math.max(...expected.map(Math.abs)) * 180) / Math.PI;
    const { edges, pixel } = await measureShadowEdge(context.page, { r0, look: 0, fov, model: 'static', motion: 'orbit', size: SIZE });
    expect(context.errors).toEqual([]);
    expect(edges).toHaveLength(2);
    edges.forEach((edge, k) => {
      const slack = EDGE_SLACK.high * Math.abs(expected[k]) + pixel;
      expect(expected[k]).toBeGreaterThan(Math.min(edge.inside, edge.outside) - slack);
      expect(expected[k]).toBeLessThan(Math.max(edge.inside, edge.outside) + slack);
    });
  });
});
