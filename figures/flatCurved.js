// Figure 1: flat against curved (article §2). The same "straight ahead" ray
// without the hole (dashed) and with it (solid, traced), over a grid sketched
// as pulled in towards the mass.

import { R_HORIZON } from '../src/physics/constants.js';
import baked from 'virtual:figure-data';
import { warpedGrid } from './flatCurvedData.js';
import { pathData, svgEl } from './svg.js';

const W = 560;
const H = 300;
const SCALE = 30;
const view = ([x, y]) => [W / 2 + x * SCALE, H / 2 - y * SCALE];
const inside = ([x, y]) => Math.abs(x) < 9.7 && Math.abs(y) < 5.2;

export function mount(element) {
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'flat-title', class: 'figure-svg flat-curved' });
  const { straight, curved, deflection } = baked.flatCurved; // flatAndCurved(), at build time (figures/baked.js)
  svgEl('title', { id: 'flat-title' }, svg).textContent = `The same ray with and without the hole: the hole bends it by ${((deflection * 180) / Math.PI).toFixed(1)} degrees`;
  const grid = svgEl('g', { class: 'grid-lines' }, svg);
  for (const line of warpedGrid(9.5, 23)) svgEl('path', { d: pathData(line.filter(inside).map(view)) }, grid);
  const [cx, cy] = view([0, 0]);
  svgEl('circle', { cx, cy, r: R_HORIZON * SCALE, class: 'horizon' }, svg);
  svgEl('path', { d: pathData(straight.map(([x, y]) => [Math.max(-9.7, Math.min(9.7, x)), y]).map(view)), class: 'flat' }, svg);
  svgEl('path', { d: pathData(curved.filter(inside).map(view)), class: 'curved' }, svg);
  element.replaceChildren(svg);
  return { update() {}, destroy: () => element.replaceChildren() };
}
