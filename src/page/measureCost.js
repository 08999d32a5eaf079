// Frame time per preset, measured in the reader's own browser: each preset
// renders a few frames of the classic scene offscreen. The GPU's own time
// where the browser offers a timer query, otherwise the frame's time to completion.

import { createBlackHole } from '../gl/renderer.js';
import { PRESET_NAMES } from '../physics/presets.js';

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

/** { preset: { ms, source: 'gpu timer' | 'frame time' } } for every preset, one at a time. */
export async function measurePresetCosts({ width = 320, height = 180, frames = 5, presets = PRESET_NAMES, onResult } = {}) {
  const canvas = Object.assign(document.createElement('canvas'), { width, height });
  const renderer = createBlackHole(canvas, { time: 4 });
  const results = {};
  try {
    for (const quality of presets) {
      renderer.set({ quality });
      await renderer.ready;
      renderer.render(); // warms the program up; not counted
      const cpu = [];
      const gpu = [];
      for (let i = 0; i < frames; i++) {
        await nextFrame(); // leave the page responsive between frames
        renderer.render();
        cpu.push(renderer.stats.frameMs);
        if (renderer.stats.gpuMs !== null) gpu.push(renderer.stats.gpuMs);
      }
      results[quality] = gpu.length >= 2 ? { ms: median(gpu), source: 'gpu timer' } : { ms: median(cpu), source: 'frame time' };
      onResult?.(quality, results[quality]);
    }
  } finally {
    renderer.dispose();
  }
  return results;
}
