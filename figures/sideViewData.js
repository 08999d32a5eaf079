// The numbers behind figure 4 (article §5): a camera just above the disk
// plane, at (D, height, 0), sends a fan of rays towards the hole in the x–y
// plane (the plane of the figure, which holds the hole). Each is traced with
// the physics core and classified by where it meets the disk annulus: 'far'
// if it reaches the far side (x < 0) after bending over or under the hole
// (the thin disk lets a ray through, as the renderer's does), else 'near' if
// it lands between camera and hole, else 'none'.

import { DISK_DEFAULTS } from '../src/physics/constants.js';
import { traceRay } from '../src/physics/integrator.js';

export const CAMERA_DISTANCE = 14;

/** [{ path: [[x, y], …], kind: 'near' | 'far' | 'none', landing: [x, y] | null, from: 'above' | 'below' | null }] */
export function sideViewRays(height, count = 61, spread = 0.4) {
  const origin = [CAMERA_DISTANCE, height, 0];
  const toHole = Math.atan2(-height, -CAMERA_DISTANCE);
  const rays = [];
  for (let i = 0; i < count; i++) {
    // Denser near the hole, where the rays that pass over and under it are.
    const s = (2 * i) / (count - 1) - 1;
    const angle = toHole + spread * Math.sign(s) * s * s;
    const trace = traceRay(origin, [Math.cos(angle), Math.sin(angle), 0], { quality: 'high', disk: DISK_DEFAULTS, record: true });
    const onDisk = trace.diskCrossings.filter((c) => c.r >= DISK_DEFAULTS.inner && c.r <= DISK_DEFAULTS.outer);
    const far = onDisk.find((c) => c.point[0] < 0);
    const hit = far ?? onDisk[0];
    const kind = far ? 'far' : hit ? 'near' : 'none';
    // Cut the path where it lands: the disk is opaque in this sketch.
    let end = trace.path.length;
    if (hit) {
      for (let k = 1; k < trace.path.length; k++) {
        const [a, b] = [trace.path[k - 1], trace.path[k]];
        if (Math.sign(a[1]) !== Math.sign(b[1]) && Math.abs(a[0] + ((b[0] - a[0]) * a[1]) / (a[1] - b[1]) - hit.point[0]) < 1e-6) {
          end = k;
          break;
        }
      }
    }
    const path = [...trace.path.slice(0, end), ...(hit ? [hit.point] : [])].map(([x, y]) => [x, y]);
    rays.push({ path, kind, landing: hit ? [hit.point[0], 0] : null, from: hit ? (hit.direction[1] < 0 ? 'above' : 'below') : null });
  }
  return rays;
}
