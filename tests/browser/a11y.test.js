// The article for every reader: axe-core (WCAG 2.1 A and AA rules) finds no
// serious or critical violation once every figure has mounted, every text
// node is drawn in a font the page ships (the same page on every machine),
// and in a browser without WebGL the SVG figures still work, each view says
// why it is empty, and nothing throws.

import { createRequire } from 'node:module';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { connect, trackProblems } from './harness.js';
import { withoutWebGL } from './article.js';
import { SHIPPED, fontsUsed } from './fonts.js';

const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');
const WCAG = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

async function openArticle(browser, { webgl }) {
  const page = await browser.newPage();
  const problems = trackProblems(page);
  if (!webgl) await withoutWebGL(page);
  await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
  await page.setViewport({ width: 1000, height: 800 });
  await page.goto(`${inject('serverUrl')}/dist/index.html?quality=draft`);
  await page.waitForFunction(() => document.getElementById('hero-view').dataset.state === (window.WebGL2RenderingContext && document.createElement('canvas').getContext('webgl2') ? 'ready' : 'error'), {});
  // Every figure mounts when it scrolls into view (the asides' once opened). With WebGL the cost
  // figure is left unmounted: it would spend ~15 s measuring every preset on SwiftShader.
  await page.evaluate(() => document.querySelectorAll('details.aside').forEach((d) => { d.open = true; }));
  const ids = await page.evaluate(() => [...document.querySelectorAll('figure')].filter((f) => f.querySelector('.figure-body')).map((f) => f.id));
  for (const id of ids) {
    if (webgl && id === 'figure-cost') continue;
    await page.evaluate((i) => document.getElementById(i).scrollIntoView({ block: 'center' }), id);
    await page.waitForSelector(`#${id} .figure-body[data-drawn]`, {});
  }
  return { page, problems };
}

describe('the article’s accessibility', () => {
  // One page with WebGL, its figures mounted and drawn, for the two checks that only read it.
  const withWebGL = { browser: null, page: null, problems: null };
  beforeAll(async () => {
    withWebGL.browser = await connect();
    Object.assign(withWebGL, await openArticle(withWebGL.browser, { webgl: true }));
  });
  afterAll(async () => {
    await withWebGL.page?.close();
    await withWebGL.browser?.disconnect();
  });

  it('has no serious or critical WCAG 2.1 A/AA violation (axe-core)', async () => {
    const { page, problems } = withWebGL;
    await page.addScriptTag({ path: AXE });
    const violations = await page.evaluate(async (tags) => {
      const result = await window.axe.run(document, { runOnly: { type: 'tag', values: tags } });
      return result.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.map((n) => n.target.join(' ')) }));
    }, WCAG);
    expect(violations.filter((v) => v.impact === 'serious' || v.impact === 'critical')).toEqual([]);
    expect(problems).toEqual([]);
  });

  it('draws every text node in a font it ships, its figures\' and its views\' too: no system font (tests/browser/fonts.js)', async () => {
    const { page, problems } = withWebGL;
    const used = await fontsUsed(page);
    const families = [...used.keys()];
    expect(families.filter((f) => f.endsWith('(system)')), JSON.stringify(Object.fromEntries(used))).toEqual([]);
    expect(families.filter((f) => !SHIPPED.some((name) => f.startsWith(name)))).toEqual([]);
    for (const name of SHIPPED) expect(families.some((f) => f.startsWith(name)), name).toBe(true);
    // The views' own text (the hero's readout) is among it, in the page's fonts.
    expect(await page.evaluate(() => getComputedStyle(document.getElementById('hero-view').shadowRoot.querySelector('.readout')).fontFamily)).toMatch(/Source Code Pro/);
    expect(problems).toEqual([]);
  });

  it('without WebGL: the figures work, every view explains itself, nothing throws', async () => {
    const browser = await connect();
    const { page, problems } = await openArticle(browser, { webgl: false });
    try {
      const views = await page.evaluate(() => [...document.querySelectorAll('black-hole-view')].map((view) => ({
        state: view.dataset.state,
        message: view.shadowRoot.querySelector('.message').textContent,
        visible: getComputedStyle(view.shadowRoot.querySelector('.message')).display !== 'none',
      })));
      expect(views).toHaveLength(7);
      for (const view of views) {
        expect(view.state).toBe('error');
        expect(view.visible).toBe(true);
        expect(view.message).toMatch(/WebGL2 is not available/);
      }
      // The SVG figures are drawn from the CPU physics and still follow their controls.
      // Every figure body holds its drawing, none of them empty.
      const figures = await page.evaluate(() => [...document.querySelectorAll('figure .figure-body')].map((body) => [...body.querySelectorAll('svg')].map((svg) => svg.outerHTML).join('')));
      expect(figures.filter((svg) => svg === '')).toEqual([]);
      expect(figures.length).toBeGreaterThanOrEqual(12);
      for (const svg of figures) expect(svg).not.toMatch(/NaN|Infinity/);
      const before = await page.$eval('#figure-impact-plot', (el) => el.innerHTML);
      await page.focus('input[name="b"]');
      await page.keyboard.press('ArrowRight');
      expect(await page.$eval('#figure-impact-plot', (el) => el.innerHTML)).not.toBe(before);
      // The live cost figure, once seen (it measures only then), says it cannot measure here.
      await page.evaluate(() => document.getElementById('figure-cost').scrollIntoView({ block: 'center' }));
      await page.waitForFunction(() => /not measurable here/.test(document.getElementById('figure-cost-plot').textContent), {});
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
