// in:   a spin and the camera's position (kerrCamera), a direction in the ZAMO's frame, a plane preset's step rule
// out:  the photon (kerrPhoton) and its march: { fate, steps, direction, crossings, xi, eta, Ecam, sweep }
// twin: shaders/kerr.glsl and shaders/kerrCamera.glsl
//
// The renderer's Kerr march; twin of shaders/kerr.glsl (and of
// shaders/kerrCamera.glsl for the camera's photon), the same arithmetic in double precision. kerrRay.js is the independent reference it
// is held to (adaptive Dormand–Prince at 1e-12, in r and θ).
//
// Why this formulation. Kerr rays are not planar, so the plane march's trick
// is gone; what carries over is its variable. In Mino time λ (dλ = dσ/Σ, σ the light ray's affine parameter) the
// radial and polar motions separate. With u = 1/r the radial one is
// (du/dλ)² = R̃(u) = u⁴R(1/u), a quartic, and
//   u″ = R̃′(u)/2 = (2χ − K)u + 3MK u² + 2(χ² − a²K)u³,  χ = a² − aξ, K = η + (ξ − a)²,
// a polynomial: no cancellation of r³-sized terms in float32 (as R′(r)/2 has),
// and u reaches 0, infinity, at a finite λ, so an escaped ray ends where
// u = 0, with no escape radius and no bending left out, as the plane march's does.
// The polar motion, θ″ = Θ′(θ)/2 with dφ/dλ = ξ/sin²θ + dragging, is that of
// a point n̂ on the unit sphere in the potential a² sin²θ/2:
//   n̂″ = −|n̂′|² n̂ + a² n_y (ŷ − n_y n̂),
// with |n̂′|² = Θ + ξ²/sin²θ = η + ξ² + a² n_y² taken from the constants, not
// from the state (so that at spin 0 it is the linear oscillator n̂″ = −b² n̂:
// with the state's own |n̂′|² RK4's errors feed back into the frequency, and
// the sky came out 25× less accurate at 'default', measured on the bench's
// grid), integrated in Cartesian components: no pole (in θ, a ray passing near the
// axis meets θ″ ∝ ξ²/sin³θ, and the first version of this march, in θ, lost
// such rays: 2 rad off in the sky at 'high'), the disk plane is n_y = 0, no
// sine or cosine is taken per step, and at spin 0 it is the plane march's great
// circle. The frame dragging, a u(2M − aξu)/Δ̃ in dφ/dλ (Δ̃ = Δ/r²), depends on u
// alone: a quadrature φ_d, and the ray's place is n̂ turned by φ_d about ŷ.
// Measured against the reference: tests/unit/kerr-march.test.js and the README.
//
// The state of the backward ray is s = (u, w = du/dλ, n̂, n̂′) and φ_d; the
// photon's constants (ξ, η) are those of the light arriving at the camera.

import { MASS } from './constants.js';
import { boyerLindquist, keplerOmega, kerrHorizons, kerrMetricFunctions, kerrPhotonOrbitRadii, toTetrad, zamo, zamoAxes } from './kerr.js';
import { turnAboutY } from './vec3.js';

const M = MASS;

/**
 * What the shader's uniforms hold for a ZAMO camera at `position`: its BL
 * place, frame and metric there, and the radii that end a ray (1/r+ and the
 * capture radius: an inbound ray inside every spherical photon orbit can no
 * longer turn, so it is captured there, without marching into the frame
 * dragging at the horizon).
 */
export function kerrCamera(spin, position) {
  const a = spin * M;
  const { r, theta, phi } = boyerLindquist(position, spin);
  const { sigma, delta, A } = kerrMetricFunctions(r, theta, spin);
  const { omega, varpi, alpha } = zamo(r, theta, spin);
  return {
    spin, a, r, theta, phi, omega, varpi, alpha,
    axisFactor: Math.sqrt(A / sigma), // ϖ / sin θ, finite on the axis
    sqrtSigma: Math.sqrt(sigma),
    sqrtSigmaDelta: Math.sqrt(sigma * delta),
    axes: zamoAxes(theta, phi),
    uHorizon: 1 / kerrHorizons(spin).outer,
    uCapture: 1 / kerrPhotonOrbitRadii(spin).prograde, // the innermost of them, whichever way the hole turns
  };
}

const combine = (p, q, f) => p.map((x, i) => x + f * q[i]);

/**
 * The photon the camera sees arriving from the unit direction `local` (its
 * frame drawn in the renderer's axes): { xi, eta, Ecam, s } with s the
 * backward ray's start (twin: kerrPhoton). n̂′ = θ′ ê_θ − (ξ/sin θ0) ê_φ, and
 * ξ/sin θ0 = −(ϖ/sin θ0) E n_φ: finite on the axis, like η written with it.
 */
export function kerrPhoton(camera, local) {
  const { a, omega, varpi, alpha, axisFactor, sqrtSigma, sqrtSigmaDelta, r, theta, axes } = camera;
  const [nr, nt, np] = toTetrad(axes, local);
  const Ecam = 1 / (alpha - omega * varpi * np);
  const xi = -varpi * Ecam * np;
  const vtheta = sqrtSigma * Ecam * nt;
  const turn = axisFactor * Ecam * np; // −ξ / sin θ0
  const cos = Math.cos(theta);
  const eta = vtheta * vtheta + cos * cos * (turn * turn - a * a);
  const u = 1 / r;
  const velocity = combine(axes.theta.map((x) => x * vtheta), axes.phi, turn);
  return { xi, eta, Ecam, s: [u, -u * u * nr * sqrtSigmaDelta * Ecam, ...axes.r, ...velocity] };
}

/** The march's constants of one photon: a, ξ, η, chi = χ = a² − aξ, K = η + (ξ − a)². */
export function kerrConstants(camera, photon) {
  const { a } = camera;
  const { xi, eta } = photon;
  return { a, xi, eta, chi: a * a - a * xi, K: eta + (xi - a) ** 2 };
}

/** ds/dλ = (w, u″, n̂′, n̂″) (twin: kerrRates). */
export function kerrRates([u, w, nx, ny, nz, vx, vy, vz], { a, xi, eta, chi, K }) {
  const accelU = u * (2 * chi - K + u * (3 * M * K + 2 * u * (chi * chi - a * a * K)));
  const speed2 = eta + xi * xi + a * a * ny * ny; // |n̂′|² = Θ + ξ²/sin²θ, by the constants: not the state's own
  const pull = a * a * ny;
  return [w, accelU, vx, vy, vz, -speed2 * nx - pull * ny * nx, -speed2 * ny + pull * (1 - ny * ny), -speed2 * nz - pull * ny * nz];
}

/** The frame dragging's dφ/dλ of the backward ray, −a u (2M − aξu)/(1 − 2Mu + a²u²) (twin: kerrDragRate). */
export function kerrDragRate(u, { a, xi }) {
  return -(a * u * (2 * M - a * xi * u)) / (1 - 2 * M * u + a * a * u * u);
}

/** One classical RK4 step of (s, φ_d) over h: { s, drag } (twin: kerrRk4). */
export function kerrRk4(s, h, k) {
  const k1 = kerrRates(s, k);
  const s2 = combine(s, k1, 0.5 * h);
  const k2 = kerrRates(s2, k);
  const s3 = combine(s, k2, 0.5 * h);
  const k3 = kerrRates(s3, k);
  const s4 = combine(s, k3, h);
  const k4 = kerrRates(s4, k);
  const drag = (h / 6) * (kerrDragRate(s[0], k) + 2 * kerrDragRate(s2[0], k) + 2 * kerrDragRate(s3[0], k) + kerrDragRate(s4[0], k));
  return { s: s.map((x, i) => x + (h / 6) * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i])), drag };
}

/**
 * The step in λ (twin: kerrStep): stepFactor over the fastest relative rate
 * of the ray's state, √(|n̂′|² + (w/max(u, uFloor))² + (|a/M| w Δ̃′/Δ̃)²). The first
 * is the rate the ray turns as seen from the hole, the second u's growth per
 * step: at spin 0 they are the plane march's rule term for term (|n̂′| = b,
 * w = b du/dφ). The last, nothing at spin 0, resolves the dragging's 1/Δ̃ near the horizon; the
 * dragging's own rate need not limit the step (φ_d is a quadrature of a
 * smooth function of u, accurate however fast it turns, as long as u is).
 */
export function kerrStep([u, w, , , , vx, vy, vz], k, rule) {
  const radial = w / Math.max(u, rule.uFloor);
  const dragging = (Math.abs(k.a / M) * w * (2 * k.a * k.a * u - 2 * M)) / (1 - 2 * M * u + k.a * k.a * u * u);
  return rule.stepFactor / Math.sqrt(vx * vx + vy * vy + vz * vz + radial * radial + dragging * dragging);
}

/**
 * Newton on s[index] = 0 from the start of a step, each iterate one RK4 step
 * from s, s[rate] the derivative (twin: kerrLand): index 0 lands on u = 0
 * (infinity), 3 on n_y = 0 (the disk plane). Returns the landing step h.
 * One iteration: the first guess (linear in the step) is already close, and
 * a second changed no error the tests measure, at any preset, while it cost
 * an RK4 step per crossing and per escape.
 */
export function kerrLand(s, h, k, index, rate, iterations = 1) {
  for (let i = 0; i < iterations; i++) {
    const e = kerrRk4(s, h, k).s;
    h -= e[index] / e[rate];
  }
  return h;
}

/** v turned by φ about ŷ in the sense of growing φ (x̂ towards −ẑ). */
export const turnAboutAxis = (v, phi) => turnAboutY(v, Math.cos(phi), Math.sin(phi));

/**
 * g = ν_camera/ν_gas for gas on the circular orbit at BL radius r, as the
 * gravitational part (what a ZAMO at r would see: E_cam/E_zamo) times the
 * Doppler part (the gas moves through that ZAMO's frame at v = ϖ(Ω − ω)/α);
 * their product is E_cam / (u^t (1 − Ωξ)) (Cunningham & Bardeen). Twin: kerrDiskRedshift.
 */
export function kerrDiskRedshift(r, spin, xi, Ecam, { gravitational = true, doppler = true } = {}) {
  const { omega, varpi, alpha } = zamo(r, Math.PI / 2, spin);
  const Ezamo = (1 - omega * xi) / alpha;
  let g = 1;
  if (gravitational) g *= Ecam / Ezamo;
  if (doppler) {
    const v = (varpi * (keplerOmega(r, spin) - omega)) / alpha; // circularOrbitSpeed, with this ZAMO
    const nphi = xi / (varpi * Ezamo);
    g /= (1 - v * nphi) / Math.sqrt(1 - v * v);
  }
  return g;
}

/**
 * The largest g a far observer receives from gas on the circular orbit at r:
 * that of the photon sent straight ahead along the orbit (η = 0, the turning
 * point of R at r: (r² + a² − aξ)² = Δ(ξ − a)²). At spin 0 it is
 * √(1 − 2M/r)·√((1 + β)/(1 − β)) with β = √(M/(r − 2M)).
 */
export function kerrForwardShift(r, spin) {
  return kerrDiskRedshift(r, spin, kerrForwardXi(r, spin), 1);
}

/** ξ of that forward photon: the root of (r² + a² − aξ)² = Δ(ξ − a)² ahead of the gas. */
export function kerrForwardXi(r, spin) {
  const a = spin * M;
  const root = Math.sqrt(r * r - 2 * M * r + a * a);
  return (r * r + a * a + a * root) / (a + root);
}

/**
 * The backward ray's unit direction at a crossing, in the renderer's frame
 * about the gas's point: dr n̂ + r (n̂′ + φ_d′ ŷ × n̂), all turned by φ_d
 * (twin: kerrCrossingDirection), for the disk's volume samples along it.
 */
export function kerrCrossingDirection(s, drag, k) {
  const [u, w] = s;
  const n = s.slice(2, 5);
  const v = s.slice(5, 8);
  const r = 1 / u;
  const dr = -w / (u * u);
  const rate = kerrDragRate(u, k);
  const d = [0, 1, 2].map((i) => dr * n[i] + r * v[i]);
  d[0] += r * rate * n[2];
  d[2] -= r * rate * n[0];
  const turned = turnAboutAxis(d, drag);
  const length = Math.hypot(...turned);
  return turned.map((x) => x / length);
}

/**
 * Marches the ray the camera (kerrCamera) sees arriving from `local` (twin:
 * marchKerr). Returns { fate: 'escaped' | 'horizon' | 'undecided', steps,
 * direction (unit, at infinity, escaped rays), crossings: [{ r, phi, point,
 * direction }] of the plane y = 0 (a step lands on each), xi, eta, Ecam,
 * sweep (the angle the ray turned) }.
 */
export function marchKerr(camera, local, rule, { maxSteps = rule.maxSteps } = {}) {
  const photon = kerrPhoton(camera, local);
  const k = kerrConstants(camera, photon);
  let s = photon.s;
  let drag = 0;
  let sweep = 0;
  const crossings = [];
  const done = (fate, steps, extra = {}) => ({ fate, steps, crossings, xi: photon.xi, eta: photon.eta, Ecam: photon.Ecam, sweep, ...extra });
  for (let step = 1; step <= maxSteps; step++) {
    let h = kerrStep(s, k, rule);
    let next = kerrRk4(s, h, k);
    // A crossing of the disk plane first, if the ray meets it before infinity; then infinity.
    let landing = false;
    if (s[3] * next.s[3] < 0) {
      const hc = kerrLand(s, (h * s[3]) / (s[3] - next.s[3]), k, 3, 6);
      const onPlane = kerrRk4(s, hc, k);
      landing = onPlane.s[0] > 0;
      if (landing) {
        [h, next] = [hc, onPlane];
        next.s[3] = 0; // exactly on it: the next step must not find this crossing again
      }
    }
    if (!landing && next.s[0] <= 0) {
      const end = kerrRk4(s, kerrLand(s, -s[0] / s[1], k, 0, 1), k);
      const direction = turnAboutAxis(end.s.slice(2, 5), drag + end.drag);
      const length = Math.hypot(...direction);
      return done('escaped', step, { direction: direction.map((x) => x / length) });
    }
    sweep += h * Math.hypot(s[5], s[6], s[7]);
    s = next.s;
    drag += next.drag;
    if (landing) {
      const r = 1 / s[0];
      const [x, , z] = turnAboutAxis(s.slice(2, 5), drag);
      const phi = Math.atan2(-z, x);
      crossings.push({ r, phi, point: [r * Math.cos(phi), 0, -r * Math.sin(phi)], direction: kerrCrossingDirection(s, drag, k) });
    }
    if (s[0] > camera.uHorizon || (s[1] > 0 && s[0] > camera.uCapture)) return done('horizon', step);
  }
  return done('undecided', maxSteps);
}
