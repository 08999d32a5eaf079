// Golden screenshots of each figure at a fixed size (the live cost figure
// aside: its numbers are timings), and of a few on a phone-sized screen,
// where the labels keep their size (src/page/svgText.js). `npm run test:update` rewrites them; a
// failure writes actual, expected and diff PNGs to tests/output/figures/.

import fs from 'node:fs';
import path from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { connect, throttleIfAsked } from './harness.js';
import { DESKTOP, PHONE, drawFigures, openArticle, FIGURES } from './article.js';
import { ROOT } from './server.js';

const PIXEL_THRESHOLD = 0.1;
const MAX_MISMATCH_FRACTION = 0.005;
const SIZES = [
  { name: 'desktop', viewport: DESKTOP, ids: FIGURES, suffix: '' },
  { name: 'phone', viewport: PHONE, ids: ['figure-impact', 'figure-shadow-size', 'figure-disk-shifts', 'figure-disk-map', 'figure-kerr-orbits', 'figure-kerr-shadow'], suffix: '-phone' },
];
const DIR = path.join(ROOT, 'tests/goldens/figures');
const OUT = path.join(ROOT, 'tests/output/figures');
const UPDATE = process.env.UPDATE_GOLDENS === '1';

describe('figure goldens', () => {
  it.each(SIZES)('match on a $name screen', async ({ viewport, ids, suffix }) => {
    const browser = await connect();
    const page = await browser.newPage();
    try {
      // The figures are SVG drawn by the physics core; the article's live views are WebGL,
      // whose pixels the renderer goldens hold. Without it here, no view compiles a program
      // for shots that do not show one (a page's views cost some seconds of SwiftShader).
      await throttleIfAsked(page);
      await openArticle(page, viewport, '', { webgl: false });
      // Mount every figure first and wait until each says it has drawn the page's state in its
      // own fonts (data-drawn, src/page/main.js), so nothing moves while the shots are taken.
      await drawFigures(page, FIGURES); // all of them: a figure mounting beside a shot would move it
      for (const id of ids) {
        // A clip of whole pixels: the size then depends on the figure alone, not on where a
        // fractional layout above happens to put its top edge.
        const body = await page.$(`#${id} .figure-body`);
        const box = await body.boundingBox();
        const shot = PNG.sync.read(await body.screenshot({ clip: { x: 0, y: 0, width: Math.round(box.width), height: Math.round(box.height) }, captureBeyondViewport: false }));
        const file = path.join(DIR, `${id}${suffix}.png`);
        if (UPDATE) {
          fs.writeFileSync(file, PNG.sync.write(shot));
          continue;
        }
        expect(fs.existsSync(file), `no golden for ${id}: run npm run test:update and look at it`).toBe(true);
        const expected = PNG.sync.read(fs.readFileSync(file));
        expect([shot.width, shot.height], id).toEqual([expected.width, expected.height]);
        const diff = new PNG({ width: shot.width, height: shot.height });
        const mismatched = pixelmatch(shot.data, expected.data, diff.data, shot.width, shot.height, { threshold: PIXEL_THRESHOLD });
        if (mismatched / (shot.width * shot.height) > MAX_MISMATCH_FRACTION) {
          fs.mkdirSync(OUT, { recursive: true });
          for (const [kind, png] of [['actual', shot], ['expected', expected], ['diff', diff]]) fs.writeFileSync(path.join(OUT, `${id}${suffix}-${kind}.png`), PNG.sync.write(png));
        }
        expect(mismatched / (shot.width * shot.height), `${id}: see tests/output/figures/`).toBeLessThanOrEqual(MAX_MISMATCH_FRACTION);
      }
    } finally {
      await page.close();
      await browser.disconnect();
    }
  });
});
