// Frame time per preset, measured in the reader's own browser: each preset
// renders a few frames of the classic scene offscreen, twice: with the camera
// moving (every ray marched again: reuse off, so that neither the turn nor the
// ray table stands in for the preset's march) and at rest (the disk turns: the split
// frame only re-shades, src/gl/frame/split.js). The GPU's own time where the
// browser offers a timer query, otherwise the frame's time to completion.
// `whileSeen` holds each frame back while its figure is out of sight: a
// reader who scrolls past does not pay for it, nor time the views they look at.

import { createBlackHole } from '../gl/renderer.js';
import { PRESET_NAMES } from '../physics/presets.js';
import { orbitPosition } from '../physics/orbit.js';

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

/** The spinning rows: the default preset with these spins, after the presets (what a spin costs). */
export const COST_SPINS = [0.9, 0.998];

/**
 * { row: { ms (camera moving), stillMs (camera at rest), source: 'gpu timer' | 'frame time', path } }
 * for every preset, then for 'default' at each of `spins` ('default, spin 0.9'), one at a time.
 */
export async function measurePresetCosts({ width = 320, height = 180, frames = 5, presets = PRESET_NAMES, spins = COST_SPINS, onResult, whileSeen = () => Promise.resolve() } = {}) {
  const canvas = Object.assign(document.createElement('canvas'), { width, height });
  const position = orbitPosition(20, 85);
  const renderer = createBlackHole(canvas, { time: 4, reuse: false, camera: { position } });
  const results = {};
  // One frame, timed: after a move of the camera by a hair (to and fro, so that
  // every moving frame marches again), or with only the clock moved.
  let moves = 0;
  const timed = async (i, moving) => {
    await whileSeen();
    await nextFrame(); // leave the page responsive between frames
    if (moving) moves += 1;
    renderer.set({ time: 4 + 0.01 * i, ...(moving ? { camera: { position: [position[0], position[1], position[2] + 1e-4 * (moves % 2)] } } : {}) });
    renderer.render();
    return { cpu: renderer.stats.frameMs, gpu: renderer.stats.gpuMs };
  };
  const rows = [...presets.map((quality) => ({ name: quality, quality, spin: 0 })), ...spins.map((spin) => ({ name: `default, spin ${spin}`, quality: 'default', spin }))];
  try {
    for (const { name, quality, spin } of rows) {
      await whileSeen(); // each preset's programs compiled while seen, too
      renderer.set({ quality, spin });
      await renderer.ready;
      renderer.render(); // warms the programs up; not counted
      const sample = { moving: { cpu: [], gpu: [] }, still: { cpu: [], gpu: [] } };
      for (let i = 0; i < frames; i++) {
        for (const kind of ['moving', 'still']) {
          const t = await timed(2 * i + (kind === 'moving' ? 1 : 0), kind === 'moving');
          sample[kind].cpu.push(t.cpu);
          if (t.gpu !== null) sample[kind].gpu.push(t.gpu);
        }
      }
      const gpu = sample.moving.gpu.length >= 2 && sample.still.gpu.length >= 2;
      const pick = (kind) => median(gpu ? sample[kind].gpu : sample[kind].cpu);
      results[name] = { ms: pick('moving'), stillMs: pick('still'), source: gpu ? 'gpu timer' : 'frame time', path: renderer.stats.path };
      onResult?.(name, results[name]);
    }
  } finally {
    renderer.dispose();
  }
  return results;
}
