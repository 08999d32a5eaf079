// in:   a temperature, or linear colour
// out:  chromaticity (linear sRGB), the ACES tonemap, the sRGB encoding
// twin: src/physics/color.js
//
// Colour of the light (article §6–7); twin of src/physics/color.js.

// Blackbody chromaticity as linear sRGB of unit luminance: the Planckian
// locus (x, y) from Kim et al. (2002), then XYZ → linear sRGB (D65).
vec3 planckChromaticity(float T) {
  float t = clamp(T, PLANCK_T_MIN, PLANCK_T_MAX);
  float i1 = 1e3 / t;
  float i2 = i1 * i1;
  float i3 = i2 * i1;
  float x = t <= 4000.0
    ? -0.2661239 * i3 - 0.234358 * i2 + 0.8776956 * i1 + 0.17991
    : -3.0258469 * i3 + 2.1070379 * i2 + 0.2226347 * i1 + 0.24039;
  float x2 = x * x;
  float x3 = x2 * x;
  float y = t <= 2222.0 ? -1.1063814 * x3 - 1.3481102 * x2 + 2.18555832 * x - 0.20219683
          : t <= 4000.0 ? -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867
                        : 3.081758 * x3 - 5.8733867 * x2 + 3.75112997 * x - 0.37001483;
  vec3 XYZ = vec3(x / y, 1.0, (1.0 - x - y) / y);
  mat3 toRgb = mat3(3.2404542, -0.969266, 0.0556434,
                    -1.5371385, 1.8760108, -0.2040259,
                    -0.4985314, 0.041556, 1.0572252);
  return max(toRgb * XYZ, 0.0);
}

#ifdef EFFECT_TONEMAP
// ACES filmic curve, Narkowicz's fit.
vec3 acesTonemap(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}
#endif

vec3 srgbEncode(vec3 x) {
  return mix(12.92 * x, 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, x));
}
