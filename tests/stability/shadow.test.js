// The shadow's angular size at every hard camera radius, measured in rendered
// fate images (float32 on SwiftShader) against shadowAngularRadius. Close in,
// the edge lies near or beyond 90° from the hole, so the camera looks along
// the edge; far out, the hole is tiny and float32 loses digits in |p|² and
// p × v, which is what the far-camera fixes guard against.

import { describe, expect, it } from 'vitest';
import { shadowAngularRadius } from '../../src/physics/shadow.js';
import { usePage } from '../browser/harness.js';
import { measureShadowEdge } from '../browser/shadowEdge.js';

/** Relative slack on the edge for the 'high' preset (its effective bc is ~0.1% small), plus a pixel. */
const EDGE_SLACK = 0.002;

describe('shadow size at the hard radii', () => {
  const context = usePage();
  const close = [1.01, 1.2, 1.49, 1.5, 2.5];
  const far = [1e3, 1e4, 1e5, 3e5];

  it.each(close)('r0 = %s: the edge, looked at side-on', async (r0) => {
    const expected = shadowAngularRadius(r0);
    const { edges, pixel } = await measureShadowEdge(context.page, { r0, look: expected, fov: 20, model: 'static' });
    expect(context.errors).toEqual([]);
    expect(edges).toHaveLength(1);
    const slack = EDGE_SLACK * expected + pixel;
    expect(expected).toBeGreaterThan(edges[0].inside - slack);
    expect(expected).toBeLessThan(edges[0].outside + slack);
  });

  // Off the coordinate axes, so that |p|², p·v and p × v round in float32 as they would for any camera.
  const axis = [0.6, 0.48, 0.64];
  it.each(far)('r0 = %s: the whole tiny shadow, centred', async (r0) => {
    const expected = shadowAngularRadius(r0);
    const fov = (2.6 * expected * 180) / Math.PI;
    const { edges, pixel } = await measureShadowEdge(context.page, { r0, look: 0, fov, model: 'static', axis });
    expect(context.errors).toEqual([]);
    expect(edges).toHaveLength(2);
    const slack = EDGE_SLACK * expected + pixel;
    for (const edge of edges) {
      const [a, b] = [Math.abs(edge.inside), Math.abs(edge.outside)].sort((x, y) => x - y);
      expect(expected).toBeGreaterThan(a - slack);
      expect(expected).toBeLessThan(b + slack);
    }
  });
});
