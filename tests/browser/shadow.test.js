// shadowAngularRadius(r0) against the shadow measured in rendered fate images.
// The camera looks at the hole (inside the photon sphere, where the shadow
// covers more than a hemisphere, it looks straight away and measures the
// escape cone instead); the edge is found along the image's central row, and
// for the camera riding the ISCO all round the rim, against the circle that
// aberration makes of the static shadow (movingShadowCircle).

import { describe, expect, it } from 'vitest';
import { shadowAngularRadius } from '../../src/physics/shadow.js';
import { aberrateToStatic, motionVelocity, movingShadowCircle, movingShadowRadius } from '../../src/physics/motion.js';
import { cameraBasis } from '../../src/physics/camera.js';
import { addScaled, angleBetween, normalize } from '../../src/physics/vec3.js';
import { R_PHOTON } from '../../src/physics/constants.js';
import { renderInPage, usePage } from './harness.js';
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

  // Riding the ISCO in the disk's plane the whole edge, not one row of it: every pair of
  // neighbouring pixels across it (shadow, sky) brackets the predicted circle (movingShadowCircle:
  // 40.9° round a centre 22.2° ahead), so its radius and centre are right to a pixel all round.
  it('riding the ISCO: the whole edge is the predicted circle, within a pixel', async () => {
    const r0 = 3;
    const position = [0, 0, r0];
    const circle = movingShadowCircle(position, motionVelocity('orbit', position), shadowAngularRadius(r0));
    const size = 161;
    const fov = (2.5 * circle.radius * 180) / Math.PI;
    const camera = { position, target: addScaled(position, circle.centre, 1), up: [0, 1, 0], fov, model: 'static', motion: 'orbit' };
    const image = await renderInPage(context.page, size, size, { output: 'fate', quality: 'high', effects: { disk: false }, camera });
    expect(context.errors).toEqual([]);
    // Each pixel's direction in the moving camera's own frame (before cameraRay aberrates it).
    const basis = cameraBasis(camera);
    const tanHalf = Math.tan((fov * Math.PI) / 360);
    const direction = (x, y) => normalize(addScaled(addScaled(basis.forward, basis.right, ((2 * (x + 0.5)) / size - 1) * tanHalf), basis.up, (1 - (2 * (y + 0.5)) / size) * tanHalf));
    const at = (x, y) => image.data.subarray((y * size + x) * 4, (y * size + x) * 4 + 4);
    const shadow = (x, y) => at(x, y)[2] === 0 && at(x, y)[0] === 0;
    const sky = (x, y) => at(x, y)[2] === 255 && at(x, y)[0] === 0;
    let pairs = 0;
    const off = [];
    const offStatic = [];
    for (let y = 0; y < size; y++) {
      for (let x = 0; x < size; x++) {
        if (!shadow(x, y)) continue;
        for (const [nx, ny] of [[x + 1, y], [x - 1, y], [x, y + 1], [x, y - 1]]) {
          if (nx < 0 || ny < 0 || nx >= size || ny >= size || !sky(nx, ny)) continue;
          pairs++;
          const [inside, outside] = [direction(x, y), direction(nx, ny)];
          const slack = EDGE_SLACK.high * circle.radius + angleBetween(inside, outside);
          const bracket = (centre, radius) => angleBetween(inside, centre) - slack <= radius && radius <= angleBetween(outside, centre) + slack;
          if (!bracket(circle.centre, circle.radius)) off.push([x, y]);
          if (!bracket(circle.hole, circle.rest)) offStatic.push([x, y]);
        }
      }
    }
    expect(pairs).toBeGreaterThan(300); // the whole rim is in view
    expect(off).toEqual([]);
    expect(offStatic.length).toBeGreaterThan(pairs / 2); // not the hovering camera's circle moved bodily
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
