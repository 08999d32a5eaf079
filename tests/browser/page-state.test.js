// The page's state is a URL, the main renderer's camera included, and a
// reader who prefers reduced motion gets a still disk.

import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { connect } from './harness.js';

describe('the page’s state', () => {
  it('restores the main camera from the URL, writes it back as the reader orbits, and honours reduced motion', async () => {
    const browser = await connect();
    const page = await browser.newPage();
    try {
      await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
      await page.setViewport({ width: 800, height: 700 });
      await page.goto(`${inject('serverUrl')}/dist/index.html?distance=30&elevation=70&azimuth=40`);
      await page.waitForFunction(() => document.getElementById('hero-view').dataset.state === 'ready', {});
      const hero = await page.$eval('#hero-view', (el) => ({ view: { ...el.view }, animated: el.animated, position: el.renderer.options.camera.position }));
      expect(hero.view).toEqual({ distance: 30, inclination: 70, azimuth: 40 });
      expect(Math.hypot(...hero.position)).toBeCloseTo(30, 9);
      expect(hero.animated).toBe(false);
      await page.focus('#hero-view');
      await page.keyboard.press('ArrowLeft');
      expect(await page.evaluate(() => location.search)).toBe('?distance=30&elevation=70&azimuth=45');
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
