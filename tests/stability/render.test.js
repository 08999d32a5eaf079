// The stability suite in the browser: each hard case rendered small in
// headless Chromium (float32 on SwiftShader), every pixel scanned. No pixel
// may be broken (NaN or infinite: white in the fate view, magenta in colour),
// and no pixel may stand alone against all its neighbours where the physics is
// continuous: anywhere the fate view is uniform over the surrounding 5×5
// pixels. (At class boundaries, above all on the photon ring, the images of
// higher order are thinner than a pixel and neighbouring rays really differ.)

import { describe, expect, it } from 'vitest';
import { renderInPage, usePage } from '../browser/harness.js';
import { HARD_CAMERAS, INSIDE_CAMERAS, KERR_CAMERAS, MOVING_CAMERAS } from './cases.js';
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
    // Inside the horizon: the plane presets' march (the Verlet one is refused there), as for the other moving cameras.
    ...Object.keys(INSIDE_CAMERAS).flatMap((name) => ['default', 'high'].map((q) => [name, q])),
    // The Kerr march is the plane presets' (no 'seed'): its cheapest and its default.
    ...Object.keys(KERR_CAMERAS).flatMap((name) => ['draft', 'default'].map((q) => [name, q])),
  ];

  it.each(cases)('%s (%s)', async (name, quality) => {
    const options = { ...(HARD_CAMERAS[name] ?? MOVING_CAMERAS[name] ?? INSIDE_CAMERAS[name] ?? KERR_CAMERAS[name]), quality };
    const fateImage = await renderInPage(context.page, WIDTH, HEIGHT, { ...options, output: 'fate' });
    fateImage.data = Buffer.from(fateImage.data);
    const fate = scanFate(fateImage);
    expect(fate.broken).toBe(0);
    if (name in INSIDE_CAMERAS) expect(fate.counts.undecided, 'an undecided ray inside').toBe(0);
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

describe('the photon ring’s thinner images, antialiased', () => {
  const context = usePage();
  // The same 1° view of the top of the shadow's edge. Along its middle column
  // the CPU twin finds the disk's images at rows 60.45–71.48 (the first),
  // 79.77–80.21 (the second, 0.44 pixel) and 80.57–80.59 (the third, 0.02
  // pixel) of 108, the horizon from 80.60: each image lies a fixed fraction of
  // a pixel above the shadow's edge, which curves down by two rows towards the
  // sides. With one ray per pixel no pixel centre meets the second image; with
  // antialiasing every column must show it, and, drawn ten times taller (1080
  // rows: the third image is 0.2 pixel, 0.1–0.3 pixel above the edge), the third too.
  const options = { quality: 'default', time: 5, effects: { stars: false, galaxy: false }, camera: { position: [0, 3.473, 19.696], target: [0, 2.62, 0], fov: 1 } };
  const luminance = (image, x, y) => {
    const i = (y * image.width + x) * 4;
    return 0.2126 * image.data[i] + 0.7152 * image.data[i + 1] + 0.0722 * image.data[i + 2];
  };
  /** Each column's first row, from the top, whose ray falls into the hole. */
  const shadowEdge = (fate) => Array.from({ length: fate.width }, (_, x) => {
    for (let y = 0; y < fate.height; y++) {
      const i = (y * fate.width + x) * 4;
      if (fate.data[i] === 0 && fate.data[i + 2] === 0) return y;
    }
    return fate.height;
  });
  /**
   * Each column's light among the rows `from`…`to` counted from its shadow
   * edge (negative: above it), summed: an image thinner than a pixel falls
   * across one row or two, as the edge's row rounds.
   */
  const peaks = (image, edge, from, to) => edge.map((e, x) => {
    let sum = 0;
    for (let y = e + from; y <= e + to; y++) sum += luminance(image, x, y);
    return sum;
  });
  const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
  /** As for the first image: no column darker than half its neighbours' (two on each side, the middle two). */
  const expectContinuous = (peaks) => {
    for (let x = 2; x < peaks.length - 2; x++) {
      const around = [peaks[x - 2], peaks[x - 1], peaks[x + 1], peaks[x + 2]].sort((a, b) => a - b);
      expect(peaks[x], `column ${x}`).toBeGreaterThan(0.5 * (around[1] + around[2]) / 2);
    }
  };

  it('shows the second image in every column', async () => {
    const edge = shadowEdge(await renderInPage(context.page, 192, 108, { ...options, output: 'fate' }));
    expect(edge[96]).toBe(81); // the first pixel centre below 80.60
    const plain = peaks(await renderInPage(context.page, 192, 108, options), edge, -2, 0);
    const refined = peaks(await renderInPage(context.page, 192, 108, { ...options, antialias: true }), edge, -2, 0);
    expect(median(plain)).toBeLessThan(5); // missed by one ray per pixel
    expect(median(refined)).toBeGreaterThan(20);
    expectContinuous(refined);
  });

  it('shows the third image in every column, drawn ten times taller', async () => {
    const tall = { ...options, antialias: true };
    const edge = shadowEdge(await renderInPage(context.page, 48, 1080, { ...tall, output: 'fate' }));
    const image = await renderInPage(context.page, 48, 1080, tall);
    const second = peaks(image, edge, -8, -4);
    const gap = peaks(image, edge, -3, -2);
    const third = peaks(image, edge, -1, -1);
    expect(median(second)).toBeGreaterThan(60);
    expect(median(gap)).toBeLessThan(0.5 * median(third)); // a separate image, not the second's tail
    expect(median(third)).toBeGreaterThan(10);
    expectContinuous(third);
  });
});
