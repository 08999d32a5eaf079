// Figure: the shadow's edge of a spinning hole (article §9). Bardeen's
// critical curve, seen from far away at the chosen inclination, for spins
// 0, 0.5, 0.9 and 0.998 (thin), and for the page's spin (thick): the side
// where the hole's surface comes towards us is pushed in and flattened, the
// whole shifted. Data: figures/kerrShadowData.js.

import { shadowEdges } from './kerrShadowData.js';
import { pathData, svgEl } from './svg.js';

const W = 560;
const H = 380;
const M = { left: 48, right: 16, top: 16, bottom: 44 };
// rs, on the sky of a far observer; room on the left, where no edge reaches, for the legend.
const SPAN = { alpha: [-5.4, 4.2], beta: [-3, 3] };
const COLORS = { 0: '#9aa7b8', 0.5: '#7cc7ff', 0.9: '#ffd27a', 0.998: '#ff8a5c' };

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'kerr-shadow-title', class: 'figure-svg kerr-shadow' });
  const title = svgEl('title', { id: 'kerr-shadow-title' }, svg);
  // One scale for both axes, so a circle stays a circle.
  const scale = Math.min((W - M.left - M.right) / (SPAN.alpha[1] - SPAN.alpha[0]), (H - M.top - M.bottom) / (SPAN.beta[1] - SPAN.beta[0]));
  const cx = M.left + -SPAN.alpha[0] * scale;
  const cy = (M.top + H - M.bottom) / 2;
  const x = (alpha) => cx + alpha * scale;
  const y = (beta) => cy - beta * scale;
  const axes = svgEl('g', { class: 'axes' }, svg);
  for (let a = -4; a <= 4; a += 2) {
    if (a === -4) continue; // the legend's corner
    svgEl('line', { x1: x(a), x2: x(a), y1: M.top, y2: H - M.bottom, class: 'grid' }, axes);
    svgEl('text', { x: x(a), y: H - M.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = String(a);
  }
  for (let b = -2; b <= 2; b += 2) {
    svgEl('line', { x1: M.left, x2: W - M.right, y1: y(b), y2: y(b), class: 'grid' }, axes);
    svgEl('text', { x: M.left - 8, y: y(b) + 4, 'text-anchor': 'end' }, axes).textContent = String(b);
  }
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 8, 'text-anchor': 'middle' }, axes).textContent = 'rs across the sky; the gas comes at us on the left';
  const references = svgEl('g', { class: 'references' }, svg);
  const current = svgEl('path', { class: 'curve current-curve', 'data-curve': 'current' }, svg);
  const centre = svgEl('circle', { r: 3.5, class: 'centre' }, svg);
  const legend = svgEl('text', { x: M.left + 6, y: M.top + 4, class: 'curve-label' }, svg);
  element.replaceChildren(svg);

  let drawn = null;
  function update(next) {
    const spin = next.spin ?? 0;
    const inclination = next.kerrInclination ?? 90;
    if (drawn && drawn.spin === spin && drawn.inclination === inclination) return;
    drawn = { spin, inclination };
    const data = shadowEdges(spin, inclination);
    references.replaceChildren();
    legend.replaceChildren();
    for (const edge of data.references) {
      svgEl('path', { d: pathData(edge.points.map((p) => [x(p.alpha), y(p.beta)])), class: 'curve reference-curve', stroke: COLORS[edge.spin], 'data-spin': edge.spin }, references);
      svgEl('tspan', { x: M.left + 6, dy: '1.3em', fill: COLORS[edge.spin] }, legend).textContent = `a/M = ${edge.spin}`;
    }
    svgEl('tspan', { x: M.left + 6, dy: '1.3em', class: 'current-label' }, legend).textContent = `page: ${spin.toFixed(3)}`;
    current.setAttribute('d', pathData(data.current.points.map((p) => [x(p.alpha), y(p.beta)])));
    centre.setAttribute('cx', x(data.current.shift));
    centre.setAttribute('cy', y(0));
    title.textContent = `The shadow's edge seen from far away at ${inclination.toFixed(0)}° inclination: for spin ${spin.toFixed(3)} it spans ${data.current.left.toFixed(2)} to ${data.current.right.toFixed(2)} rs across the sky, its centre shifted by ${data.current.shift.toFixed(2)} rs; thin curves for spins ${data.references.map((e) => e.spin).join(', ')}`;
  }
  update(state);
  return {
    update,
    destroy() {
      svg.remove();
    },
  };
}
