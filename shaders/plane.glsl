// in:   the camera's position and a ray's coordinate direction
// out:  a March: fate, the disk's crossings landed on (crossing.glsl), the direction at infinity
// twin: src/physics/plane.js
//
// The ray in its own plane (article §4, "a better march"); twin of
// src/physics/plane.js. Every ray stays in the plane of its start position e₁
// and direction; there u = 1/r obeys u'' + u = (3/2)u² in the azimuth φ,
// integrated with RK4 and rebuilt as x = (1/u)(cos φ e₁ + sin φ e₂). Steps
// land exactly on the disk plane's crossings (φ = first + kπ), and a ray
// escapes where u reaches 0, at infinity, with no bending left undone.

vec2 rk4Step(vec2 s, float dphi) {
  // s = (u, w = du/dφ); u'' = 1.5u² − u.
  vec2 k1 = vec2(s.y, 1.5 * s.x * s.x - s.x);
  vec2 a = s + 0.5 * dphi * k1;
  vec2 k2 = vec2(a.y, 1.5 * a.x * a.x - a.x);
  vec2 b = s + 0.5 * dphi * k2;
  vec2 k3 = vec2(b.y, 1.5 * b.x * b.x - b.x);
  vec2 c = s + dphi * k3;
  vec2 k4 = vec2(c.y, 1.5 * c.x * c.x - c.x);
  return s + (dphi / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// At most STEP_FACTOR, shorter where u changes fast against its own size.
float planeStep(float u, float w) {
  float su = max(u, U_FLOOR);
  return STEP_FACTOR * inversesqrt(1.0 + (w / su) * (w / su));
}

// Newton on u(φ∞) = 0 from (u, w) at φ, each iterate an RK4 step from the same start.
vec3 skyAt(vec3 e1, vec3 e2, vec2 s, float phi) {
  float dphi = -s.x / s.y;
  for (int i = 0; i < 2; i++) {
    vec2 e = rk4Step(s, dphi);
    dphi -= e.x / e.y;
  }
  float phiInf = phi + dphi;
  return cos(phiInf) * e1 + sin(phiInf) * e2;
}

// Where the orbital plane meets y = 0: y(φ) ∝ e₁.y cos φ + e₂.y sin φ vanishes at
// φ = first + kπ (twin: firstCrossing in src/physics/plane.js). Returns
// (first, k), k the index of the first crossing after the march's start at
// φ = `after`; an orbit in the disk plane never crosses it: first = 1e30, so
// no step ever lands.
vec2 firstCrossing(vec3 e1, vec3 e2, float after) {
  if (length(vec2(e1.y, e2.y)) < 1e-7) return vec2(1e30, 0.0);
  float first = atan(e2.y, e1.y) + 1.5707963267948966;
  return vec2(first, floor((after + 1e-6 - first) / 3.141592653589793) + 1.0);
}

#ifdef CAMERA_RAIN
// The azimuth a ray traced back from inside the horizon sweeps as it rises to it
// (twin: insideSweep in src/physics/plane.js): ∫ du/√P, P = u³ − u² + 1/b² ≥ 1/b²,
// by 16-point Gauss–Legendre in ln u. RK4 in φ loses the first integral there.
const float GAUSS_X[8] = float[8](0.0950125098, 0.2816035508, 0.4580167777, 0.6178762444, 0.7554044084, 0.8656312024, 0.9445750231, 0.9894009350);
const float GAUSS_W[8] = float[8](0.1894506105, 0.1826034150, 0.1691565194, 0.1495959888, 0.1246289713, 0.0951585117, 0.0622535239, 0.0271524594);
float insideSweep(float u0, float invB2) {
  float halfSpan = 0.5 * log(u0);
  float sum = 0.0;
  for (int i = 0; i < 8; i++) {
    for (int j = 0; j < 2; j++) {
      float u = exp(halfSpan * (1.0 + (j == 0 ? -GAUSS_X[i] : GAUSS_X[i])));
      sum += GAUSS_W[i] * u * inversesqrt(u * u * u - u * u + invB2);
    }
  }
  return halfSpan * sum;
}
#endif

March marchPlane(vec3 origin, vec3 d) {
  March m = March(FATE_UNDECIDED, false, vec3(0.0), 1.0, d, 0.0);
  float r0 = length(origin);
  vec3 e1 = origin / r0;
  float vr = dot(d, e1);
  vec3 t = d - vr * e1;
  float s = length(t);
  if (s < 1e-7) {
    // h = 0: along a radius, straight in or straight out (a radius meets y = 0 only behind the horizon).
    m.fate = vr < 0.0 ? FATE_HORIZON : FATE_ESCAPED;
    return m;
  }
  vec3 e2 = t / s;
  vec2 state = vec2(1.0 / r0, -(vr / s) / r0);
  float phi = 0.0;
#ifdef CAMERA_RAIN
  // The rain camera's 1/b² (rain.glsl); traced back from inside, the leg up to the horizon by quadrature.
  state.y = sign(state.y) * sqrt(max(0.0, state.x * state.x * state.x - state.x * state.x + gRainInvB2));
  if (state.x > 1.0 / R_HORIZON && state.y < 0.0) {
    phi = insideSweep(state.x, gRainInvB2);
    state = vec2(1.0 / R_HORIZON, -sqrt(gRainInvB2));
  }
#endif
  // Crossings of y = 0 on the leg inside the horizon lie off the disk: the march starts after them.
  vec2 crossings = firstCrossing(e1, e2, phi);
  float first = crossings.x;
  float k = crossings.y;
  float crossing = first + k * 3.141592653589793;
  for (int i = 0; i < MAX_STEPS; i++) {
    float dphi = planeStep(state.x, state.y);
    bool landing = phi + dphi >= crossing;
    if (landing) dphi = crossing - phi;
    vec2 next = rk4Step(state, dphi);
    if (next.x <= 0.0) {
      m.fate = FATE_ESCAPED;
      m.direction = skyAt(e1, e2, state, phi);
      return m;
    }
    state = next;
    phi += dphi;
#ifdef PASS_GEOMETRY
    gSweep = phi;
#endif
    if (landing) {
      vec3 er = cos(phi) * e1 + sin(phi) * e2;
      vec3 ephi = cos(phi) * e2 - sin(phi) * e1;
      float r = 1.0 / state.x;
#ifdef EFFECT_DISK
      if (r >= uDiskInner && r <= uDiskOuter) {
        m.crossedDisk = true;
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
        vec3 point = vec3(er.x * r, 0.0, er.z * r);
        vec3 n = normalize(-state.y * er + state.x * ephi);
        if (diskCrossing(point, n, m)) break;  // crossing.glsl
#endif
      }
#endif
      k += 1.0;
      crossing = first + k * 3.141592653589793;
    }
    // Falling in: u past the horizon's and rising (a ray traced back from inside first rises through it).
    if (state.x > 1.0 / R_HORIZON && state.y > 0.0) {
      m.fate = FATE_HORIZON;
      return m;
    }
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION) && !defined(PASS_GEOMETRY)
    if (m.transmittance < OPAQUE_TRANSMITTANCE) break;  // opaque gas hides the rest of the ray
#endif
  }
  return m;
}
