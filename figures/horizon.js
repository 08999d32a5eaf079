// Figure: the falling camera through the horizon (article §8). The angular
// radius of what it sees black against its radius, from 3 rs down to 0.05 rs
// (rainShadowRadius, src/physics/rain.js: one closed form outside and in), the
// horizon marked, and the camera's place on its fall (the slider, or the
// view's own fall as it plays) with the proper time it has left and the shift
// of the sky straight overhead. Closed forms only: nothing is integrated.

import { R_HORIZON } from '../src/physics/constants.js';
import { RAIN_FLOOR, rainShadowRadius, rainSkyShift, rainSpeed, rainTimeLeft } from '../src/physics/rain.js';
import { logScale, pathData, svgEl } from './svg.js';

const W = 560;
const H = 300;
const M = { left: 52, right: 16, top: 16, bottom: 44 };
const DEG = 180 / Math.PI;
/** The fall the figure shows, from its slider's top to the camera's end. */
export const HORIZON_RANGE = Object.freeze({ min: RAIN_FLOOR, max: 3 });
const Y_MAX = 90;
/** The moments of the fall the figure's buttons go to, and their names. */
export const FALL_MOMENTS = Object.freeze([[3, 'Outside, 3 rs'], [R_HORIZON, 'At the horizon'], [0.5, 'Halfway in'], [RAIN_FLOOR, 'Near the centre']]);

/** What the reader reads at radius r: the cap's radius (°), the proper time left (rs/c), the river's speed and the sky's shift overhead. */
export function fallAt(r) {
  return { r, cap: rainShadowRadius(r) * DEG, timeLeft: rainTimeLeft(r), speed: rainSpeed(r), overhead: rainSkyShift(r, Math.PI) };
}

/** The curve: the cap's radius at radii spaced evenly in ln r over the range. */
export function capCurve(points = 160) {
  const { min, max } = HORIZON_RANGE;
  return Array.from({ length: points }, (_, i) => fallAt(max * (min / max) ** (i / (points - 1))));
}

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'horizon-title', class: 'figure-svg horizon' });
  const title = svgEl('title', { id: 'horizon-title' }, svg);
  const x = logScale(HORIZON_RANGE.min, HORIZON_RANGE.max, W - M.right, M.left); // the fall runs left to right, inwards
  const y = (degrees) => H - M.bottom - (degrees / Y_MAX) * (H - M.top - M.bottom);
  const axes = svgEl('g', { class: 'axes' }, svg);
  for (const d of [0, 30, 60, 90]) {
    svgEl('line', { x1: M.left, x2: W - M.right, y1: y(d), y2: y(d), class: 'grid' }, axes);
    svgEl('text', { x: M.left - 8, y: y(d) + 4, 'text-anchor': 'end' }, axes).textContent = `${d}°`;
  }
  for (const r of [0.05, 0.1, 0.3, 1, 3]) {
    svgEl('text', { x: x(r), y: H - M.bottom + 16, 'text-anchor': 'middle' }, axes).textContent = String(r);
  }
  svgEl('text', { x: (M.left + W - M.right) / 2, y: H - 8, 'text-anchor': 'middle' }, axes).textContent = 'radius r (rs), falling inwards to the right';
  svgEl('line', { x1: x(R_HORIZON), x2: x(R_HORIZON), y1: M.top, y2: H - M.bottom, class: 'limit' }, svg);
  svgEl('text', { x: x(R_HORIZON) + 6, y: H - M.bottom - 8, class: 'curve-label' }, svg).textContent = 'horizon';
  const curve = capCurve();
  svgEl('path', { d: pathData(curve.map((p) => [x(p.r), y(p.cap)])), class: 'curve', stroke: '#ffd27a', 'data-curve': 'cap' }, svg);
  // The four moments the figure's buttons go to.
  for (const [r] of FALL_MOMENTS) svgEl('circle', { cx: x(r), cy: y(fallAt(r).cap), r: 2.5, fill: '#ffd27a', 'data-moment': r }, svg);
  const marker = svgEl('circle', { r: 5, fill: '#7cc7ff', class: 'marker' }, svg);
  // Below the curve, where it leaves room: the right half under 45°.
  const readout = svgEl('text', { x: W - M.right - 8, y: y(42), class: 'curve-label legend', 'text-anchor': 'end' }, svg);
  const lines = [0, 1, 2].map(() => svgEl('tspan', { x: W - M.right - 8, dy: '1.3em' }, readout));
  element.replaceChildren(svg);

  function update(next) {
    const at = fallAt(Math.min(HORIZON_RANGE.max, Math.max(HORIZON_RANGE.min, Number(next.fallRadius))));
    marker.setAttribute('cx', x(at.r));
    marker.setAttribute('cy', y(at.cap));
    lines[0].textContent = `r = ${at.r.toFixed(2)} rs: ${at.timeLeft.toFixed(3)} rs/c of its own time left`;
    lines[1].textContent = `black within ${at.cap.toFixed(1)}° of straight down`;
    lines[2].textContent = `the sky overhead shifted by ${at.overhead.toFixed(2)}`;
    title.textContent = `The falling camera's black cap against its radius: ${fallAt(R_HORIZON).cap.toFixed(1)}° at the horizon, ` +
      `${fallAt(RAIN_FLOOR).cap.toFixed(1)}° at r = ${RAIN_FLOOR}; now at r = ${at.r.toFixed(2)}, ${at.cap.toFixed(1)}°, ${at.timeLeft.toFixed(3)} rs/c left`;
    svg.dataset.radius = at.r.toFixed(4);
  }
  update(state);
  return {
    update,
    destroy() {
      svg.remove();
    },
  };
}
