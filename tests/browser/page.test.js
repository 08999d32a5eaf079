// The article page as a reader gets it (dist/index.html, built by vite): it
// loads without errors, the renderer's readout names its preset, the URL
// carries the state, and the accuracy and cost figures draw real numbers.

import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { connect, trackProblems } from './harness.js';

describe('the article page', () => {
  it('loads, draws both figures from live numbers, and keeps its state in the URL', async () => {
    const browser = await connect();
    const page = await browser.newPage();
    const problems = trackProblems(page, { warnings: true });
    const origin = inject('serverUrl');
    page.on('request', (request) => {
      if (!request.url().startsWith(origin) && !request.url().startsWith('data:')) problems.push(`outside request: ${request.url()}`);
    });
    try {
      // The views hold still (reduced motion): each draws its frames once, not a turning disk all the test long.
      await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
      await page.setViewport({ width: 900, height: 900 });
      await page.goto(`${origin}/dist/index.html?quality=high`);
      await page.waitForFunction(() => document.getElementById('hero-view').dataset.state === 'ready', {});
      // The readout names the preset the URL asked for.
      await page.waitForFunction(() => document.getElementById('hero-view').shadowRoot.querySelector('[data-field="quality"]').textContent === 'high');
      expect(await page.$eval('select[name="quality"]', (el) => el.value)).toBe('high');

      await page.evaluate(() => document.getElementById('accuracy').scrollIntoView());
      await page.waitForSelector('#figure-accuracy-plot svg path.curve');
      const accuracy = await page.$eval('#figure-accuracy-plot', (el) => ({
        svg: el.innerHTML,
        curves: el.querySelectorAll('path.curve').length,
        presets: [...el.querySelectorAll('.preset')].map((g) => g.dataset.preset),
        current: el.querySelector('.preset.current')?.dataset.preset,
      }));
      expect(accuracy.svg).not.toMatch(/NaN|Infinity/);
      expect(accuracy.curves).toBe(3); // Verlet, the plane march, the Kerr march
      expect(accuracy.presets).toEqual(['seed', 'draft', 'default', 'high', 'reference']);
      expect(accuracy.current).toBe('high');

      await page.evaluate(() => document.getElementById('figure-cost').scrollIntoView());
      await page.waitForFunction(() => document.querySelectorAll('#figure-cost-plot .bar').length === 7, {});
      const cost = await page.$eval('#figure-cost-plot', (el) => ({ svg: el.innerHTML, current: el.querySelector('.bar.current')?.dataset.preset }));
      expect(cost.svg).not.toMatch(/NaN|Infinity/);
      expect(cost.current).toBe('high');

      // Choosing another preset moves the marks, the renderer and the URL.
      await page.select('select[name="quality"]', 'draft');
      expect(await page.evaluate(() => location.search)).toBe('?quality=draft');
      expect(await page.$eval('#hero-view', (el) => el.getAttribute('quality'))).toBe('draft');
      expect(await page.$eval('#figure-accuracy-plot .preset.current', (el) => el.dataset.preset)).toBe('draft');
      await page.select('select[name="quality"]', 'default');
      expect(await page.evaluate(() => location.search)).toBe('');

      // All the math is typeset; the code excerpts are the shader's own text.
      const text = await page.evaluate(() => ({
        tex: document.querySelectorAll('[data-tex]').length,
        typeset: document.querySelectorAll('[data-tex] .katex').length,
        excerpts: [...document.querySelectorAll('[data-excerpt]')].map((el) => el.textContent),
      }));
      expect(text.tex).toBeGreaterThan(20);
      expect(text.typeset).toBe(text.tex);
      expect(text.excerpts.every((code) => code.length > 40 && code.trim().endsWith('}'))).toBe(true);

      // The shift section's switches compile its renderer without them, and go into the URL.
      await page.click('input[name="doppler"]');
      expect(await page.$eval('#shift-view', (el) => el.getAttribute('effects'))).toBe('-doppler');
      expect(await page.evaluate(() => location.search)).toBe('?doppler=0');
      // Each section's renderer compiles only what it shows.
      const keys = await page.evaluate(async () => {
        const views = [...document.querySelectorAll('black-hole-view')];
        for (const view of views) view.scrollIntoView();
        return views.map((view) => view.renderer?.source && view.getAttribute('effects'));
      });
      expect(keys).toContain('none lensing stars galaxy tonemap');
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
