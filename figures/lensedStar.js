// Figure: a star's light as the camera passes it (article §11). The camera at
// r0 moves sideways so that a star behind the hole passes CLOSEST Einstein
// angles from the axis; its total light (both images, by the exact lens map)
// against the point lens of weak-field lensing, for the camera distance the
// select sets. Far out they coincide; close in the exact map parts from it.
// Data: figures/lensedStarData.js, baked at build time.

import baked from 'virtual:figure-data';
import { CLOSEST, TIMES } from './lensedStarData.js';
import { pathData, svgEl } from './svg.js';

const W = 560;
const H = 300;
const M = { left: 52, right: 16, top: 16, bottom: 44 };
const A_MAX = 4;
const COLORS = { exact: '#7cc7ff', point: '#ffd27a' };

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'lensed-star-title', class: 'figure-svg lensed-star' });
  const title = svgEl('title', { id: 'lensed-star-title' }, svg);
  const x = (t) => M.left + ((t - TIMES[0]) / (TIMES.at(-1) - TIMES[0])) * (W - M.left - M.right);
  const y = (a) => H - M.bottom - (a / A_MAX) * (H - M.top - M.bottom);
  const axes = svgEl('g', { class: 'axes' }, svg);
  for (const a of [0, 1, 2, 3, 4]) {
    svgEl('line', { x1: M.left, x2: W - M.right, y1: y(a), y2: y(a), class: a === 1 ? 'grid unit' : 'grid' }, axes);
    svgEl('text', { x: M.left - 8, y: y(a) + 4, 'text-anchor': 'end' }, axes).textContent = `${a}×`;
  }
  for (const t of [-3, -2, -1, 0, 1, 2, 3]) {
    svgEl('text', { x: x(t), y: H - M.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = String(t);
  }
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 8, 'text-anchor': 'middle' }, axes).textContent = 'camera’s sideways travel, in Einstein angles θE';
  const curves = svgEl('g', {}, svg);
  element.replaceChildren(svg);
  let shown = null;
  function update(next) {
    const r0 = Number(next.lensDistance);
    if (r0 === shown) return;
    shown = r0;
    const curve = baked.lensedStar[r0];
    curves.replaceChildren();
    svgEl('path', { d: pathData(curve.map((p) => [x(p.t), y(p.point)])), class: 'curve', stroke: COLORS.point, 'stroke-dasharray': '6 4', 'data-curve': 'point' }, curves);
    svgEl('path', { d: pathData(curve.map((p) => [x(p.t), y(p.exact)])), class: 'curve', stroke: COLORS.exact, 'data-curve': 'exact' }, curves);
    const legend = svgEl('text', { x: M.left + 8, y: M.top + 4, class: 'curve-label legend' }, curves);
    svgEl('tspan', { x: M.left + 8, dy: '1.3em', fill: COLORS.exact }, legend).textContent = `— exact, from r₀ = ${r0}`;
    svgEl('tspan', { x: M.left + 8, dy: '1.3em', fill: COLORS.point }, legend).textContent = '- - point lens';
    const peak = curve.reduce((best, p) => (p.exact > best.exact ? p : best));
    title.textContent = `A star passing ${CLOSEST} Einstein angles from the axis behind the hole, seen from r0 = ${r0}: ` +
      `its light peaks at ${peak.exact.toFixed(3)}× by the exact lens map, ${peak.point.toFixed(3)}× by the point lens`;
    svg.dataset.peak = peak.exact.toFixed(6);
  }
  update(state);
  return {
    update,
    destroy() {
      svg.remove();
    },
  };
}
