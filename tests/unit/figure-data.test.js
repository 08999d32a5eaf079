// @vitest-environment happy-dom
// The figures' fixed numbers are computed when the page is built and shipped
// as data (figures/baked.js through scripts/figure-data.mjs): the shipped
// values are the physics core's to BAKED_DIGITS, and mounting a figure
// integrates in the page only what the reader's state selects.
import { describe, expect, it, vi } from 'vitest';
import baked from 'virtual:figure-data';
import { BAKED, BAKED_DIGITS } from '../../figures/baked.js';
import { PARAMETERS } from '../../src/page/params.js';

// Every function of the physics core that integrates a ray, counted wherever a figure calls it.
const { calls, counted } = vi.hoisted(() => {
  const calls = { count: 0 };
  const counted = (module, names) => {
    const wrapped = { ...module };
    for (const name of names) {
      wrapped[name] = (...args) => {
        calls.count++;
        return module[name](...args);
      };
    }
    return wrapped;
  };
  return { calls, counted };
});
vi.mock('../../src/physics/integrator.js', async (original) => counted(await original(), ['traceRay', 'marchVerlet']));
vi.mock('../../src/physics/exact.js', async (original) => counted(await original(), ['exactRay', 'deflectionFromInfinity']));
vi.mock('../../src/physics/kerrRay.js', async (original) => counted(await original(), ['traceKerrRay']));
vi.mock('../../src/physics/trace.js', async (original) => counted(await original(), ['traceDirection', 'tracePixel', 'traceImage']));

const FIGURES = import.meta.glob('../../figures/*.js');
const isFigure = (path) => !/Data\.js$|\/(svg|baked)\.js$/.test(path);
const DEFAULT_STATE = { ...Object.fromEntries(PARAMETERS.map((p) => [p.name, p.default])), costs: {} };
/** Rays a figure must trace for the reader's state: the impact figure's slider ray, the side view's rays for the camera's height. */
const INTEGRATED_FOR_STATE = { 'impactParameter.js': 1, 'sideView.js': 'some' };

/** a and b equal to within the rounding to `digits` significant digits, everywhere in them. */
function expectClose(a, b, digits, at = '') {
  if (typeof b === 'number') {
    expect(Math.abs(a - b), at).toBeLessThanOrEqual(Math.abs(b) * 10 ** (1 - digits));
    return;
  }
  if (b === null || typeof b !== 'object') return expect(a, at).toEqual(b);
  expect(Object.keys(a), at).toEqual(Object.keys(b));
  for (const key of Object.keys(b)) expectClose(a[key], b[key], digits, `${at}.${key}`);
}

describe('the figures\' baked data', () => {
  it.each(Object.keys(BAKED))('%s is the physics core\'s, to its digits', (name) => {
    const computed = JSON.parse(JSON.stringify(BAKED[name]()));
    expectClose(baked[name], computed, BAKED_DIGITS, name);
  });

  it('mounting a figure integrates in the page only what the reader\'s state asks for', async () => {
    const figures = Object.keys(FIGURES).filter(isFigure);
    expect(figures.length).toBeGreaterThanOrEqual(15);
    const integrated = {};
    for (const path of figures) {
      const module = await FIGURES[path]();
      const element = document.createElement('div');
      calls.count = 0;
      const figure = module.mount(element, DEFAULT_STATE);
      integrated[path.split('/').at(-1)] = calls.count;
      expect(element.querySelector('svg'), path).not.toBeNull();
      figure.destroy();
    }
    for (const [file, count] of Object.entries(integrated)) {
      const allowed = INTEGRATED_FOR_STATE[file] ?? 0;
      if (allowed === 'some') expect(count, file).toBeGreaterThan(0);
      else expect(count, file).toBe(allowed);
    }
  });
});
