// in:   a direction in the ZAMO camera's frame, the camera's Kerr uniforms
// out:  the photon: ξ, η, E_cam and the backward ray's start
// twin: kerrPhoton in src/physics/kerrMarch.js
//
// A spinning hole's camera: the photon the ZAMO at the camera sees arriving
// from a pixel's direction, its constants and the backward ray's start; twin
// of kerrPhoton in src/physics/kerrMarch.js. Set once per pixel by cameraRay
// (the disk's redshift reads the photon's ξ and E_cam in every pass).

#ifdef KERR

// The backward ray's state (kerr.glsl): (u, w = du/dλ), n̂ and n̂′ = dn̂/dλ.
struct KerrRay {
  vec2 radial;
  vec3 n;
  vec3 v;
};

// ξ = L_z/E, η = Q/E², E_cam = the photon's energy for the camera (E = 1 at
// infinity), χ = a² − aξ and K = η + (ξ − a)², and where its ray starts.
struct KerrPhoton {
  float xi;
  float eta;
  float ecam;
  float chi;
  float k;
  KerrRay start;
};

KerrPhoton gKerr;

// n = (n·ê_r, n·ê_θ, n·ê_φ) in the ZAMO tetrad; η is written with
// ξ/sin θ0 = −(ϖ/sin θ0) E n_φ, which stays finite on the axis.
KerrPhoton kerrPhoton(vec3 local) {
  vec3 n = local * uKerrAxes;
  float a = uKerrA;
  float ecam = 1.0 / (uKerrZamo.z - uKerrZamo.x * uKerrZamo.y * n.z);
  float xi = -uKerrZamo.y * ecam * n.z;
  float vtheta = uKerrMetric.x * ecam * n.y;
  float turn = uKerrZamo.w * ecam * n.z;
  float eta = vtheta * vtheta + uKerrMetric.z * uKerrMetric.z * (turn * turn - a * a);
  float u = uKerrMetric.w;
  KerrRay start = KerrRay(vec2(u, -u * u * n.x * uKerrMetric.y * ecam), uKerrAxes[0], vtheta * uKerrAxes[1] + turn * uKerrAxes[2]);
  return KerrPhoton(xi, eta, ecam, a * a - a * xi, eta + (xi - a) * (xi - a), start);
}

#endif  // KERR
