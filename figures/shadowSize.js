// Figure: how large the shadow looks from where the camera is. Log–log: the
// shadow's angular radius against the camera's radius, for the static camera
// (a physical observer hovering there: Synge's exact curve) and for the
// seed's coordinate camera; the hero's camera (r0 = 20) marked on both.
// Numbers from figures/shadowSizeData.js.

import { R_PHOTON } from '../src/physics/constants.js';
import { shadowAngularRadius } from '../src/physics/shadow.js';
import { R0_RANGE, coordinateExcess, shadowCurves } from './shadowSizeData.js';
import { logScale, pathData, svgEl } from './svg.js';

const W = 560;
const H = 320;
const M = { left: 64, right: 16, top: 16, bottom: 44 };
const COLORS = { static: '#7cc7ff', coordinate: '#ff8a5c' };
const LABELS = { static: 'static camera (exact)', coordinate: 'coordinate camera (seed)' };
const MARK = 20;

export function mount(element) {
  const data = shadowCurves();
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'shadow-size-title', class: 'figure-svg' });
  const excess = coordinateExcess(MARK);
  const at = (model) => ({ r0: MARK, degrees: (shadowAngularRadius(MARK, model) * 180) / Math.PI });
  svgEl('title', { id: 'shadow-size-title' }, svg).textContent =
    `Shadow angular radius against camera radius: at r0 = 20 the static camera sees ${at('static').degrees.toFixed(2)}°, ` +
    `the coordinate camera ${(100 * excess).toFixed(1)}% more; both pass 90° at the photon sphere, r0 = 1.5`;
  const x = logScale(R0_RANGE[0], R0_RANGE[1], M.left, W - M.right);
  const y = logScale(0.2, 180, H - M.bottom, M.top);
  const axes = svgEl('g', { class: 'axes' }, svg);
  for (const d of [0.5, 1, 2, 5, 10, 20, 45, 90, 180]) {
    svgEl('line', { x1: M.left, x2: W - M.right, y1: y(d), y2: y(d), class: 'grid' }, axes);
    svgEl('text', { x: M.left - 8, y: y(d) + 4, 'text-anchor': 'end' }, axes).textContent = `${d}°`;
  }
  for (const r of [1.5, 3, 10, 20, 30, 100, 300]) {
    svgEl('line', { x1: x(r), x2: x(r), y1: M.top, y2: H - M.bottom, class: 'grid' }, axes);
    svgEl('text', { x: x(r), y: H - M.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = String(r);
  }
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 8, 'text-anchor': 'middle' }, axes).textContent = 'camera radius r₀ (rs)';
  svgEl('text', { x: 14, y: (M.top + H - M.bottom) / 2, transform: `rotate(-90 14 ${(M.top + H - M.bottom) / 2})`, 'text-anchor': 'middle' }, axes).textContent = 'shadow radius ψ';
  svgEl('line', { x1: x(R_PHOTON), x2: x(R_PHOTON), y1: M.top, y2: H - M.bottom, class: 'photon-line' }, svg);
  for (const [model, points] of Object.entries(data)) {
    svgEl('path', { d: pathData(points.map((p) => [x(p.r0), y(p.degrees)])), class: 'curve', stroke: COLORS[model], 'data-model': model }, svg);
    const p = at(model);
    svgEl('circle', { cx: x(p.r0), cy: y(p.degrees), r: 4, fill: COLORS[model] }, svg);
  }
  svgEl('text', { x: W - M.right - 4, y: y(8), 'text-anchor': 'end', fill: COLORS.static, class: 'curve-label' }, svg).textContent = LABELS.static;
  svgEl('text', { x: x(1.7), y: y(150), fill: COLORS.coordinate, class: 'curve-label' }, svg).textContent = LABELS.coordinate;
  element.replaceChildren(svg);
  return {
    update() {}, // nothing in the page's state changes it
    destroy() {
      svg.remove();
    },
    data,
  };
}
