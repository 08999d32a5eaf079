// in:   a temperature, or linear colour
// out:  chromaticity (linear sRGB), the ACES tonemap, the sRGB encoding
// twin: shaders/color.glsl
//
// Colour of the light (article §6–7), the CPU twin of shaders/color.glsl:
// the Planck locus as linear sRGB of unit luminance, the ACES filmic curve
// and the sRGB transfer function.

/** Temperatures outside Kim et al.'s fit are clamped to its range (K). */
export const PLANCK_T_MIN = 1667;
export const PLANCK_T_MAX = 25000;

/**
 * Chromaticity of a blackbody at temperature T as linear sRGB with luminance
 * Y = 1: CIE 1931 (x, y) of the Planckian locus from the cubic fits of
 * Kim, Kim, Lee et al. (2002), then XYZ → linear sRGB (D65).
 */
export function planckChromaticity(T) {
  const t = Math.min(Math.max(T, PLANCK_T_MIN), PLANCK_T_MAX);
  const i1 = 1e3 / t;
  const i2 = i1 * i1;
  const i3 = i2 * i1;
  const x =
    t <= 4000
      ? -0.2661239 * i3 - 0.234358 * i2 + 0.8776956 * i1 + 0.17991
      : -3.0258469 * i3 + 2.1070379 * i2 + 0.2226347 * i1 + 0.24039;
  const x2 = x * x;
  const x3 = x2 * x;
  let y;
  if (t <= 2222) y = -1.1063814 * x3 - 1.3481102 * x2 + 2.18555832 * x - 0.20219683;
  else if (t <= 4000) y = -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867;
  else y = 3.081758 * x3 - 5.8733867 * x2 + 3.75112997 * x - 0.37001483;
  const X = x / y;
  const Z = (1 - x - y) / y;
  return [
    Math.max(0, 3.2404542 * X - 1.5371385 - 0.4985314 * Z),
    Math.max(0, -0.969266 * X + 1.8760108 + 0.041556 * Z),
    Math.max(0, 0.0556434 * X - 0.2040259 + 1.0572252 * Z),
  ];
}

/** ACES filmic tone curve, Narkowicz's fit, on one channel of linear radiance. */
export function acesTonemap(x) {
  const y = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
  return Math.min(Math.max(y, 0), 1);
}

/** Linear → sRGB-encoded value in [0, 1]. */
export function srgbEncode(x) {
  return x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055;
}
