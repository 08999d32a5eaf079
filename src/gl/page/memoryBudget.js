// What the renderers on one context may hold on the GPU, in MiB. Each holds
// its geometry and sky targets and its picture (frame/split.js: 76 bytes a
// pixel at full scale); the context's baked textures are shared. When what
// the renderers drawing now would hold at full scale passes the budget, those
// out of sight give their targets back first (least recently drawn first),
// and then each of those in sight takes a share of the budget in proportion
// to its size and draws its geometry pass at the largest internal scale that
// fits its share (shaders/gbuffer.glsl, GEOMETRY_SCALED, upsamples it).
// Pure bookkeeping: the GL side is the renderer's and the drawer's.

import { checkMemoryBudget } from '../../physics/scene.js';

export { checkMemoryBudget };
export const DEFAULT_MEMORY_BUDGET = 256;
export const MIB = 2 ** 20;

/** The geometry pass's internal scales, largest first: each step halves what its targets hold. */
export const GEOMETRY_SCALES = Object.freeze([1, Math.SQRT1_2, 0.5, Math.SQRT1_2 / 2, 0.25, Math.SQRT1_2 / 4, 0.125]);

const sum = (values) => values.reduce((a, b) => a + b, 0);

/**
 * A budget of `mib` MiB for the holders that join it. A holder:
 * { bytes() (held now), need(scale) (what it would hold at that scale, at
 * its present size), visible() (drawing now), release() (gives its targets
 * back) }; the budget stamps each with `used`, a count of when it last
 * asked (drew). `shared()`: bytes held for all of them (the baked
 * textures), counted once.
 */
export function createMemoryBudget(mib = DEFAULT_MEMORY_BUDGET, shared = () => 0) {
  let limit = checkMemoryBudget(mib) * MIB;
  let clock = 0;
  const holders = new Set();
  const givenBack = new Set(); // holders that gave their targets back and have not drawn since
  return {
    get mib() {
      return limit / MIB;
    },
    set mib(value) {
      limit = checkMemoryBudget(value) * MIB;
    },
    join(holder) {
      holder.used = 0;
      holders.add(holder);
    },
    leave(holder) {
      holders.delete(holder);
      givenBack.delete(holder);
    },
    /** Bytes of the shared textures. */
    get shared() {
      return shared();
    },
    /** Bytes held in all: the holders' and the shared textures. */
    get bytes() {
      return shared() + sum([...holders].map((h) => h.bytes()));
    },
    /**
     * The internal scale `holder` draws its next frame at (one of
     * GEOMETRY_SCALES), giving back what holders out of sight hold where
     * that makes room. Depends on who is in sight and their sizes, not on
     * who asked first.
     */
    scaleFor(holder) {
      holder.used = ++clock;
      givenBack.delete(holder);
      const room = limit - shared();
      const seen = [...holders].filter((h) => h === holder || h.visible());
      const wanted = sum(seen.map((h) => h.need(1)));
      const hidden = [...holders].filter((h) => !seen.includes(h)).sort((a, b) => a.used - b.used);
      let held = sum(hidden.map((h) => h.bytes()));
      for (const h of hidden) {
        if (wanted + held <= room) break;
        if (givenBack.has(h)) continue;
        const before = h.bytes();
        h.release();
        givenBack.add(h);
        held -= before - h.bytes(); // what it keeps (a view's picture) still counts
      }
      if (wanted + held <= room) return 1;
      const share = ((room - held) * holder.need(1)) / wanted;
      return GEOMETRY_SCALES.find((s) => holder.need(s) <= share) ?? GEOMETRY_SCALES.at(-1);
    },
  };
}
