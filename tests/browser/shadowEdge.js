// Measuring the shadow's edge in a rendered fate image. The camera at
// (0, 0, r0) looks at angle `look` from the inward radial (towards +x), so the
// image's middle row holds every angle look ± fov/2 from the hole's direction;
// the edge is where that row changes class. With look = 0 the camera may sit
// anywhere at radius r0 (`axis`, a unit vector), looking at the hole.
// `motion` moves the camera (a named motion); the row's angles are then the
// moving camera's own.

import { renderInPage } from './harness.js';

export async function measureShadowEdge(page, { r0, look, fov, model, quality = 'high', size = 241, axis = [0, 0, 1], motion, extra = {} }) {
  if (look !== 0 && axis[2] !== 1) throw new Error('measureShadowEdge: an axis other than +z needs look = 0');
  const position = axis.map((c) => c * r0);
  const target = look === 0 ? [0, 0, 0] : [Math.sin(look), 0, r0 - Math.cos(look)];
  const image = await renderInPage(page, size, size, {
    output: 'fate', quality, effects: { disk: false }, camera: { position, target, fov, model, ...(motion ? { motion } : {}) }, ...extra,
  });
  const tanHalf = Math.tan((fov * Math.PI) / 360);
  const y = (size - 1) / 2;
  const escaped = (x) => image.data[(y * size + x) * 4 + 2] === 255;
  const angle = (x) => look + Math.atan(((2 * (x + 0.5)) / size - 1) * tanHalf);
  const edges = [];
  for (let x = 0; x + 1 < size; x++) if (escaped(x) !== escaped(x + 1)) edges.push({ inside: angle(x), outside: angle(x + 1) });
  return { image, edges, pixel: angle(1) - angle(0) };
}
