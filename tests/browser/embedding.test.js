// A plain HTML page (not built by vite) loads dist/lib/black-hole.js, creates
// two renderers and one <black-hole-view>, renders and reads pixels back.

import { describe, expect, it } from 'vitest';
import * as source from '../../src/index.js';
import { usePage } from './harness.js';

describe('embedding dist/lib/black-hole.js', () => {
  const context = usePage('/tests/pages/embed.html');

  it('renders with two renderers and an element on one page', async () => {
    const result = await context.page.evaluate(() => window.runEmbedding());
    expect(context.errors).toEqual([]);
    expect(result.a).toMatchObject({ width: 64, height: 36 });
    expect(result.b).toMatchObject({ width: 48, height: 48 });
    expect(result.a.lit).toBeGreaterThan(64 * 36 * 0.05);
    expect(result.b.lit).toBeGreaterThan(48 * 48 * 0.5); // the fate view is mostly blue sky
    expect(result.stats.programKey).toMatch(/^default\/static\/color\//);
    expect(result.stats.frameMs).toBeGreaterThan(0);
    expect(result.view.state).toBe('ready');
    expect(result.view.canvas).toEqual([160, 90]); // sized by CSS × pixel-ratio
    expect(result.view.lit).toBeGreaterThan(160 * 90 * 0.05);
  });

  it('exports the same interface as src/index.js', async () => {
    // (A string, so that vitest does not rewrite the page's dynamic import.)
    const names = await context.page.evaluate("import('/dist/lib/black-hole.js').then((m) => Object.keys(m).sort())");
    expect(names).toEqual(Object.keys(source).sort());
    for (const name of ['createBlackHole', 'defineBlackHoleView', 'PRESET_NAMES']) expect(names).toContain(name);
  });
});
