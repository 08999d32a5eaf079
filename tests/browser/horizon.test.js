// The falling camera through the horizon (src/physics/rain.js): the black
// region's edge on screen against its closed form from just inside the horizon
// to r = 0.05, and no jump in the picture as the camera crosses r = 1.

import { describe, expect, it } from 'vitest';
import { orbitPosition } from '../../src/physics/orbit.js';
import { RAIN_FLOOR, rainShadowRadius } from '../../src/physics/rain.js';
import { renderInPage, usePage } from './harness.js';
import { measureShadowEdge } from './shadowEdge.js';

const SIZE = 241;
/** The 'high' preset draws the shadow ~0.1% small (its effective bc): as tests/browser/shadow.test.js allows, plus a pixel. */
const EDGE_SLACK = 0.002;

describe('the falling camera inside the horizon', () => {
  const context = usePage();

  it.each([0.9999, 0.7, 0.3, 0.1, RAIN_FLOOR])('sees black a cap round the inward direction, its edge where the closed form puts it, at r = %s', async (r0) => {
    const expected = rainShadowRadius(r0);
    const fov = Math.min(170, (2.6 * expected * 180) / Math.PI);
    const { edges, pixel } = await measureShadowEdge(context.page, { r0, look: 0, fov, model: 'static', motion: 'fall', size: SIZE });
    expect(context.errors).toEqual([]);
    expect(edges).toHaveLength(2); // one each side of the inward direction, the sky beyond
    const slack = EDGE_SLACK * expected + pixel;
    for (const edge of edges) {
      const d = [edge.inside, edge.outside].map(Math.abs);
      expect(expected).toBeGreaterThan(Math.min(...d) - slack);
      expect(expected).toBeLessThan(Math.max(...d) + slack);
    }
  });

  const [w, h] = [160, 90];
  const frame = (r, extra = {}) => renderInPage(context.page, w, h, { time: 5, camera: { position: orbitPosition(r, 84, 30), target: [0, 0, 0], motion: 'fall', fov: 120 }, ...extra });
  const fateAt = (image, x, y) => image.data.subarray((y * w + x) * 4, (y * w + x) * 4 + 3).join();

  it('crosses the horizon with no jump: r = 1.0001 and 0.9999 within 2/255 outside a pixel of the fates’ edges (stars off)', async () => {
    const noStars = { effects: { stars: false } };
    const [outside, inside] = [await frame(1.0001, noStars), await frame(0.9999, noStars)];
    const [fateOut, fateIn] = [await frame(1.0001, { output: 'fate' }), await frame(0.9999, { output: 'fate' })];
    let compared = 0;
    let worst = 0;
    for (let y = 1; y < h - 1; y++) {
      for (let x = 1; x < w - 1; x++) {
        let edge = fateAt(fateOut, x, y) !== fateAt(fateIn, x, y);
        for (let dy = -1; dy <= 1 && !edge; dy++) for (let dx = -1; dx <= 1; dx++) if (fateAt(fateOut, x + dx, y + dy) !== fateAt(fateOut, x, y)) edge = true;
        if (edge) continue;
        const i = (y * w + x) * 4;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(outside.data[i + c] - inside.data[i + c]));
        compared += 1;
      }
    }
    expect(compared).toBeGreaterThan(0.8 * w * h);
    expect(worst).toBeLessThanOrEqual(2);
    expect(context.errors).toEqual([]);
  });

  it('moves the stars across the horizon as it moves them on either side of it', async () => {
    // Near the black cap's edge the lensed sky is squeezed, and a step of 2e-4 rs moves a star's
    // image and its light between pixels: that change, not a jump, is what the frames show
    // (measured: the summed change of every channel 3079/255 across, 2903 and 3504 on either side;
    // the largest pixel change 65/255 across, 47 and 60 on either side).
    const radii = [1.0003, 1.0001, 0.9999, 0.9997];
    const frames = [];
    for (const r of radii) frames.push(await frame(r));
    const change = (a, b) => a.data.reduce((sum, v, i) => sum + (i % 4 === 3 ? 0 : Math.abs(v - b.data[i])), 0);
    const [before, across, after] = [change(frames[0], frames[1]), change(frames[1], frames[2]), change(frames[2], frames[3])];
    expect(Math.min(before, after)).toBeGreaterThan(0);
    expect(across).toBeLessThan(1.5 * Math.max(before, after));
    expect(context.errors).toEqual([]);
  });
});
