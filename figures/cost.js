// Figure: what each preset costs on this device. Bars of frame time per
// preset, measured live (src/page/measureCost.js), the current preset marked.
// The measuring is done by the page; this module only draws what it is given.

import { svgEl } from './svg.js';

const W = 560;
const ROW = 30;
const M = { left: 92, right: 90, top: 8 };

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
    title.textContent = names.length
      ? `Frame time per preset on this device: ${names.map((n) => `${n} ${next.costs[n].ms.toFixed(1)} ms`).join(', ')}`
      : 'Frame time per preset on this device: not measured yet';
    const max = Math.max(1e-9, ...names.map((n) => next.costs[n].ms));
    names.forEach((name, i) => {
      const { ms, source } = next.costs[name];
      const g = svgEl('g', { class: `bar${name === next.quality ? ' current' : ''}`, 'data-preset': name }, svg);
      const y = M.top + i * ROW;
      const width = Math.max(1, ((W - M.left - M.right) * ms) / max);
      svgEl('text', { x: M.left - 8, y: y + 18, 'text-anchor': 'end' }, g).textContent = name;
      svgEl('rect', { x: M.left, y: y + 5, width, height: ROW - 10, rx: 3 }, g);
      svgEl('text', { x: M.left + width + 6, y: y + 18 }, g).textContent = `${ms.toFixed(1)} ms${source === 'gpu timer' ? ' (GPU)' : ''}`;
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
