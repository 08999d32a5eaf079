// in:   a direction at infinity, its pixel's footprint and solid angle
// out:  the sky's light there: the stars (stars.glsl) and the Milky Way
// twin: src/physics/footprint.js (starPoints; the Milky Way's cube is src/sky/catalog.js's)
//
// The background (article §7–8), looked up with the ray's direction at
// infinity, so lensing bends it for free, and averaged over the pixel's
// footprint, so that it is a cone's light, not a ray's. The Milky Way is the
// catalogue's (GALAXY_CATALOG: d3-celestial's brightness contours, a cube map
// in the catalogue's axes, turned by uSkyToCube) or the procedural band.

#if defined(EFFECT_SKY_SHIFT) && defined(CAMERA_MOVING)
// The sky's light as a moving camera receives it: blueshifted on the way down
// from infinity to the static observer (1/√(1 − 1/r0); with a spin, to the
// ZAMO: the pixel's photon's E_cam) and shifted again by
// the camera's own motion (gObserverShift), each under its switch. A star is a
// blackbody seen at g·T, brightness ∝ g³ with beaming, as the disk's gas is.
float skyShift() {
  float g = 1.0;
#ifdef EFFECT_GRAVITATIONAL_REDSHIFT
#ifdef KERR
  g *= gKerr.ecam;  // the photon's energy for the ZAMO here, E = 1 at infinity (kerrCamera.glsl)
#else
  g *= uObserverFactorInv;
#endif
#endif
#ifdef EFFECT_DOPPLER
  g *= gObserverShift;
#endif
  return g;
}
float skyBrightness(float g) {
#ifdef EFFECT_BEAMING
  return g * g * g;
#else
  return 1.0;
#endif
}
#define SKY_G skyShift()
#else
#define SKY_G 1.0
#define skyBrightness(g) 1.0
#endif

#include "stars.glsl"

#ifdef EFFECT_GALAXY
const float GALAXY_TEMPERATURE = 6500.0; // K, for the band's shift only

// The band's light taken as a blackbody at GALAXY_TEMPERATURE, its hue moved as g·T moves it.
vec3 galaxyShift(vec3 color) {
#if defined(EFFECT_SKY_SHIFT) && defined(CAMERA_MOVING)
  float g = skyShift();
  color *= planckChromaticity(g * GALAXY_TEMPERATURE) / planckChromaticity(GALAXY_TEMPERATURE) * skyBrightness(g);
#endif
  return color;
}

#ifdef GALAXY_CATALOG
uniform mediump samplerCube uMilkyWay;  // R8: the contours' count 0…5 as 0…1
uniform mat3 uSkyToCube;                // renderer's axes → the cube's
const vec3 MILKY_WAY_COLOR = vec3(0.55, 0.5, 0.62);
const float MILKY_WAY_BRIGHTNESS = 0.006;  // at the brightest contour; chosen by eye against the stars

vec3 galacticBand(vec3 d, Footprint f) {
  float level = textureGrad(uMilkyWay, uSkyToCube * d, uSkyToCube * f.dx, uSkyToCube * f.dy).r;
  return galaxyShift(MILKY_WAY_COLOR * MILKY_WAY_BRIGHTNESS * (level + 3.0 * level * level * level));
}
#else
vec3 galacticBand(vec3 d, Footprint f) {
  vec3 normal = normalize(vec3(0.25, 1.0, 0.4));
  float latitude = dot(d, normal);
  float band = exp(-latitude * latitude / 0.03);
  float dust = galaxyDust(d);
  return galaxyShift(vec3(0.55, 0.5, 0.62) * 0.05 * band * dust * dust);
}
#endif
#endif

vec3 sky(vec3 d, Footprint f, float pixelOmega) {
  vec3 color = vec3(0.0);
#ifdef EFFECT_STARS
  color += starLight(d, f, pixelOmega);
#endif
#ifdef EFFECT_GALAXY
  color += galacticBand(d, f);
#endif
  return color;
}
