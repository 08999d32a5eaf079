// Figure: the shadow a moving camera sees (article §7). Its angular radius
// against the camera's speed straight towards the hole (negative: away), for
// cameras at three radii; the dot on each curve is the speed of a fall from
// rest at infinity, the ring the camera hovering there. Below it, the two
// cameras side by side all the way down to the horizon: hovering, the shadow
// swallows the sky; falling, it tends to a finite cap. Data:
// figures/shadowMotionData.js.

import { ALONG_RANGE, shadowAlongFall, shadowMotionCurves } from './shadowMotionData.js';
import { logScale, pathData, svgEl } from './svg.js';

const W = 560;
const H = 320;
const M = { left: 56, right: 16, top: 16, bottom: 44 };
const COLORS = { 1.2: '#ff8a5c', 3: '#ffd27a', 20: '#7cc7ff' };
/** Both panels' vertical scale: the shadow's radius, 0° to 180°. */
const y = (deg) => H - M.bottom - (deg / 180) * (H - M.top - M.bottom);

/** A panel's axes in `parent`: the radius's grid up the side, `ticks` at x(t) along the bottom labelled `label(t)`, and `title` under them. */
function drawAxes(parent, x, ticks, label, title) {
  const axes = svgEl('g', { class: 'axes' }, parent);
  for (const d of [0, 45, 90, 135, 180]) {
    svgEl('line', { x1: M.left, x2: W - M.right, y1: y(d), y2: y(d), class: 'grid' }, axes);
    svgEl('text', { x: M.left - 8, y: y(d) + 4, 'text-anchor': 'end' }, axes).textContent = `${d}°`;
  }
  for (const t of ticks) {
    svgEl('line', { x1: x(t), x2: x(t), y1: M.top, y2: H - M.bottom, class: 'grid' }, axes);
    svgEl('text', { x: x(t), y: H - M.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = label(t);
  }
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 8, 'text-anchor': 'middle' }, axes).textContent = title;
}

export function mount(element) {
  const data = shadowMotionCurves();
  // One SVG for both panels, the lower one moved down by a panel's height: two SVGs would sit on
  // two line boxes, and the gap between them would follow the page's font metrics.
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${2 * H}`, role: 'img', 'aria-labelledby': 'shadow-motion-title', class: 'figure-svg shadow-motion' });
  const title = svgEl('title', { id: 'shadow-motion-title' }, svg);
  const upper = `Shadow radius against speed towards the hole: ${Object.entries(data).map(([r0, d]) => `from r0 = ${r0}, ${d.rest.toFixed(1)}° hovering and ${d.fall.degrees.toFixed(1)}° falling at ${d.fall.beta.toFixed(2)} c`).join('; ')}`;
  const x = (beta) => M.left + ((beta + 1) / 2) * (W - M.left - M.right);
  drawAxes(svg, x, [-1, -0.5, 0, 0.5, 1], (b) => b.toFixed(1), 'speed towards the hole, β (away < 0 < towards)');
  const legend = svgEl('text', { x: W - M.right - 8, y: M.top + 4, 'text-anchor': 'end', class: 'curve-label' }, svg);
  for (const [r0, d] of Object.entries(data)) {
    svgEl('path', { d: pathData(d.curve.map((p) => [x(p.beta), y(p.degrees)])), class: 'curve', stroke: COLORS[r0], 'data-r0': r0 }, svg);
    svgEl('circle', { cx: x(0), cy: y(d.rest), r: 5, class: 'rest', stroke: COLORS[r0] }, svg);
    svgEl('circle', { cx: x(d.fall.beta), cy: y(d.fall.degrees), r: 4.5, fill: COLORS[r0] }, svg);
    svgEl('tspan', { x: W - M.right - 8, dy: '1.3em', fill: COLORS[r0] }, legend).textContent = `r₀ = ${r0}`;
  }
  const along = alongPanel(shadowAlongFall(), svgEl('g', { class: 'shadow-along', transform: `translate(0, ${H})` }, svg));
  title.textContent = `${upper}. Below: ${along.description}`;
  element.replaceChildren(svg);
  return {
    update() {}, // fixed: the physics alone
    destroy() {
      element.replaceChildren();
    },
    data: { ...data, along: along.data },
  };
}

const ALONG_COLORS = { hovering: '#c9a3ff', falling: '#ffd27a' };

/** The second panel, drawn into `svg` (a group moved below the first): the shadow's radius against r, hovering and falling, down to the horizon. */
function alongPanel(data, svg) {
  const at = (curve, r) => curve.reduce((a, p) => (Math.abs(p.r - r) < Math.abs(a.r - r) ? p : a)).degrees;
  const description = `the shadow's radius along the fall, against the radius: hovering ${at(data.hovering, 1.5).toFixed(0)}° at 1.5 rs, tending to 180° at the horizon; ` +
    `falling from rest far away ${at(data.falling, 1.5).toFixed(1)}° at 1.5 rs, tending to ${data.horizon.toFixed(1)}° at the horizon`;
  const x = logScale(1, ALONG_RANGE.max, W - M.right, M.left); // the fall runs left to right, inwards
  drawAxes(svg, x, [1, 1.5, 3, 10, 30], String, 'radius r (rs), falling inwards to the right');
  svgEl('line', { x1: M.left, x2: W - M.right, y1: y(data.horizon), y2: y(data.horizon), class: 'limit' }, svg);
  svgEl('text', { x: M.left + 8, y: y(data.horizon) - 6, class: 'curve-label' }, svg).textContent = `falling camera's limit at the horizon, ${data.horizon.toFixed(1)}°`;
  const legend = svgEl('text', { x: M.left + 8, y: M.top + 4, class: 'curve-label' }, svg);
  for (const kind of ['hovering', 'falling']) {
    svgEl('path', { d: pathData(data[kind].map((p) => [x(p.r), y(p.degrees)])), class: 'curve', stroke: ALONG_COLORS[kind], 'data-camera': kind }, svg);
    svgEl('tspan', { x: M.left + 8, dy: '1.3em', fill: ALONG_COLORS[kind] }, legend).textContent = kind === 'hovering' ? 'hovering' : 'falling from rest far away';
  }
  return { data, description };
}
