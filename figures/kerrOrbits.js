// Figure: where things are round a spinning hole (article §9), against its
// spin (negative: turning against the disk): the horizon, the circular
// photon orbits and the innermost stable circular orbits, for gas and light
// moving with the disk's gas (thick) and against it (thin); the page's spin
// marked, its radii read off. Data: figures/kerrOrbitsData.js.

import { orbitCurves, orbitRadii } from './kerrOrbitsData.js';
import { pathData, svgEl } from './svg.js';

const W = 560;
const H = 380;
// The legend goes under the axis (on a phone its letters are too large for any gap between the curves).
const M = { left: 48, right: 16, top: 16, bottom: 84 };
const R_MAX = 5;
const CURVES = {
  iscoWith: { color: '#ff8a5c', thick: true },
  iscoAgainst: { color: '#ff8a5c', thick: false },
  photonWith: { color: '#ffd27a', thick: true },
  photonAgainst: { color: '#ffd27a', thick: false },
  horizon: { color: '#9aa7b8', thick: true },
};
const KEY = [['ISCO', '#ff8a5c'], ['photon orbit', '#ffd27a'], ['horizon', '#9aa7b8']];

export function mount(element, state) {
  const curves = orbitCurves();
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'kerr-orbits-title', class: 'figure-svg kerr-orbits' });
  const title = svgEl('title', { id: 'kerr-orbits-title' }, svg);
  const x = (spin) => M.left + ((spin + 1) / 2) * (W - M.left - M.right);
  const y = (r) => H - M.bottom - (r / R_MAX) * (H - M.top - M.bottom);
  const axes = svgEl('g', { class: 'axes' }, svg);
  for (let r = 0; r <= R_MAX; r++) {
    svgEl('line', { x1: M.left, x2: W - M.right, y1: y(r), y2: y(r), class: 'grid' }, axes);
    svgEl('text', { x: M.left - 8, y: y(r) + 4, 'text-anchor': 'end' }, axes).textContent = String(r);
  }
  for (const s of [-1, -0.5, 0, 0.5, 1]) {
    svgEl('line', { x1: x(s), x2: x(s), y1: M.top, y2: H - M.bottom, class: 'grid' }, axes);
    svgEl('text', { x: x(s), y: H - M.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = s.toFixed(1);
  }
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - M.bottom + 34, 'text-anchor': 'middle' }, axes).textContent = 'spin a/M (negative: against the disk)';
  svgEl('text', { x: 14, y: (M.top + H - M.bottom) / 2, transform: `rotate(-90 14 ${(M.top + H - M.bottom) / 2})`, 'text-anchor': 'middle' }, axes).textContent = 'radius (rs)';
  for (const [key, c] of Object.entries(CURVES)) {
    svgEl('path', { d: pathData(curves[key].map(([s, r]) => [x(s), y(r)])), class: `curve${c.thick ? '' : ' thin'}`, stroke: c.color, 'data-curve': key }, svg);
  }
  const key = svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 28, 'text-anchor': 'middle', class: 'curve-label' }, svg);
  KEY.forEach(([label, color], i) => {
    svgEl('tspan', { fill: color }, key).textContent = `${i ? ' · ' : ''}${label}`;
  });
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 8, 'text-anchor': 'middle', class: 'curve-label' }, svg).textContent = 'solid: with the disk’s gas; dashed: against it';
  const marker = svgEl('line', { y1: M.top, y2: H - M.bottom, class: 'marker' }, svg);
  const dots = Object.fromEntries(Object.keys(CURVES).map((key) => [key, svgEl('circle', { r: 4, fill: CURVES[key].color, 'data-dot': key }, svg)]));
  element.replaceChildren(svg);

  function update(next) {
    const spin = next.spin ?? 0;
    const radii = orbitRadii(spin);
    marker.setAttribute('x1', x(spin));
    marker.setAttribute('x2', x(spin));
    for (const [key, dot] of Object.entries(dots)) {
      dot.setAttribute('cx', x(spin));
      dot.setAttribute('cy', y(radii[key]));
    }
    title.textContent = `Radii round a hole of spin ${spin.toFixed(3)}: horizon ${radii.horizon.toFixed(3)} rs; photon orbit ${radii.photonWith.toFixed(3)} rs with the disk and ${radii.photonAgainst.toFixed(3)} against; ISCO ${radii.iscoWith.toFixed(3)} rs with the disk and ${radii.iscoAgainst.toFixed(3)} against`;
  }
  update(state);
  return {
    update,
    destroy() {
      svg.remove();
    },
    curves,
  };
}
