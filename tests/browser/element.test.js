// <black-hole-view>: mouse drag orbits, the wheel zooms, arrow keys turn; the
// camera moves at reduced resolution and refines when it stops; two elements
// on one page keep their own state.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { usePage } from './harness.js';

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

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
    const moving = await context.page.evaluate(() => window.state('one'));
    await context.page.mouse.up();
    await sleep(60);
    const during = await context.page.evaluate(() => window.state('one'));
    expect(moving.azimuth).toBeLessThan(before.azimuth); // dragging right turns the camera left round the hole
    expect(moving.inclination).toBeGreaterThan(before.inclination); // dragging up lowers the camera, as orbit controls do
    expect(during.buffer).toEqual([160, 90]);
    await sleep(400);
    const after = await context.page.evaluate(() => window.state('one'));
    expect(after.buffer).toEqual([320, 180]);
    expect(after.state).toBe('ready');
    const other = await context.page.evaluate(() => window.state('two'));
    expect(other.azimuth).toBe(0); // the second element did not move
    expect(other.distance).toBe(30);
  });

  it('zooms with the wheel and turns with the arrow keys when focused', async () => {
    const before = await context.page.evaluate(() => window.state('two'));
    await context.page.mouse.move(160, 180 + 90);
    await context.page.mouse.wheel({ deltaY: -100 });
    await sleep(30);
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
