// in:   the camera's position and a ray's coordinate direction
// out:  a March: fate, the disk's light gathered step by step, the final direction
// twin: marchVerlet in src/physics/integrator.js
//
// The seed's march (article §4): velocity Verlet on a = −(3/2) h² x / r⁵ in 3-D
// with the adaptive step of integrator.glsl, stopping at the horizon or past
// ESCAPE_RADIUS; the disk is integrated volumetrically, step by step. Twin of
// traceRay's Verlet branch in src/physics/integrator.js.

// The crossing of y = 0 between p and pn, if it lies on the disk's annulus.
bool crossesAnnulus(vec3 p, vec3 pn) {
  if (p.y == 0.0 || sign(p.y) == sign(pn.y)) return false;
  float rc = length(mix(p, pn, p.y / (p.y - pn.y)).xz);
  return rc >= uDiskInner && rc <= uDiskOuter;
}

March marchVerlet(vec3 p, vec3 v) {
  March m = March(FATE_UNDECIDED, false, vec3(0.0), 1.0, v, 0.0);
  vec3 hv = cross(p, v);
  float h2 = dot(hv, hv);  // conserved along the ray: computed once
  float r0 = length(p);

  // A camera beyond the escape radius goes straight to that sphere: the bending
  // left out there is below what the march ignores past it (≈ 3b³/8r⁴).
  if (r0 > ESCAPE_RADIUS) {
    float s = distanceToSphere(p, v, ESCAPE_RADIUS);
    if (s < 0.0) {
      m.fate = FATE_ESCAPED;
      return m;
    }
    vec3 pn = p + v * s;
#ifdef EFFECT_DISK
    m.crossedDisk = crossesAnnulus(p, pn);
#endif
    v = enterSphere(pn, v, h2, r0);
    p = pn;
  }

  for (int i = 0; i < MAX_STEPS; i++) {
    float dt = stepSize(p);
    vec3 a1 = accel(p, h2);
    vec3 pn = p + v * dt + 0.5 * a1 * dt * dt;
    vec3 a2 = accel(pn, h2);
    vec3 vn = v + 0.5 * (a1 + a2) * dt;
#ifdef EFFECT_DISK
    m.crossedDisk = m.crossedDisk || crossesAnnulus(p, pn);
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
#ifdef EFFECT_DISK_VOLUME
    diskSegmentLight(p, pn, vn, m.radiance, m.transmittance);
#else
    // A thin disk: all its light where the step crosses the plane.
    if (p.y != 0.0 && sign(p.y) != sign(pn.y)) {
      float t = p.y / (p.y - pn.y);
      vec3 q = mix(p, pn, t);
      q.y = 0.0;
      diskCrossingLight(q, normalize(mix(v, vn, t)), m.radiance, m.transmittance);
    }
#endif
#endif
#endif
    p = pn;
    v = vn;
    m.direction = normalize(v);
    float r = length(p);
    if (r < R_HORIZON) {
      m.fate = FATE_HORIZON;
      return m;
    }
    if (r > ESCAPE_RADIUS && dot(p, v) > 0.0) {
      m.fate = FATE_ESCAPED;
      return m;
    }
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
    if (m.transmittance < OPAQUE_TRANSMITTANCE) break;  // opaque gas hides the rest of the ray
#endif
  }
  return m;
}
