// Figure 4: why the disk seems to arc over the hole (article §5). Side view
// in the x–y plane: the camera on the right, just above the disk; orange dots
// where rays land on the near disk, blue where rays that bent over or under
// the hole reach the far side. Paths from figures/sideViewData.js.

import { DISK_DEFAULTS, R_HORIZON } from '../src/physics/constants.js';
import { CAMERA_DISTANCE, sideViewRays } from './sideViewData.js';
import { pathData, svgEl } from './svg.js';

const W = 560;
const H = 260;
const X0 = -13;
const X1 = 16;
const px = (x) => ((x - X0) / (X1 - X0)) * W;
const py = (y) => H / 2 - (y / (X1 - X0)) * W;
const inView = ([x, y]) => x > X0 - 2 && x < X1 + 2 && Math.abs(y) < 8;

export function mount(element, state) {
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': 'side-title', class: 'figure-svg side-view' });
  const title = svgEl('title', { id: 'side-title' }, svg);
  for (const sign of [-1, 1]) {
    svgEl('line', { x1: px(sign * DISK_DEFAULTS.inner), x2: px(sign * DISK_DEFAULTS.outer), y1: py(0), y2: py(0), class: 'disk' }, svg);
  }
  svgEl('circle', { cx: px(0), cy: py(0), r: px(R_HORIZON) - px(0), class: 'horizon' }, svg);
  const rays = svgEl('g', {}, svg);
  const dots = svgEl('g', {}, svg);
  const camera = svgEl('circle', { r: 5, class: 'camera' }, svg);
  element.replaceChildren(svg);
  let shown = null;
  function update(next) {
    if (next.height === shown) return;
    shown = next.height;
    const traced = sideViewRays(next.height);
    rays.replaceChildren(...traced.map((ray) => svgEl('path', { d: pathData(ray.path.filter(inView).map(([x, y]) => [px(x), py(y)])), class: `ray ${ray.kind}` })));
    dots.replaceChildren(...traced.filter((ray) => ray.landing).map((ray) => svgEl('circle', { cx: px(ray.landing[0]), cy: py(0), r: 3.5, class: `landing ${ray.kind}` })));
    camera.setAttribute('cx', px(CAMERA_DISTANCE));
    camera.setAttribute('cy', py(next.height));
    const far = traced.filter((r) => r.kind === 'far');
    title.textContent = `Side view: a camera ${next.height.toFixed(1)} above the disk; ${far.filter((r) => r.from === 'above').length} rays bend over the hole and ${far.filter((r) => r.from === 'below').length} under it to reach the far side`;
  }
  update(state);
  return { update, destroy: () => element.replaceChildren() };
}
