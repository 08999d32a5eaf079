// The program cache and the plans that hold its entries, in Node with a
// stand-in context: on the page's shared context another view's plans can push
// a plan's programs out of the cache, and a deleted program must never be drawn
// with, so an evicted entry is marked and the plan that holds it is made again.

import { describe, expect, it } from 'vitest';
import { resolveScene } from '../../src/physics/scene.js';
import { createProgramCache } from '../../src/gl/program/program.js';
import { planScene } from '../../src/gl/program/plan.js';

const CAN = { floatTargets: true, drawBuffers: 8, raysBlock: 2 };

/** A cache of `capacity` on a context that records what it deletes, and an entryFor that fills it. */
function stand(capacity) {
  const deleted = [];
  const cache = createProgramCache({ deleteProgram: (program) => deleted.push(program) }, capacity);
  let made = 0;
  const entryFor = (defines) => {
    const cached = cache.get(defines.header);
    if (cached) return cached;
    made += 1;
    const entry = { header: defines.header, key: defines.key, program: { id: made } };
    cache.set(defines.header, entry);
    return entry;
  };
  return { cache, deleted, entryFor, made: () => made };
}

describe('the program cache and its plans', () => {
  it('marks the least recently used entry evicted as it deletes its program', () => {
    const { cache, deleted } = stand(2);
    const a = { program: 'a' };
    cache.set('a', a);
    cache.set('b', { program: 'b' });
    cache.get('a'); // used: 'b' is now the oldest
    cache.set('c', { program: 'c' });
    expect(deleted).toEqual(['b']);
    expect(a.evicted).toBeUndefined();
    expect(cache.size).toBe(2);
    cache.clear();
    expect(a.evicted).toBe(true);
    expect(deleted).toEqual(['b', 'a', 'c']);
  });

  it("says when another scene's programs pushed its own out, and a plan made again holds live ones", () => {
    const { entryFor } = stand(4);
    const first = planScene(resolveScene({}), CAN, entryFor);
    expect(first.path).toBe('split');
    expect(first.evicted()).toBe(false);
    planScene(resolveScene({ effects: { disk: false } }), CAN, entryFor); // four other programs, in a cache of four
    expect(first.evicted()).toBe(true);
    const again = planScene(resolveScene({}), CAN, entryFor);
    expect(again.evicted()).toBe(false);
    expect(again.entries.every((entry) => !entry.evicted)).toBe(true);
  });

  it("makes a turned camera's programs again once one of them was evicted, and keeps them while none was", () => {
    const { entryFor, made } = stand(7);
    const plan = planScene(resolveScene({}), CAN, entryFor);
    const turned = plan.turned();
    expect(plan.turned()).toBe(turned);
    const before = made();
    // Two other scenes: eight programs more than the cache holds, the turned ones among those pushed out.
    for (const options of [{ effects: { disk: false } }, { spin: 0.5 }]) planScene(resolveScene(options), CAN, entryFor);
    expect([turned.sky, turned.shade, turned.rays].some((entry) => entry.evicted)).toBe(true);
    const remade = plan.turned();
    expect(remade).not.toBe(turned);
    expect([remade.sky, remade.shade, remade.rays].every((entry) => !entry.evicted)).toBe(true);
    expect(made()).toBeGreaterThan(before);
  });
});
