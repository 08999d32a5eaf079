// The article on a phone (390×844 CSS px, touch): no horizontal scroll,
// wide display math scrolls inside its own box, every figure fits, controls
// are at least 44 px tall and work with a finger, figure labels keep a
// readable size, and no text is under 16 px.

import { describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { connect, trackProblems } from './harness.js';

const MIN_TARGET = 44; // px, a finger's target (WCAG 2.5.5, Apple's and Google's guidelines)
const MIN_TEXT = 16;
const MIN_LABEL = 11.5; // px on screen for an SVG figure's label

describe('the article on a phone', () => {
  it('fits the screen, reads at 16 px and more, and takes a finger', async () => {
    const browser = await connect();
    const page = await browser.newPage();
    const problems = trackProblems(page);
    try {
      await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
      await page.setViewport({ width: 390, height: 844, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
      await page.goto(`${inject('serverUrl')}/dist/index.html?quality=draft`);
      await page.evaluate(() => document.querySelectorAll('details.aside').forEach((d) => { d.open = true; }));
      const ids = await page.evaluate(() => [...document.querySelectorAll('figure .figure-body')].map((b) => b.closest('figure').id).filter((id) => id !== 'figure-cost'));
      for (const id of ids) {
        await page.evaluate((i) => document.getElementById(i).scrollIntoView({ block: 'center' }), id);
        await page.waitForSelector(`#${id} .figure-body svg`, {});
      }
      await page.evaluate(() => document.fonts.ready);
      const layout = await page.evaluate((minText) => {
        const width = window.innerWidth;
        const box = (el) => el.getBoundingClientRect();
        const katex = [...document.querySelectorAll('.katex-display')].map((el) => ({ overflow: getComputedStyle(el).overflowX, right: box(el).right, wide: el.scrollWidth > el.clientWidth }));
        const figures = [...document.querySelectorAll('figure')].map((f) => ({ id: f.id, right: box(f).right, left: box(f).left }));
        const targets = [...document.querySelectorAll('main .controls label.control, .hero ~ * label.control, #controls label.control, main select, main button, main input[type="range"]')]
          .filter((el) => box(el).height > 0)
          .map((el) => ({ what: `${el.tagName.toLowerCase()}${el.name ? `[${el.name}]` : ''} ${el.textContent.trim().slice(0, 30)}`, height: box(el).height }));
        const labels = [...document.querySelectorAll('svg.figure-svg text')].filter((t) => t.textContent.trim() && box(t).width > 0).map((t) => {
          const svg = t.ownerSVGElement;
          return { text: t.textContent.slice(0, 30), px: parseFloat(getComputedStyle(t).fontSize) * svg.getScreenCTM().a };
        });
        // Text a reader reads: every element with its own text, outside formulas and figures' SVG.
        const small = [];
        const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
        for (let node = walker.nextNode(); node; node = walker.nextNode()) {
          const el = node.parentElement;
          if (!node.textContent.trim() || el.closest('.katex, svg, script, style') || box(el).width === 0) continue;
          const size = parseFloat(getComputedStyle(el).fontSize);
          if (size < minText) small.push(`${el.tagName.toLowerCase()}.${el.className}: ${size}px “${node.textContent.trim().slice(0, 30)}”`);
        }
        return { width, scrollWidth: document.documentElement.scrollWidth, katex, figures, targets, labels, small };
      }, MIN_TEXT);
      expect(layout.scrollWidth).toBe(layout.width);
      expect(layout.katex.length).toBeGreaterThan(5);
      for (const k of layout.katex) {
        expect(k.overflow).toBe('auto');
        expect(k.right).toBeLessThanOrEqual(layout.width);
      }
      expect(layout.katex.some((k) => k.wide)).toBe(true); // some formula is wider than a phone: it scrolls in its box
      for (const f of layout.figures) {
        expect(f.left, f.id).toBeGreaterThanOrEqual(0);
        expect(f.right, f.id).toBeLessThanOrEqual(layout.width);
      }
      expect(layout.targets.length).toBeGreaterThan(8);
      expect(layout.targets.filter((t) => t.height < MIN_TARGET)).toEqual([]);
      expect(layout.labels.length).toBeGreaterThan(50);
      expect(layout.labels.filter((l) => l.px < MIN_LABEL)).toEqual([]);
      expect(layout.small).toEqual([]);

      // A finger: a tap on a switch's label toggles it, a drag along a slider moves it.
      await page.evaluate(() => document.querySelector('input[name="doppler"]').closest('label').scrollIntoView({ block: 'center' }));
      const label = await page.$eval('input[name="doppler"]', (el) => { const r = el.closest('label').getBoundingClientRect(); return { x: r.left + 40, y: r.top + r.height / 2 }; });
      await page.touchscreen.tap(label.x, label.y);
      expect(await page.$eval('input[name="doppler"]', (el) => el.checked)).toBe(false);
      await page.evaluate(() => document.querySelector('input[name="v"]').scrollIntoView({ block: 'center' }));
      const slider = await page.$eval('input[name="v"]', (el) => { const r = el.getBoundingClientRect(); return { left: r.left, right: r.right, y: r.top + r.height / 2, value: Number(el.value) }; });
      const finger = await page.touchscreen.touchStart(slider.left + 10, slider.y);
      for (let k = 1; k <= 8; k++) await finger.move(slider.left + 10 + ((slider.right - slider.left - 20) * k) / 8, slider.y);
      await finger.end();
      expect(await page.$eval('input[name="v"]', (el) => Number(el.value))).toBeGreaterThan(slider.value);
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
