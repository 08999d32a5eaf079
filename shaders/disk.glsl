// The accretion disk (article §5): a slab of gas in the plane y = 0 between
// uDiskInner (the ISCO) and uDiskOuter, on circular orbits with angular
// momentum along +y. Temperature follows T ∝ r^(−3/4); the texture is fractal
// noise sheared by the differential rotation Ω = √(M/r³).

const float DISK_TWO_PI = 6.283185307179586;
const float DISK_STREAK_CELLS = 9.0;   // noise cells around the orbit: long streaks along φ
const float DISK_RING_CELLS = 14.0;    // noise cells per unit of ln r: fine rings across
const float DISK_EMISSIVITY = 6.0;
const float DISK_OPACITY = 8.0;

// Noise along the orbit, evaluated with the gas moved back by the angle it has
// orbited in `shearTime`: inner gas runs ahead, so blobs wind into spirals.
float shearedStreaks(float rho, float phi, float shearTime, int seed) {
  float omega = sqrt(MASS / (rho * rho * rho));
  float phase = (phi - omega * shearTime) / DISK_TWO_PI;
  vec2 x = vec2(phase * DISK_STREAK_CELLS, log(rho) * DISK_RING_CELLS);
  return periodicFbm(x, DISK_STREAK_CELLS, seed);
}

// Gas density at p, 0 outside the slab.
float diskDensity(vec3 p) {
  float rho = length(p.xz);
  float h = uDiskHalfThickness;
  if (abs(p.y) >= h || rho < uDiskInner || rho > uDiskOuter) return 0.0;
  float vertical = exp(-4.0 * (p.y / h) * (p.y / h));
  float edges = smoothstep(uDiskInner, uDiskInner * 1.08, rho) * (1.0 - smoothstep(uDiskOuter * 0.7, uDiskOuter, rho));
  // φ grows along the gas's motion: with angular momentum +y, x̂ moves towards −ẑ.
  float phi = atan(-p.z, p.x);
  float streaks = uShearWeight.x * shearedStreaks(rho, phi, uShearTime.x, 11)
                + uShearWeight.y * shearedStreaks(rho, phi, uShearTime.y, 23);
  float clumps = smoothstep(0.25, 0.85, streaks);
  return vertical * edges * (0.15 + 1.6 * clumps * clumps);
}

// Emitted radiance per unit length at p for light leaving along the traced
// ray's reverse: blackbody colour at the observed temperature g·T, intensity
// ∝ T⁴ locally and ∝ g³ for beaming (I_ν/ν³ is invariant).
vec3 diskEmission(vec3 p, vec3 rayDirection, float density) {
  float rho = length(p.xz);
  float T = uDiskTemperature * pow(rho / uDiskInner, -0.75);
  float g = diskRedshift(p, rayDirection);
  float brightness = DISK_EMISSIVITY * pow(T / uDiskTemperature, 4.0);
#ifdef EFFECT_BEAMING
  brightness *= g * g * g;
#endif
  return planckChromaticity(g * T) * brightness * density;
}
