// The memory budget's bookkeeping (src/gl/page/memoryBudget.js, pageBudget.js),
// with holders that stand for renderers: what each holds, what it would hold
// at a scale, whether it is in sight.

import { describe, expect, it } from 'vitest';
import { GEOMETRY_SCALES, MIB, createMemoryBudget } from '../../src/gl/page/memoryBudget.js';
import { geometryTargetBytes } from '../../src/gl/frame/split.js';
import { configure, memoryUsage, offerMemoryBudget } from '../../src/gl/page/pageBudget.js';
import { memoryText } from '../../src/gl/element/readout.js';

/** A renderer of width × height pixels (a view: its picture 4 bytes a pixel), holding its targets at `scale` once it has drawn. */
function holder(width, height, { visible = true } = {}) {
  const h = {
    scale: null,
    drawn: false,
    visible: () => h.inSight,
    inSight: visible,
    need: (s) => geometryTargetBytes(width, height, s) + 4 * width * height,
    // Once drawn it keeps its picture, targets or not.
    bytes: () => (h.scale === null ? (h.drawn ? 4 * width * height : 0) : h.need(h.scale)),
    release: () => {
      h.scale = null;
      h.released = (h.released ?? 0) + 1;
    },
  };
  return h;
}

const draw = (budget, h) => {
  h.scale = budget.scaleFor(h);
  h.drawn = true;
  return h.scale;
};

describe('the memory budget', () => {
  it('draws at full scale while everything fits, and counts the shared textures once', () => {
    const shared = 20 * MIB;
    const budget = createMemoryBudget(256, () => shared);
    const views = Array.from({ length: 24 }, () => holder(400, 300));
    for (const v of views) budget.join(v);
    for (const v of views) expect(draw(budget, v)).toBe(1);
    expect(budget.bytes).toBe(shared + 24 * (400 * 300 * 76));
    expect(budget.bytes).toBeLessThanOrEqual(256 * MIB);
  });

  it('gives a view in sight its share in proportion to its size, whoever asks first, and never more than the budget in all', () => {
    const budget = createMemoryBudget(256, () => 7 * MIB);
    const hero = holder(5120, 2016);
    const small = holder(1440, 810);
    budget.join(hero);
    budget.join(small);
    const first = [draw(budget, hero), draw(budget, small)];
    const other = createMemoryBudget(256, () => 7 * MIB);
    const [h2, s2] = [holder(5120, 2016), holder(1440, 810)];
    other.join(h2);
    other.join(s2);
    expect([draw(other, s2), draw(other, h2)].reverse()).toEqual(first);
    expect(first[0]).toBeLessThan(1);
    expect(GEOMETRY_SCALES).toContain(first[0]);
    expect(budget.bytes).toBeLessThanOrEqual(256 * MIB);
    // The largest scale of the ladder that fits: one step up would not.
    const share = ((256 - 7) * MIB * hero.need(1)) / (hero.need(1) + small.need(1));
    const step = GEOMETRY_SCALES.indexOf(first[0]);
    expect(hero.need(first[0])).toBeLessThanOrEqual(share);
    expect(hero.need(GEOMETRY_SCALES[step - 1])).toBeGreaterThan(share);
  });

  it('takes the targets of views out of sight first, least recently drawn first, and only as many as it must', () => {
    const budget = createMemoryBudget(100);
    const [a, b, c] = [holder(640, 480), holder(640, 480), holder(640, 480)]; // 22.3 MiB each at full scale
    for (const v of [a, b, c]) {
      budget.join(v);
      draw(budget, v);
    }
    a.inSight = false;
    b.inSight = false;
    const big = holder(1024, 576); // 42.8 MiB: room for it, with c, once one of a, b has given its targets back
    budget.join(big);
    expect(draw(budget, big)).toBe(1);
    expect([a.released, b.released]).toEqual([1, undefined]); // a drew before b
    expect(budget.bytes).toBeLessThanOrEqual(100 * MIB);
  });

  it('counts what a view out of sight keeps once its targets are given back, and stays within the budget', () => {
    const budget = createMemoryBudget(64);
    const hidden = Array.from({ length: 6 }, () => holder(1024, 576)); // 42.8 MiB each at full scale, 2.3 MiB of it the picture
    for (const v of hidden) {
      budget.join(v);
      draw(budget, v);
      v.inSight = false;
    }
    const seen = holder(1280, 720); // 66.8 MiB at full scale: past the budget alone
    budget.join(seen);
    const scale = draw(budget, seen);
    expect(hidden.every((v) => v.released === 1)).toBe(true);
    expect(scale).toBeLessThan(1);
    expect(budget.bytes).toBeLessThanOrEqual(64 * MIB);
  });

  it('checks what it is given', () => {
    expect(() => createMemoryBudget(0)).toThrow(/memoryBudget: must lie in \(0, 1048576\)/);
    expect(() => createMemoryBudget('256')).toThrow(TypeError);
    const budget = createMemoryBudget(64);
    expect(() => { budget.mib = -1; }).toThrow(RangeError);
    budget.mib = 128;
    expect(budget.mib).toBe(128);
  });
});

describe('the page’s budget', () => {
  it('is 256 MiB unless configure() or the first view’s attribute says otherwise, configure() first', () => {
    expect(memoryUsage()).toEqual({ budget: 256, bytes: 0, shared: 0 });
    expect(() => configure({ memoryBudget: 0 })).toThrow(/configure: memoryBudget/);
    expect(() => configure({ budget: 64 })).toThrow(/unknown setting "budget"/);
    offerMemoryBudget(null); // a view without the attribute
    expect(configure()).toEqual({ memoryBudget: 256 });
    offerMemoryBudget(96); // the first view's attribute
    offerMemoryBudget(32); // a later view's: the page's budget is set
    expect(configure()).toEqual({ memoryBudget: 96 });
    expect(configure({ memoryBudget: 512 })).toEqual({ memoryBudget: 512 });
    offerMemoryBudget(64);
    expect(memoryUsage().budget).toBe(512);
  });
});

describe('the readout’s memory field', () => {
  it('says what the view holds, the shared textures if any, and the internal scale below 1', () => {
    expect(memoryText({ bytesHeld: 9.5 * MIB, sharedBytes: 16 * MIB, internalScale: Math.SQRT1_2 / 2 })).toBe('9.5 MiB + 16.0 MiB shared, rays at 0.35×');
    expect(memoryText({ bytesHeld: 46.5 * MIB, sharedBytes: 0, internalScale: 1 })).toBe('46.5 MiB');
  });
});
