// The numbers behind figure 7 (article §6): the disk seen from above, each
// patch coloured as a camera at inclination i (degrees from the disk's axis,
// far away towards +z and up) receives it: the Planck colour at g·T and
// brightness ∝ g³·T⁴, g from the physics core's diskRedshift. The light's
// direction to the camera is taken as straight here; the renderer above bends it.

import { DISK_DEFAULTS } from '../src/physics/constants.js';
import { acesTonemap, planckChromaticity, srgbEncode } from '../src/physics/color.js';
import { diskRedshift } from '../src/physics/redshift.js';
import { towardsCamera } from '../src/physics/diskShift.js';

const OBSERVER = 1e4;

/** Patches of the annulus: [{ x, z, r, g, rgb: [0–255 ×3] }] for inclination i. */
export function diskMap(inclination, rings = 14, sectors = 48, exposure = 0.9) {
  const toCamera = towardsCamera(inclination);
  const { inner, outer, temperature } = DISK_DEFAULTS;
  const patches = [];
  for (let k = 0; k < rings; k++) {
    const r = inner + ((k + 0.5) / rings) * (outer - inner);
    const T = temperature * (r / inner) ** -0.75;
    for (let j = 0; j < sectors; j++) {
      const phi = (2 * Math.PI * (j + 0.5)) / sectors;
      const point = [r * Math.cos(phi), 0, r * Math.sin(phi)];
      // The traced ray runs from the camera to the disk: against the light.
      const g = diskRedshift(point, toCamera.map((c) => -c), OBSERVER);
      const intensity = g ** 3 * (T / temperature) ** 4 * exposure;
      const rgb = planckChromaticity(g * T).map((c) => Math.round(255 * srgbEncode(acesTonemap(c * intensity))));
      patches.push({ x: point[0], z: point[2], r, phi, g, rgb });
    }
  }
  return patches;
}
