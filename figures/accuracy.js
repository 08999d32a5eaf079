// Figure: what accuracy costs in steps. Log–log: mean steps per ray against
// the worst error of the sky direction, for the seed's Verlet march and for
// RK4 in the ray's plane over a sweep of step factors, with each preset
// marked and the current one ringed, and the Kerr march's sweep at spin
// 0.998 (§9). Numbers from figures/accuracyData.js, computed when the page is built.

import baked from 'virtual:figure-data';
import { logScale, pathData, svgEl } from './svg.js';

const W = 560;
const H = 340;
const M = { left: 64, right: 16, top: 16, bottom: 44 };
const COLORS = { verlet: '#ff8a5c', plane: '#7cc7ff', kerr: '#c9a3ff' };

export function mount(element, state) {
  const data = baked.accuracy; // accuracyCurves(), at build time (figures/baked.js): ~150 ms of rays, most of them the Kerr fan's references
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'accuracy-figure-title', class: 'figure-svg' });
  svgEl('title', { id: 'accuracy-figure-title' }, svg).textContent =
    'Worst sky-direction error against steps per ray, for the Verlet march and for RK4 in the ray’s plane, with the presets marked';
  const all = [...Object.values(data.curves).flatMap((c) => c.points), ...Object.values(data.presets)];
  const x = logScale(8, Math.max(...all.map((p) => p.steps)) * 1.3, M.left, W - M.right);
  const y = logScale(1e-10, 1, H - M.bottom, M.top);
  const axes = svgEl('g', { class: 'axes' }, svg);
  for (let e = -10; e <= 0; e += 2) {
    svgEl('line', { x1: M.left, x2: W - M.right, y1: y(10 ** e), y2: y(10 ** e), class: 'grid' }, axes);
    svgEl('text', { x: M.left - 8, y: y(10 ** e) + 4, 'text-anchor': 'end' }, axes).textContent = `1e${e}`;
  }
  for (const s of [10, 30, 100, 300, 1000]) {
    if (x(s) > W - M.right) continue;
    svgEl('line', { x1: x(s), x2: x(s), y1: M.top, y2: H - M.bottom, class: 'grid' }, axes);
    svgEl('text', { x: x(s), y: H - M.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = String(s);
  }
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 8, 'text-anchor': 'middle' }, axes).textContent = 'mean steps per ray';
  svgEl('text', { x: 14, y: (M.top + H - M.bottom) / 2, transform: `rotate(-90 14 ${(M.top + H - M.bottom) / 2})`, 'text-anchor': 'middle' }, axes).textContent =
    'worst sky error (rad)';
  for (const [method, curve] of Object.entries(data.curves)) {
    svgEl('path', { d: pathData(curve.points.map((p) => [x(p.steps), y(p.error)])), class: 'curve', stroke: COLORS[method] }, svg);
    // The Kerr curve runs just below the plane march's, so its label sits in the empty lower left, in its colour.
    const last = curve.points[0];
    const label = method === 'kerr' ? { x: M.left + 10, y: y(1e-8) } : { x: x(last.steps) + 6, y: y(last.error) - 6 };
    svgEl('text', { ...label, fill: COLORS[method], class: 'curve-label' }, svg).textContent = curve.label;
  }
  const markers = {};
  for (const [name, p] of Object.entries(data.presets)) {
    const g = svgEl('g', { class: 'preset', 'data-preset': name }, svg);
    svgEl('circle', { cx: x(p.steps), cy: y(p.error), r: 4, fill: COLORS[p.method] }, g);
    svgEl('circle', { cx: x(p.steps), cy: y(p.error), r: 9, class: 'current-ring' }, g);
    const nearRight = x(p.steps) > W - M.right - 80; // keep the label inside the frame
    svgEl('text', { x: x(p.steps) + (nearRight ? -10 : 10), y: y(p.error) + (nearRight ? -10 : 14), 'text-anchor': nearRight ? 'end' : 'start' }, g).textContent = name;
    markers[name] = g;
  }
  element.replaceChildren(svg);

  function update(next) {
    for (const [name, g] of Object.entries(markers)) g.classList.toggle('current', name === next.quality);
  }
  update(state);
  return {
    update,
    destroy() {
      svg.remove();
    },
    data,
  };
}
