// <black-hole-view>: mouse drag orbits, the wheel zooms, arrow keys turn; the
// camera moves at reduced resolution and refines when it stops; two elements
// on one page keep their own state.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { usePage } from './harness.js';

describe('<black-hole-view> interaction', () => {
  const context = usePage('/tests/pages/element.html');
  beforeAll(() => context.page.setViewport({ width: 400, height: 400 }));
  afterAll(() => expect(context.errors).toEqual([]));

  it('orbits on drag at half resolution, then refines to full', async () => {
    const before = await context.page.evaluate(() => window.state('one'));
    expect(before.buffer).toEqual([320, 180]);
    await context.page.mouse.move(160, 90);
    await context.page.mouse.down();
    await context.page.mouse.move(200, 70, { steps: 4 });
    // Right after a move the renderer is set to half resolution (checked before the refine timer can run).
    const moving = await context.page.evaluate(() => window.state('one'));
    await context.page.mouse.up();
    expect(moving.moving).toBe(true);
    expect(moving.pixelRatio).toBe(0.5);
    expect(moving.azimuth).toBeLessThan(before.azimuth); // dragging right turns the camera left round the hole
    expect(moving.inclination).toBeGreaterThan(before.inclination); // dragging up lowers the camera, as orbit controls do
    // Once the motion stops it refines to full resolution by itself.
    await context.page.waitForFunction(() => {
      const s = window.state('one');
      return !s.moving && s.pixelRatio === 1 && s.buffer[0] === 320 && s.buffer[1] === 180;
    }, { timeout: 10000 });
    const after = await context.page.evaluate(() => window.state('one'));
    expect(after.state).toBe('ready');
    const other = await context.page.evaluate(() => window.state('two'));
    expect(other.azimuth).toBe(0); // the second element did not move
    expect(other.distance).toBe(30);
  });

  it('zooms with the wheel and turns with the arrow keys when focused', async () => {
    const before = await context.page.evaluate(() => window.state('two'));
    await context.page.mouse.move(160, 180 + 90);
    await context.page.mouse.wheel({ deltaY: -100 });
    await context.page.waitForFunction((d) => window.state('two').distance < d, {}, before.distance);
    const zoomed = await context.page.evaluate(() => window.state('two'));
    expect(zoomed.distance).toBeLessThan(before.distance);
    await context.page.focus('#two');
    await context.page.keyboard.press('ArrowLeft');
    await context.page.keyboard.press('ArrowUp');
    const turned = await context.page.evaluate(() => window.state('two'));
    expect(turned.azimuth).toBeCloseTo(before.azimuth + 5, 9);
    expect(turned.inclination).toBeCloseTo(before.inclination - 5, 9);
    expect(Math.hypot(...turned.position)).toBeCloseTo(turned.distance, 9);
  });
});
