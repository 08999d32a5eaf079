// in:   the rain camera's position (inside the horizon too) and a pixel's direction in its own frame
// out:  the ray's coordinate direction for the plane march, the camera's factor, and gRainDark
// twin: rainRay in src/physics/rain.js
//
// The 'fall' camera, falling from rest at infinity, in Painlevé–Gullstrand
// coordinates (Hamilton & Lisle 2008), whose frame is regular at the
// horizon: a photon from n has E/ε = 1 + v n_r and b = r n⊥ / (1 + v n_r),
// v = √(rs/r); traced back it rises where v + n_r > 0. E ≤ 0 (inside the
// horizon only) came from no region a collapsed hole has: gRainDark, drawn
// black. `shift` is the camera's share of every g that the Doppler switch
// holds: ε/E outside divided by the gravitational share 1/√(1 − rs/r)
// (uObserverFactorInv), all of ε/E inside (uObserverFactorInv = 1 there).
// Compiled only with CAMERA_RAIN.

bool gRainDark = false;
float gRainInvB2 = 0.0;  // the ray's 1/b², for the plane march: inside, the direction's own is cancellation

vec3 rainRay(vec3 position, vec3 n, out float shift) {
  float r = length(position);
  vec3 rhat = position / r;
  float v = sqrt(R_HORIZON / r);
  float nr = dot(n, rhat);
  vec3 t = n - nr * rhat;
  float energy = 1.0 + v * nr;
  gRainDark = energy <= 0.0;
  if (gRainDark) {
    shift = 1.0;  // a black pixel: kept finite, never used
    return rhat;
  }
  float b = r * length(t) / energy;
  gRainInvB2 = (energy / r) * (energy / r) / max(dot(t, t), 1e-30);  // on a radius the march takes the ray as one
  float radial = sqrt(max(0.0, r * r - b * b * (1.0 - R_HORIZON / r)));
  shift = 1.0 / (energy * uObserverFactorInv);
  return normalize((v + nr > 0.0 ? radial : -radial) * rhat + (r / energy) * t);
}
