// Figure: one ray in its own plane (article §4). The ray from the camera
// (right) winds round the photon sphere and leaves; the disk's plane cuts the
// ray's plane along one line through the hole, so the ray can meet the disk
// only on that line, at φ₀, φ₀ + π, φ₀ + 2π, …: the angles where the default
// march lands a step exactly. Data: figures/rayPlaneData.js.

import { DISK_DEFAULTS, R_HORIZON, R_PHOTON } from '../src/physics/constants.js';
import baked from 'virtual:figure-data';
import { pathData, svgEl } from './svg.js';

const SIZE = 360;
const EXTENT = 13; // rs from the centre to the frame's edge
const S = SIZE / (2 * EXTENT);
const px = ([x, y]) => [SIZE / 2 + x * S, SIZE / 2 - y * S];

export function mount(element) {
  const data = baked.rayPlane; // rayInPlane(), at build time (figures/baked.js)
  const svg = svgEl('svg', { viewBox: `0 0 ${SIZE} ${SIZE}`, role: 'img', 'aria-labelledby': 'ray-plane-title', class: 'figure-svg ray-plane' });
  svgEl('title', { id: 'ray-plane-title' }, svg).textContent =
    `One ray in its own plane, b = ${(data.b / 2.598076211353316).toFixed(3)} bc: it meets the disk plane ${data.crossings.length} times, ` +
    `at ${data.crossings.map((c) => `φ₀ + ${c.k}π (r = ${c.r.toFixed(2)})`).join(', ')}, all on the one line where the two planes meet`;
  // The line where the disk's plane cuts this one, with the disk's annulus on it.
  const dir = [Math.cos(data.first), Math.sin(data.first)];
  const along = (r) => px([dir[0] * r, dir[1] * r]);
  const [a, b] = [along(-EXTENT * 1.5), along(EXTENT * 1.5)];
  svgEl('line', { x1: a[0], y1: a[1], x2: b[0], y2: b[1], class: 'disk-line' }, svg);
  for (const sign of [1, -1]) {
    const [p, q] = [along(sign * DISK_DEFAULTS.inner), along(sign * DISK_DEFAULTS.outer)];
    svgEl('line', { x1: p[0], y1: p[1], x2: q[0], y2: q[1], class: 'disk' }, svg);
  }
  const [cx, cy] = px([0, 0]);
  svgEl('circle', { cx, cy, r: R_PHOTON * S, class: 'photon-sphere' }, svg);
  svgEl('circle', { cx, cy, r: R_HORIZON * S, class: 'horizon' }, svg);
  svgEl('path', { d: pathData(data.path.map(px)), class: 'ray' }, svg);
  const [camX, camY] = px(data.camera);
  svgEl('circle', { cx: camX, cy: camY, r: 5, class: 'camera' }, svg);
  svgEl('text', { x: camX - 8, y: camY - 10, 'text-anchor': 'end' }, svg).textContent = 'camera';
  for (const c of data.crossings) {
    const [x, y] = px([c.x, c.y]);
    svgEl('circle', { cx: x, cy: y, r: 4.5, class: 'crossing' }, svg);
    const out = Math.sign(c.x * dir[0] + c.y * dir[1]) || 1; // label on the far side of the crossing from the hole
    const [lx, ly] = along(out * (Math.hypot(c.x, c.y) + 1.6 + 1.4 * c.k));
    svgEl('text', { x: lx, y: ly + 4, 'text-anchor': 'middle', class: 'crossing-label' }, svg).textContent = c.k ? `φ₀ + ${c.k === 1 ? '' : c.k}π` : 'φ₀';
  }
  svgEl('text', { x: 8, y: SIZE - 10 }, svg).textContent = 'the disk’s plane seen edge-on in this one';
  element.replaceChildren(svg);
  return {
    update() {}, // the figure's ray is fixed
    destroy() {
      svg.remove();
    },
    data,
  };
}
