// in:   a ray's position and h² (the Verlet march's state), the preset's step rule
// out:  the force, the adaptive step, the slab test, the sphere entry and the exact fate
// twin: src/physics/integrator.js
//
// The ray march of article §4; twin of src/physics/integrator.js.
// A photon moves in the flat embedding under the exact equivalent force
// a = −(3/2) h² x / r⁵ with h = |x × v| conserved, marched by velocity Verlet
// with the preset's adaptive step (STEP_FACTOR, MIN_STEP, MAX_STEP, DISK_STEP).

#if defined(EFFECT_LENSING) && !defined(METHOD_PLANE)  // the Verlet march's pieces; the plane march has its own (plane.glsl)

vec3 accel(vec3 p, float h2) {
  float r2 = dot(p, p);
  float r = sqrt(r2);
  return -1.5 * h2 * p / (r2 * r2 * r);
}

bool insideDiskSlab(vec3 p) {
#ifdef EFFECT_DISK
  float r = length(p);
  return abs(p.y) < uDiskHalfThickness && r > uDiskInner - uDiskHalfThickness && r < uDiskOuter + uDiskHalfThickness;
#else
  return false;
#endif
}

float stepSize(vec3 p) {
  float dt = clamp(STEP_FACTOR * length(p), MIN_STEP, MAX_STEP);
  if (insideDiskSlab(p)) dt = min(dt, DISK_STEP);
  return dt;
}

// Distance along the unit direction d from p into the sphere |x| = R, or −1
// when the line misses it or points away. disc = R² − |p⊥|² from the part of
// p across the line: pd² − (|p|² − R²) would subtract two numbers of size r0²
// and in float32 beyond r0 ≈ 2e5 miss the sphere at random (guarded by
// tests/stability/shadow.test.js). The root is c / (−pd + √disc), free of
// cancellation too.
float distanceToSphere(vec3 p, vec3 d, float R) {
  float pd = dot(p, d);
  vec3 perp = p - pd * d;
  float disc = R * R - dot(perp, perp);
  if (pd >= 0.0 || disc < 0.0) return -1.0;
  return (dot(p, p) - R * R) / (-pd + sqrt(disc));
}

// The velocity on arriving at p (radius R) along the straight asymptote from
// radius r0: the tangential part keeps h = R·|v_t|, the radial part grows as
// the first integral |v|² − h²/r³ = const requires.
vec3 enterSphere(vec3 p, vec3 v, float h2, float r0) {
  float R = length(p);
  vec3 rhat = p / R;
  float vr = dot(v, rhat);
  vec3 vt = v - vr * rhat;
  float vrNew = -sqrt(vr * vr + h2 * (1.0 / (R * R * R) - 1.0 / (r0 * r0 * r0)));
  return vt + vrNew * rhat;
}

#endif

// The exact fate of a ray leaving radius r0 with impact parameter b (article §3;
// twin: exactFate in src/physics/integrator.js, which names the fate where this
// answers "falls in"): below bc nothing turns it round, so it falls in if it
// starts inward; above bc it turns on its own side of the photon sphere.
bool exactFate(float r0, bool inward, float b) {
  return b < B_CRIT ? inward : r0 <= R_PHOTON;
}
