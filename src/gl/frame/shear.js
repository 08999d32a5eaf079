// The disk texture's clock. Pure differential rotation winds the noise ever
// tighter, and a float32 shader cannot hold Ω·t for long times. So two copies
// of the texture run on clocks that restart every SHEAR_PERIOD, half a period
// apart, and cross-fade with weights sin² and cos²: each copy restarts while
// its weight is zero. The wrapping is done here, in double precision.

import { DISK_TIME_SCALE, SHEAR_PERIOD } from '../../physics/constants.js';

export { SHEAR_PERIOD };

/** Seconds → { times: [t1, t2] (rs/c, each in [0, SHEAR_PERIOD)), weights: [w1, w2] }. */
export function shearClocks(seconds) {
  const t = seconds * DISK_TIME_SCALE;
  const wrap = (x) => ((x % SHEAR_PERIOD) + SHEAR_PERIOD) % SHEAR_PERIOD;
  const t1 = wrap(t);
  const t2 = wrap(t + SHEAR_PERIOD / 2);
  const w1 = Math.sin((Math.PI * t1) / SHEAR_PERIOD) ** 2;
  return { times: [t1, t2], weights: [w1, 1 - w1] };
}
