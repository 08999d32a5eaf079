// in:   a crossing's point and the ray's direction there (and with KERR the pixel's photon)
// out:  g = ν_camera/ν_gas, each part under its effect switch
// twin: src/physics/redshift.js (kerrDiskRedshift in src/physics/kerrMarch.js with KERR)
//
// The disk's frequency shift g = ν_obs / ν_emit (article §6); twin of
// src/physics/redshift.js. In the static frame at the emitter the gas moves
// at β = √(M/(r − 2M)) along φ̂ = ŷ × r̂ (angular momentum along +y) and
//   g = √(1 − 1/r) / [γ (1 − β·n̂)] / √(1 − 1/r_obs),
// n̂ the physical photon's direction (the traced ray reversed) in that frame.
// The switches split g into its gravitational and Doppler parts; a moving
// camera's own factor γ(1 + β·n̂) (gObserverShift, from cameraRay) counts as
// Doppler. The CPU composes the same product: diskRedshift × cameraRay's shift.

#ifdef EFFECT_DISK  // only the disk's light is shifted

#ifdef KERR
// A spinning hole (twin: kerrDiskRedshift in src/physics/kerrMarch.js): the
// gravitational part is what a ZAMO at the gas would see, E_cam/E_zamo; the
// Doppler part the gas's motion through that ZAMO's frame, v = ϖ(Ω − ω)/α.
// Both need only the radius and the photon's ξ: the ray's direction is unused.
float diskRedshift(vec3 point, vec3 rayDirection) {
  float r = length(point.xz);
  float a = uKerrA;
  float delta = r * r - 2.0 * MASS * r + a * a;
  float bigA = (r * r + a * a) * (r * r + a * a) - a * a * delta;
  float omega = 2.0 * MASS * a * r / bigA;
  float alpha = r * sqrt(delta / bigA);
  float ezamo = (1.0 - omega * gKerr.xi) / alpha;
  float g = 1.0;
#ifdef EFFECT_GRAVITATIONAL_REDSHIFT
  g *= gKerr.ecam / ezamo;
#endif
#ifdef EFFECT_DOPPLER
  g *= gObserverShift;  // a moving camera's own factor, against the ZAMO (1 at rest)
  float varpi = sqrt(bigA) / r;
  float v = varpi * (sqrt(MASS) / (r * sqrt(r) + a * sqrt(MASS)) - omega) / alpha;
  g *= sqrt(1.0 - v * v) / (1.0 - v * gKerr.xi / (varpi * ezamo));
#endif
  return g;
}
#else

#ifdef EFFECT_DOPPLER
float orbitalSpeed(float r) {
  return sqrt(MASS / (r - 2.0 * MASS));
}
#endif

float diskRedshift(vec3 point, vec3 rayDirection) {
  float g = 1.0;
#ifdef EFFECT_GRAVITATIONAL_REDSHIFT
  g *= sqrt(1.0 - R_HORIZON / length(point)) * uObserverFactorInv;
#endif
#ifdef EFFECT_DOPPLER
  g *= gObserverShift; // the camera's own motion (1 at rest)
  float beta = orbitalSpeed(length(point));
  vec3 n = -coordinateToLocal(point, rayDirection);
  vec3 phiHat = normalize(vec3(point.z, 0.0, -point.x));  // ŷ × point
  g /= inversesqrt(1.0 - beta * beta) * (1.0 - beta * dot(phiHat, n));
#endif
  return g;
}

#endif  // KERR
#endif  // EFFECT_DISK
