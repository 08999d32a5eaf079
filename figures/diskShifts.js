// Figure: the disk's g in its two parts (article §6). Round the inner edge,
// against the gas's azimuth (0° where it moves straight at the camera's side
// of the sky, as in the disk map): the gravitational factor (flat), the
// Doppler factor, and their product g. The title gives the brightness
// contrast, (g_max/g_min)³, for the inclination of the disk-map figure.
// Data: figures/diskShiftsData.js.

import { SHIFT_RADIUS, shiftCurves } from './diskShiftsData.js';
import { pathData, svgEl } from './svg.js';

const W = 560;
const H = 300;
const M = { left: 56, right: 16, top: 16, bottom: 44 };
const G_RANGE = [0.3, 1.8];
const PARTS = [
  { key: 'gravitational', label: 'gravitational', color: '#b58cff' },
  { key: 'doppler', label: 'Doppler', color: '#ff8a5c' },
  { key: 'g', label: 'g, their product', color: '#ffffff' },
];

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'disk-shifts-title', class: 'figure-svg disk-shifts' });
  const title = svgEl('title', { id: 'disk-shifts-title' }, svg);
  const x = (deg) => M.left + (deg / 360) * (W - M.left - M.right);
  const y = (g) => H - M.bottom - ((g - G_RANGE[0]) / (G_RANGE[1] - G_RANGE[0])) * (H - M.top - M.bottom);
  const axes = svgEl('g', { class: 'axes' }, svg);
  for (const g of [0.4, 0.6, 0.8, 1, 1.2, 1.4, 1.6]) {
    svgEl('line', { x1: M.left, x2: W - M.right, y1: y(g), y2: y(g), class: g === 1 ? 'grid unit' : 'grid' }, axes);
    svgEl('text', { x: M.left - 8, y: y(g) + 4, 'text-anchor': 'end' }, axes).textContent = g.toFixed(1);
  }
  for (const d of [0, 90, 180, 270, 360]) {
    svgEl('text', { x: x(d), y: H - M.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = `${d}°`;
  }
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 8, 'text-anchor': 'middle' }, axes).textContent = `azimuth round the disk’s inner edge (r = ${SHIFT_RADIUS})`;
  const curves = svgEl('g', {}, svg);
  element.replaceChildren(svg);
  let shown = null;
  function update(next) {
    if (next.inclination === shown) return;
    shown = next.inclination;
    const data = shiftCurves(next.inclination);
    curves.replaceChildren();
    for (const part of PARTS) {
      svgEl('path', { d: pathData(data.points.map((p) => [x(p.degrees), y(p[part.key])])), class: 'curve', stroke: part.color, 'data-part': part.key }, curves);
    }
    // A legend in the top-left corner, which no curve reaches (every factor there is below 1).
    // One <text> of lines in em, so the spacing follows the labels' size on a phone.
    const legend = svgEl('text', { x: M.left + 8, y: M.top + 4, class: 'curve-label legend' }, curves);
    for (const part of PARTS) svgEl('tspan', { x: M.left + 8, dy: '1.3em', fill: part.color }, legend).textContent = `— ${part.label}`;
    const gs = data.points.map((p) => p.g);
    title.textContent =
      `The disk’s g at its inner edge seen at inclination ${next.inclination}°: gravitational factor ${data.points[0].gravitational.toFixed(3)} all round, ` +
      `Doppler factor from ${Math.min(...data.points.map((p) => p.doppler)).toFixed(2)} to ${Math.max(...data.points.map((p) => p.doppler)).toFixed(2)}, ` +
      `g from ${Math.min(...gs).toFixed(2)} to ${Math.max(...gs).toFixed(2)}: the approaching side ${data.contrast.toFixed(1)}× brighter with g³ (${data.bolometric.toFixed(0)}× with g⁴)`;
    svg.dataset.contrast = data.contrast.toFixed(6);
  }
  update(state);
  return {
    update,
    destroy() {
      svg.remove();
    },
  };
}
