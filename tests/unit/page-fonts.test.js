// The page's own fonts (scripts/page-fonts.mjs), as the build cut them:
// every character the page's sources hold is drawn by each stack (its family,
// or the symbols face beside it). That no system font draws any of the
// article's text is asked of Chromium in tests/browser/a11y.test.js.

import fs from 'node:fs';
import { describe, expect, it } from 'vitest';
import { STACKS, pageCharacters } from '../../scripts/page-fonts.mjs';

const COVERAGE = new URL('../../node_modules/.cache/page-fonts/coverage.json', import.meta.url);

describe('the page\'s own fonts', () => {
  it('cover every character its sources hold, in every stack', () => {
    expect(fs.existsSync(COVERAGE), 'run `npm run build` first (npm test does): it cuts the fonts').toBe(true);
    const coverage = JSON.parse(fs.readFileSync(COVERAGE, 'utf8'));
    const wanted = pageCharacters();
    expect(wanted.length).toBeGreaterThan(95); // printable ASCII and the page's own
    for (const stack of Object.keys(STACKS)) {
      const has = new Set(coverage[stack]);
      expect(wanted.filter((c) => !has.has(c)).map((c) => String.fromCodePoint(c)), stack).toEqual([]);
    }
  });
});
