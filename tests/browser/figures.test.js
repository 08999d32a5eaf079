// Every figure on the page mounts when scrolled into view (the asides'
// figures once the aside is opened), draws SVG with no NaN, has a title for
// its text alternative, and answers its control; each shows its drawing (or
// says it is measuring) in the first animation frame after it mounts.

import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { bentBeamingContrast } from '../../src/physics/bentShift.js';
import { withoutWebGL, FIGURES } from './article.js';
import { connect } from './harness.js';


describe('the page’s figures', () => {
  it('all mount, with finite geometry and a text alternative, and follow their controls', async () => {
    const browser = await connect();
    const page = await browser.newPage();
    const problems = [];
    page.on('pageerror', (error) => problems.push(error.message));
    try {
      // The views hold still (reduced motion): each draws its frames once, not a turning disk all the test long.
      await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
      await page.setViewport({ width: 800, height: 900 });
      await page.goto(`${inject('serverUrl')}/dist/index.html`);
      await page.evaluate(() => document.querySelectorAll('details.aside').forEach((d) => { d.open = true; }));
      for (const id of FIGURES) {
        await page.evaluate((i) => document.getElementById(i).scrollIntoView({ block: 'center' }), id);
        await page.waitForSelector(`#${id} svg`, {});
        const svg = await page.$eval(`#${id} svg`, (el) => ({ html: el.innerHTML, title: el.querySelector('title')?.textContent ?? '' }));
        expect(svg.html, id).not.toMatch(/NaN|Infinity/);
        expect(svg.title.length, id).toBeGreaterThan(20);
        expect(await page.$eval(`#${id} figcaption`, (el) => el.textContent.trim().length), id).toBeGreaterThan(40);
      }
      // The speed slider redraws the wavefront and aberration figures; the camera height the side view; the inclination the disk map and the shift parts.
      const title = (id) => page.$eval(`#${id} svg title`, (el) => el.textContent);
      const set = (name, value) => page.evaluate((n, v) => {
        const input = document.querySelector(`input[name="${n}"]`);
        input.value = String(v);
        input.dispatchEvent(new Event('input'));
      }, name, value);
      await set('v', 0.8);
      expect(await title('figure-wavefronts')).toMatch(/0\.80 c/);
      expect(await title('figure-aberration')).toMatch(/0\.80 c/);
      await set('height', 2.5);
      expect(await title('figure-side')).toMatch(/2\.5 above/);
      await set('inclination', 30);
      expect(await title('figure-disk-map')).toMatch(/inclination 30°/);
      expect(await title('figure-disk-shifts')).toMatch(/inclination 30°/);
      // The prose's contrast number follows the same slider, computed by the physics core.
      expect(await page.$eval('[data-number="map-inclination"]', (el) => el.textContent)).toBe('30');
      expect(await page.$eval('[data-number="contrast-map-straight"]', (el) => el.textContent)).toBe((((1 + 0.5 * Math.sin(Math.PI / 6)) / (1 - 0.5 * Math.sin(Math.PI / 6))) ** 3).toFixed(1));
      expect(await page.$eval('[data-number="contrast-map"]', (el) => el.textContent)).toBe(bentBeamingContrast(3, 30).contrast.toFixed(1));
      expect(await page.evaluate(() => location.search)).toBe('?height=2.5&v=0.8&inclination=30');
      // The hero's spin slider turns the hero's hole and redraws §9's figures; the shadow figure has its own inclination.
      await set('spin', 0.9);
      expect(await title('figure-kerr-orbits')).toMatch(/spin 0\.900: horizon 0\.718 rs/);
      expect(await title('figure-kerr-shadow')).toMatch(/for spin 0\.900/);
      expect(await page.$eval('#hero-view', (el) => el.getAttribute('spin'))).toBe('0.9');
      await set('kerrInclination', 30);
      expect(await title('figure-kerr-shadow')).toMatch(/at 30° inclination: for spin 0\.900/);
      expect(await page.evaluate(() => location.search)).toBe('?spin=0.9&height=2.5&v=0.8&kerrInclination=30&inclination=30');
      // 'seed' knows only a hole at rest: the slider goes off and the hero's spin to 0, the reader's choice kept in the URL.
      await page.select('select[name="quality"]', 'seed');
      expect(await page.$eval('input[name="spin"]', (el) => el.disabled)).toBe(true);
      expect(await page.$eval('#hero-view', (el) => el.getAttribute('spin'))).toBe('0');
      await page.select('select[name="quality"]', 'default');
      expect(await page.$eval('#hero-view', (el) => [el.getAttribute('spin'), el.spin])).toEqual(['0.9', 0.9]);
      await set('spin', 0);
      // The moving camera's buttons: a fall from r = 20 plays, and pauses.
      await page.evaluate(() => document.getElementById('figure-motion-view').scrollIntoView({ block: 'center' }));
      await page.waitForFunction(() => document.getElementById('motion-view').state === 'ready', {});
      await page.click('#motion-controls [data-motion="fall"]');
      await page.waitForFunction(() => document.getElementById('motion-view').distance < 19.9, {});
      expect(await page.$eval('#motion-view', (el) => [el.playing, el.getAttribute('motion'), el.renderer.stats.programKey.includes('+rain')])).toEqual([true, 'fall', true]); // the rain camera's frame (rain.js)
      // The drop from rest at r = 20: it starts at rest, and plays inwards.
      await page.click('#motion-controls [data-motion="drop"]');
      await page.waitForFunction(() => document.getElementById('motion-view').distance < 19.99, {});
      expect(await page.$eval('#motion-view', (el) => [el.playing, el.getAttribute('motion')])).toEqual([true, 'drop']);
      await page.click('#motion-controls [data-motion="pause"]');
      expect(await page.$eval('#motion-view', (el) => el.playing)).toBe(false);
      // Through the horizon: the slider puts the falling camera inside, the plot and the view follow, the button plays on.
      await page.evaluate(() => document.getElementById('figure-horizon').scrollIntoView({ block: 'center' }));
      await set('fallRadius', 0.5);
      expect(await page.$eval('#figure-horizon svg', (el) => el.dataset.radius)).toBe('0.5000');
      expect(await title('figure-horizon')).toMatch(/now at r = 0\.50, 53\.3°/);
      expect(await page.$eval('#horizon-view', (el) => [el.getAttribute('distance'), el.distance])).toEqual(['0.5', 0.5]);
      await page.click('#horizon-controls button[data-radius="1"]'); // a moment of the fall: at the horizon
      expect(await page.$eval('#figure-horizon svg', (el) => el.dataset.radius)).toBe('1.0000');
      await page.click('#horizon-controls button[data-radius="0.5"]');
      expect(await page.$eval('#horizon-view', (el) => el.distance)).toBe(0.5);
      await page.waitForFunction(() => document.getElementById('horizon-view').state === 'ready', {});
      // The button plays the fall on from there to its end; the plot's marker follows it down.
      const ended = page.evaluate(() => new Promise((resolve) => document.getElementById('horizon-view').addEventListener('motion-end', (e) => resolve(e.detail.distance), { once: true })));
      await page.click('#horizon-play');
      expect(await ended).toBeCloseTo(0.05, 9);
      expect(await page.$eval('#horizon-view', (el) => [el.playing, el.renderer.stats.programKey.includes('+rain')])).toEqual([false, true]);
      expect(await page.$eval('#figure-horizon svg', (el) => el.dataset.radius)).toBe('0.0500');
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });

  // No clock: whatever a figure's mount costs, the frame after it must show the figure, not an
  // empty box to be filled later (the fixed numbers are baked at build time: figures/baked.js).
  it('each shows its drawing in the first animation frame after it mounts', async () => {
    const browser = await connect();
    const page = await browser.newPage();
    const problems = [];
    page.on('pageerror', (error) => problems.push(error.message));
    try {
      await withoutWebGL(page); // the views are not what this test is about
      await page.evaluateOnNewDocument(() => {
        // Each figure body's first children (its mount), and what the next frame finds in it.
        window.firstFrames = {};
        new MutationObserver((records) => {
          for (const { target, addedNodes } of records) {
            if (!target.classList?.contains('figure-body') || addedNodes.length === 0 || target.id in window.firstFrames) continue;
            window.firstFrames[target.id] = null;
            requestAnimationFrame(() => {
              const svg = target.querySelector('svg');
              const marks = svg ? svg.querySelectorAll('path[d], circle, rect, polygon, line, text').length : 0;
              window.firstFrames[target.id] = { marks, state: svg?.dataset.state ?? null };
            });
          }
        }).observe(document, { childList: true, subtree: true });
      });
      await page.setViewport({ width: 800, height: 900 });
      await page.goto(`${inject('serverUrl')}/dist/index.html`);
      await page.evaluate(() => document.querySelectorAll('details.aside').forEach((d) => { d.open = true; }));
      for (const id of [...FIGURES, 'figure-cost']) {
        await page.evaluate((i) => document.getElementById(i).scrollIntoView({ block: 'center' }), id);
        const body = await page.$eval(`#${id} .figure-body`, (el) => el.id);
        await page.waitForFunction((b) => window.firstFrames[b], {}, body);
        const first = await page.evaluate((b) => window.firstFrames[b], body);
        if (id === 'figure-cost') expect(['waiting', 'measuring', 'unmeasurable'], id).toContain(first.state); // a measured figure: it says what it is doing
        else expect(first.marks, id).toBeGreaterThan(5);
      }
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
