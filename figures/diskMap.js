// Figure 7: the disk from above, coloured as a camera sees it (article §6):
// the side turning towards the camera brighter and bluer by g³ and the Planck
// colour at g·T, the receding side dimmer and redder. Data: figures/diskMapData.js.

import { DISK_DEFAULTS, R_HORIZON } from '../src/physics/constants.js';
import { diskMap } from './diskMapData.js';
import { svgEl } from './svg.js';

const SIZE = 300;
const SCALE = SIZE / (2.3 * DISK_DEFAULTS.outer);

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: `0 0 ${SIZE} ${SIZE + 30}`, role: 'img', 'aria-labelledby': 'disk-map-title', class: 'figure-svg disk-map' });
  const title = svgEl('title', { id: 'disk-map-title' }, svg);
  const patches = svgEl('g', {}, svg);
  svgEl('circle', { cx: SIZE / 2, cy: SIZE / 2, r: R_HORIZON * SCALE, class: 'shadow' }, svg); // the horizon
  svgEl('text', { x: SIZE / 2, y: SIZE + 20, 'text-anchor': 'middle' }, svg).textContent = '▲ camera';
  const motion = svgEl('text', { x: SIZE / 2, y: 14, 'text-anchor': 'middle' }, svg);
  motion.textContent = 'gas orbits anticlockwise as drawn';
  element.replaceChildren(svg);
  let shown = null;
  function update(next) {
    if (next.inclination === shown) return;
    shown = next.inclination;
    const map = diskMap(next.inclination);
    const dr = (DISK_DEFAULTS.outer - DISK_DEFAULTS.inner) / 14;
    patches.replaceChildren(...map.map((p) => {
      // An annular sector as a small quadrilateral; z grows towards the camera (down the page).
      const corners = [[p.r - dr / 2, p.phi - Math.PI / 48], [p.r + dr / 2, p.phi - Math.PI / 48], [p.r + dr / 2, p.phi + Math.PI / 48], [p.r - dr / 2, p.phi + Math.PI / 48]];
      const points = corners.map(([r, a]) => `${(SIZE / 2 + r * Math.cos(a) * SCALE).toFixed(2)},${(SIZE / 2 + r * Math.sin(a) * SCALE).toFixed(2)}`).join(' ');
      return svgEl('polygon', { points, fill: `rgb(${p.rgb.join(',')})`, 'data-g': p.g.toFixed(3) });
    }));
    const gs = map.map((p) => p.g);
    title.textContent = `The disk from above as seen at inclination ${next.inclination}°: g from ${Math.min(...gs).toFixed(2)} to ${Math.max(...gs).toFixed(2)}, the approaching side brighter and bluer`;
  }
  update(state);
  return { update, destroy: () => element.replaceChildren() };
}
