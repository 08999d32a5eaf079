// Figure: what each preset costs on this device. Per preset two bars of frame
// time, measured live (src/page/measureCost.js): with the camera moving (every
// ray marched) and at rest (the disk turning: re-shaded only), the current
// preset marked. The measuring is done by the page; this module only draws
// what it is given, and says so at once while nothing is in yet: its svg's
// data-state is 'waiting', 'measuring', 'measured' or 'unmeasurable'.

import { svgEl } from './svg.js';

const W = 560;
// Each preset a row: its name and both times on one line (labels keep their
// size on a phone, so they get a line of their own), then the two bars.
const ROW = 58;
const BAR = 11;
const M = { left: 8, right: 8, top: 4 };

export function mount(element, state) {
  const svg = svgEl('svg', { role: 'img', 'aria-labelledby': 'cost-figure-title', class: 'figure-svg' });
  const title = svgEl('title', { id: 'cost-figure-title' }, svg);
  element.replaceChildren(svg);

  function update(next) {
    const names = Object.keys(next.costs ?? {});
    const height = M.top * 2 + Math.max(1, names.length) * ROW;
    svg.setAttribute('viewBox', `0 0 ${W} ${height}`);
    svg.replaceChildren(title);
    svg.dataset.state = next.costError ? 'unmeasurable' : next.costMeasuring ? 'measuring' : names.length ? 'measured' : 'waiting';
    if (next.costError) {
      title.textContent = `Frame time per preset: not measurable here (${next.costError})`;
      svgEl('text', { x: 8, y: M.top + 18, class: 'figure-message' }, svg).textContent = `Not measurable here: ${next.costError}`;
      return;
    }
    const timesOf = (n) => {
      const { ms, stillMs } = next.costs[n];
      return stillMs === undefined ? `${ms.toFixed(1)} ms` : `${ms.toFixed(1)} ms moving, ${stillMs.toFixed(1)} ms at rest`;
    };
    title.textContent = names.length
      ? `Frame time per preset on this device, camera moving and at rest: ${names.map((n) => `${n} ${timesOf(n)}`).join('; ')}`
      : `Frame time per preset on this device: ${next.costMeasuring ? 'measuring' : 'not measured yet'}`;
    if (!names.length) {
      const message = next.costMeasuring ? 'Measuring each preset’s frame time on this device…' : 'Not measured yet: the button below measures each preset on this device.';
      svgEl('text', { x: 8, y: M.top + 18, class: 'figure-message' }, svg).textContent = message;
    }
    const max = Math.max(1e-9, ...names.map((n) => next.costs[n].ms), ...names.map((n) => next.costs[n].stillMs ?? 0));
    const scale = (ms) => Math.max(1, ((W - M.left - M.right) * ms) / max);
    names.forEach((name, i) => {
      const { ms, stillMs, source } = next.costs[name];
      const g = svgEl('g', { class: `bar${name === next.quality ? ' current' : ''}`, 'data-preset': name }, svg);
      const y = M.top + i * ROW;
      const gpu = source === 'gpu timer' ? ' (GPU)' : '';
      svgEl('text', { x: M.left, y: y + 16 }, g).textContent = `${name}: ${timesOf(name)}${gpu}`;
      svgEl('rect', { x: M.left, y: y + 24, width: scale(ms), height: BAR, rx: 3, class: 'moving' }, g);
      if (stillMs !== undefined) svgEl('rect', { x: M.left, y: y + 26 + BAR, width: scale(stillMs), height: BAR, rx: 3, class: 'still' }, g);
    });
  }
  update(state);
  return {
    update,
    destroy() {
      svg.remove();
    },
  };
}
