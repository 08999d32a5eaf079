// shadowAngularRadius(r0) against the shadow measured in rendered fate images.
// The camera looks at the hole (inside the photon sphere, where the shadow
// covers more than a hemisphere, it looks straight away and measures the
// escape cone instead); the edge is found along the image's central row.

import { describe, expect, it } from 'vitest';
import { shadowAngularRadius } from '../../src/physics/shadow.js';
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
