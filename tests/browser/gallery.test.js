// Many views on one page (tests/pages/gallery.html): every <black-hole-view>
// draws with the page's one WebGL2 context, so a gallery past the browser's
// ~16 live contexts draws every view, each its own frame; and a lost context
// is every view's, said on each and drawn again after the restore, unasked.

import { describe, expect, it } from 'vitest';
import { evaluateLong, usePage } from './harness.js';

describe('a gallery of views on one context', () => {
  const context = usePage('/tests/pages/gallery.html', { viewport: { width: 2400, height: 1200 } });

  it('draws all 24 views at 400×300 with one context, none lost, each its own frame', async () => {
    const views = await evaluateLong(context.page, 'window.makeGallery(24)');
    expect(context.errors).toEqual([]);
    expect(views).toHaveLength(24);
    for (const view of views) {
      expect(view).toMatchObject({ state: 'ready', width: 400, height: 300, lost: false, message: '' });
      expect(view.lit).toBeGreaterThan(0.02); // the disk (or the sky) is in the picture
    }
    expect(await context.page.evaluate(() => window.contextCount())).toBe(1);
    expect(await context.page.evaluate(() => window.ownFrames())).toBe(4); // four scenes, four pictures
    // Within the page's default budget, 256 MiB, at full scale: each view's geometry and sky targets and its
    // picture its own (76 bytes a pixel; one pass, its picture alone; a sliced frame's picture 4 more), the
    // baked textures made once for the page.
    const memory = await context.page.evaluate(() => window.memory());
    expect(memory.budget).toBe(256);
    for (const view of memory.views) {
      expect(view).toMatchObject({ bytes: 400 * 300 * ((view.path === 'split' ? 76 : 4) + (view.sliced ? 4 : 0)), scale: 1 });
    }
    const held = memory.views.reduce((sum, view) => sum + view.bytes, 0);
    expect(memory.bytes).toBe(held + memory.shared);
    expect(memory.shared).toBeGreaterThan(0);
    expect(memory.shared).toBeLessThan(32 * 2 ** 20); // measured: 18 MiB, where each view held its own before
    expect(memory.bytes).toBeLessThanOrEqual(256 * 2 ** 20);
  }, 300000);

  it('draws nothing off screen, and scrolled back shows a change at once from its kept geometry', async () => {
    const result = await evaluateLong(context.page, 'window.outAndBack()');
    expect(result.whileOut).toEqual({ frames: 0, waiting: 0 });
    expect(result).toMatchObject({ kind: 'reshade', geometryPasses: 0, frames: 1 });
  }, 300000);

  it('loses and restores the context with 8 views on the page: every view says so, fires its events, and draws again', async () => {
    const result = await evaluateLong(context.page, 'window.loseAndRestore(8)');
    expect(context.errors).toEqual([]);
    expect(result.events).toEqual({ lost: 8, restored: 8 });
    expect(result.during).toHaveLength(8);
    for (const view of result.during) {
      expect(view.lost).toBe(true);
      expect(view.message).toMatch(/context was lost/);
    }
    for (const view of result.after) {
      expect(view).toMatchObject({ lost: false, message: '' });
      expect(view.lit).toBeGreaterThan(0.02);
    }
  }, 300000);
});
