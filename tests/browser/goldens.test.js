// Golden images of fixed scenes, rendered on SwiftShader at a fixed time and
// size. `npm run test:update` rewrites them (never in CI); a failure writes
// actual, expected and diff PNGs to tests/output/.

import fs from 'node:fs';
import path from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { usePage, renderInPage } from './harness.js';
import { GOLDEN_SCENES, GOLDEN_SIZE } from './scenes.js';
import { ROOT } from './server.js';

/** pixelmatch's per-pixel colour distance threshold (YIQ, 0–1). */
const PIXEL_THRESHOLD = 0.1;
/** Share of pixels allowed past that threshold: SwiftShader is deterministic, so this only absorbs driver rounding. */
const MAX_MISMATCH_FRACTION = 0.002;

const GOLDEN_DIR = path.join(ROOT, 'tests/goldens');
const OUTPUT_DIR = path.join(ROOT, 'tests/output');
const UPDATE = process.env.UPDATE_GOLDENS === '1';
if (UPDATE && process.env.CI) throw new Error('UPDATE_GOLDENS is refused in CI: goldens are made by hand and looked at');

const toPng = ({ width, height, data }) => Object.assign(new PNG({ width, height }), { data: Buffer.from(data) });

describe('golden images', () => {
  const context = usePage();

  it.each(Object.keys(GOLDEN_SCENES))('%s', async (name) => {
    // A new renderer for each: the picture a page that embeds it sees first.
    const image = await renderInPage(context.page, GOLDEN_SIZE.width, GOLDEN_SIZE.height, GOLDEN_SCENES[name], { fresh: true });
    expect(context.errors).toEqual([]);
    const file = path.join(GOLDEN_DIR, `${name}.png`);
    if (UPDATE) {
      fs.writeFileSync(file, PNG.sync.write(toPng(image)));
      return;
    }
    expect(fs.existsSync(file), `no golden ${file}: run npm run test:update and look at it`).toBe(true);
    const expected = PNG.sync.read(fs.readFileSync(file));
    expect([expected.width, expected.height]).toEqual([image.width, image.height]);
    const diff = new PNG({ width: image.width, height: image.height });
    const mismatched = pixelmatch(image.data, expected.data, diff.data, image.width, image.height, { threshold: PIXEL_THRESHOLD });
    const fraction = mismatched / (image.width * image.height);
    if (fraction > MAX_MISMATCH_FRACTION) {
      fs.mkdirSync(OUTPUT_DIR, { recursive: true });
      fs.writeFileSync(path.join(OUTPUT_DIR, `${name}-actual.png`), PNG.sync.write(toPng(image)));
      fs.writeFileSync(path.join(OUTPUT_DIR, `${name}-expected.png`), PNG.sync.write(expected));
      fs.writeFileSync(path.join(OUTPUT_DIR, `${name}-diff.png`), PNG.sync.write(diff));
    }
    expect(fraction, `${mismatched} pixels differ; see tests/output/${name}-*.png`).toBeLessThanOrEqual(MAX_MISMATCH_FRACTION);
  });
});
