// in:   the pixel's photon (kerrCamera.glsl), the spin, the preset's step rule
// out:  a March: fate, the disk's crossings landed on (crossing.glsl), the direction at infinity
// twin: marchKerr in src/physics/kerrMarch.js
//
// The Kerr march: a spinning hole's rays; twin of
// src/physics/kerrMarch.js, which argues the formulation and is tested
// against the exact reference. In Mino time λ: u = 1/r with the polynomial
// u″ = R̃′(u)/2, the point n̂ on the unit sphere with n̂″ = −|n̂′|² n̂ + a² n_y (ŷ − n_y n̂)
// (|n̂′|² = η + ξ² + a² n_y², from the constants)
// (no pole), and the frame dragging as a quadrature φ_d about ŷ. A step
// lands on each crossing of the disk plane (n_y = 0) and on u = 0 (infinity).

// (u, w) → (w, u″), u″ = (2χ − K)u + 3MK u² + 2(χ² − a²K)u³.
vec2 kerrRadialRate(vec2 q) {
  float u = q.x;
  float chi = gKerr.chi;
  float k = gKerr.k;
  float cubic = 2.0 * (chi * chi - uKerrA * uKerrA * k);
  return vec2(q.y, u * (2.0 * chi - k + u * (3.0 * MASS * k + u * cubic)));
}

// ds/dλ (twin: kerrRates); |n̂′|² from the photon's constants, η + ξ² + a² n_y².
KerrRay kerrRates(KerrRay s) {
  float pull = uKerrA * uKerrA * s.n.y;
  float speed2 = gKerr.eta + gKerr.xi * gKerr.xi + pull * s.n.y;
  vec3 toAxis = vec3(0.0, 1.0, 0.0) - s.n.y * s.n;
  vec3 accel = -speed2 * s.n + pull * toAxis;
  return KerrRay(kerrRadialRate(s.radial), s.v, accel);
}

KerrRay kerrAdd(KerrRay s, KerrRay d, float f) {
  return KerrRay(s.radial + f * d.radial, s.n + f * d.n, s.v + f * d.v);
}

// The frame dragging's dφ/dλ of the backward ray (twin: kerrDragRate).
float kerrDragRate(float u) {
  float a = uKerrA;
  return -(a * u * (2.0 * MASS - a * gKerr.xi * u)) / (1.0 - 2.0 * MASS * u + a * a * u * u);
}

// One RK4 step of (s, φ_d) over h (twin: kerrRk4).
KerrRay kerrRk4(KerrRay s, float h, out float drag) {
  KerrRay k1 = kerrRates(s);
  KerrRay s2 = kerrAdd(s, k1, 0.5 * h);
  KerrRay k2 = kerrRates(s2);
  KerrRay s3 = kerrAdd(s, k2, 0.5 * h);
  KerrRay k3 = kerrRates(s3);
  KerrRay s4 = kerrAdd(s, k3, h);
  KerrRay k4 = kerrRates(s4);
  drag = (h / 6.0) * (kerrDragRate(s.radial.x) + 2.0 * kerrDragRate(s2.radial.x) + 2.0 * kerrDragRate(s3.radial.x) + kerrDragRate(s4.radial.x));
  KerrRay sum = kerrAdd(kerrAdd(kerrAdd(k1, k2, 2.0), k3, 2.0), k4, 1.0);
  return kerrAdd(s, sum, h / 6.0);
}

// The step in λ (twin: kerrStep; the rule is argued there).
float kerrStep(KerrRay s) {
  float a = uKerrA;
  float u = s.radial.x;
  float w = s.radial.y;
  float radial = w / max(u, U_FLOOR);
  float dragging = abs(a / MASS) * w * (2.0 * a * a * u - 2.0 * MASS) / (1.0 - 2.0 * MASS * u + a * a * u * u);
  return STEP_FACTOR * inversesqrt(dot(s.v, s.v) + radial * radial + dragging * dragging);
}

// One Newton step from the step's start, its iterate an RK4 step (twin:
// kerrLand, which says why one): onto u = 0 (plane false) or n_y = 0 (plane true).
float kerrLand(KerrRay s, float h, bool plane) {
  float drag;
  KerrRay e = kerrRk4(s, h, drag);
  return h - (plane ? e.n.y / e.v.y : e.radial.x / e.radial.y);
}

// v turned by φ about ŷ, x̂ towards −ẑ (twin: turnAboutAxis).
vec3 turnAboutAxis(vec3 v, float phi) {
  float c = cos(phi);
  float s = sin(phi);
  return vec3(c * v.x + s * v.z, v.y, c * v.z - s * v.x);
}

// The backward ray's unit direction at a crossing (twin: kerrCrossingDirection).
vec3 kerrCrossingDirection(KerrRay s, float drag) {
  float u = s.radial.x;
  float r = 1.0 / u;
  float rate = kerrDragRate(u);
  vec3 d = (-s.radial.y / (u * u)) * s.n + r * s.v + r * rate * vec3(s.n.z, 0.0, -s.n.x);
  return normalize(turnAboutAxis(d, drag));
}

March marchKerr(vec3 local) {
  March m = March(FATE_UNDECIDED, false, vec3(0.0), 1.0, local, 0.0);
  KerrRay s = gKerr.start;
  float phiDrag = 0.0;
  for (int i = 0; i < MAX_STEPS; i++) {
    float h = kerrStep(s);
    float drag;
    KerrRay next = kerrRk4(s, h, drag);
    // A crossing of the disk plane first (k = 0), if the ray meets it before infinity; then
    // infinity (k = 1). Both land through one call site: a compiler that inlines every call
    // (SwiftShader's does) then holds three RK4 steps here, not five.
    bool landing = false;
    for (int k = 0; k < 2; k++) {
      bool plane = k == 0;
      if (plane ? !(s.n.y * next.n.y < 0.0) : landing || !(next.radial.x <= 0.0)) continue;
      float hc = kerrLand(s, plane ? h * s.n.y / (s.n.y - next.n.y) : -s.radial.x / s.radial.y, plane);
      float dragc;
      KerrRay landed = kerrRk4(s, hc, dragc);
      if (!plane) {
        m.fate = FATE_ESCAPED;
        m.direction = normalize(turnAboutAxis(landed.n, phiDrag + dragc));
        return m;
      }
      landing = landed.radial.x > 0.0;
      if (landing) {
        h = hc;
        next = landed;
        drag = dragc;
        next.n.y = 0.0;  // exactly on it: the next step must not find this crossing again
      }
    }
#ifdef PASS_GEOMETRY
    gSweep += h * length(s.v);  // the angle turned, for antialiasing's edges (gbuffer.glsl)
#endif
    s = next;
    phiDrag += drag;
#ifdef EFFECT_DISK
    // inner ≤ r ≤ outer, tested as u·inner ≤ 1 ≤ u·outer: no division in the loop.
    if (landing && s.radial.x * uDiskInner <= 1.0 && s.radial.x * uDiskOuter >= 1.0) {
      m.crossedDisk = true;
      float r = 1.0 / s.radial.x;
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
      vec3 place = turnAboutAxis(s.n, phiDrag);
      vec3 point = r * normalize(vec3(place.x, 0.0, place.z));  // the gas's place, at BL radius r
      vec3 n = kerrCrossingDirection(s, phiDrag);
      if (diskCrossing(point, n, m)) break;  // crossing.glsl
#endif
    }
#endif
    if (s.radial.x > uKerrLimits.x || (s.radial.y > 0.0 && s.radial.x > uKerrLimits.y)) {
      m.fate = FATE_HORIZON;
      return m;
    }
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION) && !defined(PASS_GEOMETRY)
    if (m.transmittance < OPAQUE_TRANSMITTANCE) break;  // opaque gas hides the rest of the ray
#endif
  }
  return m;
}
