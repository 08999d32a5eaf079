// in:   the camera's position and a ray's direction
// out:  a March: the ball of radius 1 or the sky, and the disk crossed once
// twin: src/physics/straight.js
//
// Rays without gravity, for the lensing switch's side-by-side comparison;
// twin of src/physics/straight.js. The horizon is a black ball of radius 1,
// the disk a flat annulus crossed once.

March marchStraight(vec3 origin, vec3 d) {
  March m = March(FATE_ESCAPED, false, vec3(0.0), 1.0, d, 0.0);
  float along = -dot(origin, d);
  vec3 closest = origin + d * max(0.0, along);
  bool hits = along > 0.0 && dot(closest, closest) < R_HORIZON * R_HORIZON;
  float sHit = hits ? along - sqrt(R_HORIZON * R_HORIZON - dot(closest, closest)) : 1e30;
  if (hits) m.fate = FATE_HORIZON;
#ifdef EFFECT_DISK
  if (origin.y != 0.0 && origin.y * d.y < 0.0) {
    float s = -origin.y / d.y;
    vec3 point = origin + d * s;
    point.y = 0.0;
    float r = length(point);
    if (s < sHit && r >= uDiskInner && r <= uDiskOuter) {
      m.crossedDisk = true;
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
      diskCrossing(point, d, m);  // crossing.glsl: the one crossing, so never a full target
#endif
    }
  }
#endif
  return m;
}
