// The stability suite in the browser: each hard case rendered small in
// headless Chromium (float32 on SwiftShader), every pixel scanned. No pixel
// may be broken (NaN or infinite: white in the fate view, magenta in colour),
// and no pixel may stand alone against all its neighbours where the physics is
// continuous: anywhere the fate view is uniform over the surrounding 5×5
// pixels. (At class boundaries, above all on the photon ring, the images of
// higher order are thinner than a pixel and neighbouring rays really differ.)

import { describe, expect, it } from 'vitest';
import { renderInPage, usePage } from '../browser/harness.js';
import { HARD_CAMERAS, MOVING_CAMERAS } from './cases.js';
import { scanColor, scanFate } from './scan.js';

const WIDTH = 96;
const HEIGHT = 54;
/** Luminance step (0–255) that makes a pixel a speckle against all 8 neighbours, stars off. */
const SPECKLE_CONTRAST = 96;
const UNIFORM_RADIUS = 2;

/** The speckles that lie where the fate image is one class over (2·UNIFORM_RADIUS + 1)² pixels. */
function inUniformRegions(speckles, fateImage) {
  const { data, width, height } = fateImage;
  const at = (x, y) => data.readUInt32LE((y * width + x) * 4);
  return speckles.filter(([x, y]) => {
    for (let dy = -UNIFORM_RADIUS; dy <= UNIFORM_RADIUS; dy++) {
      for (let dx = -UNIFORM_RADIUS; dx <= UNIFORM_RADIUS; dx++) {
        const nx = Math.min(width - 1, Math.max(0, x + dx));
        const ny = Math.min(height - 1, Math.max(0, y + dy));
        if (at(nx, ny) !== at(x, y)) return false;
      }
    }
    return true;
  });
}

describe('hard cases render without broken pixels or speckles', () => {
  const context = usePage();
  const qualities = ['seed', 'default'];
  // Moving cameras need the static camera model, which 'seed' does not use.
  const cases = [
    ...Object.keys(HARD_CAMERAS).flatMap((name) => qualities.map((q) => [name, q])),
    ...Object.keys(MOVING_CAMERAS).flatMap((name) => ['default', 'high'].map((q) => [name, q])),
  ];

  it.each(cases)('%s (%s)', async (name, quality) => {
    const options = { ...(HARD_CAMERAS[name] ?? MOVING_CAMERAS[name]), quality };
    const fateImage = await renderInPage(context.page, WIDTH, HEIGHT, { ...options, output: 'fate' });
    fateImage.data = Buffer.from(fateImage.data);
    const fate = scanFate(fateImage);
    expect(fate.broken).toBe(0);
    expect(inUniformRegions(fate.speckles, fateImage)).toEqual([]);
    const color = scanColor(await renderInPage(context.page, WIDTH, HEIGHT, { ...options, time: 5, effects: { stars: false } }), { contrast: SPECKLE_CONTRAST });
    expect(color.broken).toBe(0);
    expect(color.badAlpha).toBe(0);
    expect(inUniformRegions(color.speckles, fateImage)).toEqual([]);
    expect(context.errors).toEqual([]);
  });
});

describe('the photon ring under a 1° field of view', () => {
  const context = usePage();
  // Looking at the top of the shadow's edge from r0 = 20: the disk's lensed
  // image runs across the frame as a bright band some pixels thick. Every
  // column must cross it, with no column dropping out of it.
  const options = (quality) => ({
    quality, time: 5, effects: { stars: false, galaxy: false }, camera: { position: [0, 3.473, 19.696], target: [0, 2.62, 0], fov: 1 },
  });

  it.each(['seed', 'default', 'high'])('is continuous (%s)', async (quality) => {
    const image = await renderInPage(context.page, 192, 108, options(quality));
    const peaks = [];
    for (let x = 0; x < image.width; x++) {
      let peak = 0;
      for (let y = 0; y < image.height; y++) {
        const i = (y * image.width + x) * 4;
        peak = Math.max(peak, 0.2126 * image.data[i] + 0.7152 * image.data[i + 1] + 0.0722 * image.data[i + 2]);
      }
      peaks.push(peak);
    }
    const sorted = [...peaks].sort((a, b) => a - b);
    expect(sorted[Math.floor(sorted.length / 2)]).toBeGreaterThan(60);
    for (let x = 2; x < peaks.length - 2; x++) {
      const around = [peaks[x - 2], peaks[x - 1], peaks[x + 1], peaks[x + 2]].sort((a, b) => a - b);
      expect(peaks[x], `column ${x}`).toBeGreaterThan(0.5 * (around[1] + around[2]) / 2);
    }
  });
});
