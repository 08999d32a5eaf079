// A march's light made into the pixel's colour: the gas it gathered, the sky
// behind it where it escaped, exposure and the tonemap. linearColor stops
// before the sRGB encoding so that antialiasing can average in linear light.

const vec3 BROKEN_COLOR = vec3(1.0, 0.0, 1.0);  // magenta: a NaN or an infinity somewhere

// Exposure, the tonemap and the NaN guard on a pixel's radiance.
vec3 finishColor(vec3 radiance, bool broken) {
  vec3 color = radiance * uExposure;
#ifdef EFFECT_TONEMAP
  color = acesTonemap(color);
#endif
  broken = broken || any(isnan(color)) || any(isinf(color));
  return broken ? BROKEN_COLOR : clamp(color, 0.0, 1.0);
}

// `footprint`, `pixelOmega`: the pixel's cone on the sky (footprint.glsl), for the sky behind an escaped ray.
vec3 linearColor(March m, bool broken, Footprint footprint, float pixelOmega) {
  vec3 radiance = m.radiance;
  if (m.fate == FATE_ESCAPED) radiance += m.transmittance * sky(normalize(m.direction), footprint, pixelOmega);
  return finishColor(radiance, broken);
}

vec4 displayColor(vec3 linear) {
  return vec4(srgbEncode(linear), 1.0);
}
