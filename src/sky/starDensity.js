// in:   the stars the renderer draws
// out:  their mean radiance on the sky, as a mipmapped cube map's levels (OpenGL's faces)
// twin: starDensity in shaders/stars.glsl samples it
//
// Where a pixel's footprint is too large for the star index's lists (deep at
// the shadow's edge, where one pixel sees degrees of sky), the pixel takes the
// stars' mean light over its footprint instead; this is that mean: each
// star's flux (its colour, of unit luminance, times its flux) over the solid
// angle of the texel that holds it, averaged down the mip levels, so the
// light a pixel receives is the same whichever of the two it takes.

import { planckChromaticity } from '../physics/color.js';

/** Texels across a face: 0.35° at a face's centre, 0.12° at its corners. */
export const STAR_DENSITY_FACE = 256;
/** Radiance × this fits a half float (the brightest star over one texel stays below its 65504). */
export const STAR_DENSITY_SCALE = 1e-4;

/** The OpenGL cube-map texel holding direction d: { face, s, t } with s, t in [0, 1) (table 3.21). */
export function cubeTexel(d) {
  const [x, y, z] = d;
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  const az = Math.abs(z);
  let face;
  let sc;
  let tc;
  let ma;
  if (ax >= ay && ax >= az) [face, sc, tc, ma] = x > 0 ? [0, -z, -y, ax] : [1, z, -y, ax];
  else if (ay >= az) [face, sc, tc, ma] = y > 0 ? [2, x, z, ay] : [3, x, -z, ay];
  else [face, sc, tc, ma] = z > 0 ? [4, x, -y, az] : [5, -x, -y, az];
  return { face, s: (sc / ma + 1) / 2, t: (tc / ma + 1) / 2 };
}

/** [level][face] → Float32Array RGBA (size² texels), level 0 at `size`, down to 1×1. */
export function starDensityLevels(stars, size = STAR_DENSITY_FACE) {
  const base = Array.from({ length: 6 }, () => new Float32Array(4 * size * size));
  for (const { direction, flux, temperature } of stars) {
    const { face, s, t } = cubeTexel(direction);
    const i = Math.min(size - 1, Math.floor(s * size));
    const j = Math.min(size - 1, Math.floor(t * size));
    const sc = (2 * (i + 0.5)) / size - 1;
    const tc = (2 * (j + 0.5)) / size - 1;
    const omega = (2 / size) ** 2 / (1 + sc * sc + tc * tc) ** 1.5;
    const c = planckChromaticity(temperature);
    const k = 4 * (j * size + i);
    const radiance = (flux * STAR_DENSITY_SCALE) / omega;
    base[face][k] += radiance * c[0];
    base[face][k + 1] += radiance * c[1];
    base[face][k + 2] += radiance * c[2];
    base[face][k + 3] += (radiance * temperature) / 1e4;
  }
  const levels = [base];
  for (let n = size; n > 1; n /= 2) {
    const h = n / 2;
    levels.push(levels[levels.length - 1].map((src) => {
      const dst = new Float32Array(4 * h * h);
      for (let j = 0; j < h; j++) {
        for (let i = 0; i < h; i++) {
          // The four texels (2i, 2j), (2i + 1, 2j), (2i, 2j + 1), (2i + 1, 2j + 1), each channel's mean.
          const a = 4 * (2 * j * n + 2 * i);
          const b = a + 4 * n;
          for (let c = 0; c < 4; c++) dst[4 * (j * h + i) + c] = 0.25 * (src[a + c] + src[a + 4 + c] + src[b + c] + src[b + 4 + c]);
        }
      }
      return dst;
    }));
  }
  return levels;
}
