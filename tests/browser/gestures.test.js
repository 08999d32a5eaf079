// The article page (dist/index.html) with real input: a mouse wheel over any
// of its views scrolls the page, Ctrl + wheel zooms the view, a horizontal
// drag orbits and the orbit survives the page's own attribute changes; on a
// phone-sized touch screen a vertical swipe over a view scrolls the page, a
// sideways swipe orbits and a pinch zooms.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { connect, trackProblems } from './harness.js';

// The views hold still (time is fixed or the reader prefers reduced motion),
// so a frame is drawn only when something changes: one SwiftShader frame of a
// few hundred ms would otherwise hold every scroll behind it.
async function openArticle(browser, viewport) {
  const page = await browser.newPage();
  const problems = trackProblems(page);
  await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
  await page.setViewport(viewport);
  await page.goto(`${inject('serverUrl')}/dist/index.html?quality=draft`);
  await page.waitForFunction(() => document.getElementById('hero-view').dataset.state === 'ready', {});
  return { page, problems };
}

/** Resolves once the page has stopped scrolling (a swipe's fling can run on after the finger lifts). */
const scrollSettled = (page) => page.evaluate(() => new Promise((resolve) => {
  let last = window.scrollY;
  let still = 0;
  const check = () => {
    still = window.scrollY === last ? still + 1 : 0;
    last = window.scrollY;
    if (still >= 10) resolve();
    else requestAnimationFrame(check);
  };
  requestAnimationFrame(check);
}));

/** Scrolls view `index` to the middle of the window, waits until it is ready; returns its centre. */
async function bringIntoView(page, index) {
  await scrollSettled(page);
  await page.evaluate((i) => document.querySelectorAll('black-hole-view')[i].scrollIntoView({ block: 'center' }), index);
  await scrollSettled(page);
  await page.waitForFunction((i) => document.querySelectorAll('black-hole-view')[i].dataset.state === 'ready', {}, index);
  return page.evaluate((i) => {
    const r = document.querySelectorAll('black-hole-view')[i].getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2, width: r.width };
  }, index);
}
const orbitOf = (page, index) => page.evaluate((i) => {
  const view = document.querySelectorAll('black-hole-view')[i];
  return { distance: view.distance, inclination: view.inclination, azimuth: view.azimuth, position: view.renderer.options.camera.position };
}, index);
const scrollY = (page) => page.evaluate(() => window.scrollY);
const settled = (page, index) => page.waitForFunction((i) => !document.querySelectorAll('black-hole-view')[i].moving, {}, index);

describe('gestures on the article page', () => {
  let browser;
  beforeAll(async () => {
    browser = await connect();
  });
  afterAll(() => browser?.disconnect());

  it('with a mouse: the wheel scrolls over every view, Ctrl + wheel zooms, a drag orbits and survives attribute changes', async () => {
    const { page, problems } = await openArticle(browser, { width: 1000, height: 800 });
    try {
      const count = await page.evaluate(() => document.querySelectorAll('black-hole-view').length);
      expect(count).toBe(7);
      for (let i = 0; i < count; i++) {
        const at = await bringIntoView(page, i);
        const before = await scrollY(page);
        const orbit = await orbitOf(page, i);
        await page.mouse.move(at.x, at.y);
        await page.mouse.wheel({ deltaY: 150 });
        await page.waitForFunction((y) => window.scrollY > y, {}, before);
        expect((await orbitOf(page, i)).distance).toBe(orbit.distance);
      }

      // Ctrl + wheel zooms the view under the pointer and leaves the page where it is.
      let at = await bringIntoView(page, 0);
      const y0 = await scrollY(page);
      const d0 = (await orbitOf(page, 0)).distance;
      await page.mouse.move(at.x, at.y);
      await page.keyboard.down('Control');
      await page.mouse.wheel({ deltaY: -100 });
      await page.keyboard.up('Control');
      await page.waitForFunction((d) => document.getElementById('hero-view').distance < d, {}, d0);
      expect(await scrollY(page)).toBe(y0);
      await settled(page, 0);

      // A horizontal drag orbits the hero; the page then changes its quality attribute: the orbit stays.
      at = await bringIntoView(page, 0);
      const a0 = (await orbitOf(page, 0)).azimuth;
      await page.mouse.move(at.x, at.y);
      await page.mouse.down();
      await page.mouse.move(at.x + 100, at.y, { steps: 5 });
      await page.mouse.up();
      await settled(page, 0);
      const orbited = await orbitOf(page, 0);
      expect(orbited.azimuth).toBeCloseTo(a0 - 30, 6);
      expect(await page.evaluate(() => location.search)).toContain(`azimuth=${Number(orbited.azimuth.toFixed(2))}`);
      await page.select('select[name="quality"]', 'high');
      expect(await page.$eval('#hero-view', (el) => el.getAttribute('quality'))).toBe('high');
      expect(await orbitOf(page, 0)).toEqual(orbited);

      // The same for the shift section's view, whose effects attribute its switches change.
      const shift = await page.evaluate(() => [...document.querySelectorAll('black-hole-view')].indexOf(document.getElementById('shift-view')));
      at = await bringIntoView(page, shift);
      await page.mouse.move(at.x, at.y);
      await page.mouse.down();
      await page.mouse.move(at.x - 60, at.y, { steps: 4 });
      await page.mouse.up();
      await settled(page, shift);
      const shiftOrbit = await orbitOf(page, shift);
      expect(shiftOrbit.azimuth).toBeCloseTo(18, 6);
      await page.click('input[name="doppler"]');
      expect(await page.$eval('#shift-view', (el) => el.getAttribute('effects'))).toBe('-doppler');
      expect(await orbitOf(page, shift)).toEqual(shiftOrbit);
      expect(problems).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('on a phone: a vertical swipe over a view scrolls the page, a sideways swipe orbits, a pinch zooms', async () => {
    const { page, problems } = await openArticle(browser, { width: 390, height: 844, isMobile: true, hasTouch: true, deviceScaleFactor: 1 });
    // Real touch events (CDP Input.dispatchTouchEvent): the browser decides what pans, as on a phone.
    const swipe = async (x, y, dx, dy) => {
      const finger = await page.touchscreen.touchStart(x, y);
      for (let k = 1; k <= 10; k++) await finger.move(x + (dx * k) / 10, y + (dy * k) / 10);
      await finger.end();
    };
    try {
      const count = await page.evaluate(() => document.querySelectorAll('black-hole-view').length);
      for (let i = 0; i < count; i++) {
        const at = await bringIntoView(page, i);
        const before = await scrollY(page);
        const orbit = await orbitOf(page, i);
        await swipe(at.x, at.y, 0, -100); // the finger moves up: the page scrolls down
        await page.waitForFunction((y) => window.scrollY > y + 40, {}, before);
        expect(await orbitOf(page, i)).toEqual(orbit);
      }

      let at = await bringIntoView(page, 0);
      const before = await orbitOf(page, 0);
      const y0 = await scrollY(page);
      await swipe(at.x, at.y, -100, 0); // the finger moves left
      await settled(page, 0);
      const after = await orbitOf(page, 0);
      expect(after.azimuth).toBeGreaterThan(before.azimuth + 10); // dragging left turns the camera right round the hole
      expect(await scrollY(page)).toBe(y0);

      at = await bringIntoView(page, 0);
      const a = await page.touchscreen.touchStart(at.x - 20, at.y);
      const b = await page.touchscreen.touchStart(at.x + 20, at.y);
      for (let k = 1; k <= 10; k++) {
        await a.move(at.x - 20 - 5 * k, at.y);
        await b.move(at.x + 20 + 5 * k, at.y);
      }
      await a.end();
      await b.end();
      await settled(page, 0);
      expect((await orbitOf(page, 0)).distance).toBeLessThan(after.distance * 0.5); // fingers 40 → 140 px apart
      expect(await page.evaluate(() => window.visualViewport.scale)).toBe(1); // the page itself did not zoom
      expect(problems).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
