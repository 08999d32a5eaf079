// The accretion disk (article §5): a slab of gas in the plane y = 0 between
// uDiskInner (the ISCO) and uDiskOuter, on circular orbits with angular
// momentum along +y. Temperature follows T ∝ r^(−3/4); the texture is fractal
// noise (diskNoise.glsl) sheared by the differential rotation Ω = √(M/r³).

#ifdef EFFECT_DISK  // none of this is compiled without a disk

const float DISK_TWO_PI = 6.283185307179586;
const float DISK_EMISSIVITY = 10.0;
const float DISK_OPACITY = 2.5;

#ifdef DISK_TEXTURE_MIPMAPPED
// The pixel's footprint on the disk's plane: (dx, dz) per pixel across (xy) and down (zw), set by
// the shading pass for each crossing it lights (footprint.glsl); zero elsewhere.
vec4 gDiskFootprint = vec4(0.0);
#endif

// Noise along the orbit, evaluated with the gas moved back by the angle it has
// orbited in `shearTime`: inner gas runs ahead, so blobs wind into spirals.
// The footprint goes into the texture's coordinates (twin: diskTextureFootprint
// in src/physics/footprint.js): d phase = (dφ − t Ω′(r) dr) / 2π, d ln r = dr / r.
float shearedStreaks(vec2 xz, float rho, float phi, float shearTime, int seed) {
#ifdef KERR
  float omega = sqrt(MASS) / (rho * sqrt(rho) + uKerrA * sqrt(MASS));  // Kerr's Ω (keplerOmega in src/physics/kerr.js)
#else
  float omega = sqrt(MASS / (rho * rho * rho));
#endif
#ifdef DISK_TEXTURE_MIPMAPPED
  float omegaPrime = -1.5 * omega * omega * sqrt(rho / MASS);  // dΩ/dr, both holes (keplerOmegaPrime)
  // Across and down: dr = (x dx + z dz) / r, and with φ = atan(−z, x), dφ = (z dx − x dz) / r².
  vec2 dr = vec2(dot(xz, gDiskFootprint.xy), dot(xz, gDiskFootprint.zw)) / rho;
  vec2 dphi = vec2(xz.y * gDiskFootprint.x - xz.x * gDiskFootprint.y, xz.y * gDiskFootprint.z - xz.x * gDiskFootprint.w) / (rho * rho);
  vec2 dPhase = (dphi - shearTime * omegaPrime * dr) / DISK_TWO_PI;
  vec4 footprint = vec4(dPhase.x, dr.x / rho, dPhase.y, dr.y / rho);
#else
  vec4 footprint = vec4(0.0);  // read at one point a pixel
#endif
  return diskNoise((phi - omega * shearTime) / DISK_TWO_PI, log(rho), seed, footprint);
}

// Surface density of the gas at p's radius and azimuth (the vertical profile
// is integrated separately, in diskColumn); 0 off the annulus.
float diskSurfaceDensity(vec3 p) {
  float rho = length(p.xz);
  if (rho < uDiskInner || rho > uDiskOuter) return 0.0;
  float edges = smoothstep(uDiskInner, uDiskInner * 1.08, rho) * (1.0 - smoothstep(uDiskOuter * 0.7, uDiskOuter, rho));
  // φ grows along the gas's motion: with angular momentum +y, x̂ moves towards −ẑ.
  float phi = atan(-p.z, p.x);
#ifdef EFFECT_DISK_ANIMATION
  float streaks = uShearWeight.x * shearedStreaks(p.xz, rho, phi, uShearTime.x, 11)
                + uShearWeight.y * shearedStreaks(p.xz, rho, phi, uShearTime.y, 23);
#else
  // A still disk: one texture, no clocks; the first clock's picture at the moment its weight is 1.
  float streaks = shearedStreaks(p.xz, rho, phi, 0.5 * SHEAR_PERIOD, 11);
#endif
  float clumps = smoothstep(0.2, 0.9, streaks);
  return edges * (0.2 + 1.8 * clumps * clumps);
}

// Abramowitz & Stegun 7.1.26, |error| < 1.5e-7.
float erfApprox(float x) {
  float t = 1.0 / (1.0 + 0.3275911 * abs(x));
  float y = 1.0 - t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429)))) * exp(-x * x);
  return sign(x) * y;
}

// ∫ exp(−(y/σ)²) ds along the straight segment p → pn, σ = h/2: the vertical
// profile integrated exactly, so a step that lands a few samples, or none,
// inside the thin slab neither bands the image into rings nor skips the disk.
float diskColumn(vec3 p, vec3 pn) {
  float sigma = 0.5 * uDiskHalfThickness;
  float ds = length(pn - p);
  float dy = pn.y - p.y;
  if (abs(dy) < 1e-3 * sigma) {
    float y = 0.5 * (p.y + pn.y) / sigma;
    return ds * exp(-y * y);
  }
  return ds / abs(dy) * sigma * 0.886226925 * abs(erfApprox(pn.y / sigma) - erfApprox(p.y / sigma));
}

// The point of the segment p → pn nearest the disk plane.
vec3 nearestToPlane(vec3 p, vec3 pn) {
  if (p.y != 0.0 && sign(p.y) != sign(pn.y)) return mix(p, pn, p.y / (p.y - pn.y));
  return abs(p.y) < abs(pn.y) ? p : pn;
}

// Emitted radiance per unit length at p for light leaving along the traced
// ray's reverse: blackbody colour at the observed temperature g·T, intensity
// ∝ T⁴ locally and ∝ g³ for beaming (I_ν/ν³ is invariant).
vec3 diskEmission(vec3 p, vec3 rayDirection, float density) {
  float rho = length(p.xz);
#ifdef KERR
  // With a spin the temperature is given at 3 rs, the inner edge at rest: the
  // same disk keeps its look, and the gas the spin lets closer in is hotter.
  float T = uDiskTemperature * pow(rho / R_ISCO, -0.75);
#else
  float T = uDiskTemperature * pow(rho / uDiskInner, -0.75);
#endif
  float g = diskRedshift(p, rayDirection);
  float brightness = DISK_EMISSIVITY * pow(T / uDiskTemperature, 4.0);
#ifdef EFFECT_BEAMING
  brightness *= g * g * g;
#endif
  return planckChromaticity(g * T) * brightness * density;
}

#ifdef EFFECT_DISK_VOLUME
// Light from the Verlet step p → pn, taken as a homogeneous slab of gas:
// column Σ = ∫ρ ds, optical depth κΣ, and the exact solution of the transfer
// equation across it.
void diskSegmentLight(vec3 p, vec3 pn, vec3 vn, inout vec3 radiance, inout float transmittance) {
  float column = diskColumn(p, pn);
  if (column <= 1e-6) return;
  vec3 q = nearestToPlane(p, pn);
  float sigma = diskSurfaceDensity(q) * column;
  if (sigma <= 0.0) return;
  float absorbed = 1.0 - exp(-DISK_OPACITY * sigma);
  radiance += transmittance * diskEmission(q, vn, 1.0) * absorbed / DISK_OPACITY;
  transmittance *= 1.0 - absorbed;
}
#endif

// Light from a crossing of the disk plane at `point` with unit direction n
// (the plane march, which lands a step on each crossing): the whole vertical
// profile at once, a column σ√π/|n_y| of gas (capped for grazing rays).
// With EFFECT_DISK_VOLUME the column is gathered from DISK_VOLUME_SAMPLES points
// along the ray's chord through the slab, so an oblique ray sees the texture
// at the heights and radii it really passes; without, from the crossing alone.
#ifdef EFFECT_DISK_VOLUME
const int DISK_VOLUME_SAMPLES = 4;
#endif

void diskCrossingLight(vec3 point, vec3 n, inout vec3 radiance, inout float transmittance) {
  float sigma = 0.5 * uDiskHalfThickness;
  float slant = max(abs(n.y), 1e-3);
  float column = min(sigma * 1.7724538509055159 / slant, 2.0 * uDiskOuter);
#ifdef EFFECT_DISK_VOLUME
  // The chord spans |y| < 2σ; sample its middle points, each weighted by the
  // Gaussian profile, normalised so the total column stays σ√π/|n_y|.
  float chord = min(4.0 * sigma / slant, 2.0 * uDiskOuter);
  float surface = 0.0;
  float weights = 0.0;
  for (int i = 0; i < DISK_VOLUME_SAMPLES; i++) {
    float s = ((float(i) + 0.5) / float(DISK_VOLUME_SAMPLES) - 0.5) * chord;
    vec3 q = point + n * s;
    float weight = exp(-(q.y / sigma) * (q.y / sigma));
    surface += weight * diskSurfaceDensity(q);
    weights += weight;
  }
  surface /= weights;
#else
  float surface = diskSurfaceDensity(point);
#endif
  if (surface <= 0.0) return;
  float absorbed = 1.0 - exp(-DISK_OPACITY * surface * column);
  radiance += transmittance * diskEmission(point, n, 1.0) * absorbed / DISK_OPACITY;
  transmittance *= 1.0 - absorbed;
}

#endif  // EFFECT_DISK
