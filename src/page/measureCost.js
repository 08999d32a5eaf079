// Frame time per preset, measured in the reader's own browser: each preset
// renders a few frames of the classic scene offscreen, twice: with the camera
// moving (every ray marched again: reuse off, so that neither the turn nor the
// ray table stands in for the preset's march) and at rest (the disk turns: the split
// frame only re-shades, src/gl/frame/split.js). The GPU's own time where the
// browser offers a timer query, otherwise the frame's time to completion.
// `whileSeen` holds each frame back while its figure is out of sight: a
// reader who scrolls past does not pay for it, nor time the views they look at.
//
// Each kind's frames are drawn in a run of their own: a timer query answers a
// frame or more late (stats.gpuMs is the latest frame whose time is in,
// src/gl/frame/gpuTimer.js), so moving and resting frames taken in turn would
// each be given the other's time. The run's first frame is not counted (the
// kind's first draws, and for a resting camera the march it re-shades); with a
// timer, one more frame is drawn after the last counted one, for its reading.

import { createBlackHole } from '../gl/renderer.js';
import { PRESET_NAMES } from '../physics/presets.js';
import { orbitPosition } from '../physics/orbit.js';

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

/** The spinning rows: the default preset with these spins, after the presets (what a spin costs). */
export const COST_SPINS = [0.9, 0.998];

/** The frames' size (Figure 9's caption quotes it). */
export const COST_SIZE = { width: 320, height: 180 };

/**
 * Frames counted each way: COST_FRAMES, or COST_SLOW_FRAMES where the first
 * ones take COST_SLOW_MS or more each (their median): the median of three such
 * frames is as steady as five short ones, and a slow device gets its figure sooner.
 */
export const COST_FRAMES = 5;
export const COST_SLOW_FRAMES = 3;
export const COST_SLOW_MS = 250;

/**
 * { row: { ms (camera moving), stillMs (camera at rest), source: 'gpu timer' | 'frame time', path, frames: { moving, still } } }
 * for every preset, then for 'default' at each of `spins` ('default, spin 0.9'), one at a time.
 */
export async function measurePresetCosts({ width = COST_SIZE.width, height = COST_SIZE.height, frames = COST_FRAMES, presets = PRESET_NAMES, spins = COST_SPINS, onResult, whileSeen = () => Promise.resolve() } = {}) {
  const canvas = Object.assign(document.createElement('canvas'), { width, height });
  const position = orbitPosition(20, 85);
  const renderer = createBlackHole(canvas, { time: 4, reuse: false, camera: { position } });
  const results = {};
  // One frame, timed: after a move of the camera by a hair (to and fro, so that
  // every moving frame marches again), or with only the clock moved.
  let drawnFrames = 0;
  let moves = 0;
  const timed = async (moving) => {
    await whileSeen();
    await nextFrame(); // leave the page responsive between frames
    if (moving) moves += 1;
    drawnFrames += 1;
    renderer.set({ time: 4 + 0.01 * drawnFrames, ...(moving ? { camera: { position: [position[0], position[1], position[2] + 1e-4 * (moves % 2)] } } : {}) });
    renderer.render();
    return { cpu: renderer.stats.frameMs, gpu: renderer.stats.gpuMs };
  };
  /** One kind's run: { cpu: [ms], gpu: [ms] }, frame k's GPU time read after frame k + 1. */
  const run = async (moving) => {
    const sample = { cpu: [], gpu: [] };
    let counted = frames;
    let timer = false;
    for (let k = 0; k <= counted + (timer ? 1 : 0); k++) {
      const t = await timed(moving);
      if (k >= 1 && k <= counted) sample.cpu.push(t.cpu);
      if (k >= 2 && t.gpu !== null) sample.gpu.push(t.gpu);
      timer ||= t.gpu !== null;
      if (k === COST_SLOW_FRAMES && counted > COST_SLOW_FRAMES && median(sample.cpu) >= COST_SLOW_MS) counted = COST_SLOW_FRAMES;
    }
    return sample;
  };
  const rows = [...presets.map((quality) => ({ name: quality, quality, spin: 0 })), ...spins.map((spin) => ({ name: `default, spin ${spin}`, quality: 'default', spin }))];
  try {
    for (const { name, quality, spin } of rows) {
      await whileSeen(); // each preset's programs compiled while seen, too
      renderer.set({ quality, spin });
      await renderer.ready;
      const moving = await run(true);
      const still = await run(false);
      const gpu = moving.gpu.length >= 2 && still.gpu.length >= 2;
      const source = gpu ? 'gpu' : 'cpu';
      results[name] = { ms: median(moving[source]), stillMs: median(still[source]), source: gpu ? 'gpu timer' : 'frame time', path: renderer.stats.path, frames: { moving: moving[source].length, still: still[source].length } };
      onResult?.(name, results[name]);
    }
  } finally {
    renderer.dispose();
  }
  return results;
}
