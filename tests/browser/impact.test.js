// The impact-parameter figure as a reader uses it: dragging the slider's handle with real
// pointer events through bc flips the highlighted ray's fate exactly where
// the physics says (b < bc falls in), the arrow keys step finely near bc,
// and a URL with b restores the same state.

import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { connect } from './harness.js';

const readout = (page) => page.$eval('#figure-impact-plot .readout-line', (el) => Object.fromEntries(
  [...el.querySelectorAll('[data-field]')].map((span) => [span.dataset.field, span.textContent.split(': ')[1]]),
));

describe('the impact-parameter figure', () => {
  it('flips the fate at bc under a dragged handle, steps by keyboard, and restores from the URL', async () => {
    const browser = await connect();
    const page = await browser.newPage();
    const problems = [];
    page.on('pageerror', (error) => problems.push(error.message));
    try {
      // The views hold still (reduced motion): each draws its frames once, not a turning disk all the test long.
      await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
      await page.setViewport({ width: 900, height: 900 });
      await page.goto(`${inject('serverUrl')}/dist/index.html?b=0.97`);
      await page.evaluate(() => document.getElementById('figure-impact').scrollIntoView({ block: 'center' }));
      await page.waitForSelector('#figure-impact-plot .readout-line [data-field="fate"]');
      expect(await readout(page)).toMatchObject({ b: '0.9700', fate: 'falls in' });
      expect(await page.$eval('#figure-impact-plot svg', (svg) => svg.innerHTML)).not.toMatch(/NaN|Infinity/);

      // Drag the thumb from b = 0.97 to past 1.03, one pixel at a time.
      const box = await (await page.$('input[name="b"]')).boundingBox();
      const at = (b) => box.x + 8 + ((b - 0.2) / 2.3) * (box.width - 16); // the thumb's centre travels inside 8 px margins
      await page.mouse.move(at(0.97), box.y + box.height / 2);
      await page.mouse.down();
      const seen = [];
      for (let x = at(0.97); x <= at(1.03); x += 1) {
        await page.mouse.move(x, box.y + box.height / 2);
        seen.push(await readout(page));
      }
      await page.mouse.up();
      const values = seen.map((r) => ({ b: Number(r.b), fate: r.fate }));
      expect(values.some((v) => v.b < 1) && values.some((v) => v.b > 1)).toBe(true);
      for (const v of values) if (v.b !== 1) expect(v.fate, `b/bc = ${v.b}`).toBe(v.b < 1 ? 'falls in' : 'escapes');
      // The wraps grow towards bc from above.
      const above = seen.filter((r) => Number(r.b) > 1).map((r) => Number(r.wraps));
      expect(above[0]).toBeGreaterThan(above.at(-1));

      // Keyboard: fine steps near bc, coarse far from it.
      await page.evaluate(() => {
        const input = document.querySelector('input[name="b"]');
        input.value = '1.01';
        input.dispatchEvent(new Event('input'));
      });
      await page.focus('input[name="b"]');
      await page.keyboard.press('ArrowRight');
      expect((await readout(page)).b).toBe('1.0105');
      await page.evaluate(() => {
        const input = document.querySelector('input[name="b"]');
        input.value = '2';
        input.dispatchEvent(new Event('input'));
      });
      await page.keyboard.press('ArrowLeft');
      expect((await readout(page)).b).toBe('1.9900');
      expect(await page.evaluate(() => location.search)).toBe('?b=1.99');

      // The URL restores it.
      await page.goto(`${inject('serverUrl')}/dist/index.html?b=1.0003`);
      await page.evaluate(() => document.getElementById('figure-impact').scrollIntoView({ block: 'center' }));
      await page.waitForSelector('#figure-impact-plot .readout-line [data-field="fate"]');
      expect(await readout(page)).toMatchObject({ b: '1.0003', fate: 'escapes' });
      expect(await page.$eval('input[name="b"]', (el) => el.value)).toBe('1.0003');
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
