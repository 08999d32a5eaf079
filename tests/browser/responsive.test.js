// The article stays responsive while its hero animates: the element's frame
// budget cuts a frame that costs more than 30 ms into slices, one per
// animation frame, so the GPU (which also draws the page: SwiftShader here,
// a weak laptop's GPU elsewhere) is never held much longer than that, and a
// wheel scroll over the text is applied at once. Measured here side by side
// (1280×800, medians of five, interleaved): one pass with no budget 6.9 s,
// the split frame with no budget 0.41 s, with the 30 ms budget 36 ms.

import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { useBrowserPage } from './harness.js';

/**
 * How long the article may take to show the hero's first frames. Alone that is a few seconds; in the
 * whole suite every view on the page compiles its programs at once, in the one GPU process the other
 * test files also draw in, and one fresh-clone run waited past 100 s. A bound for a hang, not a timing.
 */
const FIRST_FRAMES_LIMIT_MS = 280000;

describe('the article while the hero animates', () => {
  const context = useBrowserPage(async (page) => {
    await page.setViewport({ width: 1280, height: 800 });
    await page.goto(`${inject('serverUrl')}/dist/index.html`);
    await page.waitForFunction(() => document.getElementById('hero-view').dataset.state === 'ready', { timeout: FIRST_FRAMES_LIMIT_MS });
    // Animating: frames keep coming, each sliced to the budget.
    await page.waitForFunction(() => document.getElementById('hero-view').renderer.stats.frames >= 3, { polling: 100, timeout: FIRST_FRAMES_LIMIT_MS });
  }, { timeout: FIRST_FRAMES_LIMIT_MS + 20000 });

  it('scrolls under the wheel within 300 ms (median of five)', async () => {
    const { page, problems } = context;
    const hero = await page.evaluate(() => {
      const view = document.getElementById('hero-view');
      return { animated: view.animated, budget: view.frameBudget, slices: view.renderer.stats.slices, width: view.renderer.stats.width };
    });
    expect(hero.animated).toBe(true);
    expect(hero.budget).toBe(30);
    expect(hero.slices).toBeGreaterThan(1); // a frame here costs more than the budget
    const target = await page.evaluate(() => {
      const text = [...document.querySelectorAll('p')].find((p) => {
        const r = p.getBoundingClientRect();
        return r.top > 0 && r.bottom < innerHeight && r.width > 200;
      });
      const r = text.getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    });
    const times = [];
    for (let i = 0; i < 5; i++) {
      await page.mouse.move(target.x, target.y);
      const before = await page.evaluate(() => window.scrollY);
      const started = Date.now();
      await page.mouse.wheel({ deltaY: 120 });
      await page.waitForFunction((y) => window.scrollY > y, { polling: 5 }, before);
      times.push(Date.now() - started);
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.waitForFunction(() => window.scrollY === 0);
    }
    const median = [...times].sort((a, b) => a - b)[2];
    expect(median, `times ${times.join(', ')} ms`).toBeLessThan(300);
    expect(problems).toEqual([]);
  });

  it('shows, sliced, the frame an unsliced render() draws', async () => {
    const { page } = context;
    const result = await page.evaluate(async () => {
      const view = document.getElementById('hero-view');
      view.setAttribute('time', '3');
      const r = view.renderer;
      // The element stops drawing once the still frame is shown.
      const shown = r.stats.frames;
      await new Promise((resolve) => {
        const check = () => (r.stats.frames > shown && !view.frame ? resolve() : setTimeout(check, 50));
        check();
      });
      const sliced = r.readPixels();
      const slices = r.stats.slices;
      r.render();
      const whole = r.readPixels();
      let differ = 0;
      for (let i = 0; i < whole.data.length; i++) if (whole.data[i] !== sliced.data[i]) differ++;
      view.removeAttribute('time');
      return { differ, slices };
    });
    expect(result.slices).toBeGreaterThan(1);
    expect(result.differ).toBe(0);
  });
});
