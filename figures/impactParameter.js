// Figure: the impact-parameter slider (article §3). Left, photon paths round
// the horizon (solid) and the photon sphere (dashed): a fan drawn once, and
// the slider's ray, re-integrated alone when b changes; rays that fall in are
// red. Right, the effective potential with the ray's 1/b² and its turning point.

import { B_CRIT, R_HORIZON, R_PHOTON } from '../src/physics/constants.js';
import baked from 'virtual:figure-data';
import { PEAK, effectivePotential, photonPath, turningPoint } from './impactParameterData.js';
import { pathData, svgEl } from './svg.js';

const VIEW = 7.5; // half-width of the paths panel, rs
const W = 320;
const PLOT = { left: 360, right: 600, top: 20, bottom: 300, rMax: 8, vMax: 0.2 };

const toPanel = ([x, y]) => [W / 2 + (x / VIEW) * (W / 2), 160 - (y / VIEW) * (W / 2)];
/** The polyline cut to the panel, so no far-away point reaches the SVG. */
function clipped(path) {
  const inside = path.filter(([x, y]) => Math.abs(x) < VIEW * 1.6 && Math.abs(y) < VIEW * 1.6);
  return inside.length > 1 ? pathData(inside.map(toPanel)) : '';
}
const plotX = (r) => PLOT.left + ((r - 1) / (PLOT.rMax - 1)) * (PLOT.right - PLOT.left);
const plotY = (v) => PLOT.bottom - (Math.min(v, PLOT.vMax) / PLOT.vMax) * (PLOT.bottom - PLOT.top);

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: '0 0 620 330', role: 'img', 'aria-labelledby': 'impact-title', class: 'figure-svg impact' });
  svgEl('title', { id: 'impact-title' }, svg).textContent = 'Photon paths around the hole for a fan of impact parameters, the slider’s ray highlighted, and the effective potential';
  const clip = svgEl('clipPath', { id: 'impact-paths-clip' }, svgEl('defs', {}, svg));
  svgEl('rect', { x: 0, y: 0, width: W, height: 330 }, clip);
  const paths = svgEl('g', { 'clip-path': 'url(#impact-paths-clip)' }, svg);
  const fan = svgEl('g', { class: 'fan' }, paths);
  let integrated = 0; // rays traced in the page: one per change of b (the fan is traced at build time, figures/baked.js)
  const trace = (b) => {
    integrated++;
    return photonPath(b);
  };
  for (const ray of baked.impactFan) {
    svgEl('path', { d: clipped(ray.path), class: `ray ${ray.fate === 'falls in' ? 'captured' : 'escaped'}` }, fan);
  }
  const [cx, cy] = toPanel([0, 0]);
  svgEl('circle', { cx, cy, r: (R_HORIZON / VIEW) * (W / 2), class: 'horizon' }, paths);
  svgEl('circle', { cx, cy, r: (R_PHOTON / VIEW) * (W / 2), class: 'photon-sphere' }, paths);
  const highlighted = svgEl('path', { class: 'ray highlighted' }, paths);

  // The potential panel: V(r), its peak at the photon sphere, the ray's 1/b² and turning point.
  const plot = svgEl('g', { class: 'potential' }, svg);
  const curve = [];
  for (let r = 1; r <= PLOT.rMax; r += 0.02) curve.push([plotX(r), plotY(effectivePotential(r))]);
  svgEl('path', { d: pathData(curve), class: 'curve' }, plot);
  svgEl('line', { x1: PLOT.left, x2: PLOT.right, y1: PLOT.bottom, y2: PLOT.bottom, class: 'axis' }, plot);
  svgEl('line', { x1: PLOT.left, x2: PLOT.left, y1: PLOT.top, y2: PLOT.bottom, class: 'axis' }, plot);
  svgEl('circle', { cx: plotX(PEAK.r), cy: plotY(PEAK.V), r: 3, class: 'peak' }, plot);
  svgEl('text', { x: PLOT.right, y: PLOT.bottom + 18, 'text-anchor': 'end' }, plot).textContent = 'r (rs)';
  svgEl('text', { x: plotX(PEAK.r) + 6, y: plotY(PEAK.V) - 6 }, plot).textContent = 'V(r), peak at r = 1.5';
  const level = svgEl('line', { x1: PLOT.left, x2: PLOT.right, class: 'level' }, plot);
  const turn = svgEl('circle', { r: 4, class: 'turn' }, plot);
  const levelLabel = svgEl('text', { x: PLOT.right, 'text-anchor': 'end' }, plot);

  const readout = document.createElement('p');
  readout.className = 'readout-line';
  readout.setAttribute('aria-live', 'polite');
  element.replaceChildren(svg, readout);

  let shown = null;
  function update(next) {
    if (next.b === shown) return; // only the slider's ray depends on the state
    shown = next.b;
    const ray = trace(next.b * B_CRIT);
    highlighted.setAttribute('d', clipped(ray.path));
    highlighted.classList.toggle('captured', ray.fate === 'falls in');
    const y = plotY(1 / (ray.b * ray.b));
    level.setAttribute('y1', y);
    level.setAttribute('y2', y);
    levelLabel.setAttribute('y', y - 5);
    levelLabel.textContent = '1/b²';
    const rt = turningPoint(ray.b);
    turn.setAttribute('visibility', rt && rt <= PLOT.rMax ? 'visible' : 'hidden');
    if (rt) {
      turn.setAttribute('cx', plotX(Math.min(rt, PLOT.rMax)));
      turn.setAttribute('cy', y);
    }
    readout.innerHTML = '';
    for (const [label, value, key] of [
      ['b/bc', (ray.b / B_CRIT).toFixed(4), 'b'],
      ['fate', ray.fate, 'fate'],
      ['wraps', ray.wraps.toFixed(2), 'wraps'],
    ]) {
      const span = document.createElement('span');
      span.dataset.field = key;
      span.textContent = `${label}: ${value}`;
      readout.append(span);
    }
  }
  update(state);
  return {
    update,
    destroy() {
      element.replaceChildren();
    },
    get integrated() {
      return integrated;
    },
  };
}
