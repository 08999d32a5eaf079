// A memory budget (src/gl/page/memoryBudget.js): above it the geometry pass
// marches at a reduced internal scale, and the shading passes read its stored
// rays upsampled, interpolated only where the 2×2 stored rays about a pixel
// share one fate, crossing count and image (shaders/gbuffer.glsl): the
// shadow's rim, the disk's edges and the photon ring are marched at full
// resolution and stay sharp. The article at 2560×1440, DPR 2 stays within
// the page's default 256 MiB all the way down the page.

import { describe, expect, it } from 'vitest';
import { evaluateLong, useBrowserPage, usePage } from './harness.js';
import { openArticle } from './article.js';

const FULL = { time: 4, camera: { position: [0, 1.75, 20], fov: 45 } };
const MIB = 2 ** 20;

describe('a frame under a memory budget', () => {
  const context = usePage('/tests/pages/split.html');

  it.each([[0.5, 0], [Math.SQRT1_2 / 2, 0], [0.5, 0.9]])('marches at internal scale %f (spin %f) and is the full frame but for the sky’s and gas’s finest detail', async (scale, spin) => {
    const result = await context.page.evaluate((o, s) => window.scaledAgainstFull(320, 180, o, s), { ...FULL, spin, effects: { stars: false, galaxy: false } }, scale);
    expect(context.errors).toEqual([]);
    expect(result).toMatchObject({ path: 'split', fullScale: 1 });
    expect(result.scale).toBeCloseTo(scale, 6);
    expect(result.held).toBeLessThanOrEqual(result.budget * MIB);
    expect(result.held).toBeLessThan(result.fullHeld);
    // Measured: mean 0.30/255 at 0.5 (0.38 at 0.35; 0.31 at spin 0.9), 1.1% of the pixels over 8/255 (1.6%;
    // 1.1%), all in the lensed gas's fine texture; the same frame drawn at that resolution and enlarged (a plain lower pixel ratio):
    // mean 2.4 (3.1), 10% (12%) over 8/255, the shadow's rim and the ring's images blocky.
    expect(result.difference.mean).toBeLessThan(0.6);
    expect(result.difference.over8).toBeLessThan(0.03 * 320 * 180);
    expect(result.difference.mean).toBeLessThan(0.3 * result.plain.mean);
    expect(result.difference.over8).toBeLessThan(0.3 * result.plain.over8);
  });

  it('keeps the stars points of a screen pixel, their light and their places where the lens is smooth', async () => {
    const result = await context.page.evaluate((o) => window.scaledAgainstFull(320, 180, o, 0.5), { ...FULL, effects: { disk: false, galaxy: false } });
    expect(result.scale).toBe(0.5);
    // Measured: the light in all 0.998 of the full frame's, and as many pixels lit (0.999); enlarged, 4.4 times as many.
    expect(result.light).toBeGreaterThan(0.99);
    expect(result.light).toBeLessThan(1.01);
    expect(Math.abs(result.lit - 1)).toBeLessThan(0.03);
    expect(result.plainLit).toBeGreaterThan(3);
    // Measured: mean 0.11–0.12/255, 0.3% of the pixels over 8/255 (at the shadow's rim); a plain lower pixel ratio
    // spreads each point over two pixels a side: mean 20, 55%.
    expect(result.difference.mean).toBeLessThan(0.3);
    expect(result.difference.over8).toBeLessThan(0.01 * 320 * 180);
    expect(result.difference.mean).toBeLessThan(0.05 * result.plain.mean);
  });

  it('antialiases at the reduced scale as at full scale', async () => {
    const result = await context.page.evaluate((o) => window.scaledAgainstFull(320, 180, o, 0.5), { ...FULL, antialias: true, effects: { stars: false, galaxy: false } });
    expect(result.scale).toBe(0.5);
    // Measured: mean 0.40/255, 1.7% of the pixels over 8/255.
    expect(result.difference.mean).toBeLessThan(0.6);
    expect(result.difference.over8).toBeLessThan(0.03 * 320 * 180);
  });
});

describe('the article at 2560×1440, DPR 2', () => {
  const context = useBrowserPage((page) => openArticle(page, { width: 2560, height: 1440, deviceScaleFactor: 2 })); // its views still: each draws once

  it('holds at most 256 MiB in all, down the whole page: the hero at a reduced scale, views out of sight giving theirs back', async () => {
    const { page, problems } = context;
    // Each time, once every view in sight has started a frame (its targets are made then): the views' own bytes and the page's shared textures.
    const settle = () => evaluateLong(page, `new Promise((resolve) => {
      const check = () => {
        const views = [...document.querySelectorAll('black-hole-view')];
        const seen = views.filter((v) => { const r = v.getBoundingClientRect(); return r.bottom > 0 && r.top < innerHeight && r.width > 0; });
        if (!seen.every((v) => v.renderer && v.renderer.stats.frameKind !== '')) return requestAnimationFrame(check);
        const shared = views.find((v) => v.renderer)?.renderer.stats.sharedBytes ?? 0;
        resolve({
          bytes: shared + views.reduce((sum, v) => sum + (v.renderer?.stats.bytesHeld ?? 0), 0),
          seen: seen.map((v) => ({ id: v.id, scale: v.renderer.stats.internalScale, width: v.renderer.canvas.width })),
        });
      };
      check();
    })`);
    const first = await settle();
    const hero = first.seen.find((v) => v.id === 'hero-view');
    expect(hero.width).toBe(5120);
    expect(hero.scale).toBeLessThan(1);
    expect(first.bytes).toBeLessThanOrEqual(256 * MIB);
    const height = await page.evaluate(() => document.documentElement.scrollHeight);
    let views = 0;
    for (let y = 1440; y < height; y += 1440) {
      await page.evaluate((top) => window.scrollTo(0, top), y);
      const step = await settle();
      views += step.seen.length;
      expect(step.bytes, `scrolled to ${y}`).toBeLessThanOrEqual(256 * MIB);
    }
    expect(views).toBeGreaterThan(3);
    expect(problems).toEqual([]);
  }, 300000);
});
