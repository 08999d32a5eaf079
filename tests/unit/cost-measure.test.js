// What the live cost figure times (src/page/measureCost.js), against a
// stand-in renderer whose frames take known times: a moving camera's frame
// one time, a resting one another, slow presets more. Its GPU timer answers
// one frame late, as a timer query does (stats.gpuMs is the latest frame whose
// time is in, src/gl/frame/gpuTimer.js), so a figure that took moving and
// resting frames in turn would give each the other's time.

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

/** ms a frame takes: per preset, moving (the camera set) or at rest. */
const COSTS = { draft: { moving: 40, still: 4 }, reference: { moving: 900, still: 6 }, seed: { moving: 480, still: 470 } };
const log = { renders: [], timer: true };
vi.mock('../../src/gl/renderer.js', () => ({
  createBlackHole: () => {
    let quality = 'draft';
    let moving = false;
    let previous = null; // the GPU time of the frame before: what a timer query has answered by now
    const stats = { frameMs: 0, gpuMs: null, path: 'split' };
    return {
      ready: Promise.resolve(),
      stats,
      set(options) {
        if (options.quality) quality = options.quality;
        moving = 'camera' in options;
      },
      render() {
        const ms = COSTS[quality][moving ? 'moving' : 'still'];
        log.renders.push({ quality, moving });
        // The frame's own time to completion, a little more than the GPU's; the GPU's for the frame before.
        Object.assign(stats, { frameMs: ms + 1, gpuMs: log.timer ? previous : null });
        previous = ms;
      },
      dispose() {},
    };
  },
}));

beforeEach(() => {
  vi.stubGlobal('document', { createElement: () => ({}) });
  vi.stubGlobal('requestAnimationFrame', (callback) => setTimeout(callback, 0));
  Object.assign(log, { renders: [], timer: true });
});
afterEach(() => vi.unstubAllGlobals());

describe('the cost figure’s frames', () => {
  it('gives each kind its own frames’ GPU time, though the timer answers a frame late', async () => {
    const { measurePresetCosts } = await import('../../src/page/measureCost.js');
    const results = await measurePresetCosts({ presets: ['draft'], spins: [] });
    expect(results.draft).toMatchObject({ ms: 40, stillMs: 4, source: 'gpu timer', frames: { moving: 5, still: 5 } });
    // Each kind in a run of its own: a first frame, five counted, one more for the fifth's reading.
    expect(log.renders.map((r) => r.moving)).toEqual([...Array(7).fill(true), ...Array(7).fill(false)]);
  });

  it('without a timer, times each frame to completion, with no frame drawn for a reading', async () => {
    log.timer = false;
    const { measurePresetCosts } = await import('../../src/page/measureCost.js');
    const results = await measurePresetCosts({ presets: ['draft'], spins: [] });
    expect(results.draft).toMatchObject({ ms: 41, stillMs: 5, source: 'frame time', frames: { moving: 5, still: 5 } });
    expect(log.renders).toHaveLength(2 * (1 + 5));
  });

  it('counts three frames, not five, of a kind whose frames take a quarter of a second or more', async () => {
    const { COST_SLOW_FRAMES, COST_SLOW_MS, measurePresetCosts } = await import('../../src/page/measureCost.js');
    expect([COST_SLOW_FRAMES, COST_SLOW_MS]).toEqual([3, 250]); // what Figure 9's caption says (src/page/numbers.js fills it in)
    const results = await measurePresetCosts({ presets: ['reference', 'seed'], spins: [] });
    // The reference's march is slow, its re-shade fast; the seed marches every frame.
    expect(results.reference).toMatchObject({ ms: 900, stillMs: 6, frames: { moving: 3, still: 5 } });
    expect(results.seed).toMatchObject({ ms: 480, stillMs: 470, frames: { moving: 3, still: 3 } });
    expect(log.renders.filter((r) => r.quality === 'reference' && r.moving)).toHaveLength(1 + 3 + 1);
    log.timer = false;
    log.renders = [];
    const untimed = await measurePresetCosts({ presets: ['seed'], spins: [] });
    expect(untimed.seed).toMatchObject({ ms: 481, stillMs: 471, frames: { moving: 3, still: 3 } });
    expect(log.renders).toHaveLength(2 * (1 + 3));
  });
});
