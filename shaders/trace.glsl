// in:   a pixel
// out:  its March: fate, light, direction at infinity, g, by the march the defines choose
// twin: tracePixel in src/physics/trace.js
//
// One pixel's ray, from the camera to its fate: the march the preset asks for,
// then the exact capture criterion where the preset guards fates. Shared by
// the single pass, the geometry pass and the shading pass's re-marches.

March tracePixel(vec2 pixel) {
  vec3 p = uCameraPosition;
  vec3 v = cameraRay(pixel, gObserverShift);
#ifdef CAMERA_RAIN
  if (gRainDark) return March(FATE_HORIZON, false, vec3(0.0), 1.0, v, 0.0);  // E ≤ 0: no sky of ours (rain.glsl)
#endif
#if !defined(EFFECT_LENSING)
  March m = marchStraight(p, v);
#elif defined(KERR)
  March m = marchKerr(v);
#elif defined(GEOMETRY_TABLE)
  March m = marchTable(p, v);  // the camera radius's ray table, marching what it leaves (rayTable.glsl)
#elif defined(METHOD_PLANE)
  March m = marchPlane(p, v);
#else
  March m = marchVerlet(p, v);
#endif

#if defined(FATE_GUARD) && defined(EFFECT_LENSING) && !defined(KERR)
  // Near bc the march's own error decides the outcome: a fate that contradicts
  // the exact capture criterion is reported as undecided, not drawn wrong.
  vec3 hv = cross(p, v);
  float h2 = dot(hv, hv);
  float r0 = length(p);
#ifdef CAMERA_RAIN
  float b = inversesqrt(gRainInvB2);  // the rain frame's own b: inside, 1 − h²/r³ is cancellation (rain.glsl)
#else
  float b = sqrt(h2 / (1.0 - h2 / (r0 * r0 * r0)));
#endif
  bool fallsIn = exactFate(r0, dot(p, v) < 0.0, b);
  if (m.fate != FATE_UNDECIDED && (m.fate == FATE_HORIZON) != fallsIn) m.fate = FATE_UNDECIDED;
#endif
  return m;
}

// A ray whose state went NaN or infinite is a bug, never a silent colour:
// the fate view marks it white (an impossible class) and the colour view magenta.
bool brokenMarch(March m) {
  return any(isnan(m.direction)) || any(isinf(m.direction));
}
