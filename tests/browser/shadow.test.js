// shadowAngularRadius(r0) against the shadow measured in rendered fate images.
// The camera looks at the hole (inside the photon sphere, where the shadow
// covers more than a hemisphere, it looks straight away and measures the
// escape cone instead); the edge is found along the image's central row.

import { describe, expect, it } from 'vitest';
import { shadowAngularRadius } from '../../src/physics/shadow.js';
import { R_PHOTON } from '../../src/physics/constants.js';
import { usePage, renderInPage } from './harness.js';

const SIZE = 241; // odd, so the centre pixel looks exactly along the axis
/**
 * The 'high' preset draws the shadow ~0.1% too small (its effective bc),
 * 'seed' ~0.6%: the measured edge must lie within that of the exact value,
 * plus one pixel.
 */
const EDGE_SLACK = { high: 0.002, seed: 0.008 };

const edgeAngle = (image, tanHalf, inside) => {
  // Walk out from the centre along the middle row until the class changes.
  const y = (SIZE - 1) / 2;
  const escaped = (x) => image.data[(y * SIZE + x) * 4 + 2] === 255;
  const centre = (SIZE - 1) / 2;
  let x = centre;
  while (x < SIZE - 1 && escaped(x + 1) === escaped(centre)) x++;
  const angleAt = (px) => Math.atan(Math.abs(((2 * (px + 0.5)) / SIZE - 1) * tanHalf));
  expect(escaped(centre)).toBe(!inside);
  return { last: angleAt(x), first: angleAt(x + 1), pixel: angleAt(x + 1) - angleAt(x) };
};

describe('shadow size', () => {
  const context = usePage();

  const cases = [
    [1.2, 'static', 'high'], [2, 'static', 'high'], [6, 'static', 'high'], [20, 'static', 'high'], [100, 'static', 'high'],
    [6, 'coordinate', 'seed'], [20, 'coordinate', 'seed'],
  ];
  it.each(cases)('r0 = %s, %s camera, %s preset', async (r0, model, quality) => {
    const expected = shadowAngularRadius(r0, model);
    const inside = r0 >= R_PHOTON; // looking at the hole we start inside the shadow
    const edge = inside ? expected : Math.PI - expected; // the escape cone's half-angle, looking away
    const fov = Math.min(170, ((2.6 * edge) * 180) / Math.PI);
    const tanHalf = Math.tan((fov * Math.PI) / 360);
    const position = [0, 0, r0];
    const target = inside ? [0, 0, 0] : [0, 0, 2 * r0];
    const image = await renderInPage(context.page, SIZE, SIZE, {
      output: 'fate', quality, effects: { disk: false }, camera: { position, target, fov, model },
    });
    expect(context.errors).toEqual([]);
    const measured = edgeAngle(image, tanHalf, inside);
    const slack = EDGE_SLACK[quality] * edge + measured.pixel;
    expect(edge).toBeGreaterThan(measured.last - slack);
    expect(edge).toBeLessThan(measured.first + slack);
  });
});
