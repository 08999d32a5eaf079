// The three pages of examples/, loaded as a user would open them: each one
// works (a view ready, the controls drive the renderer, a PNG is saved) with
// no console error, no page error and no failed request.

import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { connect, trackProblems } from './harness.js';

async function open(browser, file) {
  const page = await browser.newPage();
  const problems = trackProblems(page, { warnings: true });
  page.on('requestfailed', (request) => problems.push(`request failed: ${request.url()}`));
  page.on('response', (response) => {
    if (response.status() >= 400) problems.push(`${response.status()}: ${response.url()}`);
  });
  await page.setViewport({ width: 480, height: 700 });
  await page.goto(`${inject('serverUrl')}/examples/${file}`);
  return { page, problems };
}

describe('examples/', () => {
  it('element.html: two views with no code, both ready', async () => {
    const browser = await connect();
    const { page, problems } = await open(browser, 'element.html');
    try {
      await page.waitForFunction(() => [...document.querySelectorAll('black-hole-view')].every((v) => v.state === 'ready'), {});
      expect(await page.$$eval('black-hole-view', (views) => views.map((v) => v.effects))).toEqual(['', '-doppler -beaming']);
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });

  it('controls.html: the page’s own controls drive createBlackHole', async () => {
    const browser = await connect();
    const { page, problems } = await open(browser, 'controls.html');
    try {
      await page.waitForFunction(() => document.body.dataset.state === 'ready', {});
      await page.evaluate(() => {
        const input = document.getElementById('distance');
        input.value = '40';
        input.dispatchEvent(new Event('input', { bubbles: true }));
      });
      await page.click('#doppler');
      // Doppler off is another program: compiled, then named in the status without 'doppler'.
      await page.waitForFunction(() => {
        const text = document.getElementById('status').textContent;
        return text.startsWith('ready: ') && !text.includes('doppler');
      }, {});
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });

  it('still.html: a still view saved as a full-resolution PNG', async () => {
    const browser = await connect();
    const { page, problems } = await open(browser, 'still.html');
    try {
      await page.waitForFunction(() => document.getElementById('view').state === 'ready', {});
      await page.click('#save');
      await page.waitForFunction(() => {
        const img = document.getElementById('preview');
        return !img.hidden && img.complete && img.naturalWidth > 0;
      }, {});
      const saved = await page.evaluate(() => {
        const view = document.getElementById('view');
        const img = document.getElementById('preview');
        return { width: img.naturalWidth, height: img.naturalHeight, canvas: [view.renderer.canvas.width, view.renderer.canvas.height], download: document.getElementById('download').hidden };
      });
      expect([saved.width, saved.height]).toEqual(saved.canvas);
      expect(saved.width).toBe(448); // the view's CSS width (480 − 2 rem of padding) × device pixel ratio 1
      expect(saved.download).toBe(false);
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
