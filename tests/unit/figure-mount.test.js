// @vitest-environment happy-dom
// The figures' shared shape, mount(element, state) → { update, destroy }, in a
// DOM without a browser: they draw SVG with no NaN, and redraw only what changed.
import { describe, expect, it } from 'vitest';
import * as impact from '../../figures/impactParameter.js';
import * as cost from '../../figures/cost.js';
import { FAN } from '../../figures/impactParameterData.js';

describe('figure modules', () => {
  it('the impact figure draws its fan from the build\'s data and traces only the slider’s ray, only when b changes', () => {
    const element = document.createElement('div');
    const figure = impact.mount(element, { b: 1.05 });
    expect(element.querySelectorAll('.fan path').length).toBe(FAN.length);
    expect(figure.integrated).toBe(1);
    figure.update({ b: 1.05, quality: 'high' }); // another figure's parameter changed: nothing to trace
    expect(figure.integrated).toBe(1);
    figure.update({ b: 0.98 });
    expect(figure.integrated).toBe(2);
    expect(element.innerHTML).not.toMatch(/NaN|Infinity/);
    expect(element.querySelector('.readout-line [data-field="fate"]').textContent).toBe('fate: falls in');
    figure.destroy();
    expect(element.children.length).toBe(0);
  });

  it('the cost figure draws the bars it is given and marks the current preset', () => {
    const element = document.createElement('div');
    const figure = cost.mount(element, { quality: 'default', costs: {} });
    expect(element.querySelectorAll('.bar').length).toBe(0);
    figure.update({ quality: 'default', costs: { seed: { ms: 12, stillMs: 12, source: 'frame time' }, default: { ms: 5, stillMs: 0.5, source: 'gpu timer' } } });
    expect([...element.querySelectorAll('.bar')].map((g) => g.getAttribute('data-preset'))).toEqual(['seed', 'default']);
    // Two bars a preset, the camera moving and at rest, to one scale.
    const widths = [...element.querySelectorAll('.bar rect')].map((r) => Number(r.getAttribute('width')));
    expect(widths.length).toBe(4);
    expect(widths[3] / widths[0]).toBeCloseTo(0.5 / 12, 3);
    expect(element.querySelector('title').textContent).toContain('default 5.0 ms moving, 0.5 ms at rest');
    expect(element.querySelector('.bar.current').getAttribute('data-preset')).toBe('default');
    expect(element.innerHTML).not.toMatch(/NaN/);
  });
});
