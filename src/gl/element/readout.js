// <black-hole-view>'s readout (the `readout` attribute): the preset, the steps
// per pixel (estimated by the CPU twin on a coarse grid, redone only when what
// decides them changes and the view has settled), the frame and GPU time, and
// the GPU memory the view holds (with the page's shared textures, and the
// internal scale a memory budget asked for).

import { estimateSceneSteps } from '../../physics/estimate.js';
import { resolveScene } from '../../physics/scene.js';

/** The readout's markup, inside the element's shadow root. */
export const READOUT_HTML = `<details class="readout" part="readout"><summary>renderer</summary><dl>
  <dt>preset</dt><dd data-field="quality"></dd><dt>steps per pixel</dt><dd data-field="steps"></dd>
  <dt>frame</dt><dd data-field="frame"></dd><dt>GPU time</dt><dd data-field="gpu"></dd>
  <dt>GPU memory</dt><dd data-field="memory"></dd></dl></details>`;

const mib = (bytes) => `${(bytes / 2 ** 20).toFixed(1)} MiB`;

/** What the memory field says of `stats`: '9.1 MiB + 16.0 MiB shared, rays at 0.35×'. */
export function memoryText({ bytesHeld, sharedBytes, internalScale }) {
  return `${mib(bytesHeld)}${sharedBytes ? ` + ${mib(sharedBytes)} shared` : ''}${internalScale < 1 ? `, rays at ${internalScale.toFixed(2)}×` : ''}`;
}

/** A readout over its fields in `root`: update(renderer, settled) fills them from the renderer's stats and options. */
export function createReadout(root) {
  const fields = Object.fromEntries([...root.querySelectorAll('.readout [data-field]')].map((el) => [el.dataset.field, el]));
  let stepsKey = null;
  return {
    update(renderer, settled) {
      const { stats, options } = renderer;
      fields.quality.textContent = stats.quality;
      fields.frame.textContent = `${stats.frameMs.toFixed(1)} ms`;
      fields.gpu.textContent = stats.gpuMs === null ? 'no timer query' : `${stats.gpuMs.toFixed(2)} ms`;
      fields.memory.textContent = memoryText(stats);
      const key = JSON.stringify([options.camera, options.quality, options.effects, options.disk, options.spin]);
      if (key !== stepsKey && settled) {
        stepsKey = key;
        const { mean, max } = estimateSceneSteps(resolveScene(options));
        fields.steps.textContent = `${mean.toFixed(0)} mean, ${max} max`;
      }
    },
  };
}
