// What a renderer holds on the GPU, as its context's memory budget sees it
// (src/gl/page/memoryBudget.js): its geometry and sky targets, a sliced
// frame's picture, a view's own picture; and the internal scale of its
// geometry pass, which the budget sets. The baked textures are the context's
// (shared by a page's views; on a canvas of its own, the renderer's alone).

import { geometryTargetBytes } from './split.js';

/**
 * `parts`: { drawer(), textures(), plan(), options() }, the renderer's
 * current ones (made again after a lost context). Returns { scale,
 * update(), record(), dispose() }.
 */
export function createHolding(canvas, surface, stats, budget, parts) {
  let scale = 1;
  /** stats.bytesHeld (what the renderer holds alone: on a canvas of its own its textures too) and sharedBytes (the page's textures). */
  const record = () => {
    const textures = parts.textures().bytes;
    stats.bytesHeld = parts.drawer().bytes + surface.bytes + (surface.ownsPrograms ? textures : 0);
    stats.sharedBytes = surface.ownsPrograms ? 0 : textures;
  };
  const holder = {
    bytes: () => parts.drawer().bytes + surface.bytes,
    need: (s) => {
      const { width, height } = canvas;
      const plan = parts.plan();
      const split = plan ? plan.path === 'split' : true;
      const sliced = parts.options().frameBudget !== null ? width * height * 4 : 0; // a sliced frame's own picture
      return (split ? geometryTargetBytes(width, height, s) : 0) + sliced + surface.pictureBytes(width, height);
    },
    visible: () => surface.visible,
    release: () => {
      parts.drawer().release();
      record();
    },
  };
  budget.join(holder);
  return {
    /** The geometry pass's internal scale the budget allowed last. */
    get scale() {
      return scale;
    },
    /** Asks the budget again, at the canvas's present size; true when the plan no longer reads the targets at that scale. */
    update() {
      scale = budget.scaleFor(holder);
      const plan = parts.plan();
      return plan?.path === 'split' && plan.scaled !== (scale < 1);
    },
    record,
    dispose() {
      budget.leave(holder);
    },
  };
}
