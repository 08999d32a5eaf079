// Figure 6: aberration (article §6). Left, rays sent evenly in the source's
// own frame; right, the same rays in ours at speed v, tilted forward by the
// exact formula (src/physics/doppler.js), each arrow as long as its Doppler boost.

import { aberrate } from '../src/physics/doppler.js';
import { svgEl } from './svg.js';

const W = 560;
const H = 240;
const RAYS = 24;
const LENGTH = 45; // px for a boost of 1

function star(group, cx, cy, rays) {
  group.replaceChildren(svgEl('circle', { cx, cy, r: 6, class: 'source' }));
  for (const { theta, length } of rays) {
    const x = cx + Math.cos(theta) * length;
    const y = cy - Math.sin(theta) * length;
    svgEl('line', { x1: cx, y1: cy, x2: x, y2: y, class: 'ray' }, group);
    svgEl('circle', { cx: x, cy: y, r: 2, class: 'tip' }, group);
  }
}

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'aberration-title', class: 'figure-svg aberration' });
  const title = svgEl('title', { id: 'aberration-title' }, svg);
  const rest = svgEl('g', {}, svg);
  const moving = svgEl('g', {}, svg);
  svgEl('text', { x: W / 4, y: H - 10, 'text-anchor': 'middle' }, svg).textContent = 'in the source’s frame';
  const label = svgEl('text', { x: (3 * W) / 4, y: H - 10, 'text-anchor': 'middle' }, svg);
  element.replaceChildren(svg);
  const even = Array.from({ length: RAYS }, (_, i) => (2 * Math.PI * (i + 0.5)) / RAYS);
  star(rest, W / 4, H / 2 - 10, even.map((theta) => ({ theta, length: LENGTH })));
  let shown = null;
  function update(next) {
    if (next.v === shown) return;
    shown = next.v;
    // The boost is capped on the drawing only, so arrows stay inside the frame at high v.
    star(moving, (3 * W) / 4 - 40, H / 2 - 10, even.map((t) => {
      const { theta, doppler } = aberrate(t, next.v);
      return { theta, length: LENGTH * Math.min(doppler, 3.2) };
    }));
    label.textContent = `moving right at ${next.v.toFixed(2)} c`;
    title.textContent = `Rays sent evenly by a source at rest, and the same rays from a source moving right at ${next.v.toFixed(2)} c, crowded forward and boosted`;
  }
  update(state);
  return { update, destroy: () => element.replaceChildren() };
}
