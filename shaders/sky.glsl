// The background (article §7): a procedural starfield and a faint galactic
// band, looked up with the ray's direction at infinity, so lensing bends
// them for free.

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

#ifdef EFFECT_STARS
const int STAR_LAYERS = 2;
const float STAR_CELLS[2] = float[2](36.0, 80.0);     // cells across one radian
const float STAR_CHANCE[2] = float[2](0.07, 0.1);    // chance that a cell holds a star
const float STAR_FLUX[2] = float[2](1.0, 0.4);
const float STAR_SIGMA = 0.07;                        // star radius, in cells, before pixel blur

// One star per lattice cell of d·cells, jittered inside it; the 2×2×2 cells
// nearest d are searched, so a star blurred to at most half a cell is never clipped.
vec3 starLayer(vec3 d, int layer) {
  float cells = STAR_CELLS[layer];
  vec3 q = d * cells;
  vec3 base = floor(q - 0.5);
  // Blur each star to at least ~0.6 pixel so it cannot fall between pixels.
  float sigma = max(STAR_SIGMA, 0.6 * uPixelAngle * cells);
  float fluxScale = (STAR_SIGMA * STAR_SIGMA) / (sigma * sigma);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < 8; i++) {
    ivec3 cell = ivec3(base) + ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    vec3 h = hash3(cell + ivec3(0, 0, 104729 * layer));
    if (h.x > STAR_CHANCE[layer]) continue;
    vec3 jitter = vec3(h.y, h.z, fract(h.x * 97.0)) - 0.5;
    vec3 star = normalize(vec3(cell) + 0.5 + 0.4 * jitter);
    float dist = length(d - star) * cells;  // chord ≈ angle, in cells
    if (dist > 3.0 * sigma) continue;
    float flux = STAR_FLUX[layer] * (0.03 + 2.5 * pow(fract(h.y * 31.0), 8.0));
    float g = SKY_G;
    vec3 tint = planckChromaticity(g * mix(2800.0, 12000.0, h.z * h.z)) * skyBrightness(g);
    sum += tint * flux * fluxScale * exp(-0.5 * dist * dist / (sigma * sigma));
  }
  return sum;
}
#endif

#ifdef EFFECT_GALAXY
const float GALAXY_TEMPERATURE = 6500.0; // K, for the band's shift only
vec3 galacticBand(vec3 d) {
  vec3 normal = normalize(vec3(0.25, 1.0, 0.4));
  float latitude = dot(d, normal);
  float band = exp(-latitude * latitude / 0.03);
  float dust = galaxyDust(d);
  vec3 color = vec3(0.55, 0.5, 0.62);
#if defined(EFFECT_SKY_SHIFT) && defined(CAMERA_MOVING)
  // The band's light taken as a blackbody at GALAXY_TEMPERATURE, its hue moved as g·T moves it.
  float g = skyShift();
  color *= planckChromaticity(g * GALAXY_TEMPERATURE) / planckChromaticity(GALAXY_TEMPERATURE) * skyBrightness(g);
#endif
  return color * 0.05 * band * dust * dust;
}
#endif

vec3 sky(vec3 d) {
  vec3 color = vec3(0.0);
#ifdef EFFECT_STARS
  for (int layer = 0; layer < STAR_LAYERS; layer++) color += starLayer(d, layer);
#endif
#ifdef EFFECT_GALAXY
  color += galacticBand(d);
#endif
  return color;
}
