// Small analytic pixel tests beside the goldens: tiny canvases with an exact
// or physically necessary answer.

import { afterAll, describe, expect, it } from 'vitest';
import { orbitPosition } from '../../src/physics/camera.js';
import { expectedFateImage } from './fate.js';
import { usePage, pixel, renderInPage } from './harness.js';
import { luminance, spot } from './starSpots.js';

const BLACK = [0, 0, 0, 255];

describe('analytic pixels', () => {
  const context = usePage();
  afterAll(() => expect(context.errors).toEqual([]));

  it('the pixel aimed at the hole is black, in colour and in the fate view', async () => {
    const camera = { position: orbitPosition(20, 60, 10), fov: 30 };
    for (const quality of ['seed', 'default']) {
      expect(pixel(await renderInPage(context.page, 1, 1, { camera, quality, time: 0 }), 0, 0)).toEqual(BLACK);
      expect(pixel(await renderInPage(context.page, 1, 1, { camera, quality, output: 'fate' }), 0, 0)).toEqual(BLACK);
    }
  });

  it('a ray far from the hole sees the unlensed sky', async () => {
    // Looking straight away from the hole from r0 = 30, the bending left to do is
    // ≈ 3b³/(8r⁴) < 1e-4 rad, 1/60 of a pixel here; from r0 = 1e4 the shader
    // does not march at all. The two images must be the same sky: every star at the same
    // place and as bright. (A star is a point: a shift of 1/60 pixel moves a bright one's
    // pixels by a few 1/255 on its flanks, so each star is compared as light, not its bytes.)
    // (The coordinate camera, since a static observer's own frame is itself distorted by √(1 − 1/r0).)
    const view = (r0) => ({
      time: 0, exposure: 0.3, effects: { disk: false, galaxy: false, tonemap: false }, camera: { position: [0, 0, r0], target: [0, 0, 2 * r0], fov: 20, model: 'coordinate' },
    });
    const size = 64;
    const near = luminance(await renderInPage(context.page, size, size, view(30)));
    const far = luminance(await renderInPage(context.page, size, size, view(1e4)));
    let stars = 0;
    for (let y = 3; y < size - 3; y++) {
      for (let x = 3; x < size - 3; x++) {
        const v = far[y * size + x];
        if (v < 0.05 || v > 0.9 || [-1, 0, 1].some((dy) => [-1, 0, 1].some((dx) => far[(y + dy) * size + x + dx] > v))) continue;
        const a = spot(far, size, x + 0.5, y + 0.5, 2.5);
        const b = spot(near, size, x + 0.5, y + 0.5, 2.5);
        expect(Math.hypot(a.x - b.x, a.y - b.y)).toBeLessThan(0.05);
        expect(Math.abs(b.total / a.total - 1)).toBeLessThan(0.02); // 8-bit pixels: each flank pixel is ±½ of its last bit
        stars++;
      }
    }
    expect(stars).toBeGreaterThan(3); // there are stars to compare
  });

  it('the fate view of the classic scene has its expected classes where the CPU says', async () => {
    const options = { quality: 'seed', output: 'fate', camera: { position: orbitPosition(20, 85), fov: 45 } };
    const image = await renderInPage(context.page, 33, 19, options);
    const cpu = expectedFateImage(options, 33, 19);
    expect(pixel(image, 16, 9)).toEqual(BLACK); // the shadow's centre
    expect(pixel(image, 0, 0)).toEqual([0, 0, 255, 255]); // sky in the corner
    expect(pixel(image, 6, 9)).toEqual([0, 255, 255, 255]); // the disk beside the hole, seen in front of the sky
    expect(pixel(cpu, 6, 9)).toEqual([0, 255, 255, 255]);
  });

  it('the approaching side of the disk is brighter and bluer, and only with Doppler on', async () => {
    // Gas orbits with angular momentum +y; seen from +z, the left (−x) side comes towards the camera.
    const base = { time: 7, effects: { stars: false, galaxy: false }, camera: { position: orbitPosition(25, 80), fov: 40 } };
    const sides = (image) => {
      const sum = { left: [0, 0, 0], right: [0, 0, 0] };
      for (let y = 0; y < image.height; y++) {
        for (let x = 0; x < image.width; x++) {
          const side = x < image.width / 2 ? 'left' : 'right';
          const p = pixel(image, x, y);
          for (let c = 0; c < 3; c++) sum[side][c] += p[c];
        }
      }
      return sum;
    };
    const withDoppler = sides(await renderInPage(context.page, 96, 54, base));
    const without = sides(await renderInPage(context.page, 96, 54, { ...base, effects: { ...base.effects, doppler: false } }));
    const luminance = (s) => s[0] + s[1] + s[2];
    expect(luminance(withDoppler.left) / luminance(withDoppler.right)).toBeGreaterThan(1.5);
    expect(withDoppler.left[2] / withDoppler.left[0]).toBeGreaterThan(withDoppler.right[2] / withDoppler.right[0]);
    const ratio = luminance(without.left) / luminance(without.right);
    expect(ratio).toBeGreaterThan(0.8);
    expect(ratio).toBeLessThan(1.25);
  });
});
