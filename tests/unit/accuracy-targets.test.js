// The error half of the benchmark as assertions: the accuracy targets,
// measured on the CPU twin over the benchmark's
// scenes (bench/accuracy.js states the metrics). Accuracy is deterministic;
// the timing targets live in `npm run bench` only.

import { describe, expect, it } from 'vitest';
import { measureAccuracy } from '../../bench/accuracy.js';
import { BENCH_SCENES } from '../../bench/scenes.js';

const GRID = { width: 40, height: 24 };
/** The image-space sky error 'high' must stay under (measured on this grid: 4.2e-7 at worst, near camera). */
const HIGH_SKY_LIMIT = 5e-7;
/** How many times more accurate 'default' is than 'seed' (measured on this grid: 80× at worst, the full disk's sky). */
const DEFAULT_GAIN = 75;

describe.each(Object.keys(BENCH_SCENES))('%s', (scene) => {
  const measured = Object.fromEntries(['seed', 'draft', 'default', 'high'].map((q) => [q, measureAccuracy(BENCH_SCENES[scene], q, GRID)]));
  const errors = (m) => ({ sky: m.sky.max, shadowEdge: m.shadowEdge, crossing0: m.crossing0.max });

  it('measures something: escaping rays and disk crossings on the grid', () => {
    for (const m of Object.values(measured)) {
      expect(m.sky.count).toBeGreaterThan(GRID.width * GRID.height * 0.3);
      expect(m.crossing0.count).toBeGreaterThan(GRID.width * GRID.height * 0.1);
    }
  });

  it(`'default' is at least ${DEFAULT_GAIN}× more accurate than 'seed' on sky, shadow edge and first crossing`, () => {
    const seed = errors(measured.seed);
    const def = errors(measured.default);
    for (const key of Object.keys(seed)) expect(def[key] * DEFAULT_GAIN, key).toBeLessThan(seed[key]);
  });

  it(`'high' keeps the sky's image-space error under ${HIGH_SKY_LIMIT} rad`, () => {
    expect(measured.high.sky.max).toBeLessThan(HIGH_SKY_LIMIT);
  });

  it("'draft' is no worse than 'seed' on any error, with at most a third of its steps", () => {
    const seed = errors(measured.seed);
    const draft = errors(measured.draft);
    for (const key of Object.keys(seed)) expect(draft[key], key).toBeLessThanOrEqual(seed[key]);
    expect(measured.draft.crossing1.max).toBeLessThanOrEqual(measured.seed.crossing1.max);
    expect(measured.draft.steps.mean * 3).toBeLessThan(measured.seed.steps.mean);
  });
});
