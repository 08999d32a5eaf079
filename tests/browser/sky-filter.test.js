// Every pixel a cone: the light of a star field near the shadow's edge, where one pixel sees
// degrees of sky, against the same field far from it and against the same frames supersampled
// 4×4, with the camera turning 0.05° a frame (the measure of the flicker that one ray a pixel
// shows there: the starlight just outside the shadow flickered 2.9× as much as far from it).
//
// The field: 20 000 stars of magnitude 6.5 spread at random over the sky (a list of the user's
// kind, so that every star is alike and none saturates), the tonemap off, pixels read as linear
// luminance. A pixel's value is the light it collects (a point star's pixels sum to its flux × μ),
// so the 4×4 frame is summed into each pixel, not averaged. Lensing keeps surface brightness
// (Liouville), so such a field's light over any patch of the screen is its mean radiance times
// the patch's solid angle however the lens maps it: the exact light of a ring, to the field's own
// Poisson scatter (a few stars in a thousand there).

import { afterAll, describe, expect, it } from 'vitest';
import { usePage, renderInPage } from './harness.js';
import { luminance, srgbDecode } from './starSpots.js';
import { pixelSolidAngle } from '../../src/physics/footprint.js';
import { starFlux } from '../../src/physics/skyFrame.js';
import { shadowAngularRadius } from '../../src/physics/shadow.js';

const [W, H, FOV, R0, FRAMES, SS] = [320, 180, 30, 20, 4, 4];
const MAGNITUDE = 6.5;
const COUNT = 20000;
const tanHalf = Math.tan((FOV * Math.PI) / 360);

function field() {
  let seed = 7;
  const next = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
  return Array.from({ length: COUNT }, () => {
    const z = 2 * next() - 1;
    const phi = 2 * Math.PI * next();
    const rho = Math.sqrt(1 - z * z);
    return { direction: [rho * Math.cos(phi), z, rho * Math.sin(phi)], magnitude: MAGNITUDE, temperature: 6500 };
  });
}

const frameOptions = (stars, k) => {
  const a = (k * 0.05 * Math.PI) / 180;
  return { time: 0, effects: { disk: false, galaxy: false, tonemap: false }, camera: { position: [R0 * Math.sin(a), 0, R0 * Math.cos(a)], target: [0, 0, 0], up: [0, 1, 0], fov: FOV }, sky: { stars } };
};

describe('a star field near the shadow', () => {
  const context = usePage();
  afterAll(() => expect(context.errors).toEqual([]));

  it('neither flickers nor loses light just outside the shadow, as the camera turns', async () => {
    const stars = field();
    const shadow = Math.tan(shadowAngularRadius(R0)) / ((2 * tanHalf) / H);
    const ring = (lo, hi) => {
      const pixels = [];
      for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) if (Math.hypot(x + 0.5 - W / 2, y + 0.5 - H / 2) / shadow >= lo && Math.hypot(x + 0.5 - W / 2, y + 0.5 - H / 2) / shadow < hi) pixels.push(y * W + x);
      return pixels;
    };
    const near = ring(1.02, 1.2);
    const far = ring(2, 3);
    const sum = (image, pixels) => pixels.reduce((s, i) => s + image[i], 0);
    const distance = (image, reference, pixels) => pixels.reduce((s, i) => s + Math.abs(image[i] - reference[i]), 0) / sum(reference, pixels);
    const summed = (fine) => {
      const out = new Float64Array(W * H);
      for (let y = 0; y < H * SS; y++) for (let x = 0; x < W * SS; x++) out[Math.floor(y / SS) * W + Math.floor(x / SS)] += fine[y * W * SS + x];
      return out;
    };
    const rows = [];
    for (let k = 0; k < FRAMES; k++) {
      const one = luminance(await renderInPage(context.page, W, H, frameOptions(stars, k)));
      const fine = summed(luminance(await renderInPage(context.page, W * SS, H * SS, frameOptions(stars, k))));
      rows.push({ near: sum(one, near), far: sum(one, far), nearFine: sum(fine, near), farFine: sum(fine, far), distanceNear: distance(one, fine, near), distanceFar: distance(one, fine, far) });
    }
    const column = (key) => rows.map((row) => row[key]);
    const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
    const variation = (xs) => Math.sqrt(mean(xs.map((x) => (x - mean(xs)) ** 2))) / mean(xs);

    // Flicker: the near ring's light varies frame to frame no more than the far ring's (×1.3), nor than the supersampled turn's (×2).
    expect(variation(column('near'))).toBeLessThanOrEqual(1.3 * variation(column('far')));
    expect(variation(column('near'))).toBeLessThanOrEqual(2 * variation(column('nearFine')));
    // Filtering: as close to the supersampled frame near the shadow as far from it.
    expect(mean(column('distanceNear'))).toBeLessThanOrEqual(1.3 * mean(column('distanceFar')));
    // Light kept: the near ring holds the field's exact light, within 5%. (The supersampled frame
    // cannot say it here: at 1280×720 a pixel of that ring collects less than one step of 8 bits.)
    const radiance = (COUNT * starFlux(MAGNITUDE)) / (4 * Math.PI);
    const exact = near.reduce((s, i) => s + pixelSolidAngle(W, H, tanHalf, (i % W) + 0.5, Math.floor(i / W) + 0.5), 0) * radiance;
    expect(Math.abs(mean(column('near')) / exact - 1)).toBeLessThanOrEqual(0.05);
  });
});

describe('the disk, a cone’s worth of gas a pixel', () => {
  const context = usePage();
  afterAll(() => expect(context.errors).toEqual([]));

  it('is read averaged over each pixel’s footprint on it, nearer the supersampled frame than one point a pixel', async () => {
    // Far enough, and small enough, that a pixel covers several texels of the disk's finest octave.
    const scene = { time: 4, effects: { stars: false, galaxy: false }, camera: { position: [0, 6, 60], target: [0, 0, 0], fov: 30 } };
    const [w, h] = [160, 90];
    const linear = (image) => {
      const out = new Float64Array(image.width * image.height * 3);
      for (let i = 0; i < out.length; i++) out[i] = srgbDecode(image.data[4 * Math.floor(i / 3) + (i % 3)]);
      return out;
    };
    const filtered = await renderInPage(context.page, w, h, { ...scene, textures: 'filtered' });
    const pointed = await renderInPage(context.page, w, h, { ...scene, passes: 'single', textures: 'procedural' });
    const fine = await renderInPage(context.page, w * SS, h * SS, { ...scene, passes: 'single', textures: 'procedural' });
    expect(filtered.stats.path).toBe('split');
    expect(filtered.stats.programKey).toMatch(/\/filtered/);
    const reference = new Float64Array(w * h * 3);
    const darkest = new Float64Array(w * h).fill(Infinity); // the dimmest of each pixel's 16 samples: an edge has a dark one
    const big = linear(fine);
    for (let y = 0; y < h * SS; y++) {
      for (let x = 0; x < w * SS; x++) {
        const p = Math.floor(y / SS) * w + Math.floor(x / SS);
        for (let c = 0; c < 3; c++) reference[p * 3 + c] += big[(y * w * SS + x) * 3 + c] / (SS * SS);
        darkest[p] = Math.min(darkest[p], big[(y * w * SS + x) * 3] + big[(y * w * SS + x) * 3 + 1]);
      }
    }
    // The gas alone: pixels whose every sample is lit, away from the disk's edges and the shadow's.
    const distance = (image) => {
      const a = linear(image);
      let sum = 0;
      let lit = 0;
      for (let i = 0; i < a.length; i++) {
        if (darkest[Math.floor(i / 3)] < 0.05) continue;
        sum += Math.abs(a[i] - reference[i]);
        lit += reference[i];
      }
      return sum / lit;
    };
    // Measured at 160×90: the footprint average 0.106 of the reference's light from it, one point a pixel
    // 0.134 (at 240×135, where a pixel covers fewer texels, 0.115 and 0.123; at 120×68, 0.105 and 0.160).
    // What is left is the edges' and the density's own nonlinearity (a texture's mean is filtered, not the gas's).
    expect(distance(filtered)).toBeLessThan(0.9 * distance(pointed));
  });
});
