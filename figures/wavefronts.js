// Figure 5: wavefronts of a source moving at v (article §6). Every circle was
// sent by the same source at an earlier moment; their centres and radii come
// from src/physics/doppler.js, bunched ahead of the source and spread behind.

import { wavefronts } from '../src/physics/doppler.js';
import { svgEl } from './svg.js';

const W = 560;
const H = 260;
const COUNT = 9;
const SCALE = 12; // px per unit of c·period

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'wavefronts-title', class: 'figure-svg wavefronts' });
  const title = svgEl('title', { id: 'wavefronts-title' }, svg);
  const circles = svgEl('g', {}, svg);
  const source = svgEl('circle', { r: 5, class: 'source' }, svg);
  const arrow = svgEl('line', { class: 'motion' }, svg);
  element.replaceChildren(svg);
  let shown = null;
  function update(next) {
    if (next.v === shown) return;
    shown = next.v;
    const x0 = W / 2 + 0.35 * SCALE * COUNT * next.v; // keep the whole pattern in view
    const fronts = wavefronts(next.v, COUNT);
    circles.replaceChildren(...fronts.map((f) => svgEl('circle', { cx: x0 + f.cx * SCALE, cy: H / 2 + f.cy * SCALE, r: f.r * SCALE, class: 'front' })));
    source.setAttribute('cx', x0);
    source.setAttribute('cy', H / 2);
    arrow.setAttribute('x1', x0);
    arrow.setAttribute('x2', x0 + 40 * next.v);
    arrow.setAttribute('y1', H / 2);
    arrow.setAttribute('y2', H / 2);
    title.textContent = `Wavefronts of a source moving right at ${next.v.toFixed(2)} c: crowded ahead, spread behind`;
  }
  update(state);
  return { update, destroy: () => element.replaceChildren() };
}
