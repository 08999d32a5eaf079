// The stability suite's lifecycle cases: a lost and restored context, a
// hundred option changes at once, ten renderers on a page, the largest canvas
// the context allows, pixel ratio 3, and an animation that has run for days.

import { describe, expect, it } from 'vitest';
import { DISK_TIME_SCALE } from '../../src/physics/constants.js';
import { SHEAR_PERIOD } from '../../src/gl/frame/shear.js';
import { PROGRAM_CACHE_SIZE } from '../../src/gl/program/program.js';
import { usePage } from '../browser/harness.js';
import { DEFAULT_OPTIONS, resolveScene } from '../../src/physics/scene.js';
import { splitDefines } from '../../src/gl/frame/split.js';

/**
 * The programs a renderer compiles for a sequence of option changes, counted
 * from their define headers (one compile per header not seen before; a split
 * frame has three programs), and the two bake programs, made once each (the
 * disk texture's, kept for a disk of other radii; the galactic band's, deleted
 * once its cube map is made).
 */
function expectedCompiles(changes) {
  const seen = new Set();
  const counts = [];
  let options = DEFAULT_OPTIONS;
  for (const change of changes) {
    const scene = resolveScene(change, options);
    options = scene.options;
    const { geometry, sky, shade, rays } = splitDefines(scene);
    for (const d of [geometry, sky, shade, rays]) seen.add(d.header);
    counts.push(seen.size + 1); // and the disk texture's bake (the Milky Way is the catalogue's: no bake)
  }
  return counts;
}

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
    expect(result.programsDuring).toBeLessThanOrEqual(PROGRAM_CACHE_SIZE + 1); // the cache's bound, and the bake program
    expect(result.after).toEqual(result.baseline);
  });

  it('reuses cached programs, evicts and deletes beyond the bound, and leaks nothing', async () => {
    const result = await context.page.evaluate(() => window.cacheBehaviour());
    // A hundred toggles of a shading switch between two scenes: one geometry
    // program, one sky program, two shading and two rays programs, one bake (7); then nine more
    // variants, switched off one after another as the page does, each compiled
    // once (its shading programs, and its geometry program where the switch
    // acts on the geometry).
    const toggles = [{ time: 0 }, { effects: { doppler: false } }, { effects: { doppler: true } }];
    const names = ['lensing', 'disk', 'diskVolume', 'diskAnimation', 'beaming', 'gravitationalRedshift', 'stars', 'galaxy', 'tonemap'];
    const counts = expectedCompiles([...toggles, ...names.map((name) => ({ effects: { doppler: true, [name]: false } }))]);
    expect(counts[2]).toBe(7);
    expect(result.toggles).toBe(counts[2]);
    expect(result.variants).toBe(counts.at(-1));
    expect(result.livePrograms).toBe(PROGRAM_CACHE_SIZE + 1); // the cache's bound (the rest were deleted), and the bake program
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
