// Figure: what each preset costs on this device. Per preset two bars of frame
// time, measured live (src/page/measureCost.js): with the camera moving (every
// ray marched) and at rest (the disk turning: re-shaded only), the current
// preset marked. The measuring is done by the page; this module only draws
// what it is given.

import { svgEl } from './svg.js';

const W = 560;
const ROW = 40;
const BAR = 13;
const M = { left: 92, right: 150, top: 8 };

export function mount(element, state) {
  const svg = svgEl('svg', { role: 'img', 'aria-labelledby': 'cost-figure-title', class: 'figure-svg' });
  const title = svgEl('title', { id: 'cost-figure-title' }, svg);
  element.replaceChildren(svg);

  function update(next) {
    const names = Object.keys(next.costs ?? {});
    const height = M.top * 2 + Math.max(1, names.length) * ROW;
    svg.setAttribute('viewBox', `0 0 ${W} ${height}`);
    svg.replaceChildren(title);
    if (next.costError) {
      title.textContent = `Frame time per preset: not measurable here (${next.costError})`;
      svgEl('text', { x: 8, y: M.top + 18, class: 'figure-message' }, svg).textContent = `Not measurable here: ${next.costError}`;
      return;
    }
    const said = (n) => {
      const { ms, stillMs } = next.costs[n];
      return stillMs === undefined ? `${n} ${ms.toFixed(1)} ms` : `${n} ${ms.toFixed(1)} ms moving, ${stillMs.toFixed(1)} ms at rest`;
    };
    title.textContent = names.length
      ? `Frame time per preset on this device, camera moving and at rest: ${names.map(said).join('; ')}`
      : 'Frame time per preset on this device: not measured yet';
    const max = Math.max(1e-9, ...names.map((n) => next.costs[n].ms), ...names.map((n) => next.costs[n].stillMs ?? 0));
    const scale = (ms) => Math.max(1, ((W - M.left - M.right) * ms) / max);
    names.forEach((name, i) => {
      const { ms, stillMs, source } = next.costs[name];
      const g = svgEl('g', { class: `bar${name === next.quality ? ' current' : ''}`, 'data-preset': name }, svg);
      const y = M.top + i * ROW;
      const gpu = source === 'gpu timer' ? ' (GPU)' : '';
      svgEl('text', { x: M.left - 8, y: y + 22, 'text-anchor': 'end' }, g).textContent = name;
      svgEl('rect', { x: M.left, y: y + 4, width: scale(ms), height: BAR, rx: 3, class: 'moving' }, g);
      svgEl('text', { x: M.left + scale(ms) + 6, y: y + 15 }, g).textContent = `${ms.toFixed(1)} ms moving${gpu}`;
      if (stillMs !== undefined) {
        svgEl('rect', { x: M.left, y: y + 5 + BAR, width: scale(stillMs), height: BAR, rx: 3, class: 'still' }, g);
        svgEl('text', { x: M.left + scale(stillMs) + 6, y: y + 16 + BAR }, g).textContent = `${stillMs.toFixed(1)} ms at rest`;
      }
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
