// The live cost figure's frames run only while the figure is on screen
// (src/page/inSight.js, src/page/measureCost.js): a reader who scrolls past
// does not pay for them. The renderer is a stand-in that counts what it is
// asked to draw; the page's observer is one the test moves in and out of sight.

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

const drawn = { renders: 0, sets: [] };
vi.mock('../../src/gl/renderer.js', () => ({
  createBlackHole: () => ({
    ready: Promise.resolve(),
    stats: { frameMs: 1, gpuMs: null, path: 'split' },
    set(options) { drawn.sets.push(options); },
    render() { drawn.renders += 1; },
    dispose() {},
  }),
}));

/** An IntersectionObserver the test drives: `observers` lists the live ones, `show(entry)` calls them. */
const observers = [];
class FakeObserver {
  constructor(callback, options) { Object.assign(this, { callback, options }); observers.push(this); }
  observe(element) { this.element = element; }
  disconnect() { observers.splice(observers.indexOf(this), 1); }
}
const show = (isIntersecting) => { for (const o of [...observers]) o.callback([{ isIntersecting, target: o.element }]); };
/** Lets every pending timer and promise run (each animation frame is a timer here). */
const settle = async () => { for (let i = 0; i < 200; i++) await new Promise((resolve) => setTimeout(resolve, 0)); };

beforeEach(() => {
  vi.stubGlobal('IntersectionObserver', FakeObserver);
  vi.stubGlobal('document', { createElement: () => ({}) });
  vi.stubGlobal('requestAnimationFrame', (callback) => setTimeout(callback, 0));
  Object.assign(drawn, { renders: 0, sets: [] });
});
afterEach(() => { vi.unstubAllGlobals(); observers.length = 0; });

describe('the cost figure measured only while seen', () => {
  it('watchSight resolves at once while in sight (or within its margin), else when the element comes back', async () => {
    const { watchSight } = await import('../../src/page/inSight.js');
    const sight = watchSight({});
    let resolved = false;
    sight.seen().then(() => { resolved = true; });
    await settle();
    expect(resolved).toBe(false); // not reported in sight yet
    show(true);
    await settle();
    expect(resolved).toBe(true);
    await expect(sight.seen()).resolves.toBeUndefined(); // in sight: at once
    show(false);
    let again = false;
    sight.seen().then(() => { again = true; });
    await settle();
    expect(again).toBe(false);
    sight.disconnect(); // a waiter is let go, never left hanging
    await settle();
    expect(again).toBe(true);
    expect(observers).toHaveLength(0);
    watchSight({});
    watchSight({}, '100%'); // near: within a screen's height of it, as the page mounts its figures
    expect(observers.map((o) => o.options.rootMargin)).toEqual(['0px 0px', '100% 0px']);
  });

  it('draws no frame while its figure is out of sight, and finishes every row once it is back', async () => {
    const { watchSight } = await import('../../src/page/inSight.js');
    const { measurePresetCosts } = await import('../../src/page/measureCost.js');
    const sight = watchSight({});
    show(true);
    const rows = [];
    const done = measurePresetCosts({ presets: ['draft', 'default'], spins: [0.9], frames: 3, whileSeen: sight.seen, onResult: (name) => {
      rows.push(name);
      if (rows.length === 1) show(false); // the reader scrolls on once the first row is in
    } });
    await settle();
    expect(rows).toEqual(['draft']);
    const rendersAway = drawn.renders;
    expect(rendersAway).toBe(2 * (1 + 3)); // each way a first frame, not counted, and three
    await settle();
    expect(drawn.renders).toBe(rendersAway); // nothing more while away
    expect(drawn.sets.filter((o) => o.quality)).toHaveLength(1); // nor the next preset's programs
    show(true);
    const results = await done;
    expect(Object.keys(results)).toEqual(['draft', 'default', 'default, spin 0.9']);
    expect(drawn.renders).toBe(3 * 2 * (1 + 3));
  });
});
