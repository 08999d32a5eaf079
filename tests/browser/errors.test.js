// Bad input gets a clear error, never a black canvas: through createBlackHole,
// through <black-hole-view> attributes (a readable message in its box), with
// no WebGL2, and for shader compile errors (numbered source lines).

import { describe, expect, it } from 'vitest';
import { usePage } from './harness.js';

describe('errors', () => {
  const context = usePage('/tests/pages/errors.html');

  it.each([
    [{ quality: 'ultra' }, /RangeError: quality: unknown preset "ultra"/],
    [{ effects: { sparkle: true } }, /RangeError: effects: unknown option "sparkle"/],
    [{ camera: { position: [0, 0, 0.9] } }, /RangeError: camera.position: r = 0.9 is inside the horizon/],
    [{ camera: { position: [0, NaN, 20] } }, /TypeError: camera.position: expected three finite numbers/],
    [{ camera: { fov: 0 } }, /RangeError: camera.fov: must lie in \(0, 180\)/],
    [{ memoryBudget: 0 }, /RangeError: memoryBudget: must lie in \(0, 1048576\), got 0/],
  ])('createBlackHole rejects %j', async (options, message) => {
    expect(await context.page.evaluate((o) => window.tryCreate(o), options)).toMatch(message);
  });

  it('set() rejects bad options and keeps the old ones', async () => {
    const result = await context.page.evaluate(() => {
      const renderer = window.lib.createBlackHole(document.createElement('canvas'), { exposure: 2 });
      let message = '';
      try {
        renderer.set({ exposure: NaN });
      } catch (error) {
        message = error.message;
      }
      const exposure = renderer.options.exposure;
      renderer.dispose();
      return { message, exposure };
    });
    expect(result.message).toMatch(/exposure: expected a finite number/);
    expect(result.exposure).toBe(2);
  });

  it.each([
    [{ distance: 'far' }, /distance="far".*expected a number/],
    [{ quality: 'ultra' }, /unknown preset "ultra"/],
    [{ effects: 'stars glitter' }, /unknown effect "glitter"/],
    [{ distance: '0.5' }, /inside the horizon/],
    [{ 'memory-budget': '-5' }, /memory-budget="-5">: must lie in \(0, 1048576\), got -5/],
  ])('<black-hole-view> shows a readable message for %j', async (attributes, message) => {
    const result = await context.page.evaluate((a) => window.elementMessage(a), attributes);
    expect(result.state).toBe('error');
    expect(result.visible).toBe(true);
    expect(result.message).toMatch(message);
  });

  it('says so when WebGL2 is missing, in an error and in the element’s box', async () => {
    const result = await context.page.evaluate(() => window.withoutWebGL2());
    expect(result.create).toMatch(/WebGLUnavailableError: WebGL2 is not available/);
    expect(result.element.state).toBe('error');
    expect(result.element.message).toMatch(/WebGL2 is not available/);
  });

  it('reports shader compile errors with the offending line numbered', async () => {
    const message = await context.page.evaluate(() => window.compileBroken());
    expect(message).toMatch(/fragment shader compile failed/);
    expect(message).toMatch(/undefinedThing/);
    expect(message).toMatch(/>5\|\s+c = vec4\(undefinedThing\);/);
  });

  it('dispose() frees every GL object it made', async () => {
    const result = await context.page.evaluate(async () => {
      const before = window.liveObjects();
      const renderer = window.lib.createBlackHole(document.createElement('canvas'), { time: 0 });
      await renderer.ready;
      renderer.render();
      renderer.set({ output: 'fate' });
      await renderer.ready;
      renderer.render();
      const during = window.liveObjects();
      renderer.dispose();
      return { before, during, after: window.liveObjects() };
    });
    // Cached: the split colour frame's four programs and the 'fate' output's one; and the disk texture's bake program.
    expect(result.during.Program - result.before.Program).toBe(6);
    expect(result.after).toEqual(result.before);
  });
});
