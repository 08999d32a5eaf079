// The article as the browser tests read it: opened once at a given screen,
// its asides open and every figure mounted and drawn (each figure's
// `data-drawn`, set once its fonts are in: src/page/main.js).

import { inject } from 'vitest';

export const DESKTOP = { width: 720, height: 900, deviceScaleFactor: 1 };
export const PHONE = { width: 390, height: 844, deviceScaleFactor: 1, isMobile: true, hasTouch: true };

/** Every figure with a body, but the live cost figure (its numbers are timings). */
export async function figureIds(page) {
  return page.evaluate(() => [...document.querySelectorAll('figure .figure-body')].map((b) => b.closest('figure').id).filter((id) => id !== 'figure-cost'));
}

/** Scrolls each of `ids` into view (they mount when seen) and waits until each has drawn. */
export async function drawFigures(page, ids) {
  for (const id of ids) {
    await page.evaluate((i) => document.getElementById(i).scrollIntoView({ block: 'center' }), id);
    await page.waitForSelector(`#${id} .figure-body[data-drawn]`);
  }
}

/** Makes `page` behave as a browser with WebGL disabled does, from its next navigation on: no context of either kind. */
export async function withoutWebGL(page) {
  await page.evaluateOnNewDocument(() => {
    // A canvas's and an OffscreenCanvas's (the page's shared context is one where the browser has it).
    for (const type of [globalThis.HTMLCanvasElement, globalThis.OffscreenCanvas].filter(Boolean)) {
      const getContext = type.prototype.getContext;
      type.prototype.getContext = function (kind, ...rest) {
        return /webgl/i.test(kind) ? null : getContext.call(this, kind, ...rest);
      };
    }
  });
}

/**
 * Opens the article (`query` appended to its address) at `viewport` with its
 * asides open, its views holding still (reduced motion: each draws once, not
 * a turning disk all the test long); `webgl: false` as without WebGL.
 */
export async function openArticle(page, viewport, query = '', { webgl = true } = {}) {
  if (!webgl) await withoutWebGL(page);
  await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
  await page.setViewport(viewport);
  await page.goto(`${inject('serverUrl')}/dist/index.html${query}`);
  await page.evaluate(() => document.querySelectorAll('details.aside').forEach((d) => { d.open = true; }));
}

/** The article's SVG figures (the live cost figure aside: its numbers are timings), in their order on the page. */
export const FIGURES = ['figure-sphere', 'figure-flat-curved', 'figure-impact', 'figure-shadow-size', 'figure-ray-plane', 'figure-accuracy', 'figure-side', 'figure-wavefronts', 'figure-aberration', 'figure-disk-shifts', 'figure-disk-map', 'figure-shadow-motion', 'figure-horizon', 'figure-kerr-orbits', 'figure-kerr-shadow', 'figure-lensed-star'];
