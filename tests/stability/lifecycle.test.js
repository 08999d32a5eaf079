// The stability suite's lifecycle cases: a lost and restored context, a
// hundred option changes at once, ten renderers on a page, the largest canvas
// the context allows, pixel ratio 3, and an animation that has run for days.

import { describe, expect, it } from 'vitest';
import { DISK_TIME_SCALE } from '../../src/physics/constants.js';
import { SHEAR_PERIOD } from '../../src/gl/shear.js';
import { PROGRAM_CACHE_SIZE } from '../../src/gl/program.js';
import { usePage } from '../browser/harness.js';

describe('renderer lifecycle under stress', () => {
  const context = usePage('/tests/pages/lifecycle.html');

  it('recovers from a lost WebGL context and draws the same frame again', async () => {
    const result = await context.page.evaluate(() => window.contextLoss());
    expect(result.duringLoss).toEqual({ rendered: false, contextLost: true });
    expect(result.same).toBe(true);
    expect(result.lit).toBe(true);
  });

  it('takes a hundred option changes in one go, ends in the right state, and keeps its program cache bounded', async () => {
    const result = await context.page.evaluate(() => window.manyChanges());
    expect(result.elapsed).toBeLessThan(200); // no compiles in a burst of set() (measured ≈ 2 ms)
    expect(result.same).toBe(true);
    expect(result.programsDuring).toBeLessThanOrEqual(PROGRAM_CACHE_SIZE);
    expect(result.after).toEqual(result.baseline);
  });

  it('reuses cached programs, evicts and deletes beyond the bound, and leaks nothing', async () => {
    const result = await context.page.evaluate(() => window.cacheBehaviour());
    expect(result.toggles).toBe(2); // a hundred toggles between two scenes: two compiles
    expect(result.variants).toBe(11); // nine more variants: one compile each
    expect(result.livePrograms).toBe(PROGRAM_CACHE_SIZE); // the cache's bound; the rest were deleted
    expect(result.after).toEqual(result.baseline);
  });

  it('runs ten renderers on one page, then frees all they made', async () => {
    const result = await context.page.evaluate(() => window.tenRenderers());
    expect(result.distinct).toBe(10);
    expect(result.lit).toBe(true);
    expect(result.after).toEqual(result.baseline);
  });

  it('renders the widest canvas the context allows', async () => {
    const result = await context.page.evaluate(() => window.largest());
    expect(result.width).toBe(result.maxWidth);
    expect(result.broken).toBe(0);
    expect(result.escaped).toBeGreaterThan(0);
    expect(result.horizon).toBeGreaterThan(0);
  });

  it('sizes an element at pixel ratio 3', async () => {
    expect(await context.page.evaluate(() => window.pixelRatio3())).toEqual({ width: 120, height: 60, lit: true });
  });

  it('draws the same disk after 1e5 more texture periods (the clocks wrap in double precision)', async () => {
    const period = SHEAR_PERIOD / DISK_TIME_SCALE;
    for (const seconds of [12, 1e7]) {
      const result = await context.page.evaluate((s, p) => window.longTime(s, p), seconds, period);
      expect(result.magenta).toBe(0);
      expect(result.maxDiff).toBeLessThanOrEqual(2);
    }
    expect(context.errors).toEqual([]);
  });
});
