// Figure 2: two walkers on a globe (article §2, "new to this?"). They start a
// little apart on the equator, both heading due north along great circles,
// which are the sphere's geodesics: parallel at the start, they meet at the pole.

import { pathData, svgEl } from './svg.js';

const SIZE = 260;
const R = 110;
const TILT = (25 * Math.PI) / 180; // the pole leans towards the reader

/** Orthographic view of the point at (latitude, longitude), radians: [x, y, facing]. */
export function project(lat, lon) {
  const x = Math.cos(lat) * Math.sin(lon);
  const y = Math.sin(lat);
  const z = Math.cos(lat) * Math.cos(lon);
  // Tilt about the x axis so the north pole comes towards the viewer.
  const y2 = y * Math.cos(TILT) - z * Math.sin(TILT);
  const z2 = y * Math.sin(TILT) + z * Math.cos(TILT);
  return [SIZE / 2 + R * x, SIZE / 2 - R * y2, z2];
}

/** A meridian from the equator to the pole: the walker's path. */
export const meridian = (lon, n = 60) => Array.from({ length: n + 1 }, (_, k) => project((k / n) * (Math.PI / 2), lon));

export function mount(element) {
  const svg = svgEl('svg', { viewBox: `0 0 ${SIZE} ${SIZE}`, role: 'img', 'aria-labelledby': 'sphere-title', class: 'figure-svg sphere' });
  svgEl('title', { id: 'sphere-title' }, svg).textContent = 'Two walkers start parallel on the equator, head due north without turning, and meet at the pole';
  svgEl('circle', { cx: SIZE / 2, cy: SIZE / 2, r: R, class: 'globe' }, svg);
  const front = (points) => points.filter((p) => p[2] >= 0).map(([x, y]) => [x, y]);
  for (let lat = -60; lat <= 60; lat += 30) {
    const ring = Array.from({ length: 121 }, (_, k) => project((lat * Math.PI) / 180, -Math.PI + (2 * Math.PI * k) / 120));
    svgEl('path', { d: pathData(front(ring)), class: lat === 0 ? 'equator' : 'parallel' }, svg);
  }
  for (const lon of [-0.22, 0.22]) {
    svgEl('path', { d: pathData(front(meridian(lon))), class: 'walker-path' }, svg);
    const [x, y] = project(0, lon);
    svgEl('circle', { cx: x, cy: y, r: 4, class: 'walker' }, svg);
  }
  const [px, py] = project(Math.PI / 2, 0);
  svgEl('circle', { cx: px, cy: py, r: 4, class: 'pole' }, svg);
  element.replaceChildren(svg);
  return { update() {}, destroy: () => element.replaceChildren() };
}
