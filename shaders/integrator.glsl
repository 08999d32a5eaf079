// The ray march of article §4; twin of src/physics/integrator.js.
// A photon moves in the flat embedding under the exact equivalent force
// a = −(3/2) h² x / r⁵ with h = |x × v| conserved, marched by velocity Verlet
// with the preset's adaptive step (STEP_FACTOR, MIN_STEP, MAX_STEP, DISK_STEP).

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
// when the line misses it or points away. Written as c / (−pd + √disc) so a
// far camera does not lose the answer to cancellation.
float distanceToSphere(vec3 p, vec3 d, float R) {
  float pd = dot(p, d);
  float c = dot(p, p) - R * R;
  float disc = pd * pd - c;
  if (pd >= 0.0 || disc < 0.0) return -1.0;
  return c / (-pd + sqrt(disc));
}
