// What a march does where its ray crosses the disk's annulus, written once for
// the three marches (plane.glsl, kerr.glsl, straight.glsl): the geometry pass
// records the crossing, whose light is the shading pass's (gbuffer.glsl);
// every other pass lights it now, and the 'shift' output keeps the first
// crossing's g. `point` is the gas's place, `n` the ray's direction there.
// Returns true when the geometry targets are full and the march may stop.
// (The CPU marches list their crossings; trace.js lights none of them.)

#if defined(EFFECT_DISK) && !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
bool diskCrossing(vec3 point, vec3 n, inout March m) {
#if defined(PASS_GEOMETRY)
  recordCrossing(point, n);
  return crossingsFull();
#else
#ifdef OUTPUT_SHIFT
  if (m.diskShift == 0.0) m.diskShift = diskRedshift(point, n);
#endif
  diskCrossingLight(point, n, m.radiance, m.transmittance);
  return false;
#endif
}
#endif
